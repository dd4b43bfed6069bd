"""The squirmer pair database (squirming.md §1–3): the 22 pair functions of the separation.

Layout of the table, in the gap eps = r - 2 (radius a = 1), nodes uniform in ln eps from
contact_eps_min (1.2e-8) to eps_max (8), docs/pairdb.md:
  node values: the 8 axisymmetric functions (AXIAL: X^F, X^S of both modes) from the
      exact Stimson-Jeffery series (squirmers.bispherical) at every node; the 14 others
      (TANGENTIAL: Y, Z) from the BEM on the grid eps_min = 0.01 ... eps_max: level 6, and
      up to RICHARDSON_MAX the Richardson extrapolation of levels 6 and 8 (the error ratio
      measured on the exact X functions); below eps_min from their near-contact forms
      (NEAR_FORM: a ln(1/eps) + b + ... + f eps^2), a the lubrication limit of squirming.md
      §2 (LUBRICATION), b ... f fitted to the Richardson values at the grid nodes up to
      NEAR_FIT_MAX. The dataset `source` says which, per node and function (SOURCES).
  between nodes: cubic spline (not-a-knot, C2) in x = ln eps. The near-contact forms are
      linear in x up to eps terms, so a spline in ln eps carries the logarithm exactly.
  eps < contact_eps_min : X = X(eps_0) + a ln(eps_0/eps), a the slope of the two smallest
      nodes (within 1e-6 of its limit there). Continuous by construction.
  eps > eps_max : X = X_inf + c r^-p + c2 r^-(p+2), X_inf the solitary limit (4π or 0,
      squirming.md §1), p the integer nearest the log-log slope of X - X_inf between the two
      largest nodes (the multipole order: 1 for the held squirmer's Stokeslet on its
      partner), c and c2 through the two largest nodes (continuous).
Units: F in μaB_n, torque and stresslet in μa²B_n.
"""

from __future__ import annotations

import argparse
import datetime
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

FORMAT_VERSION = 2
NAMES = (
    "XF1_1", "YF1_1", "YL1_1", "XS1_1", "YS1_1",
    "XF2_1", "YF2_1", "YL2_1", "XS2_1", "YS2_1", "ZS2_1",
    "XF1_2", "YF1_2", "YL1_2", "XS1_2", "YS1_2",
    "XF2_2", "YF2_2", "YL2_2", "XS2_2", "YS2_2", "ZS2_2",
)  # [α = 1 | α = 2], 11 each in the order of the engine's forcing::SquirmFn
_PI = np.pi
# Limits ε -> 0 of the log coefficients a of X ≈ a ln(1/eps) + c (squirming.md §2; Y^S corrected to
# (π/5, 4π/5) by the rigid-rotation argument, docs/bem.md finding 3). X^S on the partner:
# the gap pressure p gives both spheres the same stresslet -a∫p dd (x - c = ±a d, n = ±d),
# so X^S_2 carries the log of X^S_1 (3π; BEM slopes track X^S_1's, docs/pairdb.md); E_⊥⊥
# drives no squeeze flow: no log in Z^S2 on either sphere. Reported against the BEM slopes
# (benchmarks/pairdb_near_contact.py); the table extrapolates with the local slope.
LUBRICATION = {
    "XF1_1": 3 * _PI, "XF1_2": -3 * _PI, "YF1_1": _PI, "YF1_2": -_PI,
    "YL1_1": 8 * _PI / 5, "YL1_2": 2 * _PI / 5, "XS1_1": 3 * _PI, "XS1_2": 3 * _PI,
    "YS1_1": _PI / 5, "YS1_2": 4 * _PI / 5,
    "XF2_1": 4.5 * _PI, "XF2_2": -4.5 * _PI, "YF2_1": _PI, "YF2_2": -_PI,
    "YL2_1": 8 * _PI / 5, "YL2_2": 2 * _PI / 5, "XS2_1": 3 * _PI, "XS2_2": 3 * _PI,
    "YS2_1": _PI / 5, "YS2_2": 4 * _PI / 5, "ZS2_1": 0.0, "ZS2_2": 0.0,
}
INTERPOLATION = ("not-a-knot cubic spline in ln(eps) between the nodes; below the smallest "
                 "node X(eps_0) + a ln(eps_0/eps), a from the two smallest nodes; above eps_max "
                 "X_inf + c r^-p + c2 r^-(p+2) through the last two nodes, p integer")
