#!/usr/bin/env python3
"""Checks `rotseq formula` text output for all 12 sequences x 4 forms against
an independent computer-algebra system (SymPy).

For each form it builds the matrix from the elementary rotations of
docs/CONVENTIONS.md, typed in here, and asserts that every `tIJ = EXPR` line is
symbolically equal to it; then it evaluates the inverse lines (in the order
given) at random angles within the conventions' ranges and the `lock` lines
at the singular middle angles, and asserts the angles come back.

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
                n += 1
    print(f"sympy check: {n} passed, 0 failed")


if __name__ == "__main__":
    main()
