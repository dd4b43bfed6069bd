"""Planar extension, u = (x, -y, 0) at unit strain rate (scene key ``flow``,
docs/extension.md), in the unbounded domain (the periodic box: test_kraynik_reinelt.py): one sphere, a bottom-heavy squirmer and two
inert spheres against their exact answers, each with the simple-shear path as the control
that must fail; and the flow key through scene files and run files."""

import math

import numpy as np
import pytest

import squirmers
from squirmers import analysis, resistance, runfile, scene_file
from squirmers.dynamics import Simulation
from squirmers.stress import StressEvaluator

E_EXT = np.diag([1.0, -1.0, 0.0])


def _scene(positions, orientations, **keys):
    return squirmers.Scene(n=len(positions), domain="unbounded", initial="explicit",
                           positions=positions, orientations=orientations, **keys)


@pytest.mark.parametrize("hydrodynamics", ["pairwise", "stokesian"])
def test_one_sphere_is_carried_unrotated_with_the_einstein_stresslet(hydrodynamics):
    """An inert sphere at x0 = (1, 2, 3): U* = 0, no rotation (Omega_inf = 0), carried
    affinely x(t) = (e^t, 2e^-t, 3); its stresslet (20pi/3) E, so eta_E = eta_2 = 1 + 2.5c.
    Bounds: the single-sphere resistance is exact to rounding (1e-12 of 20pi/3); AB4 at
    dt = 1e-3 over t = 0.5 integrates x' = Gamma x with error ~ (251/720) dt^4 |x^(5)| t
    ~ 1e-12, and its Runge-Kutta start is fourth order too: 1e-9 covers both. Control: the
    same sphere in simple shear has H_xx - H_yy = 0, i.e. eta_E = 1, and rotates."""
    keys = dict(Sq=0.0, hydrodynamics=hydrodynamics)
    ext = _scene([[1.0, 2.0, 3.0]], [[1.0, 0.0, 0.0]], flow="planar-extension", dt=1e-3, **keys)
    sim = Simulation(ext)
    U, W = sim.velocities()
    assert np.abs(U).max() < 1e-12 and np.abs(W).max() < 1e-12
    tr = sim.advance(0.5)
    t = tr.t[-1]
    assert np.abs(tr.positions[-1, 0] - [math.exp(t), 2 * math.exp(-t), 3.0]).max() < 1e-9
    assert np.abs(tr.orientations[-1, 0] - [1.0, 0.0, 0.0]).max() < 1e-12
    H = StressEvaluator(ext)(np.array([[1.0, 2.0, 3.0]]), np.array([[0.0, 0.0, 1.0]])).mean()
    assert np.abs(H - 20 * math.pi / 3 * E_EXT).max() < 1e-12 * 20 * math.pi / 3
    c = 0.1
    rheo = analysis.extensional_rheology(H, c)
    assert abs(rheo.eta_E - (1 + 2.5 * c)) < 1e-12
    assert abs(rheo.eta_2 - (1 + 2.5 * c)) < 1e-12
    shear = _scene([[1.0, 2.0, 3.0]], [[1.0, 0.0, 0.0]], dt=1e-3, **keys)
    Hs = StressEvaluator(shear)(np.array([[1.0, 2.0, 3.0]]), np.array([[1.0, 0.0, 0.0]])).mean()
    assert abs(analysis.extensional_rheology(Hs, c).eta_E - (1 + 2.5 * c)) > 0.2 * c
    es = Simulation(shear).advance(0.5).orientations[-1, 0]  # spun by Omega_inf = -z/2
    assert abs(es[1] + math.sin(0.25)) < 1e-9


def test_bottom_heavy_squirmer_turns_to_its_equilibrium_and_adds_its_stresslet():
    """A solitary bottom-heavy squirmer (Sq = 1, beta = 5, G_bh = 10, gravity -x) in planar
    extension. Pure strain exerts no torque on a sphere, so only gravity turns it:
    de/dt = (T0/8pi)(g x e) x e with T0 = (2/3) B1 G_bh = 10, i.e. the angle theta from -g
    obeys tan(theta/2) = tan(theta0/2) exp(-T0 t/8pi), and the equilibrium e = -g = +x lies
    on the stretching axis. Bound: AB4 at dt = 1e-3 on this smooth ODE (rate T0/8pi = 0.4)
    errs by ~ dt^4 rates^5 t ~ 1e-13; 1e-8 allows the per-step renormalisation of e.
    Control: in simple shear the vorticity turns it too, and the formula fails.
    At equilibrium H = (20pi/3) E + 4pi B2 (ee - I/3) (model.md (1.4); the torque part
    vanishes with T), so eta_E = 1 + (3c/16pi)(40pi/3 + 4pi B2): the O(c) extensional
    viscosity of aligned pullers. Control: without squirming the stresslet term is gone."""
    sq, beta, g_bh = 1.0, 5.0, 10.0
    b1 = 1.5 * sq
    t0 = 2.0 / 3.0 * b1 * g_bh
    theta0 = 2.0  # rad from -g = +x, in the x-z plane
    e0 = [[math.cos(theta0), 0.0, math.sin(theta0)]]
    keys = dict(Sq=sq, beta=beta, G_bh=g_bh, gravity=(-1.0, 0.0, 0.0), squirming="solitary",
                hydrodynamics="stokesian", J_sh=0.0, dt=1e-3)

    def angle_error(flow):
        tr = Simulation(_scene([[0.0, 0.0, 0.0]], e0, flow=flow, **keys)).advance(2.0, 100)
        theta = np.arccos(np.clip(tr.orientations[:, 0, 0], -1, 1))
        expected = 2 * np.arctan(math.tan(theta0 / 2) * np.exp(-t0 * tr.t / (8 * math.pi)))
        return np.abs(theta - expected).max()

    assert angle_error("planar-extension") < 1e-8
    assert angle_error("shear") > 1e-2
    c = 0.1
    x, e = np.zeros((1, 3)), np.array([[1.0, 0.0, 0.0]])
    ext = _scene(x, e, flow="planar-extension", **keys)
    H = StressEvaluator(ext)(x, e).mean()
    expected = 20 * math.pi / 3 * E_EXT + 4 * math.pi * beta * b1 * (np.outer(e[0], e[0]) - np.eye(3) / 3)
    assert np.abs(H - expected).max() < 1e-10 * np.abs(expected).max()
    eta_e = analysis.extensional_rheology(H, c).eta_E
    assert abs(eta_e - (1 + 3 * c / (16 * math.pi) * (40 * math.pi / 3 + 4 * math.pi * beta * b1))) < 1e-10
    assert eta_e - (1 + 2.5 * c) > 0.5 * (3 * c / 16 * 4 * beta * b1)  # control: inert spheres