#: The 8 functions of axisymmetric problems, exact at every node (squirmers.bispherical);
#: the other 14 (TANGENTIAL) come from the BEM and, below the grid, their near-contact forms.
AXIAL = ("XF1_1", "XS1_1", "XF2_1", "XS2_1", "XF1_2", "XS1_2", "XF2_2", "XS2_2")
TANGENTIAL = tuple(n for n in NAMES if n not in AXIAL)
#: Values of the dataset `source` (n, 22): where each node value comes from.
SOURCES = {0: "BEM at the grid level (attribute level; datasets bem_eps, bem_values)",
           2: "exact Stimson-Jeffery series (squirmers.bispherical.axial_pair_functions)",
           3: "near-contact form (dataset near_form)",
           4: "Richardson extrapolation of the BEM at the grid level and refined_level "
              "(datasets bem_values, refined_bem_values, richardson_ratio)"}
NEAR_FORM = "a ln(1/eps) + b + c eps ln(1/eps) + d eps + e eps^2 ln(1/eps) + f eps^2"
#: The finer BEM level, solved at the grid nodes up to RICHARDSON_MAX (and at three gaps below
#: the grid, for checks): there the TANGENTIAL values are the Richardson extrapolation of the
#: two levels (benchmarks/bem_levels.py), and those up to NEAR_FIT_MAX carry the fit of the
#: near-contact forms.
REFINED_LEVEL = 8
RICHARDSON_MAX = 1.2
NEAR_FIT_MAX = 0.075
CONTACT_EPS_MIN = 1e-8
SHIPPED = Path(__file__).with_name("data") / "pairdb.h5"
#: The table arrays the engine evaluates (PairDatabase.arrays(); a run file's
#: /parameters/pairdb), in the order of the C++ PairTable's constructor and content hash.
TABLE_ARRAYS = ("eps", "values", "second", "lubrication", "tail_c", "tail_c2", "tail_p",
                "limits")
REBUILD = ("python -m squirmers.pairdb build --out {path} (add --reuse OLD_FILE to keep the "
           "BEM solves of an earlier file, docs/pairdb.md \"Rebuild\")")


class PairDatabaseError(ValueError):
    """A missing, corrupt or incompatible pair-database file."""


class PairDatabaseNotFoundError(PairDatabaseError, FileNotFoundError):
    """A pair-database file that does not exist (a FileNotFoundError and a PairDatabaseError)."""


def grid(eps_min: float, eps_max: float, points: int) -> np.ndarray:
    """points gaps uniform in ln eps from eps_min to eps_max."""
    if not (0 < eps_min < eps_max) or points < 4:
        raise ValueError("need 0 < eps_min < eps_max and points >= 4")
    return np.exp(np.linspace(np.log(eps_min), np.log(eps_max), int(points)))


def build_order(n: int) -> list[int]:
    """Even nodes first (a coarse grid over the whole range), then the odd ones: a build
    stopped half-way still covers every separation."""
    return list(range(0, n, 2)) + list(range(1, n, 2))


def _git_commit() -> str:
    """HEAD of the checkout the build runs in (the working directory), else "unknown"."""
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def refined_bem_gaps(eps_min: float = 0.01, eps_max: float = 8.0, points: int = 25) -> np.ndarray:
    """The gaps of the level-REFINED_LEVEL solves: bem.MIN_GAP and the two nodes of the
    ln-eps grid below eps_min (checks of the near-contact forms), and the grid's nodes up to
    RICHARDSON_MAX."""
    from . import bem

    g = grid(eps_min, eps_max, points)
    h = np.log(g[1] / g[0])
    below = eps_min * np.exp(-h * np.array([2.0, 1.0]))
    return np.concatenate([[bem.MIN_GAP], below[below > bem.MIN_GAP], g[g <= RICHARDSON_MAX]])


def _near_basis(eps) -> np.ndarray:
    """(m, 6): the functions of NEAR_FORM, L = ln(1/eps): L, 1, eps L, eps, eps^2 L, eps^2."""
    eps = np.asarray(eps, float)
    L = np.log(1.0 / eps)
    return np.array([L, np.ones_like(eps), eps * L, eps, eps**2 * L, eps**2]).T


