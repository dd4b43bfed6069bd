"""Planar extension in a periodic box: the Kraynik-Reinelt box (box/kraynik_reinelt.hpp,
docs/extension.md). The lattice itself (period, remap, minimum image, the Ewald sum on the
turned lattice) is tested in cpp/tests/test_kraynik_reinelt.cpp; here the engine in it: the
wrap of positions into the cell with the integrators' history shifted, a large box tending
to the unbounded answer, a suspension through several remaps, run files and their resume,
and the scene's limits."""

import math

import numpy as np
import pytest
from conftest import assert_same_trajectory, tiny_text

import squirmers
from squirmers import _core, analysis, driver, runfile, scene_file, summary
from squirmers.dynamics import Simulation
from squirmers.stress import StressEvaluator

E_EXT = np.diag([1.0, -1.0, 0.0])
PERIOD = math.log((3 + math.sqrt(5)) / 2)  # the strain period


def _box(side, gradient=E_EXT):
    return _core.box.Domain.kraynik_reinelt(float(side), np.asarray(gradient, dtype=float))


def _explicit(positions, orientations, side, **keys):
    n = len(positions)
    return squirmers.Scene(n=n, c=n * 4 * math.pi / 3 / side**3, domain="periodic",
                           flow="planar-extension", initial="explicit", positions=positions,
                           orientations=orientations, **keys)


def _ab4_without_history_shift(x0, box, dt, t_end):
    """The control: AB4 (RK4 start) on x' = E x for one point wrapped into the cell after
    every step like the engine, but with its stored right-hand sides left as they were."""
    f = lambda x: E_EXT @ x  # noqa: E731
    x, t, hist = np.array(x0, dtype=float), 0.0, []
    hist.append(f(x))
    for n in range(int(round(t_end / dt))):
        if n < 3:
            k1 = hist[-1]
            k2 = f(x + 0.5 * dt * k1)
            k3 = f(x + 0.5 * dt * k2)
            k4 = f(x + dt * k3)
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        else:
            x = x + dt / 24 * (55 * hist[-1] - 59 * hist[-2] + 37 * hist[-3] - 9 * hist[-4])
        t = (n + 1) * dt
        hist.append(f(x))
        x = np.array(box.lattice_at(t).wrap(x))
    return x, t


@pytest.mark.parametrize("integrator", ["ab4", "dopri5", "rosw"])
def test_one_sphere_is_wrapped_exactly_with_the_history_shifted(integrator):
    """An inert sphere at x0 = (5, 2, 3) in a box of side 12 is carried affinely,
    x(t) = (5e^t, 2e^-t, 3): unwrapped it would reach x = 100 at t = 3, three strain
    periods. The engine keeps it in the cell, wrapping it (and shifting the integrator's
    stored right-hand sides by Gamma.v(tau), Simulation::wrap_into_cell) whenever it leaves:
    every recorded position is an image of the exact one, to the integrator's error. Bound:
    AB4 at dt = 1e-3 integrates x' = x with global relative error ~ (251/720) dt^4 t ~ 1e-12
    of |x| <= 100; dopri5 and rosw at tol 1e-10 per step over <= 3000 steps: 1e-7 covers all
    three. Control: the same AB4 without the history shift is off by more than 1e-3 (a
    lattice vector's flow velocity, |Gamma v| ~ L, for up to four steps after each wrap)."""
    side, x0 = 12.0, [5.0, 2.0, 3.0]
    sc = _explicit([x0], [[1.0, 0.0, 0.0]], side, Sq=0.0, dt=1e-3, tol=1e-10,
                   integrator=integrator, hydrodynamics="pairwise")
    tr = Simulation(sc).advance(3.0, record_every=50)
    box = _box(side)
    worst, wrapped = 0.0, 0
    for t, x in zip(tr.t, tr.positions):
        exact = np.array([5 * math.exp(t), 2 * math.exp(-t), 3.0])
        lattice = box.lattice_at(float(t))
        worst = max(worst, np.abs(lattice.minimum_image(x[0] - exact)).max())
        wrapped += np.abs(x[0] - exact).max() > 1.0
        assert np.abs(np.array(lattice.wrap(x[0])) - x[0]).max() < 1e-12  # in the cell
    assert tr.t[-1] == pytest.approx(3.0)
    assert wrapped > len(tr.t) / 2
    assert worst < 1e-7
    if integrator == "ab4":
        x_bad, t_bad = _ab4_without_history_shift(x0, box, 1e-3, 3.0)
        exact = np.array([5 * math.exp(t_bad), 2 * math.exp(-t_bad), 3.0])
        assert np.abs(box.lattice_at(t_bad).minimum_image(x_bad - exact)).max() > 1e-3


