"""Particle stress (model.md §7): Einstein, the solitary squirmer (1.4) and its O(c)
viscosity for aligned squirmers, Brenner's antisymmetric stress reached by the dynamics,
and the decomposition adding up."""

import math

import numpy as np
import pytest

import squirmers
from squirmers import _core
from squirmers.stress import (CONTRIBUTIONS, PIECES, Rheometer, RheologyRecord,
                              StressEvaluator, particle_stress, static_rheology)

EINSTEIN_HXY = 10.0 * math.pi / 3.0


def lattice_positions(scene):
    return _core.stress.Rheometer(scene.to_core()).state()[0]


def test_isolated_sphere_is_einstein():
    # One free sphere: H = (20/3) pi E_inf exactly; products of exact constants: 1e-14.
    sc = squirmers.Scene(n=1, c=0.01, domain="unbounded", Sq=0.0)
    p = particle_stress(sc, [[0.0, 0.0, 0.0]], [[0.0, 0.0, 1.0]])
    want = np.zeros((3, 3))
    want[0, 1] = want[1, 0] = EINSTEIN_HXY
    np.testing.assert_allclose(p.total[0], want, atol=1e-14 * EINSTEIN_HXY)


@pytest.mark.parametrize("c", [1e-3, 1e-2])
def test_dilute_lattice_tends_to_einstein(c):
    # eta = 1 + 2.5c + k c^2 on the 64-sphere lattice; the pair correction coefficient is
    # measured as k = -3.6 at c = 0.01 (benchmarks/results/appendix_ab.txt), so
    # |(eta - 1)/c - 2.5| <= 5c bounds it with margin and fails for any O(1) error.
    sc = squirmers.Scene(n=64, c=c, Sq=0.0, initial="lattice")
    r = static_rheology(sc, factorisation="lu")
    assert abs((r.rheology.eta_xy - 1.0) / c - 2.5) <= 5.0 * c
    assert r.rheology.eta_xy == pytest.approx(r.rheology.eta_yx, abs=1e-14)


@pytest.mark.parametrize("e", [(1.0, 0.0, 0.0), (0.6, -0.8, 0.0), (0.2, 0.3, -0.9)])
def test_solitary_squirmer_stresslet(e):
    # (1.4): S = (20/3) pi E_inf + 4 pi B2 (ee - I/3), B2 = beta (3/2) Sq; U* = (2/3) B1 e.
    sq, beta = 1.0, 5.0
    sc = squirmers.Scene(n=1, c=0.01, domain="unbounded", Sq=sq, beta=beta)
    ev = np.asarray(e) / np.linalg.norm(e)
    p = particle_stress(sc, [[0.0, 0.0, 0.0]], [ev])
    b1 = 1.5 * sq
    s_sq = 4 * math.pi * beta * b1 * (np.outer(ev, ev) - np.eye(3) / 3)
    np.testing.assert_allclose(p.contribution("squirming")[0], s_sq, atol=1e-13 * 30)
    np.testing.assert_allclose(p.total[0] - s_sq, [[0, EINSTEIN_HXY, 0], [EINSTEIN_HXY, 0, 0],
                                                   [0, 0, 0]], atol=1e-13 * 30)
    np.testing.assert_allclose(p.U[0], 2.0 / 3.0 * b1 * ev, atol=1e-14)


