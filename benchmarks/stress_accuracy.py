"""Speed-accuracy trade of the particle stress: H_xy of 64 inert spheres in shear (c = 0.1,
J_sh = 1e-2, alpha2 = 1000, seed 1), averaged over t = 0...T from the same initial state,
against the fixed step dt (AB4), the adaptive tolerance (dopri5) and the hydrodynamic
interaction cutoff; the error is relative to the finest run of each family; cost is wall
seconds per unit time on this machine (one thread, shared).

    python benchmarks/stress_accuracy.py [--t-end 2] > benchmarks/results/stress_accuracy.txt

The resistance-table resolution is not a knob here: the squirmer pair database (the other
table resolution the paper's runs would depend on) is not available yet.
"""

from __future__ import annotations

import argparse
import math
import time



import squirmers
from squirmers.stress import Rheometer

BASE = dict(n=64, c=0.1, Sq=0.0, J_sh=1e-2, alpha2=1000.0, seed=1, initial_min_gap=0.01,
            hydrodynamics="pairwise")  # as in the committed results
SAMPLE_DT = 0.01  # stress sampled every 0.01 time units in every run


def measure(t_end: float, **kw):
    sc = squirmers.Scene(**{**BASE, **kw})
    rh = Rheometer(sc)
    rh.stress()  # builds the tables before timing
    every = max(1, round(SAMPLE_DT / sc.dt)) if sc.integrator == "ab4" else 1
    t0 = time.time()
    try:
        rec = rh.run(t_end, every)
    except RuntimeError as ex:
        return math.nan, math.nan, math.nan, str(ex)[:80]
    wall = time.time() - t0
    return float(rec.total[:, 0, 1].mean()), wall / t_end, float(rh.min_gap_seen), ""


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=2.0)
    args = ap.parse_args()
    print(f"# python benchmarks/stress_accuracy.py --t-end {args.t_end}")
    print(f"# scene {BASE}, H_xy averaged over t = 0...{args.t_end} (samples every "
          f"{SAMPLE_DT})")
    families = {
        "ab4 dt (all pairs)": [dict(dt=dt) for dt in (8e-3, 4e-3, 2e-3, 1e-3, 5e-4)],
        "dopri5 tol (all pairs)": [dict(integrator="dopri5", dt=SAMPLE_DT, tol=tol)
                                   for tol in (1e-4, 1e-5)],
        "cutoff (ab4 dt = 2e-3)": [dict(dt=2e-3, cutoff=cut)
                                   for cut in (3.0, 4.0, 6.0, math.inf)],
    }
    for name, runs in families.items():
        print(f"\n## {name}\n# setting  H_xy  |error| vs last  wall s per unit time  "
              "min gap  failure")
        res = [(kw, *measure(args.t_end, **kw)) for kw in runs]
        ref = res[-1][1]
        for kw, h, cost, gap, fail in res:
            setting = {k: v for k, v in kw.items() if k in ("dt", "tol", "cutoff")}
            print(f"{setting}  {h:.6f}  {abs(h - ref):.2e}  {cost:.2f}  {gap:.2e}  {fail}",
                  flush=True)



if __name__ == "__main__":
    main()
