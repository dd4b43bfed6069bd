"""A run that stops mid-way (issue 16), for both drivers: two squirmers swimming head-on
with a step far too large for their near contact overlap at a known pair. The exit status,
the message naming the pair, the gap and the time, the run file readable to the last frame
written, and a resume with a smaller step (``--dt``) that completes."""

import re
import subprocess
import sys

import h5py
import numpy as np
import pytest
from conftest import executable, trajectory_datasets

import squirmers
from squirmers import driver, runfile, scene_file

# Two free pullers (beta = 5) in still fluid (Sq = inf: time unit a/B1), facing each other
# across a gap of 0.3, with the baseline repulsion: they swim together and settle at the
# balance of squirming and repulsion, eps* = 5.4e-6, where the gap mode relaxes at
# lambda ~ -300 (tests/test_integrators.py). AB4 is stable there for dt below about
# 0.3/300 = 1e-3: dt = 2e-3 steps into an overlap on the way in (at t = 0.26), dt = 5e-4
# settles (the integrator test's AB4 reference).
HEAD_ON = """\
[scene]
n = 2
c = 0.01
domain = "unbounded"
Sq = inf
beta = 5.0
J_sq = 1e-2
initial = "explicit"
positions = [[0.0, 0.0, 0.0], [2.3, 0.0, 0.0]]
orientations = [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]
dt = 2e-3
[run]
t_end = 1.0
average_from = 0.0
frame_interval = 0.02
"""
FRAME = 0.02
FRAMES = 51  # t = 0, 0.02, ..., 1
SMALL_DT = 5e-4
OVERLAP = re.compile(r"particles 0 and 1 overlap at t = (\S+): surface gap r/a - 2 = (\S+)$")

needs_exe = pytest.mark.skipif(executable() is None,
                               reason="squirmers-run not built (HDF5 C library not found)")


def _command(which, path, *extra):
    if which == "python":
        return [sys.executable, "-m", "squirmers", "run", "-q", "--resume", str(path), *extra]
    return [executable(), "--quiet", *extra, str(path)]


def _check_stopped_file(path, message):
    """The stop named in ``message`` lies after the last frame in the file, which is complete
    and readable; returns the number of frames."""
    m = OVERLAP.search(message.strip())
    assert m, message
    t_stop, gap = float(m.group(1)), float(m.group(2))
    with runfile.RunFile(path) as f:
        frames = f.frames
        restart = f.restart()
        t, min_gap = f.time, f.read("min_gap")
        lengths = {p: f.h5[p]["value"].shape[0] for p in f.elements()}
    assert 1 < frames < FRAMES  # stopped mid-way, after a few frames
    assert set(lengths.values()) == {frames}  # every element to the same last frame
    assert restart is not None and restart[1] == frames - 1  # its restart state is there
    np.testing.assert_allclose(t, FRAME * np.arange(frames), rtol=0, atol=1e-12)
    # The failed step is one of those after the last frame; the gap named is the overlap's
    # (<= 0) and the frames before kept their gaps positive.
    assert t[-1] < t_stop <= t[-1] + FRAME + 1e-12
    assert gap <= 0.0
    assert np.all(min_gap > 0)
    return frames


@pytest.mark.parametrize("which", ["python", pytest.param("executable", marks=needs_exe)])
def test_a_stopped_run_names_the_pair_keeps_its_frames_and_resumes_with_a_smaller_step(
        tmp_path, which):
    path = tmp_path / "stop.h5"
    driver.prepare(scene_file.loads(HEAD_ON), path)
    r = subprocess.run(_command(which, path), capture_output=True, text=True)
    assert r.returncode == 1, r.stderr  # 1: the simulation stopped (2 would be bad input)
    assert "simulation stopped: fixed-step AB4 stopped: step from t = " in r.stderr
    frames = _check_stopped_file(path, r.stderr)
    before = trajectory_datasets(path)
    # Negative control: resumed with the same step it stops again, at the same place.
    again = subprocess.run(_command(which, path), capture_output=True, text=True)
    assert again.returncode == 1 and again.stderr == r.stderr
    # With the smaller step it completes; the frames before the stop are untouched.
    done = subprocess.run(_command(which, path, "--dt", str(SMALL_DT)), capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    with runfile.RunFile(path) as f:
        assert f.frames == FRAMES and f.spec.scene.dt == SMALL_DT
        assert np.all(f.read("min_gap") > 0)
    after = trajectory_datasets(path)
    for key, value in before.items():
        assert after[key][:frames].tobytes() == value.tobytes(), key
    # The steps after the stop are the small ones: 40 per frame instead of 10.
    with h5py.File(path, "r") as f:
        steps = np.diff(f["particles/all/position/step"][()])
    np.testing.assert_array_equal(steps[: frames - 1], 10)
    np.testing.assert_array_equal(steps[frames - 1:], 40)


def test_the_python_api_raises_overlap_error_with_the_pair_gap_and_time(tmp_path):
    path = tmp_path / "stop.h5"
    driver.prepare(scene_file.loads(HEAD_ON), path)
    with pytest.raises(squirmers.OverlapError) as err:
        driver.execute(path)
    e = err.value
    assert isinstance(e, squirmers.SimulationError)
    assert (e.i, e.j) == (0, 1) and e.gap <= 0.0
    m = OVERLAP.search(str(e))
    # The message prints 10 significant digits.
    assert m and float(m.group(1)) == pytest.approx(e.time, rel=1e-9)
    assert float(m.group(2)) == pytest.approx(e.gap, rel=1e-9)
    _check_stopped_file(path, str(e))
    assert driver.execute(path, dt=SMALL_DT) == FRAMES
    # A step that cannot be taken is bad input, named: the file keeps its step.
    with pytest.raises(ValueError, match="frame_interval must be a whole number of steps"):
        driver.execute(path, dt=3e-3)
    with runfile.RunFile(path) as f:
        assert f.spec.scene.dt == SMALL_DT
