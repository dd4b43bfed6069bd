"""Observables (model.md §7-8): the viscometric functions, error bars, the exact normalisation
of p(r) in the minimum-image cube, p'(theta), summaries of a short run, and the figures."""

import math

import numpy as np
import pytest

import squirmers
from squirmers import analysis
from squirmers.stress import Rheometer

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")


def test_rheology_formulas():
    H = np.array([[3.0, 12.0, 0.0], [8.0, 1.0, 0.0], [0.0, 0.0, -4.0]])
    r = analysis.rheology(H, 0.1)
    k = 3.0 / (4.0 * math.pi) * 0.1
    assert r.eta_xy == pytest.approx(1 + k * 12.0, abs=1e-15)
    assert r.eta_yx == pytest.approx(1 + k * 8.0, abs=1e-15)
    assert r.phi1 == pytest.approx(k * 2.0, abs=1e-15)
    assert r.phi2 == pytest.approx(k * 5.0, abs=1e-15)
    assert (r.H_sym, r.H_anti, r.N1, r.N2) == (10.0, 2.0, 2.0, 5.0)
    # Einstein: H_xy = 10 pi / 3 gives 1 + 2.5 c.
    assert analysis.rheology(np.diag([0, 0, 0]) + 10 * math.pi / 3 * np.array(
        [[0, 1, 0], [1, 0, 0], [0, 0, 0]]), 0.02).eta_xy == pytest.approx(1.05, abs=1e-15)


def test_block_average():
    # Block means of 0..15 in 4 blocks are 1.5, 5.5, 9.5, 13.5: std (ddof 1) = sqrt(80/3),
    # error = that / 2; the mean is 7.5. Exact arithmetic on small integers.
    m, e = analysis.block_average(np.arange(16.0), n_blocks=4)
    assert m == 7.5
    assert e == pytest.approx(math.sqrt(80.0 / 3.0) / 2.0, rel=1e-15)
    m, e = analysis.block_average(np.ones((10, 3)), n_blocks=5)
    np.testing.assert_array_equal(e, 0.0)
    with pytest.raises(ValueError, match="n_blocks"):
        analysis.block_average(np.ones(3), n_blocks=8)
    m, e = analysis.seed_average([1.0, 3.0])
    assert (m, e) == (2.0, 1.0)


def test_minimum_image_shell_volume_exact():
    # Gauss-Legendre over the kinks of the arc fraction (square-root behaviour where the
    # circle meets the square's sides) converges algebraically: 8e-8 relative measured at
    # the default 96 x 48 points, so 1e-6 (far below any histogram's counting error);
    # inside the inscribed ball the integrand is a polynomial: 1e-13.
    L = 10.0
    h = L / 2
    # Inside the inscribed ball: the plain shell. Up to the corner h sqrt 3: the whole cube.
    v = analysis.minimum_image_shell_volume([1.0, 0.0], [4.0, h * math.sqrt(3.0)], L)
    assert v[0] == pytest.approx(4 * math.pi / 3 * (64 - 1), rel=1e-13)
    assert v[1] == pytest.approx(L**3, rel=1e-6)
    # Between h and h sqrt 2 the ball pokes out through six caps of height r - h.
    r = 6.0
    cap = math.pi * (r - h) ** 2 * (3 * r - (r - h)) / 3
    want = 4 * math.pi / 3 * r**3 - 6 * cap
    assert analysis.minimum_image_shell_volume([0.0], [r], L)[0] == pytest.approx(want, rel=1e-6)


