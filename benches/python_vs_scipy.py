"""rotseq's Python package against SciPy's Rotation, in one run on the same
arrays: speed (best of several runs each) and accuracy.

    pip install ./python            # release build, as maturin does by default
    python benches/python_vs_scipy.py [--n 1000000] [--repeat 5]

A benchmark, not a test: it prints, it asserts nothing. BENCHMARKS.md
("Python") has the numbers of one run and the machine.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

import rotseq

EPS = np.finfo(np.float64).eps


def best(f, repeat):
    f()  # warm-up: first-touch page faults, thread pool start
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def wrapped(d):
    return (d + np.pi) % (2 * np.pi) - np.pi


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--n", type=int, default=1_000_000)
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args()
    n, rep = args.n, args.repeat

    print("## Machine and versions")
    print(f"- CPU: {cpu_model()}, {os.cpu_count()} logical cores, rotseq batch path: {rotseq.simd_level()}")
    if hasattr(os, "getloadavg"):
        print("- load average at start: {:.2f} {:.2f} {:.2f}".format(*os.getloadavg()))
    print(f"- Python {platform.python_version()}, NumPy {np.__version__}, SciPy {scipy.__version__}, rotseq {rotseq.__version__}")
    print(f"- {n} random rotations (Rotation.random, seed 0), float64; best of {rep} runs")
    print()

    rot = Rotation.random(n, random_state=0)
    m = rot.as_matrix()
    m32 = m.astype(np.float32)
    rng = np.random.default_rng(1)
    angles = rng.uniform(-np.pi, np.pi, size=(n, 3))

    print("## Speed")
    print()
    print("| operation | seq | rotseq ms | SciPy ms | ratio |")
    print("|---|---|---:|---:|---:|")
    for seq in ["XYZ", "zxz"]:
        t_ours = best(lambda: rotseq.as_euler(m, seq), rep)
        t_full = best(lambda: Rotation.from_matrix(m).as_euler(seq), rep)
        t_pre = best(lambda: rot.as_euler(seq), rep)
        t_ours32 = best(lambda: rotseq.as_euler(m32, seq), rep)
        print(f"| `rotseq.as_euler(m)` vs `Rotation.from_matrix(m).as_euler()` | {seq} | {t_ours * 1e3:.1f} | {t_full * 1e3:.1f} | {t_full / t_ours:.1f}x |")
        print(f"| `rotseq.as_euler(m)` vs prebuilt `r.as_euler()` | {seq} | {t_ours * 1e3:.1f} | {t_pre * 1e3:.1f} | {t_pre / t_ours:.1f}x |")
        print(f"| `rotseq.as_euler(m32)` (float32) vs `Rotation.from_matrix(m).as_euler()` | {seq} | {t_ours32 * 1e3:.1f} | {t_full * 1e3:.1f} | {t_full / t_ours32:.1f}x |")
        t_fe = best(lambda: rotseq.from_euler(seq, angles), rep)
        t_sfe = best(lambda: Rotation.from_euler(seq, angles).as_matrix(), rep)
        print(f"| `rotseq.from_euler` vs `Rotation.from_euler().as_matrix()` | {seq} | {t_fe * 1e3:.1f} | {t_sfe * 1e3:.1f} | {t_sfe / t_fe:.1f}x |")
        t_c = best(lambda: rotseq.compose(angles, seq.upper()), rep)
        print(f"| `rotseq.compose` (frame-intrinsic) vs the same | {seq.upper()} | {t_c * 1e3:.1f} | {t_sfe * 1e3:.1f} | {t_sfe / t_c:.1f}x |")
    print()

    print("## How the checked decomposition runs (rotseq._rotseq.decompose, ZXY frame-intrinsic)")
    print()
    print("| strategy | ms | ns/matrix |")
    print("|---|---:|---:|")
    for strategy, what in [
        ("auto", "checked batch (decompose_batch_checked) per 4096-block, rayon threads (the default)"),
        ("serial", "checked batch per block, one thread"),
        ("per-element", "SequenceKind::decompose (scalar, checked) per matrix, one thread"),
        ("unchecked", "batch only, no check, one thread (not offered in the API)"),
    ]:
        t = best(lambda: rotseq._rotseq.decompose(m, "ZXY", "frame-intrinsic", False, strategy), rep)
        print(f"| {strategy}: {what} | {t * 1e3:.1f} | {t / n * 1e9:.1f} |")
    print()

    print("## Agreement with SciPy (as_euler, all 24 conventions, the same matrices)")
    print()
    seqs = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
    worst_far = worst_all = 0.0
    k = min(n, 200_000)
    for seq in seqs + [s.lower() for s in seqs]:
        form = "vector-intrinsic" if seq.isupper() else "vector-extrinsic"
        d = rotseq.decompose(m[:k], seq, form)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            theirs = rot[:k].as_euler(seq)
        diff = np.abs(wrapped(d.angles - theirs)).max(axis=1)
        far = d.singularity_distance > 1e-2
        worst_far = max(worst_far, diff[far].max())
        worst_all = max(worst_all, diff.max())
    print(f"- max |rotseq - SciPy| (mod 2 pi), singularity distance > 1e-2: {worst_far:.2e} rad")
    print(f"- max over all {k} matrices (some within 1e-3 of lock): {worst_all:.2e} rad")
    print()

    print("## Near gimbal lock: rebuild error beyond the input's deviation from orthonormality")
    print()
    worst_ours = worst_scipy = 0.0
    g = np.random.default_rng(2)
    for seq in seqs + [s.lower() for s in seqs]:
        cnt = 20_000
        a = g.uniform(-np.pi, np.pi, size=(cnt, 3))
        lock = [0.0, np.pi] if seq[0].upper() == seq[2].upper() else [np.pi / 2, -np.pi / 2]
        a[:, 1] = g.choice(lock, size=cnt) + 10.0 ** g.uniform(-16, -4, size=cnt) * g.choice([-1.0, 1.0], size=cnt)
        mm = Rotation.from_euler(seq, a).as_matrix() + g.normal(scale=2 * EPS, size=(cnt, 3, 3))
        dev = np.abs(mm @ np.swapaxes(mm, 1, 2) - np.eye(3)).max(axis=(1, 2))
        ours = rotseq.from_euler(seq, rotseq.as_euler(mm, seq))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            theirs = Rotation.from_euler(seq, Rotation.from_matrix(mm).as_euler(seq)).as_matrix()
        worst_ours = max(worst_ours, (np.abs(ours - mm).max(axis=(1, 2)) - dev).max())
        worst_scipy = max(worst_scipy, (np.abs(theirs - mm).max(axis=(1, 2)) - dev).max())
    print("- 20000 matrices per convention within 1e-16..1e-4 of lock, noise 2 eps, all 24 conventions")
    print(f"- rotseq: {worst_ours:.2e} ({worst_ours / EPS:.1f} eps; guarantee 4 eps)")
    print(f"- SciPy:  {worst_scipy:.2e} ({worst_scipy / EPS:.2e} eps)")


if __name__ == "__main__":
    main()
