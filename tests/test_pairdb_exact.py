"""The pair database down to contact (docs/pairdb.md): its axisymmetric functions against the
exact Stimson-Jeffery series (squirmers.bispherical), the BEM it was built from against the
same series, the Y near-contact forms against the BEM, two free squirmers on a common axis
in the engine against the exact solution, and a sample of the shipped nodes recomputed."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import squirmers
from squirmers import _core, bispherical, pairdb

RESULTS = Path(__file__).resolve().parents[1] / "benchmarks" / "results"
NAMES = list(pairdb.NAMES)


@pytest.fixture(scope="module")
def shipped():
    return pairdb.load()


@pytest.fixture(scope="module")
def old_table(shipped):
    """The table before exact contact: the level-6 BEM grid alone, continued below 0.01 with
    the log slope of its two smallest nodes (the negative control)."""
    return _core.pairdb.PairTable.from_nodes(shipped.data["bem_eps"], shipped.data["bem_values"])


def _rel(a, b):
    return np.abs(a - b) / np.maximum(1.0, np.abs(b))


def test_axial_functions_equal_the_exact_series_below_the_grid(shipped, old_table):
    # Nodes carry the exact values; between them the spline in ln eps carries a ln(1/eps) + b
    # exactly and errs only on the eps ln eps ... corrections, so its error falls like eps:
    # measured 9.1e-8 at eps = 0.0087, 6.7e-8 below 0.005, 2.5e-9 below 1e-4 (results/
    # pairdb_accuracy.txt). Below the smallest node (1.2e-8) the log slope of the two
    # smallest nodes is within 30 eps ln(1/eps) = 7e-6 of the exact one (cpp test
    # NearContactLogSlopes): 7e-6 x ln(1.2e-8 / 1e-9) = 1.7e-5 absolute on |X| > 100, 1.7e-7
    # relative.
    # The requirement (issue 14) is 1e-6 relative.
    eps = np.geomspace(1e-9, 0.0099, 61)
    got = shipped.functions(2.0 + eps)
    old = old_table.values(2.0 + eps)
    ref = bispherical.axial_pair_functions(eps)
    worst_new = max(_rel(got[n], ref[n]).max() for n in pairdb.AXIAL)
    worst_old = max(_rel(old[:, NAMES.index(n)], ref[n]).max() for n in pairdb.AXIAL)
    print(f"axial functions below the grid: shipped {worst_new:.1e}, old table {worst_old:.1e}")
    assert worst_new < 1e-6
    assert worst_old > 1e-2  # the extrapolated BEM log slope: 5 % at 1e-6 (issue 14)


def test_bem_grid_against_the_exact_series(shipped):
    # The level-6 BEM nodes the database was built from. The BEM states its error as the
    # level 6 - level 8 difference (results/pairdb_accuracy.json, per gap); the level-6 error
    # itself is that difference / (1 - rho) with rho = err(L8)/err(L6) = 0.32-0.36 measured
    # (results/pairdb_near_contact_forms.txt): 1 / (1 - 0.36) = 1.56, so 1.6 x the stated
    # difference of the nearest gap at or below. Negative control: the series cut to 5/xi0
    # modes (5e-3 off near contact, results/bispherical_convergence.txt) fails it.
    acc = json.loads((RESULTS / "pairdb_accuracy.json").read_text())["refinement_L6_L8_worst_rel"]
    bands = sorted((float(k.split("=")[1]), v) for k, v in acc.items())
    eps, bem = shipped.data["bem_eps"], shipped.data["bem_values"]
    ref = bispherical.axial_pair_functions(eps)
    for i, e in enumerate(eps):
        stated = [v for g, v in bands if g <= e * (1 + 1e-9)][-1]
        tol = 1.6 * stated
        for n in pairdb.AXIAL:
            assert _rel(bem[i, NAMES.index(n)], ref[n][i]) < tol, (n, e)
    few = bispherical.axial_pair_functions(eps[0], modes=int(5 / 0.1))
    assert max(_rel(bem[0, NAMES.index(n)], few[n]) for n in pairdb.AXIAL) > 1.6 * bands[0][1]


def test_y_near_contact_forms_join_the_grid_and_match_the_bem_below_it(shipped):
    # The forms are fitted to the Richardson values at the grid nodes eps ≤ NEAR_FIT_MAX; at
    # the grid's smallest node (0.01) the table switches from the form to that node: the
    # jump is the fit residual, ≤ 5.4e-7 measured (results/pairdb_near_contact_forms.txt;
    # the Richardson values are smooth to their error, 2.4e-6 on the X functions): 1e-5.
    # Below the grid the forms meet the independent level-8 solves at 0.005 ... 0.0076 to the
    # level-8 error, which the X functions measure as ≤ 5.8e-4 there (the Y functions
    # converge at the same orders, p = 3.6-4.7 against 3.8-4.0): 6e-4 allowed.
    coef = shipped.data["near_form"]
    e0 = shipped.data["bem_eps"][0]
    node = shipped.functions(2.0 + e0)
    form = pairdb.near_form(coef, [e0])[0]
    for r, n in enumerate(pairdb.TANGENTIAL):
        assert _rel(form[r], node[n]) < 1e-5, n
        assert coef[r][0] == pairdb.LUBRICATION[n]  # the log coefficient is the theory's
    r_eps, r_values = shipped.data["refined_bem_eps"], shipped.data["refined_bem_values"]
    below = r_eps < e0
    assert below.sum() == 3
    got = shipped.functions(2.0 + r_eps[below])
    for n in pairdb.TANGENTIAL:
        assert np.all(_rel(got[n], r_values[below, NAMES.index(n)]) < 6e-4), n
    # Negative control: the old continuation (local slope of the two smallest level-6
    # nodes) misses the level-8 solve at 0.005 by 1.1e-2 (results/pairdb_near_contact.txt).
    old = _core.pairdb.PairTable.from_nodes(shipped.data["bem_eps"], shipped.data["bem_values"])
    worst = max(_rel(old.values(2.0 + r_eps[below])[:, NAMES.index(n)],
                     r_values[below, NAMES.index(n)]).max() for n in pairdb.TANGENTIAL)
    assert worst > 6e-4


CONFIGURATIONS = {  # (orientation of squirmer 1, of squirmer 2), e_k = o_k d_k, d_k towards the other
    "tandem": (1, -1), "head-on": (1, 1), "back-to-back": (-1, -1)}


@pytest.mark.parametrize("gap", [1e-4, 1e-6])
@pytest.mark.parametrize("beta", [0.0, 5.0, -5.0])
@pytest.mark.parametrize("config", list(CONFIGURATIONS))
def test_free_squirmers_on_an_axis_engine_against_exact(shipped, old_table, gap, beta, config):
    # Still fluid (B1 = 1, B2 = beta), unbounded, no repulsion: with two particles the
    # pairwise model is the exact two-body resistance plus the database's squirming, a pure
    # axisymmetric problem on the common axis, solved here independently by the exact series
    # (held squirming forces and the two translations, force-free). Error budget of the
    # engine: U_1 + U_2 = (F_1 + F_2) / (6π X^A_sum), 6π X^A_sum = 12.2; F_1 + F_2 takes 4
    # axial functions (|X| ≤ 240) with weights ≤ 1 + 2|beta|/3 = 4.3, each from the spline
    # of exact nodes, off by ≤ 2.5e-9 relative below eps = 1e-4 (test above): ≤ 8.5e-7;
    # U_1 - U_2 is divided by 6π X^A_11 - X^A_12 ≥ 6π / (2 eps): negligible; exact()'s X^A
    # is off by ≤ 2.1e-10 (docs/resistance.md). The requirement (issue 14) is 1e-5 B1; head-on
    # and back-to-back pairs approach at only |U| ~ 1e-5 (the squeeze flow, U ∝ eps), so the
    # tolerance is 1e-5 min(B1, max|U|): 1e-5 absolute, and 1e-5 relative for slow pairs.
    # The old table misses it everywhere (tandem by 2-4e-3 B1, the slow pairs by 2-5 %).
    o1, o2 = CONFIGURATIONS[config]
    d = np.array([0.6, 0.0, 0.8])
    x = np.array([[0.3, -0.1, 0.2], [0.3, -0.1, 0.2]])
    x[1] += (2.0 + gap) * d
    e = np.array([o1 * d, -o2 * d])  # d_2 = -d
    sc = squirmers.Scene(n=2, domain="unbounded", Sq=math.inf, beta=beta, J_sq=0.0,  # no repulsion
                         initial="explicit", positions=x, orientations=e)
    r = np.linalg.norm(x[1] - x[0])
    gap_used = r - 2.0  # what the engine sees (x1 + (2 + gap) d rounds gap by ≤ 4e-16)
    exact = np.array(bispherical.free_axial_velocities(gap_used, (1.0, beta, o1),
                                                       (1.0, beta, o2)))
    tol = 1e-5 * min(1.0, np.abs(exact).max())
    for table, fails in ((shipped.table, False), (old_table, True)):
        U, _ = squirmers.Simulation(sc, table).velocities()
        along = U @ d
        err = np.abs(along - exact).max()
        perp = np.abs(U - np.outer(along, d)).max()
        print(f"{config} beta={beta} gap={gap}: {'old' if fails else 'new'} {err:.1e}")
        # On the axis nothing moves sideways, up to the rounding of a solve with condition
        # number X^A_11 / X^A_sum ≈ 1 / (2.6 eps) = 4e5 at eps = 1e-6: 1e-16 × 4e5 × |U| ≪ 1e-9.
        assert perp < 1e-9
        assert (err > tol) if fails else (err < tol)


def test_sample_of_the_shipped_nodes_recomputed(shipped):
    # Generated data that ships are recomputed from their sources: the axial values at every
    # 7th node by the exact series (the same code: rounding, 1e-12); the near-contact nodes
    # from the stored forms, and the forms refitted from the stored Richardson values (the
    # same least squares: rounding of an O(1)-conditioned 8 x 5 fit, 1e-9); the Richardson
    # values from the two stored BEM levels and the ratios measured again on the exact series.
    eps, values, source = shipped.eps, shipped.values, shipped.data["source"]
    k = np.arange(0, len(eps), 7)
    ref = bispherical.axial_pair_functions(eps[k])
    for n in pairdb.AXIAL:
        j = NAMES.index(n)
        assert np.all(source[k, j] == 2)
        np.testing.assert_allclose(values[k, j], ref[n], rtol=1e-12, atol=1e-12)
    tan = [NAMES.index(n) for n in pairdb.TANGENTIAL]
    near = np.flatnonzero(source[:, tan[0]] == 3)
    np.testing.assert_allclose(values[np.ix_(near, tan)],
                               pairdb.near_form(shipped.data["near_form"], eps[near]),
                               rtol=1e-12, atol=1e-12)
    g_eps, g6 = shipped.data["bem_eps"], shipped.data["bem_values"]
    r_eps, r8 = shipped.data["refined_bem_eps"], shipped.data["refined_bem_values"]
    on = np.isin(r_eps, g_eps)
    k6 = np.flatnonzero(np.isin(g_eps, r_eps))
    rho = np.median(pairdb.richardson_ratios(g_eps[k6], g6[k6], r8[on]), axis=1)
    # The ratio divides by the BEM errors, as small as 1e-6 |f| (|f| / |fine - exact| has a
    # per-node median up to 1.2e6): the series' rounding, 1e-15 and different between builds
    # (FMA contraction under -march=native), becomes 1.2e-9 in the ratio (2.8e-11 measured
    # between two machines).
    np.testing.assert_allclose(rho, shipped.data["richardson_ratio"], rtol=1.2e-9)
    rich = (r8[on] - rho[:, None] * g6[k6]) / (1 - rho[:, None])
    rows = np.flatnonzero(np.isin(eps, g_eps[k6]))
    np.testing.assert_allclose(values[np.ix_(rows, tan)], rich[:, tan], rtol=1e-12, atol=1e-12)
    fit = g_eps[k6] <= pairdb.NEAR_FIT_MAX
    np.testing.assert_allclose(pairdb.fit_near_form(g_eps[k6][fit], rich[fit]),
                               shipped.data["near_form"], rtol=1e-9, atol=1e-9)
    # Negative control: the forms fitted to the level-8 values without the Richardson step
    # differ by more than the rounding.
    plain = pairdb.fit_near_form(g_eps[k6][fit], r8[on][fit])
    assert np.abs(plain - shipped.data["near_form"]).max() > 1e-3
