"""Cost per separation of the two-sphere solver at the default level (what the pair
database pays ~50-100 times): assembly, the two half-size LU factorisations, one solve,
and the 12 right-hand sides of a database entry (5 squirming + 7 rigid), for 1 and 2
OpenMP threads. Median of 3 runs each (each run in a fresh process, since the OpenMP
thread count is fixed at start-up). Writes results/bem_timing.txt.

    python benchmarks/bem_timing.py
"""

import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, sys, time
import numpy as np
from squirmers import bem
s, level = float(sys.argv[1]), int(sys.argv[2])
t0 = time.perf_counter()
p = bem.TwoSpheres(s, level=level)
t_build = time.perf_counter() - t0
u = p.squirmer_slip(0, p.d, 1.0, 0.0)
z = np.zeros_like(u)
t0 = time.perf_counter()
for _ in range(5):
    p.solve(u, z)
t_solve = (time.perf_counter() - t0) / 5
t0 = time.perf_counter()
p.resistance()
t_res = time.perf_counter() - t0
print(json.dumps(dict(asm=p.assembly_seconds, lu=p.factor_seconds, build=t_build, solve=t_solve,
                      res7=t_res, n=p.num_unknowns, mb=p.matrix_bytes / 2**20)))
"""


def run(s, level, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    out = subprocess.run([sys.executable, "-c", CHILD, str(s), str(level)], env=env,
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    from squirmers import bem  # noqa: PLC0415

    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in cpu.splitlines()
                  if "Model name" in ln), "?")
    load = os.getloadavg()[0]
    lines = ["# Two-sphere BEM cost per separation (benchmarks/bem_timing.py), median of 3 runs",
             f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; "
             f"load average at start {load:.2f} (the machine is shared: other jobs run too)",
             "# build = assembly + LU (both half systems); solve = one RHS (both spheres); "
             "entry = build + 12 RHS",
             f"{'s':>5} {'level':>5} {'thr':>3} {'unknowns':>8} {'MB':>6} {'asm_s':>7} {'LU_s':>7} "
             f"{'solve_s':>8} {'entry_s':>8}"]
    level = bem.DEFAULT_PAIR_LEVEL
    for s in (2.05, 3.0):
        for thr in (1, 2):
            rs = [run(s, level, thr) for _ in range(3)]
            med = {k: statistics.median(r[k] for r in rs) for k in rs[0]}
            entry = med["build"] + 12 * med["solve"]
            lines.append(f"{s:>5} {level:>5} {thr:>3} {int(med['n']):>8} {med['mb']:>6.0f} "
                         f"{med['asm']:>7.2f} {med['lu']:>7.2f} {med['solve']:>8.3f} {entry:>8.2f}")
            print(lines[-1], flush=True)
    text = "\n".join(lines) + "\n"
    (Path(__file__).parent / "results" / "bem_timing.txt").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