def _pair_in_extension(domain, side, dt=1e-3):
    """Two inert spheres (stokesian) from r0 = (0.4, 4, 0.3) over t = 0-1.2 (r from 4.03 to
    2.19, as in test_extension.py's Batchelor-Green check): the final relative position."""
    r0 = np.array([0.4, 4.0, 0.3])
    base = np.array([0.3, 0.1, 0.2]) * side if domain == "periodic" else np.zeros(3)
    x0, e0 = [base, base + r0], [[0, 0, 1.0], [0, 0, 1.0]]
    keys = dict(Sq=0.0, dt=dt, hydrodynamics="stokesian", r_lub=4.0)
    if domain == "periodic":
        sc = _explicit(x0, e0, side, **keys)
    else:
        sc = squirmers.Scene(n=2, domain="unbounded", flow="planar-extension",
                             initial="explicit", positions=x0, orientations=e0, **keys)
    tr = Simulation(sc).advance(1.2, record_every=10**6)
    d = tr.positions[-1, 1] - tr.positions[-1, 0]
    if domain == "periodic":
        d = np.array(_box(side).lattice_at(float(tr.t[-1])).minimum_image(d))
    return d


def test_a_large_box_tends_to_the_unbounded_answer():
    """The pair's relative trajectory in Kraynik-Reinelt boxes of side 12, 24 and 48 against
    the unbounded fluid (the same stokesian model, RPY far field instead of the Ewald sum).
    The images add an O(c) disturbance (c = 2 (4pi/3)/L^3, the mean-field interaction with
    the periodic array): measured 1.2c, 0.6c, 1.1c at L = 12, 24, 48 (and 1.2c at 96),
    so |difference| <= 2c, and the difference falls as L^-3 (at least 20x from 12 to 48,
    where c falls 64x). The spheres cross the cell boundary and are wrapped in the periodic
    runs (base at 0.3 L in x, stretched by e^1.2). Control: the box of side 12 differs by
    more than c/2 (the periodic far field is there)."""
    ref = _pair_in_extension("unbounded", None)
    err = {}
    for side in (12.0, 24.0, 48.0):
        c = 2 * 4 * math.pi / 3 / side**3
        err[side] = np.abs(_pair_in_extension("periodic", side) - ref).max()
        assert err[side] <= 2 * c, (side, err[side], c)
    assert err[12.0] > 0.5 * 2 * 4 * math.pi / 3 / 12.0**3
    assert err[12.0] > 20 * err[48.0]


def _suspension(**keys):
    return scene_file.loads(tiny_text(flow="planar-extension", c=0.05, Sq=1.0, beta=5.0,
                                      seed=2, t_end=2.0, average_from=1.0, **keys))


def test_suspension_runs_through_remaps_and_resumes_bit_for_bit(tmp_path):
    """Eight squirmers (Sq = 1, beta = 5, the pair database) at c = 0.05 over t = 0-2, two
    strain periods, a frame every 0.02: positions stay in the cell of each frame's lattice (the edges written
    are its rows), a run stopped after 40 frames and resumed is the same file bit for bit
    (wrapped positions and shifted history restart exactly), and the summary carries the
    extensional viscosities. Control: the frames' edges change (the lattice deforms) and
    differ from the Lees-Edwards cube."""
    ref, cut = tmp_path / "ref.h5", tmp_path / "cut.h5"
    driver.run(_suspension(), ref)
    driver.prepare(_suspension(), cut)
    assert driver.execute(cut, stop_after=40) == 40
    assert driver.execute(cut) == 101
    assert_same_trajectory(ref, cut)
    import h5py

    with h5py.File(ref, "r") as f:
        assert "flow_parameter" not in f["parameters/scene"].attrs  # the mixed flow's only
        x = f["particles/all/position/value"][()]
        edges = f["particles/all/box/edges/value"][()]
        t = f["particles/all/position/time"][()]
    side = squirmers.Scene(n=8, c=0.05).side
    box = _box(side)
    for tk, xk, ek in zip(t, x, edges):
        lattice = box.lattice_at(float(tk))
        np.testing.assert_allclose(ek, lattice.rows, atol=1e-12)
        for xi in xk:  # in the cell: wrapping changes nothing
            assert np.abs(np.array(lattice.wrap(xi)) - xi).max() < 1e-12
    assert np.abs(edges[-1] - edges[0]).max() > 1.0
    assert np.abs(edges[0] - side * np.eye(3)).max() > 1.0
    with runfile.RunFile(ref) as f:
        s = analysis.summarize(summary.rheology_record(f), t_from=1.0, n_blocks=4)
    assert s.eta_E is not None and "eta_E" in s.table()


