"""Prints the BENCHMARKS.md tables from criterion's medians.

Run after `cargo bench -p rotseq-benches`; reads
target/criterion/<group>/<bench>/new/estimates.json (median point
estimates, nanoseconds per iteration) and divides by the elements of each
iteration (4096 matrices; 1,000,000 in the rayon group, 4,000,000 in
`big`). Ratios are within this one run. Cycles are ns times the nominal
clock (`cpu MHz` of /proc/cpuinfo, or the second argument in GHz): the VM
has no cycle counter, so this is a conversion, not a count. Standard
library only.
"""
import json
import os
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "target", "criterion")
N = 4096
BIG = 4_000_000
SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]


def ghz():
    if len(sys.argv) > 2:
        return float(sys.argv[2])
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("cpu MHz"):
                    return float(line.split(":")[1]) / 1000
    except OSError:
        pass
    return None


GHZ = ghz()


def median(group, bench, n=N):
    # criterion writes group "a/b" to the folder "a_b".
    path = os.path.join(ROOT, group.replace("/", "_"), bench, "new", "estimates.json")
    try:
        with open(path) as f:
            return json.load(f)["median"]["point_estimate"] / n
    except FileNotFoundError:
        return None


def fmt(x, digits=1):
    return "-" if x is None else f"{x:.{digits}f}"


def cyc(x):
    return "-" if x is None or GHZ is None else f"{x * GHZ:.0f}"


def ratio(a, b):
    return "-" if a is None or b is None else f"{a / b:.2f}"


def both(x, digits=1):
    return f"{fmt(x, digits)} ({cyc(x)})"


print(f"Clock used for cycles: {GHZ:.2f} GHz (nominal)\n" if GHZ else "")
fl = median("floor", "atan2x3_sqrt")
rd, rw24, rw56 = median("floor", "read_72_bytes"), median("floor", "read_write_24"), median("floor", "read_write_56")
print(f"floor group, ns (cycles) per matrix: libm 3 atan2 + sqrt {both(fl)}; read 72 bytes {both(rd, 2)}; "
      f"read 72 + write 24 {both(rw24, 2)}; read 72 + write 56 {both(rw56, 2)}; ZXY hand f64 (libm) "
      f"{fmt(median('floor', 'zxy_hand_f64'))} vs generated {fmt(median('floor', 'zxy_generated_f64'))}\n")
print("ns per matrix (cycles in parentheses), 4096 matrices in L2:\n")
print("| seq | libm floor | scalar | checked | batch | batch angles | glam | nalgebra |")
print("|---|---|---|---|---|---|---|---|")
rows = []
for s in SEQS:
    g = f"decompose/{s}"
    r = {k: median(g, k) for k in ["rotseq_scalar", "rotseq_checked", "rotseq_batch", "rotseq_batch_angles",
                                   "rotseq_batch_kind", "glam", "nalgebra_ordered", "floor_atan2x3_sqrt",
                                   "floor_read_72_bytes", "floor_read_write_24"]}
    rows.append((s, r))
    print(f"| {s} | {both(r['floor_atan2x3_sqrt'])} | {both(r['rotseq_scalar'])} | {both(r['rotseq_checked'])} | "
          f"{both(r['rotseq_batch'])} | {both(r['rotseq_batch_angles'])} | {both(r['glam'])} | {both(r['nalgebra_ordered'])} |")
print("\nRatios within each sequence's group:\n")
print("| seq | glam / scalar | nalgebra / scalar | floor / scalar | checked / scalar | glam / batch | glam / angles | batch / read | angles / read+write 24 | enum / type |")
print("|---|---|---|---|---|---|---|---|---|---|")
for s, r in rows:
    sc = r["rotseq_scalar"]
    print(f"| {s} | {ratio(r['glam'], sc)} | {ratio(r['nalgebra_ordered'], sc)} | {ratio(r['floor_atan2x3_sqrt'], sc)} | "
          f"{ratio(r['rotseq_checked'], sc)} | {ratio(r['glam'], r['rotseq_batch'])} | {ratio(r['glam'], r['rotseq_batch_angles'])} | "
          f"{ratio(r['rotseq_batch'], r['floor_read_72_bytes'])} | {ratio(r['rotseq_batch_angles'], r['floor_read_write_24'])} | "
          f"{ratio(r['rotseq_batch_kind'], r['rotseq_batch'])} |")
