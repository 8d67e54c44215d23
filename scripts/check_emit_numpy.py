#!/usr/bin/env python3
"""Checks the NumPy module `rotseq emit numpy` writes against the Rust
functions, through the `rotseq` binary, for all 12 sequences x 4 forms.

Inputs per form: random rotations, rotations near gimbal lock (the middle
angle 1e-1 ... 1e-16 from each singular value) with entry noise of 2 eps,
and exact-lock rotations (the a3 pair exactly zero). The Rust answers come
from `rotseq decompose` (a1,a2,a3,LOCK per line, shortest round-trip
decimals) and `rotseq compose`. Checked, in float64:

- the same lock flag on every input;
- the angles within 4 eps of the Rust angles (modulo 2 pi);
- the emitted angles, composed by `rotseq compose`, rebuild the input to
  within the Rust guarantee: 4 eps plus the input's own deviation from
  orthonormality (max |M M^T - I|);
- the emitted compose, fed the Rust angles, within 4 eps of `rotseq compose`;
- batch shape: a (2, N/2, 3, 3) input gives the same answers as the flat one;
- the NaN rule: a NaN in each of the 9 positions gives NaN angles and the
  lock flag (float64 and float32);
- decompose_checked (`--checked`): flag 3 and NaN angles exactly where
  `rotseq decompose` (default tolerance 1e-6) refuses the line, on the
  inputs, their reflections, multiples, rotations with one entry moved by
  0.5 to 2 times the tolerance, and NaN / infinite entries; elsewhere
  decompose's angles and flag;
- the SciPy equivalent each decompose docstring names (`SciPy
  Rotation.from_matrix(m).as_euler('ZYX')`, of m.T for the frame forms),
  evaluated with SciPy on the random rotations, within 1e-9 of the angles;
  and each compose docstring's (`Rotation.from_euler('ZYX',
  angles).as_matrix()`, transposed for the frame forms), within 1e-12.

In float32 (no f32 path in the CLI): the same recomposition guarantee with
float32's eps, the float32 input as the reference.

The rate functions have no CLI counterpart; their reference is independent
of the engine's rate derivation: the angular velocity by central
differences (step FD_STEP) of a composed matrix along the angle rates,
read off the definitions of docs/CONVENTIONS.md ([w_m]x = T dT^T and
[w_f]x = dT^T T in frame forms, [w_m]x = A^T dA and [w_f]x = dA A^T in
vector forms). Checked: the emitted angular velocity within FD_TOL of it
(relative to the largest rate); the emitted angle rates from the
finite-difference w_m within FD_TOL / |lock factor| of the rates; singular
exactly where rotseq's angle_rates_from_moving is (Euler's sin(0) = 0, an
overflowing division), rates NaN there and for NaN input (not singular);
float32 in, float32 out, within 8 eps32 of the float64 answer (relative).

Usage: python3 scripts/check_emit_numpy.py path/to/rotseq
The helpers are shared with scripts/check_emit_octave.py.
"""

import importlib.util
import os
import subprocess
import sys
import tempfile

import numpy as np

SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
        "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
FORMS = [("frame_intrinsic", []), ("frame_extrinsic", ["--extrinsic"]),
         ("vector_intrinsic", ["--vector"]), ("vector_extrinsic", ["--vector", "--extrinsic"])]
EPS64 = np.finfo(np.float64).eps
EPS32 = np.finfo(np.float32).eps
# Central differences: truncation ~ FD_STEP^2 |rates|^3 / 6, rounding
# ~ eps / FD_STEP; with rates up to 3 the sum measures 1.5e-9 at most.
FD_STEP = 1e-5
FD_TOL = 1e-8


def cases():
    """(seq, form snake name, CLI flags) for all 48 forms."""
    return [(s, f, flags) for s in SEQS for f, flags in FORMS]


def run(rotseq, args, text):
    return subprocess.run([rotseq] + args, input=text, capture_output=True,
                          text=True, check=True).stdout


