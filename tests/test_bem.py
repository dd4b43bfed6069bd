"""squirmers.bem: exact single-sphere results, two-sphere resistance functions, squirming.

Tolerances are the discretisation errors measured at the level used
(benchmarks/results/bem_convergence.txt and bem_two_sphere.txt) with a margin of about 3;
the mistakes these tests catch are O(1) (a sign, the 40 % velocity term of the stresslet,
a normalisation).
"""

import numpy as np
import pytest

from squirmers import bem

PI = np.pi


@pytest.fixture(scope="module")
def one():
    # Level 2: 162 nodes, 486 unknowns.
    return bem.OneSphere(level=2, centre=(0.3, -0.2, 0.1))


def rel(a, b):
    return np.linalg.norm(np.asarray(a) - np.asarray(b)) / np.linalg.norm(b)


def test_translation_rotation_strain(one):
    U, W = np.array([1.0, 0.5, -0.3]), np.array([0.2, 1.0, 0.4])
    # Rigid translation is reproduced to the quadrature error (2.5e-9 measured).
    assert rel(one.solve(one.rigid_velocity(0, U=U)).force, -6 * PI * U) < 1e-8
    # Level 2: 3.7e-4 measured for rotation and strain.
    assert rel(one.solve(one.rigid_velocity(0, Omega=W)).torque, -8 * PI * W) < 1.2e-3
    E = np.array([[1.0, 0.3, 0.0], [0.3, -0.4, 0.2], [0.0, 0.2, -0.6]])
    r = one.solve(one.linear_velocity(0, -E))  # sphere held fixed in the strain E
    assert rel(r.stresslet, 20 * PI / 3 * E) < 1.2e-3


def test_held_squirmer_force_torque_and_stresslet_split(one):
    e = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    r = one.solve(one.squirmer_slip(0, e, B1=1.0, B2=0.0))
    assert rel(r.force, 4 * PI * e) < 1.5e-5  # measured 4.3e-6
    assert np.linalg.norm(r.torque) < 1e-6  # zero by symmetry; 1e-8 measured
    B2 = 2.0
    r = one.solve(one.squirmer_slip(0, e, B1=0.0, B2=B2))
    Q = np.outer(e, e) - np.eye(3) / 3
    scale = np.linalg.norm(4 * PI * B2 * Q)
    # Total 4πB2 E; traction part 12π/5, velocity part 8π/5 (model.md §2); 3.8e-4 measured.
    assert np.linalg.norm(r.stresslet - 4 * PI * B2 * Q) / scale < 1.2e-3
    assert np.linalg.norm(r.stresslet_traction - 12 * PI / 5 * B2 * Q) / scale < 3e-4
    assert np.linalg.norm(r.stresslet_velocity - 8 * PI / 5 * B2 * Q) / scale < 9e-4


# resistance.md §5, s = 4.
REF_S4 = dict(
    XA11=1.16947, XA12=-0.4272119, YA11=1.043303, YA12=-0.2044769, YB11=-0.02033142,
    YB12=0.09815228, XC11=1.000296, XC12=-0.0156307, YC11=1.004226, YC12=0.008458023,
    XG11=0.1100275, XG12=-0.2553918, YG11=0.00356419, YG12=-0.008485503,
    YH11=-0.0003312398, YH12=0.01970061, XM11=1.020603, XM12=0.07424879, YM11=1.002536,
    YM12=-0.03135616, ZM11=1.00005, ZM12=-0.001953046,
)


@pytest.fixture(scope="module")
def pair4():
    # s = 4, level 4 (642 nodes per sphere), an oblique line of centres.
    return bem.TwoSpheres(4.0, level=4, direction=(1.0, -2.0, 0.5), centre1=(0.2, 0.0, -1.0))


def test_resistance_functions_at_s4(pair4):
    r = pair4.resistance()
    assert list(r) == list(bem.RESISTANCE_NAMES)
    for name, ref in REF_S4.items():
        # Level 4 at s = 4: measured relative error <= 1e-4 above 1e-2, absolute <= 1e-6
        # below (bem_two_sphere.txt); the table has 7 digits. Bounds x3-5.
        assert r[name] == pytest.approx(ref, rel=5e-4, abs=5e-6), name


