"""Particle stress (model.md §7; paper 2.7-2.9) of a configuration, and runs with the stress
sampled along the way.

H_i = S_i + S'_i + J_i per particle, with the stresslet S_i = (R_SE:E_inf - R_SU.U* + S_sq)_i,
the antisymmetric torque part S'_ab = +(1/2) eps_abk T_k (T the gravity torque; the sign is
fixed by Brenner's (4.3), see docs/stress.md) and the elastic part J (2.9), half of each
pair's -r_ij F_ij to each sphere. U* is split by linearity into the parts driven by
Phi:E_inf + F_rep, by F_sq and by F_tor, giving the paper's three contributions

    shearing         = strain + drag_shear + elastic
    squirming        = squirm + drag_squirm
    bottom_heaviness = torque + drag_torque

which add up to the total H. Tensors are (N, 3, 3) (or (M, 3, 3) averages) in mu a^3 gamma-dot
(mu a^3 B1 in still fluid), index order [a, b] = H_ab as in eta_xy = 1 + (3/4pi) H_xy c.
"""

from __future__ import annotations

import dataclasses
import json
from typing import TYPE_CHECKING

import numpy as np

from . import _core
from .dynamics import _EngineCounters
from .scene import Scene

if TYPE_CHECKING:
    from .analysis import ShearRheology

PIECES = tuple(_core.stress.PIECES)
#: The paper's three contributions as the pieces each sums, and the stresslet's pieces (the
#: engine's tables, cpp/squirmers/stress/particle_stress.hpp).
CONTRIBUTIONS = {name: tuple(pieces) for name, pieces in _core.stress.CONTRIBUTIONS.items()}
STRESSLET = tuple(_core.stress.STRESSLET)


@dataclasses.dataclass(frozen=True)
class ParticleStress:
    """The seven pieces of H for every particle, each (N, 3, 3); U*, Omega* (N, 3); the
    smallest surface gap of the configuration."""

    strain: np.ndarray
    drag_shear: np.ndarray
    elastic: np.ndarray
    squirm: np.ndarray
    drag_squirm: np.ndarray
    torque: np.ndarray
    drag_torque: np.ndarray
    U: np.ndarray
    W: np.ndarray
    min_gap: float

    def contribution(self, name: str) -> np.ndarray:
        """'shearing', 'squirming' or 'bottom_heaviness' (N, 3, 3)."""
        return sum(getattr(self, p) for p in CONTRIBUTIONS[name])

    @property
    def stresslet(self) -> np.ndarray:
        """S = R_SE:E_inf - R_SU.U* + S_sq (N, 3, 3), symmetric: every piece but S' and J."""
        return sum(getattr(self, p) for p in STRESSLET)

    @property
    def total(self) -> np.ndarray:
        """H = S + S' + J (N, 3, 3): every piece."""
        return sum(getattr(self, p) for p in PIECES)

    def mean(self) -> np.ndarray:
        """Particle average of H (3, 3)."""
        return self.total.mean(axis=0)


def _from_dict(d: dict) -> ParticleStress:
    pieces = {p: np.asarray(d[p]).reshape(-1, 3, 3) for p in PIECES}
    return ParticleStress(**pieces, U=d["U"], W=d["W"], min_gap=float(d["min_gap"]))


class StressEvaluator:
    """Evaluates the particle stress of configurations under one scene's physics (the
    engine's domain, background flow, squirming, gravity and repulsion; no time stepping).

    ``factorisation``: 'auto' (the engine's: Cholesky, LU when R is not positive
    definite), 'cholesky' (refuse an indefinite R) or 'lu'. The pairwise-additive R of many
    spheres without a cutoff is indefinite in its three collective-translation modes
    (docs/stress.md). ``database``: the squirmer pair database of ``squirming = "pairdb"``
    (None: the shipped file; a path, PairDatabase or PairTable)."""

    def __init__(self, scene: Scene, factorisation: str = "auto", database=None):
        from . import pairdb

        self._scene = scene.copy()  # the engine's scene: later edits of `scene` do not reach it
        self._cpp_obj = _core.stress.StressEvaluator(scene.to_core(), factorisation,
                                                     pairdb.table_for(scene, database))

    @property
    def scene(self) -> Scene:
        return self._scene.copy()

    def offset(self, t: float) -> float:
        """Lees-Edwards image offset delta(t) = (shear rate L t) mod L of the scene's box
        (0 unbounded or in still fluid)."""
        return float(self._cpp_obj.domain.offset(float(t)))

    def __call__(self, positions, orientations, t: float = 0.0) -> ParticleStress:
        """ParticleStress of positions (N, 3), unit orientations (N, 3) at time t (which sets
        the Lees-Edwards offset, or the Kraynik-Reinelt lattice in planar extension). Raises
        RuntimeError (squirmers.SimulationError) for touching spheres."""
        x = np.ascontiguousarray(positions, dtype=np.float64)
        e = np.ascontiguousarray(orientations, dtype=np.float64)
        for name, a in (("positions", x), ("orientations", e)):
            if a.ndim != 2 or a.shape[1] != 3:
                raise ValueError(f"{name} must have shape (N, 3), got {a.shape}")
        if x.shape != e.shape:
            raise ValueError(f"positions {x.shape} and orientations {e.shape} differ in shape")
        if not np.all(np.isfinite(e)) or np.any(np.linalg.norm(e, axis=1) == 0):
            raise ValueError("orientations must be finite and non-zero")
        e = np.ascontiguousarray(e / np.linalg.norm(e, axis=1, keepdims=True))
        return _from_dict(self._cpp_obj.evaluate_at(x, e, float(t)))