def rows_text(rows):
    return "".join(" ".join(repr(float(x)) for x in r) + "\n" for r in rows)


def rust_compose(rotseq, seq, flags, angles):
    out = run(rotseq, ["compose", seq] + flags, rows_text(np.asarray(angles, dtype=np.float64)))
    return np.array([[float(x) for x in line.split(",")] for line in out.splitlines()]).reshape(-1, 3, 3)


def rust_decompose(rotseq, seq, flags, ms):
    # A tolerance of 1: the exact-lock inputs are a few eps from orthonormal
    # and must reach the decomposition, which does not depend on it.
    out = run(rotseq, ["decompose", seq, "--tolerance", "1"] + flags, rows_text(ms.reshape(-1, 9)))
    rows = [line.split(",") for line in out.splitlines()]
    angles = np.array([[float(x) for x in r[:3]] for r in rows])
    locked = np.array([r[3] != "none" for r in rows])
    return angles, locked


def inputs(rotseq, seq, flags, rng):
    """Random, near-lock with noise, and exact-lock matrices (float64)."""
    euler = seq[0] == seq[2]
    n = 200
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    a[:, 1] = rng.uniform(0, np.pi, n) if euler else rng.uniform(-np.pi / 2, np.pi / 2, n)
    parts = [rust_compose(rotseq, seq, flags, a)]
    for at in ([0.0, np.pi] if euler else [np.pi / 2, -np.pi / 2]):
        near = rng.uniform(-np.pi, np.pi, (16, 3))
        near[:, 1] = at - np.sign(at or 1.0) * 10.0 ** -np.arange(1, 17)
        m = rust_compose(rotseq, seq, flags, near)
        parts.append(m + rng.uniform(-2 * EPS64, 2 * EPS64, m.shape))
        exact = rng.uniform(-np.pi, np.pi, (10, 3))
        exact[:, 1] = at
        m = rust_compose(rotseq, seq, flags, exact)
        m[np.abs(m) < 1e-15] = 0.0  # cos(pi/2), sin(pi): zero in exact arithmetic
        parts.append(m)
    return np.concatenate(parts)


def deviation(ms):
    """max |M M^T - I| per matrix, in float64."""
    ms = ms.astype(np.float64)
    return np.abs(ms @ np.swapaxes(ms, -1, -2) - np.eye(3)).max(axis=(-2, -1))


def angle_diff(a, b):
    d = np.mod(a - b, 2 * np.pi)
    return np.abs(np.where(d > np.pi, d - 2 * np.pi, d))


class Worst:
    """Worst numbers over all forms, in eps of the precision."""

    def __init__(self):
        self.angle = self.excess = self.compose = 0.0
        self.n = self.locked = 0

    def __str__(self):
        return (f"{self.n} matrices ({self.locked} locked): max angle difference {self.angle:.3g} eps, "
                f"recomposition error beyond the input's deviation {self.excess:.3g} eps, "
                f"compose difference {self.compose:.3g} eps")


def check_answers(label, w, ms, angles, locked, rust_angles, rust_locked, back):
    """The comparisons shared by every language, in float64 eps; fails loudly."""
    bad = np.nonzero(locked != rust_locked)[0]
    if bad.size:
        sys.exit(f"FAIL {label}: lock flag differs on input {bad[0]}: {ms[bad[0]].tolist()}")
    d = angle_diff(angles, rust_angles).max(axis=-1) / EPS64
    excess = (np.abs(back - ms).max(axis=(-2, -1)) - deviation(ms)) / EPS64
    w.angle = max(w.angle, d.max())
    w.excess = max(w.excess, excess.max())
    w.n += len(ms)
    w.locked += int(locked.sum())
    if d.max() > 4:
        i = int(d.argmax())
        sys.exit(f"FAIL {label}: angles differ by {d[i]:.3g} eps on {ms[i].tolist()}: "
                 f"{angles[i].tolist()} vs Rust {rust_angles[i].tolist()}")
    if excess.max() > 4:
        i = int(excess.argmax())
        sys.exit(f"FAIL {label}: recomposition error {excess[i]:.3g} eps beyond the deviation on {ms[i].tolist()}")