def test_aligned_squirmers_order_c_viscosity():
    # Aligned squirmers on a dilute lattice: H_xy -> 10 pi/3 + 4 pi B2 e_x e_y, the O(c)
    # term of eta_xy = 1 + (3/4pi) c H_xy. The interactions change H by a relative O(c)
    # amount (measured 0.31c): bounded by 0.5c, and linear in c (ratio of the deviations
    # at c = 1e-3 and 1e-4 within 10 +- 2; a constant error would give 1).
    e = np.array([1.0, -1.0, 0.3]) / math.sqrt(2.09)
    h_sol = EINSTEIN_HXY + 4 * math.pi * 7.5 * e[0] * e[1]
    dev = {}
    for c in (1e-4, 1e-3):
        # The solitary squirming model: the O(c) limit above is its H (pair squirming
        # corrections enter at the next order, test_pairdb_engine.py checks them).
        # The pairwise model, whose interactions the 0.31c was measured with (stokesian adds
        # the periodic lattice's far field).
        sc = squirmers.Scene(n=8, c=c, Sq=1.0, beta=5.0, initial="lattice", squirming="solitary",
                             hydrodynamics="pairwise")
        r = static_rheology(sc, lattice_positions(sc), np.tile(e, (8, 1)))
        dev[c] = (r.rheology.H_xy - h_sol) / h_sol
        assert abs(dev[c]) < 0.5 * c
        k = 3 / (4 * math.pi) * c
        assert r.rheology.eta_xy == pytest.approx(1 + k * h_sol, abs=k * abs(h_sol) * 0.5 * c)
    assert 8.0 < dev[1e-3] / dev[1e-4] < 12.0


def test_dipolar_sphere_relaxes_to_brenner_stress():
    # A bottom-heavy inert sphere (G'_bh = 8 pi >= 4 pi, gravity -x) in shear stops rotating
    # at sin(theta) = -4 pi / G'_bh; then T = 4 pi z, Omega = 0 and (H_xy - H_yx)/2 = 2 pi
    # (Brenner, paper 4.3), symmetric part unchanged. Relaxation rate sqrt(1 - 1/4) = 0.87:
    # after t = 40 the remaining error is ~e^-35; AB4 keeps the fixed point exactly, so
    # 1e-10 bounds round-off of the stepping.
    sc = squirmers.Scene(n=1, c=0.01, domain="unbounded", Sq=0.0, G_bh_shear=8 * math.pi,
                         gravity=(-1.0, 0.0, 0.0), initial="explicit",
                         positions=[[0.0, 0.0, 0.0]], orientations=[[0.0, 1.0, 0.0]], dt=1e-2)
    rec = Rheometer(sc).run(40.0, sample_every=100)
    H = rec.total[-1]
    assert 0.5 * (H[0, 1] - H[1, 0]) == pytest.approx(2 * math.pi, abs=1e-10)
    assert 0.5 * (H[0, 1] + H[1, 0]) == pytest.approx(EINSTEIN_HXY, abs=1e-10)
    assert rec.W[-1][2] == pytest.approx(0.5, abs=1e-10)
    assert rec.contribution("bottom_heaviness")[-1][0, 1] == pytest.approx(2 * math.pi, abs=1e-10)


def scene_all_terms(**kw):
    base = dict(n=8, c=0.05, Sq=1.0, beta=5.0, G_bh=10.0, gravity=(0.0, -1.0, 0.0), J_sh=1e-2,
                alpha2=1000.0, seed=3, dt=1e-3, cutoff=3.0, hydrodynamics="pairwise")
    base.update(kw)
    return squirmers.Scene(**base)


def test_record_matches_evaluator_and_contributions_add_up():
    sc = scene_all_terms()
    rh = Rheometer(sc)
    rec = rh.run(0.05, sample_every=10, state_every=1)
    assert rec.pieces.shape == (6, len(PIECES), 3, 3)
    assert np.allclose(rec.t, np.arange(6) * 0.01, atol=1e-12)
    # The last sample is the evaluator's stress of the kept final state (same code path on
    # the same state: exact).
    p = StressEvaluator(sc)(rec.positions[-1], rec.orientations[-1], rec.state_t[-1])
    # (Pieces averaged then summed vs summed then averaged: rounding, 1e-13 relative.)
    np.testing.assert_allclose(rec.total[-1], p.total.mean(axis=0),
                               atol=1e-13 * np.abs(p.total).max())
    parts = sum(p.contribution(k) for k in CONTRIBUTIONS)
    # Contributions regroup the same seven pieces: equal to rounding (1e-12 relative).
    np.testing.assert_allclose(parts, p.total, atol=1e-12 * np.abs(p.total).max())
    for k in CONTRIBUTIONS:
        assert np.abs(rec.contribution(k)).max() > 1e-6  # every contribution is exercised


