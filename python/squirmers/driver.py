"""The Python driver: run or resume a run file with the engine's frame loop
(``_core.run.Runner``, the same code as ``squirmers-run``), writing each frame and restart
state as the run goes (crash safety: see squirmers.runfile).

    spec = squirmers.scene_file.load("examples/tiny.toml")
    squirmers.driver.run(spec, "tiny.h5")          # prepare + execute
    squirmers.driver.execute("tiny.h5")            # resume an interrupted run (or finish)
    squirmers.driver.execute("tiny.h5", dt=1e-4)   # resume a stopped run with a smaller step

Tests only: SQUIRMERS_TEST_KILL_AT_FRAME=k makes the run SIGKILL itself once frame k is
appended, before its restart state is written (tests/test_runfile.py; squirmers-run the same).
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path
from typing import Callable, Optional, TextIO

from . import _core
from . import runfile as _rf
from . import scene_file as _sf

ProgressFn = Callable[[float, float], None]


class Progress:
    """Progress of simulated time on ``stream`` (stderr): a bar redrawn in place on a
    terminal, otherwise a plain line at most every ``every`` seconds of wall time. Shows the
    simulated time, the rate (simulated time per wall second) and the wall time left."""

    def __init__(self, t_end: float, t_start: float = 0.0, stream: TextIO | None = None,
                 every: float = 5.0):
        self.t_end, self.t_start = t_end, t_start
        self.stream = stream if stream is not None else sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.every = 0.2 if self.tty else every
        self.start = self.last = time.monotonic()

    def __call__(self, t: float, t_end: float) -> None:
        now = time.monotonic()
        final = t >= t_end
        if not final and now - self.last < self.every:
            return
        self.last = now
        wall = now - self.start
        rate = (t - self.t_start) / wall if wall > 0 else 0.0
        left = (t_end - t) / rate if rate > 0 else float("nan")
        frac = t / t_end if t_end > 0 else 1.0
        text = f"t = {t:.4g} / {t_end:.4g}  {rate:.3g} time units/s  {left:.0f} s left"
        if self.tty:
            bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
            self.stream.write(f"\r[{bar}] {100 * frac:5.1f}%  {text}" + ("\n" if final else ""))
        else:
            self.stream.write(f"{100 * frac:5.1f}%  {text}\n")
        self.stream.flush()


def prepare(spec: _sf.RunSpec, path: str | Path, overwrite: bool = False) -> Path:
    """Write the run file for ``spec`` without running it (``squirmers-run`` can run it)."""
    _rf.create(path, spec, overwrite=overwrite)
    return Path(path)


def _pair_table(f: _rf.RunFile, spec: _sf.RunSpec):
    """The pair table the run file carries (checked against its hash), after checking the
    recorded database identity against this build and the file's own table (the same
    checks and messages as squirmers-run). No package data is read."""
    there = f.database
    here = _core.run.resistance_identity()
    if there.get("resistance") != here:
        raise ValueError(f"{f.path}: database resistance is '{there.get('resistance')}' but "
                         f"this build has '{here}'")
    table = f.pair_table()
    if spec.scene.uses_pair_database and table is None:
        raise ValueError(f"{f.path}: scene squirming = pairdb but the run file carries no pair "
                         f"database (/parameters/pairdb missing)")
    expected = _rf.database_identity(spec.scene, table.content_hash if table else "")
    model = there.get("squirming_model")
    if model != expected["squirming_model"]:
        raise ValueError(f"{f.path}: database squirming_model is '{model}' but the scene and "
                         f"the run file's pair database give '{expected['squirming_model']}'")
    return table


def execute(path: str | Path, progress: Optional[ProgressFn] = None,
            stop_after: Optional[int] = None, dt: Optional[float] = None) -> int:
    """Run the run file at ``path`` from its last restart state (or from the start) to the
    end. ``progress(t, t_end)`` is called after every frame; ``stop_after`` frames (for
    tests) stops early as if killed after a restart; ``dt``: go on with that step from the
    restart state, the integrator started afresh (after a stop; the file's scene.dt becomes
    ``dt``). Returns the number of frames in the file.
    Raises ValueError for a bad file and squirmers.SimulationError when a step fails.
    Eigen runs one thread meanwhile unless OMP_NUM_THREADS is set (run/threads.hpp)."""
    previous = _core.run.default_run_threads()  # one thread unless OMP_NUM_THREADS is set
    try:
        return _execute(path, progress, stop_after, dt)
    finally:
        _core.run.set_eigen_threads(previous)


def _kill_frame() -> int:
    """The frame after whose append the run kills itself (SQUIRMERS_TEST_KILL_AT_FRAME), or -1."""
    value = os.environ.get("SQUIRMERS_TEST_KILL_AT_FRAME")
    if value is None:
        return -1
    try:
        return int(value)
    except ValueError:
        raise ValueError(f"SQUIRMERS_TEST_KILL_AT_FRAME must be a frame index, got {value!r}") \
            from None


def _execute(path, progress, stop_after, dt) -> int:
    kill_at = _kill_frame()
    with _rf.RunFile(path, "r+") as f:
        spec = f.spec
        if dt is not None:
            spec.scene.dt = dt
        spec.validate()
        table = _pair_table(f, spec)
        runner = _core.run.Runner(spec.scene.to_core(), spec.run.to_core(), table)
        restart = f.restart()
        if restart is None:
            f.truncate(0)
        else:
            checkpoint, frame = restart
            f.truncate(frame + 1)
            if dt is None:
                runner.restore(checkpoint, frame)
            else:
                # A restart state with the fresh integrator suits either step, so a kill
                # before the new dt is written leaves a run that goes on with the old one.
                runner.restore_state(checkpoint, frame)
                f.write_restart(runner.checkpoint(), frame)
        if dt is not None:
            f.write_dt(dt)
        every = spec.run.restart_every
        done = 0
        while not runner.done:
            frame = runner.next_frame()
            f.append(frame)
            if frame["index"] == kill_at:
                os.kill(os.getpid(), signal.SIGKILL)
            if frame["index"] % every == 0 or runner.done:
                f.write_restart(runner.checkpoint(), frame["index"])
            if progress is not None:
                progress(frame["t"], spec.run.t_end)
            done += 1
            if stop_after is not None and done >= stop_after:
                break
        return f.frames


def run(spec: _sf.RunSpec, path: str | Path, progress: Optional[ProgressFn] = None,
        overwrite: bool = False) -> int:
    """Prepare the run file and run it to the end; returns the number of frames."""
    prepare(spec, path, overwrite=overwrite)
    return execute(path, progress=progress)


__all__ = ["Progress", "execute", "prepare", "run"]
