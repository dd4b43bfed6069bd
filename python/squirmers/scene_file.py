"""Scene files: the engine's ``Scene`` (python/squirmers/scene.py) written in TOML, plus the
``[run]`` table (run length, averaging window, what to record and how often).

    database = "my_pairdb.h5"   # optional: the squirmer pair database (relative to this
                                # file; default the shipped one), copied into the run file
    [scene]                 # any field of squirmers.Scene; missing ones: its defaults, the
                            # paper's baseline
    n = 64                  # N
    c = 0.1                 # volume fraction
    flow = "shear"          # or "planar-extension", "mixed" (u = (y, chi x, 0), chi =
                            # flow_parameter), "uniaxial-extension" (unbounded); docs/extension.md
    Sq = 1.0                # 2 B1 / (3 a shear rate); inf: still fluid
    beta = 5.0              # B2 / B1
    squirming = "pairdb"    # the paper's model (default); "solitary": no squirming interactions
    hydrodynamics = "stokesian"  # default; "pairwise": the paper's method; "lubrication"
    J_sh = 1e-2             # repulsion alpha1 in shear units (or J_sq = alpha1 / squirming)
    alpha2 = 1000.0
    seed = 1
    [run]
    t_end = 100.0           # the run covers [0, t_end]
    average_from = 20.0     # averages over [average_from, t_end]
    frame_interval = 0.1    # simulated time between recorded frames
    restart_every = 1       # frames between restart states
    record = ["position", "orientation", "stress"]   # also "image"; the geometric
                                                     # observables are always recorded

Defaults are squirmers.Scene's, the paper's baseline (Ishikawa & Pedley 2007 §3: N = 64,
c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000), and t = 0-100 averaged over 20-100:
an empty file is ``RunSpec(Scene())``. Without J_sh or J_sq the repulsion is the baseline's
on the flow's own scale (J_sq = 1e-2 in still fluid); ``J_sh = 0`` switches it off. Each
key's type is its field's kind in the engine's field table (squirmers.scene.FIELDS).
Unknown keys, wrong types and out-of-range values raise ValueError naming the key.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib

from . import _core
from .scene import KINDS, Scene, _core_scene

RECORDABLE = ("position", "orientation", "image", "stress")

#: The TOML type of each scene key, from its field's kind.
_TOML_KIND = {"integer": "int", "number": "float", "optional": "float", "choice": "str",
              "vector3": "vec3", "rows": "rows"}
_KINDS = {name: _TOML_KIND[kind] for name, kind in KINDS.items()}


@dataclasses.dataclass
class RunSettings:
    """Run length [0, t_end], averaging window [average_from, t_end], frame interval (all in
    the scene's time unit), restart states every ``restart_every`` frames and the particle
    elements recorded (``position`` is always written; ``orientation``, ``image``) and
    whether the particle stress is evaluated at every frame (``stress``)."""

    t_end: float = 100.0
    average_from: float = 20.0
    frame_interval: float = 0.1
    restart_every: int = 1
    record: tuple[str, ...] = ("position", "orientation", "stress")

    def to_core(self) -> _core.run.Settings:
        s = _core.run.Settings()
        s.t_end = float(self.t_end)
        s.average_from = float(self.average_from)
        s.frame_interval = float(self.frame_interval)
        s.restart_every = int(self.restart_every)
        s.stress = "stress" in self.record
        return s

    @property
    def frames(self) -> int:
        """Frames after the initial one."""
        return self.to_core().frames


@dataclasses.dataclass
class RunSpec:
    """A scene file: what is simulated (``scene``), how the run goes (``run``) and the
    squirmer pair database file (``database``; None: the shipped one) that a new run file
    copies in when the scene uses it (``scene.uses_pair_database``)."""

    scene: Scene
    run: RunSettings = dataclasses.field(default_factory=RunSettings)
    database: str | None = None

    def validate(self) -> None:
        """ValueError naming the key and its allowed range when anything is invalid."""
        core = _scene_error(self.scene.to_core)
        for r in self.run.record:
            if r not in RECORDABLE:
                raise ValueError(f"run.record entries must be among {', '.join(RECORDABLE)}; "
                                 f"got {r!r}")
        try:
            self.run.to_core().validate(core)
        except ValueError as exc:
            raise ValueError(f"run.{exc}") from None


def _scene_error(fn):
    try:
        return fn()
    except ValueError as exc:
        raise ValueError(f"scene.{exc}") from None


def _typed(table: str, key: str, value: Any, kind: str) -> Any:
    where = f"{table}.{key}"
    if kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{where} must be an integer, got {value!r} ({type(value).__name__})")
        return value
    if kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{where} must be a number, got {value!r} ({type(value).__name__})")
        return float(value)
    if kind == "str":
        if not isinstance(value, str):
            raise ValueError(f"{where} must be a string, got {value!r} ({type(value).__name__})")
        return value
    if kind == "vec3":
        if (not isinstance(value, list) or len(value) != 3
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
            raise ValueError(f"{where} must be a list of 3 numbers, got {value!r}")
        return tuple(float(v) for v in value)
    if kind == "rows":
        if (not isinstance(value, list)
                or not all(isinstance(r, list) and len(r) == 3 for r in value)
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                           for r in value for v in r)):
            raise ValueError(f"{where} must be a list of [x, y, z] rows of numbers")
        return [[float(v) for v in r] for r in value]
    raise AssertionError(kind)


def _scene_kind(key: str) -> str:
    return _KINDS[key]


def from_dict(data: dict[str, Any]) -> RunSpec:
    """A validated RunSpec from the parsed TOML (tables ``scene`` and ``run``)."""
    unknown = sorted(set(data) - {"scene", "run", "database"})
    if unknown:
        raise ValueError(f"unknown scene file tables: {', '.join(unknown)} (allowed: scene, run"
                         f"; and the key database)")
    database = data.get("database")
    if database is not None and not isinstance(database, str):
        raise ValueError(f"database must be a path (string) to a pair database file, got "
                         f"{database!r}")
    scene_in = data.get("scene", {})
    run_in = data.get("run", {})
    for name, table in (("scene", scene_in), ("run", run_in)):
        if not isinstance(table, dict):
            raise ValueError(f"{name} must be a table")
    fields = set(_KINDS)
    unknown = sorted(set(scene_in) - fields)
    if unknown:
        raise ValueError(f"unknown scene keys: {', '.join('scene.' + k for k in unknown)} "
                         f"(allowed: {', '.join(sorted(fields))})")
    values = {key: _typed("scene", key, value, _scene_kind(key)) for key, value in scene_in.items()}
    run_fields = {f.name for f in dataclasses.fields(RunSettings)}
    unknown = sorted(set(run_in) - run_fields)
    if unknown:
        raise ValueError(f"unknown run keys: {', '.join('run.' + k for k in unknown)} "
                         f"(allowed: {', '.join(sorted(run_fields))})")
    run_values = {}
    for key, value in run_in.items():
        if key == "record":
            if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
                raise ValueError(f"run.record must be a list of strings, got {value!r}")
            run_values[key] = tuple(dict.fromkeys(["position", *value]))
        else:
            kind = "int" if key == "restart_every" else "float"
            run_values[key] = _typed("run", key, value, kind)
    spec = RunSpec(Scene(**values), RunSettings(**run_values), database)
    spec.validate()
    return spec


def loads(text: str) -> RunSpec:
    """Parse and validate a scene file's text."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"scene file is not valid TOML: {exc}") from None
    return from_dict(data)


def load(path: str | Path) -> RunSpec:
    """Parse and validate the scene file at ``path`` (errors name the file)."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise FileNotFoundError(f"scene file {path} does not exist") from None
    except OSError as exc:
        raise ValueError(f"cannot read scene file {path}: {exc.strerror}") from None
    try:
        spec = loads(text)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    if spec.database is not None:  # relative to the scene file
        spec.database = str((path.parent / spec.database).resolve())
    return spec


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)  # shortest round-trip form: reading it back gives the same double
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def dumps(spec: RunSpec) -> str:
    """The scene file text of ``spec``: every field written, so that it does not depend on
    the defaults of the version that reads it; ``loads(dumps(s))`` gives ``s`` again."""
    lines = [] if spec.database is None else [f"database = {_toml_value(spec.database)}", ""]
    lines.append("[scene]")
    # Every field with a value, the baseline repulsion as the key it means (the engine's
    # record), so the text reads back the same scene under any later defaults.
    for name, v in _core.dynamics.scene_record(_scene_error(lambda: _core_scene(spec.scene))):
        if name == "flow" and v == "shear":
            # flow: written only when it is not simple shear, so that a shear scene's text (and
            # its campaign key) is the one of the versions before the key existed.
            continue
        if name == "flow_parameter" and spec.scene.flow != "mixed":
            continue  # the mixed flow's chi only: other scenes' texts (and keys) stay as they were
        if _KINDS[name] == "rows":
            v = [[float(x) for x in row] for row in v]
        elif _KINDS[name] == "vec3":
            v = [float(x) for x in v]
        lines.append(f"{name} = {_toml_value(v)}")
    lines.append("")
    lines.append("[run]")
    for f in dataclasses.fields(RunSettings):
        lines.append(f"{f.name} = {_toml_value(getattr(spec.run, f.name))}")
    text = "\n".join(lines) + "\n"
    return text


__all__ = ["RunSettings", "RunSpec", "dumps", "from_dict", "load", "loads"]
