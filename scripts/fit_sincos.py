"""Coefficients of the sin/cos kernels (core/src/sincos.rs and the lane
kernel in core/src/batch/compose.rs).

After reduction by multiples of pi/2 the argument r is in [-pi/4, pi/4]
(plus the rounding of the reduction; fitted on a 1% wider interval), and

  sin r = r + r^3 S(r^2),    cos r = 1 - r^2/2 + r^4 C(r^2).

S interpolates (sin(sqrt z) - sqrt z) / z^(3/2) and C interpolates
(cos(sqrt z) - 1 + z/2) / z^2 at Chebyshev nodes of z (near-minimax: both
are entire in z) in 60-digit arithmetic; the coefficients are rounded to
the working precision and the script prints the worst approximation error
of the rounded polynomials relative to sin r and cos r, in units of 2^-53
(f64) or 2^-24 (f32).

Run: python3 -m venv v && v/bin/pip install mpmath && v/bin/python scripts/fit_sincos.py
"""
import struct

import mpmath as mp

mp.mp.dps = 60
R = mp.pi / 4 * mp.mpf("1.01")


def gs(z):
    if z == 0:
        return mp.mpf(-1) / 6
    r = mp.sqrt(z)
    return (mp.sin(r) - r) / (z * r)


def gc(z):
    if z == 0:
        return mp.mpf(1) / 24
    r = mp.sqrt(z)
    return (mp.cos(r) - 1 + z / 2) / (z * z)


def fit(g, n):
    zmax = R * R
    nodes = [(mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) + 1) / 2 * zmax for k in range(n + 1)]
    a = mp.matrix([[x**j for j in range(n + 1)] for x in nodes])
    c = mp.lu_solve(a, mp.matrix([g(x) for x in nodes]))
    return [c[j] for j in range(n + 1)]


def horner(cs, z):
    p = mp.mpf(0)
    for c in reversed(cs):
        p = p * z + c
    return p


def worst(s, c, rnd, bits, n=3000):
    s = [mp.mpf(rnd(float(x))) for x in s]
    c = [mp.mpf(rnd(float(x))) for x in c]
    ws = wc = 0
    for i in range(1, n + 1):
        r = R * i / n
        z = r * r
        ws = max(ws, abs(r**3 * (horner(s, z) - gs(z))) / (mp.sin(r) * mp.mpf(2) ** -bits))
        wc = max(wc, abs(z * z * (horner(c, z) - gc(z))) / (mp.cos(r) * mp.mpf(2) ** -bits))
    return s, c, ws, wc


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


# "f32 scalar": the scalar f32 kernel, evaluated in f64 (f32 units);
# "f32 lanes": the f32 lane kernel, evaluated in f32.
for name, ns, nc, rnd, bits in [
    ("f64", 7, 6, float, 53),
    ("f32 scalar", 4, 4, float, 24),
    ("f32 lanes", 3, 3, f32, 24),
]:
    s, c, ws, wc = worst(fit(gs, ns - 1), fit(gc, nc - 1), rnd, bits)
    print(f"{name}: sin {ns} and cos {nc} coefficients, worst approximation error "
          f"{float(ws):.4f} / {float(wc):.4f} units")
    print("S:", ",\n".join(repr(float(x)) for x in s))
    print("C:", ",\n".join(repr(float(x)) for x in c))
