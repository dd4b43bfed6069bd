"""Seconds per step of the engine against N, with every pair and with a cutoff, split into
pair search, assembly (resistance scalars, R, right-hand side) and solve, beside the flop
floor of the solve.

Scene: the paper's (model.md §1, §10): c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2,
alpha2 = 1000, random start (surface gaps >= 0.01), AB4 with dt = 1e-3. Each case takes a
few steps from the random start; the table reports medians of the cost per evaluation of
the force balance (one AB4 step costs one evaluation after the RK4 start).

Floor: a dense Cholesky of the 6N x 6N matrix costs (6N)^3/3 flops; at the single-core
dense matrix-multiply rate measured here (numpy, one BLAS thread) that is the fastest any
dense solve can be. The sparse and iterative solves have no such simple floor; their
nonzeros are listed instead.

The stokesian rows' floor is that of its FTS system instead: a dense Cholesky of the
11N x 11N far-field mobility, (11N)^3/3 flops.

Usage: OPENBLAS_NUM_THREADS=1 python benchmarks/step_cost.py > benchmarks/results/step_cost.txt
       OPENBLAS_NUM_THREADS=1 python benchmarks/step_cost.py --models stokesian  (those rows only)
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from squirmers import Scene, Simulation, SimulationError  # noqa: E402


def gemm_rate() -> float:
    """Single-thread double-precision matrix-multiply rate, flop/s (best of 3)."""
    n = 1024
    a = np.random.default_rng(0).standard_normal((n, n))
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        a @ a
        best = min(best, time.perf_counter() - t0)
    return 2.0 * n**3 / best


def per_evaluation(n: int, cutoff: float, solver: str, steps: int,
                   hydrodynamics: str = "pairwise") -> dict:
    """Median cost of one force-balance evaluation (what one AB4 step costs) over the first
    steps of a run from the random start (the RK4 start: four evaluations per step, each at
    a different state, so the iterative solver's warm start is exercised as in a run)."""
    # pairwise: `cutoff` is the interaction cutoff; lubrication/stokesian: it is r_lub
    # (docs/dynamics.md "Hydrodynamic models").
    keys = ({"cutoff": cutoff} if hydrodynamics == "pairwise" else {"r_lub": cutoff})
    scene = Scene(n=n, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, alpha2=1000.0, seed=1,
                  solver=solver, dt=1e-3, hydrodynamics=hydrodynamics, **keys)
    sim = Simulation(scene)
    rows = []
    try:
        sim.velocities()  # warm-up: allocations, first sparse analysis
        for _ in range(steps):
            before = sim.timings()
            t0 = time.perf_counter()
            sim.advance(sim.state.t + scene.dt, 1)
            wall = time.perf_counter() - t0
            after = sim.timings()
            calls = after["updates"] - before["updates"]  # one model update per evaluation
            rows.append({k: (after[k] - before[k]) / calls
                         for k in ("pairs", "assembly", "solve", "iterations", "indefinite")}
                        | {"wall": wall / calls})
    except SimulationError as err:
        return {"failed": str(err)}
    return {k: float(np.median([r[k] for r in rows])) for k in rows[0]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", nargs="+", choices=["pairwise", "lubrication", "stokesian"],
                    default=["pairwise", "lubrication", "stokesian"],
                    help="the hydrodynamic models whose rows to run (default: all)")
    models = ap.parse_args().models
    model = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in model.splitlines()
                  if ln.startswith("Model name")), platform.processor())
    rate = gemm_rate()
    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; one thread")
    print(f"# single-core dense GEMM rate: {rate / 1e9:.1f} Gflop/s")
    print("# per evaluation of the force balance (one solve), medians over the first steps; seconds")
    print("# LU: solves where R was not positive definite (Cholesky failed, LU used)")
    print(f"{'N':>5} {'model':>11} {'interactions':>14} {'solver':>9} {'search':>9} {'assembly':>9} "
          f"{'solve':>9} {'total':>9} {'CG its':>7} {'LU':>3} {'dense floor':>11}")
    pw, lub, sd = "pairwise", "lubrication", "stokesian"
    cases = [
        (64, np.inf, "dense", 5, pw), (512, np.inf, "dense", 1, pw),
        (64, 4.0, "sparse", 5, pw), (512, 4.0, "sparse", 2, pw),
        # (4096, cutoff 4a, CG) is left out: R is indefinite there and CG does not
        # converge (it stopped the run in the earlier results; docs/dynamics.md).
        (512, 4.0, "iterative", 2, pw),
        (64, 2.2, "sparse", 5, pw), (512, 2.2, "sparse", 3, pw), (4096, 2.2, "sparse", 2, pw),
        (4096, 2.2, "iterative", 2, pw), (4096, 3.0, "iterative", 2, pw),
        (64, 4.0, "sparse", 5, lub), (512, 4.0, "sparse", 2, lub),
        (512, 4.0, "iterative", 2, lub), (4096, 4.0, "iterative", 2, lub),
        (64, 3.0, "sparse", 5, lub), (512, 3.0, "sparse", 3, lub), (4096, 3.0, "sparse", 2, lub),
        (64, 4.0, "dense", 20, sd), (512, 4.0, "dense", 3, sd),
    ]
    for n, cutoff, solver, evals, hydro in (c for c in cases if c[4] in models):
        floor = ((11 if hydro == sd else 6) * n) ** 3 / 3 / rate
        r = per_evaluation(n, cutoff, solver, evals, hydro)
        label = ("every pair" if np.isinf(cutoff) else
                 f"cutoff {cutoff:g}a" if hydro == pw else f"r_lub {cutoff:g}a")
        if "failed" in r:
            print(f"{n:>5} {hydro:>11} {label:>14} {solver:>9}  failed: {r['failed'][:80]}",
                  flush=True)
            continue
        print(f"{n:>5} {hydro:>11} {label:>14} {solver:>9} {r['pairs']:9.2e} {r['assembly']:9.2e} "
              f"{r['solve']:9.2e} {r['wall']:9.2e} {r['iterations']:7.1f} "
              f"{r['indefinite']:>3.1f} {floor:11.2e}", flush=True)
    if pw not in models:
        return
    # N = 4096, cutoff 4a, sparse direct: R is indefinite here, so every evaluation is a
    # sparse LU (about a minute): one evaluation, timed alone.
    scene = Scene(n=4096, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, seed=1, cutoff=4.0,
                  solver="sparse", hydrodynamics=pw)
    sim = Simulation(scene)
    t0 = time.perf_counter()
    sim.velocities()
    r = sim.timings()
    print(f"{4096:>5} {pw:>11} {'cutoff 4a':>14} {'sparse':>9} {r['pairs']:9.2e} {r['assembly']:9.2e} "
          f"{r['solve']:9.2e} {time.perf_counter() - t0:9.2e} {0.0:7.1f} "
          f"{float(r['indefinite']):>3.1f} {(6 * 4096) ** 3 / 3 / rate:11.2e}  (one evaluation)")
    n = 4096
    print(f"{n:>5} {pw:>11} {'every pair':>14} {'dense':>9} {'(not run: R is 24576^2, 4.8 GB)':>41} "
          f"{(6 * n) ** 3 / 3 / rate:11.2e}")


if __name__ == "__main__":
    main()
