"""The hydrodynamic models from Python: the scene keys ``hydrodynamics`` and ``r_lub``
(validation naming the key), scene files and run files carrying them, ``squirmers run``
and ``squirmers-run`` reproducing a Stokesian-dynamics run bit for bit, and the far-field
pair scalars of Stokesian dynamics against the exact two-sphere functions."""

import subprocess

import numpy as np
import pytest
from conftest import assert_same_trajectory, executable, tiny_text

import squirmers
from squirmers import _core, cli, driver, runfile, scene_file

SD_SCENE = dict(domain="unbounded", hydrodynamics="stokesian", Sq=1.0, beta=5.0, J_sh=0.01)


def test_scene_keys_validate_and_name_themselves():
    squirmers.Scene(n=8, **SD_SCENE).validate()
    squirmers.Scene(n=8, hydrodynamics="lubrication", r_lub=3.0).validate()
    with pytest.raises(ValueError, match="hydrodynamics must be one of pairwise, stokesian, lubrication"):
        squirmers.Scene(hydrodynamics="ewald").validate()
    with pytest.raises(ValueError, match="r_lub"):
        squirmers.Scene(hydrodynamics="lubrication", r_lub=2.0).validate()
    with pytest.raises(ValueError, match="r_lub must lie in"):
        squirmers.Scene(n=8, hydrodynamics="lubrication", r_lub=5.0).validate()  # L/2 = 3.5
    with pytest.raises(ValueError, match="cutoff applies to hydrodynamics 'pairwise'"):
        squirmers.Scene(hydrodynamics="lubrication", cutoff=3.0).validate()
    squirmers.Scene(hydrodynamics="stokesian").validate()  # periodic: Ewald-summed far field
    with pytest.raises(ValueError, match="'stokesian' needs solver 'auto' or 'dense', got 'sparse'"):
        squirmers.Scene(domain="unbounded", hydrodynamics="stokesian", solver="sparse").validate()
    # The default is the accurate model (docs/dynamics.md "The default model").
    assert squirmers.Scene().hydrodynamics == "stokesian"


def test_scene_file_and_run_file_carry_the_model(tmp_path):
    spec = scene_file.loads(tiny_text(hydrodynamics="lubrication", r_lub=3.25))
    assert spec.scene.hydrodynamics == "lubrication" and spec.scene.r_lub == 3.25
    again = scene_file.loads(scene_file.dumps(spec))
    assert again.scene == spec.scene
    with pytest.raises(ValueError, match="hydrodynamics"):
        scene_file.loads(tiny_text(hydrodynamics="nope"))
    path = tmp_path / "run.h5"
    runfile.create(path, spec)
    with runfile.RunFile(path) as f:
        assert f.spec.scene.hydrodynamics == "lubrication" and f.spec.scene.r_lub == 3.25


LUB_SCENE = dict(hydrodynamics="lubrication", r_lub=3.0, Sq=1.0, beta=5.0, J_sh=0.01)