def particle_stress(scene: Scene, positions, orientations, t: float = 0.0,
                    factorisation: str = "auto") -> ParticleStress:
    """ParticleStress of one configuration (see StressEvaluator)."""
    return StressEvaluator(scene, factorisation)(positions, orientations, t)


@dataclasses.dataclass(frozen=True)
class StaticRheology:
    """The instantaneous rheology of one configuration: H, the particle average of H_i
    (3, 3, mu a^3 gamma-dot); contributions, the particle averages of "shearing",
    "squirming" and "bottom_heaviness" (3, 3 each, adding up to H); rheology, their
    viscometric functions (squirmers.analysis.ShearRheology, floats); min_gap, the
    smallest surface gap."""

    H: np.ndarray
    contributions: dict[str, np.ndarray]
    rheology: ShearRheology
    min_gap: float


def static_rheology(scene: Scene, positions=None, orientations=None, t: float = 0.0,
                    factorisation: str = "auto") -> StaticRheology:
    """StaticRheology of one configuration, without time stepping. Without positions, the
    scene's own initial state (lattice, random or explicit) is used."""
    from .analysis import rheology

    if positions is None:
        if orientations is not None:
            raise ValueError("orientations given without positions")
        state = Rheometer(scene).state
        x, e, t = state.positions, state.orientations, state.t
    else:
        x, e = positions, orientations
    p = StressEvaluator(scene, factorisation)(x, e, t)
    H = p.mean()
    return StaticRheology(
        H=H, contributions={name: p.contribution(name).mean(axis=0) for name in CONTRIBUTIONS},
        rheology=rheology(H, scene.c), min_gap=float(p.min_gap))


@dataclasses.dataclass(frozen=True)
class RheologyRecord:
    """Samples of a run: t (M,); pieces (M, 7, 3, 3), the particle averages of PIECES in
    that order; U, W (M, 3) particle averages of U*, Omega*; min_gap (M,) at each sample;
    kept states state_t (K,), positions (K, N, 3) unwrapped, orientations (K, N, 3); the
    scene."""

    scene: Scene
    t: np.ndarray
    pieces: np.ndarray
    U: np.ndarray
    W: np.ndarray
    min_gap: np.ndarray
    state_t: np.ndarray
    positions: np.ndarray
    orientations: np.ndarray

    def piece(self, name: str) -> np.ndarray:
        """(M, 3, 3) series of one piece."""
        return self.pieces[:, PIECES.index(name)]

    def contribution(self, name: str) -> np.ndarray:
        """(M, 3, 3) series of 'shearing', 'squirming' or 'bottom_heaviness'."""
        return sum(self.piece(p) for p in CONTRIBUTIONS[name])

    @property
    def total(self) -> np.ndarray:
        """(M, 3, 3) series of the particle-averaged H."""
        return self.pieces.sum(axis=1)

    def save(self, path) -> None:
        """numpy .npz with every array and the scene (JSON, without explicit arrays)."""
        scene = {k: v for k, v in dataclasses.asdict(self.scene).items()
                 if k not in ("positions", "orientations")}
        arrays = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
                  if f.name != "scene"}
        np.savez_compressed(path, scene=np.array(json.dumps(scene)), **arrays)

    @classmethod
    def load(cls, path) -> RheologyRecord:
        """The record written by ``save``."""
        with np.load(path) as f:
            scene = json.loads(str(f["scene"]))
            scene["gravity"] = tuple(scene["gravity"])
            return cls(Scene(**scene), *(f[k] for k in ("t", "pieces", "U", "W", "min_gap",
                                                         "state_t", "positions",
                                                         "orientations")))


class Rheometer(_EngineCounters):
    """A Simulation of ``scene`` with the stress sampled during the run. Squirming: the
    scene's ``squirming``: ``pairdb`` the pairwise superposition of squirming.md §3 over
    the 22 functions of ``database`` (None: the shipped file; forces, torques and
    stresslets), or ``solitary``."""

    def __init__(self, scene: Scene, database=None):
        from . import pairdb

        self._scene = scene.copy()  # the engine's scene: later edits of `scene` do not reach it
        self._cpp_obj = _core.stress.Rheometer(scene.to_core(),
                                               pairdb.table_for(scene, database))

    @property
    def scene(self) -> Scene:
        return self._scene.copy()

    def run(self, t_end: float, sample_every: int = 10, state_every: int = 0) -> RheologyRecord:
        """Advance to ``t_end``: sample the current state and then every ``sample_every``
        steps (interval sample_every * dt); keep the full state of every ``state_every``-th
        sample (0: none). Raises squirmers.SimulationError if a step fails."""
        d = self._cpp_obj.run(float(t_end), int(sample_every), int(state_every))
        return RheologyRecord(self._scene, d["t"], d["pieces"], d["U"], d["W"], d["min_gap"],
                              d["state_t"], d["positions"], d["orientations"])

    def stress(self) -> ParticleStress:
        """ParticleStress of the current state."""
        return _from_dict(self._cpp_obj.evaluate_now())



__all__ = ["CONTRIBUTIONS", "PIECES", "ParticleStress", "Rheometer", "RheologyRecord",
           "StaticRheology", "StressEvaluator", "particle_stress", "static_rheology"]
