"""The engine with the squirmer pair database (scene.squirming = "pairdb", the default):
the squirming forces, torques and stresslets the engine uses are the database's pair
moments (squirming.md §3), from the shipped file or a given one; "solitary" ignores pairs."""

import math

import numpy as np
import pytest

import squirmers
from pairdb_oracle import OracleTable, content_hash
from squirmers import pairdb
from squirmers.stress import StressEvaluator

X = np.array([[0.1, -0.2, 0.3], [0.1, -0.2, 0.3]]) + np.array([[0, 0, 0], [1.9, 1.1, -0.4]])
E = np.array([[1.0, 2.0, -0.5], [-0.3, 0.4, 1.0]])
E = E / np.linalg.norm(E, axis=1, keepdims=True)


def pair_scene(x=X, **kw):
    # Still fluid, unbounded, no gravity, no repulsion: the force balance's right-hand side
    # is F_sq alone, and with the pairwise model it is the database's pair moments at every
    # distance (stokesian takes the far field's beyond r_lub).
    return squirmers.Scene(n=2, domain="unbounded", Sq=math.inf, beta=5.0, J_sq=0.0,
                           initial="explicit", positions=x, orientations=E,
                           hydrodynamics="pairwise", **kw)


@pytest.mark.parametrize("gap", [0.005, 0.03, 0.4, 2.3, 11.0])  # below, in, beyond the grid
def test_engine_squirming_is_the_pair_moments_of_the_database(gap):
    db = pairdb.load()
    d = (X[1] - X[0]) / np.linalg.norm(X[1] - X[0])
    x = np.array([X[0], X[0] + (2 + gap) * d])
    sc = pair_scene(x)
    sim = squirmers.Simulation(sc)  # the shipped database by default
    sim.velocities()
    rhs = sim.right_hand_side()
    B1, B2 = 1.0, 5.0  # still fluid: B1 = 1, B2 = beta B1
    cpp = db.table.pair(x[0], x[1], E[0], E[1], B1, B2)
    py = OracleTable(db.eps, db.values).pair(x[0], x[1], E[0], E[1], B1, B2)
    p = StressEvaluator(sc)(x, E)
    scale = max(1.0, max(np.abs(m).max() for sphere in py for m in sphere))
    for i in range(2):
        # The C++ table: the same terms summed in another order (squirming.md §3), rounding
        # of sums of size <= scale: 1e-13 scale.
        np.testing.assert_allclose(rhs[i, :3], cpp[i][0], rtol=0, atol=1e-13 * scale)
        np.testing.assert_allclose(rhs[i, 3:], cpp[i][1], rtol=0, atol=1e-13 * scale)
        np.testing.assert_allclose(p.squirm[i], cpp[i][2], rtol=0, atol=1e-13 * scale)
        # The Python oracle (scipy's spline of the same nodes, numpy's tail): agreement to
        # the rounding of the spline build and evaluation, 1e-12 scale.
        np.testing.assert_allclose(rhs[i, :3], py[i][0], rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(rhs[i, 3:], py[i][1], rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(p.squirm[i], py[i][2], rtol=0, atol=1e-12 * scale)


def test_solitary_choice_and_given_databases():
    sc = pair_scene()
    sol = squirmers.Simulation(pair_scene(squirming="solitary"))
    sol.velocities()
    # Solitary: F = 4 pi B1 e exactly, no torque (model.md §2).
    np.testing.assert_allclose(sol.right_hand_side()[:, :3], 4 * np.pi * E, rtol=0, atol=1e-13)
    assert np.all(sol.right_hand_side()[:, 3:] == 0)
    shipped = squirmers.Simulation(sc)
    shipped.velocities()
    # At gap 0.34 the pair correction is O(1): the two models differ.
    assert np.abs(shipped.right_hand_side() - sol.right_hand_side()).max() > 0.1
    for database in (pairdb.SHIPPED, str(pairdb.SHIPPED), pairdb.load(), pairdb.load().table):
        other = squirmers.Simulation(sc, database)
        other.velocities()
        np.testing.assert_array_equal(other.right_hand_side(), shipped.right_hand_side())
    with pytest.raises(pairdb.PairDatabaseError, match="pair database /nonexistent.h5 not found"):
        squirmers.Simulation(sc, "/nonexistent.h5")
    # A scene that needs no table never opens one.
    squirmers.Simulation(pair_scene(squirming="solitary"), "/nonexistent.h5")
    squirmers.Simulation(squirmers.Scene(n=2, Sq=0.0, hydrodynamics="pairwise"), "/nonexistent.h5")
    with pytest.raises(ValueError, match="squirming must be one of pairdb, solitary"):
        squirmers.Simulation(pair_scene(squirming="pairs"))


def test_content_hash_is_the_sha256_of_the_table_arrays():
    db = pairdb.load()
    assert db.content_hash == content_hash(db.arrays()) == db.table.content_hash
    again = pairdb.table_from_arrays(db.arrays())
    assert again.content_hash == db.content_hash
    changed = dict(db.arrays(), values=db.values + np.where(np.arange(22) == 3, 1e-15, 0))
    assert content_hash(changed) != db.content_hash
