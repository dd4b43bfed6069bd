"""Campaigns: the runs of several scan files (examples/paper/*.toml reproduce the paper),
each run once however many groups need it, run or resumed where they stopped, with their
results kept small and committable.

    squirmers campaign examples/paper/*.toml -o campaign/            # run what is missing
    squirmers campaign examples/paper/*.toml -o campaign/ --report   # figures and tables only

A run is identified by the SHA-256 of its scene file text (``scene_file.dumps``: every key
written), its ``key``. For each run the campaign keeps
  <out>/runs/<key>.h5          the run file (trajectory, restart state; not committed), and
  <results>/<key>.json         what it measured: the scene, seed, groups, commit, CPU time,
                               the summary observables with block errors (summary.summarize),
                               p(r) and p'(theta_x, theta_y, theta_z) histograms over the
                               averaging window, the mean velocity relative to the flow.
A run whose results file exists is done and skipped; one whose run file exists resumes from
its restart state (exact: docs/runfile.md); a run that stops (overlap, failed solve) records
the stop in <results>/<key>.stopped.json and the campaign goes on with the others. The runs
go to local processes (``workers``) or to an existing Dask cluster (``dask``), in the order
of the scan files. ``report`` regenerates every figure and table from the results files alone.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import subprocess
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, Optional

import numpy as np

from . import _optional
from . import scan as _scan
from . import scene_file as _sf

RESULTS_VERSION = 1


@dataclasses.dataclass
class CampaignRun:
    """One distinct run: its key, the groups (scan files) and points that need it."""

    key: str
    text: str                      # the scene file text (scene_file.dumps)
    spec: _sf.RunSpec
    groups: list[str]
    points: list[dict[str, Any]]

    @property
    def seed(self) -> int:
        return int(self.spec.scene.seed)


def run_key(spec: _sf.RunSpec) -> tuple[str, str]:
    """(key, text): the SHA-256 (first 16 hex digits) of the run's full scene file text."""
    text = _sf.dumps(spec)
    return hashlib.sha256(text.encode()).hexdigest()[:16], text


def collect(scan_paths) -> list[CampaignRun]:
    """The distinct runs of the scan files, in order of first appearance: the files in the
    order given, each seed-major (every point's first seed before any second seed, so that a
    campaign cut short still has each point once)."""
    runs: dict[str, CampaignRun] = {}
    for path in scan_paths:
        scan = _scan.load(path)
        group = Path(path).stem
        specs = scan.specs()
        order = {s: k for k, s in enumerate(dict.fromkeys(seed for _, seed, _ in specs))}
        for i, _seed, spec in sorted(specs, key=lambda t: (order[t[1]], t[0])):
            key, text = run_key(spec)
            run = runs.setdefault(key, CampaignRun(key, text, spec, [], []))
            if group not in run.groups:
                run.groups.append(group)
            run.points.append({"group": group, **scan.points[i]})
    return list(runs.values())


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True, cwd=Path(__file__).parent).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def _histograms(path: Path) -> dict[str, Any]:
    """p(r) against the surface gap and p'(theta_i) over the averaging window."""
    from . import analysis
    from .runfile import RunFile
    from .summary import rheology_record

    with RunFile(path) as f:
        spec = f.spec
        record = rheology_record(f)
    out: dict[str, Any] = {}
    if record is None or spec.scene.domain != "periodic":
        return out
    t_from = spec.run.average_from - 0.5 * spec.run.frame_interval
    edges, p, counts = analysis.record_pair_distribution(record, t_from=t_from)
    out["pr_edges"] = edges.tolist()
    out["pr"] = np.nan_to_num(p, nan=-1.0).tolist()  # -1: a bin the cube cannot hold
    out["pr_counts"] = counts.tolist()
    window = record.state_t >= t_from
    e = record.orientations[window]
    if len(e):
        for axis, name in enumerate("xyz"):
            th_edges, dens = analysis.orientation_distribution(e.reshape(-1, 3), axis)
            out[f"ptheta_{name}_edges"] = th_edges.tolist()
            out[f"ptheta_{name}"] = dens.tolist()
    return out


