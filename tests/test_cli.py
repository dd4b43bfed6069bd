"""The command line: run (progress, resume, prepare), analyze, scan, db, and the error
message of every class of bad input."""

from pathlib import Path

import pytest
from conftest import assert_same_trajectory, tiny_text

from squirmers import cli, runfile


def run_cli(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def test_run_writes_a_run_file_with_plain_progress(tiny_scene, tmp_path, capsys):
    out_path = tmp_path / "run.h5"
    rc, out, err = run_cli(capsys, "run", tiny_scene(), "-o", out_path)
    assert rc == 0, err
    assert "11 frames" in out
    # Not a terminal: plain lines (no carriage returns), the last one at 100 %.
    assert "\r" not in err and "100.0%" in err and "time units/s" in err and "s left" in err
    with runfile.RunFile(out_path) as f:
        assert f.frames == 11


def test_prepare_then_resume_equals_run(tiny_scene, tmp_path, capsys):
    a, b = tmp_path / "a.h5", tmp_path / "b.h5"
    assert run_cli(capsys, "run", "-q", tiny_scene(), "-o", a)[0] == 0
    rc, out, _ = run_cli(capsys, "run", tiny_scene(), "-o", b, "--prepare")
    assert rc == 0 and "squirmers-run" in out
    with runfile.RunFile(b) as f:
        assert f.frames == 0
    assert run_cli(capsys, "run", "-q", "--resume", b)[0] == 0
    assert_same_trajectory(a, b)
    # Resuming a finished run changes nothing.
    assert run_cli(capsys, "run", "-q", "--resume", b)[0] == 0
    assert_same_trajectory(a, b)


def test_analyze_prints_the_summary_and_writes_figures(tiny_scene, tmp_path, capsys):
    path = tmp_path / "run.h5"
    run_cli(capsys, "run", "-q", tiny_scene(), "-o", path)
    rc, out, _ = run_cli(capsys, "analyze", path, "--figures", tmp_path / "fig")
    assert rc == 0
    assert "N = 8" in out and "frames written: 11 of 11" in out
    assert "polar_order_mean" in out and "window_frames" in out
    assert "H_xy[total]" in out and "eta_xy" in out and "phi1" in out
    assert "squirming_model = pairdb sha256:" in out and "pair database (carried): sha256" in out
    figures = sorted(p.name for p in (tmp_path / "fig").glob("*.png"))
    assert figures == ["run_H_xy.png", "run_N1.png", "run_lees_edwards_offset.png",
                       "run_min_gap.png", "run_polar_order.png"]


def test_db_describes_the_shipped_database(capsys):
    from squirmers import pairdb

    rc, out, err = run_cli(capsys, "db")
    assert rc == 0
    assert out.strip() == pairdb.load().describe().strip()
    rc, _, err = run_cli(capsys, "db", "describe", "/nonexistent/db.h5")
    assert rc == 2 and "/nonexistent/db.h5" in err


@pytest.mark.parametrize("scene, message", [
    ("[scene]\nfoo = 1\n", "unknown scene keys: scene.foo (allowed: G_bh"),
    ("[scnee]\nn = 8\n", "unknown scene file tables: scnee (allowed: scene, run"),
    ("[scene]\nsquirming = \"pair\"\n", "scene.squirming must be one of pairdb, solitary; got 'pair'"),
    ("[scene]\nsquirming = 1\n", "scene.squirming must be a string, got 1 (int)"),
    ("database = 3\n", "database must be a path (string) to a pair database file, got 3"),
    ("[run]\nt_ned = 1.0\n", "unknown run keys: run.t_ned"),
    ("[scene]\nc = 0.9\n", "scene.c must lie in [1e-12, 0.6], got 0.9"),
    ("[scene]\nalpha2 = -1.0\n", "scene.alpha2 must be > 0"),
    ("[scene]\nSq = -1.0\n", "scene.Sq must be >= 0"),
    ("[run]\naverage_from = 200.0\n", "run.average_from must lie in [0, 100]"),
    ("[run]\nframe_interval = 0.00125\n", "run.frame_interval must be a whole number of steps"),
    ("[scene]\nn = \"eight\"\n", "scene.n must be an integer, got 'eight' (str)"),
    ("[scene]\nc = \"0.1\"\n", "scene.c must be a number, got '0.1' (str)"),
    ("[scene]\ngravity = [0, 1]\n", "scene.gravity must be a list of 3 numbers"),
    ("[scene]\nintegrator = \"euler\"\n", "scene.integrator must be one of ab4, dopri5"),
    ("[run]\nrecord = [\"velocity\"]\n", "run.record entries must be among position"),
    ("[scene]\nn = 8\nn = 9\n", "not valid TOML"),
])
def test_bad_scene_files_name_the_key_and_range(tmp_path, capsys, scene, message):
    p = tmp_path / "bad.toml"
    p.write_text(scene)
    rc, _, err = run_cli(capsys, "run", p, "-o", tmp_path / "run.h5")
    assert rc == 2
    assert message in err
    assert str(p) in err
    assert not (tmp_path / "run.h5").exists()


def test_database_option_copies_that_database_into_the_run_file(tiny_scene, tmp_path, capsys):
    import shutil

    from squirmers import pairdb

    copy = tmp_path / "my_pairdb.h5"
    shutil.copy(pairdb.SHIPPED, copy)
    out = tmp_path / "run.h5"
    assert run_cli(capsys, "run", "-q", tiny_scene(), "-o", out, "--database", copy)[0] == 0
    with runfile.RunFile(out) as f:
        assert f.pair_database["source"] == str(copy)
    rc, _, err = run_cli(capsys, "run", tiny_scene(), "-o", tmp_path / "b.h5", "--database",
                         tmp_path / "missing.h5")
    assert rc == 2 and f"pair database {tmp_path / 'missing.h5'} not found" in err
    broken = tmp_path / "broken.h5"
    broken.write_bytes(b"\x89HDF\r\n\x1a\n" + bytes(200))
    rc, _, err = run_cli(capsys, "run", tiny_scene(), "-o", tmp_path / "c.h5", "--database", broken)
    assert rc == 2 and f"pair database {broken} is unreadable" in err
    # The scene file's database key, relative to the scene file.
    (tmp_path / "sub").mkdir()
    scene = tmp_path / "sub" / "with_db.toml"
    scene.write_text('database = "../nope.h5"\n' + tiny_text())
    rc, _, err = run_cli(capsys, "run", scene, "-o", tmp_path / "d.h5")
    assert rc == 2 and f"pair database {tmp_path / 'nope.h5'} not found" in err
    rc, _, err = run_cli(capsys, "run", "--resume", out, "--database", copy)
    assert rc == 2 and "the run file carries its database" in err


def test_bad_paths_and_run_files(tiny_scene, tmp_path, capsys):
    rc, _, err = run_cli(capsys, "run", tmp_path / "none.toml", "-o", tmp_path / "r.h5")
    assert rc == 2 and "scene file" in err and "none.toml does not exist" in err
    rc, _, err = run_cli(capsys, "run", "--resume", tmp_path / "none.h5")
    assert rc == 2 and "run file" in err and "none.h5 does not exist" in err
    rc, _, err = run_cli(capsys, "run", tiny_scene(), "-o", tmp_path / "no" / "dir" / "r.h5")
    assert rc == 2 and "cannot create run file" in err
    foreign = tmp_path / "foreign.h5"
    foreign.write_text("not hdf5")
    rc, _, err = run_cli(capsys, "run", "--resume", foreign)
    assert rc == 2 and "is not an HDF5 file" in err
    rc, _, err = run_cli(capsys, "analyze", foreign)
    assert rc == 2 and "is not an HDF5 file" in err
    rc, _, err = run_cli(capsys, "run", tiny_scene())
    assert rc == 2 and "needs a scene file and -o" in err


def test_unwritable_output_is_an_error(tiny_scene, tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        probe = ro / "probe"
        try:
            probe.write_text("")  # root ignores permissions: use a folder nobody can write
            target = Path("/proc/squirmers-test-run.h5")
        except PermissionError:
            target = ro / "run.h5"
        rc, _, err = run_cli(capsys, "run", tiny_scene(), "-o", target)
        assert rc == 2 and "cannot create run file" in err
    finally:
        ro.chmod(0o700)


def test_overlapping_explicit_start_is_a_value_error(tmp_path, capsys):
    p = tmp_path / "overlap.toml"
    p.write_text(tiny_text(n=2, initial="explicit", cutoff=float("inf"),
                           positions=[[1.0, 1.0, 1.0], [2.5, 1.0, 1.0]],
                           orientations=[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]))
    rc, _, err = run_cli(capsys, "run", p, "-o", tmp_path / "r.h5")
    assert rc == 2 and "overlap" in err


def test_threads_do_not_change_the_run(tmp_path):
    """docs/runfile.md "Threads": the same run with OMP_NUM_THREADS = 1 and 2 is the same file
    bit for bit (Eigen's threaded kernels split work, never a reduction, in the solves it
    threads). N = 64 (a 384 x 384 LU, large enough for Eigen to thread its products), pair
    database, 20 steps. Control: a different seed differs."""
    import os
    import subprocess
    import sys

    text = tiny_text(t_end=0.02, average_from=0.0, n=64).replace("frame_interval = 0.02",
                                                                  "frame_interval = 0.01")
    scene = tmp_path / "s.toml"
    scene.write_text(text)
    paths = {}
    for threads in ("1", "2"):
        paths[threads] = tmp_path / f"t{threads}.h5"
        env = {**os.environ, "OMP_NUM_THREADS": threads}
        r = subprocess.run([sys.executable, "-m", "squirmers", "run", "-q", str(scene), "-o",
                            str(paths[threads])], env=env, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    assert_same_trajectory(paths["1"], paths["2"])
    other = tmp_path / "other.h5"
    scene.write_text(text.replace("seed = 3", "seed = 4"))
    assert cli.main(["run", "-q", str(scene), "-o", str(other)]) == 0
    with pytest.raises(AssertionError):
        assert_same_trajectory(paths["1"], other)