def test_stress_is_continuous_through_the_remap():
    """The same suspension carried by the flow across t = PERIOD, where the lattice's basis
    is reset to its first one (a change of basis only): the stress of the configuration
    x(t) = D(t) x(0) (all spheres carried affinely) evaluated at t = PERIOD -+ 1e-7 differs
    by O(1e-7) relative (the configuration moves by 1e-7 L); so does the lattice of t = 0,
    the same lattice. Control: the configuration in the lattice of strain 0.01 later, not its
    own (its images 0.01 L away from where they belong), changes H by 2.2e-2 of its largest
    entry: more than 1e-2."""
    sc = squirmers.Scene(n=8, c=0.05, flow="planar-extension", Sq=0.0, seed=2, r_lub=3.0)
    sim = Simulation(sc)
    x0, e0 = sim.state.positions, sim.state.orientations
    ev = StressEvaluator(sc)

    def carried(t):
        return np.ascontiguousarray(x0 * np.array([math.exp(t), math.exp(-t), 1.0]))

    eta = 1e-7
    h_before = ev(carried(PERIOD - eta), e0, PERIOD - eta).mean()
    h_after = ev(carried(PERIOD + eta), e0, PERIOD + eta).mean()
    scale = np.abs(h_before).max()
    assert np.abs(h_after - h_before).max() < 1e-5 * scale
    # The lattice of t = 0 is the lattice of t = PERIOD (the box returns to itself).
    assert np.abs(ev(carried(PERIOD + eta), e0, 0.0).mean() - h_before).max() < 1e-5 * scale
    h_wrong = ev(carried(PERIOD + eta), e0, PERIOD + 0.01).mean()
    assert np.abs(h_wrong - h_before).max() > 1e-2 * scale


def test_scene_limits_in_the_box():
    """A periodic scene in planar extension is the Kraynik-Reinelt box; pair cutoffs must
    fit its narrowest lattice, 0.4724 L (refused above, naming the bound); still fluid
    (Sq = inf) keeps the plain cube."""
    sc = squirmers.Scene(n=64, c=0.1, flow="planar-extension")
    sc.validate()
    side = sc.side
    with pytest.raises(ValueError, match="r_lub"):
        squirmers.Scene(n=8, c=0.1, flow="planar-extension", r_lub=0.49 * squirmers.Scene(
            n=8, c=0.1).side).validate()
    assert _box(side).max_cutoff == pytest.approx(0.4724 * side, rel=2e-4)
    still = Simulation(squirmers.Scene(n=8, c=0.05, flow="planar-extension", r_lub=3.0,
                                       Sq=math.inf))
    assert still.state.offset == 0.0


def _mixed(chi):
    return np.array([[0.0, 1.0, 0.0], [chi, 0.0, 0.0], [0.0, 0.0, 0.0]])


def _expm(g, t, terms=60):
    out, term = np.eye(3), np.eye(3)
    for k in range(1, terms):
        term = term @ g * (t / k)
        out = out + term
    return out


