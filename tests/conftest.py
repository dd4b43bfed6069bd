"""Shared fixtures: tiny scenes (N = 8) so that run-file, command-line and scan tests stay
fast, and helpers to compare run files."""

import os
import shutil
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

# N = 8 baseline squirmers (c = 0.1: L = 6.9 a) with the pair database (the default model),
# steps dt = 1e-3, a frame every 0.02. The pair database's near-contact squirming is stiff:
# dt = 0.01 steps into an overlap within t = 0.1-1.9 for each of the seeds 0-29, dt = 1e-3
# runs t = 0-3 for each of the seeds 0-7 (docs/dynamics.md, "pair-database squirmers").
# The default stokesian model needs r_lub <= L/2 = 3.47 here: r_lub = 3 (docs/dynamics.md
# "r_lub": 0.4 % below the longest r_lub on the static viscosity); it runs seed 3 to t = 1.
TINY_SCENE = {"n": 8, "seed": 3, "dt": 0.001, "r_lub": 3.0}
TINY_RUN = {"frame_interval": 0.02, "restart_every": 1,
            "record": ["position", "orientation", "image", "stress"]}


def _toml(v):
    if isinstance(v, str):
        return '"' + v + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    return repr(v)


def scan_base_text() -> str:
    """The base scene of the tiny scans: TINY_SCENE with dt / 4 (Sq up to 4 scales the pair
    database's stiff near-contact squirming by 4; docs/dynamics.md, "the step pair-database
    squirmers need"), t = 0-0.1 averaged from 0.04."""
    scene = {**TINY_SCENE, "dt": TINY_SCENE["dt"] / 4}
    return ("[scene]\n" + "".join(f"{k} = {_toml(v)}\n" for k, v in scene.items())
            + "[run]\n" + "".join(f"{k} = {_toml(v)}\n" for k, v in TINY_RUN.items())
            + "t_end = 0.1\naverage_from = 0.04\n")


def tiny_text(t_end=0.2, average_from=0.1, **scene):
    """A tiny scene file's text; keyword arguments override scene keys."""
    s = {**TINY_SCENE, **scene}
    r = {**TINY_RUN, "t_end": t_end, "average_from": average_from}
    lines = ["[scene]", *(f"{k} = {_toml(v)}" for k, v in s.items()),
             "[run]", *(f"{k} = {_toml(v)}" for k, v in r.items())]
    return "\n".join(lines) + "\n"


@pytest.fixture
def tiny_scene(tmp_path):
    """Write a tiny scene file; returns a function (path-returning) taking overrides."""

    def make(name="tiny.toml", **kw):
        p = tmp_path / name
        p.write_text(tiny_text(**kw))
        return p

    return make


def trajectory_datasets(path):
    """Every time-dependent dataset of a run file: {path: array}."""
    out = {}
    with h5py.File(path, "r") as f:
        for group in ("particles", "observables"):
            def visit(name, obj, group=group):
                if isinstance(obj, h5py.Dataset):
                    out[f"{group}/{name}"] = obj[()]
            f[group].visititems(visit)
    return out


def assert_same_trajectory(a, b):
    da, db = trajectory_datasets(a), trajectory_datasets(b)
    assert sorted(da) == sorted(db)
    for k in da:
        assert da[k].shape == db[k].shape, k
        # Bit for bit: equal as arrays and the same bytes (NaN-safe, signed zeros).
        assert da[k].tobytes() == db[k].tobytes(), k


def executable():
    """The squirmers-run executable next to this Python (pip install) or in build/cpp."""
    here = Path(sys.executable).parent
    for cand in (shutil.which("squirmers-run", path=str(here)), shutil.which("squirmers-run"),
                 Path(__file__).parents[1] / "build" / "cpp" / "squirmers-run"):
        if cand and os.access(cand, os.X_OK):
            return str(cand)
    return None


__all__ = ["assert_same_trajectory", "executable", "np", "tiny_text"]
