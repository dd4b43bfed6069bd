"""The squirmer pair database (docs/pairdb.md): the reduction to 22 functions against direct
two-squirmer BEM solves, the hand-overs, the far field, the shipped file and its errors."""

import json
from pathlib import Path

import h5py
import numpy as np
import pytest

from pairdb_oracle import LIMITS, OracleTable
from squirmers import _core, bem, pairdb

RESULTS = Path(__file__).resolve().parents[1] / "benchmarks" / "results" / "pairdb_accuracy.json"


def _random_unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def _direct(s, level, d, e1, e2, B1, B2):
    """Both spheres squirming at once (no superposition): BEM with both slips."""
    pair = bem.TwoSpheres(s, level=level, direction=d, centre1=(0.3, -0.2, 0.1))
    u1 = pair.squirmer_slip(0, e1, B1, B2)
    u2 = pair.squirmer_slip(1, e2, B1, B2)
    return pair, pair.solve(u1, u2)


def _compare(db, pair, res, e1, e2, B1, B2):
    """Worst error of db.pair over F, L, S of both spheres, relative to the largest
    component of that moment."""
    got = db.pair(pair.centres[0], pair.centres[1], e1, e2, B1, B2)
    worst = 0.0
    for alpha in range(2):
        ref = (res[alpha].force, res[alpha].torque, res[alpha].stresslet)
        for g, r in zip(got[alpha], ref):
            worst = max(worst, np.max(np.abs(g - r)) / np.max(np.abs(r)))
    return worst


# Level 4 (3 s a node) is the coarsest level bem accepts at eps = 0.1 (required_level);
# gaps below 0.1 are tested against the shipped file (level 6) further down.
COARSE = dict(level=4, points=4, eps_min=0.1, eps_max=0.8, contact_eps_min=None)


@pytest.fixture(scope="module")
def coarse_db(tmp_path_factory):
    out = tmp_path_factory.mktemp("pairdb") / "coarse.h5"
    with open(out.with_suffix(".log"), "w") as log:
        return pairdb.build(out, **COARSE, log=log)


@pytest.fixture(scope="module")
def shipped():
    return pairdb.load()


# Tolerances: the reduction of squirming.md §1 assumes rotational symmetry about d, which
# the icosahedral mesh has only to the discretisation error, so the direct solve (random d,
# e1, e2) and the database (functions from e = d, e ⊥ d in the mesh's own frame) differ by
# at most about that error: docs/bem.md measures the level-4 two-sphere error as ≤ 1.2e-4
# for eps ≥ 0.1; x 3 for the slower convergence of the squirming problems (docs/bem.md:
# squirming L6-L8 differences up to 5x the rigid ones near contact, equal beyond 0.1).
@pytest.mark.parametrize("k, tol", [(0, 3.6e-4), (3, 3.6e-4)])  # eps = 0.1, 0.8
def test_pair_equals_direct_two_squirmer_solve_at_nodes(coarse_db, k, tol):
    # A wrong sign, index, basis tensor or d of the second squirmer gives O(1) errors.
    rng = np.random.default_rng(k)
    s = 2.0 + coarse_db.eps[k]
    d, e1, e2 = _random_unit(rng), _random_unit(rng), _random_unit(rng)
    B1, B2 = 1.0, rng.uniform(-3, 3)
    pair, res = _direct(s, 4, d, e1, e2, B1, B2)
    err = _compare(coarse_db, pair, res, e1, e2, B1, B2)
    print(f"pair vs direct level-4 solve at node eps = {s - 2:.3g}: {err:.2e} (tol {tol:.1e})")
    assert err < tol