def check_f32_recomposition(label, w, m32, angles32, back):
    """float32: the emitted angles rebuild the float32 input within 4 eps32 + its deviation."""
    excess = (np.abs(back - m32.astype(np.float64)).max(axis=(-2, -1)) - deviation(m32)) / EPS32
    w.excess = max(w.excess, excess.max())
    w.n += len(m32)
    if excess.max() > 4:
        i = int(excess.argmax())
        sys.exit(f"FAIL {label} float32: recomposition error {excess[i]:.3g} eps beyond the deviation "
                 f"on {m32[i].tolist()}: angles {angles32[i].tolist()}")


def rate_inputs(seq, rng, n=100):
    """(angles, rates) pairs: random, and near each singular value (1e-1 ... 1e-8 from it)."""
    euler = seq[0] == seq[2]
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    a[:, 1] = rng.uniform(0, np.pi, n) if euler else rng.uniform(-np.pi / 2, np.pi / 2, n)
    near = []
    for at in ([0.0, np.pi] if euler else [np.pi / 2, -np.pi / 2]):
        b = rng.uniform(-np.pi, np.pi, (8, 3))
        b[:, 1] = at - np.sign(at or 1.0) * 10.0 ** -np.arange(1, 9)
        near.append(b)
    a = np.concatenate([a] + near)
    return a, rng.uniform(-3, 3, a.shape)


def lock_factor(seq, angles):
    """cos(a2) (Cardan) or sin(a2) (Euler): |det E|, CONVENTIONS.md."""
    return np.sin(angles[:, 1]) if seq[0] == seq[2] else np.cos(angles[:, 1])


def fd_omega(compose, form, angles, rates):
    """(w_m, w_f) by central differences of compose along the rates."""
    m = compose(angles)
    dm = (compose(angles + FD_STEP * rates) - compose(angles - FD_STEP * rates)) / (2 * FD_STEP)
    mt, dmt = np.swapaxes(m, -1, -2), np.swapaxes(dm, -1, -2)
    if form.startswith("frame"):
        sm, sf = m @ dmt, dmt @ m
    else:
        sm, sf = mt @ dm, dm @ mt
    unskew = lambda s: np.stack([s[:, 2, 1], s[:, 0, 2], s[:, 1, 0]], axis=-1)
    return unskew(sm), unskew(sf)


class RateWorst:
    """Worst rate numbers over all forms."""

    def __init__(self):
        self.velocity = self.rates = self.f32 = 0.0
        self.n = self.singular = 0

    def __str__(self):
        return (f"{self.n} inputs: angular velocity vs central differences {self.velocity:.3g} (relative), "
                f"angle rates from the differenced w_m {self.rates:.3g} (relative, times |lock factor|), "
                f"float32 vs float64 {self.f32:.3g} eps32; {self.singular} singular as expected")


def check_rates(label, w, seq, angles, rates, wm, wf, fd, back):
    """wm, wf: the emitted angular velocity; fd: the differenced (w_m, w_f);
    back: the emitted angle rates from fd's w_m."""
    scale = np.abs(rates).max(axis=-1)
    dv = np.maximum(np.abs(wm - fd[0]).max(axis=-1), np.abs(wf - fd[1]).max(axis=-1)) / scale
    dr = np.abs(back - rates).max(axis=-1) * np.abs(lock_factor(seq, angles)) / scale
    w.velocity = max(w.velocity, dv.max())
    w.rates = max(w.rates, dr.max())
    w.n += len(angles)
    for name, d in [("angular velocity", dv), ("angle rates", dr)]:
        if not d.max() <= FD_TOL:
            i = int(np.nanargmax(d))
            sys.exit(f"FAIL {label}: {name} {d[i]:.3g} from the central differences at "
                     f"angles {angles[i].tolist()}, rates {rates[i].tolist()}")


