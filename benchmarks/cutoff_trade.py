"""What an interaction cutoff costs in accuracy and saves in time: U*, Omega* of one
configuration with cutoffs against every pair (the paper's default), N = 512, c = 0.1,
Sq = 1, beta = 5, J_sh = 1e-2, random start (gaps >= 1e-3, seed 1).

Error: max |U* - U*_all| and max |Omega* - Omega*_all| over particles, relative to the
largest |U*_all|; time: one force-balance evaluation (pair search, assembly, solve).
Every-pair R is indefinite (docs/dynamics.md), so "every pair" is a reference only in the
sense of the paper's method; the table shows how far the cutoff answers are from it.

Usage: OPENBLAS_NUM_THREADS=1 python benchmarks/cutoff_trade.py > benchmarks/results/cutoff_trade.txt
"""

from __future__ import annotations

import math
import os
import platform
import subprocess
import time

import numpy as np

from squirmers import Scene, Simulation, SimulationError


def evaluate(**kw):
    s = Scene(n=512, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, alpha2=1000.0, seed=1,
              initial_min_gap=1e-3, hydrodynamics="pairwise", **kw)  # the cutoff is pairwise's
    sim = Simulation(s)
    sim.velocities()  # warm-up
    t0 = time.perf_counter()
    U, W = sim.velocities()
    return U, W, time.perf_counter() - t0, s.side


def main() -> None:
    model = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in model.splitlines()
                  if ln.startswith("Model name")), platform.processor())
    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; one thread")
    U0, W0, t_all, L = evaluate(solver="dense")
    scale = np.linalg.norm(U0, axis=1).max()
    print(f"# N = 512, c = 0.1, L = {L:.2f}; every pair (dense): {t_all:.3f} s per evaluation")
    print(f"{'cutoff':>7} {'solver':>9} {'seconds':>8} {'speed-up':>8} {'err U*':>9} {'err W*':>9}")
    for cutoff in (2.2, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, math.floor(L / 2 * 100) / 100):
        for solver in ("sparse", "iterative"):
            try:
                U, W, t, _ = evaluate(solver=solver, cutoff=cutoff)
            except SimulationError as err:
                print(f"{cutoff:7.2f} {solver:>9}  failed: {str(err)[:70]}", flush=True)
                continue
            print(f"{cutoff:7.2f} {solver:>9} {t:8.3f} {t_all / t:8.1f} "
                  f"{np.abs(U - U0).max() / scale:9.2e} {np.abs(W - W0).max() / scale:9.2e}",
                  flush=True)


if __name__ == "__main__":
    main()
