"""Bad input gets a clear error naming the parameter, the value and the allowed range
(issue 16): NaN and inf in every numeric key of a scene (scene file and Python Scene) and in
explicit positions and orientations, n <= 0, a lattice start above the packing it can
realise, and run files truncated in the middle of a dataset (opening and resuming)."""

import dataclasses
import math
import re
import subprocess

import h5py
import numpy as np
import pytest
from conftest import executable, tiny_text

from squirmers import Scene, Simulation, driver, runfile, scene_file

# The numeric keys, from the definitions: every Scene field a scene file reads as a number
# (scene_file's own classification), and every RunSettings field but the record list.
SCENE_KEYS = [f.name for f in dataclasses.fields(Scene)
              if scene_file._scene_kind(f.name) in ("float", "int")]
RUN_KEYS = [f.name for f in dataclasses.fields(scene_file.RunSettings) if f.name != "record"]
# The keys where +inf has a meaning: still fluid, no cutoff.
INF_ALLOWED = {"Sq", "cutoff"}
NON_FINITE = [math.nan, math.inf, -math.inf]


def _cases(keys):
    return [pytest.param(k, v, id=f"{k}={v}") for k in keys for v in NON_FINITE
            if not (v == math.inf and k in INF_ALLOWED)]


# What naming "the allowed range" reads like: an interval, a bound, a whole number; beta may
# be any finite number, so "finite" alone is its range.
RANGE = (r"(lie in [\[(][^\]]+\]( or be inf)?|be (finite and )?>=? \S+"
         r"( \(or inf for still fluid\))?|be an integer|be a whole number)")


def _named(message, key, value):
    """The message names the key, what is allowed and the value."""
    allowed = "be finite" if key.endswith("beta") else RANGE
    pattern = rf"(^|\.){re.escape(key)} must {allowed}, got {re.escape(repr(value))}( \(|$)"
    assert re.search(pattern, message), message


def test_a_message_without_the_range_fails_the_check():
    # Negative control of _named: the message c = nan got before (no range), and one that
    # names another key.
    with pytest.raises(AssertionError):
        _named("scene.c must be finite, got nan", "scene.c", math.nan)
    with pytest.raises(AssertionError):
        _named("scene.dt must be finite and > 0, got nan", "scene.c", math.nan)
    _named("scene.c must lie in [1e-12, 0.6], got nan", "scene.c", math.nan)


def test_the_key_lists_cover_the_scene():
    # Every field of the scene is a number, a choice, the gravity vector or an explicit array
    # (tested below), so the lists derived above miss none.
    kinds = {f.name: scene_file._scene_kind(f.name) for f in dataclasses.fields(Scene)}
    assert {k for k, v in kinds.items() if v not in ("float", "int", "str")} == {
        "gravity", "positions", "orientations"}
    assert {"n", "c", "Sq", "dt", "ewald_tol"} <= set(SCENE_KEYS)
    assert set(RUN_KEYS) == {"t_end", "average_from", "frame_interval", "restart_every"}


@pytest.mark.parametrize("key, value", _cases(SCENE_KEYS))
def test_non_finite_scene_keys_in_a_scene_file(key, value):
    with pytest.raises(ValueError) as err:
        scene_file.loads(tiny_text(**{key: value}))
    _named(str(err.value), f"scene.{key}", value)


@pytest.mark.parametrize("key, value", _cases(RUN_KEYS))
def test_non_finite_run_keys_in_a_scene_file(key, value):
    with pytest.raises(ValueError) as err:
        scene_file.loads(f"[run]\n{key} = {value!r}\n")  # on the baseline scene
    _named(str(err.value), f"run.{key}", value)


@pytest.mark.parametrize("key, value", _cases(SCENE_KEYS))
def test_non_finite_keys_of_a_python_scene(key, value):
    with pytest.raises(ValueError) as err:
        Scene(**{key: value}).validate()
    _named(str(err.value), key, value)


def test_inf_where_it_has_a_meaning_is_accepted():
    # Negative control of the cases above: the same route takes inf where it is allowed.
    assert scene_file.loads(tiny_text(Sq=math.inf)).scene.to_core().alpha1 == pytest.approx(
        2 / 3 * 1e-2, rel=1e-15)  # the baseline J_sq = 1e-2
    assert scene_file.loads(tiny_text(cutoff=math.inf)).scene.cutoff == math.inf


