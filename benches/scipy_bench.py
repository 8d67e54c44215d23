"""SciPy's figures for BENCHMARKS.md: ns per matrix, median of repeats.

    python3 -m venv v && v/bin/pip install -r benches/requirements.txt
    v/bin/python benches/scipy_bench.py [N]

The matrices are random rotations (N = 100,000 by default). SciPy's
`as_euler("XYZ")` (upper case) is the intrinsic sequence of vector
rotations, rotseq's vector intrinsic form, the one the Rust benchmarks
compare. Two figures per sequence: from the matrices
(`Rotation.from_matrix(m).as_euler(seq)`, what a user with matrices pays)
and from a prebuilt Rotation (`as_euler` alone; SciPy stores quaternions).
"""
import sys
import timeit

import numpy as np
from scipy.spatial.transform import Rotation

SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]


def per_matrix(stmt, n, repeat=7):
    times = timeit.repeat(stmt, number=1, repeat=repeat)
    return float(np.median(times)) / n * 1e9


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    import scipy

    print(f"scipy {scipy.__version__}, numpy {np.__version__}, N = {n}")
    m = Rotation.random(n, random_state=7).as_matrix()
    r = Rotation.from_matrix(m)
    print("| seq | from_matrix + as_euler | as_euler (prebuilt) |")
    print("|---|---|---|")
    for s in SEQS:
        full = per_matrix(lambda: Rotation.from_matrix(m).as_euler(s), n)
        only = per_matrix(lambda: r.as_euler(s), n)
        print(f"| {s} | {full:.1f} | {only:.1f} |")


if __name__ == "__main__":
    main()
