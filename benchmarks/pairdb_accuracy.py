"""Accuracy of the pair database (docs/pairdb.md): interpolation study (grid halved),
refinement study (two BEM levels), hand-over slopes, tail exponents, C++ evaluation speed.

Usage: OMP_NUM_THREADS=1 python benchmarks/pairdb_accuracy.py [FILE]
Writes benchmarks/results/pairdb_accuracy.txt and .json (the tolerances of tests/test_pairdb.py).
"""

import json
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

from squirmers import bem, pairdb

HERE = Path(__file__).resolve().parent
OUT = HERE / "results" / "pairdb_accuracy"


def scale(v):
    return np.maximum(np.abs(v), 1.0)  # relative error, absolute below |X| = 1


def bem_squirming_levels():
    """L6 vs L8 columns of results/bem_squirming.txt (same BEM, gaps 0.1 … 0.01)."""
    lines = (HERE / "results" / "bem_squirming.txt").read_text().splitlines()
    head = next(ln for ln in lines if ln.strip().startswith("name")).split()[1:]
    rows = {}
    for ln in lines:
        p = ln.split()
        if len(p) == len(head) + 1 and p[0] in pairdb.NAMES:
            rows[p[0]] = dict(zip(head, map(float, p[1:])))
    out = {}
    for col in head:
        if col.endswith("L8"):
            e = col.split(",")[0]
            out[e] = {n: abs(rows[n][f"{e},L6"] - rows[n][col]) / max(abs(rows[n][col]), 1.0)
                      for n in pairdb.NAMES}
    return out


