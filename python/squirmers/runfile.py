"""Run files: one HDF5 file per run (layout: docs/runfile.md), read and written with h5py.

The layout (format version, elements, per-frame values, the scene's attributes) is the
engine's (cpp/squirmers/run/run_layout.hpp), which the standalone executable's HDF5 writer
(cpp/squirmers/io/) uses too; the frame loop is the engine's ``run::drive``, into a
``RunFile`` (a ``_core.run.RunStore``).

    /                                 attr squirmers_run_file = 2 (format version)
    /h5md                             attr version = [1, 1]; author/, creator/ (H5MD 1.1)
    /parameters/scene                 one attribute per Scene field (None: absent), toml =
                                      the scene file text; positions/orientations datasets
                                      for an explicit start
    /parameters/run                   t_end, average_from, frame_interval, restart_every,
                                      record
    /parameters/database              resistance, squirming_model (what the engine used:
                                      "pairdb sha256:<hash>", "solitary")
    /parameters/pairdb                the squirmer pair database the run uses (scenes with
                                      squirming = pairdb, Sq > 0): datasets eps, values,
                                      second, lubrication, tail_c, tail_c2, tail_p, limits
                                      (pairdb.TABLE_ARRAYS); attrs sha256 (content hash of
                                      those arrays), source, source_sha256 and the database
                                      file's provenance attributes
    /particles/all/box                dimension = 3, boundary = periodic x3 (none x3)
    /particles/all/box/edges          value (M, 3, 3): rows (L,0,0), (delta,L,0), (0,0,L)
    /particles/all/position           value (M, N, 3) wrapped into the box, step, time
    /particles/all/image              value (M, N, 3) int64: unwrapped = position + image.edges
    /particles/all/orientation        value (M, N, 3) unit vectors, step, time
    /observables/min_gap              value (M,)  smallest surface gap r/a - 2
    /observables/lees_edwards_offset  value (M,)  delta(t)
    /observables/polar_order          value (M, 3) mean orientation
    /observables/stress_pieces        value (M, 7, 3, 3) particle averages of the stress
                                      pieces (squirmers.stress.PIECES order; H = their sum)
    /observables/velocity             value (M, 3) mean U*;  angular_velocity: mean Omega*
    /restart                          attr current = -1 (none), 0 or 1; slot0/, slot1/
                                      (x, e, scalars, vectors; t, step, min_gap_seen,
                                      factorisation_state, n_vectors, frame)

Every element has value/step/time datasets, chunked and resizable along the frames. A
frame is appended to every element and flushed; then the restart state goes to the slot
not in use, is flushed, and only then ``current`` points to it (flushed again). A run
killed at any moment leaves a readable file whose current restart slot is complete; on
resume the frames after it are cut and recomputed, bit for bit.
"""

from __future__ import annotations

import hashlib
import math
import os
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from . import __version__, _core
from . import scene_file as _sf
from .scene import FIELDS, KINDS, Scene

FORMAT_VERSION = _core.run.RUN_FILE_FORMAT
#: Every time-dependent element (H5MD) a run file may hold, in file order.
ELEMENTS = tuple(_core.run.element_paths())
_MAX_VECTORS = 4  # the integrators' memory: at most 4 vectors of 6N (AB4 history)


def database_identity(scene: Scene, table_hash: str = "") -> dict[str, str]:
    """What the engine uses for ``scene``: this build's resistance evaluator and the
    squirming model (the pair table's content hash when the scene uses one)."""
    return {"resistance": _core.run.resistance_identity(),
            "squirming_model": _core.run.squirming_identity(scene.to_core(), table_hash)}


def _write_pairdb(group: h5py.Group, database) -> str:
    """Copy the pair database (a PairDatabase) into ``group``; returns its content hash."""
    from . import pairdb

    for key, value in database.arrays().items():
        group.create_dataset(key, data=np.ascontiguousarray(value, dtype=np.float64))
    for key, value in database.attrs.items():
        group.attrs[key] = value
    digest = database.content_hash
    group.attrs["sha256"] = digest
    group.attrs["source"] = str(database.path)
    group.attrs["source_sha256"] = hashlib.sha256(database.path.read_bytes()).hexdigest()
    group.attrs["arrays"] = ",".join(pairdb.TABLE_ARRAYS)
    return digest


