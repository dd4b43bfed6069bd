"""Run files: layout (H5MD), exact restarts after SIGKILL (Python driver and squirmers-run),
the executable and the Python driver agreeing bit for bit, MDAnalysis reading the
trajectory, the stored scene reproducing the run, and bad run files."""

import os
import signal
import subprocess
import sys

import h5py
import numpy as np
import pytest
from conftest import TINY_RUN, assert_same_trajectory, executable, tiny_text
from pairdb_oracle import content_hash

from squirmers import driver, runfile, scene_file


def tiny(**kw):
    return scene_file.loads(tiny_text(**kw))


def test_layout_is_h5md_with_lees_edwards_edges_and_images(tmp_path):
    path = tmp_path / "run.h5"
    frames = driver.run(tiny(), path)
    assert frames == 11  # frames 0..10 of t = 0-0.2 every 0.02
    with h5py.File(path, "r") as f:
        assert list(f["h5md"].attrs["version"]) == [1, 1]
        assert f["h5md/creator"].attrs["name"] == "squirmers"
        assert "name" in f["h5md/author"].attrs
        box = f["particles/all/box"]
        assert box.attrs["dimension"] == 3
        assert list(box.attrs["boundary"]) == ["periodic"] * 3
        edges = box["edges/value"][()]
        t = box["edges/time"][()]
        L = tiny().scene.to_core().side  # the engine's L (std::cbrt)
        assert edges.shape == (11, 3, 3)
        # Lees-Edwards offset delta = (shear rate L t) mod L in the (b, x) entry (model.md §4).
        np.testing.assert_allclose(edges[:, 1, 0], np.mod(L * t, L), rtol=0, atol=1e-12)
        np.testing.assert_array_equal(edges[:, 0], np.tile([L, 0, 0], (11, 1)))
        for name in ("position", "orientation", "image"):
            g = f[f"particles/all/{name}"]
            assert g["value"].shape == (11, 8, 3)
            assert g["value"].chunks is not None and g["value"].maxshape[0] is None
            np.testing.assert_array_equal(g["time"][()], t)
            np.testing.assert_array_equal(g["step"][()], 20 * np.arange(11))
        x = f["particles/all/position/value"][()]
        assert x.min() >= 0 and x.max() < L
        e = f["particles/all/orientation/value"][()]
        # Unit orientations to round-off (renormalised every step).
        np.testing.assert_allclose(np.linalg.norm(e, axis=2), 1.0, atol=1e-15)
        for name in ("min_gap", "lees_edwards_offset", "polar_order"):
            assert f[f"observables/{name}/value"].shape[0] == 11
        np.testing.assert_array_equal(f["observables/lees_edwards_offset/value"][()], edges[:, 1, 0])
        np.testing.assert_allclose(f["observables/polar_order/value"][()], e.mean(axis=1),
                                   rtol=0, atol=1e-15)
        assert f["restart"].attrs["current"] in (0, 1)


