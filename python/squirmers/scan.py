"""Parameter scans: many scenes from one base, run on local processes (default) or on an
existing Dask cluster (``dask=ADDRESS``), collected in one CSV table and plotted.

    base = "baseline.toml"      # scene file, relative to the scan file (optional)
    seeds = [1, 2]              # every point runs once per seed
    hold = "J_sh"               # constant J_sh (alpha1 fixed in shear units) while Sq changes,
                                # or "J_sq" (alpha1 = J_sq * Sq: fixed against squirming)
    [scene]                     # overrides of the base scene for every point
    n = 8
    [run]                       # overrides of the base run settings
    t_end = 1.0
    [grid]                      # cartesian product of scene values ...
    Sq = [0.5, 1.0, 2.0, 4.0]
    # ... or an explicit list:  [[points]]  Sq = 1.0  beta = 2.0

The held repulsion group takes its value from the base scene (model.md §1:
J_sq = J_sh / Sq), so ``hold = "J_sq"`` with a base J_sh = 1e-2 at Sq = 1 runs every
point at J_sq = 1e-2. A point that sets J_sh or J_sq itself keeps it.
"""

from __future__ import annotations

import csv
import dataclasses
import itertools
import math
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, Optional

try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib

from . import _optional
from . import scene_file as _sf
from . import summary as _summary

_KEYS = {"base", "seeds", "hold", "scene", "run", "grid", "points"}


@dataclasses.dataclass
class Scan:
    """A base scene file (as parsed TOML tables), the points (scene overrides), the seeds
    and the repulsion convention."""

    base: dict[str, Any]
    points: list[dict[str, Any]]
    seeds: list[int]
    hold: Optional[str] = None  # "J_sh", "J_sq" or None (as given)

    @property
    def parameters(self) -> list[str]:
        """The scanned scene keys, in order of appearance."""
        return list(dict.fromkeys(k for p in self.points for k in p))

    def specs(self) -> list[tuple[int, int, _sf.RunSpec]]:
        """(point index, seed, validated RunSpec) for every run of the scan."""
        base_scene = _sf.from_dict(self.base).scene
        out = []
        for i, point in enumerate(self.points):
            for seed in self.seeds:
                scene = dict(self.base.get("scene", {}))
                for j in {"J_sh", "J_sq"} & set(point):  # a point's repulsion replaces the base's
                    scene.pop("J_sq" if j == "J_sh" else "J_sh", None)
                scene.update(point)
                scene["seed"] = seed
                if self.hold is not None and not ({"J_sh", "J_sq"} & set(point)):
                    scene.pop("J_sh", None)
                    scene.pop("J_sq", None)
                    scene[self.hold] = _held_value(base_scene, self.hold)
                data = {"scene": scene, "run": dict(self.base.get("run", {}))}
                if "database" in self.base:  # the base scene file's pair database
                    data["database"] = self.base["database"]
                try:
                    spec = _sf.from_dict(data)
                except ValueError as exc:
                    raise ValueError(f"scan point {i} {point} seed {seed}: {exc}") from None
                out.append((i, seed, spec))
        return out


def _held_value(scene, hold: str) -> float:
    """The base scene's repulsion expressed in the held group (model.md §1); a base that
    gives neither J has the baseline's (the engine's alpha1, J_sh = 1e-2 in shear)."""
    j_sh = scene.J_sh if scene.J_sh is not None else (
        scene.J_sq * scene.Sq if scene.J_sq is not None else scene.to_core().alpha1)
    if hold == "J_sh":
        return j_sh
    if scene.J_sq is not None:
        return scene.J_sq
    if not scene.Sq > 0 or math.isinf(scene.Sq):
        raise ValueError("hold = \"J_sq\" needs a base scene with 0 < Sq < inf or a J_sq")
    return j_sh / scene.Sq


def from_dict(data: dict[str, Any], root: Path = Path(".")) -> Scan:
    """A Scan from the parsed scan file (``root``: the folder ``base`` is relative to)."""
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise ValueError(f"unknown scan keys: {', '.join(unknown)} "
                         f"(allowed: {', '.join(sorted(_KEYS))})")
    base: dict[str, Any] = {}
    if "base" in data:
        if not isinstance(data["base"], str):
            raise ValueError(f"base must be a scene file path, got {data['base']!r}")
        path = root / data["base"]
        try:
            base = tomllib.loads(path.read_text())
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise ValueError(f"base scene file {path}: {exc}") from None
        if isinstance(base.get("database"), str):  # relative to the base scene file
            base["database"] = str((path.parent / base["database"]).resolve())
    for table in ("scene", "run"):
        if table in data:
            if not isinstance(data[table], dict):
                raise ValueError(f"{table} must be a table")
            base.setdefault(table, {}).update(data[table])
    seeds = data.get("seeds", [base.get("scene", {}).get("seed", 0)])
    if (not isinstance(seeds, list) or not seeds
            or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds)):
        raise ValueError(f"seeds must be a non-empty list of integers >= 0, got {seeds!r}")
    hold = data.get("hold")
    if hold not in (None, "J_sh", "J_sq"):
        raise ValueError(f"hold must be \"J_sh\" or \"J_sq\", got {hold!r}")
    if ("grid" in data) == ("points" in data):
        raise ValueError("a scan needs exactly one of [grid] and [[points]]")
    if "grid" in data:
        grid = data["grid"]
        if not isinstance(grid, dict) or not grid or not all(
                isinstance(v, list) and v for v in grid.values()):
            raise ValueError("grid must be a table of non-empty lists, e.g. Sq = [0.5, 1.0]")
        keys = list(grid)
        points = [dict(zip(keys, combo)) for combo in itertools.product(*grid.values())]
    else:
        points = data["points"]
        if not isinstance(points, list) or not points or not all(isinstance(p, dict) for p in points):
            raise ValueError("points must be a non-empty array of tables ([[points]])")
    for p in points:
        if "seed" in p:
            raise ValueError("scan points may not set seed: use seeds = [...]")
    scan = Scan(base=base, points=[dict(p) for p in points], seeds=list(seeds), hold=hold)
    scan.specs()  # validate every run now, before anything starts
    return scan


