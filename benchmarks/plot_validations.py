"""Figures of the committed validations (docs/figures/*.png) with squirmers.analysis:
appendix A (paper fig. 36) and B (fig. 37) from benchmarks/results/appendix_ab.txt, and p(r)
(fig. 4), p'(theta) and the H_xy contributions (fig. 15 style) of the shear runs from their
.npz samples (kept next to benchmarks/results/shear_*.txt, not committed).

    python benchmarks/plot_validations.py
"""

from __future__ import annotations

import pathlib
import re

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from squirmers import analysis  # noqa: E402
from squirmers.stress import RheologyRecord  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
RES = ROOT / "benchmarks/results"
OUT = ROOT / "docs/figures"


def appendix_figures() -> None:
    text = (RES / "appendix_ab.txt").read_text().splitlines()
    a = [line.split() for line in text
         if re.match(r"^0\.\d\d  1\.\d+", line)]
    c = np.array([float(r[0]) for r in a])
    fig = analysis.plot_viscosity(c, [float(r[2]) for r in a], None,
                                  {"exact periodic (mu_off)": (c, [float(r[1]) for r in a]),
                                   "Einstein": (c, 1 + 2.5 * c)})
    fig.axes[0].set_title("Appendix A: simple cubic lattice, N = 64")
    fig.savefig(OUT / "appendix_a.png", dpi=110, bbox_inches="tight")
    b = [line for line in text if line.startswith("[all pairs, LU]  0.")]
    cb = np.array([float(line.split()[3]) for line in b])
    fig = analysis.plot_viscosity(cb, [float(line.split()[4]) for line in b],
                                  [float(line.split()[5]) for line in b],
                                  {"1 + 2.5c + 5.0c^2": (np.linspace(0, 0.1, 50),
                                                         1 + 2.5 * np.linspace(0, 0.1, 50)
                                                         + 5 * np.linspace(0, 0.1, 50) ** 2)})
    fig.axes[0].set_title("Appendix B: random sequential addition, N = 64, 300 realisations")
    fig.savefig(OUT / "appendix_b.png", dpi=110, bbox_inches="tight")


def shear_figures() -> None:
    runs = {"inert": RES / "shear_inert.seed1.npz",
            "Sq = 1, beta = 5 (solitary squirming)": RES / "shear_squirmer.seed1.npz",
            "Sq = 1, beta = 5 (pair database)": RES / "shear_squirmer_pairdb.seed1.npz"}
    recs = {k: RheologyRecord.load(p) for k, p in runs.items() if p.exists()}
    if not recs:
        return
    curves = {k: analysis.record_pair_distribution(r, 20.0)[:2] for k, r in recs.items()}
    analysis.plot_pair_distribution(curves).savefig(OUT / "shear_pr.png", dpi=110,
                                                    bbox_inches="tight")
    tabs = {k.split(" (")[0]: analysis.summarize(r, 20.0) for k, r in recs.items()}
    analysis.plot_stress_contributions(tabs).savefig(OUT / "shear_contributions.png", dpi=110,
                                                     bbox_inches="tight")
    for k, r in recs.items():
        if "pair database" in k:
            sel = r.state_t >= 20.0
            fig = analysis.plot_orientation_distribution(
                {f"theta_{a}": analysis.orientation_distribution(r.orientations[sel], i, 12)
                 for i, a in enumerate("xyz")}, 0)
            fig.savefig(OUT / "shear_orientation.png", dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    appendix_figures()
    shear_figures()
