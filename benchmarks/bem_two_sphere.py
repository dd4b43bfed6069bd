"""Two rigid spheres: the 22 resistance functions from the BEM against the exact values.

Step 1 (slow) computes, for each separation s and level, the 22 functions with the
default grading, with the assembly/factorisation seconds, and stores them in
results/bem_two_sphere_raw.json (kept between runs; existing entries are reused; "machine"
names where they were computed).
Step 2 tabulates the relative error of each function (absolute error where |value| < 1e-2)
against the reference into results/bem_two_sphere.txt: resistance.md §5 tables for
s = 2.5, 3, 4, 6; the exact evaluator squirmers.resistance.scalars(s, exact=True) for
s = 2.01, 2.05, 2.1.

    OMP_NUM_THREADS=1 python benchmarks/bem_two_sphere.py [--tabulate]
"""

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from squirmers import bem, resistance

HERE = Path(__file__).parent
RAW = HERE / "results" / "bem_two_sphere_raw.json"
SEPARATIONS = [2.01, 2.05, 2.1, 2.5, 3.0, 4.0, 6.0]
LEVELS = [4, 5, 6, 8]
NAMES = bem.RESISTANCE_NAMES

# resistance.md §5 (7 digits).
TABLE = {
    2.5: [1.722667, -1.049752, 1.164865, -0.4010789, -0.124149, 0.2970307, 1.007016,
          -0.06484679, 1.052738, 0.04171539, 0.7840881, -1.023078, 0.04571447, -0.06778597,
          -0.003252912, 0.09010327, 1.250586, 0.3760426, 1.04541, -0.08596225, 1.002363,
          -0.02050416],
    3.0: [1.36848, -0.670175, 1.092102, -0.2971759, -0.05674648, 0.1853881, 1.001959,
          -0.03714535, 1.017986, 0.02166467, 0.3259383, -0.5302782, 0.01620443, -0.02899825,
          -0.001562357, 0.04815585, 1.085349, 0.182265, 1.01454, -0.06118966, 1.00052,
          -0.00822855],
    4.0: [1.16947, -0.4272119, 1.043303, -0.2044769, -0.02033142, 0.09815228, 1.000296,
          -0.0156307, 1.004226, 0.008458023, 0.1100275, -0.2553918, 0.00356419, -0.008485503,
          -0.0003312398, 0.01970061, 1.020603, 0.07424879, 1.002536, -0.03135616, 1.00005,
          -0.001953046],
    6.0: [1.067438, -0.262716, 1.017109, -0.1295731, -0.005516712, 0.04239851, 1.000023,
          -0.004629747, 1.000681, 0.002392469, 0.02863138, -0.1069162, 0.0004490619,
          -0.001599188, -3.114174e-05, 0.005794579, 1.003378, 0.02244379, 1.000219,
          -0.01054783, 1.000002, -0.0002572012],
}


def key(s, level):
    return f"{s:.4f}/{level}"


def machine():
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in cpu.splitlines()
                  if "Model name" in ln), "?")
    return f"{platform.machine()}, {os.cpu_count()} cores, {model}"


def compute():
    raw = json.loads(RAW.read_text()) if RAW.exists() else {}
    for level in LEVELS:
        for s in SEPARATIONS:
            k = key(s, level)
            if k in raw:
                continue
            raw.setdefault("machine", machine())
            t0 = time.perf_counter()
            p = bem.TwoSpheres(s, level=level, grading=None if level >= bem.required_level(s - 2)
                               else bem.default_grading(s - 2))
            r = p.resistance()
            raw[k] = dict(s=s, level=level, unknowns=p.num_unknowns, values=[r[n] for n in NAMES],
                          assembly_s=p.assembly_seconds, factor_s=p.factor_seconds,
                          total_s=time.perf_counter() - t0, matrix_mb=p.matrix_bytes / 2**20,
                          pole_size=p._cpp.pole_element_size(),
                          threads=os.environ.get("OMP_NUM_THREADS", "unset"))
            print(k, f"{raw[k]['total_s']:.1f}s", flush=True)
            RAW.write_text(json.dumps(raw, indent=1))
            del p
    return raw


def reference(s):
    """(values, source)."""
    if s in TABLE:
        return np.array(TABLE[s]), "resistance.md §5 table (7 digits)"
    v = resistance.scalars(s, exact=True)
    return np.array([float(v[n]) for n in NAMES]), "squirmers.resistance exact"


def tabulate(raw):
    out = [
        "# BEM two-sphere resistance functions (benchmarks/bem_two_sphere.py)",
        f"# BEM values and seconds computed on: {raw.get('machine', '?')} "
        "(results/bem_two_sphere_raw.json); references evaluated when tabulated",
        "# err = relative error (BEM - ref)/ref where |ref| >= 1e-2, else absolute error "
        "(marked a); default grading per gap",
        "# worst = max relative error over the functions with |ref| >= 1e-2",
        "# seconds: one thread, machine shared with other jobs; clean timings: bem_timing.txt",
    ]
    for s in SEPARATIONS:
        ref, src = reference(s)
        out.append(f"\n## s = {s} (gap {s - 2:g}); reference: {src}")
        levels = [lv for lv in LEVELS if key(s, lv) in raw]
        hdr = f"{'name':>6} {'reference':>14} " + " ".join(
            f"{'L' + str(lv):>11}" for lv in levels)
        out.append(hdr)
        worst = {lv: 0.0 for lv in levels}
        for i, n in enumerate(NAMES):
            row = f"{n:>6} {ref[i]:>14.7g} "
            for lv in levels:
                v = raw[key(s, lv)]["values"][i]
                if abs(ref[i]) >= 1e-2:
                    e = (v - ref[i]) / ref[i]
                    worst[lv] = max(worst[lv], abs(e))
                    row += f" {e:>10.2e} "
                else:
                    row += f" {v - ref[i]:>10.2e}a"
            out.append(row)
        pad = f"{'':>14} "
        out.append(f"{'worst':>6} {pad}" + " ".join(f"{worst[lv]:>11.2e}" for lv in levels))
        out.append(f"{'N':>6} {pad}" + " ".join(
            f"{raw[key(s, lv)]['unknowns']:>11d}" for lv in levels))
        out.append(f"{'asm s':>6} {pad}" + " ".join(
            f"{raw[key(s, lv)]['assembly_s']:>11.2f}" for lv in levels))
        out.append(f"{'LU s':>6} {pad}" + " ".join(
            f"{raw[key(s, lv)]['factor_s']:>11.2f}" for lv in levels))
        out.append(f"{'MB':>6} {pad}" + " ".join(
            f"{raw[key(s, lv)]['matrix_mb']:>11.0f}" for lv in levels))
    text = "\n".join(out) + "\n"
    (HERE / "results" / "bem_two_sphere.txt").write_text(text)
    print(text)


if __name__ == "__main__":
    raw = json.loads(RAW.read_text()) if "--tabulate" in sys.argv else compute()
    tabulate(raw)