def fit_near_form(eps, values, names=TANGENTIAL) -> np.ndarray:
    """Near-contact forms of the functions `names`: (len(names), 6) rows (a, b, c, d, e, f) of
    NEAR_FORM, a = LUBRICATION (squirming.md §2, corrected Y^S), the other five by least
    squares to the values (m, 22) at the gaps eps (m,), m >= 5."""
    basis = _near_basis(eps)
    values = np.asarray(values, float)
    rows = []
    for name in names:
        a = LUBRICATION[name]
        y = values[:, NAMES.index(name)] - a * basis[:, 0]
        rows.append(np.concatenate([[a], np.linalg.lstsq(basis[:, 1:], y, rcond=None)[0]]))
    return np.array(rows)


def near_form(coefficients, eps) -> np.ndarray:
    """The functions (m, k) at gaps eps (m,) from k rows of fit_near_form."""
    return _near_basis(eps) @ np.asarray(coefficients, float).T


def richardson_ratios(eps, coarse, fine) -> np.ndarray:
    """The BEM's error ratio (fine − exact)/(coarse − exact) of the AXIAL functions at the
    gaps eps (m,), from their exact values: (m, 8). coarse, fine: (m, 22) at the two levels."""
    from . import bispherical

    exact = bispherical.axial_pair_functions(np.asarray(eps, float))
    cols = [NAMES.index(n) for n in AXIAL]
    ex = np.array([exact[n] for n in AXIAL]).T
    return (np.asarray(fine)[:, cols] - ex) / (np.asarray(coarse)[:, cols] - ex)


def table_nodes(eps_min: float, eps_max: float, points: int, contact_eps_min) -> np.ndarray:
    """The grid, continued below eps_min with its own step in ln eps down to
    contact_eps_min (None: the grid alone)."""
    g = grid(eps_min, eps_max, points)
    if contact_eps_min is None:
        return g
    if not 0 < contact_eps_min < eps_min:
        raise ValueError(f"contact_eps_min must be in (0, eps_min = {eps_min}), got "
                         f"{contact_eps_min}")
    h = np.log(g[1] / g[0])
    k = int(np.floor(np.log(eps_min / contact_eps_min) / h + 1e-9))
    return np.concatenate([eps_min * np.exp(-h * np.arange(k, 0, -1)), g])


def _read_reuse(path, nodes, level):
    """The BEM solves of an earlier database file: grid values (n, 22) at `nodes`, the
    refined solves (eps, values) or None, and its attributes. A format-1 file holds the
    grid as eps/values."""
    import h5py

    with h5py.File(path, "r") as f:
        attrs = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
        key = "bem_" if "bem_eps" in f else ""
        eps, values = f[f"{key}eps"][()], f[f"{key}values"][()]
        refined = ((f["refined_bem_eps"][()], f["refined_bem_values"][()])
                   if "refined_bem_eps" in f else None)
    if int(attrs.get("level", -1)) != level or len(eps) != len(nodes) or not np.allclose(
            eps, nodes, rtol=1e-12, atol=0):
        raise ValueError(f"{path}: its BEM grid (level {attrs.get('level')}, {len(eps)} nodes "
                         f"{eps[0]:.4g} ... {eps[-1]:.4g}) is not the one asked for (level "
                         f"{level}, {len(nodes)} nodes {nodes[0]:.4g} ... {nodes[-1]:.4g})")
    return values, refined, attrs


def _write(path, datasets, meta):
    """Write the database file: into a temporary file beside it, then renamed over it, so a
    build stopped at any moment leaves its last complete checkpoint (resume)."""
    import h5py

    path = Path(path)
    tmp = path.with_name(path.name + ".part")
    with h5py.File(tmp, "w") as f:
        for k, v in datasets.items():
            f.create_dataset(k, data=v)
        f.attrs["names"] = ",".join(NAMES)
        f["near_form"].attrs["names"] = ",".join(TANGENTIAL)
        f["near_form"].attrs["columns"] = "a, b, c, d, e, f of " + NEAR_FORM
        for k, v in meta.items():
            f.attrs[k] = v
    os.replace(tmp, path)


