"""Stored regression of the front door's scene (examples/quick.toml: the paper's baseline,
N = 64, Sq = 1, beta = 5, the shipped pair database, AB4 dt = 5e-4, t = 0-2, <H> over 1-2):
the seven stress pieces' sum <H> (3 x 3) against tests/data/quick_regression.json, for the
default stokesian hydrodynamics and for the paper's pairwise method, each with a model that
must miss it.

Regenerate (after a deliberate physics change, saying why in the commit):
    python tests/test_regression.py

Tolerances, derived: a run amplifies a perturbation of its start. A different compiler or
-march rounds each step differently by ~1e-15 a (positions ~10 a, 1e-16 relative), which
over 4000 steps is at most 4e-12 a, taken as a perturbation of the start.
- stokesian (benchmarks/regression_sensitivity.py, results/regression_sensitivity.txt):
  displacing every coordinate by +-1e-13 (+-1e-10) moves <H> by at most 9.8e-10 (2.7e-8), a
  factor <= 1e4; 4e-12 a gives 4e-8. Bound 3e-7 on every component (2.5e-8 of H_xy = 11.9).
  The rejected model: the pairwise method on the same start, whose <H> differs by up to
  10.4 (3.5 in H_xy; 3e7 times the bound). (The solitary model cannot be the control here: under stokesian
  its squirmers swim into contact, docs/dynamics.md "The default model".)
- pairwise: the same displacements moved <H> by at most 2.9e-10 (7.3e-9), a factor <= 3e3:
  1.2e-8. Bound 1e-7 (6e-9 of H_xy = 15.4). The rejected model: the solitary squirming model
  (no squirming interactions) on the same start, 19 away (2e8 times the bound)."""

import json
import sys
from pathlib import Path

import numpy as np

from squirmers import driver, runfile, scene_file

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests/data/quick_regression.json"
TOL = {"stokesian": 3e-7, "pairwise": 1e-7}


def mean_stress(tmp_dir: Path, hydrodynamics: str, squirming: str = "pairdb") -> np.ndarray:
    spec = scene_file.load(ROOT / "examples/quick.toml")
    spec.scene.squirming = squirming
    spec.scene.hydrodynamics = hydrodynamics
    path = tmp_dir / f"quick_{hydrodynamics}_{squirming}.h5"
    driver.run(spec, path, overwrite=True)
    with runfile.RunFile(path) as f:
        t, h = f.time, f.read("stress_pieces").sum(axis=1)
    return h[t >= spec.run.average_from].mean(axis=0)


def test_quick_scene_stress_is_the_stored_one(tmp_path):
    # The default scene as the front door runs it: stokesian.
    assert scene_file.load(ROOT / "examples/quick.toml").scene.hydrodynamics == "stokesian"
    stored = json.loads(DATA.read_text())
    h = mean_stress(tmp_path, "stokesian")
    ref, wrong = np.array(stored["H_stokesian"]), np.array(stored["H_pairwise"])
    assert np.abs(h - ref).max() < TOL["stokesian"], np.abs(h - ref).max()
    assert np.abs(wrong - ref).max() > 1e3 * TOL["stokesian"]  # pairwise fails this check


def test_quick_scene_stress_of_the_papers_method_is_the_stored_one(tmp_path):
    stored = json.loads(DATA.read_text())
    h = mean_stress(tmp_path, "pairwise")
    ref, wrong = np.array(stored["H_pairwise"]), np.array(stored["H_pairwise_solitary"])
    assert np.abs(h - ref).max() < TOL["pairwise"], np.abs(h - ref).max()
    assert np.abs(wrong - ref).max() > 1e3 * TOL["pairwise"]  # the solitary model fails it


if __name__ == "__main__":
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        out = {"scene": "examples/quick.toml", "quantity": "<H> (3x3) over t = 1-2, mu a^3 gamma-dot",
               "command": "python tests/test_regression.py",
               "git_commit": subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"],
                                            capture_output=True, text=True).stdout.strip(),
               "H_stokesian": mean_stress(Path(d), "stokesian").tolist(),
               "H_pairwise": mean_stress(Path(d), "pairwise").tolist(),
               "H_pairwise_solitary": mean_stress(Path(d), "pairwise", "solitary").tolist()}
    DATA.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {DATA}", file=sys.stderr)
