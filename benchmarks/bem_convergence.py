"""Single-sphere convergence of the BEM (squirming.md §4 exact checks).

For each level: unknowns, the relative error of the six exact results, the observed order
of convergence against the previous level (h ∝ 1/level), assembly and factorisation
seconds, and the bytes of the stored matrices (the memory that matters; the process peak
RSS is printed too). Writes benchmarks/results/bem_convergence.txt.

    OMP_NUM_THREADS=1 python benchmarks/bem_convergence.py [levels...]
"""

import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from squirmers import bem

PI = np.pi


def errors(level):
    t0 = time.perf_counter()
    s = bem.OneSphere(level=level, centre=(0.3, -0.2, 0.1))
    t_build = time.perf_counter() - t0
    U, W = np.array([1.0, 0.5, -0.3]), np.array([0.2, 1.0, 0.4])
    E = np.array([[1.0, 0.3, 0.0], [0.3, -0.4, 0.2], [0.0, 0.2, -0.6]])
    e = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    Q = np.outer(e, e) - np.eye(3) / 3

    def rel(a, b):
        return np.linalg.norm(a - b) / np.linalg.norm(b)

    t0 = time.perf_counter()
    out = {
        "F_transl": rel(s.solve(s.rigid_velocity(0, U=U)).force, -6 * PI * U),
        "L_rot": rel(s.solve(s.rigid_velocity(0, Omega=W)).torque, -8 * PI * W),
        "S_strain": rel(s.solve(s.linear_velocity(0, -E)).stresslet, 20 * PI / 3 * E),
        "F_squirm": rel(s.solve(s.squirmer_slip(0, e, 1.0, 0.0)).force, 4 * PI * e),
    }
    r = s.solve(s.squirmer_slip(0, e, 0.0, 1.0))
    sc = np.linalg.norm(4 * PI * Q)
    out["S_squirm"] = np.linalg.norm(r.stresslet - 4 * PI * Q) / sc
    out["S_sq_trac"] = np.linalg.norm(r.stresslet_traction - 12 * PI / 5 * Q) / sc
    out["S_sq_vel"] = np.linalg.norm(r.stresslet_velocity - 8 * PI / 5 * Q) / sc
    t_solve = (time.perf_counter() - t0) / 6
    return s, out, t_build, t_solve


def main(levels):
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in cpu.splitlines()
                  if "Model name" in ln), "?")
    lines = [
        "# BEM single-sphere convergence (benchmarks/bem_convergence.py)",
        f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; "
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}",
        "# relative errors of: F translating (-6πU), L rotating (-8πΩ), S held in strain "
        "((20/3)πE),",
        "#   held squirmer F (4πB1 e), squirmer stresslet 4πB2 E and its traction (12π/5) and "
        "velocity (8π/5) parts",
        "# p_X = observed order of X against the previous level (h ∝ 1/level);"
        " MB = stored matrices; RSS = process peak",
    ]
    keys = ["F_transl", "L_rot", "S_strain", "F_squirm", "S_squirm", "S_sq_trac", "S_sq_vel"]
    head = f"{'level':>5} {'unknowns':>8} " + " ".join(f"{k:>10}" for k in keys)
    head += f" {'p_L':>5} {'p_Ssq':>5} {'asm_s':>7} {'fact_s':>7} {'solve_s':>7} {'MB':>7} {'RSS_MB':>7}"
    lines.append(head)
    print("\n".join(lines), flush=True)
    prev = None
    for lev in levels:
        s, e, tb, ts = errors(lev)
        pl = ps = float("nan")
        if prev is not None:
            f = np.log(lev / prev[0])
            pl = np.log(prev[1]["L_rot"] / e["L_rot"]) / f
            ps = np.log(prev[1]["S_squirm"] / e["S_squirm"]) / f
        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        row = f"{lev:>5} {s.num_unknowns:>8} " + " ".join(f"{e[k]:>10.3e}" for k in keys)
        row += (f" {pl:>5.2f} {ps:>5.2f} {s.assembly_seconds:>7.2f} {s.factor_seconds:>7.2f}"
                f" {ts:>7.3f} {s.matrix_bytes / 2**20:>7.0f} {rss:>7.0f}")
        lines.append(row)
        print(row, flush=True)
        prev = (lev, e)
        del s
    out = Path(__file__).parent / "results" / "bem_convergence.txt"
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [1, 2, 3, 4, 6, 8])
