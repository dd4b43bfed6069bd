"""Squirmer next to an inert sphere, both held: the 22 pair functions of squirming.md §1.

Sphere 1 squirms (mode 1: B1 = 1, e = d and e = t ⊥ d; mode 2: B2 = 1 with E of the dd, d⊥
and ⊥⊥ types, u_s = −P·E·r̂, given as a general nodal field), sphere 2 is inert; forces in
μaB, torques and stresslets in μa²B. For each gap: the functions, and the slope
−dX/d ln ε between the two smallest gaps against the lubrication coefficients of
squirming.md §2 (3π for X^F1_1, πfor Y^F1_1, ...). Writes results/bem_squirming.txt.

    OMP_NUM_THREADS=1 python benchmarks/bem_squirming.py
"""

import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

from squirmers import bem

PI = np.pi
GAPS = [4.0, 1.0, 0.3, 0.1, 0.05, 0.02, 0.01]
NAMES = ["XF1_1", "XF1_2", "YF1_1", "YF1_2", "YL1_1", "YL1_2", "XS1_1", "XS1_2", "YS1_1",
         "YS1_2", "XF2_1", "XF2_2", "YF2_1", "YF2_2", "YL2_1", "YL2_2", "XS2_1", "XS2_2",
         "YS2_1", "YS2_2", "ZS2_1", "ZS2_2"]
# squirming.md §2 lubrication slopes (coefficient of L = ln 1/ε); None: no claim.
CLAIM = {"XF1_1": 3 * PI, "XF1_2": -3 * PI, "YF1_1": PI, "YF1_2": -PI, "YL1_1": 8 * PI / 5,
         "YL1_2": 2 * PI / 5, "XF2_1": 9 * PI / 2, "XF2_2": -9 * PI / 2, "XS1_1": 3 * PI,
         "YS1_1": PI / 2, "XS2_1": 3 * PI, "YS2_1": PI / 2, "ZS2_1": 0.0}


def functions(p):
    d = p.d
    t = np.cross(d, [0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.cross(d, [1.0, 0.0, 0.0])
    t /= np.linalg.norm(t)
    t2 = np.cross(d, t)
    Q = np.outer(d, d) - np.eye(3) / 3
    Edt = np.outer(d, t) + np.outer(t, d)
    Ett = np.outer(t, t2) + np.outer(t2, t)
    x = p.nodes(0) - p.centres[0]
    zero = np.zeros_like(x)

    def mode2(E):  # u_s = −P·E·r̂ on sphere 1 (B2 = 1)
        Er = x @ E.T
        u = -(Er - x * np.sum(x * Er, axis=1, keepdims=True))
        return p.solve(np.ascontiguousarray(u), zero)

    def dd(a, b):
        return float(np.sum(a * b))

    f = {}
    r = p.squirming(d, B1=1.0)
    for a in (0, 1):
        f[f"XF1_{a + 1}"] = r[a].force @ d
        f[f"XS1_{a + 1}"] = dd(r[a].stresslet, Q) / (2 / 3)
    r = p.squirming(t, B1=1.0)
    for a in (0, 1):
        f[f"YF1_{a + 1}"] = r[a].force @ t
        f[f"YL1_{a + 1}"] = r[a].torque @ np.cross(d, t)
        f[f"YS1_{a + 1}"] = dd(r[a].stresslet, Edt) / 2
    r = mode2(Q)  # E_dd = 2/3: F = X^F2 (2/3) d, S = X^S2 (dd − I/3)
    for a in (0, 1):
        f[f"XF2_{a + 1}"] = (r[a].force @ d) / (2 / 3)
        f[f"XS2_{a + 1}"] = dd(r[a].stresslet, Q) / (2 / 3)
    r = mode2(Edt)  # E_d⊥ = t
    for a in (0, 1):
        f[f"YF2_{a + 1}"] = r[a].force @ t
        f[f"YL2_{a + 1}"] = r[a].torque @ np.cross(d, t)
        f[f"YS2_{a + 1}"] = dd(r[a].stresslet, Edt) / 2
    r = mode2(Ett)  # E_⊥⊥ = Ett
    for a in (0, 1):
        f[f"ZS2_{a + 1}"] = dd(r[a].stresslet, Ett) / 2
    return f


def main():
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in cpu.splitlines()
                  if "Model name" in ln), "?")
    lines = ["# Squirmer (sphere 1) next to an inert sphere, both held (benchmarks/bem_squirming.py)",
             f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; "
             f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}",
             "# units μaB (F), μa²B (L, S); solitary limits XF1_1 = YF1_1 = XS2_1 = YS2_1 = "
             f"ZS2_1 = 4π = {4 * PI:.6f}",
             "# levels: default (max(DEFAULT_PAIR_LEVEL, required_level)) and 8 for gaps <= 0.1"]
    res = {}
    for gap in GAPS:
        # The default level, and level 8 near contact to show convergence.
        base = max(bem.DEFAULT_PAIR_LEVEL, bem.required_level(gap))
        for level in sorted({base, 8} if gap <= 0.1 else {base}):
            t0 = time.perf_counter()
            p = bem.TwoSpheres(2.0 + gap, level=level, direction=(0.0, 0.0, 1.0))
            res[(gap, level)] = functions(p)
            print(f"gap {gap} level {level}: {time.perf_counter() - t0:.1f}s", flush=True)
            del p
    keys = sorted(res, key=lambda k: (-k[0], k[1]))
    lines.append(f"{'name':>6} " + " ".join(f"{f'e={g:g},L{lv}':>13}" for g, lv in keys))
    for n in NAMES:
        lines.append(f"{n:>6} " + " ".join(f"{res[k][n]:>13.6g}" for k in keys))
    lines.append("\n# lubrication slope -dX/d ln(eps) between the two smallest gaps (finest level) "
                 "vs squirming.md §2 claim")
    g1, g2 = GAPS[-2], GAPS[-1]
    lv1 = max(k[1] for k in keys if k[0] == g1)
    lv2 = max(k[1] for k in keys if k[0] == g2)
    for n in NAMES:
        slope = (res[(g2, lv2)][n] - res[(g1, lv1)][n]) / np.log(g1 / g2)
        claim = CLAIM.get(n)
        c = f"{claim:>10.4f}" if claim is not None else f"{'-':>10}"
        lines.append(f"{n:>6} slope {slope:>10.4f}  claim {c}")
    text = "\n".join(lines) + "\n"
    (Path(__file__).parent / "results" / "bem_squirming.txt").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
