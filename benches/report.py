"""Prints the BENCHMARKS.md table from criterion's medians.

Run after `cargo bench -p rotseq-benches`; reads
target/criterion/<group>/<bench>/new/estimates.json (median point
estimates, nanoseconds per iteration) and divides by the elements of each
iteration (4096 matrices, 1,000,000 in the rayon group). Ratios are within
this one run. Standard library only.
"""
import json
import os
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "target", "criterion")
N = 4096
SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]


def median(group, bench, n=N):
    # criterion writes group "a/b" to the folder "a_b".
    path = os.path.join(ROOT, group.replace("/", "_"), bench, "new", "estimates.json")
    try:
        with open(path) as f:
            return json.load(f)["median"]["point_estimate"] / n
    except FileNotFoundError:
        return None


def fmt(x):
    return "-" if x is None else f"{x:.1f}"


def ratio(a, b):
    return "-" if a is None or b is None else f"{a / b:.2f}"


floor = median("floor", "atan2x3_sqrt")
mem = median("floor", "read_72_bytes")
print(f"floor: 3 atan2 + sqrt {fmt(floor)} ns; read 72 bytes {mem:.2f} ns; "
      f"ZXY hand f64 {fmt(median('floor', 'zxy_hand_f64'))} ns vs generated "
      f"{fmt(median('floor', 'zxy_generated_f64'))} ns "
      f"(ratio {ratio(median('floor', 'zxy_generated_f64'), median('floor', 'zxy_hand_f64'))})\n")
print("| seq | floor | rotseq scalar | batch | batch (enum) | glam | nalgebra | scalar / floor | glam / scalar | nalgebra / scalar | glam / batch | batch / memory | enum / type |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for s in SEQS:
    g = f"decompose/{s}"
    sc, ba, bk = median(g, "rotseq_scalar"), median(g, "rotseq_batch"), median(g, "rotseq_batch_kind")
    gl, na = median(g, "glam"), median(g, "nalgebra_ordered")
    floor, mem = median(g, "floor_atan2x3_sqrt"), median(g, "floor_read_72_bytes")
    print(f"| {s} | {fmt(floor)} | {fmt(sc)} | {fmt(ba)} | {fmt(bk)} | {fmt(gl)} | {fmt(na)} | {ratio(sc, floor)} | "
          f"{ratio(gl, sc)} | {ratio(na, sc)} | {ratio(gl, ba)} | {ratio(ba, mem)} | {ratio(bk, ba)} |")
ea = median("decompose/ZYX", "nalgebra_euler_angles")
print(f"\nnalgebra euler_angles (ZYX): {fmt(ea)} ns\n")
print("| seq | rotseq compose | glam from_euler | glam / rotseq |")
print("|---|---|---|---|")
for s in SEQS:
    g = f"compose/{s}"
    r, gl = median(g, "rotseq"), median(g, "glam")
    print(f"| {s} | {fmt(r)} | {fmt(gl)} | {ratio(gl, r)} |")
print(f"\nnalgebra from_euler_angles (ZYX): {fmt(median('compose/ZYX', 'nalgebra_from_euler_angles'))} ns\n")
for b in ["zxy_batch", "zyz_batch", "zxy_scalar"]:
    print(f"f32 {b}: {fmt(median('f32', b))} ns")
one = median("rayon", "zxy_1M/1", 1_000_000)
two = median("rayon", "zxy_1M/2", 1_000_000)
plain = median("rayon", "zxy_1M_plain", 1_000_000)
print(f"\nrayon 1M ZXY: plain {fmt(plain)} ns, 1 thread {fmt(one)} ns, 2 threads {fmt(two)} ns, speed-up {ratio(one, two)}")