@pytest.mark.validation  # one level-6 pair solve: 40 s wall on the shared 2-core machine
def test_pair_off_node_near_contact_against_shipped_file(shipped):
    # eps = 0.03, between the grid nodes 0.0231 and 0.0305, with random d, e1, e2: a direct
    # level-6 solve (the shipped file's BEM level) of both squirmers at once. Its own error
    # D: the level-6 BEM's departure from the shipped values at those two nodes (the file's
    # bem_values), at most 3.55e-4 there (XS1_2 at 0.023; the level-6 error falls with eps).
    level = int(shipped.attrs["level"])
    nodes = np.searchsorted(shipped.data["bem_eps"], 0.03) + np.array([-1, 0])
    bem_eps, bem_values = shipped.data["bem_eps"], shipped.data["bem_values"]
    ref = shipped.functions(2.0 + bem_eps[nodes])
    ref = np.stack([ref[n] for n in pairdb.NAMES], axis=1)
    D = np.max(np.abs(bem_values[nodes] - ref) / np.maximum(np.abs(ref), 1.0))
    rng = np.random.default_rng(7)
    d, e1, e2 = _random_unit(rng), _random_unit(rng), _random_unit(rng)
    pair, res = _direct(2.03, level, d, e1, e2, 1.0, -1.5)
    # (i) Superposition and reduction, level for level: the pair from the 22 functions of
    # the file's own level-6 solves (splined between the nodes) against the direct level-6
    # solve. What is left is the mesh's departure from rotational symmetry about d, which the
    # reduction assumes: of the order of the level's discretisation error, so D bounds it
    # (measured 4.2e-5). Negative control: the two orientations swapped (a wrong index of
    # the second squirmer) misses by far more.
    level6 = _core.pairdb.PairTable.from_nodes(np.ascontiguousarray(bem_eps),
                                               np.ascontiguousarray(bem_values))
    symmetry = _compare(level6, pair, res, e1, e2, 1.0, -1.5)
    swapped = _compare(level6, pair, res, e2, e1, 1.0, -1.5)
    assert symmetry < D
    assert swapped > 10 * D
    # (ii) The shipped table: shipped - direct = (shipped - level-6 functions) + (i), the first
    # at most the stated accuracy of the table A (docs/pairdb.md: 2e-4 for X, 1e-4 for Y;
    # the moments mix both) plus the level-6 error D.
    A = 2e-4
    err = _compare(shipped, pair, res, e1, e2, 1.0, -1.5)
    tol = A + D + symmetry
    print(f"pair vs direct level-{level} solve at eps = 0.03: {err:.2e} (tolerance {tol:.2e}: "
          f"table {A:.1e} + level-6 error {D:.2e} + symmetry {symmetry:.2e}); swapped "
          f"orientations {swapped:.2e}")
    assert err < tol


def test_shipped_nodes_recomputed_at_coarse_level(shipped):
    # Recompute a shipped node at level 4 (allowed for eps >= 0.1). The refinement study
    # measured |X_L4 - X_shipped| / max(|X|, 1) <= coarse_vs_shipped_worst at these nodes;
    # level 4 is deterministic, so that measured difference x 1.5 (rounding margin for
    # nothing but the 2-digit print) is the bound.
    acc = json.loads(RESULTS.read_text())
    tol = 1.5 * acc["coarse_vs_shipped_worst_rel"]
    k = int(np.argmin(np.abs(shipped.eps - 1.0)))
    f = bem.TwoSpheres(2.0 + shipped.eps[k], level=4).squirming_functions()
    for j, name in enumerate(pairdb.NAMES):
        ref = shipped.values[k, j]
        assert abs(f[name] - ref) / max(abs(ref), 1.0) < tol, name


def test_cpp_table_equals_the_python_oracle(shipped):
    # The C++ table (spline second derivatives, log slope, tails, evaluation, moments)
    # against an independent build from the same nodes with scipy's not-a-knot spline
    # (tests/pairdb_oracle.py). The second derivatives solve a 25 x 25 system with entries
    # of size ≤ 60 / h² ≈ 6e3 and condition ≈ 10: 1e-9 absolute bounds rounding; values ≤ 60
    # are then reproduced to 1e-12. A wrong end condition (natural instead of not-a-knot)
    # moves the end second derivatives by O(1).
    o = OracleTable(shipped.eps, shipped.values)
    for key, want in o.arrays().items():
        np.testing.assert_allclose(shipped.arrays()[key], want, rtol=1e-12, atol=1e-9,
                                   err_msg=key)
    t = shipped.table
    r = 2.0 + np.concatenate([shipped.eps[0] * np.array([0.3, 0.9]),
                              np.geomspace(shipped.eps[0], shipped.eps[-1], 37),
                              shipped.eps[-1] * np.array([1.1, 5.0, 100.0])])
    np.testing.assert_allclose(t.values(r), o.functions(r), rtol=1e-12, atol=1e-11)
    rng = np.random.default_rng(3)
    x1, x2 = rng.normal(size=3), rng.normal(size=3) * 2
    e1, e2 = _random_unit(rng), _random_unit(rng)
    a = o.pair(x1, x2, e1, e2, 1.0, 0.7)
    b = shipped.pair(x1, x2, e1, e2, 1.0, 0.7)
    for p, q in zip(a, b):
        for u, v in zip(p, q):
            np.testing.assert_allclose(u, v, rtol=1e-12, atol=1e-11)
    # The negative control: the natural spline (M = 0 at the ends) differs visibly.
    natural = OracleTable(shipped.eps, shipped.values)
    from scipy.interpolate import CubicSpline
    nat = CubicSpline(np.log(shipped.eps), shipped.values, axis=0, bc_type="natural")
    natural.second = nat(np.log(shipped.eps), 2)
    assert np.max(np.abs(natural.second - o.second)) > 1e-3