@pytest.mark.parametrize("model", [SD_SCENE, LUB_SCENE], ids=["stokesian", "lubrication"])
def test_squirmers_run_and_the_executable_agree(model, tmp_path, capsys):
    text = tiny_text(t_end=0.06, average_from=0.02, **model)
    scene = tmp_path / "sd.toml"
    scene.write_text(text)
    py = tmp_path / "py.h5"
    assert cli.main(["run", "-q", str(scene), "-o", str(py)]) == 0
    capsys.readouterr()
    with runfile.RunFile(py) as f:
        assert f.frames == 4 and f.spec.scene.hydrodynamics == model["hydrodynamics"]
    if executable() is None:
        pytest.skip("squirmers-run not built")
    cpp = tmp_path / "cpp.h5"
    driver.prepare(scene_file.loads(text), cpp)
    r = subprocess.run([executable(), "--quiet", str(cpp)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert_same_trajectory(py, cpp)


def test_far_pair_scalars_approach_the_exact_functions():
    # inv(M∞ pair) − R2B falls as s^-6 or faster (test_stokesian.cpp measures every order):
    # the largest error (XA11) is 6.8e-6 at s = 10 and falls by 2^6.04 to s = 20; an order
    # below 5.8 (a wrong s^-1…s^-5 coefficient of M∞) fails.
    exact = {s: np.asarray(_core.resistance.exact(np.array([s])))[0] for s in (10.0, 20.0)}
    far = {s: np.array(_core.stokesian.far_pair_scalars(s)) for s in (10.0, 20.0)}
    e10 = np.abs(exact[10.0] - far[10.0]).max()
    e20 = np.abs(exact[20.0] - far[20.0]).max()
    assert e10 < 1e-5
    assert e20 < e10 / 2**5.8


def test_stokesian_periodic_lattice_viscosity_is_the_exact_one():
    """Stokesian dynamics in the periodic box (Ewald-summed far field): the static viscosity
    of the simple cubic lattice at c = 0.01 against the exact periodic mu_off = 1.024813
    (validation.md). The interaction part eta - 1 - 2.5c = -1.87e-4 must come out to 5 %:
    the spacing is d = 7.5a > r_lub, so it is all far field, and the multipoles beyond the
    stresslet that M_inf lacks change it by a fraction of order (a/d)^3 = 2e-3 (measured
    0.2 %). The minimum-image M_inf could not be used here at all (indefinite)."""
    from squirmers import analysis
    from squirmers.stress import StressEvaluator

    c = 0.01
    sc = squirmers.Scene(n=64, c=c, Sq=0.0, initial="lattice", hydrodynamics="stokesian")
    x, e, t, _, _ = _core.stress.Rheometer(sc.to_core()).state()
    eta = analysis.rheology(StressEvaluator(sc)(x, e, t).mean(), c).eta_xy
    exact = 1.024813
    assert abs(eta - exact) < 0.05 * abs(exact - 1 - 2.5 * c)


def test_ewald_mobility_from_python_is_hasimoto_and_symmetric():
    """squirmers._core.stokesian.ewald_mobility: one sphere per simple cubic cell of side L has
    6 pi mu_UF = 1 - 2.8372974794/L + (4 pi/3)/L^3 (Hasimoto 1959 at the Rotne-Prager level;
    the constant to 10 digits and the default sum to 1e-10: 1e-9), and M_inf of a random
    sheared box is symmetric (exactly, by construction) and positive definite."""
    for side in (3.0, 8.0):
        m = _core.stokesian.ewald_mobility(side, 0.0, np.zeros((1, 3)))
        assert m.shape == (11, 11)
        expected = 1 - 2.8372974794 / side + 4 * np.pi / 3 / side**3
        assert np.allclose(6 * np.pi * np.diag(m)[:3], expected, rtol=0, atol=1e-9)
    rng = np.random.default_rng(2)
    side, x = 12.0, []
    while len(x) < 10:  # non-overlapping with every Lees-Edwards image at delta = 0 (and 5.0)
        p = rng.uniform(0, side, 3)
        if all(np.linalg.norm(_min_image(p - q, side, 5.0)) > 2.01 for q in x):
            x.append(p)
    m = _core.stokesian.ewald_mobility(side, 5.0, np.array(x))
    assert np.array_equal(m, m.T)
    assert np.linalg.eigvalsh(m)[0] > 0
    with pytest.raises(ValueError, match="tolerance"):
        _core.stokesian.ewald_mobility(side, 0.0, np.zeros((1, 3)), tolerance=0.5)


def _min_image(d, side, delta):
    ny = np.rint(d[1] / side)
    d = d - np.array([ny * delta, ny * side, 0.0])
    return d - side * np.rint(d * np.array([1, 0, 1]) / side)


def test_matrix_free_run_equals_the_dense_run(tmp_path):
    """solver = "matrix-free" (docs/matrix_free.md) from a scene file (N = 27: L/2 = 5.2 > r_lub):
    the same trajectory and stress as the dense stokesian model. Per evaluation the two agree to 4e-8 of the largest
    entry (2 κ(M∞) · 2 ewald_tol with ewald_tol 1e-9, cpp/tests/test_matrix_free.cpp); over
    the 60 AB4 steps of dt = 1e-3 the positions then differ by at most
    60 · 1e-3 · 4e-8 · max|U| ~ 1e-8 (max|U| < 5 here), and the stress by 4e-8 of its largest
    entry plus what the moved positions change (same order): bounds 1e-8 and 1e-7 relative.
    Control: the lubrication model (no far field) differs by more than 1e-3."""
    common = dict(n=27, t_end=0.06, average_from=0.02, hydrodynamics="stokesian", Sq=1.0, beta=5.0,
                  J_sh=0.01, ewald_tol=1e-9, solver_tol=1e-12)
    runs = {}
    for name, keys in {"dense": dict(common, solver="dense"),
                       "matrix-free": dict(common, solver="matrix-free"),
                       "control": dict(common, hydrodynamics="lubrication", ewald_tol=1e-6)}.items():
        path = tmp_path / f"{name}.h5"
        driver.run(scene_file.loads(tiny_text(**keys)), path)
        with runfile.RunFile(path) as f:
            runs[name] = (f.read("position"), f.read("stress_pieces"))
    (xd, sd), (xm, sm), (xc, sc) = runs["dense"], runs["matrix-free"], runs["control"]
    scale = np.abs(sd).max()
    assert np.abs(xm - xd).max() < 1e-8
    assert np.abs(sm - sd).max() < 1e-7 * scale
    assert np.abs(sc - sd).max() > 1e-3 * scale
