"""How well does the Stokesian-dynamics far field of a squirmer (a rigid sphere with intrinsic
velocity V = ((2/3)B1 e, 0, E_s); (F, L, S) = R2B∞·V, hydrodynamics/near_pairs.hpp) reproduce the exact pair result
(the shipped pair database, squirming.md §3) beyond r_lub? For pairs of held squirmers at
centre distance r, random orientations (20 pairs), modes B1 and B2 separately: the largest
error of the force (and torque, stresslet) of the far-field model R2B∞·V relative to the
exact interaction part |F_2B − F_solitary|, without and with the free squirmer's B1 source
dipole u = (B1/3r³)(3(e·r̂)r̂ − e) of the partner added through Faxén's laws (6π u on the
force, (20π/3) sym∇u on the stresslet): the held squirmer's exact far field is that of the
rigid sphere moving at −U_s (what the model has) plus this free-squirmer field.

    python benchmarks/stokesian_squirming_far.py > benchmarks/results/stokesian_squirming_far.txt
"""

from __future__ import annotations

import numpy as np

from squirmers import _core, pairdb

R2, R6 = 1 / np.sqrt(2), 1 / np.sqrt(6)
BASIS = np.zeros((5, 3, 3))
BASIS[0][0, 0], BASIS[0][1, 1] = R2, -R2
BASIS[1][0, 0] = BASIS[1][1, 1] = -R6
BASIS[1][2, 2] = 2 * R6
BASIS[2][0, 1] = BASIS[2][1, 0] = R2
BASIS[3][0, 2] = BASIS[3][2, 0] = R2
BASIS[4][1, 2] = BASIS[4][2, 1] = R2


def dipole_velocity(x, e, B1):
    """The free B1 squirmer's far field (B1/3r³)(3(e·x̂)x̂ − e) (exact outside it)."""
    r = np.linalg.norm(x)
    xh = x / r
    return B1 / (3 * r**3) * (3 * xh.dot(e) * xh - e)


def model(r, d, e1, e2, B1, B2, dipole):
    f = _core.stokesian.far_pair_scalars(r)
    g = np.array(_core.stokesian.pair_grand(f, d))
    iso = np.array(_core.stokesian.isolated())
    g[:11, :11] += iso
    g[11:, 11:] += iso
    v = np.array(_core.stokesian.squirming_velocity(np.ascontiguousarray([e1, e2]), B1, B2))
    out = g @ v
    res = []
    for k, (other_e, sign) in enumerate(((e2, -1.0), (e1, 1.0))):
        F, L = out[11 * k:11 * k + 3].copy(), out[11 * k + 3:11 * k + 6]
        S = np.einsum("p,pij->ij", out[11 * k + 6:11 * k + 11], BASIS)
        if dipole:
            # The partner's free-squirmer potential dipole u(x) (harmonic: Faxén's laws are
            # exact without the ∇² terms): F += 6π u, S += (20π/3) sym∇u, L += 0 (no vorticity).
            x = sign * r * d  # from the partner to this sphere
            F += 6 * np.pi * dipole_velocity(x, other_e, B1)
            h = 1e-5
            grad = np.array([(dipole_velocity(x + h * np.eye(3)[k], other_e, B1)
                              - dipole_velocity(x - h * np.eye(3)[k], other_e, B1)) / (2 * h)
                             for k in range(3)])  # grad[k, i] = d u_i / d x_k
            S = S + 20 * np.pi / 3 * 0.5 * (grad + grad.T)
        res.append((F, L, S))
    return res


def main() -> None:
    db = pairdb.load()
    rng = np.random.default_rng(1)
    cases = [(rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)) for _ in range(20)]
    cases = [tuple(v / np.linalg.norm(v) for v in c) for c in cases]
    print("# benchmarks/stokesian_squirming_far.py; pair database", db.path.name)
    print("# largest relative error of the far-field model over 20 random (d, e1, e2), "
          "relative to the exact interaction |X_2B - X_solitary| (max over both spheres)")
    print(f"{'mode':>4} {'r':>6} {'F':>10} {'F+dipole':>10} {'L':>10} {'S':>10} {'S+dipole':>10}")
    for mode, (B1, B2) in (("B1", (1.0, 0.0)), ("B2", (0.0, 1.0))):
        for r in (2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 14.0, 20.0):
            err = {"F": 0.0, "Fd": 0.0, "L": 0.0, "S": 0.0, "Sd": 0.0}
            for d, e1, e2 in cases:
                exact = db.pair(np.zeros(3), r * d, e1, e2, B1, B2)
                m0 = model(r, d, e1, e2, B1, B2, False)
                m1 = model(r, d, e1, e2, B1, B2, True)
                for k, e in enumerate((e1, e2)):
                    sol_f = 4 * np.pi * B1 * e
                    sol_s = 4 * np.pi * B2 * (np.outer(e, e) - np.eye(3) / 3)
                    dF = np.linalg.norm(exact[k][0] - sol_f)
                    dL = np.linalg.norm(exact[k][1])
                    dS = np.linalg.norm(exact[k][2] - sol_s)
                    err["F"] = max(err["F"], np.linalg.norm(m0[k][0] - exact[k][0]) / dF)
                    err["Fd"] = max(err["Fd"], np.linalg.norm(m1[k][0] - exact[k][0]) / dF)
                    err["L"] = max(err["L"], np.linalg.norm(m0[k][1] - exact[k][1]) / max(dL, 1e-300))
                    err["S"] = max(err["S"], np.linalg.norm(m0[k][2] - exact[k][2]) / dS)
                    err["Sd"] = max(err["Sd"], np.linalg.norm(m1[k][2] - exact[k][2]) / dS)
            print(f"{mode:>4} {r:6.1f} {err['F']:10.3e} {err['Fd']:10.3e} {err['L']:10.3e} "
                  f"{err['S']:10.3e} {err['Sd']:10.3e}")


if __name__ == "__main__":
    main()
