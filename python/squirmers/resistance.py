"""Inert two-sphere resistance functions of equal spheres (spec resistance.md).

Units: sphere radius a = 1, viscosity mu = 1; s = r/a is the centre distance over the radius.
The 22 scalars follow the Jeffrey & Onishi (1984) normalisation of resistance.md §1.
"""

from __future__ import annotations

import csv
from importlib import resources

import numpy as np

from ._core import resistance as _res

SCALAR_NAMES: tuple[str, ...] = tuple(_res.SCALAR_NAMES)
HAND_OVER_XI: float = _res.HAND_OVER_XI

__all__ = [
    "SCALAR_NAMES",
    "HAND_OVER_XI",
    "scalars",
    "pair_matrix_12",
    "pair_matrix_22",
    "batchelor_green",
    "reference_table",
]


def scalars(s, exact: bool = False) -> dict[str, np.ndarray]:
    """The 22 scalars at s (float or array, every s > 2 finite).

    Returns a dict name -> array of the shape of s. exact=False uses the fast tabulated
    evaluator (max relative error ~1e-14 against the reference, docs/resistance.md),
    exact=True the reference evaluator. Raises ValueError for s <= 2, NaN or inf.
    """
    s_arr = np.asarray(s, dtype=np.float64)
    flat = np.ascontiguousarray(s_arr.reshape(-1))
    values = _res.exact(flat) if exact else _res.table(flat)
    return {name: values[:, i].reshape(s_arr.shape) for i, name in enumerate(SCALAR_NAMES)}


def _r_vec(r_vec) -> np.ndarray:
    r = np.asarray(r_vec, dtype=np.float64)
    if r.shape != (3,):
        raise ValueError(f"r_vec must have shape (3,), got {r.shape}")
    return r


def pair_matrix_12(r_vec, exact: bool = False) -> np.ndarray:
    """12x12 resistance matrix of a pair with separation r_vec = x2 - x1 (|r_vec| > 2).

    Rows (F1, L1, F2, L2), columns (u_inf - U1, Omega_inf - Omega1, u_inf - U2,
    Omega_inf - Omega2); symmetric positive definite.
    """
    return _res.pair_matrix_12(_r_vec(r_vec), exact)


def pair_matrix_22(r_vec, exact: bool = False) -> np.ndarray:
    """22x22 grand resistance matrix: rows (F1, L1, F2, L2, S1, S2), columns
    (u_inf - U1, Omega_inf - Omega1, u_inf - U2, Omega_inf - Omega2, E1, E2).

    S and E are 5-vectors in the orthonormal basis of cpp/squirmers/core/tensor.hpp:
    b1 = (xx-yy)/sqrt2, b2 = (2zz-xx-yy)/sqrt6, b3 = (xy+yx)/sqrt2, b4 = (xz+zx)/sqrt2,
    b5 = (yz+zy)/sqrt2. The leading 12x12 block is pair_matrix_12.
    """
    return _res.pair_matrix_22(_r_vec(r_vec), exact)


def batchelor_green(s, exact: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Batchelor & Green (1972) A(s), B(s) of resistance.md §5, each of the shape of s."""
    s_arr = np.asarray(s, dtype=np.float64)
    ab = _res.batchelor_green(np.ascontiguousarray(s_arr.reshape(-1)), exact)
    return ab[:, 0].reshape(s_arr.shape), ab[:, 1].reshape(s_arr.shape)


def reference_table() -> dict[float, dict[str, float]]:
    """The §5 check values (Jeffrey & Onishi 1984; Jeffrey 1992): {s: {name: value}}.

    Read from the package data file squirmers/data/jeffrey_onishi_1984.csv.
    """
    text = resources.files("squirmers").joinpath("data/jeffrey_onishi_1984.csv").read_text()
    rows = [r for r in csv.reader(line for line in text.splitlines() if not line.startswith("#"))]
    s_values = [float(x) for x in rows[0][1:]]
    table: dict[float, dict[str, float]] = {s: {} for s in s_values}
    for row in rows[1:]:
        for s, value in zip(s_values, row[1:]):
            table[s][row[0]] = float(value)
    return table