def test_record_save_load(tmp_path):
    rec = Rheometer(scene_all_terms()).run(0.02, sample_every=10, state_every=1)
    rec.save(tmp_path / "r.npz")
    back = RheologyRecord.load(tmp_path / "r.npz")
    np.testing.assert_array_equal(back.pieces, rec.pieces)
    np.testing.assert_array_equal(back.positions, rec.positions)
    assert back.scene == rec.scene


def test_bad_input():
    sc = squirmers.Scene(n=2, c=0.01, domain="unbounded", Sq=0.0)
    with pytest.raises(ValueError, match="factorisation"):
        StressEvaluator(sc, "qr")
    ev = StressEvaluator(sc)
    with pytest.raises(ValueError, match="shape"):
        ev(np.zeros((2, 2)), np.ones((2, 3)))
    with pytest.raises(ValueError, match="non-zero"):
        ev([[0, 0, 0], [5, 0, 0]], [[0, 0, 0], [1, 0, 0]])
    with pytest.raises(RuntimeError, match="overlap"):
        ev([[0, 0, 0], [1.5, 0, 0]], [[1, 0, 0], [1, 0, 0]])
    with pytest.raises(ValueError, match="sample_every"):
        Rheometer(scene_all_terms()).run(1.0, sample_every=0)


def test_indefinite_R_needs_lu():
    # 64 spheres with every pair: R has three negative eigenvalues (the collective
    # translations; benchmarks/results/r_collective_modes.txt): Cholesky refuses, LU solves,
    # and 'auto' (the engine's fallback) gives the LU result.
    sc = squirmers.Scene(n=64, c=0.05, Sq=0.0, initial="lattice", hydrodynamics="pairwise")
    with pytest.raises(RuntimeError, match="not positive definite"):
        static_rheology(sc, factorisation="cholesky")
    lu = static_rheology(sc, factorisation="lu").rheology.eta_xy
    assert static_rheology(sc).rheology.eta_xy == lu
    assert lu > 1.0


def test_offset_is_the_engine_lees_edwards_offset():
    # delta(t) = (shear rate L t) mod L in shear, 0 in still fluid and unbounded.
    sc = squirmers.Scene(n=8, c=0.05, Sq=0.0)
    ev = StressEvaluator(sc)
    assert ev.offset(2.5) == pytest.approx(math.fmod(sc.side * 2.5, sc.side), abs=1e-12)
    assert StressEvaluator(squirmers.Scene(n=8, c=0.05, Sq=math.inf)).offset(2.5) == 0.0
    assert StressEvaluator(squirmers.Scene(n=1, domain="unbounded")).offset(2.5) == 0.0


def test_pair_squirming_from_the_database():
    # With the pair database, the squirmers' held stresslets S_sq of a pair in still fluid
    # are the database's pair moments (squirming.md §3; python pairdb.pair: scipy's spline
    # and numpy moments vs the C++ table and assembly; measured 5e-16 of the moments, so
    # 1e-12 leaves room for rounding only).
    # One squirmer alone: exactly the solitary model.
    pairdb = pytest.importorskip("squirmers.pairdb")
    db = pairdb.load()
    x = np.array([[0.0, 0.0, 0.0], [2.3, 0.4, -0.2]])
    e = np.array([[0.6, 0.8, 0.0], [0.0, -0.6, 0.8]])
    sc = squirmers.Scene(n=2, c=0.01, domain="unbounded", Sq=math.inf, beta=5.0,
                         initial="explicit", positions=x, orientations=e)
    p = Rheometer(sc, db).stress()
    (_, _, s1), (_, _, s2) = db.pair(x[0], x[1], e[0], e[1], B1=1.0, B2=5.0)
    scale = np.abs(s1).max()
    np.testing.assert_allclose(p.squirm[0], s1, atol=1e-12 * scale)
    np.testing.assert_allclose(p.squirm[1], s2, atol=1e-12 * scale)
    one = squirmers.Scene(n=1, c=0.01, domain="unbounded", Sq=1.0, beta=5.0,
                          initial="explicit", positions=x[:1], orientations=e[:1])
    np.testing.assert_array_equal(Rheometer(one, db).stress().total, Rheometer(one).stress().total)
