"""The extension scene set's table and figures (issue 18; docs/extension.md), from the
committed results files only.

    squirmers campaign examples/extension/*.toml -o WORK --results docs/extension/results
    python benchmarks/extension_report.py [--results docs/extension/results]
                                          [--out docs/extension/report.md]
                                          [--figures docs/figures/extension]

For each scene (the points of examples/extension/*.toml, seeds pooled): eta_E/4mu and
eta_2/2mu (mean over seeds, standard error over seeds, or the block-average error of one
seed), the normal stress differences H_xx - H_yy and H_zz - H_yy of the squirming and
bottom-heaviness parts, the polar order, <e_i^2> from the orientation distributions, and
two references: the dilute (O(c)) value of isolated squirmers aligned with -g,
1 + 2.5c + (3c/4) B2 [(ee)_xx - (ee)_yy] (docs/extension.md), the same with the measured
<e_x^2> - <e_y^2>, and for inert spheres Batchelor & Green's (1972) 1 + 2.5c + 7.6c^2."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from squirmers import analysis, campaign, scene_file

HERE = Path(__file__).resolve().parent.parent
AXES = {(-1.0, 0.0, 0.0): "-x (stretching)", (0.0, -1.0, 0.0): "-y (compressing)",
        (0.0, 0.0, -1.0): "-z (neutral)"}


def scene_of(result: dict):
    """A result's scene (squirmers.Scene), read from its scene file text."""
    return scene_file.loads(result["scene_file"]).scene


def order_key(result: dict) -> tuple:
    """Table order: planar extension before the mixed flow; inert spheres (by c), free
    squirmers (by beta), then bottom-heavy ones by G_bh and gravity axis."""
    point = result["points"][0]
    mixed = scene_of(result).flow == "mixed"
    if point.get("Sq") == 0.0:
        return (mixed, 0, point.get("c", 0.1), 0)
    if "G_bh" in point:
        return (mixed, 2, point["G_bh"], list(AXES).index(tuple(point["gravity"])))
    return (mixed, 1, -point["beta"], 0)


def scene_label(result: dict) -> str:
    point = result["points"][0]
    sc = scene_of(result)
    prefix = f"mixed chi = {sc.flow_parameter:g}: " if sc.flow == "mixed" else ""
    if point.get("Sq") == 0.0:
        return prefix + f"inert spheres, c = {point.get('c', 0.1):g}"
    if "G_bh" in point:
        return prefix + f"G_bh = {point['G_bh']:g}, g along {AXES[tuple(point['gravity'])]}"
    return prefix + f"beta = {point['beta']:+g}, no gravity torque"


def mean_square_component(edges, density) -> float:
    """<cos^2 theta> from p'(theta) (isotropy = 1, analysis.orientation_distribution): each
    bin's probability (cos lo - cos hi)/2 p' times the bin's mean of cos^2 over the sphere,
    (c_lo^3 - c_hi^3) / (3 (c_lo - c_hi)), exact for a density uniform within each bin."""
    c = np.cos(np.asarray(edges, dtype=float))
    p = np.asarray(density, dtype=float) * (c[:-1] - c[1:]) / 2
    return float(np.sum(p * (c[:-1] ** 3 - c[1:] ** 3) / (3 * (c[:-1] - c[1:]))) / np.sum(p))


def pooled(values, errors):
    """Mean over seeds and its error: the larger of the standard error over seeds and the
    error the seeds' own block averages imply for the mean, sqrt(sum err_k^2)/n (with two
    seeds the spread alone can come out near zero by chance); one seed: its block error."""
    v = np.asarray(values, dtype=float)
    e = np.asarray(errors, dtype=float)
    within = float(np.sqrt(np.sum(e**2)) / len(v))
    if len(v) >= 2:
        return float(v.mean()), max(float(v.std(ddof=1) / math.sqrt(len(v))), within)
    return float(v[0]), within


def rows(results):
    scenes: dict[str, list[dict]] = {}
    for r in results:
        scenes.setdefault(scene_label(r), []).append(r)
    out = []
    for label, rs in sorted(scenes.items(), key=lambda kv: order_key(kv[1][0])):
        s0 = rs[0]
        sc = scene_of(s0)
        c, Sq, beta = sc.c, sc.Sq, sc.beta
        B2 = 1.5 * Sq * beta
        row = {"scene": label, "seeds": len(rs), "c": c, "B2": B2,
               "cpu_min": float(np.mean([r["cpu_seconds"] for r in rs])) / 60}
        for key in ("eta_E", "eta_2", "polar_order_mean"):
            row[key] = pooled([r["summary"][key] for r in rs],
                              [r["summary"].get(f"{key}_err", 0.0) for r in rs])
        for part in ("squirming", "bottom_heaviness", "shearing"):
            row[f"N1_{part}"] = pooled([r["summary"][f"H_N1[{part}]"] for r in rs],
                                       [r["summary"][f"H_N1[{part}]_err"] for r in rs])
        ex2 = np.mean([mean_square_component(r["ptheta_x_edges"], r["ptheta_x"]) for r in rs])
        ey2 = np.mean([mean_square_component(r["ptheta_y_edges"], r["ptheta_y"]) for r in rs])
        ez2 = np.mean([mean_square_component(r["ptheta_z_edges"], r["ptheta_z"]) for r in rs])
        row["ee"] = (ex2, ey2, ez2)
        point = s0["points"][0]
        dilute = 1 + 2.5 * c
        if "G_bh" in point:
            e = -np.asarray(point["gravity"], dtype=float)
            aligned_E = dilute + 0.75 * c * B2 * (e[0] ** 2 - e[1] ** 2)
            aligned_2 = dilute + 1.5 * c * B2 * (e[2] ** 2 - e[1] ** 2)
        else:
            aligned_E = aligned_2 = dilute
        row["dilute_aligned"] = (aligned_E, aligned_2)
        sq = B2 if Sq > 0 else 0.0
        row["dilute_measured"] = (dilute + 0.75 * c * sq * (ex2 - ey2),
                                  dilute + 1.5 * c * sq * (ez2 - ey2))
        mixed = sc.flow == "mixed"
        row["bg"] = 1 + 2.5 * c + 7.6 * c * c if Sq == 0 and not mixed else None
        out.append(row)
    return out


