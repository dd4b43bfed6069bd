"""The scene: one validated description of what is simulated.

Mirrors ``squirmers::dynamics::Scene`` (cpp/squirmers/dynamics/scene.hpp) field for field;
the C++ struct validates (``ValueError`` naming the key and its allowed range). The TOML
scene files are this same structure.

Units (model.md §1): sphere radius a = 1, viscosity mu = 1. With a flow (``Sq`` finite) the
time unit is 1/shear rate (1/strain rate in planar extension) and B1 = (3/2) Sq; in still fluid (``Sq = inf``, the paper's
convention) the time unit is a/B1 (B1 = 1). B2 = beta * B1. Gravity torque
T0 = (2/3) B1 G_bh, or ``G_bh_shear`` = G'_bh = G_bh * Sq given directly (inert
bottom-heavy spheres). Repulsion alpha1 = ``J_sh`` (shear units) or (2/3) B1 ``J_sq``;
neither: no repulsion.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Optional

import numpy as np

from . import _core

_DOMAINS = ("periodic", "unbounded")
_FLOWS = ("shear", "planar-extension")
_INITIAL = ("random", "lattice", "explicit")
_INTEGRATORS = ("ab4", "dopri5", "rosw")
_SOLVERS = ("auto", "dense", "sparse", "iterative", "matrix-free")
_SQUIRMING = ("pairdb", "solitary")
_HYDRODYNAMICS = ("pairwise", "stokesian", "lubrication")


def _whole(name: str, value: Any) -> int:
    """``value`` as an int; ValueError naming the key unless it is a whole number."""
    try:
        if int(value) == float(value):
            return int(value)
    except (TypeError, ValueError, OverflowError):  # NaN, inf, not a number
        pass
    raise ValueError(f"{name} must be a whole number, got {value!r}")


def _choice(name: str, value: str, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}; got {value!r}")
    return value


@dataclasses.dataclass
class Scene:
    """What is simulated, in the paper's dimensionless groups.

    Particles and box: ``n`` squirmers at volume fraction ``c``; the cube side is
    L = (4 pi n / (3 c))^(1/3) (periodic Lees-Edwards box, or the region filled by the
    random/lattice start in the ``unbounded`` domain).
    Flow: ``shear`` (u = (y, 0, 0), the paper's) or ``planar-extension`` (u = (x, -y, 0), the
    unbounded domain only; docs/extension.md), at unit rate when ``Sq`` is finite.
    Squirming: ``Sq`` = 2 B1 / (3 a shear rate) >= 0 (``inf``: still fluid), ``beta`` = B2/B1;
    ``squirming``: ``pairdb`` (the paper's model, the default: pairwise superposition of the
    squirmer pair database, squirming.md §3) or ``solitary`` (no squirming interactions:
    F = 4 pi B1 e, S = 4 pi B2 (ee - I/3) per squirmer; for comparisons and tests).
    Gravity: at most one of ``G_bh`` and ``G_bh_shear``; ``gravity`` is the direction g-hat.
    Repulsion: at most one of ``J_sh`` and ``J_sq``; ``alpha2`` its range (paper 2.6).
    Initial state: ``random`` (seeded, surface gaps >= ``initial_min_gap``), ``lattice``
    (simple cubic, n a perfect cube) or ``explicit`` (``positions``, ``orientations``,
    (n, 3) arrays).
    Integrator: ``ab4`` (fixed step ``dt``; default 5e-4: the pair database's near-contact
    squirming is stiff, dt = 1e-3 steps into an overlap on the baseline scene,
    benchmarks/results/pairdb_step.txt, docs/dynamics.md) or ``dopri5`` (adaptive,
    absolute error tolerance ``tol`` per step, first trial step ``dt``).
    ``cutoff``: hydrodynamic interaction cutoff, centre distance > 2 (``inf``: every
    minimum-image pair, as in the paper); ``solver``: ``auto`` (dense without a cutoff,
    sparse direct with one), ``dense``, ``sparse``, ``iterative`` (conjugate gradients
    with incomplete Cholesky, to relative residual ``solver_tol``) or ``matrix-free``
    (``stokesian`` in the periodic box without forming M∞: GMRES to ``solver_tol``,
    docs/matrix_free.md).
    ``hydrodynamics``: ``pairwise`` (the paper's pairwise-additive resistance),
    ``stokesian`` (Stokesian dynamics: inverted far-field mobility plus near-pair
    corrections; Ewald-summed far field in the periodic box) or ``lubrication`` (isolated spheres plus near-pair
    corrections, sparse); ``r_lub``: the centre distance below which the last two add the
    exact two-sphere resistance minus its far-field part (docs/dynamics.md).
    """

    n: int = 64
    c: float = 0.1
    domain: str = "periodic"
    flow: str = "shear"
    Sq: float = 0.0
    beta: float = 0.0
    squirming: str = "pairdb"
    G_bh: Optional[float] = None
    G_bh_shear: Optional[float] = None
    gravity: tuple[float, float, float] = (0.0, 0.0, -1.0)
    J_sh: Optional[float] = None
    J_sq: Optional[float] = None
    alpha2: float = 1000.0
    seed: int = 0
    initial: str = "random"
    initial_min_gap: float = 0.01
    positions: Optional[Any] = None
    orientations: Optional[Any] = None
    integrator: str = "ab4"
    dt: float = 5e-4
    tol: float = 1e-6
    cutoff: float = math.inf
    solver: str = "auto"
    solver_tol: float = 1e-10
    hydrodynamics: str = "pairwise"
    r_lub: float = float(_core.dynamics.Scene().r_lub)
    ewald_tol: float = float(_core.dynamics.Scene().ewald_tol)

    def to_core(self) -> _core.dynamics.Scene:
        """The validated C++ scene (raises ValueError naming the bad key)."""
        s = _core.dynamics.Scene()
        s.n = _whole("n", self.n)
        s.c = float(self.c)
        s.domain = getattr(_core.dynamics.DomainType, _choice("domain", self.domain, _DOMAINS))
        s.flow = getattr(_core.dynamics.FlowType, _choice("flow", self.flow, _FLOWS))
        s.Sq = float(self.Sq)
        s.beta = float(self.beta)
        s.squirming = getattr(_core.dynamics.SquirmingChoice,
                              _choice("squirming", self.squirming, _SQUIRMING))
        s.G_bh = None if self.G_bh is None else float(self.G_bh)
        s.G_bh_shear = None if self.G_bh_shear is None else float(self.G_bh_shear)
        g = np.asarray(self.gravity, dtype=float)
        if g.shape != (3,):
            raise ValueError(f"gravity must be a 3-vector, got shape {g.shape}")
        s.gravity = g
        s.J_sh = None if self.J_sh is None else float(self.J_sh)
        s.J_sq = None if self.J_sq is None else float(self.J_sq)
        s.alpha2 = float(self.alpha2)
        seed = _whole("seed", self.seed)
        if seed < 0:
            raise ValueError(f"seed must be >= 0, got {seed}")
        s.seed = seed
        s.initial = getattr(_core.dynamics.InitialType, _choice("initial", self.initial, _INITIAL))
        s.initial_min_gap = float(self.initial_min_gap)
        for key in ("positions", "orientations"):
            value = getattr(self, key)
            if value is not None:
                a = np.ascontiguousarray(value, dtype=float)
                if a.ndim != 2 or a.shape[1] != 3:
                    raise ValueError(f"{key} must have shape (n, 3), got {a.shape}")
                setattr(s, key, a)
        s.integrator = getattr(
            _core.dynamics.IntegratorType, _choice("integrator", self.integrator, _INTEGRATORS)
        )
        s.dt = float(self.dt)
        s.tol = float(self.tol)
        s.cutoff = float(self.cutoff)
        s.solver = getattr(_core.dynamics.SolverChoice, _choice("solver", self.solver, _SOLVERS))
        s.solver_tol = float(self.solver_tol)
        s.hydrodynamics = getattr(
            _core.dynamics.Hydrodynamics,
            _choice("hydrodynamics", self.hydrodynamics, _HYDRODYNAMICS),
        )
        s.r_lub = float(self.r_lub)
        s.ewald_tol = float(self.ewald_tol)
        s.validate()
        return s

    def validate(self) -> None:
        """Raise ValueError naming the key and its allowed range if the scene is invalid."""
        self.to_core()

    @property
    def uses_pair_database(self) -> bool:
        """Whether the engine needs the squirmer pair database: squirming = pairdb, Sq > 0."""
        return self.squirming == "pairdb" and float(self.Sq) > 0

    @property
    def side(self) -> float:
        """Cube side L = (4 pi n / (3 c))^(1/3), in a."""
        return (4.0 * math.pi * self.n / (3.0 * self.c)) ** (1.0 / 3.0)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Scene:
        """A scene from a mapping of field names (unknown keys are a ValueError)."""
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"unknown scene keys: {', '.join(unknown)}")
        return cls(**data)
