"""Every shipped example scene and every scan point (its first seed) at its own settings: its
own N, dt, model and integrator (tests/test_examples.py shrinks them to N = 8, dt = 1e-3),
for t = 0-0.5. Each must complete with finite stress; a point that stops at its own dt is a
defect of the example (fix its dt, or give the scene a step that scales with B1).
Run: python -m pytest -m validation tests/validation/test_examples_own_settings.py"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from squirmers import driver, runfile, scan, scene_file

pytestmark = pytest.mark.validation

EXAMPLES = Path(__file__).parents[2] / "examples"
SCENES = sorted(p for p in EXAMPLES.glob("*.toml") if not p.name.startswith("scan_"))
POINTS = [(p, k) for p in sorted(EXAMPLES.glob("scan_*.toml")) for k in range(len(scan.load(p).points))]


def _short(spec):
    return dataclasses.replace(spec, run=scene_file.RunSettings(
        t_end=0.5, average_from=0.0, frame_interval=0.1, record=spec.run.record))


def _run(spec, path):
    assert driver.run(_short(spec), path) == 6
    with runfile.RunFile(path) as f:
        assert np.all(np.isfinite(f.read("stress_pieces")))
        assert f.read("min_gap").min() > 0


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.name)
def test_example_runs_at_its_own_settings(path, tmp_path):
    _run(scene_file.load(path), tmp_path / "run.h5")


@pytest.mark.parametrize("path, k", POINTS, ids=lambda v: v.name if isinstance(v, Path) else str(v))
def test_scan_point_runs_at_its_own_settings(path, k, tmp_path):
    s = scan.load(path)
    spec = next(sp for i, _, sp in s.specs() if i == k)  # the point's first seed
    _run(spec, tmp_path / "run.h5")
