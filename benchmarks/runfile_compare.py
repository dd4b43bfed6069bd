"""Compare two run files dataset by dataset and attribute by attribute, exactly.

    python benchmarks/runfile_compare.py A.h5 B.h5

Prints every dataset whose values differ (max |difference| and max |value|), every differing
attribute, and what only one file holds; the pair database copy (/parameters/pairdb) is
compared by its SHA-256 attribute alone. Exits 1 when anything differs. The HDF5 bytes
themselves may differ (object creation order), so a byte compare is not the test.
"""
import sys

import h5py
import numpy as np


def _walk(group, prefix=""):
    """{path: value} of the datasets and {path@name: value} of the attributes below group."""
    data = {}
    attrs = {f"{prefix or '/'}@{k}": v for k, v in group.attrs.items()}
    for key, item in group.items():
        path = f"{prefix}/{key}"
        if isinstance(item, h5py.Group):
            if path == "/parameters/pairdb":
                attrs[f"{path}@sha256"] = item.attrs["sha256"]
                continue
            d, a = _walk(item, path)
            data.update(d)
            attrs.update(a)
        else:
            data[path] = item[()]
            attrs.update({f"{path}@{k}": v for k, v in item.attrs.items()})
    return data, attrs


def compare(path_a, path_b):
    """Lines describing each difference between the two run files (empty: identical)."""
    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        (da, aa), (db, ab) = _walk(fa), _walk(fb)
    lines = [f"only in one: {k}" for k in sorted(set(da) ^ set(db)) + sorted(set(aa) ^ set(ab))]
    for key in sorted(set(da) & set(db)):
        x, y = np.asarray(da[key]), np.asarray(db[key])
        if x.shape != y.shape:
            lines.append(f"shape {key}: {x.shape} vs {y.shape}")
        elif x.dtype.kind == "f" and not np.array_equal(x, y, equal_nan=True):
            lines.append(f"values {key}: max|d| = {np.max(np.abs(x - y)):.3e} "
                         f"(max|x| = {np.max(np.abs(x)):.3e})")
        elif x.dtype.kind != "f" and not np.array_equal(x, y):
            lines.append(f"values {key}")
    for key in sorted(set(aa) & set(ab)):
        if not np.array_equal(np.asarray(aa[key]), np.asarray(ab[key])):
            lines.append(f"attribute {key}: {str(aa[key])[:60]} vs {str(ab[key])[:60]}")
    return lines


if __name__ == "__main__":
    diff = compare(*sys.argv[1:3])
    print("\n".join(diff) if diff else f"identical: {sys.argv[1]} {sys.argv[2]}")
    sys.exit(1 if diff else 0)
