"""What a run file holds, averaged over its averaging window [average_from, t_end]:
the table ``squirmers analyze`` prints and ``squirmers scan`` collects per run.

Columns: the geometric observables every run file records (smallest surface gap, polar
order |<e>|) and, when the run recorded the stress, the rheology of squirmers.analysis
(``analysis.summarize``: H_xy, H_yx, their symmetric and antisymmetric parts and normal
stress differences N1, N2 of the total H and of its three contributions, eta_xy, eta_yx,
phi1, phi2, U*, Omega*), each with ``<name>_err``, the block-average standard error.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import _optional
from .runfile import RunFile

def rheology_record(f: RunFile):
    """The run file's stress observables as a squirmers.stress.RheologyRecord (for
    squirmers.analysis), or None when the run did not record the stress."""
    from .stress import RheologyRecord

    if "observables/stress_pieces" not in f.h5:
        return None
    m = f.frames
    x = f.read("position")
    if "particles/all/image" in f.h5 and "particles/all/box/edges" in f.h5:
        x = x + np.einsum("mnk,mkj->mnj", f.read("image").astype(float), f.read("edges"))
    e = f.read("orientation") if "particles/all/orientation" in f.h5 else np.zeros_like(x)
    return RheologyRecord(scene=f.spec.scene, t=f.time, pieces=f.read("stress_pieces"),
                          U=f.read("velocity"), W=f.read("angular_velocity"),
                          min_gap=f.read("min_gap"), state_t=f.time[:m], positions=x,
                          orientations=e)


def summarize(path: str | Path) -> dict[str, float]:
    """Averages over the frames with t in [average_from, t_end] (all present frames if
    the run stopped before average_from: window_frames = 0 then, and the means are NaN)."""
    from . import analysis

    with RunFile(path) as f:
        spec = f.spec
        t = f.time
        gap = f.read("min_gap")
        polar = np.linalg.norm(f.read("polar_order"), axis=1) if len(t) else np.zeros(0)
        record = rheology_record(f)
    # Frame times are k * frame_interval exactly up to round-off; half an interval of slack.
    window = t >= spec.run.average_from - 0.5 * spec.run.frame_interval
    w = int(window.sum())
    nan = float("nan")
    rheo: dict[str, float] = {}
    if record is not None and w >= 2:
        # Block averages: 8 blocks (analysis' default) when the window has 8 frames or more.
        table = analysis.summarize(record, t_from=float(t[window][0]), n_blocks=min(8, w))
        for k, (mean, err) in table.table().items():
            rheo[k] = mean
            rheo[f"{k}_err"] = err
    return {
        "frames": int(len(t)),
        "t_last": float(t[-1]) if len(t) else nan,
        "window_frames": w,
        "min_gap_mean": float(gap[window].mean()) if w else nan,
        "min_gap_min": float(gap.min()) if len(gap) else nan,
        "polar_order_mean": float(polar[window].mean()) if w else nan,
        "polar_order_std": float(polar[window].std()) if w else nan,
        **rheo,
    }


def describe(path: str | Path) -> str:
    """A plain-text description of the run file: scene, settings, database, elements and
    the summary table."""
    with RunFile(path) as f:
        spec = f.spec
        lines = [f"run file {f.path}"]
        s = spec.scene
        lines.append(f"  scene: N = {s.n}, c = {s.c:g}, Sq = {s.Sq:g}, beta = {s.beta:g}, "
                     f"G_bh = {s.G_bh}, G_bh_shear = {s.G_bh_shear}, J_sh = {s.J_sh}, "
                     f"J_sq = {s.J_sq}, alpha2 = {s.alpha2:g}, seed = {s.seed}, "
                     f"{s.domain}, flow = {s.flow}, {s.hydrodynamics}, {s.integrator} dt = {s.dt:g}")
        r = spec.run
        lines.append(f"  run: t = 0-{r.t_end:g}, averages over {r.average_from:g}-{r.t_end:g}, "
                     f"a frame every {r.frame_interval:g} ({r.frames + 1} frames), restart every "
                     f"{r.restart_every} frame(s)")
        lines.append("  database: " + ", ".join(f"{k} = {v}" for k, v in f.database.items()))
        carried = f.pair_database
        if carried is not None:
            lines.append(f"  pair database (carried): sha256 = {carried['sha256']}, "
                         f"source = {carried['source']}, git_commit = "
                         f"{carried.get('git_commit', '?')}, level = {carried.get('level', '?')}")
        lines.append(f"  elements: {', '.join(f.elements())}")
        restart = f.restart()
        lines.append(f"  frames written: {f.frames} of {r.frames + 1}"
                     + ("" if restart is None else f"; restart state at frame {restart[1]}"))
    summary = summarize(path)
    lines.append("  summary over the averaging window (mean, block-average standard error):")
    for k, v in summary.items():
        if k.endswith("_err"):
            continue
        err = summary.get(f"{k}_err")
        lines.append(f"    {k:22s} {v: .6g}" + ("" if err is None else f"  +- {err:.2g}"))
    return "\n".join(lines)


def plot(path: str | Path, outdir: str | Path) -> list[Path]:
    """Figures of the recorded observables against time (matplotlib, the `plot` extra)."""
    plt = _optional.pyplot("squirmers analyze --figures")

    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    with RunFile(path) as f:
        t = f.time
        series = {"min_gap": f.read("min_gap"),
                  "polar_order": np.linalg.norm(f.read("polar_order"), axis=1),
                  "lees_edwards_offset": f.read("lees_edwards_offset")}
        if "observables/stress_pieces" in f.h5:
            H = f.read("stress_pieces").sum(axis=1)
            series["H_xy"] = H[:, 0, 1]
            series["N1"] = H[:, 0, 0] - H[:, 1, 1]
        avg = f.spec.run.average_from
    out = []
    for name, y in series.items():
        fig, ax = plt.subplots(figsize=(5, 3.2))
        ax.plot(t, y)
        ax.axvline(avg, color="grey", lw=0.8, ls="--")
        ax.set_xlabel("t")
        ax.set_ylabel(name)
        fig.tight_layout()
        p = outdir / f"{Path(path).stem}_{name}.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        out.append(p)
    return out


__all__ = ["describe", "plot", "summarize"]