def _assemble(nodes, grid_nodes, bem_values, refined, contact):
    """Table node values (n, 22), their sources (n, 22, SOURCES), the near-contact form rows
    (14, 6) and the Richardson ratios (k,) at the refined grid nodes, from the grid BEM
    values, the refined solves (eps, values) or None, and the exact series."""
    from . import bispherical

    values = np.zeros((len(nodes), len(NAMES)))
    source = np.zeros(values.shape, dtype=np.int8)
    on_grid = np.isin(nodes, grid_nodes)
    values[on_grid], source[on_grid] = bem_values, 0
    tan = [NAMES.index(n) for n in TANGENTIAL]
    coefficients, ratios = np.zeros((len(TANGENTIAL), 6)), np.zeros(0)
    if refined is not None:
        r_eps, r_values = refined
        k = np.array([np.flatnonzero(np.isclose(grid_nodes, e, rtol=1e-12, atol=0))[0]
                      for e in r_eps if np.any(np.isclose(grid_nodes, e, rtol=1e-12, atol=0))])
        on = np.isin(r_eps, grid_nodes[k])
        coarse, fine = bem_values[k], r_values[on]
        # The level pair's error ratio, measured on the exact functions at each node (their
        # median; spread over the 8 in benchmarks/results/pairdb_richardson.txt), applied to
        # the others: X_R = (X_fine − ρ X_coarse)/(1 − ρ).
        ratios = np.median(richardson_ratios(grid_nodes[k], coarse, fine), axis=1)
        rich = (fine - ratios[:, None] * coarse) / (1.0 - ratios[:, None])
        rows = np.flatnonzero(on_grid)[k]
        values[np.ix_(rows, tan)], source[np.ix_(rows, tan)] = rich[:, tan], 4
        if contact is not None:
            fit = grid_nodes[k] <= NEAR_FIT_MAX
            if fit.sum() < 5:
                raise ValueError(f"the refined BEM solves cover {int(fit.sum())} grid nodes "
                                 f"eps <= NEAR_FIT_MAX = {NEAR_FIT_MAX}; the near-contact fit "
                                 "needs 5 (benchmarks/bem_levels.py)")
            coefficients = fit_near_form(grid_nodes[k][fit], rich[fit])
    if contact is not None:
        below = ~on_grid
        values[np.ix_(below, tan)] = near_form(coefficients, nodes[below])
        source[np.ix_(below, tan)] = 3
    exact = bispherical.axial_pair_functions(nodes)
    for n in AXIAL:
        values[:, NAMES.index(n)], source[:, NAMES.index(n)] = exact[n], 2
    return values, source, coefficients, ratios


def _read_refined(path):
    """(eps, values, attrs) of a JSON file of benchmarks/bem_levels.py at REFINED_LEVEL."""
    import json

    data = json.loads(Path(path).read_text())
    if data["names"] != list(NAMES) or int(data["level"]) != REFINED_LEVEL:
        raise ValueError(f"{path}: not level-{REFINED_LEVEL} solves of the 22 NAMES")
    return np.array(data["eps"]), np.array(data["values"]), data


def solves_at(targets, eps, values, what):
    """{i: values[j]} for the solves eps[j] at the gaps targets[i] (to 1e-12 relative), as
    solve_missing takes them; ValueError naming `what` if a solve lies at none of them."""
    out = {}
    for e, v in zip(eps, values):
        i = np.flatnonzero(np.isclose(targets, e, rtol=1e-12, atol=0))
        if len(i) == 0:
            raise ValueError(f"{what}: its solve at eps = {e:.6g} is not at a gap of this build")
        out[int(i[0])] = np.asarray(v, float)
    return out


def _read_stopped(path, options, grid_nodes, gaps):
    """The BEM solves of an earlier run of this build that wrote `path` (stopped or finished):
    {grid index: (22,) values}, {index in gaps: values} ({} when gaps is None) and its
    attributes. ValueError if there is no such file or its options (level, points, eps_min,
    eps_max) differ."""
    import h5py

    if not Path(path).is_file():
        raise ValueError(f"{path}: no such file, nothing to resume")
    with h5py.File(path, "r") as f:
        attrs = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
        grid_solves = f["bem_eps"][()], f["bem_values"][()]
        refined = ((f["refined_bem_eps"][()], f["refined_bem_values"][()])
                   if "refined_bem_eps" in f else ((), ()))
    have = tuple(attrs.get(k) for k in ("level", "grid_points", "grid_eps_min", "grid_eps_max"))
    if have != tuple(options):
        raise ValueError(f"{path}: built with (level, points, eps_min, eps_max) = {have}, not "
                         f"{tuple(options)}; resume it with its own options")
    return (solves_at(grid_nodes, *grid_solves, path),
            {} if gaps is None else solves_at(gaps, *refined, path), attrs)


