"""Full runs (t = 0-100) with the default model, from the campaign's results files alone:
the paper's headline points (group 01: inert spheres, Sq = 0, and the baseline Sq = 1,
beta = 5 on the pair database; stokesian, AB4 dt = 5e-4), per seed the CPU time, H_xy over
t = 20-100 with its block error and the smallest gap, then the mean over seeds with its
standard error against the paper's 12.8 and 12.5 (issue 13's full-run benchmark).

Usage: python benchmarks/full_runs_default.py > benchmarks/results/full_runs_default.txt
"""

from __future__ import annotations

import glob
import json
import math
from pathlib import Path

from squirmers.analysis import seed_average

ROOT = Path(__file__).resolve().parents[1]
PAPER = {0.0: 12.8, 1.0: 12.5}  # §3 (L176), "error < +-0.1"


def main() -> None:
    rows = []
    for path in sorted(glob.glob(str(ROOT / "docs/reproduction/results/*.json"))):
        r = json.loads(Path(path).read_text())
        if "01_s3_headline" not in r["groups"] or r["scene"]["Sq"] not in PAPER:
            continue
        rows.append(r)
    print("# Full runs t = 0-100, the default stokesian model, AB4 dt = 5e-4 (campaign group 01;")
    print("# docs/reproduction/results/KEY.json). CPU seconds as the campaign recorded them, one")
    print("# thread, on the machine of the session that ran each (seeds 1-3: a 2-core AMD EPYC;")
    print("# seed 4: a 2-core Intel Xeon at 2.60 GHz, the other core busy).")
    print(f"{'Sq':>4} {'seed':>4} {'key':>16} {'cpu s':>7} {'H_xy':>8} {'+-':>6} {'min gap':>9}")
    for sq in PAPER:
        sel = sorted((r for r in rows if r["scene"]["Sq"] == sq), key=lambda r: r["scene"]["seed"])
        for r in sel:
            s = r["summary"]
            print(f"{sq:4g} {r['scene']['seed']:4d} {r['key']:>16} {r['cpu_seconds']:7.0f} "
                  f"{s['H_xy[total]']:8.3f} {s['H_xy[total]_err']:6.3f} {s['min_gap_min']:9.2e}")
        h = [r["summary"]["H_xy[total]"] for r in sel]
        if len(h) >= 2:
            m, se = (float(v) for v in seed_average(h))
            cpu = [r["cpu_seconds"] for r in sel]
            print(f"# Sq = {sq:g}: {len(h)} seeds, H_xy = {m:.3f} +- {se:.3f} (standard error over "
                  f"seeds) against the paper's {PAPER[sq]}: {(m - PAPER[sq]) / math.hypot(se, 0.1):+.1f} "
                  f"combined errors; CPU {min(cpu):.0f}-{max(cpu):.0f} s per run (target 300 s)")


if __name__ == "__main__":
    main()
