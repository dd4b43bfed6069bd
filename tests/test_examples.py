"""Every example in examples/: scene files validate and run (shrunk to N = 8, t = 0-0.04),
scan files validate (every point), and the baseline example is the scene-file default."""

from pathlib import Path

import pytest

from squirmers import driver, scan, scene_file
from squirmers.scene import Scene

EXAMPLES = Path(__file__).parents[1] / "examples"
SCENES = sorted(p for p in EXAMPLES.glob("*.toml") if not p.name.startswith("scan_"))
SCANS = sorted(EXAMPLES.glob("scan_*.toml"))


def test_there_are_examples():
    assert len(SCENES) >= 6 and len(SCANS) >= 3


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.name)
def test_example_scene_runs(path, tmp_path):
    spec = scene_file.load(path)
    # The same physics on 8 squirmers for two frames.
    small = scene_file.RunSpec(
        # (r_lub = 3 <= L/2 = 3.47 of 8 spheres for the default stokesian model)
        Scene(**{**spec.scene.__dict__, "n": 8, "dt": 0.001, "r_lub": 3.0}),
        scene_file.RunSettings(t_end=0.04, average_from=0.0, frame_interval=0.02,
                               record=spec.run.record))
    assert driver.run(small, tmp_path / "run.h5") == 3


@pytest.mark.parametrize("path", SCANS, ids=lambda p: p.name)
def test_example_scan_validates(path):
    s = scan.load(path)
    assert len(s.specs()) == len(s.points) * len(s.seeds) >= 3


def test_baseline_example_is_the_default():
    base = scene_file.load(EXAMPLES / "baseline.toml")
    default = scene_file.loads("[scene]\nseed = 1\n")
    assert base == default
    s = base.scene
    # The paper's baseline (§3.1): N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1e3.
    assert (s.n, s.c, s.Sq, s.beta, s.to_core().alpha1, s.alpha2) == (64, 0.1, 1.0, 5.0, 1e-2,
                                                                       1000.0)
    assert (base.run.t_end, base.run.average_from) == (100.0, 20.0)
