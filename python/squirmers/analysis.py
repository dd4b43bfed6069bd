"""Observables of a run or a configuration (model.md §7-8), their error bars, and figures of
the kinds in the paper.

Inputs are plain arrays or a ``squirmers.stress.RheologyRecord``. Tensors are (..., 3, 3),
H in mu a^3 gamma-dot per particle. Figures need matplotlib (``pip install squirmers[plot]``).

- ``rheology(H, c)``: eta_xy, eta_yx (3.2, 4.4), phi1, phi2 (4.5) and the symmetric and
  antisymmetric parts (H_xy +- H_yx)/2.
- ``block_average(series)``: mean and standard error from block averages in time;
  ``seed_average(values)``: mean and standard error over independent runs.
- ``summarize(record, t_from)``: time averages with errors of H, its three contributions,
  the viscosities, U*, Omega* and the minimum gap, as a flat table (dict of (mean, error)).
- ``pair_distribution``: p(r) (3.1) against the surface gap on a log axis, normalised so that
  a uniform distribution gives 1 exactly (the minimum-image cube included).
- ``orientation_distribution``: p'(theta_i) (4.1), isotropy gives 1.
"""

from __future__ import annotations

import math

import numpy as np

from . import _core, _optional
from .stress import CONTRIBUTIONS, RheologyRecord

# ---------------------------------------------------------------------------------------
# Stress -> rheology


def rheology(H, c: float) -> dict:
    """Viscometric functions of particle-averaged H (..., 3, 3) at volume fraction c:
    eta_xy, eta_yx = 1 + (3/4pi) H_xy c, 1 + (3/4pi) H_yx c (in mu); phi1, phi2 =
    (3/4pi)(H_xx - H_yy) c, (3/4pi)(H_yy - H_zz) c (in mu/gamma-dot); H_sym, H_anti =
    (H_xy +- H_yx)/2."""
    H = np.asarray(H, dtype=float)
    k = 3.0 / (4.0 * math.pi) * c
    return {
        "H_xy": H[..., 0, 1],
        "H_yx": H[..., 1, 0],
        "H_sym": 0.5 * (H[..., 0, 1] + H[..., 1, 0]),
        "H_anti": 0.5 * (H[..., 0, 1] - H[..., 1, 0]),
        "eta_xy": 1.0 + k * H[..., 0, 1],
        "eta_yx": 1.0 + k * H[..., 1, 0],
        "phi1": k * (H[..., 0, 0] - H[..., 1, 1]),
        "phi2": k * (H[..., 1, 1] - H[..., 2, 2]),
    }


def extensional_rheology(H, c: float) -> dict:
    """Planar-extension viscometric functions of particle-averaged H (..., 3, 3) in
    mu a^3 eps-dot, for u = eps-dot (x, -y, 0) (docs/extension.md): the planar extensional
    viscosity eta_E = (sigma_xx - sigma_yy)/eps-dot over its Newtonian 4 mu,
    1 + (3c/16pi)(H_xx - H_yy), and the neutral-direction one, (sigma_zz - sigma_yy)/eps-dot
    over its Newtonian 2 mu, 1 + (3c/8pi)(H_zz - H_yy). Both are 1 + 2.5c for isolated
    spheres (S = (20pi/3) E)."""
    H = np.asarray(H, dtype=float)
    return {
        "eta_E": 1.0 + 3.0 * c / (16.0 * math.pi) * (H[..., 0, 0] - H[..., 1, 1]),
        "eta_2": 1.0 + 3.0 * c / (8.0 * math.pi) * (H[..., 2, 2] - H[..., 1, 1]),
    }


