"""The engine: ``Simulation(scene)`` over the C++ ``squirmers::dynamics::Simulation``.

Equation of motion (model.md §3): 0 = -R.U* + Phi:E_inf + F_sq + F_tor + F_rep, solved
for U* = (U - u_inf(x), Omega - Omega_inf) each step; positions and orientations advance by
dx/dt = u_inf(x) + U*, de/dt = (Omega_inf + Omega*) x e (model.md §9).

F_sq follows ``scene.squirming``: ``pairdb`` (default) the pairwise superposition of the
squirmer pair database (squirming.md §3; the shipped database unless another is given),
``solitary`` each squirmer's own 4 pi mu a B1 e and 4 pi mu a^2 B2 (ee - I/3) only.

Units: a = mu = 1; time 1/shear rate (shear) or a/B1 (still fluid). Arrays are (N, 3)
float64; positions are unwrapped (see ``wrapped_positions``).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _core
from .scene import Scene


@dataclasses.dataclass(frozen=True)
class State:
    """positions (N, 3) unwrapped, orientations (N, 3) unit, time t, step count, and the
    Lees-Edwards image offset delta(t) = (shear rate * L * t) mod L."""

    positions: np.ndarray
    orientations: np.ndarray
    t: float
    step: int
    offset: float


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """Recorded states: t (M,), step (M,), positions (M, N, 3), orientations (M, N, 3) and
    the smallest surface gap r/a - 2 of each state, min_gap (M,)."""

    t: np.ndarray
    step: np.ndarray
    positions: np.ndarray
    orientations: np.ndarray
    min_gap: np.ndarray


class _EngineCounters:
    """What an engine has seen so far (Simulation, stress.Rheometer: ``_cpp_obj`` holds the
    C++ engine): its state, the smallest gap, the force balance solves, rejected steps."""

    @property
    def state(self) -> State:
        x, e, t, step, offset = self._cpp_obj.state()
        return State(x, e, t, step, offset)

    @property
    def min_gap_seen(self) -> float:
        """Smallest surface gap of any accepted state so far (inf if no pairs)."""
        return self._cpp_obj.min_gap_seen

    @property
    def evaluations(self) -> int:
        """Right-hand-side evaluations (force balance solves) so far."""
        return self._cpp_obj.evaluations

    @property
    def rejected_steps(self) -> int:
        """Steps the adaptive integrators rejected and retried."""
        return self._cpp_obj.rejected_steps


class Simulation(_EngineCounters):
    """A scene and its state, advanced by the scene's integrator.

    Results are bit-for-bit reproducible for a given scene, seed and build.
    Raises ``squirmers.SimulationError`` (a RuntimeError) when a step cannot be taken
    (overlap, non-finite value), naming the pair, the gap and the time.
    """

    def __init__(self, scene: Scene, database=None):
        """``database``: the squirmer pair database for ``squirming = "pairdb"`` (None: the
        shipped file; a path, a ``squirmers.pairdb.PairDatabase`` or its ``table``)."""
        from . import pairdb

        self._scene = scene.copy()  # the engine's scene: later edits of `scene` do not reach it
        core = scene.to_core()
        self._cpp_obj = _core.dynamics.Simulation(core, pairdb.table_for(scene, database))

    @property
    def scene(self) -> Scene:
        return self._scene.copy()

    def set_state(self, positions, orientations, t: float | None = None) -> None:
        """Set positions (N, 3), orientations (N, 3; normalised here) and time (default:
        keep the current time). The multistep history is restarted."""
        self._cpp_obj.set_state(positions, orientations, self.state.t if t is None else float(t))

    def wrapped_positions(self) -> np.ndarray:
        """(N, 3) images of the positions inside [0, L)^3 (periodic domain)."""
        return self._cpp_obj.wrapped_positions()

    def velocities(self) -> tuple[np.ndarray, np.ndarray]:
        """U* (N, 3) and Omega* (N, 3) of the current state, relative to the background
        flow, in a shear rate (or B1) units."""
        return self._cpp_obj.velocities()

    def right_hand_side(self) -> np.ndarray:
        """(N, 6) right-hand side [F, L] of the last force balance (``velocities`` or a
        step): Phi:E_inf + F_sq + F_tor + F_rep (model.md §3); in still fluid with no gravity
        or repulsion, the squirming forces and torques F_sq alone."""
        return self._cpp_obj.right_hand_side()

    def advance(self, t_end: float, record_every: int = 1) -> Trajectory:
        """Advance to ``t_end``, recording the state after every ``record_every``-th step
        (counted from the start of the run) and the final state. The fixed-step scheme
        takes whole steps only."""
        t, step, x, e, gap = self._cpp_obj.advance(float(t_end), int(record_every))
        return Trajectory(t, step, x, e, gap)

    def timings(self) -> dict:
        """Seconds in pair search, assembly and solve; the number of solves (calls), CG
        iterations, and solves where R was not positive definite (indefinite: LU used)."""
        return self._cpp_obj.timings()


__all__ = ["Simulation", "State", "Trajectory"]