@pytest.mark.parametrize("chi", [0.5, -0.5])
def test_mixed_flow_one_sphere_in_the_box_and_unbounded(chi):
    """The mixed flow u = (y, chi x, 0): an inert sphere has U* = 0, turns at
    Omega_inf = -(1 - chi)/2 z and carries the stresslet (20pi/3) E_inf (unbounded: exact to
    rounding, 1e-12 of 20pi/3), i.e. eta_E = 1 + 2.5c along the stretching axis. In the generalised Kraynik-Reinelt box (side 12) it is carried
    as x(t) = e^{Gamma t} x0 (series, 60 terms) and kept in the cell, an image of the exact
    position to AB4's error (dt = 1e-3 on rates <= 1 over t = 3 with |x| <= e^{0.71*3} 7, or
    over t = 6 of the closed orbit, |x| < 7, where chi < 0: 1e-8), and where chi > 0 it is
    wrapped at the remaps (where chi < 0 the cell turns with it and it stays inside). Control: simple shear's stresslet (chi = 0) differs by (20pi/3) chi/2 off the
    diagonal."""
    g = _mixed(chi)
    x0 = [5.0, 2.0, 3.0]
    keys = dict(Sq=0.0, dt=1e-3, hydrodynamics="stokesian", flow="mixed", flow_parameter=chi)
    unb = squirmers.Scene(n=1, domain="unbounded", initial="explicit", positions=[x0],
                          orientations=[[1.0, 0.0, 0.0]], **keys)
    sim = Simulation(unb)
    U, W = sim.velocities()
    assert np.abs(U).max() < 1e-12 and np.abs(W).max() < 1e-12
    e_inf = 0.5 * (g + g.T)
    H = StressEvaluator(unb)(np.array([x0]), np.array([[0.0, 0.0, 1.0]])).mean()
    assert np.abs(H - 20 * math.pi / 3 * e_inf).max() < 1e-12 * 20 * math.pi / 3
    # In the principal axes, per unit stretching rate (1 + chi)/2: Einstein's 1 + 2.5c.
    assert abs(analysis.principal_rheology(H, g, 0.1).eta_E - 1.25) < 1e-12
    assert np.allclose(unb.to_core().forcing_gradient, g)
    shear = 20 * math.pi / 3 * 0.5 * (np.array(_mixed(0.0)) + np.array(_mixed(0.0)).T)
    assert np.abs(H - shear).max() > 0.9 * 20 * math.pi / 3 * abs(chi) / 2
    tr = sim.advance(1.0)
    angle = -(1 - chi) / 2 * tr.t[-1]  # e turns about z at Omega_inf
    assert np.abs(tr.orientations[-1, 0] - [math.cos(angle), math.sin(angle), 0.0]).max() < 1e-9
    side = 12.0
    box = _box(side, g)
    per = squirmers.Scene(n=1, c=4 * math.pi / 3 / side**3, domain="periodic", initial="explicit",
                          positions=[x0], orientations=[[1.0, 0.0, 0.0]], **keys)
    tr = Simulation(per).advance(3.0 if chi > 0 else 6.0, record_every=100)
    worst = max(np.abs(box.lattice_at(float(t)).minimum_image(x[0] - _expm(g, t) @ x0)).max()
                for t, x in zip(tr.t, tr.positions))
    assert worst < 1e-8
    moved = max(np.abs(x[0] - _expm(g, t) @ x0).max() for t, x in zip(tr.t, tr.positions))
    assert moved > 1.0 or chi < 0  # carried affinely it keeps its place in the cell (chi < 0)


def test_mixed_flow_suspension_starts_in_its_sheared_cell_and_runs_a_period():
    """Eight inert spheres at c = 0.05 in the box of chi = 0.5 (strain period
    ln((3 + sqrt5)/2)/sqrt(0.5) = 1.36): the random start is drawn in the sheared cell of
    t = 0 (no pair closer than initial_min_gap by minimum image), and the run passes a remap
    without an overlap, positions kept in the cell. Control: the cell at t = 0 is not a cube
    (its rows are not orthogonal)."""
    sc = squirmers.Scene(n=8, c=0.05, flow="mixed", flow_parameter=0.5, Sq=0.0, r_lub=3.0,
                         dt=1e-3, seed=4, initial_min_gap=0.2)
    sim = Simulation(sc)
    box = sc.to_core().make_domain()
    rows = np.array(box.lattice_at(0.0).rows)
    assert abs(rows[0] @ rows[1]) > 1.0
    x = sim.state.positions
    pairs = _core.box.find_pairs(box.lattice_at(0.0), np.ascontiguousarray(x), _core.box.NO_CUTOFF, False)
    assert np.min(pairs[3]) >= 2.2 - 1e-12
    tr = sim.advance(1.6, record_every=100)
    assert tr.t[-1] == pytest.approx(1.6) and np.min(tr.min_gap) > 0
    for t, xk in zip(tr.t, tr.positions):
        lattice = box.lattice_at(float(t))
        assert all(np.abs(np.array(lattice.wrap(xi)) - xi).max() < 1e-12 for xi in xk)


