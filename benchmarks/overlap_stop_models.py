"""Is the default model's stop of the baseline (seed 1, t = 55.01) the step or the model?
From the frame at t = 55.0 of examples/baseline.toml, seed 1 (the last frame before the stop,
benchmarks/scenes/baseline_seed1_t55.npz, written from that run file), each hydrodynamic
model runs 0.5 time units with AB4 at the baseline's dt = 5e-4 (pairwise also at a quarter
of it): where it stops, or that it completes, the smallest gap, CPU seconds.

Usage: OMP_NUM_THREADS=1 python benchmarks/overlap_stop_models.py
           > benchmarks/results/overlap_stop_models.txt
"""
import pathlib
import time

import numpy as np

import squirmers
from squirmers import scene_file

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main() -> None:
    state = np.load(ROOT / "benchmarks/scenes/baseline_seed1_t55.npz")
    t0 = float(state["t"])
    scene = scene_file.load(ROOT / "examples/baseline.toml").scene
    print(f"# examples/baseline.toml (seed 1) from its frame at t = {t0}, AB4 dt = {scene.dt}, "
          f"t = {t0}...{t0 + 0.5}")
    for hydro, dt in (("pairwise", scene.dt), ("pairwise", scene.dt / 4),
                      ("lubrication", scene.dt), ("stokesian", scene.dt)):
        s = scene.copy()
        s.hydrodynamics = hydro
        s.dt = dt
        sim = squirmers.Simulation(s)
        sim.set_state(state["positions"], state["orientations"], t0)
        c0 = time.process_time()
        outcome = "completed"
        try:
            for k in range(1, 51):
                sim.advance(t0 + 0.01 * k, record_every=1000)
        except squirmers.SimulationError as err:
            outcome = f"stopped: {err}"
        print(f"{hydro:>11} dt {dt:.3g}: t = {sim.state.t:.4f}, smallest gap {sim.min_gap_seen:.3g}, "
              f"cpu {time.process_time() - c0:.1f} s, {outcome}", flush=True)


if __name__ == "__main__":
    main()
