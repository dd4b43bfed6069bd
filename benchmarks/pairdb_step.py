"""The time step the pair-database squirmer model needs: the baseline scene (N = 64,
c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000, every pair, random start of seed
SEED) with squirming = "pairdb" (the shipped database), run to t = T with AB4 at several
steps and with Dormand-Prince 5(4) at several tolerances.

Per run: whether it reached T (else the failure: the step that would overlap, with its
time), the smallest surface gap seen, force-balance evaluations, wall
seconds, and H_xy averaged over the stress samples (every 0.1) of [0, T] against the
finest run that completed (the observable the runs are made for).

Usage: OMP_NUM_THREADS=1 nice python benchmarks/pairdb_step.py [--t-end 5] [--seed 1] \
           > benchmarks/results/pairdb_step.txt
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time

import numpy as np

from squirmers import Scene, SimulationError, pairdb
from squirmers.stress import Rheometer


def scene(seed: int, **kw) -> Scene:
    # The paper's pairwise model, as in the committed results (the default until 2026-12-22).
    base = dict(n=64, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, alpha2=1000.0, seed=seed,
                squirming="pairdb", hydrodynamics="pairwise")
    base.update(kw)
    return Scene(**base)


def run(s: Scene, t_end: float, db, interval: float = 0.1):
    """Advance in frames of ``interval``, sampling the stress at each; stop at a failure."""
    rh = Rheometer(s, db)
    every = max(1, round(interval / s.dt))
    t0 = time.perf_counter()
    hxy, msg, t = [], "", 0.0
    k = 0
    while t < t_end - 1e-9:
        k += 1
        t = k * interval
        try:
            rec = rh.run(t, every, 0)
        except SimulationError as err:
            msg = str(err)
            break
        hxy.append(rec.pieces[-1].sum(axis=0)[0, 1])
    return np.array(hxy), rh, time.perf_counter() - t0, msg, t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    db = pairdb.load()
    model = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in model.splitlines()
                  if ln.startswith("Model name")), platform.processor())
    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores (shared), {model}; "
          f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', '')}")
    print(f"# scene: baseline N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000, "
          f"every pair, seed {args.seed}, squirming = pairdb (shipped {db.path.name}), "
          f"t = 0..{args.t_end}; H_xy = mean over the frames every 0.1 (particle average)")
    print(f"{'scheme':>7} {'dt/tol':>8} {'reached':>8} {'evals':>7} "
          f"{'wall s':>7} {'min gap':>9} {'<H_xy>':>10}  note", flush=True)
    cases = [("ab4", 2e-3), ("ab4", 1e-3), ("ab4", 5e-4), ("ab4", 2.5e-4),
             ("dopri5", 1e-5), ("dopri5", 1e-6), ("dopri5", 1e-7)]
    for scheme, knob in cases:
        kw = dict(integrator=scheme, dt=knob) if scheme == "ab4" else dict(
            integrator="dopri5", tol=knob, dt=1e-3)
        hxy, rh, sec, msg, t = run(scene(args.seed, **kw), args.t_end, db)
        reached = rh.state.t
        mean = f"{hxy.mean():10.5f}" if len(hxy) else f"{'-':>10}"
        note = f"failed near t = {t:.1f}: {msg[:110]}" if msg else ""
        print(f"{scheme:>7} {knob:8.1e} {reached:8.3f} {rh.evaluations:7d} "
              f"{sec:7.1f} {rh.min_gap_seen:9.2e} "
              f"{mean}  {note}", flush=True)


if __name__ == "__main__":
    main()
