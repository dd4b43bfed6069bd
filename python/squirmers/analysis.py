"""Observables of a run or a configuration (model.md §7-8), their error bars, and figures of
the kinds in the paper.

Inputs are plain arrays or a ``squirmers.stress.RheologyRecord``. Tensors are (..., 3, 3),
H in mu a^3 gamma-dot per particle. Figures need matplotlib (``pip install squirmers[plot]``).

- ``rheology(H, c)``: a ShearRheology, eta_xy, eta_yx (3.2, 4.4), phi1, phi2 (4.5), the
  symmetric and antisymmetric parts (H_xy +- H_yx)/2 and N1, N2;
  ``extensional_rheology(H, c)``: an ExtensionalRheology (planar extension);
  ``principal_rheology(H, gradient, c)`` the same in the principal axes of any flow.
- ``block_average(series)``: mean and standard error from block averages in time;
  ``seed_average(values)``: mean and standard error over independent runs.
- ``summarize(record, t_from)``: time averages with errors of H, its three contributions,
  the viscosities, U*, Omega* and the minimum gap, as a Summary of Estimates (mean, error);
  ``Summary.table()`` is the same as a flat {name: Estimate} table.
- ``pair_distribution``: p(r) (3.1) against the surface gap on a log axis, normalised so that
  a uniform distribution gives 1 exactly (the minimum-image cube included).
- ``orientation_distribution``: p'(theta_i) (4.1), isotropy gives 1.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, NamedTuple

import numpy as np

from . import _core, _optional
from .stress import CONTRIBUTIONS, RheologyRecord

# ---------------------------------------------------------------------------------------
# Stress -> rheology


class Estimate(NamedTuple):
    """A mean and its standard error (0 where the value has none, e.g. a minimum)."""

    mean: float
    error: float


@dataclasses.dataclass(frozen=True)
class ShearRheology:
    """Viscometric functions of a particle-averaged H in mu a^3 gamma-dot at volume fraction
    c (floats, or arrays of the leading shape of H): H_xy, H_yx and H_sym, H_anti =
    (H_xy +- H_yx)/2; N1 = H_xx - H_yy, N2 = H_yy - H_zz; eta_xy, eta_yx = 1 + (3/4pi) c
    H_xy, 1 + (3/4pi) c H_yx (paper 3.2, 4.4, in mu); phi1, phi2 = (3/4pi) c N1,
    (3/4pi) c N2 (4.5, in mu/gamma-dot)."""

    H_xy: Any
    H_yx: Any
    H_sym: Any
    H_anti: Any
    N1: Any
    N2: Any
    eta_xy: Any
    eta_yx: Any
    phi1: Any
    phi2: Any


# The components of H that summarize tabulates (as H_<name>): name -> ShearRheology field.
STRESS_COMPONENTS = {"xy": "H_xy", "yx": "H_yx", "sym": "H_sym", "anti": "H_anti",
                     "N1": "N1", "N2": "N2"}


def rheology(H, c: float) -> ShearRheology:
    """ShearRheology of particle-averaged H (..., 3, 3) at volume fraction c."""
    H = np.asarray(H, dtype=float)
    k = 3.0 / (4.0 * math.pi) * c
    n1, n2 = H[..., 0, 0] - H[..., 1, 1], H[..., 1, 1] - H[..., 2, 2]
    return ShearRheology(
        H_xy=H[..., 0, 1], H_yx=H[..., 1, 0],
        H_sym=0.5 * (H[..., 0, 1] + H[..., 1, 0]), H_anti=0.5 * (H[..., 0, 1] - H[..., 1, 0]),
        N1=n1, N2=n2, eta_xy=1.0 + k * H[..., 0, 1], eta_yx=1.0 + k * H[..., 1, 0],
        phi1=k * n1, phi2=k * n2)


@dataclasses.dataclass(frozen=True)
class ExtensionalRheology:
    """Planar-extension viscometric functions for u = eps-dot (x, -y, 0) (docs/extension.md),
    over their Newtonian values: eta_E = (sigma_xx - sigma_yy)/(4 mu eps-dot) =
    1 + (3c/16pi)(H_xx - H_yy) and the neutral-direction eta_2 = (sigma_zz -
    sigma_yy)/(2 mu eps-dot) = 1 + (3c/8pi)(H_zz - H_yy). Both are 1 + 2.5c for isolated
    spheres (S = (20pi/3) E)."""

    eta_E: Any
    eta_2: Any


def extensional_rheology(H, c: float) -> ExtensionalRheology:
    """ExtensionalRheology of particle-averaged H (..., 3, 3) in mu a^3 eps-dot."""
    H = np.asarray(H, dtype=float)
    return ExtensionalRheology(
        eta_E=1.0 + 3.0 * c / (16.0 * math.pi) * (H[..., 0, 0] - H[..., 1, 1]),
        eta_2=1.0 + 3.0 * c / (8.0 * math.pi) * (H[..., 2, 2] - H[..., 1, 1]))


def principal_axes(gradient) -> tuple[np.ndarray, float]:
    """The principal axes of the strain rate E = (Gamma + Gamma^T)/2 of a traceless planar
    or three-dimensional flow: rows (stretching, compressing, neutral) ordered by eigenvalue
    (largest, smallest, middle), right-handed, and the stretching rate (the largest
    eigenvalue). Planar extension diag(1, -1, 0): the identity and 1; the mixed flow
    (y, chi x, 0): (x + y)/sqrt2, (x - y)/sqrt2 (up to sign), z and (1 + chi)/2."""
    g = np.asarray(gradient, dtype=float)
    e = 0.5 * (g + g.T)
    w, v = np.linalg.eigh(e)
    order = [2, 0, 1]
    axes = v[:, order].T
    if np.linalg.det(axes) < 0:
        axes[2] = -axes[2]
    return axes, float(w[2])


def principal_rheology(H, gradient, c: float) -> ExtensionalRheology:
    """ExtensionalRheology of H (..., 3, 3, in mu a^3 times the flow's rate unit) in the
    principal axes of the flow's strain rate, per unit stretching rate: for the mixed flow
    (y, chi x, 0) the extensional viscosity along its stretching axis, eta_E =
    1 + (3c/16pi)(H'_11 - H'_22)/eps, eps = (1 + chi)/2 (1 + 2.5c for isolated spheres)."""
    axes, rate = principal_axes(gradient)
    H = np.asarray(H, dtype=float)
    Hp = np.einsum("ai,...ij,bj->...ab", axes, H, axes) / rate
    return extensional_rheology(Hp, c)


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


@dataclasses.dataclass(frozen=True)
class Summary:
    """Time averages of a record with block-average errors (``summarize``).

    H: {"total", "shearing", "squirming", "bottom_heaviness": {component: Estimate}} with the
    components of STRESS_COMPONENTS (H_xy, H_yx, H_sym, H_anti, N1, N2 in mu a^3 gamma-dot);
    eta_xy, eta_yx, phi1, phi2 of the total; U, Omega: (x, y, z) Estimates of the particle
    averages of U*, Omega*; min_gap: the smallest surface gap of the record (no error);
    eta_E, eta_2: the extensional viscosities of the total in the principal axes of the
    flow's strain rate (``principal_rheology``) when the record's flow is planar
    extension, mixed or uniaxial extension, else None."""

    H: dict[str, dict[str, Estimate]]
    eta_xy: Estimate
    eta_yx: Estimate
    phi1: Estimate
    phi2: Estimate
    U: tuple[Estimate, Estimate, Estimate]
    Omega: tuple[Estimate, Estimate, Estimate]
    min_gap: float
    eta_E: Estimate | None = None
    eta_2: Estimate | None = None

    def table(self) -> dict[str, Estimate]:
        """The flat table {name: Estimate} that ``format_table`` prints and run summaries
        store: H_<component>[<part>], eta_xy, eta_yx, phi1, phi2, (eta_E, eta_2 in
        extension), U*_x ..., Omega*_z, min_gap."""
        out = {f"H_{k}[{part}]": v for part, comps in self.H.items() for k, v in comps.items()}
        out.update(eta_xy=self.eta_xy, eta_yx=self.eta_yx, phi1=self.phi1, phi2=self.phi2)
        if self.eta_E is not None:
            out.update(eta_E=self.eta_E, eta_2=self.eta_2)
        for label, vec in (("U*", self.U), ("Omega*", self.Omega)):
            out.update({f"{label}_{ax}": v for ax, v in zip("xyz", vec)})
        out["min_gap"] = Estimate(self.min_gap, 0.0)
        return out


def summarize(record: RheologyRecord, t_from: float = 20.0, n_blocks: int = 8) -> Summary:
    """Summary of the samples of record with t >= t_from, errors from n_blocks blocks."""
    sel = record.t >= t_from - 1e-9
    if sel.sum() < n_blocks:
        raise ValueError(f"only {int(sel.sum())} samples at t >= {t_from}")

    def estimate(series) -> Estimate:
        m, e = block_average(series, n_blocks)
        return Estimate(float(m), float(e))

    c = record.scene.c
    parts = {"total": record.total[sel]}
    parts.update({name: record.contribution(name)[sel] for name in CONTRIBUTIONS})
    H = {}
    for part, series in parts.items():
        r = rheology(series, c)
        H[part] = {k: estimate(getattr(r, field)) for k, field in STRESS_COMPONENTS.items()}
    total = rheology(parts["total"], c)
    U, W = record.U[sel], record.W[sel]
    ext = None
    if record.scene.flow in ("planar-extension", "mixed", "uniaxial-extension"):
        # In the principal axes of the flow's strain rate (planar extension: x, y, z as is).
        ext = principal_rheology(parts["total"], record.scene.to_core().forcing_gradient, c)
    return Summary(H=H, eta_xy=estimate(total.eta_xy), eta_yx=estimate(total.eta_yx),
                   phi1=estimate(total.phi1), phi2=estimate(total.phi2),
                   U=tuple(estimate(U[:, i]) for i in range(3)),
                   Omega=tuple(estimate(W[:, i]) for i in range(3)),
                   min_gap=float(np.min(record.min_gap)),
                   eta_E=estimate(ext.eta_E) if ext else None,
                   eta_2=estimate(ext.eta_2) if ext else None)


def format_table(table: dict[str, Estimate] | Summary, title: str = "") -> str:
    """A summary table (or a Summary) as aligned text lines 'name  mean  +- error'."""
    if isinstance(table, Summary):
        table = table.table()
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


def pair_gaps(positions, side: float, offsets, lattices=None) -> np.ndarray:
    """Surface gaps r/a - 2 of every minimum-image pair of every state: positions (K, N, 3),
    offsets (K,) the Lees-Edwards image offsets, or ``lattices`` (K box Lattices, e.g. the
    Kraynik-Reinelt box's ``lattice_at(t)``) in their place. Returns a flat array of
    K N (N-1)/2 gaps."""
    x = np.asarray(positions, dtype=np.float64)
    if lattices is None:
        lattices = [_core.box.Lattice.lees_edwards(float(side), float(dk))
                    for dk in np.atleast_1d(offsets)]
    gaps = []
    for xk, lattice in zip(x, lattices):
        _, _, _, r = _core.box.find_pairs(lattice, np.ascontiguousarray(xk),
                                          _core.box.NO_CUTOFF, False)
        gaps.append(np.asarray(r) - 2.0)
    return np.concatenate(gaps) if gaps else np.empty(0)


def pair_distribution(positions, side: float, offsets, edges=None, lattices=None):
    """p(r) (paper 3.1) against the surface gap eps: positions (K, N, 3) of K states in the
    periodic cube of side L with Lees-Edwards offsets (K,) (or ``lattices`` as in
    ``pair_gaps``). Normalised by the number of pairs a uniform distribution puts in each
    bin of the minimum-image cube, K N(N-1)/2 V_bin/L^3, so uniform gives 1 at every gap
    (beyond L/2 too; NaN in bins beyond the cube's corner; in the Kraynik-Reinelt box the
    normalisation is exact below its smallest max_cutoff, 0.47 L, only). Returns
    (edges, p, counts); edges default to ``gap_bins()``."""
    x = np.asarray(positions, dtype=float)
    if x.ndim != 3 or x.shape[2] != 3:
        raise ValueError(f"positions must have shape (K, N, 3), got {x.shape}")
    edges = gap_bins() if edges is None else np.asarray(edges, dtype=float)
    k, n = x.shape[0], x.shape[1]
    counts, _ = np.histogram(pair_gaps(x, side, offsets, lattices), bins=edges)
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
    times = record.state_t[sel]
    if record.scene.flow in ("planar-extension", "mixed") and shear:
        box = record.scene.to_core().make_domain()  # the Kraynik-Reinelt box
        return pair_distribution(record.positions[sel], side, None, edges,
                                 [box.lattice_at(float(t)) for t in times])
    return pair_distribution(record.positions[sel], side, _offsets(times, side, shear), edges)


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


def plot_stress_contributions(summaries: dict[str, Summary], ax=None):
    """Paper figures 15, 27: symmetric and antisymmetric H_xy split into shearing, squirming
    and bottom-heaviness, for several runs: {label: summarize(...)}."""
    fig, ax = _axes(ax)
    parts = ("total", *CONTRIBUTIONS)
    labels = list(summaries)
    width = 0.8 / (2 * len(parts))
    for k, part in enumerate(parts):
        for s, comp in enumerate(("sym", "anti")):
            m = [summaries[lab].H[part][comp].mean for lab in labels]
            e = [summaries[lab].H[part][comp].error for lab in labels]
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
    "STRESS_COMPONENTS", "Estimate", "ExtensionalRheology", "ShearRheology", "Summary",
    "block_average", "extensional_rheology", "format_table", "gap_bins", "mean_orientation",
    "minimum_image_shell_volume", "principal_axes", "principal_rheology", "orientation_distribution", "pair_distribution",
    "pair_gaps", "plot_orientation_distribution", "plot_pair_distribution",
    "plot_stress_contributions", "plot_stress_series", "plot_viscosity",
    "record_pair_distribution", "rheology", "seed_average", "summarize",
]