def singular_inputs(seq, rng):
    """(angles, omega, expected singular): Euler at sin(0) = 0 exactly, huge w next to
    lock (the division overflows), NaN / inf components (not singular), one ordinary."""
    euler = seq[0] == seq[2]
    a = rng.uniform(-np.pi, np.pi, (4, 3))
    a[:, 1] = [0.0 if euler else np.pi / 2, 1e-300 if euler else np.pi / 2, 0.5, 0.5]
    w = rng.uniform(-3, 3, (4, 3))
    w[1] *= 1e300
    w[2, 0] = np.nan
    w[3, 1] = np.inf
    # Cardan: cos(pi/2) is 6e-17, not 0: not singular, rates huge but finite.
    return a, w, np.array([euler, True, False, False])


def check_singular(label, w, angles, omega, want, rates, singular):
    if not np.array_equal(singular, want):
        sys.exit(f"FAIL {label}: singular {singular.tolist()}, expected {want.tolist()}")
    bad = np.isnan(rates).any(axis=-1)
    want_nan = want | ~np.isfinite(omega).all(axis=-1)
    if not (np.array_equal(bad, want_nan) and np.isnan(rates[want_nan]).all()):
        sys.exit(f"FAIL {label}: rates {rates.tolist()} not NaN exactly where singular or non-finite")
    w.singular += int(want.sum())