def _batchelor_green_path(r0, t_end, steps):
    """RK4 on dr/dt = E r - [A dd + B (I - dd)] E r (resistance.md §5), A, B exact."""
    def f(r):
        s = np.linalg.norm(r)
        d = r / s
        a, b = (float(v[0]) for v in resistance.batchelor_green(np.array([s]), exact=True))
        er = E_EXT @ r
        return er - (a * d * (d @ er) + b * (er - d * (d @ er)))

    r, h = np.array(r0, dtype=float), t_end / steps
    for _ in range(steps):
        k1 = f(r)
        k2 = f(r + h / 2 * k1)
        k3 = f(r + h / 2 * k2)
        k4 = f(r + h * k3)
        r = r + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return r


def test_two_inert_spheres_follow_the_batchelor_green_trajectory():
    """Two free inert spheres, r0 = (0.4, 4, 0.3) (approaching along the compressional y
    axis), over t = 0-1.2 (centre distance 4.03 down to 2.19): their separation against
    RK4 on Batchelor & Green's relative velocity with the exact A(s), B(s) (resistance.md
    §5; the pairwise model of two spheres in the unbounded fluid is the exact two-sphere
    problem). Bound: both integrators are fourth order at rates < 1 (RK4 with 2400 steps
    of 5e-4, AB4 dt = 1e-3: ~1e-11), and A, B come from the same exact functions the
    engine uses, so 1e-8. Controls: the affine path r = e^{Et} r0 (no interaction) misses
    by > 0.05, and the path in the measured table values of the spec (A(2.5) = 0.347646)
    is checked in tests/test_resistance.py."""
    r0 = np.array([0.4, 4.0, 0.3])
    x0 = np.array([[0.0, 0.0, 0.0], r0])
    sc = _scene(x0, [[0, 0, 1.0], [0, 0, 1.0]], flow="planar-extension", Sq=0.0, dt=1e-3,
                hydrodynamics="pairwise")
    tr = Simulation(sc).advance(1.2)
    r = tr.positions[-1, 1] - tr.positions[-1, 0]
    ref = _batchelor_green_path(r0, tr.t[-1], 2400)
    assert np.linalg.norm(ref) < 4.0 and np.linalg.norm(ref) > 2.05
    assert np.abs(r - ref).max() < 1e-8
    affine = np.exp(np.diag(E_EXT) * tr.t[-1]) * r0
    assert np.abs(affine - ref).max() > 0.05


def test_flow_key_in_scene_files_and_run_files(tmp_path):
    """``flow`` round-trips through a scene file and a run file, names itself when wrong,
    and in a periodic box makes the Kraynik-Reinelt box (tests/test_kraynik_reinelt.py). A
    shear scene's text has no flow line, so its campaign key is the one of earlier
    versions."""
    text = "[scene]\nn = 8\ndomain = \"unbounded\"\nflow = \"planar-extension\"\n[run]\nt_end = 0.01\nframe_interval = 0.01\naverage_from = 0.0\n"
    spec = scene_file.loads(text)
    assert spec.scene.flow == "planar-extension"
    assert scene_file.loads(scene_file.dumps(spec)).scene == spec.scene
    assert "flow" not in scene_file.dumps(scene_file.loads("[scene]\nn = 8\nr_lub = 3.0\n"))
    path = tmp_path / "ext.h5"
    runfile.create(path, spec)
    with runfile.RunFile(path) as f:
        assert f.spec.scene.flow == "planar-extension"
    with pytest.raises(ValueError, match="flow must be one of shear, planar-extension"):
        squirmers.Scene(flow="extension").validate()
    squirmers.Scene(flow="planar-extension").validate()
