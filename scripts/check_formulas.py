#!/usr/bin/env python3
"""Checks `rotseq formula` text output for all 12 sequences x 4 forms against
an independent computer-algebra system (SymPy).

For each form it builds the matrix from the elementary rotations of
docs/CONVENTIONS.md, typed in here, and asserts that every `tIJ = EXPR` line is
symbolically equal to it; then it evaluates the inverse lines (in the order
given) at random angles within the conventions' ranges and the `lock` lines
at the singular middle angles, and asserts the angles come back.

For the `--rates` lines it differentiates that matrix itself and checks
every line symbolically (see `check_rates`).

Usage: python3 scripts/check_formulas.py path/to/rotseq
"""

import math
import random
import subprocess
import sys

import sympy as sp

phi, theta, psi = sp.symbols("phi theta psi", real=True)
ANGLES = (phi, theta, psi)


def frame(axis, a):
    """Frame rotation about x, y or z (eqs. 1.6-1.8)."""
    c, s = sp.cos(a), sp.sin(a)
    if axis == "X":
        return sp.Matrix([[1, 0, 0], [0, c, s], [0, -s, c]])
    if axis == "Y":
        return sp.Matrix([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    return sp.Matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def product(seq, vector, extrinsic):
    r = [frame(seq[i], ANGLES[i]) for i in range(3)]
    if vector:
        r = [m.T for m in r]
    # docs/CONVENTIONS.md: frame intrinsic R3 R2 R1, frame extrinsic R1 R2 R3,
    # vector intrinsic V1 V2 V3, vector extrinsic V3 V2 V1.
    if vector != extrinsic:
        return r[0] * r[1] * r[2]
    return r[2] * r[1] * r[0]


def wrap(x):
    return (x + math.pi) % (2 * math.pi) - math.pi


def check(rotseq, seq, vector, extrinsic, rng):
    args = [rotseq, "formula", seq] + (["--vector"] if vector else []) + (
        ["--extrinsic"] if extrinsic else [])
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    assert len(lines) >= 14, f"{seq}: {len(lines)} lines"
    want = product(seq, vector, extrinsic)
    names = [f"t{i}{j}" for i in range(1, 4) for j in range(1, 4)]
    env = {"sin": sp.sin, "cos": sp.cos, "phi": phi, "theta": theta, "psi": psi}
    for k, name in enumerate(names):
        lhs, rhs = lines[k].split(" = ", 1)
        assert lhs == name, f"{seq}: line {k + 1} is {lhs}"
        got = sp.sympify(rhs, locals=env)
        diff = sp.simplify(sp.expand(got - want[k // 3, k % 3]))
        assert diff == 0, f"{seq} {lhs}: {rhs} != {want[k // 3, k % 3]}"
    inverse = [l.split(" = ", 1) for l in lines[9:12]]
    assert sorted(n for n, _ in inverse) == ["phi", "psi", "theta"], inverse
    locks = lines[12:14]
    euler = seq[0] == seq[2]
    f = sp.lambdify(ANGLES, want.tolist(), "math")
    fns = {"atan2": math.atan2, "hypot": math.hypot, "sqrt": math.sqrt,
           "sin": math.sin, "cos": math.cos}
    for _ in range(200):
        a2 = rng.uniform(0.01, math.pi - 0.01) if euler else rng.uniform(
            -math.pi / 2 + 0.01, math.pi / 2 - 0.01)
        a = (rng.uniform(-math.pi, math.pi), a2, rng.uniform(-math.pi, math.pi))
        t = f(*a)
        scope = dict(fns)
        scope.update({names[k]: float(t[k // 3][k % 3]) for k in range(9)})
        for n, e in inverse:
            scope[n] = eval(e, {"__builtins__": {}}, scope)
        for n, x in zip(("phi", "theta", "psi"), a):
            assert abs(wrap(scope[n] - x)) < 1e-9, f"{seq}: {n} {scope[n]} != {x}"
    values = {"pi/2": math.pi / 2, "-pi/2": -math.pi / 2, "0": 0.0, "pi": math.pi}
    want_values = ["0", "pi"] if euler else ["pi/2", "-pi/2"]
    for line, v in zip(locks, want_values):
        head, rest = line.split(": ", 1)
        assert head == f"lock theta = {v}", line
        comb, expr = rest.split(" = ", 1)
        assert comb in ("phi + psi", "phi - psi"), line
        for _ in range(50):
            a = (rng.uniform(-math.pi, math.pi), values[v], rng.uniform(-math.pi, math.pi))
            t = f(*a)
            scope = dict(fns)
            scope.update({names[k]: float(t[k // 3][k % 3]) for k in range(9)})
            got = eval(expr, {"__builtins__": {}}, scope)
            exp = a[0] + a[2] if comb == "phi + psi" else a[0] - a[2]
            assert abs(wrap(got - exp)) < 1e-9, f"{seq} {line}: {got} != {exp}"


T = sp.Symbol("t", real=True)
PATH = [sp.Function(n)(T) for n in ("phi", "theta", "psi")]
RATE = sp.symbols("dphi dtheta dpsi", real=True)
ACCEL = sp.symbols("ddphi ddtheta ddpsi", real=True)
OMEGA_M = sp.symbols("omega_moving_x omega_moving_y omega_moving_z", real=True)


def to_symbols(e):
    """Angles as functions of t -> phi, dphi, ddphi symbols."""
    for f, d, dd, a in zip(PATH, RATE, ACCEL, ANGLES):
        e = e.subs(sp.Derivative(f, (T, 2)), dd).subs(sp.Derivative(f, T), d).subs(f, a)
    return e


SC = sp.symbols("s1 c1 s2 c2 s3 c3", real=True)
TRIG = {}
for _i, _a in enumerate(ANGLES):
    TRIG[sp.sin(_a)] = SC[2 * _i]
    TRIG[sp.cos(_a)] = SC[2 * _i + 1]
PYTHAGORAS = [SC[0]**2 + SC[1]**2 - 1, SC[2]**2 + SC[3]**2 - 1, SC[4]**2 + SC[5]**2 - 1]


def is_zero(e):
    """Exact zero test: over a common denominator, sin and cos of each angle
    become symbols s, c, and the numerator is reduced modulo s^2 + c^2 - 1
    (a Groebner basis, the three relations being in separate variables)."""
    e = e.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    num = sp.numer(sp.together(sp.expand(e)))
    p = sp.expand(num.subs(TRIG, simultaneous=True))
    if p == 0:
        return True
    gens = sorted(p.free_symbols, key=str)
    for x in SC:
        if x not in gens:
            gens.append(x)
    _, r = sp.reduced(p, PYTHAGORAS, *gens)
    return sp.expand(r) == 0


def check_rates(rotseq, seq, vector, extrinsic, rng):
    """The --rates lines against SymPy's own derivative of the product.

    SymPy builds the matrix from the elementary rotations above with the
    angles as functions of t, differentiates it, and forms the skew
    matrices of CONVENTIONS.md ("Rates and angular velocity"): frame forms
    [w_m]x = T dT^T, [w_f]x = dT^T T; vector forms [w_f]x = dA A^T,
    [w_m]x = A^T dA; w = (S32, S13, S21). alpha_m is SymPy's d/dt of its
    own w_m; the angle rates must invert SymPy's w_m; the singular factor
    must be +-det E_m.
    """
    args = [rotseq, "formula", seq, "--rates"] + (["--vector"] if vector else []) + (
        ["--extrinsic"] if extrinsic else [])
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    heads = ([f"omega_moving_{c}" for c in "xyz"] + [f"omega_fixed_{c}" for c in "xyz"]
             + ["dphi", "dtheta", "dpsi"] + [f"alpha_moving_{c}" for c in "xyz"])
    assert len(lines) == len(heads) + 1, f"{seq}: {len(lines)} lines"
    env = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan}
    env.update({str(x): x for x in ANGLES + RATE + ACCEL + OMEGA_M})
    got = {}
    for line, head in zip(lines, heads):
        lhs, rhs = line.split(" = ", 1)
        assert lhs == head, f"{seq}: {line}"
        got[lhs] = sp.sympify(rhs, locals=env)
    m = product(seq, vector, extrinsic).subs(dict(zip(ANGLES, PATH)), simultaneous=True)
    dm = m.diff(T)
    if vector:
        s_m, s_f = m.T * dm, dm * m.T
    else:
        s_m, s_f = m * dm.T, dm.T * m
    skew = lambda s: [s[2, 1], s[0, 2], s[1, 0]]
    w_m_t, w_f_t = skew(s_m), skew(s_f)
    what = f"{seq} vector={vector} extrinsic={extrinsic}"
    for c, w in zip("xyz", w_m_t):
        assert is_zero(got[f"omega_moving_{c}"] - to_symbols(w)), f"{what} omega_moving_{c}"
    for c, w in zip("xyz", w_f_t):
        assert is_zero(got[f"omega_fixed_{c}"] - to_symbols(w)), f"{what} omega_fixed_{c}"
    for c, w in zip("xyz", w_m_t):
        assert is_zero(got[f"alpha_moving_{c}"] - to_symbols(w.diff(T))), f"{what} alpha_moving_{c}"
    w_m = [to_symbols(w) for w in w_m_t]
    for n, d in zip(("dphi", "dtheta", "dpsi"), RATE):
        back = got[n].subs(dict(zip(OMEGA_M, w_m)), simultaneous=True)
        assert is_zero(sp.together(back - d)), f"{what} {n}"
    e_m = sp.Matrix([[sp.diff(w, r) for r in RATE] for w in w_m])
    det = e_m.det()
    head, rest = lines[-1].split(" ", 2)[:2], lines[-1].split(" ", 2)[2]
    assert head == ["singular", "when"] and rest.endswith(" = 0"), lines[-1]
    factor = sp.sympify(rest[:-4], locals=env)
    assert factor.free_symbols <= {theta}, lines[-1]
    assert is_zero(det - factor) or is_zero(det + factor), f"{what}: det E_m = {det}, line {lines[-1]}"


def main():
    rotseq = sys.argv[1] if len(sys.argv) > 1 else "target/debug/rotseq"
    rng = random.Random(12)
    seqs = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
            "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
    n = 0
    for seq in seqs:
        for vector in (False, True):
            for extrinsic in (False, True):
                check(rotseq, seq, vector, extrinsic, rng)
                check_rates(rotseq, seq, vector, extrinsic, rng)
                n += 1
    print(f"sympy check: {n} forms passed (matrix, inverse, lock and --rates lines), 0 failed")


if __name__ == "__main__":
    main()