def solve_missing(gaps, level, order, done, checkpoint, log):
    """The BEM solves of the 22 functions (NAMES) at gaps[i] for i in order, skipping those
    in done ({i: (22,) values}, filled in); checkpoint(i, seconds of the solve) after each,
    so that a stopped build keeps them and its resume (done from the checkpoint) does only
    the others (build; benchmarks/bem_levels.py)."""
    from . import bem

    for i in (i for i in order if i not in done):
        t = time.time()
        f = bem.TwoSpheres(2.0 + gaps[i], level=level).squirming_functions()
        done[i] = np.array([f[n] for n in NAMES])
        checkpoint(i, time.time() - t)
        print(f"level {level} [{len(done)}/{len(gaps)}] eps = {gaps[i]:.5g}  "
              f"{time.time() - t:.1f} s", file=log, flush=True)


def _stack(gaps, done):
    """(eps, values) of the solves done ({index in gaps: values}), in increasing eps."""
    idx = np.array(sorted(done), dtype=int)
    return gaps[idx], np.array([done[i] for i in idx]).reshape(len(idx), len(NAMES))


def _checkpoint(out, grid_nodes, grid_done, gaps, refined_done, meta):
    """The file of a build under way (complete = 0): the table of the grid nodes solved so
    far and the solves so far (bem_*, refined_bem_*), which a resume takes up."""
    eps, bem_values = _stack(grid_nodes, grid_done)
    values, source, coef, _ = _assemble(eps, eps, bem_values, None, None)
    data = dict(eps=eps, values=values, source=source, bem_eps=eps, bem_values=bem_values,
                near_form=coef)
    if refined_done:
        data["refined_bem_eps"], data["refined_bem_values"] = _stack(gaps, refined_done)
    meta.update(complete=0, nodes_done=len(grid_done), refined_done=len(refined_done))
    _write(out, data, meta)


def _resumed_meta(meta, old, taken, wanted):
    """Provenance of a resumed build: the earlier run's dates, commits and times of each stage
    (bem, refined) of `wanted` ({stage: solves it needs}); a stage to which this run adds
    solves (fewer than wanted in `taken`, {stage: solves}) names both commits."""
    meta["resumed"] = (f"{len(taken['bem'])} grid and {len(taken['refined'])} "
                       f"level-{REFINED_LEVEL} solves from the run of {old.get('date')} "
                       f"(commit {old.get('git_commit')})")
    for stage, n in wanted.items():
        for key in ("date", "wall_seconds"):
            if f"{stage}_{key}" in old:
                meta[f"{stage}_{key}"] = old[f"{stage}_{key}"]
        commit = old.get(f"{stage}_git_commit", meta["git_commit"])
        meta[f"{stage}_git_commit"] = (commit if len(taken[stage]) == n or commit ==
                                       meta["git_commit"] else f"{commit} + {meta['git_commit']}")


def _solve_all(out, meta, grid_nodes, level, gaps, resume, log):
    """The BEM solves of a build: at `level` on the grid, then (gaps not None) at
    REFINED_LEVEL at gaps; with resume, those already in `out` are taken. Returns the grid
    values (n, 22), the refined (eps, values) or None, and the wall time of earlier runs."""
    t0 = time.time()
    meta.update(bem_git_commit=meta["git_commit"], bem_date=meta["date"])
    stages = {"bem": len(grid_nodes)}
    if gaps is not None:
        meta.update(refined_git_commit=meta["git_commit"], refined_date=meta["date"],
                    refined_command=meta["command"])
        stages["refined"] = len(gaps)
    grid_done, refined_done, old = ({}, {}, {})
    if resume:
        grid_done, refined_done, old = _read_stopped(out, (level, len(grid_nodes), meta[
            "grid_eps_min"], meta["grid_eps_max"]), grid_nodes, gaps)
        _resumed_meta(meta, old, {"bem": grid_done, "refined": refined_done}, stages)
    wall0 = float(old.get("wall_seconds", 0.0))

    def checkpoint(stage):
        def save(_, seconds):  # after each solve of `stage` (bem, refined)
            key = f"{stage}_wall_seconds"
            meta.update({key: meta.get(key, 0.0) + seconds,
                         "wall_seconds": wall0 + time.time() - t0})
            _checkpoint(out, grid_nodes, grid_done, gaps, refined_done, meta)
        return save

    solve_missing(grid_nodes, level, build_order(len(grid_nodes)), grid_done,
                  checkpoint("bem"), log)
    refined = None
    if gaps is not None:
        solve_missing(gaps, REFINED_LEVEL, range(len(gaps)), refined_done,
                      checkpoint("refined"), log)
        refined = _stack(gaps, refined_done)
    return _stack(grid_nodes, grid_done)[1], refined, wall0


