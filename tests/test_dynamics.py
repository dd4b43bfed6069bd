"""dynamics: the Python scene and Simulation over the C++ engine (single-body exact
motions; the multi-body physics is tested in C++ and in test_dynamics_pairs.py)."""

import dataclasses
import math

import numpy as np
import pytest

import squirmers
from squirmers import Scene, Simulation, scene_file
from squirmers.scene import FIELDS


def one_body(Sq, x0, e0, **kw):
    # One sphere alone: the pairwise model has no pair, so the motion is the isolated
    # sphere's exactly (stokesian would add the periodic lattice of its images).
    return Scene(n=1, c=0.01, Sq=Sq, initial="explicit", positions=[x0], orientations=[e0],
                 hydrodynamics="pairwise", **kw)


def test_scene_validation_names_the_key():
    with pytest.raises(ValueError, match="c must lie in"):
        Scene(c=0.9).validate()
    with pytest.raises(ValueError, match="integrator must be one of"):
        Scene(integrator="euler").validate()
    with pytest.raises(ValueError, match="G_bh needs Sq > 0"):
        Scene(Sq=0.0, G_bh=3.0).validate()
    with pytest.raises(ValueError, match="unknown scene keys: foo"):
        Scene.from_dict({"foo": 1})
    Scene().validate()
    assert Scene().side == pytest.approx(13.89, abs=0.005)  # model.md §1


def test_a_default_scene_is_the_papers_baseline_and_the_empty_scene_file():
    # Ishikawa & Pedley 2007 §3: N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000.
    s = Scene()
    assert (s.n, s.c, s.Sq, s.beta, s.alpha2) == (64, 0.1, 1.0, 5.0, 1000.0)
    assert s.to_core().alpha1 == 1e-2  # neither J given: the baseline repulsion
    assert s == scene_file.loads("").scene
    # Equality is by meaning: the baseline written out is the same scene; no repulsion is not
    # (the control).
    assert s == Scene(J_sh=1e-2)
    assert s != Scene(J_sh=0.0)
    assert Scene(Sq=math.inf) == Scene(Sq=math.inf, J_sq=1e-2)
    # Every field, default and doc comes from the engine's table.
    assert [f.name for f in dataclasses.fields(Scene)] == [f["name"] for f in FIELDS]
    assert all(f["name"] in Scene.__doc__ and f["doc"] in Scene.__doc__ for f in FIELDS)


def test_an_engine_keeps_its_own_copy_of_the_scene():
    scene = Scene(n=8, Sq=0.0, r_lub=3.0)  # r_lub <= L/2 = 3.47
    sim = Simulation(scene)
    scene.n = 27
    sim.scene.c = 0.3
    assert sim.scene.n == 8 and sim.scene.c == 0.1 and sim.state.positions.shape == (8, 3)


def test_solitary_squirmer_swims_at_two_thirds_B1():
    # model.md §2: U = (2/3) B1 e; Sq = 1 in shear gives B1 = 3/2, so U* = e. With e = z
    # (fixed under Omega_inf = -z/2) the motion is x0 + (y0 t, 0, t): exact for AB4 up to
    # round-off (100 steps, |x| ~ 1: 1e-13).
    sim = Simulation(one_body(1.0, [0, 2, 0], [0, 0, 1], dt=0.01))
    U, W = sim.velocities()
    np.testing.assert_allclose(U, [[0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(W, 0, atol=1e-15)
    tr = sim.advance(1.0, record_every=10)
    assert tr.positions.shape == (10, 1, 3)
    np.testing.assert_allclose(tr.t, np.arange(1, 11) * 0.1, atol=1e-13)
    np.testing.assert_allclose(tr.positions[:, 0, :],
                               np.c_[2 * tr.t, np.full(10, 2.0), tr.t], atol=1e-13)
    assert sim.state.step == 100


def test_bottom_heavy_squirmer_aligns_with_minus_g():
    # Still fluid: d theta/dt = -(T0/8 pi) sin theta with T0 = (2/3) G_bh; G_bh = 12 pi gives
    # rate 1, tan(theta/2) = tan(theta0/2) e^{-t}; AB4 error at dt = 0.01 below 1e-6.
    th0 = 2.0
    sim = Simulation(one_body(math.inf, [0, 0, 0], [0, math.sin(th0), math.cos(th0)],
                              G_bh=12 * math.pi, gravity=(0, 0, -1), dt=0.01))
    tr = sim.advance(5.0, record_every=50)
    th = 2 * np.arctan(np.tan(th0 / 2) * np.exp(-tr.t))
    np.testing.assert_allclose(tr.orientations[:, 0, 2], np.cos(th), atol=1e-6)


def test_state_roundtrip_and_reproducible():
    s = Scene(n=27, c=0.05, Sq=math.inf, initial="lattice", seed=4)
    a, b = Simulation(s), Simulation(s)
    np.testing.assert_array_equal(a.state.orientations, b.state.orientations)
    np.testing.assert_allclose(np.linalg.norm(a.state.orientations, axis=1), 1, atol=1e-15)
    x = a.state.positions + 0.5
    a.set_state(x, a.state.orientations * 2.0, t=3.0)
    assert a.state.t == 3.0
    np.testing.assert_array_equal(a.state.positions, x)
    np.testing.assert_allclose(np.linalg.norm(a.state.orientations, axis=1), 1, atol=1e-15)
    with pytest.raises(ValueError, match="overlap"):
        a.set_state(np.zeros((27, 3)), a.state.orientations)
    with pytest.raises(ValueError, match="shape"):
        a.set_state(np.zeros((3, 3)), np.ones((3, 3)))


def test_simulation_error_is_runtime_error():
    assert issubclass(squirmers.SimulationError, RuntimeError)