def test_squirming_reduction_to_the_22_functions(pair4):
    # squirming.md §1/§4: the 22 pair functions (five solves: e = d, e = t; E of the dd, d-perp
    # and perp-perp types) reconstruct F, L, S for any orientation. Exact in the continuum
    # (axial symmetry about d); the mesh is not axisymmetric, so equality holds to the
    # discretisation error (measured 1.3e-7 of the solitary scale 4π at level 4, s = 4);
    # bound 1e-6 of 4π.
    f = pair4.squirming_functions()
    assert list(f) == list(bem.SQUIRMING_NAMES)
    d = pair4.d
    rng = np.random.default_rng(7)
    e = rng.normal(size=3)
    e /= np.linalg.norm(e)
    c0, Pe = e @ d, e - (e @ d) * d
    Q = np.outer(d, d) - np.eye(3) / 3
    E = np.outer(e, e) - np.eye(3) / 3
    Edd, Edp = c0**2 - 1 / 3, c0 * Pe
    P = np.eye(3) - np.outer(d, d)
    Epp = P @ E @ P + 0.5 * Edd * P
    B1, B2 = 0.7, -1.3
    direct = pair4.squirming(e, B1=B1, B2=B2)
    tol = 1e-6 * 4 * PI * max(abs(B1), abs(B2))
    for a, k in ((0, "1"), (1, "2")):
        F = B1 * (f["XF1_" + k] * c0 * d + f["YF1_" + k] * Pe) + B2 * (
            f["XF2_" + k] * Edd * d + f["YF2_" + k] * Edp)
        L = B1 * f["YL1_" + k] * np.cross(d, e) + B2 * f["YL2_" + k] * np.cross(d, Edp)
        S = B1 * (f["XS1_" + k] * c0 * Q + f["YS1_" + k] * (np.outer(d, Pe) + np.outer(Pe, d)))
        sym_dp = np.outer(d, Edp) + np.outer(Edp, d)
        S += B2 * (f["XS2_" + k] * 1.5 * Edd * Q + f["YS2_" + k] * sym_dp + f["ZS2_" + k] * Epp)
        assert np.linalg.norm(direct[a].force - F) < tol
        assert np.linalg.norm(direct[a].torque - L) < tol
        assert np.linalg.norm(direct[a].stresslet - S) < tol
    # The mode-2 slip of squirmer_slip is mode2_slip(ee - I/3) (to rounding).
    assert np.allclose(pair4.squirmer_slip(0, e, 0.0, 1.0), pair4.mode2_slip(0, E), atol=1e-14)


def test_stimson_jeffery_pair_moving_together(pair4):
    # Both spheres translating along d with U: F = -6π (XA11 + XA12) U on each.
    u1 = pair4.rigid_velocity(0, U=pair4.d)
    u2 = pair4.rigid_velocity(1, U=pair4.d)
    r1, r2 = pair4.solve(u1, u2)
    drag = -(r1.force @ pair4.d) / (6 * PI)
    assert drag == pytest.approx(REF_S4["XA11"] + REF_S4["XA12"], rel=5e-4)
    assert r2.force @ pair4.d == pytest.approx(r1.force @ pair4.d, rel=1e-10)


def test_coarse_mesh_refused_with_the_level_needed():
    need = bem.required_level(0.01)
    with pytest.raises(ValueError, match=f"level >= {need}"):
        bem.TwoSpheres(2.01, level=need - 1)
    with pytest.raises(ValueError, match="gap"):
        bem.TwoSpheres(2.0)
    with pytest.raises(ValueError):
        bem.OneSphere(level=0)


def test_bad_velocity_shape(one):
    with pytest.raises(ValueError, match="shape"):
        one.solve(np.zeros((5, 3)))


def _stimson_jeffery(s):
    """Exact λ = drag/(6πμaU) of two equal spheres moving together along their line of
    centres (Stimson & Jeffery 1926, bispherical series; s = 2 cosh α)."""
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 30
    a = mpmath.acosh(mpmath.mpf(s) / 2)
    tot = mpmath.mpf(0)
    for n in range(1, 400):
        num = 4 * mpmath.sinh((n + 0.5) * a) ** 2 - (2 * n + 1) ** 2 * mpmath.sinh(a) ** 2
        den = 2 * mpmath.sinh((2 * n + 1) * a) + (2 * n + 1) * mpmath.sinh(2 * a)
        tot += mpmath.mpf(n * (n + 1)) / ((2 * n - 1) * (2 * n + 3)) * (1 - num / den)
    return float(4 * mpmath.sinh(a) / 3 * tot)


def test_stimson_jeffery_near_contact_against_the_exact_series():
    # s = 2.1 (gap 0.1) at its required level 4: the pair moving together along d. The
    # series converges geometrically (terms < 1e-25 after n = 103 at s = 2.1; 400 are
    # summed). BEM measured 5.2e-7 relative at level 4 (1.4e-7 at level 6,
    # bem_stimson_jeffery.txt); bound 3e-6.
    p = bem.TwoSpheres(2.1, level=bem.required_level(0.1))
    r1, _ = p.solve(p.rigid_velocity(0, U=p.d), p.rigid_velocity(1, U=p.d))
    assert -(r1.force @ p.d) / (6 * PI) == pytest.approx(_stimson_jeffery(2.1), rel=3e-6)
