"""Paper appendices A and B: the instantaneous viscosity of 64 inert spheres (no time
stepping), from the pairwise-additive R, Phi, R_SU, R_SE of model.md §3, §7.

A: simple cubic lattice (4 x 4 x 4), c = 0.01 ... 0.3, against the exact periodic mu_off of
   validation.md (shear along the lattice axes).
B: random sequential addition (hard spheres, no minimum gap), 300 realisations per c,
   c = 0.025 ... 0.1, against 1 + 2.5c + 5.0c^2; the c^2 coefficient fitted with its error.

The pairwise-additive R of 64 spheres with every minimum-image pair is indefinite (three
negative eigenvalues, the collective translations: benchmarks/r_collective_modes.cpp), so the
'all pairs' rows solve R U* = Phi:E by LU; rows with a cutoff use Cholesky where R is
positive definite and count the realisations where it is not.

    python benchmarks/appendix_ab.py [--realisations 300] > benchmarks/results/appendix_ab.txt

The lubrication-dynamics variants (hydrodynamics = "lubrication": isolated spheres plus the
near-pair R2B − R2B∞ within r_lub, positive definite, docs/dynamics.md "Hydrodynamic models"):

    python benchmarks/appendix_ab.py --hydrodynamics lubrication \
        > benchmarks/results/appendix_ab_lubrication.txt

The Stokesian-dynamics variant (hydrodynamics = "stokesian": the inverse of the Ewald-summed
far-field mobility of the periodic box plus the near-pair R2B − R2B∞ within r_lub,
docs/dynamics.md "Ewald summation"):

    python benchmarks/appendix_ab.py --hydrodynamics stokesian --realisations 100 \
        > benchmarks/results/appendix_ab_stokesian.txt
"""

from __future__ import annotations

import argparse
import math
import platform
import subprocess
import time

import numpy as np

import squirmers
from squirmers import analysis
from squirmers.stress import StressEvaluator

MU_OFF = {0.01: 1.024813, 0.05: 1.121680, 0.10: 1.241420, 0.15: 1.364739, 0.20: 1.497087,
          0.25: 1.645049, 0.30: 1.817828}  # validation.md, exact periodic solution


def machine() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        return platform.machine() + ", " + next(
            line.split(":", 1)[1].strip() for line in out.splitlines()
            if line.startswith("Model name"))
    except (OSError, StopIteration):
        return platform.machine()


def scene(c: float, cutoff: float, initial: str, seed: int = 0,
          hydrodynamics: str = "pairwise") -> squirmers.Scene:
    side = squirmers.Scene(c=c).side
    if hydrodynamics in ("lubrication", "stokesian"):
        return squirmers.Scene(n=64, c=c, Sq=0.0, initial=initial, initial_min_gap=0.0,
                               seed=seed, hydrodynamics=hydrodynamics, r_lub=cutoff)
    return squirmers.Scene(n=64, c=c, Sq=0.0, initial=initial, initial_min_gap=0.0,
                           seed=seed, cutoff=cutoff if cutoff < 0.5 * side else math.inf,
                           hydrodynamics="pairwise")


def eta_of(sc: squirmers.Scene, factorisation: str):
    from squirmers import _core

    x, e, t, _, _ = _core.stress.Rheometer(sc.to_core()).state()
    H = StressEvaluator(sc, factorisation)(x, e, t).mean()
    return analysis.rheology(H, sc.c).eta_xy


VARIANTS = (("all pairs, LU", math.inf, "lu", "pairwise"), ("cutoff 4, LU", 4.0, "lu", "pairwise"),
            ("cutoff 3, Cholesky", 3.0, "cholesky", "pairwise"))
LUBRICATION_VARIANTS = (("lubrication r_lub 4, Cholesky", 4.0, "cholesky", "lubrication"),
                        ("lubrication r_lub 3, Cholesky", 3.0, "cholesky", "lubrication"))
STOKESIAN_VARIANTS = (("stokesian r_lub 4, Ewald", 4.0, "cholesky", "stokesian"),)


def appendix_a(variants) -> list[str]:
    lines = ["## Appendix A: simple cubic lattice, N = 64, eta_xy/mu",
             "# c  exact_mu_off  " + "  ".join(f"[{v[0]}]" for v in variants) +
             f"  (relative error of [{variants[0][0]}] vs exact)"]
    for c, exact in MU_OFF.items():
        vals = []
        for _, cut, fac, hydro in variants:
            try:
                vals.append(eta_of(scene(c, cut, "lattice", hydrodynamics=hydro), fac))
            except RuntimeError:
                vals.append(float("nan"))
        rel = (vals[0] - exact) / exact
        lines.append(f"{c:.2f}  {exact:.6f}  " + "  ".join(f"{v:.6f}" for v in vals) +
                     f"  {rel:+.2%}")
    return lines


def fit_k(c, eta, err):
    """Weighted least squares of (eta - 1 - 2.5c) = k c^2 and = k c^2 + m c^3."""
    y = eta - 1.0 - 2.5 * c
    w = 1.0 / err**2
    out = {}
    for name, cols in (("k c^2", [c**2]), ("k c^2 + m c^3", [c**2, c**3])):
        a = np.stack(cols, axis=1)
        cov = np.linalg.inv(a.T @ (w[:, None] * a))
        coef = cov @ (a.T @ (w * y))
        chi2 = float(np.sum(w * (y - a @ coef) ** 2))
        out[name] = (coef, np.sqrt(np.diag(cov)), chi2, len(c) - len(cols))
    return out


def appendix_b(realisations: int, variants) -> list[str]:
    cs = np.array([0.025, 0.05, 0.075, 0.1])
    lines = [f"## Appendix B: random sequential addition, N = 64, {realisations} realisations",
             "# variant  c  eta_xy  standard_error  1+2.5c+5c^2  failed(not PD)"]
    for label, cut, fac, hydro in variants:
        means, errs = [], []
        for c in cs:
            vals, failed = [], 0
            for k in range(realisations):
                try:
                    vals.append(eta_of(scene(c, cut, "random", seed=1000 + k, hydrodynamics=hydro),
                                       fac))
                except RuntimeError:
                    failed += 1
            m, e = analysis.seed_average(np.array(vals))
            means.append(m)
            errs.append(e)
            lines.append(f"[{label}]  {c:.3f}  {m:.6f}  {e:.2g}  {1 + 2.5 * c + 5 * c * c:.6f}"
                         f"  {failed}")
        for name, (coef, sd, chi2, dof) in fit_k(cs, np.array(means), np.array(errs)).items():
            lines.append(f"[{label}]  fit eta - 1 - 2.5c = {name}: " +
                         ", ".join(f"{v:.3f} +- {s:.3f}" for v, s in zip(coef, sd)) +
                         f"  (chi2 = {chi2:.2f}, dof = {dof})")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--realisations", type=int, default=300)
    ap.add_argument("--hydrodynamics", choices=("pairwise", "lubrication", "stokesian"),
                    default="pairwise")
    args = ap.parse_args()
    variants = {"pairwise": VARIANTS, "lubrication": LUBRICATION_VARIANTS,
                "stokesian": STOKESIAN_VARIANTS}[args.hydrodynamics]
    t0 = time.time()
    lines = [f"# python benchmarks/appendix_ab.py --realisations {args.realisations} "
             f"--hydrodynamics {args.hydrodynamics}", f"# machine: {machine()}"]
    lines += appendix_a(variants) + [""] + appendix_b(args.realisations, variants)
    lines.append(f"# wall {time.time() - t0:.0f} s")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
