"""Stored regression of the front door's scene (examples/quick.toml: the paper's baseline,
N = 64, Sq = 1, beta = 5, the shipped pair database, AB4 dt = 5e-4, t = 0-2, <H> over 1-2)
with the paper's pairwise hydrodynamics (the default until 2026-12-22, now stokesian: the
tolerance below was derived from this run's measured sensitivity, which the stokesian run's
would have to be measured for afresh):
the seven stress pieces' sum <H> (3 x 3) against tests/data/quick_regression.json, with the
solitary-squirming run of the same start stored beside it as the model that must miss.

Regenerate (after a deliberate physics change, saying why in the commit):
    python tests/test_regression.py
Tolerance, derived: this run amplifies a perturbation of the start. Measured by displacing
every coordinate by 1e-13 (1e-10): <H> moves by at most 2.9e-10 (7.3e-9), i.e. by a factor
<= 3e3. A different compiler or -march rounds each step differently by ~1e-15 a (positions
~10 a, 1e-16 relative), which over 4000 steps is at most 4e-12 a at the start's
amplification: 1.2e-8. Bound 1e-7 on every component (6e-9 of H_xy = 15.4). The solitary
model's <H> differs by 19 (the squirming interactions), 2e8 times the bound."""

import json
import sys
from pathlib import Path

import numpy as np

from squirmers import driver, runfile, scene_file

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests/data/quick_regression.json"
TOL = 1e-7


def mean_stress(tmp_dir: Path, squirming: str = "pairdb") -> np.ndarray:
    spec = scene_file.load(ROOT / "examples/quick.toml")
    spec.scene.squirming = squirming
    spec.scene.hydrodynamics = "pairwise"
    path = tmp_dir / f"quick_{squirming}.h5"
    driver.run(spec, path, overwrite=True)
    with runfile.RunFile(path) as f:
        t, h = f.time, f.read("stress_pieces").sum(axis=1)
    return h[t >= spec.run.average_from].mean(axis=0)


def test_quick_scene_stress_is_the_stored_one(tmp_path):
    stored = json.loads(DATA.read_text())
    h = mean_stress(tmp_path)
    ref, wrong = np.array(stored["H_pairdb"]), np.array(stored["H_solitary"])
    assert np.abs(h - ref).max() < TOL, np.abs(h - ref).max()
    assert np.abs(wrong - ref).max() > 1e3 * TOL  # the solitary model fails this check


if __name__ == "__main__":
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        out = {"scene": "examples/quick.toml", "quantity": "<H> (3x3) over t = 1-2, mu a^3 gamma-dot",
               "command": "python tests/test_regression.py",
               "git_commit": subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"],
                                            capture_output=True, text=True).stdout.strip(),
               "H_pairdb": mean_stress(Path(d)).tolist(),
               "H_solitary": mean_stress(Path(d), "solitary").tolist()}
    DATA.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {DATA}", file=sys.stderr)
