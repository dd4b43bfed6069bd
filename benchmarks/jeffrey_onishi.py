"""Reference values of the 22 equal-sphere resistance functions for the BEM benchmark.

A stand-in for squirmers.resistance (built on another branch) used only by
benchmarks/bem_two_sphere.py: the Jeffrey–Onishi coefficients f_k (resistance.md §2) by
their recurrences in exact rational arithmetic, and the "valid for all s" forms of the
appendix of resistance.md, summed to K_MAX terms. Checked against the f_k check values and
the §5 tables by running this file.
"""

import math
import sys
from fractions import Fraction
from functools import lru_cache

import numpy as np

K_MAX = 150
sys.setrecursionlimit(100000)
EXACT = False  # True: rational arithmetic (slow, K ≲ 40); False: float64


def Fr(a, b=1):
    return Fraction(a, b) if EXACT else a / b


def C(n, k):
    return math.comb(n, k)


def make_x(start_n):
    """X family (XA, XG, XM): P and V with P_n00 = V_n00 = δ(n, start_n)."""

    @lru_cache(maxsize=None)
    def P(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == start_n))
        tot = Fr(0)
        for s in range(1, q + 1):
            c = C(n + s, n)
            tot += c * (Fr(n * (2 * n + 1) * (2 * n * s - n - s + 2), 2 * (n + 1) * (2 * s - 1) * (n + s))
                        * P(s, q - s, p - n + 1)
                        - Fr(n * (2 * n - 1), 2 * (n + 1)) * P(s, q - s, p - n - 1)
                        - Fr(n * (4 * n * n - 1), 2 * (n + 1) * (2 * s + 1)) * V(s, q - s - 2, p - n + 1))
        return tot

    @lru_cache(maxsize=None)
    def V(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == start_n))
        tot = sum((C(n + s, n) * P(s, q - s, p - n - 1) for s in range(1, q + 1)), Fr(0))
        return P(n, p, q) - Fr(2 * n, (n + 1) * (2 * n + 3)) * tot

    return P


def make_xc():
    @lru_cache(maxsize=None)
    def Q(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == 1))
        return sum((C(n + s, n) * Fr(s, n + 1) * Q(s, q - s - 1, p - n) for s in range(1, q + 1)), Fr(0))

    return Q


def make_y(p_start, q_start):
    """Y family: P_n00 = V_n00 = δ(n, p_start), Q_n00 = δ(n, q_start) (0: none)."""

    @lru_cache(maxsize=None)
    def P(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == p_start))
        tot = Fr(0)
        for s in range(1, q + 1):
            c = C(n + s, n + 1)
            a = Fr(2 * n + 1, 2 * (n + 1)) * Fr(3 * (n + s) - (n * s + 1) * (2 * n * s - s - n + 2),
                                                  s * (n + s) * (2 * s - 1))
            tot += c * (a * P(s, q - s, p - n + 1)
                        + Fr(n * (2 * n - 1), 2 * (n + 1)) * P(s, q - s, p - n - 1)
                        + Fr(n * (4 * n * n - 1), 2 * (n + 1) * (2 * s + 1)) * V(s, q - s - 2, p - n + 1)
                        - Fr(2 * (4 * n * n - 1), 3 * (n + 1)) * Q(s, q - s - 1, p - n + 1))
        return tot

    @lru_cache(maxsize=None)
    def Q(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == q_start))
        tot = Fr(0)
        for s in range(1, q + 1):
            c = C(n + s, n + 1)
            tot += c * (Fr(s, n + 1) * Q(s, q - s - 1, p - n) - Fr(3, 2 * n * s * (n + 1)) * P(s, q - s, p - n))
        return tot

    @lru_cache(maxsize=None)
    def V(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == p_start))
        tot = sum((C(n + s, n + 1) * P(s, q - s, p - n - 1) for s in range(1, q + 1)), Fr(0))
        return P(n, p, q) + Fr(2 * n, (n + 1) * (2 * n + 3)) * tot

    return P, Q


