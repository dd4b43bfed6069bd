"""Numerical stability at the extremes (issue 16): each extreme scene runs a short dynamic run
through the run-file driver and either completes with finite, physical output or stops with
a clear message and a readable, resumable file; never silently wrong. Where a limit has a
known answer it is asserted, with the case that must miss it as the control.

Run: ``python -m pytest -m validation tests/validation/test_extremes.py -s`` (one line per
extreme; results table in benchmarks/results/validation.txt)."""

import math

import numpy as np
import pytest
from conftest import tiny_text

import squirmers
from squirmers import driver, runfile, scene_file
from squirmers.dynamics import Simulation
from squirmers.stress import StressEvaluator

pytestmark = pytest.mark.validation


def _run(tmp_path, name, t_end, frame=None, **scene):
    """Run a scene file (the tiny base: N = 8, seed 3, dt = 1e-3, frames every 0.02, unless
    overridden); returns (outcome, data) with outcome 'completed' or 'stopped: message'.
    Either way the file must open and hold frames up to the last one written."""
    frame = frame or min(0.02, t_end)
    text = tiny_text(t_end=t_end, average_from=0.0, **scene).replace(
        "frame_interval = 0.02", f"frame_interval = {frame!r}")
    path = tmp_path / f"{name}.h5"
    outcome = "completed"
    try:
        driver.run(scene_file.loads(text), path)
    except squirmers.SimulationError as exc:
        outcome = f"stopped: {exc}"
    with runfile.RunFile(path) as f:
        data = {k: f.read(k) for k in ("position", "orientation", "min_gap", "stress_pieces")
                if k in [e.rsplit("/", 1)[-1] for e in f.elements()]}
        data["t"] = f.time
        data["frames"] = f.frames
    assert data["frames"] >= 1
    if outcome == "completed":
        for k, v in data.items():
            assert np.all(np.isfinite(v)), f"{name}: {k} not finite"
        assert data["min_gap"].min() > 0
        assert np.allclose(np.linalg.norm(data["orientation"], axis=-1), 1.0, atol=1e-12)
        assert data["t"][-1] == pytest.approx(t_end)
    else:
        # The message names what stopped the run and when (core/errors.hpp).
        assert "t =" in outcome, outcome
    h_xy = data["stress_pieces"].sum(axis=1)[:, 0, 1].mean() if "stress_pieces" in data else math.nan
    print(f"EXTREME {name}: {outcome.splitlines()[0][:160]}; frames {data['frames']}, "
          f"t_last {data['t'][-1]:.4g}, min gap {data['min_gap'].min():.3g}, <H_xy> {h_xy:.4g}")
    return outcome, data


def _mean_h(data):
    return data["stress_pieces"].sum(axis=1).mean(axis=0)  # (frames, 7 pieces, 3, 3): H over frames


CASES = {
    "Sq=0.01": dict(Sq=0.01),
    "Sq=100": dict(Sq=100.0, dt=1e-5),
    "Sq=inf": dict(Sq=math.inf, J_sq=0.01),
    "beta=10": dict(beta=10.0),
    "beta=-10": dict(beta=-10.0),
    "G_bh=100": dict(G_bh=100.0),
    "G_bh=1000": dict(G_bh=1000.0),
    "c=0.01": dict(c=0.01),
    # The default stokesian model's r_lub at most L/2: 2.41 at c = 0.3, 2.19 for N = 2.
    "c=0.3": dict(c=0.3, r_lub=2.4),
    "N=2": dict(n=2, r_lub=2.1),
    "stokesian": dict(n=27, hydrodynamics="stokesian"),
    "lubrication": dict(n=27, hydrodynamics="lubrication"),
    "matrix-free": dict(n=27, hydrodynamics="stokesian", solver="matrix-free", solver_tol=1e-8),
}


@pytest.mark.parametrize("name", list(CASES))
def test_extreme_scene_completes_or_stops_cleanly(name, tmp_path):
    _run(tmp_path, name, 0.2, **CASES[name])


def test_sq_to_zero_tends_to_inert_spheres(tmp_path):
    """Sq = 0.01 against Sq = 0 from the same start: every squirming force and stresslet is
    linear in B1 = 1.5 Sq, so <H> - <H_inert> = O(Sq). Bound: 3 Sq |<H(Sq = 1)> - <H_inert>|
    (linear scaling from Sq = 1 with a factor 3 for the curvature between; measured 0.20
    against 0.55). Control: Sq = 1 itself exceeds it by a factor 30."""
    _, small = _run(tmp_path, "sq0.01", 0.2, Sq=0.01)
    _, inert = _run(tmp_path, "sq0", 0.2, Sq=0.0)
    _, one = _run(tmp_path, "sq1", 0.2, Sq=1.0)
    h0 = _mean_h(inert)[0, 1]
    bound = 3 * 0.01 * abs(_mean_h(one)[0, 1] - h0)
    assert abs(_mean_h(small)[0, 1] - h0) < bound
    assert abs(_mean_h(one)[0, 1] - h0) > 10 * bound