def fmt(est):
    m, e = est
    return f"{m:.3f} ± {e:.3f}" if e > 0 else f"{m:.3f}"


def write_table(rs, path: Path, results_dir: Path) -> str:
    lines = [
        "# Extension scene set: the table (generated)",
        "",
        f"Generated by `python benchmarks/extension_report.py` from the {sum(r['seeds'] for r in rs)} "
        f"results files in `{results_dir.relative_to(HERE)}` (scenes: examples/extension/*.toml; "
        "N = 64, c = 0.1 unless stated, Sq = 1, J_sh = 1e-2, Stokesian dynamics, t = 0–10 averaged over "
        "t = 4–10). Errors: the larger of the standard error over the seeds and the error "
        "their own block averages imply for the mean (one seed: its block-average error). Viscosities over their Newtonian values: η_E/4μ and η_2/2μ, in "
        "the principal axes of the strain rate per unit stretching rate (the mixed flow's "
        "(x ± y)/√2 and (1 + χ)/2; its ⟨e_i²⟩ are still along x, y, z).",
        "",
        "| scene | seeds | η_E/4μ | dilute, aligned with −ĝ | dilute, measured ⟨e_x²⟩−⟨e_y²⟩ "
        "| η_2/2μ | dilute, aligned | polar order | ⟨e_x²⟩, ⟨e_y²⟩, ⟨e_z²⟩ | H_xx−H_yy shearing "
        "| … squirming | … bottom-heaviness | CPU min/run |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rs:
        ee = ", ".join(f"{v:.2f}" for v in r["ee"])
        ref = f"{r['dilute_aligned'][0]:.3f}" + (f" (B–G O(c²): {r['bg']:.3f})" if r["bg"] else "")
        lines.append(
            f"| {r['scene']} | {r['seeds']} | {fmt(r['eta_E'])} | {ref} | "
            f"{r['dilute_measured'][0]:.3f} | {fmt(r['eta_2'])} | {r['dilute_aligned'][1]:.3f} | "
            f"{fmt(r['polar_order_mean'])} | {ee} | {fmt(r['N1_shearing'])} | {fmt(r['N1_squirming'])} | "
            f"{fmt(r['N1_bottom_heaviness'])} | {r['cpu_min']:.1f} |")
    text = "\n".join(lines) + "\n"
    path.write_text(text)
    return text


def draw(rs, results, outdir: Path) -> list[Path]:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    outdir.mkdir(parents=True, exist_ok=True)
    paths = []
    fig, ax = plt.subplots(figsize=(9, 4.5))
    y = np.arange(len(rs))
    ax.errorbar([r["eta_E"][0] for r in rs], y, xerr=[r["eta_E"][1] for r in rs], fmt="o",
                label="suspension (this code)")
    ax.plot([r["dilute_aligned"][0] for r in rs], y, "k|", ms=14, label="dilute, aligned with -g")
    ax.plot([r["dilute_measured"][0] for r in rs], y, "rx", label="dilute, measured alignment")
    bg = [(r["bg"], k) for k, r in enumerate(rs) if r["bg"]]
    ax.plot([b for b, _ in bg], [k for _, k in bg], "gD", mfc="none",
            label="Batchelor & Green 1 + 2.5c + 7.6c^2")
    ax.set_yticks(y, [r["scene"] for r in rs])
    ax.invert_yaxis()
    ax.set_xlabel("eta_E / 4 mu  (N = 64, c = 0.1 unless stated; the mixed flow in its principal axes)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    p = outdir / "eta_E.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
    for r in results:
        point = r["points"][0]
        if (point.get("G_bh") != 10.0 and point.get("beta") != 5.0) or scene_of(r).flow == "mixed":
            continue
        for ax, name in zip(axs, "xyz"):
            e = np.asarray(r[f"ptheta_{name}_edges"])
            ax.plot(np.degrees(0.5 * (e[1:] + e[:-1])), r[f"ptheta_{name}"],
                    label=scene_label(r) + f" (seed {scene_of(r).seed})")
    for ax, name in zip(axs, "xyz"):
        ax.set_xlabel(f"theta_{name} (deg) from +{name}")
        ax.set_yscale("log")
    axs[0].set_ylabel("p'(theta) (isotropy = 1)")
    axs[0].legend(fontsize=6)
    fig.tight_layout()
    p = outdir / "orientation.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default=str(HERE / "docs/extension/results"))
    ap.add_argument("--out", default=str(HERE / "docs/extension/report.md"))
    ap.add_argument("--figures", default=str(HERE / "docs/figures/extension"))
    a = ap.parse_args(argv)
    results = campaign.load_results(a.results)
    if not results:
        print("no results")
        return 1
    rs = rows(results)
    print(write_table(rs, Path(a.out), Path(a.results).resolve()))
    for p in draw(rs, results, Path(a.figures)):
        print("figure", p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
