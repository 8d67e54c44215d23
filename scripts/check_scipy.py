#!/usr/bin/env python3
"""Cross-checks the `rotseq` binary against SciPy's Rotation, an independent
implementation, for all 12 sequences x 4 forms.

- compose: rotseq's matrix equals SciPy's `from_euler(seq, angles)` (upper
  case = vector intrinsic, lower case = vector extrinsic; transposed for the
  frame forms, docs/CONVENTIONS.md "The four forms");
- decompose: away from gimbal lock, rotseq's angles equal SciPy's
  `as_euler`; at exact lock rotseq reports the lock, and its angles, fed to
  SciPy's `from_euler`, rebuild the input.

Usage: python3 scripts/check_scipy.py path/to/rotseq
"""

import subprocess
import sys

import numpy as np
from scipy.spatial.transform import Rotation

SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
        "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]


def run(rotseq, cmd, seq, flags, rows):
    text = "".join(" ".join(repr(float(x)) for x in r) + "\n" for r in rows)
    out = subprocess.run([rotseq, cmd, seq] + flags, input=text,
                         capture_output=True, text=True, check=True).stdout
    return [line.split(",") for line in out.splitlines()]


def vector_matrices(seq, extrinsic, angles):
    return Rotation.from_euler(seq.lower() if extrinsic else seq, angles).as_matrix()


def main():
    rotseq = sys.argv[1] if len(sys.argv) > 1 else "target/debug/rotseq"
    rng = np.random.default_rng(5)
    worst_m = worst_a = worst_lock = worst_map = 0.0
    n = 0
    for seq in SEQS:
        euler = seq[0] == seq[2]
        for vector in (False, True):
            for extrinsic in (False, True):
                flags = (["--vector"] if vector else []) + (["--extrinsic"] if extrinsic else [])
                a = rng.uniform(-np.pi, np.pi, (200, 3))
                # Keep 0.05 rad from lock: there SciPy and rotseq split a1, a3
                # differently by design (both are then checked below).
                a[:, 1] = (rng.uniform(0.05, np.pi - 0.05, 200) if euler
                           else rng.uniform(-np.pi / 2 + 0.05, np.pi / 2 - 0.05, 200))
                vec = vector_matrices(seq, extrinsic, a)
                want = vec if vector else np.transpose(vec, (0, 2, 1))
                got = np.array([[float(x) for x in r] for r in run(rotseq, "compose", seq, flags, a)])
                worst_m = max(worst_m, np.abs(got.reshape(-1, 3, 3) - want).max())
                dec = run(rotseq, "decompose", seq, flags, want.reshape(-1, 9))
                ang = np.array([[float(x) for x in r[:3]] for r in dec])
                # The map's SciPy row (CONVENTIONS.md "Other libraries'
                # conventions"), called literally: the vector forms are
                # as_euler of the matrix, the frame forms as_euler of its
                # inverse, with upper case intrinsic, lower case extrinsic.
                s = seq.lower() if extrinsic else seq
                r = Rotation.from_matrix(want)
                ref = (r if vector else r.inv()).as_euler(s)
                built = Rotation.from_euler(s, a)
                worst_map = max(worst_map, np.abs((built if vector else built.inv()).as_matrix() - want).max())
                worst_a = max(worst_a, np.abs(np.angle(np.exp(1j * (ang - ref)))).max())
                # Exact lock: rotseq says so, and its angles rebuild the input.
                lock = a.copy()[:20]
                lock[:10, 1] = 0.0 if euler else np.pi / 2
                lock[10:, 1] = np.pi if euler else -np.pi / 2
                lvec = vector_matrices(seq, extrinsic, lock)
                lm = lvec if vector else np.transpose(lvec, (0, 2, 1))
                ldec = run(rotseq, "decompose", seq, flags, lm.reshape(-1, 9))
                assert all(r[3] != "none" for r in ldec), (seq, flags, ldec[:2])
                lang = np.array([[float(x) for x in r[:3]] for r in ldec])
                back = vector_matrices(seq, extrinsic, lang)
                worst_lock = max(worst_lock, np.abs(back - lvec).max())
                n += 1
    print(f"compose vs from_euler: max |diff| {worst_m:.2e}; decompose vs as_euler: "
          f"max angle diff {worst_a:.2e} rad; exact lock rebuilt to {worst_lock:.2e}; "
          f"map rows (from_euler, .inv() for frame forms) {worst_map:.2e}")
    assert worst_m < 4e-15 and worst_a < 1e-13 and worst_lock < 4e-15 and worst_map < 4e-15
    print(f"scipy check: {n} passed, 0 failed")


if __name__ == "__main__":
    main()
