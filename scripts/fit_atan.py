"""Coefficients of the atan2 kernels (core/src/batch/atan.rs, core/src/atan.rs).

P(s) approximates g(s) = (atan(sqrt s) - sqrt s) / s^(3/2) on s in [0, 1]
(on [0, 0.5464^2] for the scalar kernels), so atan(q) = q + q^3 P(q^2). P interpolates g at the
Chebyshev nodes (near-minimax; g is analytic with its nearest singularity
at s = -1) in 60-digit arithmetic; the coefficients are then rounded to the
working precision and the script prints the worst approximation error of
the rounded polynomial, in units of 2^-53 (f64) or 2^-24 (f32) relative to
atan(q). Degree 21 (f64) and 8 (f32) keep it near 0.2 and 0.4 of those
units, which leaves room for the rounding of the evaluation inside the
1-2 ulp bound the tests hold the kernel to.

Run: python3 -m venv v && v/bin/pip install mpmath && v/bin/python scripts/fit_atan.py
"""
import struct

import mpmath as mp

mp.mp.dps = 60


def g(s):
    if s == 0:
        return mp.mpf(-1) / 3
    r = mp.sqrt(s)
    return (mp.atan(r) - r) / (s * r)


def fit(n, qmax=1):
    smax = mp.mpf(qmax) ** 2
    nodes = [(mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) + 1) / 2 * smax for k in range(n + 1)]
    a = mp.matrix([[x**j for j in range(n + 1)] for x in nodes])
    c = mp.lu_solve(a, mp.matrix([g(x) for x in nodes]))
    return [c[j] for j in range(n + 1)]


def worst(coeffs, rnd, bits, qmax=1, n=4000):
    cs = [mp.mpf(rnd(float(c))) for c in coeffs]
    w = 0
    for i in range(1, n + 1):
        q = mp.mpf(qmax) * i / n
        s = q * q
        p = mp.mpf(0)
        for c in reversed(cs):
            p = p * s + c
        w = max(w, abs(q**3 * (p - g(s))) / (mp.atan(q) * mp.mpf(2) ** -bits))
    return cs, w


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


# The batch kernels (core/src/batch/atan.rs) reduce to q in [0, 1]. The
# scalar kernels (core/src/atan.rs) reduce further, to |t| <= tan(1/2)
# (0.5464 covers the rounding of the threshold test), so a lower degree
# reaches the same error: "f64 scalar" degree 12, and "f32 scalar" degree 7
# evaluated in f64, so rounded to f64 and measured in f32 units.
QS = "0.5464"
for name, degree, rnd, bits, qmax in [
    ("f64", 21, float, 53, 1),
    ("f32", 8, f32, 24, 1),
    ("f64 scalar", 12, float, 53, QS),
    ("f32 scalar", 7, float, 24, QS),
]:
    cs, w = worst(fit(degree, qmax), rnd, bits, qmax)
    print(f"{name}: degree {degree} on [0, {qmax}], worst approximation error {float(w):.4f} units")
    print(",\n".join(repr(float(c)) for c in cs))
