"""The Python driver: run or resume a run file with the engine's frame loop
(``_core.run.drive``, the same code as ``squirmers-run``), writing each frame and restart
state as the run goes (crash safety: see squirmers.runfile).

    spec = squirmers.scene_file.load("examples/tiny.toml")
    squirmers.driver.run(spec, "tiny.h5")          # prepare + execute
    squirmers.driver.execute("tiny.h5")            # resume an interrupted run (or finish)
    squirmers.driver.execute("tiny.h5", dt=1e-4)   # resume a stopped run with a smaller step

Tests only: SQUIRMERS_TEST_KILL_AT_FRAME=k makes the run SIGKILL itself once frame k is
appended, before its restart state is written (cpp/squirmers/run/drive.hpp).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable, Optional, TextIO

from . import _core
from . import runfile as _rf
from . import scene_file as _sf

ProgressFn = Callable[[float, float], None]


class Progress:
    """Progress of simulated time on ``stream`` (stderr), the engine's text (run/progress.hpp):
    a bar redrawn in place on a terminal, otherwise a plain line at most every ``every``
    seconds of wall time, with the simulated time, the rate and the wall time left."""

    def __init__(self, t_end: float, t_start: float = 0.0, stream: TextIO | None = None,
                 every: float = 5.0):
        self.stream = stream if stream is not None else sys.stderr
        tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._progress = _core.run.Progress(t_end, t_start, tty, every)

    def __call__(self, t: float, t_end: float) -> None:
        text = self._progress.update(t)
        if text:
            self.stream.write(text)
            self.stream.flush()


def prepare(spec: _sf.RunSpec, path: str | Path, overwrite: bool = False) -> Path:
    """Write the run file for ``spec`` without running it (``squirmers-run`` can run it)."""
    _rf.create(path, spec, overwrite=overwrite)
    return Path(path)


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


def _execute(path, progress, stop_after, dt) -> int:
    with _rf.RunFile(path, "r+") as f:
        spec = f.spec
        if dt is not None:
            spec.scene.dt = dt
        spec.validate()
        scene = spec.scene.to_core()
        # The pair table the run file carries (checked against its hash), and the recorded
        # identity against this build and that table: no package data is read.
        table = f.pair_table()
        there = f.database
        _core.run.check_identity(str(f.path), there.get("resistance", ""),
                                 there.get("squirming_model", ""), scene, table)
        runner = _core.run.Runner(scene, spec.run.to_core(), table)
        _core.run.drive(runner, f, dt=dt, stop_after=stop_after, progress=progress)
        return f.frames


def run(spec: _sf.RunSpec, path: str | Path, progress: Optional[ProgressFn] = None,
        overwrite: bool = False) -> int:
    """Prepare the run file and run it to the end; returns the number of frames."""
    prepare(spec, path, overwrite=overwrite)
    return execute(path, progress=progress)


__all__ = ["Progress", "execute", "prepare", "run"]