def _write_scene(group: h5py.Group, scene: Scene, text: str) -> None:
    """/parameters/scene: the engine's record of the scene, one attribute per field (the
    explicit start's arrays as datasets), and the scene file text."""
    for name, v in _core.dynamics.scene_record(scene.to_core()):
        if name == "flow_parameter" and scene.flow != "mixed":
            continue  # the mixed flow's chi only, as in scene files (run files of the other flows unchanged)
        kind = KINDS[name]
        if kind == "rows":
            group.create_dataset(name, data=np.asarray(v, dtype=np.float64))
        elif kind == "vector3":
            group.attrs[name] = np.asarray(v, dtype=np.float64)
        elif kind == "choice":
            group.attrs[name] = v
        elif kind == "integer":
            group.attrs[name] = np.int64(v)
        else:
            group.attrs[name] = np.float64(v)
    group.attrs["toml"] = text


def _read_scene(group: h5py.Group) -> Scene:
    """The scene of /parameters/scene, by the engine's rules (run_layout.hpp)."""
    record = []
    for f in FIELDS:
        name = f["name"]
        if f["kind"] == "rows":
            if name in group:
                record.append((name, group[name][()]))
        elif name in group.attrs:
            v = group.attrs[name]
            if isinstance(v, bytes):
                v = v.decode()
            elif isinstance(v, np.generic):
                v = v.item()
            record.append((name, v))
    return Scene.from_core(_core.run.scene_from_record(record))


