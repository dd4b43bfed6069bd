"""The scene: one validated description of what is simulated.

The fields, their kinds, defaults and docs come from the engine's one field table
(cpp/squirmers/dynamics/scene_fields.hpp); the C++ scene validates (``ValueError`` naming
the key and its allowed range). The TOML scene files and the run files hold the same fields.

The defaults are the paper's baseline scene (Ishikawa & Pedley 2007 §3: N = 64, c = 0.1,
Sq = 1, beta = 5, repulsion J_sh = 1e-2, alpha2 = 1000), the same as an empty scene file.

Units (model.md §1): sphere radius a = 1, viscosity mu = 1. With a flow (``Sq`` finite) the
time unit is 1/shear rate (1/strain rate in planar extension) and B1 = (3/2) Sq; in still
fluid (``Sq = inf``, the paper's convention) the time unit is a/B1 (B1 = 1). B2 = beta * B1.
Gravity torque T0 = (2/3) B1 G_bh, or ``G_bh_shear`` = G'_bh = G_bh * Sq given directly
(inert bottom-heavy spheres). Repulsion alpha1 = ``J_sh`` (shear units) or (2/3) B1 ``J_sq``;
neither given: the baseline 1e-2 on the flow's own scale; ``J_sh = 0``: no repulsion.
"""

from __future__ import annotations

import copy
import dataclasses
from typing import Any, Optional

import numpy as np

from . import _core

#: The field table: dicts with name, kind, choices, doc and default (C++ Scene{}).
FIELDS: tuple[dict[str, Any], ...] = tuple(_core.dynamics.scene_fields())
#: Field name -> kind (integer, number, optional, choice, vector3, rows).
KINDS: dict[str, str] = {f["name"]: f["kind"] for f in FIELDS}

_TYPES = {"integer": int, "number": float, "optional": Optional[float], "choice": str,
          "vector3": tuple, "rows": Optional[Any]}


def _field_doc(f: dict[str, Any]) -> str:
    default = f["default"]
    return f"    {f['name']} = {default!r}: {f['doc']}"


def _scene_doc() -> str:
    return ("What is simulated, in the paper's dimensionless groups (defaults: the paper's "
            "baseline; see squirmers.scene).\n\nFields:\n" + "\n".join(_field_doc(f) for f in FIELDS))


def _core_scene(scene: Any) -> _core.dynamics.Scene:
    """The C++ scene with the fields of ``scene``, not validated (ValueError naming a field
    whose value has the wrong kind)."""
    s = _core.dynamics.Scene()
    for f in FIELDS:
        setattr(s, f["name"], getattr(scene, f["name"]))
    return s


class _SceneMethods:
    def copy(self):
        """An independent copy (arrays included): what an engine keeps of the scene it was
        given, so that changing the caller's scene afterwards cannot make the two disagree."""
        return copy.deepcopy(self)

    def to_core(self) -> _core.dynamics.Scene:
        """The validated C++ scene (raises ValueError naming the bad key)."""
        s = _core_scene(self)
        s.validate()
        return s

    def validate(self) -> None:
        """Raise ValueError naming the key and its allowed range if the scene is invalid."""
        self.to_core()

    @property
    def uses_pair_database(self) -> bool:
        """Whether the engine needs the squirmer pair database: squirming = pairdb, Sq > 0."""
        return _core_scene(self).uses_pair_table

    @property
    def side(self) -> float:
        """Cube side L = (4 pi n / (3 c))^(1/3), in a (the engine's)."""
        return _core_scene(self).side

    def __eq__(self, other):
        """Equal when they describe the same simulation: the engine's records (every field,
        the baseline repulsion written out) agree, arrays element for element. A scene whose
        fields the engine cannot take compares field by field."""
        if not isinstance(other, _SceneMethods):
            return NotImplemented
        try:
            a, b = (_core.dynamics.scene_record(_core_scene(s)) for s in (self, other))
        except ValueError:
            return dataclasses.astuple(self) == dataclasses.astuple(other)
        return len(a) == len(b) and all(
            ka == kb and np.array_equal(va, vb) for (ka, va), (kb, vb) in zip(a, b))

    __hash__ = None  # mutable

    @classmethod
    def from_core(cls, core: _core.dynamics.Scene):
        """The scene with the fields of a C++ scene."""
        return cls(**{f["name"]: getattr(core, f["name"]) for f in FIELDS})

    @classmethod
    def from_dict(cls, data: dict[str, Any]):
        """A scene from a mapping of field names (unknown keys are a ValueError)."""
        known = {f["name"] for f in FIELDS}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"unknown scene keys: {', '.join(unknown)}")
        return cls(**data)


Scene = dataclasses.make_dataclass(
    "Scene",
    [(f["name"], _TYPES[f["kind"]], dataclasses.field(default=f["default"])) for f in FIELDS],
    bases=(_SceneMethods,), eq=False)
Scene.__module__ = __name__
Scene.__doc__ = _scene_doc()