def load(path: str | Path) -> Scan:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"scan file {path} does not exist") from None
    except OSError as exc:
        raise ValueError(f"cannot read scan file {path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"scan file {path} is not valid TOML: {exc}") from None
    try:
        return from_dict(data, path.parent)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def run_one(text: str, path: str) -> dict[str, float]:
    """One run of a scan (in a worker): the scene file text into the run file ``path``;
    returns its summary. Module-level so that process pools and Dask can ship it."""
    from . import driver

    driver.run(_sf.loads(text), path, overwrite=True)
    return _summary.summarize(path)


@dataclasses.dataclass
class ScanResult:
    rows: list[dict[str, Any]]
    table: Path
    plots: list[Path]


def run_scan(scan: Scan, outdir: str | Path, workers: Optional[int] = None,
             dask: Optional[str] = None, plots: bool = True) -> ScanResult:
    """Run every (point, seed) into outdir/runs/, write outdir/scan.csv (one row per run:
    point, seed, the scanned parameters, the summary columns) and the plots of each summary
    column against each scanned parameter (mean and spread over seeds)."""
    outdir = Path(outdir)
    try:
        (outdir / "runs").mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"cannot create scan output folder {outdir}: {exc.strerror}") from None
    jobs = [(i, seed, _sf.dumps(spec), str(outdir / "runs" / f"point{i:03d}_seed{seed}.h5"))
            for i, seed, spec in scan.specs()]
    if dask is not None:
        Client = _optional.require("distributed", "dask", "scans on Dask").Client

        with Client(dask) as client:
            futures = client.map(run_one, [j[2] for j in jobs], [j[3] for j in jobs], pure=False)
            summaries = client.gather(futures)
    else:
        n = workers or min(len(jobs), os.cpu_count() or 1)
        with ProcessPoolExecutor(max_workers=n) as pool:
            summaries = list(pool.map(run_one, [j[2] for j in jobs], [j[3] for j in jobs]))
    params = scan.parameters
    rows = []
    for (i, seed, _, path), s in zip(jobs, summaries):
        row: dict[str, Any] = {"point": i, "seed": seed}
        row.update({k: scan.points[i].get(k, "") for k in params})
        row.update(s)
        row["run_file"] = os.path.relpath(path, outdir)
        rows.append(row)
    table = outdir / "scan.csv"
    with table.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(dict.fromkeys(k for r in rows for k in r)))
        writer.writeheader()
        writer.writerows(rows)
    figures = _plot(rows, params, outdir) if plots else []
    return ScanResult(rows, table, figures)


def _plot(rows: list[dict], params: list[str], outdir: Path) -> list[Path]:
    """H (H_xy, its symmetric and antisymmetric parts), eta_xy, phi1, phi2 (or, without
    stress, the gap and polar order) against each numeric scanned parameter: the mean over
    seeds with a min-max bar."""
    import numpy as np

    plt = _optional.pyplot("scan figures (or --no-plots)")

    rheo = ("H_xy[total]", "H_sym[total]", "H_anti[total]", "eta_xy", "phi1", "phi2")
    columns = [c for c in rheo if c in rows[0]] or ["min_gap_mean", "polar_order_mean"]
    out = []
    for p in params:
        xs = sorted({r[p] for r in rows if isinstance(r[p], (int, float))})
        if not xs:
            continue
        fig, axes = plt.subplots(1, len(columns), figsize=(3.2 * len(columns), 3))
        for ax, c in zip(np.atleast_1d(axes), columns):
            ys = [[r[c] for r in rows if r[p] == x] for x in xs]
            mean = [float(np.mean(y)) for y in ys]
            lo = [m - float(np.min(y)) for m, y in zip(mean, ys)]
            hi = [float(np.max(y)) - m for m, y in zip(mean, ys)]
            ax.errorbar(xs, mean, yerr=[lo, hi], marker="o", capsize=3)
            ax.set_xlabel(p)
            ax.set_ylabel(c)
        fig.tight_layout()
        path = outdir / f"scan_{p}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        out.append(path)
    return out


__all__ = ["Scan", "ScanResult", "from_dict", "load", "run_one", "run_scan"]
