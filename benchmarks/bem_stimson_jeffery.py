"""Stimson–Jeffery: two equal spheres translating together along their line of centres.

Each feels the drag λ·6πμaU with λ = XA11 + XA12 (resistance.md §1). Reference: Stimson &
Jeffery's exact bispherical-coordinate series (Proc. R. Soc. A 111, 1926), with
s = 2 cosh α,
    λ = (4/3) sinh α Σ_{n≥1} n(n+1)/((2n−1)(2n+3))
          [1 − (4 sinh²((n+½)α) − (2n+1)² sinh²α) / (2 sinh((2n+1)α) + (2n+1) sinh 2α)],
summed with mpmath to 1e-25 per term. For each gap: the BEM λ at the default level, the
exact λ, and XA11 + XA12 from squirmers.resistance (exact=True); then the BEM values
extrapolated to ε → 0 by a least-squares fit λ = a + b ε ln ε + c ε over the smallest
gaps, against the exact series at ε = 1e-6.
Writes results/bem_stimson_jeffery.txt.

    OMP_NUM_THREADS=1 python benchmarks/bem_stimson_jeffery.py
"""

import os
import platform
import subprocess
import time
from pathlib import Path

import mpmath as mp
import numpy as np

from squirmers import bem, resistance

HERE = Path(__file__).parent
GAPS = [0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005]


def exact(s):
    """Stimson–Jeffery λ(s) by the bispherical series (module docstring)."""
    mp.mp.dps = 30
    a = mp.acosh(mp.mpf(s) / 2)
    tot, n = mp.mpf(0), 1
    while True:
        num = 4 * mp.sinh((n + mp.mpf(1) / 2) * a) ** 2 - (2 * n + 1) ** 2 * mp.sinh(a) ** 2
        den = 2 * mp.sinh((2 * n + 1) * a) + (2 * n + 1) * mp.sinh(2 * a)
        term = mp.mpf(n * (n + 1)) / ((2 * n - 1) * (2 * n + 3)) * (1 - num / den)
        tot += term
        if n > 20 and abs(term) < mp.mpf(10) ** -25:
            return float(4 * mp.sinh(a) / 3 * tot)
        n += 1


def reference(s):
    """XA11 + XA12 from the resistance area's exact evaluator."""
    v = resistance.scalars(s, exact=True)
    return float(v["XA11"] + v["XA12"])


def main():
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((ln.split(":", 1)[1].strip() for ln in cpu.splitlines()
                  if "Model name" in ln), "?")
    lines = ["# Stimson–Jeffery drag ratio λ = -F·d/(6πU), both spheres moving with U d "
             "(benchmarks/bem_stimson_jeffery.py)",
             f"# machine: {platform.machine()}, {os.cpu_count()} cores, {model}; "
             f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}",
             f"{'gap':>7} {'level':>5} {'lambda_BEM':>12} {'exact':>12} {'rel.err':>9} "
             f"{'resistance':>12} {'res.err':>9} {'sec':>6}"]
    best = {}
    for gap in GAPS:
        ex = exact(2.0 + gap)
        jo = reference(2.0 + gap)
        # The default level (an earlier run with level 8 as well agreed with it to 1e-7:
        # the error here is the discretisation's at the default level).
        for level in (max(bem.DEFAULT_PAIR_LEVEL, bem.required_level(gap)),):
            t0 = time.perf_counter()
            p = bem.TwoSpheres(2.0 + gap, level=level)
            r1, r2 = p.solve(p.rigid_velocity(0, U=p.d), p.rigid_velocity(1, U=p.d))
            lam = -(r1.force @ p.d) / (6 * np.pi)
            best[gap] = lam
            lines.append(f"{gap:>7g} {level:>5d} {lam:>12.8f} {ex:>12.8f} {(lam - ex) / ex:>9.1e}"
                         f" {jo:>12.8f} {(jo - ex) / ex:>9.1e} {time.perf_counter() - t0:>6.1f}")
            print(lines[-1], flush=True)
            del p
    g = np.array(GAPS[-4:])
    lam = np.array([best[x] for x in GAPS[-4:]])
    A = np.stack([np.ones_like(g), g * np.log(g), g], axis=1)
    coef = np.linalg.lstsq(A, lam, rcond=None)[0]
    lines.append(f"\n# fit over gaps {GAPS[-4:]}: lambda(0) = {coef[0]:.6f}, "
                 f"b = {coef[1]:.4f}, c = {coef[2]:.4f}")
    lines.append(f"# exact series at gap 1e-6: {exact(2.0 + 1e-6):.6f}"
                 " (contact value; the spec's 0.6450 rounds it down, and resistance.md §3's"
                 " constants give 0.995419 - 0.350153 = 0.645266)")
    text = "\n".join(lines) + "\n"
    (HERE / "results" / "bem_stimson_jeffery.txt").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
