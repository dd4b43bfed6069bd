"""Cost of the run-file knobs (frame_interval, restart_every, record): seconds to append one
frame (every element, flushed) and to write one restart state (two flushes), for N = 64
with the stress recorded, against the cost of the frame's simulation (one engine step, and
the per-frame stress evaluation) measured on the same machine.

Usage: python benchmarks/runfile_overhead.py  (writes to a temporary folder)
"""

import statistics
import tempfile
import time
from pathlib import Path

from squirmers import _core, pairdb, runfile, scene_file


def main():
    spec = scene_file.loads('[scene]\nseed = 1\nhydrodynamics = "pairwise"\n[run]\nt_end = 100.0\n')
    table = pairdb.table_for(spec.scene)
    runner = _core.run.Runner(spec.scene.to_core(), spec.run.to_core(), table)
    t0 = time.perf_counter()
    frame0 = runner.next_frame()  # frame 0: no steps, the stress evaluation only
    stress_s = time.perf_counter() - t0
    cp = runner.checkpoint()
    sim = _core.dynamics.Simulation(spec.scene.to_core(), table)
    sim.advance(0.004, 1000)  # past the RK4 start
    steps = []
    for _ in range(20):
        t1 = time.perf_counter()
        sim.advance(sim.state()[2] + spec.scene.dt, 1000)
        steps.append(time.perf_counter() - t1)
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "bench.h5"
        runfile.create(path, spec)
        append, restart = [], []
        with runfile.RunFile(path, "r+") as f:
            for k in range(200):
                frame = dict(frame0, index=k, step=100 * k, t=0.1 * k)
                t1 = time.perf_counter()
                f.append(frame)
                append.append(time.perf_counter() - t1)
                t1 = time.perf_counter()
                f.write_restart(cp, k)
                restart.append(time.perf_counter() - t1)
        size = path.stat().st_size
    step = statistics.median(steps)
    a, r = statistics.median(append), statistics.median(restart)
    print("N = 64, c = 0.1, every pair (the baseline scene); medians")
    print(f"  engine step (AB4, dt = 1e-3)      {1e3 * step:8.3f} ms")
    print(f"  stress evaluation per frame       {1e3 * stress_s:8.3f} ms (one sample)")
    print(f"  append one frame (h5py, flushed)  {1e3 * a:8.3f} ms")
    print(f"  write one restart state           {1e3 * r:8.3f} ms")
    print(f"  file size per frame               {size / 200 / 1024:8.1f} KiB")
    per = 100 * step  # the default frame interval 0.1 = 100 steps
    print(f"  overhead at frame_interval = 0.1, restart_every = 1: "
          f"{100 * (a + r + stress_s) / per:.2f} % of the frame's simulation")
    print(f"  (ratio restart / step = {r / step:.2f}; restart_every = 1 is affordable)")


if __name__ == "__main__":
    main()
