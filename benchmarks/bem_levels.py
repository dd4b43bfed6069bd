"""BEM solves of the 22 squirmer pair functions at a finer level than the database grid's:
the data of the pair database's Richardson-corrected Y values and near-contact forms
(docs/pairdb.md "Below the grid", pairdb.refined_bem_gaps), and the convergence-order check.

  level 8 (default): bem.MIN_GAP, the two nodes of the ln-eps grid below 0.01, and the
      grid's nodes up to pairdb.RICHARDSON_MAX (~1-5 min each, 1 GB, one thread)
  level 7 (--level 7): the grid nodes 0.01, 0.023, 0.053 (three levels 6, 7, 8 there give
      the order of convergence of every function, X and Y)

Usage: OMP_NUM_THREADS=1 python benchmarks/bem_levels.py [--level 7]
Writes benchmarks/results/bem_level<L>.json after every gap (full precision); gaps already
in the file are skipped (a stopped run resumes: the loop is pairdb.solve_missing, whose
resume tests/test_pairdb.py tests through the database build).
"""

import argparse
import datetime
import json
import platform
import subprocess
import sys
from pathlib import Path

from squirmers import pairdb

RESULTS = Path(__file__).resolve().parent / "results"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--level", type=int, default=8)
    args = ap.parse_args()
    out_path = RESULTS / f"bem_level{args.level}.json"
    if args.level == pairdb.REFINED_LEVEL:
        gaps = pairdb.refined_bem_gaps()
    else:
        g = pairdb.grid(0.01, 8.0, 25)
        gaps = g[[0, 3, 6]]
    cpu = subprocess.run("lscpu | grep 'Model name'", shell=True, capture_output=True,
                         text=True).stdout.split(":")[-1].strip()
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    out = dict(method=f"squirmers.bem.TwoSpheres(2 + eps, level={args.level})"
               ".squirming_functions()", level=args.level,
               machine=f"{platform.machine()}, {cpu}", git_commit=commit,
               date=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
               command=f"OMP_NUM_THREADS=1 python benchmarks/bem_levels.py --level {args.level}",
               names=list(pairdb.NAMES), eps=[], values=[], wall_seconds=[])
    if out_path.exists():
        out = json.loads(out_path.read_text())
    done = pairdb.solves_at(gaps, out["eps"], out["values"], out_path)
    seconds = dict(zip(done, out["wall_seconds"]))  # done is in the file's order

    def save(i, wall):
        seconds[i] = wall
        order = sorted(done)
        out.update(eps=[float(gaps[k]) for k in order], wall_seconds=[seconds[k] for k in order],
                   values=[[float(v) for v in done[k]] for k in order])
        out_path.write_text(json.dumps(out, indent=1) + "\n")

    pairdb.solve_missing(gaps, args.level, range(len(gaps)), done, save, sys.stdout)


if __name__ == "__main__":
    main()