@pytest.mark.parametrize("which", ["low", "high"])
def test_hand_overs_are_continuous(shipped, which):
    # Value jump across eps_min (lubrication form) and eps_max (tail): both forms pass
    # through the end node, so the jump over a step of 1e-9 in eps is the slope × 1e-9
    # (slopes ≤ 50 per unit ln eps): 1e-6 bounds it.
    e = shipped.eps[0] if which == "low" else shipped.eps[-1]
    lo = shipped.functions(2.0 + e * (1 - 1e-9))
    hi = shipped.functions(2.0 + e * (1 + 1e-9))
    for name in pairdb.NAMES:
        assert abs(lo[name] - hi[name]) < 1e-6, name


def test_near_contact_follows_lubrication_slope(shipped):
    # Below the smallest node (1.2e-8) the slope -dX/d ln eps is the one of the two smallest
    # nodes, exactly; there it is the squirming.md §2 limit (pairdb.LUBRICATION) up to the
    # approach ~ C eps ln(1/eps): C ≤ 30 for the exact X functions (cpp test
    # NearContactLogSlopes), |c| ≤ 20 in the Y forms' c eps ln(1/eps) (results/
    # pairdb_near_contact_forms.txt): ≤ 30 × 1.3e-8 × 18 = 7e-6, so 1e-5.
    e0 = shipped.eps[0]
    f1, f2 = shipped.functions(2.0 + e0 / 2), shipped.functions(2.0 + e0 / 4)
    for j, name in enumerate(pairdb.NAMES):
        slope = (f2[name] - f1[name]) / np.log(2.0)
        assert slope == pytest.approx(shipped.lubrication[j], rel=1e-9, abs=1e-9), name
        assert abs(shipped.lubrication[j] - pairdb.LUBRICATION[name]) < 1e-5, name
    # Negative control: the slopes of the BEM grid's two smallest nodes (eps = 0.01), the old
    # continuation, are 3-15 % off the limits (docs/pairdb.md).
    old = _core.pairdb.PairTable.from_nodes(shipped.data["bem_eps"], shipped.data["bem_values"])
    lub = np.array(old.arrays()["lubrication"])
    assert np.max(np.abs(lub - [pairdb.LUBRICATION[n] for n in pairdb.NAMES])) > 0.1


def test_far_field_solitary_limits_and_faxen(shipped):
    # r -> ∞: solitary limits of squirming.md §1 (4π for X^F1_1, Y^F1_1, X^S2_1, Y^S2_1,
    # Z^S2_1, 0 otherwise). At r = 1e4 the tail c r^-p is below |c| 1e-4 ≤ 1e-2 (|c| ≤ 100
    # with p ≥ 1), and r = 1e6 shrinks it 100x: the deviation must fall at least 50x.
    f4, f6 = shipped.functions(1e4), shipped.functions(1e6)
    for name in pairdb.NAMES:
        lim = LIMITS[name]
        assert abs(f4[name] - lim) < 1e-2, name
        assert abs(f6[name] - lim) <= abs(f4[name] - lim) / 50 + 1e-15, name
    # Held squirmer = Stokeslet of strength -4πμaB1 e on the fluid: Faxén on the partner
    # gives X^F1_2 ≈ -6π/r, Y^F1_2 ≈ -3π/r. The BEM at r = 6 deviates by 3 % and 6 %;
    # the corrections are O(r^-2) relative, so at the last node (r = 10) ≤ 3 % (x 2 margin
    # on 6 % x 0.36).
    r = 2.0 + shipped.eps[-1]
    f = shipped.functions(r)
    assert f["XF1_2"] == pytest.approx(-6 * np.pi / r, rel=0.03)
    assert f["YF1_2"] == pytest.approx(-3 * np.pi / r, rel=0.05)
    # Beyond the grid (r = 20, the tail): Faxén with the source dipole, the Laplacian term and
    # one reflection, X^F1_2 = -6π/r - (11π/2)/r^3 + O(r^-4) (docs/pairdb.md). Its O(r^-4)
    # rest was 1.3e-3 at r = 10 (BEM), so ≤ 1e-4 at r = 20; the tail's own error against
    # BEM solves at r = 14, 20 is ≤ 6.4e-4 (results file): 1e-3 in all.
    r = 20.0
    assert shipped.functions(r)["XF1_2"] == pytest.approx(
        -6 * np.pi / r - 5.5 * np.pi / r**3, abs=1e-3)


class _Stop(Exception):
    """The stop of a build (a Ctrl-C or kill between two solves)."""


class _StopAfter:
    """A build log that stops the build once it reports solve `k` (written to the file)."""

    def __init__(self, k, points):
        self.mark = f"[{k}/{points}]"

    def write(self, text):
        if self.mark in text:
            raise _Stop(text)

    def flush(self):
        pass


