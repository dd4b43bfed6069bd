"""Command line: squirmers <subcommand> (also python -m squirmers). One function each.

    squirmers run SCENE.toml -o RUN.h5 [--database PAIRDB.h5]   run a scene into a run file
    squirmers run --resume RUN.h5 [--dt DT] continue an interrupted run (with the step DT:
                                            after a stop)
    squirmers run SCENE.toml -o RUN.h5 --prepare   write the run file only (for squirmers-run)
    squirmers analyze RUN.h5 [--figures DIR]       summary table (and figures)
    squirmers scan SCAN.toml -o DIR [--workers N | --dask ADDRESS]
    squirmers db [describe [FILE] | build --out FILE ...]   the squirmer pair database
    squirmers selfcheck                     resistance functions against the reference

Exit status: 0 success, 1 the simulation stopped (overlap, non-finite value), 2 bad input.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys


def _selfcheck(args: argparse.Namespace) -> int:
    """Print the 22 exact resistance functions at the §5 separations against the reference."""
    from . import resistance

    ok = True
    for s, row in sorted(resistance.reference_table().items()):
        f = resistance.scalars(s, exact=args.exact)
        print(f"s = {s:g}")
        for name in resistance.SCALAR_NAMES:
            ref, got = row[name], float(f[name])
            # The reference has 7 significant figures; relative 1e-6, absolute 1e-9 below 1e-3.
            err = abs(got - ref)
            good = err <= (1e-6 * abs(ref) if abs(ref) >= 1e-3 else 1e-9)
            ok &= good
            rel = err / abs(ref)
            verdict = "ok" if good else "FAIL"
            print(f"  {name}  {got: .10g}  ref {ref: .7g}  rel.err {rel:.1e}  {verdict}")
    print("selfcheck passed" if ok else "selfcheck FAILED")
    return 0 if ok else 1


def _run(args: argparse.Namespace) -> int:
    from . import driver, runfile, scene_file

    if args.resume:
        if args.scene or args.output or args.database:
            raise ValueError("run --resume RUN.h5 takes no scene, no -o and no --database (the "
                             "run file carries its database)")
        path = args.resume
    else:
        if not args.scene or not args.output:
            raise ValueError("run needs a scene file and -o RUN.h5 (or --resume RUN.h5)")
        if args.dt is not None:
            raise ValueError("run --dt goes with --resume RUN.h5 (a new run takes dt from its "
                             "scene file)")
        spec = scene_file.load(args.scene)
        if args.database:
            spec.database = args.database
        driver.prepare(spec, args.output, overwrite=args.force)
        path = args.output
        if args.prepare:
            print(f"prepared {path}: run it with `squirmers-run {path}` or "
                  f"`squirmers run --resume {path}`")
            return 0
    with runfile.RunFile(path) as f:
        spec = f.spec
        restart = f.restart()
    t_start = 0.0 if restart is None else float(restart[0]["t"])
    progress = None if args.quiet else driver.Progress(spec.run.t_end, t_start)
    frames = driver.execute(path, progress=progress, dt=args.dt)
    print(f"{path}: {frames} frames, t = 0-{spec.run.t_end:g}")
    return 0


def _analyze(args: argparse.Namespace) -> int:
    from . import summary

    print(summary.describe(args.runfile))
    if args.figures:
        for p in summary.plot(args.runfile, args.figures):
            print(f"wrote {p}")
    return 0


def _scan(args: argparse.Namespace) -> int:
    from . import scan

    result = scan.run_scan(scan.load(args.scan), args.output, workers=args.workers,
                           dask=args.dask, plots=not args.no_plots)
    print(f"wrote {result.table} ({len(result.rows)} runs)")
    for p in result.plots:
        print(f"wrote {p}")
    return 0


def _campaign(args: argparse.Namespace) -> int:
    from . import campaign

    results = args.results or str(Path(args.output) / "results")
    if not args.report:
        st = campaign.run_campaign(args.scans, args.output, results, workers=args.workers,
                                   dask=args.dask, rerun=tuple(args.rerun),
                                   retry_stopped=args.retry_stopped, limit=args.limit)
    else:
        st = campaign.status(campaign.collect(args.scans), Path(results))
    print(f"campaign: {len(st['done'])} runs done, {len(st['stopped'])} stopped, "
          f"{len(st['todo'])} to do (results in {results})")
    if args.figures:
        from . import paper_report

        for p in paper_report.write(args.scans, results, args.figures):
            print(f"wrote {p}")
    return 0


def _db(args: argparse.Namespace) -> int:
    """Build or describe the squirmer pair database (squirmers.pairdb)."""
    from . import pairdb

    if not args.args:
        args.args = ["describe"]
    return pairdb.main(args.args)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="squirmers", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("selfcheck",
                       help="two-sphere resistance functions vs Jeffrey & Onishi (1984)")
    p.add_argument("--exact", action="store_true",
                   help="use the reference instead of the fast evaluator")
    p.set_defaults(func=_selfcheck)

    p = sub.add_parser("run", help="run a scene file into a run file, or resume one")
    p.add_argument("scene", nargs="?", help="scene file (TOML)")
    p.add_argument("-o", "--output", help="run file to write (HDF5)")
    p.add_argument("--resume", metavar="RUN.h5", help="continue this run file")
    p.add_argument("--dt", type=float, metavar="DT",
                   help="with --resume: go on with the step DT from the restart state (after a "
                        "stop); the run file's scene.dt becomes DT")
    p.add_argument("--force", action="store_true", help="overwrite an existing run file")
    p.add_argument("--prepare", action="store_true",
                   help="only write the run file (then run it with squirmers-run)")
    p.add_argument("--database", metavar="PAIRDB.h5",
                   help="squirmer pair database to copy into the run file (default: the scene "
                        "file's database key, else the shipped one)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=_run)

    p = sub.add_parser("analyze", help="summary table and figures of a run file")
    p.add_argument("runfile")
    p.add_argument("--figures", metavar="DIR", help="write figures (PNG) into DIR")
    p.set_defaults(func=_analyze)

    p = sub.add_parser("scan", help="run a grid or list of scenes, tabulate and plot")
    p.add_argument("scan", help="scan file (TOML)")
    p.add_argument("-o", "--output", required=True, help="output folder")
    p.add_argument("--workers", type=int, default=None, help="local processes (default: CPUs)")
    p.add_argument("--dask", metavar="ADDRESS", help="Dask scheduler address (tcp://host:port)")
    p.add_argument("--no-plots", action="store_true", help="table only")
    p.set_defaults(func=_scan)

    p = sub.add_parser("campaign", help="run the distinct runs of several scan files, "
                                        "skipping done ones and resuming stopped ones")
    p.add_argument("scans", nargs="+", help="scan files (TOML), e.g. examples/paper/*.toml")
    p.add_argument("-o", "--output", required=True, help="work folder (run files)")
    p.add_argument("--results", help="results folder (default OUTPUT/results)")
    p.add_argument("--workers", type=int, default=None, help="local processes (default: CPUs)")
    p.add_argument("--dask", metavar="ADDRESS", help="Dask scheduler address (tcp://host:port)")
    p.add_argument("--rerun", nargs="*", default=[], metavar="KEY", help="run these again")
    p.add_argument("--retry-stopped", action="store_true", help="run stopped runs again")
    p.add_argument("--limit", type=int, default=None, help="at most this many runs now")
    p.add_argument("--report", action="store_true", help="no runs: status (and --figures)")
    p.add_argument("--figures", metavar="DIR", help="draw the report's figures and tables into DIR")
    p.set_defaults(func=_campaign)

    p = sub.add_parser("db", help="build or describe the squirmer pair database "
                                  "(db describe [FILE], db build --out FILE ...)")
    p.add_argument("args", nargs=argparse.REMAINDER, help="arguments of squirmers.pairdb")
    p.set_defaults(func=_db)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, FileNotFoundError, FileExistsError) as exc:  # bad input
        print(f"squirmers {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:  # squirmers.SimulationError: the run cannot go on
        print(f"squirmers {args.command}: simulation stopped: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
