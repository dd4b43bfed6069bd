"""Campaigns (squirmers.campaign): distinct runs collected once from several scan files, run,
interrupted and resumed to the same result, stopped runs recorded; the report
(squirmers.paper_report) regenerated from the results files alone."""

import dataclasses
import json
import shutil

import numpy as np
import pytest
from conftest import scan_base_text

from squirmers import campaign, cli, driver, paper_report


@pytest.fixture
def scans(tmp_path):
    """Two tiny scan groups sharing their Sq = 1 point: three distinct runs."""
    (tmp_path / "base.toml").write_text(scan_base_text())
    a = tmp_path / "a.toml"
    a.write_text('base = "base.toml"\nseeds = [3]\n[grid]\nSq = [0.0, 1.0]\n')
    b = tmp_path / "b.toml"
    b.write_text('base = "base.toml"\nseeds = [3]\n[grid]\nSq = [1.0, 2.0]\n')
    return [str(a), str(b)]


def test_collect_runs_each_scene_once(scans, tmp_path):
    runs = campaign.collect(scans)
    assert [r.spec.scene.Sq for r in runs] == [0.0, 1.0, 2.0]
    assert [r.groups for r in runs] == [["a"], ["a", "b"], ["b"]]
    assert len({r.key for r in runs}) == 3
    # The key is the hash of the scene file text: the same scene gives the same key, another
    # seed another run.
    spec = runs[0].spec
    assert campaign.run_key(spec)[0] == runs[0].key
    reseeded = dataclasses.replace(spec, scene=dataclasses.replace(spec.scene, seed=4))
    assert campaign.run_key(reseeded)[0] != runs[0].key
    # Seed-major: each point's first seed before any second seed.
    two = tmp_path / "two.toml"
    two.write_text('base = "base.toml"\nseeds = [3, 4]\n[grid]\nSq = [0.0, 1.0]\n')
    order = [(r.spec.scene.seed, r.spec.scene.Sq) for r in campaign.collect([str(two)])]
    assert order == [(3, 0.0), (3, 1.0), (4, 0.0), (4, 1.0)]


def test_interrupted_campaign_resumes_to_the_same_results(scans, tmp_path):
    # Reference: the whole campaign in one go.
    st = campaign.run_campaign(scans, tmp_path / "ref", tmp_path / "ref" / "results", workers=1)
    assert len(st["done"]) == 3 and not st["todo"] and not st["stopped"]
    # Interrupted: one run now (limit), the second killed after two frames past a restart
    # (driver.execute's stop_after), then the campaign again.
    out, res = tmp_path / "cut", tmp_path / "cut" / "results"
    st = campaign.run_campaign(scans, out, res, workers=1, limit=1)
    assert len(st["done"]) == 1 and len(st["todo"]) == 2
    second = campaign.collect(scans)[1]
    run_path = out / "runs" / f"{second.key}.h5"
    driver.prepare(second.spec, run_path)
    driver.execute(run_path, stop_after=2)
    st = campaign.run_campaign(scans, out, res, workers=1)
    assert len(st["done"]) == 3
    for key in st["done"]:
        ref = json.loads((tmp_path / "ref" / "results" / f"{key}.json").read_text())
        got = json.loads((res / f"{key}.json").read_text())
        # The restart is exact (docs/runfile.md): every observable bit for bit.
        assert got["summary"] == ref["summary"]
        assert got["pr"] == ref["pr"] and got["ptheta_x"] == ref["ptheta_x"]
    # Done runs are skipped: nothing is run again (the results files are untouched).
    stamp = {p.name: p.stat().st_mtime_ns for p in res.glob("*.json")}
    campaign.run_campaign(scans, out, res, workers=1)
    assert stamp == {p.name: p.stat().st_mtime_ns for p in res.glob("*.json")}


