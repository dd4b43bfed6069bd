"""Paper validations of the stress (validation.md): the §3 shear numbers, each a full
t = 0...100 run (15-60 CPU minutes each). Run with ``pytest -m validation tests/validation``;
the committed results are in benchmarks/results/.

The static appendices are validated in the default suite (tests/test_appendices.py) with the
accurate model and the rejected models run there. The paper's own claims for its pairwise
method (Appendix A "agrees within 1 % for c < 0.15", Appendix B "good agreement for
c <= 0.1") are not tests: Einstein's 1 + 2.5c, with no interactions, meets them too
(0.02-0.75 % off for c <= 0.15; benchmarks/results/appendix_ab.txt has the pairwise
numbers beside the exact ones).
"""

import json
import math
import pathlib

import pytest

import squirmers
from squirmers import analysis, driver, scene_file, summary
from squirmers.stress import Rheometer

ROOT = pathlib.Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.validation

# Einstein's isolated spheres, the simplest wrong model: H_xy = 10 pi / 3 (no interactions).
EINSTEIN_HXY = 10.0 * math.pi / 3.0
# The paper's time-averaging error of its H_xy values, "< +-0.1" (L176).
PAPER_ERROR = 0.1


def _h_xy(scene, sample_every):
    """<H_xy> over t = 20...100 of a t = 0...100 run and its block-average error."""
    rec = Rheometer(scene).run(100.0, sample_every=sample_every)
    m, e = analysis.block_average(rec.total[rec.t >= 20.0][:, 0, 1])
    return float(m), float(e)


def _reject_einstein(paper, tol):
    # The rejected model is checked with a RuntimeError, not an assert, so that a strict
    # xfail on the comparison cannot swallow it.
    if abs(EINSTEIN_HXY - paper) <= tol:
        raise RuntimeError(f"tolerance {tol:.3g} admits Einstein's H_xy = {EINSTEIN_HXY:.3f}")


INERT_GAP = (
    "the default model (stokesian: the Ewald-summed far field, exact near pairs), inert "
    "spheres, seed 1: H_xy = 13.84 +- 0.05 (campaign run 0abdda896498eeb8, the same scene; "
    "13.66-13.84 over seeds 1-4), 1.0 above the paper's 12.8: not reproduced. The paper's "
    "pairwise method gives 14.91 +- 0.10 (benchmarks/results/validation.txt)")


def _default_model_run(path, Sq):
    """examples/baseline.toml at ``Sq`` (the default model, seed 1, t = 0...100, a frame with
    the stress every 0.1) through the run-file driver, as the README runs it: after a stop (an
    overlap) the run resumes from its last restart state with half the step, at most twice.
    Returns <H_xy> over the frames with t >= 20 (8 block averages), its error, the stop
    messages and whether the run reached t = 100."""
    spec = scene_file.load(ROOT / "examples/baseline.toml")
    spec.scene.Sq = Sq
    driver.prepare(spec, path)
    dt, stops = None, []
    while len(stops) <= 2:
        try:
            driver.execute(path, dt=dt)
            break
        except squirmers.OverlapError as err:
            stops.append(str(err))
            dt = (dt or spec.scene.dt) / 2
    s = summary.summarize(path)
    return s["H_xy[total]"], s["H_xy[total]_err"], stops, len(stops) <= 2


@pytest.mark.parametrize("Sq, paper", [
    pytest.param(0.0, 12.8, id="inert",
                 marks=pytest.mark.xfail(reason=INERT_GAP, strict=True, raises=AssertionError)),
    pytest.param(1.0, 12.5, id="baseline"),
])
def test_paper_h_xy_default_model(Sq, paper, tmp_path):
    # Paper §3 (L176): H_xy averaged over t = 20...100 is 12.8 (inert) and 12.5 (Sq = 1,
    # beta = 5). The default model: the baseline scene file's defaults (stokesian
    # hydrodynamics, the pair database, AB4 dt = 5e-4), seed 1. Agreement: the run reaches
    # t = 100 and its H_xy is within 3 combined standard errors (the paper's 0.1 and our
    # block error). The same scene as campaign runs 0abdda896498eeb8 (inert: 13.84 +- 0.05,
    # 2726 CPU s) and 883b9761a1fd72db (baseline: 13.04 +- 0.38, 3608 CPU s): 45-60 CPU
    # minutes each. Einstein (10.47) is rejected at either tolerance. One seed passes the
    # baseline; the mean over seeds 1-3 (13.30 +- 0.14, benchmarks/results/full_runs_default.txt)
    # is 4.6 combined errors above 12.5: the seed-averaged claim is not reproduced.
    m, e, stops, completed = _default_model_run(tmp_path / "default.h5", Sq)
    print(f"default model, Sq = {Sq}: H_xy = {m:.3f} +- {e:.3f} (paper {paper}); "
          f"reached t = 100: {completed}; stops: {stops or 'none'}")
    assert completed, f"the run stopped: {stops}"
    tol = 3 * math.hypot(e, PAPER_ERROR)
    _reject_einstein(paper, tol)
    assert abs(m - paper) < tol


def test_shear_h_xy_lubrication_inert():
    # Paper §3 inert H_xy = 12.8 with the positive definite lubrication model (docs/dynamics.md
    # "Hydrodynamic models"; benchmarks/results/shear_inert_lubrication.txt: 12.70 +- 0.05 and
    # 12.69 +- 0.07 for seeds 1, 2). Agreement: within 3 combined standard errors (the paper's
    # time-averaging error 0.1 and our block-average error of one seed). ~7 CPU minutes.
    base = json.loads((ROOT / "benchmarks/scenes/inert_c0.1_lubrication.json").read_text())
    scene = squirmers.Scene.from_dict({**base, "squirming": "solitary"})  # Sq = 0: unused
    m, e = _h_xy(scene, sample_every=10)
    print(f"lubrication, inert: H_xy = {m:.3f} +- {e:.3f} (paper 12.8)")
    tol = 3 * math.hypot(e, PAPER_ERROR)
    _reject_einstein(12.8, tol)
    assert abs(m - 12.8) < tol
