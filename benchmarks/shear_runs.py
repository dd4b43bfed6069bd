"""Paper §3 numbers: 64 spheres in shear at c = 0.1, J_sh = 1e-2, alpha2 = 1000, t = 0...100,
H averaged over t = 20...100 (validation.md: H_xy = 12.8 inert, 12.5 squirmers Sq = 1,
beta = 5), over several seeds.

    python benchmarks/shear_runs.py benchmarks/scenes/inert_c0.1.json --seeds 1 2 3 4 \
        --out benchmarks/results/shear_inert.txt [--t-end 100 --dt 1e-3 --cutoff 3]

Writes a table (per seed and the seed average, with block-average and seed errors), p(r)
and p'(theta) of the seeds together, and keeps each run's samples as .npz next to the table
(not committed: ~5 MB each). Squirmers use the solitary squirming model (no pair squirming
interactions, the results committed before the database existed) unless --pairdb is given.
"""

from __future__ import annotations

import argparse
import json
import math

import pathlib
import platform
import subprocess
import time

import numpy as np

import squirmers
from squirmers import analysis
from squirmers.stress import Rheometer, RheologyRecord


def machine() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = next(line.split(":", 1)[1].strip() for line in out.splitlines()
                     if line.startswith("Model name"))
    except (OSError, StopIteration):
        model = platform.processor()
    return f"{platform.machine()}, {model}"


def run_one(scene: squirmers.Scene, t_end: float, sample_every: int, state_every: int,
            chunk: float = 5.0, database=None):
    """The run in chunks of ``chunk`` time units, so that a failed step keeps the samples
    before it. Returns (record, wall seconds, failure message or '')."""
    t0 = time.time()
    rh = Rheometer(scene, database)
    parts, failure = [], ""
    t = 0.0
    while t < t_end - 1e-9:
        t = min(t + chunk, t_end)
        try:
            rec = rh.run(t, sample_every, state_every)
        except RuntimeError as ex:
            failure = str(ex)
            if not parts:
                raise
            break
        parts.append(rec if not parts else _drop_first(rec))
        print(f"t = {t:g}: wall {time.time() - t0:.0f} s", flush=True)
    return _concat(parts), time.time() - t0, failure


def _drop_first(rec: RheologyRecord) -> RheologyRecord:
    keep = rec.state_t > rec.t[0] + 1e-12
    return RheologyRecord(rec.scene, rec.t[1:], rec.pieces[1:], rec.U[1:], rec.W[1:],
                          rec.min_gap[1:], rec.state_t[keep], rec.positions[keep],
                          rec.orientations[keep])


def _concat(parts: list[RheologyRecord]) -> RheologyRecord:
    cat = {k: np.concatenate([getattr(p, k) for p in parts])
           for k in ("t", "pieces", "U", "W", "min_gap", "state_t", "positions",
                     "orientations")}
    return RheologyRecord(parts[0].scene, **cat)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--t-end", type=float, default=100.0)
    ap.add_argument("--t-from", type=float, default=20.0)
    ap.add_argument("--dt", type=float)
    ap.add_argument("--cutoff", type=float)
    ap.add_argument("--sample-every", type=int, default=10)
    ap.add_argument("--state-every", type=int, default=10)
    ap.add_argument("--out", required=True)
    ap.add_argument("--pairdb", action="store_true",
                    help="pair squirming from the shipped squirmer pair database")
    ap.add_argument("--reuse", action="store_true",
                    help="load a seed's .npz from an earlier run of the same command if present")
    args = ap.parse_args()

    base = json.loads(pathlib.Path(args.scene).read_text())
    if args.dt is not None:
        base["dt"] = args.dt
    if args.cutoff is not None:
        base["cutoff"] = args.cutoff
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = ["python benchmarks/shear_runs.py", args.scene, "--seeds",
           *map(str, args.seeds), "--t-end", str(args.t_end), "--out", args.out,
           *(["--pairdb"] if args.pairdb else [])]
    lines = [f"# {' '.join(cmd)}",
             f"# machine: {machine()}; scene: {json.dumps(base)}",
             f"# t = 0...{args.t_end}, averages over t >= {args.t_from}, sample every "
             f"{args.sample_every} steps, errors: block averages (8 blocks) per seed, "
             "standard error over seeds for the mean",
             "# squirming model: solitary (no pair squirming interactions)"
             if base.get("Sq", 0) else "# inert spheres: complete physics of the engine"]
    db = None
    if args.pairdb:
        from squirmers import pairdb

        db = pairdb.load()
        lines[3] = ("# squirming model: pairwise superposition over the squirmer pair database "
                    f"({db.path.name}, squirming.md §3)")
    tables, recs = [], []
    for seed in args.seeds:
        scene = squirmers.Scene.from_dict(
            {**base, "seed": seed, "squirming": "pairdb" if args.pairdb else "solitary"})
        saved = out.with_suffix(f".seed{seed}.npz")
        if args.reuse and saved.exists():
            rec, wall, failure = RheologyRecord.load(saved), math.nan, ""
        else:
            rec, wall, failure = run_one(scene, args.t_end, args.sample_every,
                                         args.state_every, database=db)
        if failure:
            lines.append(f"\n## seed {seed}: STOPPED at t = {rec.t[-1]:.3f}: {failure}")
        rec.save(saved)
        tab = analysis.summarize(rec, args.t_from).table()
        tables.append(tab)
        recs.append(rec)
        cost = ("samples reused from an earlier run" if math.isnan(wall) else
                f"wall {wall:.1f} s ({wall / args.t_end:.3f} s per unit time)")
        lines.append(f"\n## seed {seed}: {cost}, min gap over run {np.min(rec.min_gap):.3g}")
        lines.append(analysis.format_table(tab))
        out.write_text("\n".join(lines) + "\n")
    keys = list(tables[0])
    lines.append(f"\n## mean over {len(tables)} seeds (error: standard error over seeds)")
    for k in keys:
        vals = np.array([t[k][0] for t in tables])
        m, e = analysis.seed_average(vals) if len(vals) > 1 else (vals[0], 0.0)
        lines.append(f"{k:<24}  {m: .6g}  +- {e:.2g}")
    # Distributions over all seeds (t >= t_from).
    edges = analysis.gap_bins()
    counts = sum(analysis.record_pair_distribution(r, args.t_from, edges)[2] for r in recs)

    k_states = sum(int((r.state_t >= args.t_from - 1e-9).sum()) for r in recs)
    n = base["n"]
    side = squirmers.Scene.from_dict(base).side
    vol = analysis.minimum_image_shell_volume(edges[:-1] + 2, edges[1:] + 2, side)
    p = counts / (k_states * 0.5 * n * (n - 1) * vol / side**3)
    lines.append("\n## p(r) against the surface gap (all seeds, t >= t_from)\n"
                 "# gap_lo gap_hi p count")
    for a, b, pv, cv in zip(edges[:-1], edges[1:], p, counts):
        lines.append(f"{a:.3e} {b:.3e} {pv:.4g} {int(cv)}")
    for axis in range(3):
        e_all = np.concatenate([r.orientations[r.state_t >= args.t_from - 1e-9] for r in recs])
        th, pp = analysis.orientation_distribution(e_all, axis, bins=12)
        lines.append(f"\n## p'(theta_{'xyz'[axis]}) (12 bins on [0, pi])\n" +
                     " ".join(f"{v:.3f}" for v in pp))
    out.write_text("\n".join(lines) + "\n")



if __name__ == "__main__":
    main()