def main(path=None):
    db = pairdb.load(path)
    x, v = np.log(db.eps), db.values
    cpu = subprocess.run("lscpu | grep 'Model name'", shell=True, capture_output=True,
                         text=True).stdout.strip()
    w = [f"# pair database accuracy (benchmarks/pairdb_accuracy.py), file {db.path}",
         f"# machine: {platform.machine()}, 2 cores, {cpu}; OMP_NUM_THREADS=1",
         f"# level {db.attrs['level']}, {len(x)} nodes eps {db.eps[0]:.4g} … {db.eps[-1]:.4g}"
         f" uniform in ln eps (h = {x[1] - x[0]:.4f}), git {db.attrs['git_commit'][:10]}",
         "# errors: |ΔX| / max(|X|, 1)", ""]
    # Interpolation: spline through the even nodes, evaluated at the odd ones.
    half = CubicSpline(x[::2], v[::2], axis=0, bc_type="not-a-knot")(x[1::2])
    err_h = np.abs(half - v[1::2]) / scale(v[1::2])  # (n_odd, 22)
    w.append("## interpolation study: grid halved (h = %.4f), error at the skipped nodes" %
             (2 * (x[1] - x[0])))
    w.append("  name     worst(halved)  at eps    est. full grid (/16, h^4)")
    for j, n in enumerate(pairdb.NAMES):
        i = int(np.argmax(err_h[:, j]))
        w.append(f"  {n:6s}  {err_h[i, j]:10.2e}  {db.eps[1::2][i]:8.4g}   {err_h[i, j] / 16:10.2e}")
    worst_h = float(err_h.max())
    w.append(f"  worst over all: {worst_h:.2e} (halved), {worst_h / 16:.2e} (full grid estimate)")
    # Refinement: level 6 vs 8 of the same BEM (bem_squirming.txt), and level 4 vs shipped.
    w += ["", "## refinement study A: level 6 vs level 8 (results/bem_squirming.txt)"]
    lv = bem_squirming_levels()
    w.append("  name   " + "".join(f"{e:>12s}" for e in lv))
    for n in pairdb.NAMES:
        w.append(f"  {n:6s}" + "".join(f"{lv[e][n]:12.2e}" for e in lv))
    w.append("  worst: " + ", ".join(f"{e}: {max(lv[e].values()):.2e}" for e in lv))
    w += ["", "## refinement study B: level 4 recomputed at shipped nodes (eps >= 0.1)"]
    ks = sorted({int(np.argmin(np.abs(db.eps - t))) for t in (0.1, 1.0, db.eps[-1])})
    ks = [k if db.eps[k] >= 0.1 else k + 1 for k in ks]
    coarse = {}
    for k in ks:
        t = time.time()
        f = bem.TwoSpheres(2.0 + db.eps[k], level=4).squirming_functions()
        coarse[k] = np.array([abs(f[n] - db.values[k, j]) / max(abs(db.values[k, j]), 1.0)
                              for j, n in enumerate(pairdb.NAMES)])
        w.append(f"  eps = {db.eps[k]:.4g}: worst {coarse[k].max():.2e} "
                 f"({pairdb.NAMES[int(coarse[k].argmax())]}), {time.time() - t:.1f} s")
    worst_c = float(max(c.max() for c in coarse.values()))
    # Hand-overs: slope jump at eps_min (spline vs lubrication a), at eps_max (spline vs tail).
    sp = CubicSpline(x, v, axis=0, bc_type="not-a-knot")
    s_lo = -sp(x[0], 1)
    r1 = 2 + db.eps[-1]
    s_hi = sp(x[-1], 1)  # dX/d ln eps
    t_hi = -(db.tail_p * db.tail_c * r1 ** (-db.tail_p)
             + (db.tail_p + 2) * db.tail_c2 * r1 ** (-db.tail_p - 2)) * db.eps[-1] / r1
    w += ["", "## hand-overs (values continuous by construction; slopes -dX/d ln eps at eps_min,"
          " dX/d ln eps at eps_max) and tail exponents p of X - X_inf ~ c r^-p",
          "  name      spline@min   lubric. a   spline@max     tail    p"]
    for j, n in enumerate(pairdb.NAMES):
        w.append(f"  {n:6s}  {s_lo[j]:10.4f}  {db.lubrication[j]:10.4f}  {s_hi[j]:10.4g}"
                 f"  {t_hi[j]:10.4g}  {db.tail_p[j]:5.2f}")
    # Far tail: BEM (the database's level) beyond the grid against the two-term tail, and
    # against a single power c r^-p through the last node (the simpler alternative).
    w += ["", "## far tail: BEM beyond the grid vs the tail X_inf + c r^-p + c2 r^-(p+2); "
          "absolute errors", "  name      p   X-X_inf@r=20   two-term@14  two-term@20  "
          "one-power@14  one-power@20"]
    far = {}
    for r in (14.0, 20.0):
        f = bem.TwoSpheres(r, level=int(db.attrs["level"])).squirming_functions()
        far[r] = np.array([f[n] for n in pairdb.NAMES])
    d1 = v[-1] - db.limits
    with np.errstate(divide="ignore", invalid="ignore"):
        p1 = np.log((v[-2] - db.limits) / d1) / np.log(r1 / (2 + db.eps[-2]))
    p1 = np.where(np.isfinite(p1) & (p1 > 0), p1, 1.0)
    worst_two, worst_one = 0.0, 0.0
    rows = {r: (np.abs(np.array([db.functions(r)[n] for n in pairdb.NAMES]) - far[r]),
                np.abs(db.limits + d1 * (r1 / r) ** p1 - far[r])) for r in far}
    for j, n in enumerate(pairdb.NAMES):
        w.append(f"  {n:6s}  {db.tail_p[j]:3.0f}  {far[20.0][j] - db.limits[j]:12.3e}"
                 f"  {rows[14.0][0][j]:11.1e}  {rows[20.0][0][j]:11.1e}"
                 f"  {rows[14.0][1][j]:12.1e}  {rows[20.0][1][j]:12.1e}")
    worst_two = float(max(rows[r][0].max() for r in rows))
    worst_one = float(max(rows[r][1].max() for r in rows))
    w.append(f"  worst: two-term {worst_two:.1e}, one power {worst_one:.1e} (BEM level-"
             f"{db.attrs['level']} error at these r: ~1e-5 relative, ~1.3e-4 on 4π)")
    # C++ evaluation speed.
    r = 2.0 + np.geomspace(db.eps[0] / 2, db.eps[-1] * 2, 200000)
    times = []
    for _ in range(5):
        t = time.perf_counter()
        db.table.values(r)
        times.append(time.perf_counter() - t)
    w += ["", f"## C++ PairTable.values: median {np.median(times) / len(r) * 1e9:.0f} ns per r "
          f"(22 functions), 5 runs of {len(r)}"]
    OUT.with_suffix(".txt").write_text("\n".join(w) + "\n")
    OUT.with_suffix(".json").write_text(json.dumps(dict(
        interpolation_halved_worst_rel=worst_h, coarse_vs_shipped_worst_rel=worst_c,
        tail_worst_abs=worst_two,
        refinement_L6_L8_worst_rel={e: max(lv[e].values()) for e in lv}), indent=1) + "\n")
    print("\n".join(w))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