def test_flows_without_a_box_are_refused_and_keys_stay():
    """Uniaxial extension runs unbounded (a sphere's stresslet (20pi/3) diag(1, -1/2, -1/2))
    and is refused in a periodic box naming why; the mixed flow refuses chi = 0 and chi
    outside [-1, 1]; flow_parameter is written only for the mixed flow, so the texts (and
    campaign keys) of other scenes are unchanged."""
    unb = squirmers.Scene(n=1, domain="unbounded", initial="explicit", positions=[[1.0, 2, 3]],
                          orientations=[[1.0, 0, 0]], Sq=0.0, flow="uniaxial-extension")
    H = StressEvaluator(unb)(np.array([[1.0, 2, 3]]), np.array([[1.0, 0, 0]])).mean()
    assert np.abs(H - 20 * math.pi / 3 * np.diag([1.0, -0.5, -0.5])).max() < 1e-11
    with pytest.raises(ValueError, match="uniaxial-extension' needs domain 'unbounded'.*Kraynik"):
        squirmers.Scene(flow="uniaxial-extension").validate()
    with pytest.raises(ValueError, match="flow_parameter must lie in \\[-1, 1\\] without 0"):
        squirmers.Scene(flow="mixed", flow_parameter=0.0).validate()
    with pytest.raises(ValueError, match="initial must be random or explicit for flow = mixed"):
        Simulation(squirmers.Scene(n=8, c=0.05, flow="mixed", flow_parameter=0.5, r_lub=3.0,
                                   initial="lattice"))
    with pytest.raises(ValueError, match="flow_parameter must lie in \\[-1, 1\\], got 1.5"):
        squirmers.Scene(flow="mixed", flow_parameter=1.5).validate()
    text = scene_file.dumps(scene_file.loads("[scene]\nflow = \"planar-extension\"\n"))
    assert "flow_parameter" not in text
    mixed = scene_file.dumps(scene_file.loads("[scene]\nflow = \"mixed\"\nflow_parameter = 0.25\n"))
    assert "flow_parameter = 0.25" in mixed
    assert scene_file.loads(mixed).scene.flow_parameter == 0.25


def test_matrix_free_equals_dense_in_the_deformed_box():
    """The matrix-free Stokesian model (spectral Ewald on the lattice's own grid,
    docs/matrix_free.md) in the Kraynik-Reinelt box at t = 0.5 (a strained, turned cell):
    27 inert spheres at c = 0.1 after 500 dense steps; U* and Omega* of both solvers agree
    within the bound of docs/matrix_free.md, 4e-8 = 2 kappa(M) 2 ewald_tol at ewald_tol 1e-9,
    solver_tol 1e-11 (measured 6e-10, 1.5e-9). Control: the lubrication model (no far
    field) differs by more than 1e-2."""
    def scene(**kw):
        return squirmers.Scene(n=27, c=0.1, flow="planar-extension", Sq=0.0, seed=3, r_lub=3.0,
                               solver_tol=1e-11, ewald_tol=1e-9, dt=1e-3, **kw)

    dense = Simulation(scene(solver="dense"))
    dense.advance(0.5)
    st = dense.state
    U0, W0 = dense.velocities()
    for kw, lo, hi in ((dict(solver="matrix-free"), 0.0, 4e-8),
                       (dict(hydrodynamics="lubrication"), 1e-2, math.inf)):
        other = Simulation(scene(**kw))
        other.set_state(st.positions, st.orientations, st.t)
        U1, W1 = other.velocities()
        err = max(np.abs(U1 - U0).max() / np.abs(U0).max(), np.abs(W1 - W0).max() / np.abs(W0).max())
        assert lo < err < hi, (kw, err)