def nan_inputs(ms):
    """A rotation with a NaN in each of the 9 positions."""
    out = np.repeat(ms[:1], 9, axis=0)
    for k in range(9):
        out[k, k // 3, k % 3] = np.nan
    return out


def check_nan_rule(label, decompose, ms):
    for dt in (np.float64, np.float32):
        a, locked = decompose(nan_inputs(ms).astype(dt))
        if not (np.isnan(a).all() and locked.all()):
            sys.exit(f"FAIL {label} {dt.__name__}: a NaN entry gives angles {a.tolist()}, locked {locked.tolist()}")


def checked_inputs(ms, rng):
    """Rotations (and the near and exact lock ones), what is not: reflections,
    multiples, one entry moved by 0.5 ... 2 times the tolerance, non-finite."""
    parts = [ms, -ms[:20], 3 * ms[:5], 1e-20 * ms[:5]]
    for factor in (0.5, 0.999, 1.001, 2.0):
        m = ms[:8].copy()
        pos = rng.integers(0, 9, len(m))
        m[np.arange(len(m)), pos // 3, pos % 3] += factor * 0.5e-6 * np.where(np.arange(len(m)) % 2, -1, 1)
        parts.append(m)
    bad = np.repeat(ms[:3], 3, axis=0)
    bad[[0, 3, 6], 0, 0] = np.nan
    bad[[1, 4, 7], 1, 1] = np.inf
    bad[[2, 5, 8], 2, 2] = -np.inf
    parts.append(bad)
    return np.concatenate(parts)


def rust_accepts(rotseq, seq, flags, ms):
    """Whether `rotseq decompose` (its checked path, default tolerance) accepts each matrix."""
    p = subprocess.run([rotseq, "decompose", seq, "--skip-invalid"] + flags, input=rows_text(ms.reshape(-1, 9)),
                       capture_output=True, text=True, check=True)
    ok = np.ones(len(ms), dtype=bool)
    for line in p.stderr.splitlines():
        if line.startswith("skipped: line "):
            ok[int(line.split()[2].rstrip(":")) - 1] = False
    return ok


def check_checked(label, rotseq, seq, flags, decompose, checked, ms, rng):
    cm = checked_inputs(ms, rng)
    angles, flag = checked(cm)
    ok = rust_accepts(rotseq, seq, flags, cm)
    if not np.array_equal(flag == 3, ~ok):
        i = int(np.nonzero((flag == 3) != ~ok)[0][0])
        sys.exit(f"FAIL {label}: decompose_checked flag {flag[i]} where rotseq {'accepts' if ok[i] else 'refuses'} {cm[i].tolist()}")
    a, locked = decompose(cm[ok])
    if not (np.isnan(angles[~ok]).all() and np.array_equal(angles[ok], a)
            and np.array_equal(flag[ok], locked.astype(np.int8))):
        sys.exit(f"FAIL {label}: decompose_checked differs from decompose on rotations, or angles not NaN at flag 3")
    return int((~ok).sum()), len(cm)


def check_scipy_equivalent(label, decompose, ms):
    """Evaluates the SciPy expression the docstring names on the random rotations."""
    from scipy.spatial.transform import Rotation  # noqa: F401 (used by eval)
    doc = " ".join(decompose.__doc__.split())
    start = doc.index("SciPy ") + len("SciPy ")
    expr = doc[start:doc.index(")", doc.index("as_euler(", start)) + 1]
    got = np.array([eval(expr, {"Rotation": Rotation, "m": m}) for m in ms])
    want, locked = decompose(ms)
    d = angle_diff(got, want).max()
    if d > 1e-9:
        sys.exit(f"FAIL {label}: the docstring's SciPy equivalent {expr} differs by {d:.3g} rad")
    return expr, d


def check_scipy_compose(label, compose, angles):
    """Evaluates the SciPy expression the compose docstring names."""
    from scipy.spatial.transform import Rotation
    doc = " ".join(compose.__doc__.split())
    start = doc.index("SciPy ") + len("SciPy ")
    end = doc.index("as_matrix()", start) + len("as_matrix()")
    expr = doc[start:end] + (".T" if doc[end:end + 2] == ".T" else "")
    got = np.array([eval(expr, {"Rotation": Rotation, "angles": a}) for a in angles])
    d = np.abs(got - compose(angles)).max()
    if d > 1e-12:
        sys.exit(f"FAIL {label}: the compose docstring's SciPy equivalent {expr} differs by {d:.3g}")
    return d


def load_module(rotseq, folder):
    path = os.path.join(folder, "rotseq_emitted.py")
    with open(path, "w") as f:
        f.write(run(rotseq, ["emit", "numpy", "--checked"], ""))
    spec = importlib.util.spec_from_file_location("rotseq_emitted", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main():
    rotseq = sys.argv[1] if len(sys.argv) > 1 else "target/debug/rotseq"
    rng = np.random.default_rng(13)
    w64, w32, wr = Worst(), Worst(), RateWorst()
    refused = checked_n = 0
    scipy_worst = scipy_compose = 0.0
    with tempfile.TemporaryDirectory() as folder:
        mod = load_module(rotseq, folder)
        for seq, form, flags in cases():
            label = f"{seq} {form}"
            stem = f"{seq.lower()}_{form}"
            decompose = getattr(mod, f"{stem}_decompose")
            compose = getattr(mod, f"{stem}_compose")
            ms = inputs(rotseq, seq, flags, rng)
            angles, locked = decompose(ms)
            assert angles.dtype == np.float64 and angles.shape == (len(ms), 3) and locked.dtype == bool
            # Batch shape: the same answers, element for element.
            half = len(ms) // 2
            a2, l2 = decompose(ms[:2 * half].reshape(2, half, 3, 3))
            if not (np.array_equal(a2.reshape(-1, 3), angles[:2 * half]) and np.array_equal(l2.ravel(), locked[:2 * half])):
                sys.exit(f"FAIL {label}: a (2, N, 3, 3) input gives different answers")
            ra, rl = rust_decompose(rotseq, seq, flags, ms)
            back = rust_compose(rotseq, seq, flags, angles)
            check_answers(label, w64, ms, angles, locked, ra, rl, back)
            c = np.abs(compose(ra) - rust_compose(rotseq, seq, flags, ra)).max() / EPS64
            w64.compose = max(w64.compose, c)
            if c > 4:
                sys.exit(f"FAIL {label}: compose differs from rotseq compose by {c:.3g} eps")
            check_nan_rule(label, decompose, ms)
            r, n = check_checked(label, rotseq, seq, flags, decompose, getattr(mod, f"{stem}_decompose_checked"),
                                 ms, rng)
            refused += r
            checked_n += n
            _, d = check_scipy_equivalent(label, decompose, ms[:200])
            scipy_worst = max(scipy_worst, d)
            scipy_compose = max(scipy_compose, check_scipy_compose(label, compose, ra[:200]))
            m32 = ms.astype(np.float32)
            a32, _ = decompose(m32)
            assert a32.dtype == np.float32
            check_f32_recomposition(label, w32, m32, a32, rust_compose(rotseq, seq, flags, a32))

            velocity = getattr(mod, f"{stem}_angular_velocity")
            angle_rates = getattr(mod, f"{stem}_angle_rates")
            angles, rates = rate_inputs(seq, rng)
            wm, wf = velocity(angles, rates)
            fd = fd_omega(compose, form, angles, rates)
            back, singular = angle_rates(angles, fd[0])
            assert wm.shape == angles.shape and wm.dtype == np.float64 and not singular.any()
            check_rates(label, wr, seq, angles, rates, wm, wf, fd, back)
            # Batch shape and broadcasting: the same answers element for element.
            half = len(angles) // 2
            wm2, _ = velocity(angles[:2 * half].reshape(2, half, 3), rates[:2 * half].reshape(2, half, 3))
            r1, _ = angle_rates(angles[0], wm[:3])
            if not (np.array_equal(wm2.reshape(-1, 3), wm[:2 * half])
                    and np.array_equal(r1[0], angle_rates(angles[:1], wm[:1])[0][0])):
                sys.exit(f"FAIL {label}: batch or broadcast rates differ")
            a, om, want = singular_inputs(seq, rng)
            check_singular(label, wr, a, om, want, *angle_rates(a, om))
            # float32 stays float32, close to the float64 answer.
            wm32, _ = velocity(angles.astype(np.float32), rates.astype(np.float32))
            r32, _ = angle_rates(angles.astype(np.float32), wm.astype(np.float32))
            assert wm32.dtype == np.float32 and r32.dtype == np.float32
            keep = np.abs(lock_factor(seq, angles)) > 0.1
            d32 = max((np.abs(wm32 - wm).max(axis=-1) / np.abs(rates).max(axis=-1)).max(),
                      (np.abs(r32 - rates)[keep].max(axis=-1) * np.abs(lock_factor(seq, angles[keep]))
                       / np.abs(rates[keep]).max(axis=-1)).max()) / EPS32
            wr.f32 = max(wr.f32, d32)
            if d32 > 8:
                sys.exit(f"FAIL {label}: float32 rates {d32:.3g} eps32 from float64")
    print(f"numpy float64, all 48 forms: {w64}")
    print(f"numpy float32, all 48 forms: {w32.n} matrices: recomposition error beyond the input's "
          f"deviation {w32.excess:.3g} eps (float32)")
    print(f"numpy rates, all 48 forms: {wr}")
    print("numpy NaN rule: a NaN in each of the 9 positions, float64 and float32, all 48 forms: NaN angles, locked")
    print(f"numpy decompose_checked, all 48 forms: {checked_n} matrices, {refused} refused, "
          f"exactly where rotseq decompose refuses")
    print(f"numpy docstrings' SciPy equivalents on 200 rotations per form: decompose max {scipy_worst:.3g} rad "
          f"from the angles, compose max {scipy_compose:.3g} from the matrices")


if __name__ == "__main__":
    main()