def test_recorded_stress_is_the_stress_of_the_recorded_configuration(tmp_path):
    from squirmers import stress, summary

    path = tmp_path / "run.h5"
    driver.run(tiny(G_bh=10.0), path)
    with runfile.RunFile(path) as f:
        record = summary.rheology_record(f)
        spec = f.spec
    ev = stress.StressEvaluator(spec.scene)
    for k in (0, 5, 10):
        ps = ev(record.positions[k], record.orientations[k], record.t[k])
        pieces = np.stack([getattr(ps, p).mean(axis=0) for p in stress.PIECES])
        # The unwrapped positions come back from wrapped + image.edges (round-off ~1e-15 a);
        # the stress pieces are smooth in them: agreement to 1e-10 relative is ample.
        np.testing.assert_allclose(record.pieces[k], pieces, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(record.U[k], ps.U.mean(axis=0), rtol=1e-10, atol=1e-12)


def test_images_unwrap_to_a_continuous_trajectory(tmp_path):
    # Over one frame (0.02) nothing moves more than |u| dt ~ L * 0.02 < 0.2 a, so the
    # unwrapped positions x + image . edges must change by less than that between frames.
    path = tmp_path / "run.h5"
    driver.run(tiny(t_end=1.0), path)
    assert np.abs(np.diff(_unwrapped(path), axis=0)).max() < 0.2


def _unwrapped(path):
    """The unwrapped positions x + image . edges of every frame, (frames, n, 3)."""
    with h5py.File(path, "r") as f:
        x = f["particles/all/position/value"][()]
        img = f["particles/all/image/value"][()]
        edges = f["particles/all/box/edges/value"][()]
    return x + np.einsum("mnk,mkj->mnj", img.astype(float), edges)


def test_interrupted_and_resumed_python_run_is_bit_for_bit(tmp_path):
    ref, cut = tmp_path / "ref.h5", tmp_path / "cut.h5"
    driver.run(tiny(), ref)
    driver.prepare(tiny(), cut)
    assert driver.execute(cut, stop_after=4) == 4
    assert driver.execute(cut) == 11
    assert_same_trajectory(ref, cut)


# The iterative solvers' restarts (docs/runfile.md): their warm starts (the last solutions)
# are not saved, so the resumed run's first solve starts cold, its iterates differ, and the
# runs agree only to solver_tol. The bound, from a velocity error of order solver_tol: each
# CG / GMRES solve stops at relative residual tol, taken as a relative velocity error
# |du| <= tol U (U the largest speed). AB4 moves x by dt (55 f_n - 59 f_n-1 + 37 f_n-2 -
# 9 f_n-3) / 24, so errors of either sign in each evaluation move a step by at most
# dt W tol U, W = 160/24, and the T_rem / dt steps after the restart by W tol U T_rem, for
# each run against the exact trajectory from the restart state: the two runs differ by at
# most B = 2 W tol U T_rem. The premise (and that the dynamics do not amplify a difference
# much over t <= 0.1) is checked in the test: the run against the same solver 1e3 times
# tighter stays within W tol U t_end.
AB4_WEIGHT = 160 / 24
ITERATIVE = {"iterative": dict(hydrodynamics="pairwise", solver="iterative", cutoff=3.0),
             "matrix-free": dict(hydrodynamics="stokesian", solver="matrix-free", r_lub=3.0)}


@pytest.mark.parametrize("solver", sorted(ITERATIVE))
def test_restarts_of_the_iterative_solvers_agree_to_solver_tol(tmp_path, solver):
    tol, stop, frame, t_end = 1e-10, 2, TINY_RUN["frame_interval"], 0.1

    def scene(**kw):
        return tiny(**ITERATIVE[solver], t_end=t_end, average_from=0.0, **kw)

    ref, cut = tmp_path / "ref.h5", tmp_path / "cut.h5"
    driver.run(scene(solver_tol=tol), ref)
    driver.prepare(scene(solver_tol=tol), cut)
    assert driver.execute(cut, stop_after=stop) == stop  # restart state: frame stop - 1
    assert driver.execute(cut) == 6
    x_ref, x_cut = _unwrapped(ref), _unwrapped(cut)
    np.testing.assert_array_equal(x_cut[:stop], x_ref[:stop])  # up to the restart, the same
    U = np.abs(np.diff(x_ref, axis=0)).max() / frame  # the largest speed (mean over a frame)
    t_rem = t_end - (stop - 1) * frame
    bound = 2 * AB4_WEIGHT * tol * U * t_rem
    # The premise: the uninterrupted run against the same solver 1e3 times tighter (velocity
    # errors 1e3 times smaller), both from t = 0, within W tol U t_end.
    exact = tmp_path / "tight.h5"
    driver.run(scene(solver_tol=1e-3 * tol), exact)
    premise = np.abs(x_ref - _unwrapped(exact)).max()
    diff = np.abs(x_cut - x_ref).max()
    # Control: a run that agrees only to 1e3 solver_tol (solved to it) misses the bound.
    loose = tmp_path / "loose.h5"
    driver.run(scene(solver_tol=1e3 * tol), loose)
    control = np.abs(_unwrapped(loose) - x_ref).max()
    print(f"{solver}: resumed - uninterrupted {diff:.2e}, bound {bound:.2e} (U = {U:.2f}); "
          f"against tol / 1e3 {premise:.2e} (premise {AB4_WEIGHT * tol * U * t_end:.2e}); "
          f"solver_tol x 1e3 {control:.2e}")
    assert premise <= AB4_WEIGHT * tol * U * t_end
    assert diff <= bound
    assert control > bound


# The frame at which the SIGKILL tests kill the writer: the driver kills itself once frame
# KILL_AT is appended and before its restart state is written (SQUIRMERS_TEST_KILL_AT_FRAME),
# so the file holds frames 0..KILL_AT and the restart state of frame KILL_AT - 1: the resume
# must cut the frame without a restart state and recompute it.
KILL_AT = 5


def _killed_at_frame(cmd, path):
    """Run cmd, which kills itself after appending frame KILL_AT; check what it left."""
    env = {**os.environ, "SQUIRMERS_TEST_KILL_AT_FRAME": str(KILL_AT)}
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert r.returncode == -signal.SIGKILL, r.stderr
    with runfile.RunFile(path) as f:  # readable after the kill
        assert f.frames == KILL_AT + 1
        assert f.restart()[1] == KILL_AT - 1
        assert f.pair_table() is not None  # a pair-database scene


def test_sigkilled_python_run_resumes_bit_for_bit(tmp_path):
    ref, cut = tmp_path / "ref.h5", tmp_path / "cut.h5"
    driver.run(tiny(), ref)
    driver.prepare(tiny(), cut)
    _killed_at_frame([sys.executable, "-m", "squirmers", "run", "-q", "--resume", str(cut)], cut)
    assert driver.execute(cut) == 11
    assert_same_trajectory(ref, cut)


needs_exe = pytest.mark.skipif(executable() is None,
                               reason="squirmers-run not built (HDF5 C library not found)")


@needs_exe
def test_executable_and_python_driver_agree_bit_for_bit(tmp_path):
    py, cpp = tmp_path / "py.h5", tmp_path / "cpp.h5"
    driver.run(tiny(), py)
    driver.prepare(tiny(), cpp)
    r = subprocess.run([executable(), "--quiet", str(cpp)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert_same_trajectory(py, cpp)
    with runfile.RunFile(cpp) as f:  # the paper's model, from the run file's own table
        assert f.database["squirming_model"].startswith("pairdb sha256:")
    # The executable also resumes a run the Python driver left half done, and vice versa.
    half = tmp_path / "half.h5"
    driver.prepare(tiny(), half)
    driver.execute(half, stop_after=5)
    assert subprocess.run([executable(), "--quiet", str(half)]).returncode == 0
    assert_same_trajectory(py, half)


def _python_then_executable(spec, tmp_path):
    """The run by the Python driver, and again cut after 4 frames and finished by
    squirmers-run: the same trajectory bit for bit. Returns the Python run's path."""
    py, cpp = tmp_path / "py.h5", tmp_path / "cpp.h5"
    driver.run(spec, py)
    driver.prepare(spec, cpp)
    driver.execute(cpp, stop_after=4)
    r = subprocess.run([executable(), "--quiet", str(cpp)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert_same_trajectory(py, cpp)
    return py


@needs_exe
def test_executable_agrees_for_an_unbounded_adaptive_run(tmp_path):
    # The other branches of both writers: no box edges (boundary "none"), Dormand-Prince
    # memory (next step, k1) in the restart slots, a resume in the middle.
    py = _python_then_executable(tiny(domain="unbounded", integrator="dopri5", tol=1e-6, n=4),
                                 tmp_path)
    with h5py.File(py, "r") as f:
        assert list(f["particles/all/box"].attrs["boundary"]) == ["none"] * 3
        assert "edges" not in f["particles/all/box"]
        slot = f[f"restart/slot{int(f['restart'].attrs['current'])}"]
        assert slot.attrs["n_vectors"] == 1  # k1 (first same as last)


@needs_exe
def test_executable_agrees_for_a_rosenbrock_w_run(tmp_path):
    # Rosenbrock-W memory (next step, flags, f0) in the restart slots, a resume in the
    # middle by the other driver: bit for bit. Squirmers with repulsion, so the gap
    # Jacobian has terms.
    _python_then_executable(tiny(integrator="rosw", tol=1e-4, J_sh=1e-2), tmp_path)


@needs_exe
def test_run_files_from_before_the_rename_resume(tmp_path):
    # Restart slots written before factorisation_state was renamed carry lu_streak (the
    # same count): both drivers resume them bit for bit. Negative control: without either
    # attribute the resume is refused.
    ref = tmp_path / "ref.h5"
    driver.run(tiny(), ref)
    for resume in ("python", "executable"):
        old = tmp_path / f"old_{resume}.h5"
        driver.prepare(tiny(), old)
        driver.execute(old, stop_after=4)
        with h5py.File(old, "r+") as f:
            for slot in ("slot0", "slot1"):
                a = f[f"restart/{slot}"].attrs
                a["lu_streak"] = a["factorisation_state"]
                del a["factorisation_state"]
        if resume == "python":
            driver.execute(old)
        else:
            r = subprocess.run([executable(), "--quiet", str(old)], capture_output=True, text=True)
            assert r.returncode == 0, r.stderr
        assert_same_trajectory(ref, old)
    bad = tmp_path / "bad.h5"
    driver.prepare(tiny(), bad)
    driver.execute(bad, stop_after=4)
    with h5py.File(bad, "r+") as f:
        for slot in ("slot0", "slot1"):
            del f[f"restart/{slot}"].attrs["factorisation_state"]
    with pytest.raises(ValueError, match="no factorisation_state"):
        driver.execute(bad)


@needs_exe
def test_sigkilled_executable_resumes_bit_for_bit(tmp_path):
    ref, cut = tmp_path / "ref.h5", tmp_path / "cut.h5"
    driver.run(tiny(), ref)
    driver.prepare(tiny(), cut)
    _killed_at_frame([executable(), "--quiet", str(cut)], cut)
    r = subprocess.run([executable(), "--quiet", str(cut)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert_same_trajectory(ref, cut)


def test_mdanalysis_reads_the_trajectory(tmp_path):
    mda = pytest.importorskip("MDAnalysis")
    path = tmp_path / "run.h5"
    driver.run(tiny(), path)
    u = mda.Universe.empty(8, trajectory=True)
    u.load_new(str(path), format="H5MD", convert_units=False)
    assert u.trajectory.n_frames == 11
    with h5py.File(path, "r") as f:
        x = f["particles/all/position/value"][()]
        edges = f["particles/all/box/edges/value"][()]
    L = tiny().scene.side
    for ts in u.trajectory:
        # MDAnalysis keeps float32 positions: agreement to float32 round-off of |x| < L.
        np.testing.assert_allclose(ts.positions, x[ts.frame], rtol=0, atol=L * 2e-7)
        np.testing.assert_allclose(ts.dimensions[:3], np.linalg.norm(edges[ts.frame], axis=1),
                                   rtol=2e-7)


def test_stored_scene_reproduces_the_run(tmp_path):
    first, again, from_text = tmp_path / "a.h5", tmp_path / "b.h5", tmp_path / "c.h5"
    driver.run(tiny(Sq=2.0, beta=-1.0), first)
    with runfile.RunFile(first) as f:
        spec, text = f.spec, f.scene_text
    assert spec == scene_file.loads(text)
    assert spec.scene.Sq == 2.0 and spec.scene.beta == -1.0
    driver.run(spec, again)
    driver.run(scene_file.loads(text), from_text)
    assert_same_trajectory(first, again)
    assert_same_trajectory(first, from_text)


def test_scene_file_round_trip_keeps_every_field():
    spec = tiny(G_bh=10.0, gravity=[0.0, -1.0, 0.0], integrator="dopri5", tol=1e-7)
    assert scene_file.loads(scene_file.dumps(spec)) == spec
    still = scene_file.loads("[scene]\nSq = inf\n")
    # Neither J given: the baseline on the squirming scale, written out as J_sq (alpha1 =
    # (2/3) B1 J_sq, B1 = 1); the shear-scale key would be refused in still fluid.
    assert still.scene.to_core().alpha1 == pytest.approx(2 / 3 * 1e-2, rel=1e-15)
    assert "J_sq = 0.01" in scene_file.dumps(still) and "J_sh" not in scene_file.dumps(still)
    off = scene_file.loads("[scene]\nJ_sh = 0.0\n")
    assert scene_file.loads(scene_file.dumps(off)) == off


def test_bad_run_files_are_named(tmp_path):
    missing = tmp_path / "missing.h5"
    with pytest.raises(FileNotFoundError, match="does not exist"):
        runfile.RunFile(missing)
    corrupt = tmp_path / "corrupt.h5"
    corrupt.write_bytes(os.urandom(300))
    with pytest.raises(ValueError, match="is not an HDF5 file"):
        runfile.RunFile(corrupt)
    # An HDF5 signature followed by garbage (a damaged file).
    damaged = tmp_path / "damaged.h5"
    damaged.write_bytes(b"\x89HDF\r\n\x1a\n" + os.urandom(200))
    with pytest.raises(ValueError, match="cannot be opened as a run file .*corrupt HDF5"):
        runfile.RunFile(damaged)
    foreign = tmp_path / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f["x"] = 1
    with pytest.raises(ValueError, match="not a squirmers run file"):
        runfile.RunFile(foreign)
    future = tmp_path / "future.h5"
    driver.prepare(tiny(), future)
    with h5py.File(future, "r+") as f:
        f.attrs["squirmers_run_file"] = np.int64(99)
    with pytest.raises(ValueError, match="run file format 99"):
        runfile.RunFile(future)
    other_db = tmp_path / "other_db.h5"
    driver.prepare(tiny(), other_db)
    with h5py.File(other_db, "r+") as f:
        f["parameters/database"].attrs["resistance"] = "table near_pieces=1"
    with pytest.raises(ValueError, match="database resistance is 'table near_pieces=1'"):
        driver.execute(other_db)
    with pytest.raises(FileExistsError, match="exists: resume it"):
        driver.prepare(tiny(), other_db)
    with pytest.raises(ValueError, match="cannot create run file"):
        driver.prepare(tiny(), tmp_path / "no" / "such" / "dir" / "run.h5")


@needs_exe
def test_executable_names_bad_run_files(tmp_path):
    corrupt = tmp_path / "corrupt.h5"
    corrupt.write_bytes(os.urandom(300))
    foreign = tmp_path / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f["x"] = 1
    other_db = tmp_path / "other_db.h5"
    driver.prepare(tiny(), other_db)
    with h5py.File(other_db, "r+") as f:
        f["parameters/database"].attrs["squirming_model"] = "pair database v0"
    for path, message in ((tmp_path / "missing.h5", "not a readable HDF5 file"),
                          (corrupt, "not a readable HDF5 file"),
                          (foreign, "not a squirmers run file"),
                          (other_db, "database squirming_model is 'pair database v0'")):
        r = subprocess.run([executable(), str(path)], capture_output=True, text=True)
        assert r.returncode == 2, (path, r.stderr)
        assert message in r.stderr, r.stderr
    r = subprocess.run([executable()], capture_output=True, text=True)
    assert r.returncode == 2 and "usage" in r.stderr


def test_run_file_carries_the_pair_database_and_its_hash(tmp_path):
    import hashlib

    from squirmers import pairdb

    path = tmp_path / "run.h5"
    driver.prepare(tiny(), path)
    db = pairdb.load()
    with h5py.File(path, "r") as f:
        g = f["parameters/pairdb"]
        for key, value in db.arrays().items():
            np.testing.assert_array_equal(g[key][()], value)
        arrays = {k: g[k][()] for k in pairdb.TABLE_ARRAYS}
        assert g.attrs["sha256"] == content_hash(arrays) == db.content_hash
        assert g.attrs["source"] == str(pairdb.SHIPPED)
        assert g.attrs["source_sha256"] == hashlib.sha256(pairdb.SHIPPED.read_bytes()).hexdigest()
        for key in ("git_commit", "level", "date", "solver", "interpolation"):
            assert g.attrs[key] == db.attrs[key]
        assert (f["parameters/database"].attrs["squirming_model"]
                == f"pairdb sha256:{db.content_hash}")
        assert f["parameters/scene"].attrs["squirming"] == "pairdb"
    solitary = tmp_path / "solitary.h5"
    driver.prepare(tiny(squirming="solitary"), solitary)
    with h5py.File(solitary, "r") as f:
        assert "parameters/pairdb" not in f
        assert f["parameters/database"].attrs["squirming_model"] == "solitary"


def test_resume_reads_the_database_from_the_run_file_only(tmp_path, monkeypatch):
    import shutil

    from squirmers import pairdb

    ref, cut = tmp_path / "ref.h5", tmp_path / "cut.h5"
    driver.run(tiny(), ref)
    copy = tmp_path / "copy.h5"
    shutil.copy(pairdb.SHIPPED, copy)
    spec = tiny()
    spec.database = str(copy)
    driver.prepare(spec, cut)
    driver.execute(cut, stop_after=3)
    copy.unlink()  # neither the database file the run was prepared from ...
    monkeypatch.setattr(pairdb, "SHIPPED", tmp_path / "no_shipped.h5")  # ... nor the shipped one
    assert driver.execute(cut) == 11
    assert_same_trajectory(ref, cut)
    # The solitary model gives another trajectory (the database matters); compared at
    # t = 0.08, before its squirmers 3 and 5 swim into contact (t = 0.0885: with the
    # solitary model the squirming motion meets no lubrication resistance).
    sol = tmp_path / "sol.h5"
    driver.run(tiny(squirming="solitary", t_end=0.08, average_from=0.0), sol)
    with h5py.File(ref, "r") as a, h5py.File(sol, "r") as b:
        assert not np.array_equal(a["particles/all/position/value"][4],
                                  b["particles/all/position/value"][4])


def _tampered(tmp_path, name, how):
    path = tmp_path / name
    driver.prepare(tiny(), path)
    with h5py.File(path, "r+") as f:
        how(f)
    return path


def _bump_value(f):
    v = f["parameters/pairdb/values"]
    v[3, 5] = np.nextafter(v[3, 5], np.inf)  # one ulp of one node value


TAMPERED = (
    ("tampered.h5", _bump_value,
     "the pair database in /parameters/pairdb is corrupt or was modified (content hash "),
    ("no_array.h5", lambda f: f.__delitem__("parameters/pairdb/second"),
     "the pair database in /parameters/pairdb is corrupt or was modified ("),
    ("no_db.h5", lambda f: f.__delitem__("parameters/pairdb"),
     "scene squirming = pairdb but the run file carries no pair database "
     "(/parameters/pairdb missing)"),
    ("other_model.h5",
     lambda f: f["parameters/database"].attrs.modify("squirming_model", "solitary"),
     "database squirming_model is 'solitary' but the scene and the run file's pair database "
     "give 'pairdb sha256:"),
)


@pytest.mark.parametrize("name, how, message", TAMPERED, ids=[t[0] for t in TAMPERED])
def test_tampered_or_missing_database_is_named(tmp_path, name, how, message):
    path = _tampered(tmp_path, name, how)
    with pytest.raises(ValueError) as err:
        driver.execute(path)
    assert str(err.value).startswith(f"{path}: {message}"), str(err.value)
    if name == "tampered.h5":
        assert "differs from the recorded sha256" in str(err.value)
    if executable() is not None:
        r = subprocess.run([executable(), "--quiet", str(path)], capture_output=True, text=True)
        assert r.returncode == 2, r.stderr
        assert f"squirmers-run: {path}: {message}" in r.stderr, r.stderr
