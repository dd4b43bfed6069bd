"""box: the Lees-Edwards minimum image against a numpy reference, and the cell list
against the brute-force search."""

import numpy as np
import pytest

from squirmers.box import NO_CUTOFF, Domain, Lattice, find_pairs


def reference_min_image(d, L, delta):
    """numpy version of model.md §4: nearest layer in y, then x (shifted by delta), z."""
    d = d.copy()
    ny = np.round(d[:, 1] / L)
    d[:, 1] -= ny * L
    d[:, 0] -= ny * delta
    d[:, 0] -= np.round(d[:, 0] / L) * L
    d[:, 2] -= np.round(d[:, 2] / L) * L
    return d


def test_find_pairs_matches_reference_and_brute_force():
    rng = np.random.default_rng(1)
    L, delta = 12.0, 4.1
    x = rng.uniform(-L, 2 * L, size=(300, 3))
    lat = Domain.lees_edwards(L, 1.0).lattice(delta)
    i, j, rij, r = find_pairs(lat, x, NO_CUTOFF)
    assert len(i) == 300 * 299 // 2
    # Same formula in numpy: agreement to round-off of |x| <= 3L.
    ref = reference_min_image(x[j] - x[i], L, delta)
    np.testing.assert_allclose(rij, ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r, np.linalg.norm(ref, axis=1), rtol=0, atol=1e-12)
    for cutoff in (2.5, 4.0):
        fast = find_pairs(lat, x, cutoff)
        slow = find_pairs(lat, x, cutoff, brute=True)
        for a, b in zip(fast, slow):
            np.testing.assert_array_equal(a, b)
        keep = r < cutoff
        assert len(fast[0]) == keep.sum()


def test_offset_and_bad_cutoff():
    dom = Domain.lees_edwards(10.0, 1.0)
    assert dom.offset(0.35) == pytest.approx(3.5, abs=1e-14)
    with pytest.raises(ValueError, match="cutoff"):
        find_pairs(dom.lattice(0.0), np.zeros((2, 3)) + [[0, 0, 0], [3, 0, 0]], 6.0)
    with pytest.raises(ValueError, match="shape"):
        find_pairs(dom.lattice(0.0), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="right-handed"):
        Lattice.triclinic(np.array([[1.0, 0.5, 0], [0, -1, 0], [0, 0, 1]]))
    lat = Lattice.lees_edwards(10.0, 3.0)
    np.testing.assert_allclose(lat.rows @ lat.reciprocal.T, 2 * np.pi * np.eye(3), atol=1e-13)