def test_large_sq_tends_to_the_still_fluid_run(tmp_path):
    """Sq = 100 over t = 0-0.002 (shear units) against still fluid (Sq = inf, time a/B1) over
    B1 t = 0.3, from the same start with the same steps (dt B1 = 1.5e-3) and frames.
    Positions: the shear adds the affine drift dx = gamma-dot int y dt (up to gamma-dot t L
    = 0.014; integrated here by the trapezoid rule over the 10 frame intervals, error
    < 1e-6), and the rest differs only through that displacement's effect on the squirming
    interactions (measured 2.6e-4): bound 1e-3 after removing the drift. Stress rescaled by
    B1 (mu a^3 gamma-dot -> mu a^3 B1): the shear's own share H_shear / (B1 H) ~ 10/(150 *
    11) plus the same coupling: bound 5 % (measured 0.9 % in H_xy). Control: the still run one frame
    early (B1 t = 0.27, 10 % off in time) misses the positions by more than 1e-2."""
    b1 = 1.5 * 100.0
    _, fast = _run(tmp_path, "sq100", 0.002, frame=2e-4, Sq=100.0, dt=1e-5, J_sq=0.01)
    _, still = _run(tmp_path, "still", 0.3, frame=2e-4 * b1, Sq=math.inf, dt=1e-5 * b1, J_sq=0.01)
    xf, xs = fast["position"], still["position"]
    drift = np.trapezoid(xf[:, :, 1], fast["t"], axis=0)
    d = xf[-1] - xs[-1]
    d[:, 0] -= drift
    assert np.abs(d).max() < 1e-3
    h_fast, h_still = _mean_h(fast) / b1, _mean_h(still)
    assert np.abs(h_fast - h_still).max() < 0.05 * np.abs(h_still).max()
    early = xf[-1] - xs[-2]
    early[:, 0] -= drift
    assert np.abs(early).max() > 1e-2


def test_strong_bottom_heaviness_locks_the_orientation(tmp_path):
    """G_bh = 1000 (T0 = 1000, relaxation time 8 pi / T0 = 0.025): after t = 0.2 (8
    relaxation times, e^-8 = 3e-4) every squirmer points along -g to within the
    shear's tilt, (gamma-dot/2)/(T0/8pi) = 0.013 rad: bound 1 - cos = 1e-3 on e . (-g).
    Control: G_bh = 10 (relaxation time 2.5) is far from locked."""
    _, strong = _run(tmp_path, "gbh1000", 0.2, G_bh=1000.0)
    _, weak = _run(tmp_path, "gbh10", 0.2, G_bh=10.0)
    up = np.array([0.0, 0.0, 1.0])
    assert (strong["orientation"][-1] @ up).min() > 1 - 1e-3
    assert (weak["orientation"][-1] @ up).min() < 0.9


def test_one_squirmer_is_the_solitary_squirmer(tmp_path):
    """N = 1 with the pairwise model (no pairs: the box's only sphere has no minimum-image
    partner): U* = (2/3) B1 e exactly and the stresslet (20pi/3) E + 4 pi B2 (ee - I/3)
    (model.md (1.4)), to rounding. Control: the same sphere inert has U* = 0."""
    e = np.array([[0.6, 0.0, 0.8]])
    sc = squirmers.Scene(n=1, Sq=1.0, beta=5.0, initial="explicit", positions=[[1.0, 2.0, 3.0]],
                         orientations=e, hydrodynamics="pairwise")
    U, W = Simulation(sc).velocities()
    b1, b2 = 1.5, 7.5
    assert np.abs(U - 2 / 3 * b1 * e).max() < 1e-14 and np.abs(W).max() < 1e-14
    H = StressEvaluator(sc)(np.array([[1.0, 2.0, 3.0]]), e).mean()
    strain = np.zeros((3, 3))
    strain[0, 1] = strain[1, 0] = 0.5
    expected = 20 * math.pi / 3 * strain + 4 * math.pi * b2 * (np.outer(e[0], e[0]) - np.eye(3) / 3)
    assert np.abs(H - expected).max() < 1e-12 * np.abs(expected).max()
    inert = squirmers.Scene(n=1, Sq=0.0, initial="explicit", positions=[[1.0, 2.0, 3.0]], orientations=e,
                            hydrodynamics="pairwise")
    assert np.abs(Simulation(inert).velocities()[0]).max() < 1e-14


def test_n4096_lubrication_runs(tmp_path):
    """N = 4096 (L = 44 at c = 0.1) with the sparse lubrication model: a few steps complete."""
    _run(tmp_path, "N=4096", 0.003, n=4096, hydrodynamics="lubrication")


def test_near_contact_start(tmp_path):
    """An explicit start with a surface gap of 1e-8: completes or stops with a message."""
    x = [[3.0, 3.0, 3.0], [5.0 + 1e-8, 3.0, 3.0]]
    e = [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]
    text_keys = dict(n=2, c=0.01, initial="explicit", positions=x, orientations=e)
    _run(tmp_path, "gap=1e-8", 0.02, **text_keys)