def test_stopped_build_resumes_bit_for_bit_without_redoing_solves(coarse_db, tmp_path,
                                                                    monkeypatch, capsys):
    # The BEM solves are counted where the build makes them (bem.TwoSpheres); the build is
    # stopped after 2 of its 4 solves (build order: nodes 0, 2, then 1, 3), then resumed from
    # the command line. The finished file must equal coarse_db, built in one go with the same
    # options, in every dataset bit for bit, and the resume must solve only nodes 1 and 3.
    solved, real = [], bem.TwoSpheres
    monkeypatch.setattr(bem, "TwoSpheres", lambda s, **kw: solved.append(s) or real(s, **kw))
    grid = pairdb.grid(COARSE["eps_min"], COARSE["eps_max"], COARSE["points"])
    out = tmp_path / "stopped.h5"
    with pytest.raises(_Stop):
        pairdb.build(out, **COARSE, log=_StopAfter(2, COARSE["points"]))
    assert solved == list(2.0 + grid[[0, 2]])  # the counting sees the solves
    with h5py.File(out, "r") as f:  # the stopped file holds them (and only them)
        assert (f.attrs["complete"], f.attrs["nodes_done"]) == (0, 2)
        np.testing.assert_array_equal(f["bem_eps"][()], grid[[0, 2]])
    solved.clear()
    assert pairdb.main(["build", "--out", str(out), "--level", "4", "--points", "4",
                        "--eps-min", "0.1", "--eps-max", "0.8", "--no-contact", "--resume"]) == 0
    assert solved == list(2.0 + grid[[1, 3]])
    report = capsys.readouterr().out  # the resume's log counts on from the stopped build's
    assert "level 4 [3/4] eps = 0.2 " in report and "[1/4]" not in report
    with h5py.File(out, "r") as f, h5py.File(coarse_db.path, "r") as g:
        assert sorted(f) == sorted(g)
        for k in g:
            assert f[k][()].tobytes() == g[k][()].tobytes(), k
        assert (f.attrs["complete"], f.attrs["nodes_done"]) == (1, 4)
        assert f.attrs["resumed"].startswith("2 grid and 0 level-8 solves from the run of ")
    # A resume with other options, or of no file, is refused before any solve.
    solved.clear()
    with pytest.raises(ValueError, match=r"built with \(level, points, eps_min, eps_max\) = "
                                         r"\(4, 4, 0.1, 0.8\), not \(4, 5, 0.1, 0.8\)"):
        pairdb.build(out, **{**COARSE, "points": 5}, resume=True)
    with pytest.raises(ValueError, match="no such file, nothing to resume"):
        pairdb.build(tmp_path / "none.h5", **COARSE, resume=True)
    with pytest.raises(ValueError, match="resume and reuse exclude each other"):
        pairdb.build(out, **COARSE, resume=True, reuse=coarse_db.path)
    assert solved == []


def test_missing_corrupt_incompatible_files(tmp_path):
    with pytest.raises(pairdb.PairDatabaseError, match="not found.*pairdb build --out"):
        pairdb.load(tmp_path / "nope.h5")
    bad = tmp_path / "bad.h5"
    bad.write_bytes(b"not an hdf5 file")
    with pytest.raises(ValueError, match="unreadable.*pairdb build --out"):
        pairdb.load(bad)
    old = tmp_path / "old.h5"
    with h5py.File(old, "w") as f:
        f.create_dataset("eps", data=np.geomspace(0.01, 8, 5))
        f.create_dataset("values", data=np.zeros((5, 22)))
        f.attrs["format_version"] = 0
        f.attrs["names"] = ",".join(pairdb.NAMES)
    with pytest.raises(ValueError, match="format 0.*pairdb build --out"):
        pairdb.load(old)
    with h5py.File(old, "a") as f:
        f.attrs["format_version"] = pairdb.FORMAT_VERSION
        f["values"][2, 3] = np.nan
    with pytest.raises(ValueError, match="corrupt"):
        pairdb.load(old)


def test_describe_prints_provenance(shipped, capsys):
    assert pairdb.main(["describe"]) == 0
    out = capsys.readouterr().out
    for key in ("git_commit", "level", "format_version", "interpolation", "wall_seconds"):
        assert key in out
    assert isinstance(_core.pairdb.NUM_FUNCTIONS, int)


def test_bad_input(tmp_path):
    with pytest.raises(ValueError, match="r must be"):
        pairdb.load().functions([2.5, 1.9])
    # A near-contact continuation needs grid nodes to fit to; refused before any BEM solve.
    with pytest.raises(ValueError, match="contact_eps_min needs at least 5 grid nodes"):
        pairdb.build(tmp_path / "x.h5", level=4, points=4, eps_min=0.1, eps_max=0.8)
    with pytest.raises(ValueError, match="contact_eps_min must be in"):
        pairdb.table_nodes(0.01, 8.0, 25, 0.02)