def execute_run(text: str, run_path: str, results_path: str, groups: list[str],
                points: list[dict[str, Any]]) -> dict[str, Any]:
    """Run (or resume) one run and write its results file; returns the results. Module-level
    so that process pools and Dask can ship it."""
    from . import SimulationError, driver
    from .summary import summarize

    spec = _sf.loads(text)
    run_path, results_path = Path(run_path), Path(results_path)
    c0 = time.process_time()
    previous_cpu = 0.0
    stopped = results_path.with_suffix(".stopped.json")
    if not run_path.exists():
        driver.prepare(spec, run_path)
    elif (run_path.with_suffix(".cpu")).exists():
        previous_cpu = float(run_path.with_suffix(".cpu").read_text())
    try:
        driver.execute(run_path)
    except SimulationError as err:
        cpu = previous_cpu + time.process_time() - c0
        info = {"stopped": str(err), "cpu_seconds": cpu, "scene_file": text, "groups": groups}
        stopped.write_text(json.dumps(info, indent=1))
        return info
    finally:
        run_path.with_suffix(".cpu").write_text(
            repr(previous_cpu + time.process_time() - c0))
    cpu = previous_cpu + time.process_time() - c0
    summary = {k: (None if isinstance(v, float) and not np.isfinite(v) else v)
               for k, v in summarize(run_path).items()}
    results = {
        "results_version": RESULTS_VERSION,
        "key": results_path.stem,
        "groups": groups,
        "points": points,
        "scene": {k: v for k, v in dataclasses.asdict(spec.scene).items()
                  if k not in ("positions", "orientations")},
        "run": dataclasses.asdict(spec.run),
        "scene_file": text,
        "commit": _commit(),
        "cpu_seconds": cpu,
        "summary": summary,
        **_histograms(run_path),
    }
    tmp = results_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(results, indent=1, default=_json_default))
    os.replace(tmp, results_path)
    stopped.unlink(missing_ok=True)
    return results


def _json_default(v):
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    if isinstance(v, tuple):
        return list(v)
    if isinstance(v, float) and not np.isfinite(v):
        return None
    raise TypeError(type(v).__name__)


def status(runs: list[CampaignRun], results_dir: str | Path) -> dict[str, list[str]]:
    """Keys by state: done (results file), stopped (stop recorded), to do."""
    results_dir = Path(results_dir)
    out: dict[str, list[str]] = {"done": [], "stopped": [], "todo": []}
    for r in runs:
        if (results_dir / f"{r.key}.json").exists():
            out["done"].append(r.key)
        elif (results_dir / f"{r.key}.stopped.json").exists():
            out["stopped"].append(r.key)
        else:
            out["todo"].append(r.key)
    return out


def run_campaign(scan_paths, outdir: str | Path, results_dir: str | Path,
                 workers: Optional[int] = None, dask: Optional[str] = None,
                 rerun: tuple[str, ...] = (), retry_stopped: bool = False,
                 limit: Optional[int] = None) -> dict[str, list[str]]:
    """Run every run of the scan files that has no results yet (``rerun``: keys to run
    again; ``retry_stopped``: also runs that stopped; ``limit``: at most that many runs this
    time). Returns the status after the campaign."""
    runs = collect(scan_paths)
    outdir, results_dir = Path(outdir), Path(results_dir)
    (outdir / "runs").mkdir(parents=True, exist_ok=True)
    results_dir.mkdir(parents=True, exist_ok=True)
    for key in rerun:
        (results_dir / f"{key}.json").unlink(missing_ok=True)
        (outdir / "runs" / f"{key}.h5").unlink(missing_ok=True)
    st = status(runs, results_dir)
    todo = set(st["todo"]) | (set(st["stopped"]) if retry_stopped else set())
    jobs = [r for r in runs if r.key in todo][:limit]
    args = [(r.text, str(outdir / "runs" / f"{r.key}.h5"), str(results_dir / f"{r.key}.json"),
             r.groups, r.points) for r in jobs]
    if dask is not None:
        Client = _optional.require("distributed", "dask", "campaigns on Dask").Client
        with Client(dask) as client:
            client.gather(client.map(execute_run, *zip(*args), pure=False)) if args else None
    elif args:
        n = workers or min(len(args), os.cpu_count() or 1)
        with ProcessPoolExecutor(max_workers=n) as pool:
            list(pool.map(execute_run, *zip(*args)))
    return status(runs, results_dir)


def load_results(results_dir: str | Path) -> list[dict[str, Any]]:
    """Every results file of a campaign (the report reads nothing else)."""
    out = []
    for p in sorted(Path(results_dir).glob("*.json")):
        if p.name.endswith(".stopped.json"):
            continue
        out.append(json.loads(p.read_text()))
    return out


__all__ = ["CampaignRun", "collect", "execute_run", "load_results", "run_campaign", "run_key",
           "status"]