@pytest.mark.parametrize("value", NON_FINITE)
def test_non_finite_gravity(value):
    with pytest.raises(ValueError, match=r"^scene\.gravity must be a finite non-zero vector, "
                                         rf"got \({value!r}, 0, -1\)$"):
        scene_file.loads(tiny_text(gravity=[value, 0.0, -1.0]))


def _explicit(**kw):
    return dict(n=2, c=0.01, domain="unbounded", initial="explicit",
                positions=[[0.0, 0.0, 0.0], [3.0, 0.0, 0.0]],
                orientations=[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], **kw)


@pytest.mark.parametrize("value", NON_FINITE)
@pytest.mark.parametrize("key", ["positions", "orientations"])
def test_non_finite_explicit_positions_and_orientations(key, value):
    scene = _explicit()
    scene[key][1][2] = value
    row = ", ".join(f"{v:g}" for v in scene[key][1])
    want = (rf"{key}\[1\] must be finite{' and non-zero' if key == 'orientations' else ''}, "
            rf"got \({row}\)$")
    with pytest.raises(ValueError, match="^" + want):
        Scene(**scene).validate()
    with pytest.raises(ValueError, match=r"^scene\." + want):
        scene_file.loads(tiny_text(**scene))
    Simulation(Scene(**_explicit()))  # negative control: the finite start is taken


@pytest.mark.parametrize("n", [0, -1])
def test_n_not_positive(n):
    with pytest.raises(ValueError, match=rf"^scene\.n must lie in \[1, 10000000\], got {n}$"):
        scene_file.loads(tiny_text(n=n))
    with pytest.raises(ValueError, match=rf"^n must lie in \[1, 10000000\], got {n}$"):
        Scene(n=n).validate()


@pytest.mark.parametrize("key", ["n", "seed"])
def test_whole_number_keys_of_a_python_scene_take_no_fractions(key):
    # int() would truncate 8.5 to 8 silently.
    with pytest.raises(ValueError, match=rf"^{key} must be a whole number, got 8.5$"):
        Scene(**{key: 8.5}).validate()
    Scene(**{key: 8.0}, r_lub=3.0).validate()  # r_lub <= L/2 = 3.47 of 8 spheres


def test_a_lattice_start_above_simple_cubic_packing():
    # A simple cubic lattice of m^3 spheres in a cube of side L has spacing L/m > 2 exactly
    # when c < pi/6 = 0.5236; the scene's c may go to 0.6 (random starts below it).
    lattice = dict(n=8, initial="lattice")
    with pytest.raises(ValueError, match=r"^scene\.c must be < pi/6 = 0\.5235987756 \(simple cubic "
                                         r"close packing\) for a lattice start, got 0\.53$"):
        scene_file.loads(tiny_text(c=0.53, **lattice))
    # Negative control: just below it the lattice is built, its nearest spheres apart.
    # (pairwise: this box's L/2 = 2.005 admits no r_lub of the default stokesian model)
    sim = Simulation(Scene(c=0.52, hydrodynamics="pairwise", **lattice))
    x = sim.state.positions
    d = np.linalg.norm(x[:, None] - x[None], axis=2)[np.triu_indices(8, 1)]
    assert 2.0 < d.min() < 2.01


def _truncated_copies(tmp_path):
    """A finished tiny run file cut in the middle of the chunk of its positions, of its
    stress pieces, and of its last chunk, as separate files."""
    path = tmp_path / "run.h5"
    driver.run(scene_file.loads(tiny_text()), path)
    data = path.read_bytes()
    with h5py.File(path, "r") as f:
        chunks = [f[p]["value"].id.get_chunk_info(0)
                  for p in ("particles/all/position", "observables/stress_pieces")]
    cuts = [c.byte_offset + c.size // 2 for c in chunks] + [len(data) - 1]
    out = []
    for k, cut in enumerate(cuts):
        p = tmp_path / f"cut{k}.h5"
        p.write_bytes(data[:cut])
        out.append(p)
    return out


def test_a_truncated_run_file_is_named_not_a_crash(tmp_path):
    for path in _truncated_copies(tmp_path):
        for open_it in (lambda p: runfile.RunFile(p), lambda p: driver.execute(p)):
            with pytest.raises(ValueError, match=rf"^{re.escape(str(path))}.*truncated"):
                open_it(path)
        if executable() is not None:
            r = subprocess.run([executable(), "--quiet", str(path)], capture_output=True,
                               text=True)
            assert r.returncode == 2, r.stderr  # bad input, not a signal
            assert f"squirmers-run: {path}: " in r.stderr and "truncated" in r.stderr, r.stderr