def create(path: str | Path, spec: _sf.RunSpec, overwrite: bool = False) -> None:
    """Prepare the run file at ``path`` for ``spec``: parameters, the pair database the
    scene uses (``spec.database``, default the shipped file), empty elements and two empty
    restart slots. Raises FileExistsError if ``path`` exists (unless ``overwrite``),
    ValueError if it cannot be written, and squirmers.pairdb.PairDatabaseError (a ValueError
    naming the file; for a missing one also a FileNotFoundError) for a missing or corrupt
    database."""
    from . import pairdb

    spec.validate()
    path = Path(path)
    if path.exists() and not overwrite:
        raise FileExistsError(f"{path} exists: resume it with `squirmers run --resume {path}`, "
                         f"or pass --force to start again")
    database = pairdb.load(spec.database) if spec.scene.uses_pair_database else None
    try:
        f = h5py.File(path, "w")
    except OSError as exc:
        raise ValueError(f"cannot create run file {path}: {exc}") from None
    n = int(spec.scene.n)
    periodic = spec.scene.domain == "periodic"
    with f:
        f.attrs["squirmers_run_file"] = np.int64(FORMAT_VERSION)
        h5md = f.create_group("h5md")
        h5md.attrs["version"] = np.array([1, 1], dtype=np.int32)
        h5md.create_group("author").attrs["name"] = os.environ.get("USER", "squirmers user")
        creator = h5md.create_group("creator")
        creator.attrs["name"] = "squirmers"
        creator.attrs["version"] = __version__
        _write_scene(f.create_group("parameters/scene"), spec.scene, _sf.dumps(spec))
        run = f.create_group("parameters/run")
        run.attrs["t_end"] = np.float64(spec.run.t_end)
        run.attrs["average_from"] = np.float64(spec.run.average_from)
        run.attrs["frame_interval"] = np.float64(spec.run.frame_interval)
        run.attrs["restart_every"] = np.int64(spec.run.restart_every)
        run.attrs["record"] = list(spec.run.record)
        run.attrs["stress"] = np.int64("stress" in spec.run.record)
        digest = "" if database is None else _write_pairdb(f.create_group("parameters/pairdb"),
                                                            database)
        db = f.create_group("parameters/database")
        for key, value in database_identity(spec.scene, digest).items():
            db.attrs[key] = value
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = np.int32(3)
        box.attrs["boundary"] = ["periodic" if periodic else "none"] * 3
        # ~32 KiB chunks along the frames (at least one frame per chunk).
        for p, shape, dtype in _core.run.elements_for(list(spec.run.record), periodic,
                                                      "stress" in spec.run.record, n):
            shape = tuple(shape)
            per_frame = max(1, int(np.prod(shape))) * 8
            chunk = max(1, 32768 // per_frame)
            g = f.create_group(p)
            g.create_dataset("value", shape=(0, *shape), maxshape=(None, *shape),
                             chunks=(chunk, *shape), dtype=dtype)
            g.create_dataset("step", shape=(0,), maxshape=(None,), chunks=(max(chunk, 64),),
                             dtype=np.int64)
            g.create_dataset("time", shape=(0,), maxshape=(None,), chunks=(max(chunk, 64),),
                             dtype=np.float64)
        restart = f.create_group("restart")
        restart.attrs["current"] = np.int64(-1)
        for slot in ("slot0", "slot1"):
            s = restart.create_group(slot)
            s.create_dataset("x", shape=(n, 3), dtype=np.float64)
            s.create_dataset("e", shape=(n, 3), dtype=np.float64)
            s.create_dataset("scalars", shape=(2,), dtype=np.float64)
            s.create_dataset("vectors", shape=(_MAX_VECTORS, 6 * n), dtype=np.float64)
            for key in ("t", "min_gap_seen"):
                s.attrs[key] = np.float64(math.nan)
            for key in ("step", "n_vectors", "frame", "factorisation_state"):
                s.attrs[key] = np.int64(-1)


class RunFile(_core.run.RunStore):
    """An open run file. ``mode`` "r" (read) or "r+" (the driver's read-write); as a
    ``_core.run.RunStore`` the engine's frame loop writes to it.

    Raises FileNotFoundError when the file is missing, and ValueError naming the path when it
    is not HDF5 (corrupt), not a squirmers run file (foreign) or of another format version."""

    def __init__(self, path: str | Path, mode: str = "r"):
        super().__init__()
        self.path = Path(path)
        if not self.path.exists():
            raise FileNotFoundError(f"run file {self.path} does not exist")
        if not h5py.is_hdf5(self.path):
            raise ValueError(f"{self.path} is not an HDF5 file (corrupt or not a run file)")
        try:
            self._f = h5py.File(self.path, mode)
        except OSError as exc:
            raise ValueError(f"{self.path} cannot be opened as a run file ({mode}: corrupt HDF5, "
                             f"unwritable, or held by a running writer): {exc}") from None
        version = self._f.attrs.get("squirmers_run_file")
        if version is None:
            self._f.close()
            raise ValueError(f"{self.path} is not a squirmers run file "
                             f"(no squirmers_run_file attribute)")
        if int(version) != FORMAT_VERSION:
            self._f.close()
            raise ValueError(f"{self.path}: run file format {int(version)}, this version reads "
                             f"{FORMAT_VERSION}")
        for g in ("parameters/scene", "parameters/run", "restart"):
            if g not in self._f:
                self._f.close()
                raise ValueError(f"{self.path}: run file lacks /{g}")

    def close(self) -> None:
        self._f.close()

    def __enter__(self) -> RunFile:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def h5(self) -> h5py.File:
        return self._f

    @property
    def spec(self) -> _sf.RunSpec:
        """The scene and run settings stored in the file."""
        run = self._f["parameters/run"].attrs
        record = run.get("record", ["position", "orientation"])
        settings = _sf.RunSettings(
            t_end=float(run["t_end"]), average_from=float(run["average_from"]),
            frame_interval=float(run["frame_interval"]),
            restart_every=int(run["restart_every"]),
            record=tuple(r.decode() if isinstance(r, bytes) else str(r) for r in record))
        # The database file the run was prepared from, as the scene file named it (its
        # tables are in /parameters/pairdb: a resume never reads that file).
        database = _sf.tomllib.loads(self.scene_text).get("database")
        return _sf.RunSpec(_read_scene(self._f["parameters/scene"]), settings, database)

    @property
    def scene_text(self) -> str:
        """The scene file text the run was prepared from (every field written)."""
        return str(self._f["parameters/scene"].attrs["toml"])

    @property
    def database(self) -> dict[str, str]:
        return {k: str(v) for k, v in self._f["parameters/database"].attrs.items()}

    @property
    def pair_database(self) -> dict[str, Any] | None:
        """Provenance of the pair database the file carries (attributes of
        /parameters/pairdb: sha256, source, ...), None if it carries none."""
        if "parameters/pairdb" not in self._f:
            return None
        return {k: (v.item() if hasattr(v, "item") else v)
                for k, v in self._f["parameters/pairdb"].attrs.items()}

    def pair_table(self):
        """The C++ PairTable of the pair database the file carries (None if none), after
        checking the arrays against the recorded content hash. Raises ValueError naming the
        file when they are unreadable or differ (corrupt or modified)."""
        from . import pairdb

        if "parameters/pairdb" not in self._f:
            return None
        g = self._f["parameters/pairdb"]
        where = f"{self.path}: the pair database in /parameters/pairdb is corrupt or was modified"
        try:
            arrays = {k: g[k][()] for k in pairdb.TABLE_ARRAYS}
            recorded = str(g.attrs["sha256"])
            table = pairdb.table_from_arrays(arrays)
        except (KeyError, OSError, ValueError, TypeError) as exc:
            raise ValueError(f"{where} ({exc})") from None
        if table.content_hash != recorded:
            raise ValueError(f"{where} (content hash {table.content_hash} differs from the "
                             f"recorded sha256 {recorded})")
        return table

    def elements(self) -> list[str]:
        return [p for p in ELEMENTS if p in self._f]

    @property
    def frames(self) -> int:
        """Complete frames: the shortest value/step/time of any element."""
        lengths = [self._f[p][d].shape[0] for p in self.elements() for d in ("value", "step", "time")]
        return min(lengths) if lengths else 0

    def read(self, element: str) -> np.ndarray:
        """The first ``frames`` values of ``element`` (a key of ELEMENTS, or its last part)."""
        path = element if element in ELEMENTS else next(
            (p for p in ELEMENTS if p.rsplit("/", 1)[-1] == element), element)
        if path not in self._f:
            raise ValueError(f"{self.path} has no element {element}")
        return self._f[path]["value"][: self.frames]

    @property
    def time(self) -> np.ndarray:
        return self._f["particles/all/position/time"][: self.frames]

    @property
    def step(self) -> np.ndarray:
        return self._f["particles/all/position/step"][: self.frames]

    # ---------------------------------------------------------------- writing (driver)

    def truncate(self, frames: int) -> None:
        for p in self.elements():
            for d in ("value", "step", "time"):
                self._f[p][d].resize(frames, axis=0)
        self._f.flush()

    def _datasets(self) -> list[tuple[str, h5py.Dataset, h5py.Dataset, h5py.Dataset]]:
        """(element, value, step, time) of every element present, opened once."""
        if getattr(self, "_open", None) is None:
            self._open = [(p, self._f[p]["value"], self._f[p]["step"], self._f[p]["time"])
                          for p in self.elements()]
        return self._open

    def append(self, frame: dict) -> None:
        """Append one frame (``{"index", "t", "step", "elements": {path: value}}`` from the
        engine) to every element present, and flush."""
        values = frame["elements"]
        for p, *datasets in self._datasets():
            for ds, v in zip(datasets, (values[p], frame["step"], frame["t"])):
                m = ds.shape[0]
                ds.resize(m + 1, axis=0)
                ds[m] = v
        self._f.flush()

    def restart(self) -> tuple[dict, int] | None:
        """The current restart state (a checkpoint dict for ``Runner.restore``) and its
        frame index, or None before the first frame."""
        current = int(self._f["restart"].attrs["current"])
        if current < 0:
            return None
        if current > 1:
            raise ValueError(f"{self.path}: /restart.current must be -1, 0 or 1, got {current}")
        s = self._f[f"restart/slot{current}"]
        if "factorisation_state" not in s.attrs and "lu_streak" not in s.attrs:
            raise ValueError(f"{self.path}: restart/slot{current} has no factorisation_state "
                             "attribute: the restart state is incomplete")
        k = int(s.attrs["n_vectors"])
        cp = {"x": s["x"][()], "e": s["e"][()], "t": float(s.attrs["t"]),
              "step": int(s.attrs["step"]), "min_gap_seen": float(s.attrs["min_gap_seen"]),
              # Files written before the rename call it lu_streak (the same count).
              "factorisation_state": int(s.attrs["factorisation_state"]
                                         if "factorisation_state" in s.attrs
                                         else s.attrs["lu_streak"]),
              "scalars": s["scalars"][()], "vectors": s["vectors"][:k]}
        return cp, int(s.attrs["frame"])

    def write_restart(self, checkpoint: dict, frame: int) -> None:
        """Write into the slot not in use, flush, then switch ``current`` to it (flush)."""
        r = self._f["restart"]
        target = 1 if int(r.attrs["current"]) == 0 else 0
        s = r[f"slot{target}"]
        s["x"][...] = checkpoint["x"]
        s["e"][...] = checkpoint["e"]
        s["scalars"][...] = checkpoint["scalars"]
        vectors = np.zeros(s["vectors"].shape)
        k = checkpoint["vectors"].shape[0]
        vectors[:k] = checkpoint["vectors"]
        s["vectors"][...] = vectors
        s.attrs.modify("t", np.float64(checkpoint["t"]))
        s.attrs.modify("step", np.int64(checkpoint["step"]))
        s.attrs.modify("min_gap_seen", np.float64(checkpoint["min_gap_seen"]))
        s.attrs.modify("factorisation_state", np.int64(checkpoint["factorisation_state"]))
        s.attrs.modify("n_vectors", np.int64(k))
        s.attrs.modify("frame", np.int64(frame))
        self._f.flush()
        r.attrs.modify("current", np.int64(target))
        self._f.flush()

    def write_dt(self, dt: float) -> None:
        """The scene's step dt from now on (a resume with another step), flushed. Written
        after a restart state with the integrator started afresh, which suits either step."""
        self._f["parameters/scene"].attrs.modify("dt", np.float64(dt))
        self._f.flush()


__all__ = ["ELEMENTS", "FORMAT_VERSION", "RunFile", "create", "database_identity"]