def build(out, level: int = 6, points: int = 25, eps_min: float = 0.01, eps_max: float = 8.0,
          contact_eps_min=CONTACT_EPS_MIN, reuse=None, refined_bem=None, command="",
          log=None, resume=False):
    """Build the database file (docs/pairdb.md). Steps: BEM at `level` on the grid; with
    contact_eps_min (None: the grid alone), BEM at REFINED_LEVEL at refined_bem_gaps(), the
    TANGENTIAL values there Richardson-extrapolated, the near-contact forms fitted to them
    below NEAR_FIT_MAX and tabulated down to contact_eps_min; the AXIAL functions from the
    exact series at every node. The file is rewritten after every BEM solve (atomically;
    attribute complete = 0 until the end). resume: take the solves already in `out` (a
    stopped build with the same options) and do only the others. reuse: an earlier database
    file whose BEM solves (same grid and level) are taken instead of recomputed; refined_bem:
    a JSON file of benchmarks/bem_levels.py with the REFINED_LEVEL solves. log: where each
    solve is reported (None: sys.stdout)."""
    from . import __version__, bem

    log = sys.stdout if log is None else log
    grid_nodes = grid(eps_min, eps_max, points)
    nodes = table_nodes(eps_min, eps_max, points, contact_eps_min)
    need = max(bem.required_level(e) for e in grid_nodes)
    if level < need:
        raise ValueError(f"level {level} is too coarse for eps_min {eps_min}: level >= {need}")
    if contact_eps_min is not None and np.sum(grid_nodes <= NEAR_FIT_MAX) < 5:
        raise ValueError(f"contact_eps_min needs at least 5 grid nodes eps <= NEAR_FIT_MAX = "
                         f"{NEAR_FIT_MAX} for the near-contact fit; eps_min = {eps_min}, points = "
                         f"{points} give {int(np.sum(grid_nodes <= NEAR_FIT_MAX))} "
                         f"(or build the grid alone: contact_eps_min=None, --no-contact)")
    if resume and reuse is not None:
        raise ValueError("resume and reuse exclude each other: resume continues `out`, reuse "
                         "takes the solves of another file")
    meta = dict(format_version=FORMAT_VERSION, solver="squirmers.bem.TwoSpheres (collocation "
                "BEM, curved 6-node triangles, default grading)", level=int(level),
                grading="uniform in ln(eps)", grid_eps_min=eps_min, grid_eps_max=eps_max,
                grid_points=int(points), git_commit=_git_commit(), package_version=__version__,
                date=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                interpolation=INTERPOLATION, omp_threads=os.environ.get("OMP_NUM_THREADS", ""),
                command=command or f"squirmers.pairdb.build({str(out)!r}, level={level}, "
                f"points={points}, eps_min={eps_min}, eps_max={eps_max}, contact_eps_min="
                f"{contact_eps_min}, reuse={reuse!r}, refined_bem={refined_bem!r}, "
                f"resume={resume!r})",
                exact_solver="squirmers.bispherical.axial_pair_functions (Stimson-Jeffery "
                "series, closed-form boundary data, default_modes)",
                axial=",".join(AXIAL), sources="; ".join(f"{k}: {v}" for k, v in SOURCES.items()),
                contact_eps_min=float(nodes[0]), table_points=len(nodes))
    t0, wall0 = time.time(), 0.0
    gaps = None if contact_eps_min is None else refined_bem_gaps(eps_min, eps_max, points)
    refined = None
    if reuse is not None:
        bem_values, refined, old = _read_reuse(reuse, grid_nodes, level)
        refined = refined if contact_eps_min is not None else None  # the grid alone
        meta.update(reused_from=str(reuse), bem_git_commit=str(old.get(
            "bem_git_commit", old.get("git_commit", ""))), bem_date=str(old.get(
                "bem_date", old.get("date", ""))), bem_wall_seconds=float(old.get(
                    "bem_wall_seconds", old.get("wall_seconds", 0.0))))
        for key in ("refined_git_commit", "refined_date", "refined_command"):
            if refined is not None and key in old:
                meta[key] = old[key]
    else:
        bem_values, refined, wall0 = _solve_all(out, meta, grid_nodes, level, gaps if
                                                refined_bem is None else None, resume, log)
    if contact_eps_min is not None:
        if refined_bem is not None:
            r_eps, r_values, data = _read_refined(refined_bem)
            refined = (r_eps, r_values)
            meta.update(refined_source=str(refined_bem), refined_git_commit=data["git_commit"],
                        refined_date=data["date"], refined_command=data["command"])
        meta.update(refined_level=REFINED_LEVEL, near_form=NEAR_FORM,
                    near_fit_max=NEAR_FIT_MAX, richardson_max=RICHARDSON_MAX)
    values, source, coef, ratios = _assemble(nodes, grid_nodes, bem_values, refined,
                                             contact_eps_min)
    data = dict(eps=nodes, values=values, source=source, bem_eps=grid_nodes,
                bem_values=bem_values, near_form=coef)
    if refined is not None:
        data.update(refined_bem_eps=refined[0], refined_bem_values=refined[1],
                    richardson_ratio=ratios)
    meta.update(wall_seconds=wall0 + time.time() - t0, complete=1, nodes_done=int(points),
                refined_done=0 if refined is None else len(refined[0]))
    _write(out, data, meta)
    return load(out)


