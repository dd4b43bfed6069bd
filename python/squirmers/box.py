"""Domains, lattices and pair search (model.md §4): ``Domain.unbounded()``,
``Domain.lees_edwards(side, shear_rate)`` (its ``lattice(delta)`` at image offset delta),
``Domain.kraynik_reinelt(side, strain_rate)`` (planar extension; every domain's
``lattice_at(t)``), ``Lattice.lees_edwards(side, offset)``, ``Lattice.triclinic(rows)`` (any
right-handed rows a1, a2, a3), ``Lattice.unbounded()`` and ``find_pairs``.

Lengths in a. Positions are (N, 3) float64 C-contiguous arrays, passed without copies.
"""

from __future__ import annotations

import numpy as np

from . import _core

Domain = _core.box.Domain
Lattice = _core.box.Lattice
NO_CUTOFF = _core.box.NO_CUTOFF


def find_pairs(lattice, positions, cutoff: float = NO_CUTOFF, brute: bool = False):
    """Every pair i < j closer than ``cutoff`` (minimum image in ``lattice``), sorted by (i, j).

    Returns i (P,), j (P,), rij (P, 3) = minimum image of x_j - x_i, r (P,).
    ``brute`` selects the O(N^2) reference.
    """
    x = np.ascontiguousarray(positions, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"positions must have shape (N, 3), got {x.shape}")
    return _core.box.find_pairs(lattice, x, float(cutoff), bool(brute))


__all__ = ["NO_CUTOFF", "Domain", "Lattice", "find_pairs"]
