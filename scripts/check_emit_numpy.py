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
- batch shape: a (2, N/2, 3, 3) input gives the same answers as the flat one.

In float32 (no f32 path in the CLI): the same recomposition guarantee with
float32's eps, the float32 input as the reference.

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


def load_module(rotseq, folder):
    path = os.path.join(folder, "rotseq_emitted.py")
    with open(path, "w") as f:
        f.write(run(rotseq, ["emit", "numpy"], ""))
    spec = importlib.util.spec_from_file_location("rotseq_emitted", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main():
    rotseq = sys.argv[1] if len(sys.argv) > 1 else "target/debug/rotseq"
    rng = np.random.default_rng(13)
    w64, w32 = Worst(), Worst()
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
            m32 = ms.astype(np.float32)
            a32, _ = decompose(m32)
            assert a32.dtype == np.float32
            check_f32_recomposition(label, w32, m32, a32, rust_compose(rotseq, seq, flags, a32))
    print(f"numpy float64, all 48 forms: {w64}")
    print(f"numpy float32, all 48 forms: {w32.n} matrices: recomposition error beyond the input's "
          f"deviation {w32.excess:.3g} eps (float32)")


if __name__ == "__main__":
    main()
