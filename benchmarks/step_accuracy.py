"""Trajectory error against step size (AB4) and tolerance (Dormand-Prince 5(4)) against
cost, on a dense scene with near contacts: the table the default step is chosen from.

Scene: the paper's c = 0.1 (N = 64), Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000, every
pair interacting, from a random start with surface gaps >= 1e-3 (seed 1), run to t = T.
Reference: Dormand-Prince at tol = 1e-10. Error: max over particles of |x - x_ref| (in a)
and |e - e_ref| at t = T; cost: force-balance evaluations and seconds. A failed run (a step
that would overlap, or step underflow) is listed as such.

Usage: python benchmarks/step_accuracy.py > benchmarks/results/step_accuracy.txt
"""

from __future__ import annotations

import os
import platform
import subprocess
import time

import numpy as np

from squirmers import Scene, Simulation, SimulationError

T = 0.5


def scene(**kw) -> Scene:
    # The solitary squirming model: the committed table predates the pair database; the
    # pair-database step is benchmarks/pairdb_step.py.
    base = dict(n=64, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, alpha2=1000.0, seed=1,
                initial_min_gap=1e-3, squirming="solitary", hydrodynamics="pairwise")
    base.update(kw)
    return Scene(**base)


def run(s: Scene):
    sim = Simulation(s)
    t0 = time.perf_counter()
    try:
        sim.advance(T, 1_000_000)
    except SimulationError as err:
        return None, sim, time.perf_counter() - t0, str(err)
    return sim.state, sim, time.perf_counter() - t0, ""


def main() -> None:
    model = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in model.splitlines()
                  if ln.startswith("Model name")), platform.processor())
    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; one thread")
    ref, rsim, rsec, msg = run(scene(integrator="dopri5", tol=1e-10, dt=1e-3))
    assert ref is not None, msg
    print(f"# scene: N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000, t = 0..{T}")
    print(f"# reference: dopri5 tol 1e-10, {rsim.evaluations} evaluations, {rsec:.1f} s, "
          f"smallest gap over the run {rsim.min_gap_seen:.3e}")
    print(f"{'scheme':>8} {'dt/tol':>9} {'evals':>7} {'seconds':>8} {'err x':>9} {'err e':>9} "
          f"{'min gap':>9}  note")
    for dt in (1e-2, 5e-3, 2.5e-3, 1.25e-3, 6.25e-4):
        st, sim, sec, msg = run(scene(integrator="ab4", dt=dt))
        if st is None:
            print(f"{'ab4':>8} {dt:9.1e} {sim.evaluations:7d} {sec:8.2f} {'-':>9} {'-':>9} "
                  f"{sim.min_gap_seen:9.2e}  failed: {msg[:90]}", flush=True)
            continue
        ex = np.abs(st.positions - ref.positions).max()
        ee = np.abs(st.orientations - ref.orientations).max()
        print(f"{'ab4':>8} {dt:9.1e} {sim.evaluations:7d} {sec:8.2f} {ex:9.2e} {ee:9.2e} "
              f"{sim.min_gap_seen:9.2e}", flush=True)
    for tol in (1e-4, 1e-5, 1e-6, 1e-7, 1e-8):
        st, sim, sec, msg = run(scene(integrator="dopri5", tol=tol, dt=1e-3))
        if st is None:
            print(f"{'dopri5':>8} {tol:9.1e} {sim.evaluations:7d} {sec:8.2f} {'-':>9} {'-':>9} "
                  f"{sim.min_gap_seen:9.2e}  failed: {msg[:90]}", flush=True)
            continue
        ex = np.abs(st.positions - ref.positions).max()
        ee = np.abs(st.orientations - ref.orientations).max()
        print(f"{'dopri5':>8} {tol:9.1e} {sim.evaluations:7d} {sec:8.2f} {ex:9.2e} {ee:9.2e} "
              f"{sim.min_gap_seen:9.2e}  rejected {sim.rejected_steps}", flush=True)


if __name__ == "__main__":
    main()