ea = median("decompose/ZYX", "nalgebra_euler_angles")
print(f"\nnalgebra euler_angles (ZYX): {fmt(ea)} ns\n")
print("| seq | rotseq compose | rotseq compose_batch | glam from_euler | glam / rotseq | glam / batch |")
print("|---|---|---|---|---|---|")
for s in SEQS:
    g = f"compose/{s}"
    r, rb, gl = median(g, "rotseq"), median(g, "rotseq_batch"), median(g, "glam")
    print(f"| {s} | {both(r)} | {both(rb)} | {both(gl)} | {ratio(gl, r)} | {ratio(gl, rb)} |")
na = median('compose/ZYX', 'nalgebra_from_euler_angles')
print(f"\nnalgebra from_euler_angles (ZYX): {fmt(na)} ns (nalgebra / rotseq {ratio(na, median('compose/ZYX', 'rotseq'))})\n")
f = {b: median("f32", b) for b in ["zxy_batch", "zyz_batch", "zxy_batch_angles", "zxy_scalar", "zyz_scalar", "zxy_glam", "zyz_glam"]}
print("f32, ns (cycles) per matrix:\n")
print("| | ZXY | ZYZ |")
print("|---|---|---|")
print(f"| rotseq batch | {both(f['zxy_batch'])} | {both(f['zyz_batch'])} |")
print(f"| rotseq batch angles | {both(f['zxy_batch_angles'])} | - |")
print(f"| rotseq scalar | {both(f['zxy_scalar'])} | {both(f['zyz_scalar'])} |")
print(f"| glam Mat3 to_euler | {both(f['zxy_glam'])} | {both(f['zyz_glam'])} |")
print(f"| glam / rotseq scalar | {ratio(f['zxy_glam'], f['zxy_scalar'])} | {ratio(f['zyz_glam'], f['zyz_scalar'])} |")
print(f"| glam / rotseq batch | {ratio(f['zxy_glam'], f['zxy_batch'])} | {ratio(f['zyz_glam'], f['zyz_batch'])} |")
b = {k: median("big", k, BIG) for k in ["zxy_batch", "zxy_batch_angles", "read_72_bytes", "read_write_24", "read_write_56", "zxy_glam"]}
print("\nOut of cache (4,000,000 ZXY matrices, 288 MB), ns (cycles) per matrix:\n")
print("| batch | batch angles | glam | read 72 | read 72 + write 24 | read 72 + write 56 | batch / rw 56 | angles / rw 24 | angles / read | glam / batch | glam / angles |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
print(f"| {both(b['zxy_batch'])} | {both(b['zxy_batch_angles'])} | {both(b['zxy_glam'])} | {both(b['read_72_bytes'], 2)} | "
      f"{both(b['read_write_24'], 2)} | {both(b['read_write_56'], 2)} | {ratio(b['zxy_batch'], b['read_write_56'])} | "
      f"{ratio(b['zxy_batch_angles'], b['read_write_24'])} | {ratio(b['zxy_batch_angles'], b['read_72_bytes'])} | "
      f"{ratio(b['zxy_glam'], b['zxy_batch'])} | {ratio(b['zxy_glam'], b['zxy_batch_angles'])} |")
one = median("rayon", "zxy_1M/1", 1_000_000)
two = median("rayon", "zxy_1M/2", 1_000_000)
plain = median("rayon", "zxy_1M_plain", 1_000_000)
print(f"\nrayon 1M ZXY: plain {fmt(plain)} ns, 1 thread {fmt(one)} ns, 2 threads {fmt(two)} ns, speed-up {ratio(one, two)}")
