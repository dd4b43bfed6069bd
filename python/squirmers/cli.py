"""Command line: python -m squirmers <subcommand>. Each subcommand is one small function."""

from __future__ import annotations

import argparse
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="squirmers", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("selfcheck",
                       help="two-sphere resistance functions vs Jeffrey & Onishi (1984)")
    p.add_argument("--exact", action="store_true",
                   help="use the reference instead of the fast evaluator")
    p.set_defaults(func=_selfcheck)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