def block_average(series, n_blocks: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Mean over axis 0 of an evenly sampled series and its standard error from
    ``n_blocks`` contiguous block means (std of block means / sqrt(n_blocks)); leftover
    samples at the end are dropped from the blocks but not from the mean."""
    a = np.asarray(series, dtype=float)
    if n_blocks < 2:
        raise ValueError(f"n_blocks must be >= 2, got {n_blocks}")
    if a.shape[0] < n_blocks:
        raise ValueError(f"need at least n_blocks = {n_blocks} samples, got {a.shape[0]}")
    m = a.shape[0] // n_blocks
    blocks = a[: m * n_blocks].reshape(n_blocks, m, *a.shape[1:]).mean(axis=1)
    return a.mean(axis=0), blocks.std(axis=0, ddof=1) / math.sqrt(n_blocks)


def seed_average(values) -> tuple[np.ndarray, np.ndarray]:
    """Mean over axis 0 (independent runs or realisations) and its standard error."""
    a = np.asarray(values, dtype=float)
    if a.shape[0] < 2:
        raise ValueError("need at least two independent values")
    return a.mean(axis=0), a.std(axis=0, ddof=1) / math.sqrt(a.shape[0])


def summarize(record: RheologyRecord, t_from: float = 20.0, n_blocks: int = 8) -> dict:
    """Time averages over t >= t_from with block-average errors: a flat table
    {name: (mean, error)} of H and its contributions (xy, yx, sym, anti, N1 = xx - yy,
    N2 = yy - zz), eta_xy, eta_yx, phi1, phi2, U*, Omega* components and the minimum gap
    (its minimum, no error)."""
    sel = record.t >= t_from - 1e-9
    if sel.sum() < n_blocks:
        raise ValueError(f"only {int(sel.sum())} samples at t >= {t_from}")
    c = record.scene.c
    out: dict[str, tuple[float, float]] = {}
    series = {"total": record.total[sel]}
    for name in CONTRIBUTIONS:
        series[name] = record.contribution(name)[sel]
    for name, H in series.items():
        comps = {
            "xy": H[:, 0, 1], "yx": H[:, 1, 0],
            "sym": 0.5 * (H[:, 0, 1] + H[:, 1, 0]), "anti": 0.5 * (H[:, 0, 1] - H[:, 1, 0]),
            "N1": H[:, 0, 0] - H[:, 1, 1], "N2": H[:, 1, 1] - H[:, 2, 2],
        }
        for k, v in comps.items():
            m, e = block_average(v, n_blocks)
            out[f"H_{k}[{name}]"] = (float(m), float(e))
    r = rheology(record.total[sel], c)
    for k in ("eta_xy", "eta_yx", "phi1", "phi2"):
        m, e = block_average(r[k], n_blocks)
        out[k] = (float(m), float(e))
    for label, arr in (("U*", record.U[sel]), ("Omega*", record.W[sel])):
        m, e = block_average(arr, n_blocks)
        for i, ax in enumerate("xyz"):
            out[f"{label}_{ax}"] = (float(m[i]), float(e[i]))
    out["min_gap"] = (float(np.min(record.min_gap)), 0.0)
    return out


def format_table(table: dict, title: str = "") -> str:
    """A summary table as aligned text lines 'name  mean  +- error'."""
    lines = [title] if title else []
    width = max(len(k) for k in table)
    for k, (m, e) in table.items():
        lines.append(f"{k:<{width}}  {m: .6g}" + (f"  +- {e:.2g}" if e else ""))
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------
# Distributions


def _cube_sphere_fraction(r: np.ndarray, h: float, nz: int = 96) -> np.ndarray:
    """Fraction of the surface of the sphere of radius r (centred on the origin) inside the
    cube [-h, h]^3. Surface area is uniform in z (Archimedes), so f(r) is the mean over z of
    the arc fraction of the circle of radius sqrt(r^2 - z^2) inside the square |x|, |y| <= h,
    1 - (4/pi) arccos(h/rho) for h < rho < h sqrt 2; Gauss-Legendre in z."""
    r = np.atleast_1d(np.asarray(r, dtype=float))
    zg, wg = np.polynomial.legendre.leggauss(nz)
    out = np.empty_like(r)
    for k, rk in enumerate(r):
        zmax = min(rk, h)
        # Integrate over [0, zmax] (even in z); split where rho crosses h sqrt 2 and h.
        cuts = [0.0, zmax]
        for rho_c in (h * math.sqrt(2.0), h):
            if rk > rho_c and rk * rk - rho_c * rho_c < zmax * zmax:
                cuts.append(math.sqrt(rk * rk - rho_c * rho_c))
        cuts = sorted(set(cuts))
        total = 0.0
        for a, b in zip(cuts[:-1], cuts[1:]):
            z = 0.5 * (b - a) * zg + 0.5 * (a + b)
            rho = np.sqrt(np.maximum(rk * rk - z * z, 0.0))
            g = np.where(rho <= h, 1.0,
                         np.where(rho >= h * math.sqrt(2.0), 0.0,
                                  1.0 - 4.0 / math.pi * np.arccos(np.minimum(h / rho, 1.0))))
            total += 0.5 * (b - a) * np.dot(wg, g)
        out[k] = total / rk
    return out


def minimum_image_shell_volume(r_lo, r_hi, side: float, nr: int = 48) -> np.ndarray:
    """Volume of the shells r_lo < r < r_hi inside the minimum-image cube of side L (what a
    uniform distribution fills): integral of 4 pi r^2 f(r) dr, Gauss-Legendre in r
    (relative accuracy ~1e-7, tests/test_analysis.py)."""
    r_lo = np.atleast_1d(np.asarray(r_lo, dtype=float))
    r_hi = np.atleast_1d(np.asarray(r_hi, dtype=float))
    h = 0.5 * side
    xg, wg = np.polynomial.legendre.leggauss(nr)
    out = np.empty_like(r_lo)
    for k, (a, b) in enumerate(zip(r_lo, r_hi)):
        # Split at the kinks of f (h, h sqrt 2, h sqrt 3) for full Gauss accuracy.
        cuts = sorted({a, b, *[c for c in (h, h * math.sqrt(2), h * math.sqrt(3)) if a < c < b]})
        v = 0.0
        for lo, hi in zip(cuts[:-1], cuts[1:]):
            r = 0.5 * (hi - lo) * xg + 0.5 * (lo + hi)
            v += 0.5 * (hi - lo) * np.dot(wg, 4.0 * math.pi * r * r * _cube_sphere_fraction(r, h))
        out[k] = v
    return out


def gap_bins(lo: float = 1e-6, hi: float = 10.0, per_decade: int = 10) -> np.ndarray:
    """Log-spaced edges of the surface gap eps = r/a - 2 (paper figure 4: 1e-6 ... 10)."""
    n = int(round(per_decade * math.log10(hi / lo)))
    return np.logspace(math.log10(lo), math.log10(hi), n + 1)


def _offsets(times, side: float, shear_rate: float) -> np.ndarray:
    dom = _core.box.Domain.lees_edwards(float(side), float(shear_rate))
    return np.array([dom.offset(float(t)) for t in np.atleast_1d(times)])


def pair_gaps(positions, side: float, offsets) -> np.ndarray:
    """Surface gaps r/a - 2 of every minimum-image pair of every state: positions (K, N, 3),
    offsets (K,) the Lees-Edwards image offsets. Returns a flat array of K N (N-1)/2 gaps."""
    x = np.asarray(positions, dtype=np.float64)
    gaps = []
    for xk, dk in zip(x, np.atleast_1d(offsets)):
        lattice = _core.box.Lattice.lees_edwards(float(side), float(dk))
        _, _, _, r = _core.box.find_pairs(lattice, np.ascontiguousarray(xk),
                                          _core.box.NO_CUTOFF, False)
        gaps.append(np.asarray(r) - 2.0)
    return np.concatenate(gaps) if gaps else np.empty(0)


def pair_distribution(positions, side: float, offsets, edges=None):
    """p(r) (paper 3.1) against the surface gap eps: positions (K, N, 3) of K states in the
    periodic cube of side L with Lees-Edwards offsets (K,). Normalised by the number of
    pairs a uniform distribution puts in each bin of the minimum-image cube,
    K N(N-1)/2 V_bin/L^3, so uniform gives 1 at every gap (beyond L/2 too; NaN in bins
    beyond the cube's corner). Returns (edges, p, counts); edges default to ``gap_bins()``."""
    x = np.asarray(positions, dtype=float)
    if x.ndim != 3 or x.shape[2] != 3:
        raise ValueError(f"positions must have shape (K, N, 3), got {x.shape}")
    edges = gap_bins() if edges is None else np.asarray(edges, dtype=float)
    k, n = x.shape[0], x.shape[1]
    counts, _ = np.histogram(pair_gaps(x, side, offsets), bins=edges)
    vol = minimum_image_shell_volume(edges[:-1] + 2.0, edges[1:] + 2.0, side)
    expected = k * 0.5 * n * (n - 1) * vol / side**3
    # Bins beyond the cube's corner (r > L sqrt3 / 2) hold no pair: p is undefined there.
    p = np.divide(counts, expected, out=np.full(len(counts), np.nan), where=expected > 0)
    return edges, p, counts


def record_pair_distribution(record: RheologyRecord, t_from: float = 20.0, edges=None):
    """p(r) of a record's kept states with t >= t_from (see ``pair_distribution``)."""
    sel = record.state_t >= t_from - 1e-9
    shear = 1.0 if math.isfinite(record.scene.Sq) else 0.0
    side = record.scene.side
    return pair_distribution(record.positions[sel], side,
                             _offsets(record.state_t[sel], side, shear), edges)


def orientation_distribution(orientations, axis: int, bins: int = 18):
    """p'(theta_i) (paper 4.1) of the angle from axis i (0, 1, 2 = x, y, z) of unit
    orientations (..., 3): histogram on [0, pi] divided by the isotropic expectation
    (cos theta_lo - cos theta_hi)/2 per orientation, so isotropy gives 1.
    Returns (edges, p)."""
    e = np.asarray(orientations, dtype=float).reshape(-1, 3)
    if axis not in (0, 1, 2):
        raise ValueError(f"axis must be 0, 1 or 2, got {axis}")
    theta = np.arccos(np.clip(e[:, axis] / np.linalg.norm(e, axis=1), -1.0, 1.0))
    edges = np.linspace(0.0, math.pi, bins + 1)
    counts, _ = np.histogram(theta, bins=edges)
    expected = e.shape[0] * 0.5 * (np.cos(edges[:-1]) - np.cos(edges[1:]))
    return edges, counts / expected


def mean_orientation(orientations) -> np.ndarray:
    """Average orientation vector (3,) of unit orientations (..., 3)."""
    return np.asarray(orientations, dtype=float).reshape(-1, 3).mean(axis=0)


# ---------------------------------------------------------------------------------------
# Figures (matplotlib; the caller chooses the backend)


def _axes(ax):
    if ax is not None:
        return ax.figure, ax
    plt = _optional.require("matplotlib.pyplot", "plot", "figures")
    fig, ax = plt.subplots(figsize=(5, 3.6))
    return fig, ax


def plot_pair_distribution(curves: dict, ax=None, logy: bool = True):
    """Paper figure 4: p(r) against the surface gap, log axes (``logy``: p too; empty bins
    are then left out). curves: {label: (edges, p)}."""
    fig, ax = _axes(ax)
    for label, (edges, p) in curves.items():
        mid = np.sqrt(edges[:-1] * edges[1:])
        ax.plot(mid, p, marker=".", label=label)
    ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(r"surface gap $\varepsilon$")
    ax.set_ylabel(r"$p(r)$")
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.legend()
    return fig


def plot_orientation_distribution(curves: dict, axis: int = 0, ax=None):
    """Paper figures 14, 26, 35: p'(theta_i). curves: {label: (edges, p)}."""
    fig, ax = _axes(ax)
    for label, (edges, p) in curves.items():
        ax.step(edges, np.append(p, p[-1]), where="post", label=label)
    ax.set_xlabel(rf"$\theta_{'xyz'[axis]}$")
    ax.set_ylabel(rf"$p'(\theta_{'xyz'[axis]})$")
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.legend()
    return fig


def plot_stress_contributions(tables: dict, ax=None):
    """Paper figures 15, 27: symmetric and antisymmetric H_xy split into shearing, squirming
    and bottom-heaviness, for several runs. tables: {label: summarize(...) table}."""
    fig, ax = _axes(ax)
    parts = ("total", *CONTRIBUTIONS)
    labels = list(tables)
    width = 0.8 / (2 * len(parts))
    for k, part in enumerate(parts):
        for s, comp in enumerate(("sym", "anti")):
            key = f"H_{comp}[{part}]"
            m = [tables[lab][key][0] for lab in labels]
            e = [tables[lab][key][1] for lab in labels]
            pos = np.arange(len(labels)) + (2 * k + s - len(parts)) * width
            ax.bar(pos, m, width, yerr=e, label=f"{part} ({comp})")
    ax.set_xticks(np.arange(len(labels)))
    ax.set_xticklabels(labels)
    ax.set_ylabel(r"$H_{xy}$ ($\mu a^3\dot\gamma$)")
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.legend(fontsize=6, ncol=2)
    return fig


def plot_viscosity(c, eta, err=None, references: dict | None = None, ax=None):
    """Paper figures 36, 37: eta(c) with error bars against reference curves
    {label: (c, eta)}."""
    fig, ax = _axes(ax)
    ax.errorbar(c, eta, yerr=err, fmt="o", label="present")
    for label, (cr, er) in (references or {}).items():
        ax.plot(cr, er, label=label)
    ax.set_xlabel("c")
    ax.set_ylabel(r"$\eta/\mu$")
    ax.legend()
    return fig


def plot_stress_series(record: RheologyRecord, ax=None):
    """H_xy of the suspension against time, total and contributions."""
    fig, ax = _axes(ax)
    ax.plot(record.t, record.total[:, 0, 1], label="total", lw=0.8)
    for name in CONTRIBUTIONS:
        ax.plot(record.t, record.contribution(name)[:, 0, 1], label=name, lw=0.6)
    ax.set_xlabel(r"$t\dot\gamma$")
    ax.set_ylabel(r"$H_{xy}$")
    ax.legend(fontsize=7)
    return fig


__all__ = [
    "block_average", "extensional_rheology", "format_table", "gap_bins", "mean_orientation",
    "minimum_image_shell_volume", "orientation_distribution", "pair_distribution",
    "pair_gaps", "plot_orientation_distribution", "plot_pair_distribution",
    "plot_stress_contributions", "plot_stress_series", "plot_viscosity",
    "record_pair_distribution", "rheology", "seed_average", "summarize",
]
