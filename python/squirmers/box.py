"""Domains and pair search (model.md §4): ``Domain.unbounded()``,
``Domain.lees_edwards(side, shear_rate)`` and ``find_pairs``.

Lengths in a. Positions are (N, 3) float64 C-contiguous arrays, passed without copies.
"""

from __future__ import annotations

import numpy as np

from . import _core

Domain = _core.box.Domain
NO_CUTOFF = _core.box.NO_CUTOFF


def find_pairs(domain, positions, delta: float = 0.0, cutoff: float = NO_CUTOFF,
               brute: bool = False):
    """Every pair i < j closer than ``cutoff`` (minimum image), sorted by (i, j).

    Returns i (P,), j (P,), rij (P, 3) = minimum image of x_j - x_i, r (P,).
    ``delta`` is the Lees-Edwards image offset; ``brute`` selects the O(N^2) reference.
    """
    x = np.ascontiguousarray(positions, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"positions must have shape (N, 3), got {x.shape}")
    return _core.box.find_pairs(domain, x, float(delta), float(cutoff), bool(brute))


__all__ = ["Domain", "NO_CUTOFF", "find_pairs"]