class PairDatabase:
    """The 22 functions of r (centre distance / a) and the pairwise superposition of §3: a
    file's nodes and the C++ table built from them (``table``, cpp/squirmers/pairdb/
    table.hpp: the spline, the near-contact and the tail forms). ``data``: the file's other
    datasets (source, bem_eps, bem_values, refined_bem_eps, refined_bem_values,
    richardson_ratio, near_form)."""

    def __init__(self, path, eps, values, attrs, data=None):
        from . import _core

        self.path, self.attrs, self.data = Path(path), dict(attrs), dict(data or {})
        self.table = _core.pairdb.PairTable.from_nodes(
            np.ascontiguousarray(eps, dtype=np.float64),
            np.ascontiguousarray(values, dtype=np.float64))
        self._arrays = self.table.arrays()

    def __getattr__(self, name):
        # eps, values, second, lubrication, tail_c, tail_c2, tail_p, limits: the table arrays.
        if name in TABLE_ARRAYS and "_arrays" in self.__dict__:
            return self._arrays[name]
        raise AttributeError(name)

    def arrays(self) -> dict[str, np.ndarray]:
        """The table arrays (TABLE_ARRAYS: eps (n,), values and second (n, 22), the 22-vectors
        lubrication, tail_c, tail_c2, tail_p, limits): what a run file carries."""
        return dict(self._arrays)

    @property
    def content_hash(self) -> str:
        """SHA-256 of the table arrays (the C++ PairTable.content_hash)."""
        return self.table.content_hash

    def describe(self) -> str:
        lines = [f"pair database {self.path}"]
        lines += [f"  {k}: {v}" for k, v in sorted(self.attrs.items()) if k != "names"]
        lines.append(f"  nodes: {len(self.eps)}, eps {self.eps[0]:.4g} … {self.eps[-1]:.4g}")
        return "\n".join(lines)

    def functions(self, r) -> dict[str, np.ndarray]:
        """The 22 functions at centre distances r (any shape, r > 2)."""
        r = np.asarray(r, float)
        if np.any(~np.isfinite(r)) or np.any(r <= 2):
            raise ValueError("r must be finite and > 2 (centre distance / radius)")
        out = self.table.values(np.ascontiguousarray(r.reshape(-1)))  # (m, 22)
        return {n: out[:, j].reshape(r.shape) for j, n in enumerate(NAMES)}

    def pair(self, x1, x2, e1, e2, B1=1.0, B2=0.0):
        """Force (3,), torque (3,) and stresslet (3, 3) on spheres 1 and 2 of a pair of held
        squirmers at x1, x2 with unit orientations e1, e2 (squirming.md §3, solitary parts
        included). Returns ((F1, L1, S1), (F2, L2, S2))."""
        return self.table.pair(np.asarray(x1, float), np.asarray(x2, float),
                               np.asarray(e1, float), np.asarray(e2, float), B1, B2)


