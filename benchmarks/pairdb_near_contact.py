"""Below the grid: the database's lubrication form (theory slope, constant matched at
eps_min) against a level-8 BEM solve at eps = 0.005 (bem.MIN_GAP), and against the
alternative of extrapolating with the local slope of the two smallest nodes.

Usage: OMP_NUM_THREADS=1 python benchmarks/pairdb_near_contact.py [FILE]
Writes benchmarks/results/pairdb_near_contact.txt.
"""

import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from squirmers import bem, pairdb

OUT = Path(__file__).resolve().parent / "results" / "pairdb_near_contact.txt"


def main(path=None, eps=0.005, level=8):
    db = pairdb.load(path)
    t = time.time()
    ref = bem.TwoSpheres(2.0 + eps, level=level).squirming_functions()
    wall = time.time() - t
    got = db.functions(2.0 + eps)
    x = np.log(db.eps[:2])
    local = db.values[0] + (db.values[1] - db.values[0]) / (x[1] - x[0]) * (np.log(eps) - x[0])
    cpu = subprocess.run("lscpu | grep 'Model name'", shell=True, capture_output=True,
                         text=True).stdout.strip()
    w = [f"# pair database below its grid (benchmarks/pairdb_near_contact.py), file {db.path}",
         f"# machine: {platform.machine()}, 2 cores, {cpu}; OMP_NUM_THREADS=1",
         f"# BEM level {level} at eps = {eps} ({wall:.0f} s) vs database (level "
         f"{db.attrs['level']}, eps_min = {db.eps[0]:.4g}); errors |ΔX| / max(|X|, 1)",
         "# BEM slope: -dX/d ln eps between eps_min (database node) and eps (level 8)",
         "  name        BEM L8    database   err(theory a)  err(local slope)  a(theory)"
         "  BEM slope"]
    for j, n in enumerate(pairdb.NAMES):
        s = scale = max(abs(ref[n]), 1.0)
        slope = -(ref[n] - db.values[0, j]) / (np.log(eps) - x[0])
        w.append(f"  {n:6s}  {ref[n]:10.5g}  {got[n]:10.5g}  {abs(got[n] - ref[n]) / s:12.2e}"
                 f"  {abs(local[j] - ref[n]) / scale:14.2e}  {db.lubrication[j]:9.4f}"
                 f"  {slope:9.4f}")
    OUT.write_text("\n".join(w) + "\n")
    print("\n".join(w))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
