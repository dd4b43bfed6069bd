"""Below the grid: the database's lubrication form (local slope of the two smallest nodes,
constant matched at eps_min) against a level-8 BEM solve at eps = 0.005 (bem.MIN_GAP), and
against the alternative of the squirming.md §2 limit slope (pairdb.LUBRICATION).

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
    # Level-8 values at eps = 0.01 from the bem area's run (results/bem_squirming.txt).
    lines = (OUT.parent / "bem_squirming.txt").read_text().splitlines()
    head = next(ln for ln in lines if ln.strip().startswith("name")).split()[1:]
    col = head.index("e=0.01,L8") + 1
    l8 = {p[0]: float(p[col]) for p in map(str.split, lines) if p and p[0] in pairdb.NAMES
          and len(p) == len(head) + 1}
    theory = np.array([pairdb.LUBRICATION[n] for n in pairdb.NAMES])
    limit = db.values[0] + theory * (x[0] - np.log(eps))
    cpu = subprocess.run("lscpu | grep 'Model name'", shell=True, capture_output=True,
                         text=True).stdout.strip()
    w = [f"# pair database below its grid (benchmarks/pairdb_near_contact.py), file {db.path}",
         f"# machine: {platform.machine()}, 2 cores, {cpu}; OMP_NUM_THREADS=1",
         f"# BEM level {level} at eps = {eps} ({wall:.0f} s) vs database (level "
         f"{db.attrs['level']}, eps_min = {db.eps[0]:.4g}); errors |ΔX| / max(|X|, 1)",
         "# L8 slope: -dX/d ln eps of the level-8 BEM between 0.01 (bem_squirming.txt) and eps",
         "  name        BEM L8    database  err(database)  err(limit slope)  a(limit)"
         "  a(local)   L8 slope"]
    for j, n in enumerate(pairdb.NAMES):
        scale = max(abs(ref[n]), 1.0)
        slope = -(ref[n] - l8[n]) / np.log(eps / 0.01)
        w.append(f"  {n:6s}  {ref[n]:10.5g}  {got[n]:10.5g}  {abs(got[n] - ref[n]) / scale:12.2e}"
                 f"  {abs(limit[j] - ref[n]) / scale:14.2e}  {theory[j]:9.4f}"
                 f"  {db.lubrication[j]:9.4f}  {slope:9.4f}")
    OUT.write_text("\n".join(w) + "\n")
    print("\n".join(w))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