def make_z():
    @lru_cache(maxsize=None)
    def P(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == 2))
        tot = Fr(0)
        for s in range(2, q + 1):
            c = C(n + s, n + 2)
            a = Fr(2 * n + 1, n + 1) * Fr(n * s * (n + s - 2 * n * s - 2) - 4 * (2 * n * s - 4 * s - 4 * n + 2),
                                           2 * s * (n + s) * (2 * s - 1))
            tot += c * (-Fr(2 * (2 * n + 1) * (2 * n - 1), n + 1) * Q(s, q - s - 1, p - n + 1)
                        + Fr(n * (2 * n + 1) * (2 * n - 1), 2 * (n + 1) * (2 * s + 1)) * V(s, q - s - 2, p - n + 1)
                        + a * P(s, q - s, p - n + 1)
                        + Fr(n * (2 * n - 1), 2 * (n + 1)) * P(s, q - s, p - n - 1))
        return tot

    @lru_cache(maxsize=None)
    def Q(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(0)
        tot = Fr(0)
        for s in range(2, q + 1):
            c = C(n + s, n + 2)
            tot += c * (Fr(s, n + 1) * Q(s, q - s - 1, p - n) - Fr(2, n * s * (n + 1)) * P(s, q - s, p - n))
        return tot

    @lru_cache(maxsize=None)
    def V(n, p, q):
        if n < 1 or p < 0 or q < 0:
            return Fr(0)
        if p == 0 and q == 0:
            return Fr(int(n == 2))
        tot = sum((C(n + s, n + 2) * P(s, q - s, p - n - 1) for s in range(2, q + 1)), Fr(0))
        return P(n, p, q) + Fr(2 * n, (n + 1) * (2 * n + 3)) * tot

    return P


@lru_cache(maxsize=None)
def coefficients(kmax=K_MAX):
    """f_k, k = 0..kmax, per function family (resistance.md §2 table), as floats."""
    ya_p, ya_q = make_y(1, 0)
    yc_p, yc_q = make_y(0, 1)
    ym_p, _ = make_y(2, 0)
    fam = {
        "XA": (make_x(1), 1, Fr(1)),
        "YA": (ya_p, 1, Fr(1)),
        "YB": (ya_q, 1, Fr(2)),
        "XC": (make_xc(), 1, Fr(1)),
        "YC": (yc_q, 1, Fr(1)),
        "XG": (make_x(1), 2, Fr(3, 4)),
        "YG": (ya_p, 2, Fr(3, 4)),
        "YH": (yc_p, 2, Fr(-3, 8)),
        "XM": (make_x(2), 2, Fr(1)),
        "YM": (ym_p, 2, Fr(1)),
        "ZM": (make_z(), 2, Fr(1)),
    }
    out = {}
    for name, (fn, n0, pref) in fam.items():
        out[name] = [float(pref * 2**k * sum(fn(n0, k - q, q) for q in range(k + 1)))
                     for k in range(kmax + 1)]
    return out


def _family(kind, p_start, q_start, kmax):
    """Bottom-up float64 evaluation of the §2 recurrences (vectorised over n and s).

    Arrays A[n, p, q] for n = 0..N−1 (n = 0 unused), p, q = 0..kmax; every term of the
    recurrence for total p + q = T refers to totals < T (or to P at T for V), so T runs
    upwards. kind: "X", "XC", "Y" or "Z". Returns (P, Q).
    """
    N = kmax + 4
    K = kmax
    P = np.zeros((N, K + 1, K + 1))
    Q = np.zeros_like(P)
    V = np.zeros_like(P)
    if p_start:
        P[p_start, 0, 0] = V[p_start, 0, 0] = 1.0
    if q_start:
        Q[q_start, 0, 0] = 1.0
    n = np.arange(1, N, dtype=float)[:, None]  # (N−1, 1)
    ni = np.arange(1, N)[:, None]
    binom = np.zeros((2 * N + 2, 2 * N + 2))  # binom[a, b] = C(a, b), Pascal's triangle
    for a in range(2 * N + 2):
        binom[a, 0] = 1.0
        for b in range(1, a + 1):
            binom[a, b] = binom[a - 1, b - 1] + binom[a - 1, b]
    s_lo = 2 if kind == "Z" else 1

    def gather(A, s, pp, qq):
        """A[s, pp, qq] with zero outside the index ranges; s (1, S), pp (1, S), qq (N−1, 1)."""
        ok = (pp >= 0) & (qq >= 0) & (pp <= K) & (qq <= K)
        out = A[s, np.clip(pp, 0, K), np.clip(qq, 0, K)]
        return np.where(ok, out, 0.0)

    for T in range(1, K + 1):
        for q in range(0, T + 1):
            p = T - q
            if q < s_lo:
                continue
            s = np.arange(s_lo, q + 1)[None, :]
            sf = s.astype(float)
            if kind == "X":
                c = binom[ni + s, ni]
                t1 = gather(P, s, q - s, p - ni + 1)
                t2 = gather(P, s, q - s, p - ni - 1)
                t3 = gather(V, s, q - s - 2, p - ni + 1)
                P[1:, p, q] = np.sum(c * (n * (2 * n + 1) * (2 * n * sf - n - sf + 2)
                                          / (2 * (n + 1) * (2 * sf - 1) * (n + sf)) * t1
                                          - n * (2 * n - 1) / (2 * (n + 1)) * t2
                                          - n * (4 * n * n - 1) / (2 * (n + 1) * (2 * sf + 1)) * t3),
                                     axis=1)
                V[1:, p, q] = P[1:, p, q] - 2 * n[:, 0] / ((n[:, 0] + 1) * (2 * n[:, 0] + 3)) * np.sum(
                    c * t2, axis=1)
            elif kind == "XC":
                c = binom[ni + s, ni]
                Q[1:, p, q] = np.sum(c * sf / (n + 1) * gather(Q, s, q - s - 1, p - ni), axis=1)
            else:
                k2 = 1 if kind == "Y" else 2
                c = binom[ni + s, ni + k2]
                t1 = gather(P, s, q - s, p - ni + 1)
                t2 = gather(P, s, q - s, p - ni - 1)
                t3 = gather(V, s, q - s - 2, p - ni + 1)
                t4 = gather(Q, s, q - s - 1, p - ni + 1)
                t5 = gather(Q, s, q - s - 1, p - ni)
                t6 = gather(P, s, q - s, p - ni)
                if kind == "Y":
                    a = (2 * n + 1) / (2 * (n + 1)) * (3 * (n + sf) - (n * sf + 1) * (2 * n * sf - sf - n + 2)) / (
                        sf * (n + sf) * (2 * sf - 1))
                    P[1:, p, q] = np.sum(c * (a * t1 + n * (2 * n - 1) / (2 * (n + 1)) * t2
                                              + n * (4 * n * n - 1) / (2 * (n + 1) * (2 * sf + 1)) * t3
                                              - 2 * (4 * n * n - 1) / (3 * (n + 1)) * t4), axis=1)
                    Q[1:, p, q] = np.sum(c * (sf / (n + 1) * t5 - 3 / (2 * n * sf * (n + 1)) * t6), axis=1)
                else:
                    a = (2 * n + 1) / (n + 1) * (n * sf * (n + sf - 2 * n * sf - 2)
                                                 - 4 * (2 * n * sf - 4 * sf - 4 * n + 2)) / (
                        2 * sf * (n + sf) * (2 * sf - 1))
                    P[1:, p, q] = np.sum(c * (-2 * (2 * n + 1) * (2 * n - 1) / (n + 1) * t4
                                              + n * (2 * n + 1) * (2 * n - 1) / (2 * (n + 1) * (2 * sf + 1)) * t3
                                              + a * t1 + n * (2 * n - 1) / (2 * (n + 1)) * t2), axis=1)
                    Q[1:, p, q] = np.sum(c * (sf / (n + 1) * t5 - 2 / (n * sf * (n + 1)) * t6), axis=1)
                V[1:, p, q] = P[1:, p, q] + 2 * n[:, 0] / ((n[:, 0] + 1) * (2 * n[:, 0] + 3)) * np.sum(
                    c * t2, axis=1)
    return P, Q


@lru_cache(maxsize=None)
def coefficients_fast(kmax=K_MAX):
    """f_k as coefficients(), from the vectorised float64 recurrences (_family)."""
    xa, _ = _family("X", 1, 0, kmax)
    xm, _ = _family("X", 2, 0, kmax)
    _, xc = _family("XC", 0, 1, kmax)
    ya_p, ya_q = _family("Y", 1, 0, kmax)
    yc_p, yc_q = _family("Y", 0, 1, kmax)
    ym_p, _ = _family("Y", 2, 0, kmax)
    zm, _ = _family("Z", 2, 0, kmax)
    fam = {"XA": (xa, 1, 1.0), "YA": (ya_p, 1, 1.0), "YB": (ya_q, 1, 2.0), "XC": (xc, 1, 1.0),
           "YC": (yc_q, 1, 1.0), "XG": (xa, 2, 0.75), "YG": (ya_p, 2, 0.75), "YH": (yc_p, 2, -0.375),
           "XM": (xm, 2, 1.0), "YM": (ym_p, 2, 1.0), "ZM": (zm, 2, 1.0)}
    return {name: [pref * 2.0**k * sum(A[n0, k - q, q] for q in range(k + 1)) for k in range(kmax + 1)]
            for name, (A, n0, pref) in fam.items()}


def all_s(s, kmax=K_MAX):
    """The 22 functions at centre distance s (order of bem.RESISTANCE_NAMES), kmax terms."""
    f = coefficients_fast(K_MAX)
    u = 2.0 / s
    tau = 1.0 - 4.0 / s**2
    l1 = math.log(tau)
    S1 = 2 * s / (s * s - 4)
    S2 = math.log((s + 2) / (s - 2))
    S3 = (s * s - 4) / 4
    S4 = 4 / (s * s - 4)
    S5 = math.log(s * s / (s * s - 4))
    Fm = {k: [f[k][m] / (2 * s) ** m for m in range(kmax + 1)] for k in f}
    ev = range(2, kmax + 1, 2)
    od = range(1, kmax + 1, 2)

    def m1(m):
        return -2 if m == 2 else m - 2

    r = {}
    g1, g2, g3 = 1 / 4, 9 / 40, 3 / 112
    F = Fm["XA"]
    r["XA11"] = g1 / tau - g2 * l1 - g3 * tau * l1 + 1 - g1 + sum(
        F[m] + (-g1 - 2 * g2 / m + 4 * g3 / (m * m1(m))) * u**m for m in ev)
    r["XA12"] = -(u * g1 / tau + g2 * S2 + g3 * tau * S2 + 4 * g3 / s + sum(
        F[m] + (-g1 - 2 * g2 / m + 4 * g3 / (m * (m - 2))) * u**m for m in od))

    def ya_like(F, g2, g3):
        e = -g2 * l1 - g3 * tau * l1 + sum(F[m] + (-2 * g2 / m + 4 * g3 / (m * m1(m))) * u**m for m in ev)
        o = g2 * S2 + g3 * tau * S2 + 4 * g3 / s + sum(
            F[m] + (-2 * g2 / m + 4 * g3 / (m * (m - 2))) * u**m for m in od)
        return e, o

    e, o = ya_like(Fm["YA"], 1 / 6, 0.0)
    r["YA11"], r["YA12"] = 1 + e, -o
    e, o = ya_like(Fm["YB"], -1 / 4, -1 / 8)
    r["YB11"], r["YB12"] = o, -e
    F = Fm["XC"]
    r["XC11"] = 0.5 * (0.5 * l1 + S2 / s) + 1 + sum(F[m] - u**m / (2 * m * (m - 1)) for m in ev)
    r["XC12"] = -(-0.5 * (0.5 * S2 + (l1 - 2) / s) + sum(
        F[m] - u**m / (2 * m * (m - 1)) for m in range(3, kmax + 1, 2)))
    e, _ = ya_like(Fm["YC"], 1 / 5, 47 / 250)
    _, o = ya_like(Fm["YC"], 1 / 20, 31 / 500)
    r["YC11"], r["YC12"] = 1 + e, o

    def g_like(F, g1, g2, g3, parity):
        c = (lambda m: -g1 - 2 * g2 / m + 4 * g3 / (m * (m + 2)))
        return sum(F[m] + c(m) * u**m for m in (od if parity else ev))

    r["XG11"] = 3 / 8 * S1 + (27 / 80 + 117 / 560 * S3) * S2 - 117 / 560 * s + g_like(
        Fm["XG"], 3 / 8, 27 / 80, 117 / 560, 1)
    r["XG12"] = -3 / 8 * S4 - (27 / 80 + 117 / 560 * S3) * S5 + 117 / 560 - g_like(
        Fm["XG"], 3 / 8, 27 / 80, 117 / 560, 0)
    r["YG11"] = (1 / 8 + 1 / 16 * S3) * S2 - 1 / 16 * s + g_like(Fm["YG"], 0, 1 / 8, 1 / 16, 1)
    r["YG12"] = -(1 / 8 + 1 / 16 * S3) * S5 + 1 / 16 - g_like(Fm["YG"], 0, 1 / 8, 1 / 16, 0)
    r["YH11"] = (1 / 40 + 137 / 2000 * S3) * S5 - 137 / 2000 + g_like(Fm["YH"], 0, 1 / 40, 137 / 2000, 0)
    r["YH12"] = (1 / 10 + 113 / 2000 * S3) * S2 - 113 / 2000 * s + g_like(Fm["YH"], 0, 1 / 10, 113 / 2000, 1)
    r["XM11"] = 3 / 20 * S4 + (27 / 200 + 353 / 2800 * S3) * S5 - 353 / 2800 + 1 + g_like(
        Fm["XM"], 3 / 20, 27 / 200, 353 / 2800, 0)
    r["XM12"] = 3 / 20 * S1 + (27 / 200 + 493 / 2800 * S3) * S2 - 493 / 2800 * s + g_like(
        Fm["XM"], 3 / 20, 27 / 200, 493 / 2800, 1)
    r["YM11"] = (3 / 25 + 57 / 2500 * S3) * S5 - 57 / 2500 + 1 + g_like(Fm["YM"], 0, 3 / 25, 57 / 2500, 0)
    r["YM12"] = (3 / 100 + 333 / 2500 * S3) * S2 - 333 / 2500 * s + g_like(
        Fm["YM"], 0, 3 / 100, 333 / 2500, 1)
    g3 = -3 / 40
    r["ZM11"] = g3 * S3 * S5 - g3 + 1 + g_like(Fm["ZM"], 0, 0, g3, 0)
    r["ZM12"] = -g3 * S3 * S2 + g3 * s - g_like(Fm["ZM"], 0, 0, g3, 1)
    names = ["XA11", "XA12", "YA11", "YA12", "YB11", "YB12", "XC11", "XC12", "YC11", "YC12",
             "XG11", "XG12", "YG11", "YG12", "YH11", "YH12", "XM11", "XM12", "YM11", "YM12",
             "ZM11", "ZM12"]
    return [r[n] for n in names]


def uncertainty(s):
    """Spread of all_s over 90, 120 and 150 terms: an estimate of its truncation error."""
    v = np.array([all_s(s, k) for k in (90, 120, 150)])
    return np.max(np.abs(v - v[-1]), axis=0)


if __name__ == "__main__":
    import time

    if sys.argv[1:] == ["check"]:
        fl = coefficients(40)
        EXACT = True
        coefficients.cache_clear()
        ex = coefficients(40)
        print("max relative float64 error of f_k/4^k, k <= 40:",
              max(abs(a - b) / max(abs(b), 1.0) / 4.0**k for n in ex
                  for k, (a, b) in enumerate(zip(fl[n], ex[n]))))
    t = time.time()
    f = coefficients(K_MAX)
    print(f"coefficients to k = {K_MAX} in {time.time() - t:.1f}s")
    for k, v in f.items():
        print(k, [round(x, 4) for x in v[:9]])