def test_pair_distribution_of_uniform_points_is_one():
    # Poisson points: p = counts / expected with expected counts >= 300 per bin here, so each
    # bin is within 5 standard deviations (5/sqrt(expected)) of 1, also beyond L/2 = 5.
    rng = np.random.default_rng(5)
    L = 10.0
    x = rng.uniform(0, L, size=(400, 40, 3))
    edges = np.array([0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 7.0])  # gaps: r = 2.5 ... 9 (corner 8.66)
    edges_g, p, counts = analysis.pair_distribution(x, L, np.zeros(400), edges)
    expected = counts / p
    assert np.all(expected > 300)
    assert np.all(np.abs(p - 1) < 5 / np.sqrt(expected))
    # The Lees-Edwards offset does not change the statistics of uniform points.
    _, p2, _ = analysis.pair_distribution(x, L, np.full(400, 3.3), edges)
    assert np.all(np.abs(p2 - 1) < 5 / np.sqrt(expected))


def test_orientation_distribution():
    rng = np.random.default_rng(2)
    e = rng.normal(size=(200000, 3))
    e /= np.linalg.norm(e, axis=1, keepdims=True)
    for axis in range(3):
        edges, p = analysis.orientation_distribution(e, axis, bins=9)
        expected = 200000 * 0.5 * (np.cos(edges[:-1]) - np.cos(edges[1:]))
        assert np.all(np.abs(p - 1) < 5 / np.sqrt(expected))
    # All along +x: everything in the first bin, p = 1 / ((1 - cos(pi/9)) / 2) there.
    _, p = analysis.orientation_distribution(np.tile([1.0, 0, 0], (10, 1)), 0, bins=9)
    assert p[0] == pytest.approx(2 / (1 - math.cos(math.pi / 9)), rel=1e-14)
    assert np.all(p[1:] == 0)
    with pytest.raises(ValueError, match="axis"):
        analysis.orientation_distribution(e, 3)


@pytest.fixture(scope="module")
def short_record():
    sc = squirmers.Scene(n=8, c=0.05, Sq=1.0, beta=5.0, G_bh=10.0, gravity=(-1.0, 0.0, 0.0),
                         J_sh=1e-2, seed=2, dt=2e-3)
    return Rheometer(sc).run(0.4, sample_every=2, state_every=5)


def test_summarize_short_run(short_record):
    summary = analysis.summarize(short_record, t_from=0.0)
    tab = summary.table()
    # The three contributions add up to the total in every component (the same samples,
    # summed in another order: 1e-12 of the size).
    for comp in ("xy", "yx", "N1", "N2"):
        parts = sum(tab[f"H_{comp}[{k}]"][0] for k in ("shearing", "squirming",
                                                         "bottom_heaviness"))
        assert parts == pytest.approx(tab[f"H_{comp}[total]"][0], abs=1e-12 * 100)
    assert tab["eta_xy"][0] == pytest.approx(
        1 + 3 / (4 * math.pi) * 0.05 * tab["H_xy[total]"][0], rel=1e-14)
    assert tab["min_gap"][0] == np.min(short_record.min_gap)
    # The typed fields are the table's entries.
    assert summary.H["squirming"]["anti"] == tab["H_anti[squirming]"]
    assert summary.U[2] == tab["U*_z"] and summary.eta_xy.mean == tab["eta_xy"].mean
    text = analysis.format_table(summary, "run")
    assert "eta_xy" in text and text.startswith("run")
    with pytest.raises(ValueError, match="samples"):
        analysis.summarize(short_record, t_from=10.0)


def test_figures(short_record):
    edges, p, _ = analysis.record_pair_distribution(short_record, t_from=0.0)
    figs = [
        analysis.plot_pair_distribution({"run": (edges, p)}),
        analysis.plot_orientation_distribution(
            {"run": analysis.orientation_distribution(short_record.orientations, 0)}, 0),
        analysis.plot_stress_contributions({"run": analysis.summarize(short_record, 0.0)}),
        analysis.plot_viscosity([0.05], [1.1], [0.01], {"Einstein": ([0, 0.1], [1, 1.25])}),
        analysis.plot_stress_series(short_record),
    ]
    for f in figs:
        assert len(f.axes) == 1 and f.axes[0].has_data()
    import matplotlib.pyplot as plt

    plt.close("all")