def test_a_stopped_run_is_recorded_and_the_campaign_goes_on(scans, tmp_path):
    # A dense suspension (c = 0.3, started with gaps down to 1e-4) without repulsion
    # (J_sh = 1e-12) stepped by AB4 at the
    # frame interval overlaps within the first frames: the stop is recorded, the run file
    # kept, and no results file written. Negative control: the same run at the scan's own
    # settings finishes (test_interrupted_campaign_...).
    bad = campaign.collect(scans)[2]
    text = (bad.text.replace("dt = 0.00025\n", "dt = 0.02\n").replace("J_sh = 0.01", "J_sh = 1e-12")
            .replace("c = 0.1\n", "c = 0.3\n").replace("initial_min_gap = 0.01", "initial_min_gap = 0.0001")
            .replace("r_lub = 3.0", "r_lub = 2.4"))  # L/2 = 2.41 at c = 0.3
    assert text.count("dt = 0.02") == 1 and "c = 0.3" in text and "J_sh = 1e-12" in text
    res = tmp_path / "results"
    res.mkdir()
    info = campaign.execute_run(text, str(tmp_path / "bad.h5"), str(res / "bad.json"), ["b"], [])
    assert "overlap" in info["stopped"]
    assert json.loads((res / "bad.stopped.json").read_text())["stopped"] == info["stopped"]
    assert not (res / "bad.json").exists() and (tmp_path / "bad.h5").exists()
    runs = campaign.collect(scans)
    assert campaign.status(runs, res) == {"done": [], "stopped": [], "todo": [r.key for r in runs]}
    assert campaign.status(runs, str(res)) == campaign.status(runs, res)  # a str path too


def test_report_from_the_results_alone(scans, tmp_path):
    out = tmp_path / "c"
    campaign.run_campaign(scans, out, out / "results", workers=1)
    kept = tmp_path / "kept"
    shutil.copytree(out / "results", kept)
    shutil.rmtree(out)  # the run files are gone: the report reads the results files only
    written = paper_report.write(scans, kept, tmp_path / "report", figures=False)
    text = written[0].read_text()
    assert "3 done, 0 stopped, 0 to do" in text
    pts = paper_report.points(campaign.load_results(kept))
    assert len(pts) == 3
    one = next(p for p in pts if p.scene["Sq"] == 1.0)
    assert one.groups == ["a", "b"]
    m, _ = one.value("H_xy[total]")
    assert f"{m:.3g}" in text
    # The paper's claims need N = 64 runs at c = 0.1: with tiny runs every claim is pending.
    assert text.count("| pending |") == len(paper_report.CLAIMS)


def _point(**values):
    runs = [{"scene": {"seed": s}, "summary": {k: v + 0.01 * s for k, v in values.items()}}
            for s in (1, 2, 3, 4)]
    return paper_report.Point({}, [], [1, 2, 3, 4], runs)


def test_verdicts_separate_a_claim_from_its_opposite():
    # Seed spread 0.01 * (1..4): standard error 0.0065. 12.5 vs 12.8 is resolved either way;
    # 12.79 vs 12.8 is within error; a missing run is pending.
    low, high, close = _point(**{"H_xy[total]": 12.5}), _point(**{"H_xy[total]": 12.8}), \
        _point(**{"H_xy[total]": 12.79})
    assert paper_report.verdict(paper_report._diff(high, low, "H_xy[total]")) == "reproduced"
    assert paper_report.verdict(paper_report._diff(low, high, "H_xy[total]")) == "contradicted"
    assert paper_report.verdict(paper_report._diff(high, close, "H_xy[total]")) == "within error"
    assert paper_report.verdict(paper_report._diff(None, low, "H_xy[total]")) == "pending"
    m, e = high.value("H_xy[total]")
    assert m == pytest.approx(12.825, abs=1e-12)
    assert e == pytest.approx(np.std([0.01, 0.02, 0.03, 0.04], ddof=1) / 2, rel=1e-9)


def test_campaign_cli_reports_status(scans, tmp_path, capsys):
    out = tmp_path / "cli"
    assert cli.main(["campaign", *scans, "-o", str(out), "--report"]) == 0
    assert "0 runs done, 0 stopped, 3 to do" in capsys.readouterr().out
