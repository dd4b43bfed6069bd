"""The time integrators on the stiff near contacts of pair-database squirmers: the baseline
scene (N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000, shipped pair
database, hydrodynamics HYDRO) from the random start of each seed, t = 0..T, with AB4 at
fixed steps and the Rosenbrock-W ROS2 (gap Jacobian) at several tolerances.

Per run: the time reached (else the failure), force-balance evaluations, rejected steps,
CPU seconds, the smallest gap seen, and <H_xy> over the stress frames every 0.1 of [0, T]
(particle average) with the standard error of the frame mean from 5 blocks.

Usage: OMP_NUM_THREADS=1 nice python benchmarks/integrator_table.py [--t-end 5]
           [--seeds 1 2 3 4] [--cases ab4:5e-4 rosw:1e-3] [--hydrodynamics stokesian]
           > benchmarks/results/integrator_table.txt
(--cases: a subset of CASES as scheme:knob, each run for every seed; default all of them.)
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time

import numpy as np

from squirmers import Scene, SimulationError, analysis, pairdb
from squirmers.stress import Rheometer

CASES = [("ab4", 1e-3), ("ab4", 5e-4), ("rosw", 1e-3), ("rosw", 3e-4), ("rosw", 1e-4),
         ("rosw", 3e-5), ("rosw", 1e-5)]


def block_error(v, blocks=5):
    """The standard error of the frame mean from 5 blocks (analysis.block_average); NaN for a
    run too short to block."""
    return float(analysis.block_average(v, blocks)[1]) if len(v) >= blocks else float("nan")


def run(s: Scene, t_end: float, db, interval: float = 0.1):
    rh = Rheometer(s, db)
    every = max(1, round(interval / s.dt))
    c0 = time.process_time()
    hxy, msg, k = [], "", 0
    while (k + 1) * interval <= t_end + 1e-9:
        k += 1
        try:
            rec = rh.run(k * interval, every, 0)
        except SimulationError as err:
            msg = str(err)
            break
        hxy.append(rec.pieces[-1].sum(axis=0)[0, 1])
    return np.array(hxy), rh, time.process_time() - c0, msg


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=5.0)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--hydrodynamics", default="stokesian")
    ap.add_argument("--cases", nargs="+", default=[f"{s}:{k:g}" for s, k in CASES],
                    metavar="SCHEME:KNOB", help="e.g. ab4:5e-4 rosw:1e-3")
    args = ap.parse_args()
    cases = [(c.split(":")[0], float(c.split(":")[1])) for c in args.cases]
    db = pairdb.load()
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    cpu = next((ln.split(":", 1)[1].strip() for ln in cpu.splitlines()
                if ln.startswith("Model name")), platform.processor())
    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores (shared: load average "
          f"{os.getloadavg()[0]:.1f} at start), {cpu}; OMP_NUM_THREADS="
          f"{os.environ.get('OMP_NUM_THREADS', '')}")
    print(f"# scene: baseline N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000, "
          f"hydrodynamics = {args.hydrodynamics}, squirming = pairdb ({db.path.name}), "
          f"t = 0..{args.t_end}; <H_xy> over the frames every 0.1, +- block error (5 blocks)")
    print(f"{'seed':>4} {'scheme':>6} {'dt/tol':>8} {'reached':>8} {'evals':>7} {'rejected':>8} "
          f"{'cpu s':>7} {'min gap':>9} {'<H_xy>':>9} {'+-':>6}  note", flush=True)
    for seed in args.seeds:
        for scheme, knob in cases:
            kw = (dict(integrator="ab4", dt=knob) if scheme == "ab4"
                  else dict(integrator="rosw", tol=knob, dt=1e-3))
            s = Scene(n=64, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, alpha2=1000.0, seed=seed,
                      hydrodynamics=args.hydrodynamics, **kw)
            hxy, rh, sec, msg = run(s, args.t_end, db)
            reached = rh.state.t
            mean = f"{hxy.mean():9.4f} {block_error(hxy):6.3f}" if len(hxy) else f"{'-':>9} {'-':>6}"
            note = f"stopped: {msg[:120]}" if msg else ""
            rejected = rh.rejected_steps
            print(f"{seed:4d} {scheme:>6} {knob:8.1e} {reached:8.3f} {rh.evaluations:7d} "
                  f"{rejected!s:>8} {sec:7.1f} {rh.min_gap_seen:9.2e} {mean}  {note}", flush=True)


if __name__ == "__main__":
    main()