def table_from_arrays(arrays):
    """The C++ PairTable of the table arrays (a dict with the keys TABLE_ARRAYS)."""
    from . import _core

    return _core.pairdb.PairTable(*(np.ascontiguousarray(arrays[k], dtype=np.float64)
                                    for k in TABLE_ARRAYS))


def table_for(scene, database=None):
    """The C++ PairTable the engine uses for ``scene``, or None when it needs none
    (``squirming = "solitary"``, or Sq = 0). ``database``: None (the shipped file), a path,
    a PairDatabase or a PairTable; unused when the scene needs no table."""
    if not scene.uses_pair_database:
        return None
    if database is None or isinstance(database, (str, os.PathLike)):
        database = load(database)
    return getattr(database, "table", database)


def load(path=None) -> PairDatabase:
    """Open a pair database (None: the file shipped with the package)."""
    path = Path(SHIPPED if path is None else path)
    hint = f"rebuild it with: {REBUILD.format(path=path)}"
    if not path.is_file():
        raise PairDatabaseNotFoundError(f"pair database {path} not found; {hint}")
    try:
        import h5py

        with h5py.File(path, "r") as f:
            attrs = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
            eps, values = f["eps"][()], f["values"][()]
            data = {k: f[k][()] for k in f if k not in ("eps", "values")}
    except (OSError, KeyError) as err:
        raise PairDatabaseError(f"pair database {path} is unreadable ({err}); {hint}") from err
    if attrs.get("format_version") != FORMAT_VERSION or attrs.get("names") != ",".join(NAMES):
        raise PairDatabaseError(
            f"pair database {path} has format {attrs.get('format_version')!r}, this package "
            f"reads format {FORMAT_VERSION}; {hint}")
    if (values.ndim != 2 or values.shape != (len(eps), len(NAMES)) or len(eps) < 4
            or not np.all(np.isfinite(values)) or not np.all(np.diff(eps) > 0)):
        raise PairDatabaseError(f"pair database {path} is corrupt (bad tables); {hint}")
    return PairDatabase(path, eps, values, attrs, data)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m squirmers.pairdb", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="compute the database (BEM, exact series, near forms)")
    b.add_argument("--out", required=True)
    b.add_argument("--level", type=int, default=6)
    b.add_argument("--points", type=int, default=25)
    b.add_argument("--eps-min", type=float, default=0.01)
    b.add_argument("--eps-max", type=float, default=8.0)
    b.add_argument("--contact-eps-min", type=float, default=CONTACT_EPS_MIN,
                   help="smallest table node (the grid continued below eps-min)")
    b.add_argument("--no-contact", action="store_true",
                   help="the BEM grid alone (no level-8 solves, no near-contact forms)")
    b.add_argument("--reuse", help="take the BEM solves from this earlier database file")
    b.add_argument("--refined-bem", help="take the level-8 solves from this JSON file "
                   "(benchmarks/bem_levels.py)")
    b.add_argument("--resume", action="store_true", help="continue a stopped build of OUT "
                   "(same options): its BEM solves are kept, only the others are done")
    d = sub.add_parser("describe", help="print the provenance of a database file")
    d.add_argument("file", nargs="?", default=None)
    args = p.parse_args(argv)
    if args.command == "build":
        build(args.out, args.level, args.points, args.eps_min, args.eps_max,
              None if args.no_contact else args.contact_eps_min, args.reuse, args.refined_bem,
              command="python -m squirmers.pairdb " + " ".join(argv if argv is not None
                                                               else sys.argv[1:]),
              resume=args.resume)
    else:
        print(load(args.file).describe())
    return 0


if __name__ == "__main__":
    sys.exit(main())
