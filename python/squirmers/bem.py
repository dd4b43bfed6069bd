"""Stokes boundary element solver for one sphere or two equal spheres.

Units: radius a = 1, viscosity mu = 1; forces in mu a U, torques and stresslets in
mu a^2 U for boundary velocities of scale U. The stresslet is the paper's (1.3), traction
part plus the velocity term -mu (u n + n u). See docs/bem.md for the method, its measured
accuracy and cost per level, and spec squirming.md §4.

Two-sphere solver: ``TwoSpheres(s, level=None)`` builds and factorises the system once for
centre distance s (gap eps = s - 2); every ``solve`` after that is a pair of triangular
solves. Sphere 1 sits at ``centre1``, sphere 2 at ``centre1 + s d``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core

_bem = _core.bem

DEFAULT_PAIR_LEVEL = _bem.DEFAULT_PAIR_LEVEL
DEFAULT_SINGLE_LEVEL = _bem.DEFAULT_SINGLE_LEVEL
MIN_GAP = _bem.MIN_GAP
RESISTANCE_NAMES = tuple(_bem.resistance_names())
SQUIRMING_NAMES = tuple(_bem.squirming_names())
required_level = _bem.required_level
default_grading = _bem.default_grading

__all__ = [
    "DEFAULT_PAIR_LEVEL",
    "DEFAULT_SINGLE_LEVEL",
    "MIN_GAP",
    "RESISTANCE_NAMES",
    "SQUIRMING_NAMES",
    "OneSphere",
    "SphereResult",
    "TwoSpheres",
    "default_grading",
    "required_level",
]


@dataclass(frozen=True)
class SphereResult:
    """Solution on one sphere.

    traction: (N, 3) nodal tractions sigma.n (n into the fluid); force (3,), torque (3,)
    about the centre; stresslet (3, 3) = stresslet_traction + stresslet_velocity (eq. 1.3).
    """

    traction: np.ndarray
    force: np.ndarray
    torque: np.ndarray
    stresslet: np.ndarray
    stresslet_traction: np.ndarray
    stresslet_velocity: np.ndarray


def _results(raw) -> tuple[SphereResult, ...]:
    return tuple(SphereResult(**{k: np.asarray(v) for k, v in r.items()}) for r in raw)


def _vec(name, v) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be a finite 3-vector, got {v!r}")
    return a


class _Base:
    _cpp: _bem.BemSolver

    @property
    def num_nodes(self) -> int:
        """Nodes per sphere (40 level^2 + 2)."""
        return self._cpp.num_nodes

    @property
    def num_unknowns(self) -> int:
        """Traction unknowns, 3 per node per sphere."""
        return self._cpp.num_unknowns

    @property
    def assembly_seconds(self) -> float:
        return self._cpp.assembly_seconds

    @property
    def factor_seconds(self) -> float:
        return self._cpp.factor_seconds

    @property
    def matrix_bytes(self) -> float:
        return self._cpp.matrix_bytes

    def nodes(self, alpha: int = 0) -> np.ndarray:
        """(N, 3) node positions of sphere alpha (0 or 1)."""
        return self._cpp.nodes(alpha)

    def elements(self, alpha: int = 0) -> np.ndarray:
        """(E, 6) node indices of the quadratic elements of sphere alpha."""
        return self._cpp.elements(alpha)

    def rigid_velocity(self, alpha, U=(0, 0, 0), Omega=(0, 0, 0)) -> np.ndarray:
        """(N, 3) nodal velocity U + Omega x (x - c) of sphere alpha."""
        return self._cpp.rigid_velocity(alpha, _vec("U", U), _vec("Omega", Omega))

    def linear_velocity(self, alpha, E) -> np.ndarray:
        """(N, 3) nodal velocity E.(x - c) of sphere alpha (E a 3x3 array)."""
        E = np.asarray(E, dtype=float)
        if E.shape != (3, 3):
            raise ValueError(f"E must be 3x3, got shape {E.shape}")
        return self._cpp.linear_velocity(alpha, E)

    def squirmer_slip(self, alpha, e, B1=1.0, B2=0.0) -> np.ndarray:
        """(N, 3) squirming slip -B1 P.e - B2 P.E.r (model.md §2) on sphere alpha."""
        return self._cpp.squirmer_slip(alpha, _vec("e", e), float(B1), float(B2))

    def mode2_slip(self, alpha, E) -> np.ndarray:
        """(N, 3) mode-2 slip -P.E.r for any symmetric traceless 3x3 E (B2 = 1)."""
        E = np.asarray(E, dtype=float)
        if E.shape != (3, 3):
            raise ValueError(f"E must be 3x3, got shape {E.shape}")
        return self._cpp.mode2_slip(alpha, E)


class OneSphere(_Base):
    """One sphere of radius 1 at ``centre`` with a uniform mesh of the given level."""

    def __init__(self, level: int = DEFAULT_SINGLE_LEVEL, centre=(0.0, 0.0, 0.0)):
        self.level = int(level)
        self._cpp = _bem.BemSolver(self.level, _vec("centre", centre))

    def solve(self, u) -> SphereResult:
        """Traction and moments for the nodal surface velocity u, (N, 3)."""
        return _results(self._cpp.solve(u))[0]


class TwoSpheres(_Base):
    """Two spheres of radius 1 at centre distance s (gap eps = s - 2), fixed in space.

    level: icosahedron edge divisions (20 level^2 elements, 40 level^2 + 2 nodes per
    sphere). None picks max(DEFAULT_PAIR_LEVEL, required_level(eps)); an explicit level
    coarser than required_level(eps) raises ValueError naming the level needed.
    direction: unit vector d from sphere 1 to sphere 2; centre1: position of sphere 1.
    grading: (delta, width) to override the default mesh grading (expert use; no check).
    """

    def __init__(self, s: float, level: int | None = None, direction=(0.0, 0.0, 1.0),
                 centre1=(0.0, 0.0, 0.0), grading=None):
        s = float(s)
        # (1 - 1e-9): s = 2 + MIN_GAP in decimal is a hair below it in binary.
        if not np.isfinite(s) or s - 2.0 < MIN_GAP * (1.0 - 1e-9):
            raise ValueError(f"s must be finite with gap s - 2 >= {MIN_GAP}, got s = {s}")
        self.s = s
        self.gap = s - 2.0
        d = _vec("direction", direction)
        if np.linalg.norm(d) == 0:
            raise ValueError("direction must be non-zero")
        self.d = d / np.linalg.norm(d)
        need = required_level(self.gap)
        if level is None:
            level = max(DEFAULT_PAIR_LEVEL, need)
        elif grading is None and int(level) < need:
            raise ValueError(
                f"level {level} is too coarse for gap {self.gap:g}: level >= {need} is needed"
            )
        self.level = int(level)
        delta, width = default_grading(self.gap) if grading is None else grading
        c1 = _vec("centre1", centre1)
        self.centres = (c1, c1 + s * self.d)
        self._cpp = _bem.BemSolver(self.level, c1, self.centres[1], float(delta), float(width))

    def solve(self, u1, u2) -> tuple[SphereResult, SphereResult]:
        """Tractions and moments of both spheres for nodal surface velocities (N, 3) each."""
        return _results(self._cpp.solve(u1, u2))

    def resistance(self) -> dict[str, float]:
        """The 22 inert resistance functions of resistance.md §1 at this separation."""
        return dict(zip(RESISTANCE_NAMES, self._cpp.rigid_resistance()))

    def squirming_functions(self) -> dict[str, float]:
        """The 22 squirmer-pair functions of squirming.md §1 at this separation (sphere 1
        squirming, sphere 2 inert, both held; F in μaB, L and S in μa²B)."""
        return dict(zip(SQUIRMING_NAMES, self._cpp.squirming_functions()))

    def squirming(self, e, B1=1.0, B2=0.0) -> tuple[SphereResult, SphereResult]:
        """Sphere 1 squirming with orientation e (modes B1, B2), sphere 2 inert; both held."""
        u1 = self.squirmer_slip(0, e, B1, B2)
        return self.solve(u1, np.zeros_like(u1))
