"""How much the front door's <H> moves when its start moves: the measurement behind the
stored regression's tolerance (tests/test_regression.py).

Scene: examples/quick.toml (the default scene: N = 64, c = 0.1, Sq = 1, beta = 5, the pair
database, AB4 dt = 5e-4, t = 0-2, <H> over the stress samples at t = 1.0, 1.1, ..., 2.0), with
the hydrodynamics given. Each run starts from the seed's random configuration with every
position coordinate displaced by +-delta (signs random, seeded; orientations kept: a uniform
displacement would be nearly a symmetry of the periodic box and measure only rounding);
the table gives
max_ij |<H>_ij(delta) - <H>_ij(0)| and its ratio to delta (the amplification).

Usage: OMP_NUM_THREADS=1 python benchmarks/regression_sensitivity.py [--hydrodynamics stokesian]
       > benchmarks/results/regression_sensitivity.txt
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from squirmers import Simulation, scene_file  # noqa: E402
from squirmers.stress import Rheometer  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def mean_h(scene, t_end: float, average_from: float, every: int) -> np.ndarray:
    """<H> (3 x 3, mu a^3 gamma-dot) over the samples with t >= average_from."""
    rec = Rheometer(scene).run(t_end, sample_every=every)
    return rec.total[rec.t >= average_from - 1e-12].mean(axis=0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hydrodynamics", default="stokesian")
    ap.add_argument("--deltas", nargs="+", type=float, default=[1e-13, 1e-10])
    args = ap.parse_args()
    spec = scene_file.load(ROOT / "examples/quick.toml")
    scene = dataclasses.replace(spec.scene, hydrodynamics=args.hydrodynamics)
    start = Simulation(scene).state
    signs = np.random.default_rng(2026).choice([-1.0, 1.0], size=start.positions.shape)
    every = round(spec.run.frame_interval / scene.dt)
    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores, one thread; "
          f"examples/quick.toml, hydrodynamics = {args.hydrodynamics}")
    print(f"# {'delta':>8} {'max|d<H>|':>12} {'ratio':>10} {'cpu s':>8}")
    ref = None
    for delta in [0.0, *args.deltas]:
        moved = dataclasses.replace(scene, initial="explicit",
                                    positions=start.positions + delta * signs,
                                    orientations=start.orientations)
        c0 = time.process_time()
        h = mean_h(moved, spec.run.t_end, spec.run.average_from, every)
        cpu = time.process_time() - c0
        if ref is None:
            ref = h
            print(f"  {0.0:8.0e} {'(reference)':>12} {'':>10} {cpu:8.1f}   <H_xy> = {h[0, 1]:.10f}",
                  flush=True)
            continue
        d = np.abs(h - ref).max()
        print(f"  {delta:8.0e} {d:12.3e} {d / delta:10.3e} {cpu:8.1f}", flush=True)


if __name__ == "__main__":
    main()
