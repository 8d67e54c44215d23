#!/usr/bin/env python3
"""Throughput and memory of `rotseq compose` and `rotseq decompose`.

Generates a file of random angles (seeded, so every run reads the same
bytes), composes it into a file of matrices, then times both commands over
the whole files, one process at a time (single core), output to /dev/null:

    python3 scripts/bench_cli.py                       # 3 M lines, 5 rounds
    python3 scripts/bench_cli.py --baseline /tmp/rotseq-old --lines 2000000
    python3 scripts/bench_cli.py --callgrind           # instructions a line

Reported per command: lines/s from the fastest wall time and from the
fastest CPU time (user + sys) of the rounds, and the peak resident set
(the process's VmHWM, largest of the rounds). On a shared machine wall time
suffers from the other load; CPU time much less, and the instruction counts
of --callgrind (valgrind, 100 000 lines) not at all. With --baseline
(another rotseq binary, e.g. one built from an older commit) the two are run
interleaved in every round, their ratio is reported from the fastest round
of each, and their outputs are compared byte for byte.
"""

import argparse
import hashlib
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def build():
    """Builds the release binary and returns its path."""
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "rotseq-cli"], cwd=ROOT, check=True
    )
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "rotseq")


def write_angles(path, lines):
    """Three random angles a line, radians, in `repr` (shortest) form."""
    rng = random.Random(1)
    with open(path, "w") as f:
        for _ in range(lines):
            f.write(
                "%r %r %r\n"
                % (rng.uniform(-3.14, 3.14), rng.uniform(-1.5, 1.5), rng.uniform(-3.14, 3.14))
            )


def peak_kib(pid):
    """VmHWM (peak resident set) of a running process, KiB, or 0."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


def run(cmd, out=subprocess.DEVNULL):
    """Runs cmd; returns (wall s, cpu s, peak RSS KiB).

    The peak is the process's own VmHWM, polled while it runs: ru_maxrss
    would also count this Python process, whose memory the child holds
    between fork and exec.
    """
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=out)
    peak = 0
    while True:
        pid, status, usage = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        peak = max(peak, peak_kib(p.pid))
        time.sleep(0.005)
    wall = time.perf_counter() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed")
    return wall, usage.ru_utime + usage.ru_stime, peak


def digest(cmd):
    """SHA-256 of cmd's output."""
    h = hashlib.sha256()
    with subprocess.Popen(cmd, stdout=subprocess.PIPE) as p:
        for chunk in iter(lambda: p.stdout.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def instructions(binary, args, path):
    """Instructions executed (valgrind callgrind) over the file at path."""
    out = tempfile.mktemp(prefix="callgrind.")
    r = subprocess.run(
        ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", binary, *args, path],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        check=True,
    )
    os.unlink(out)
    for line in r.stderr.splitlines():
        if "Collected" in line:
            return int(line.split()[-1].replace(",", ""))
    sys.exit("no instruction count in valgrind's output")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lines", type=int, default=3_000_000)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--binary", help="rotseq binary to measure (default: build it)")
    ap.add_argument("--baseline", help="another rotseq binary, run interleaved")
    ap.add_argument("--callgrind", action="store_true", help="also count instructions")
    ap.add_argument("--dir", help="where the input files go (default /dev/shm or a temp dir)")
    args = ap.parse_args()

    binary = args.binary or build()
    base = args.dir or ("/dev/shm" if os.path.isdir("/dev/shm") else tempfile.gettempdir())
    work = tempfile.mkdtemp(prefix="rotseq-bench.", dir=base)
    try:
        angles = os.path.join(work, "angles.txt")
        matrices = os.path.join(work, "matrices.txt")
        write_angles(angles, args.lines)
        with open(matrices, "wb") as f:
            run([binary, "compose", "ZXY", angles], out=f)
        print(f"{args.lines} lines; angles {os.path.getsize(angles) >> 20} MiB, "
              f"matrices {os.path.getsize(matrices) >> 20} MiB ({work})")
        binaries = [("new", binary)] + ([("baseline", args.baseline)] if args.baseline else [])
        commands = [("compose", ["compose", "ZXY"], angles),
                    ("decompose", ["decompose", "ZXY"], matrices)]
        for name, cmd, path in commands:
            best = {}
            for r in range(args.rounds):
                # The binary run first in a round measured about 4% slower
                # (the same binary against a copy of itself: 0.96x), so
                # the order alternates from round to round.
                for label, b in (binaries if r % 2 == 0 else binaries[::-1]):
                    wall, cpu, rss = run([b, *cmd, path])
                    w, c, r = best.get(label, (wall, cpu, rss))
                    best[label] = (min(w, wall), min(c, cpu), max(r, rss))
            for label, _ in binaries:
                wall, cpu, rss = best[label]
                print(f"{name:9} {label:8} {args.lines / wall / 1e6:5.2f} M lines/s (wall), "
                      f"{args.lines / cpu / 1e6:5.2f} M lines/s (CPU), peak RSS {rss} KiB")
            if args.baseline:
                ratio = best["baseline"][0] / best["new"][0]
                cpu_ratio = best["baseline"][1] / best["new"][1]
                same = digest([binary, *cmd, path]) == digest([args.baseline, *cmd, path])
                print(f"{name:9} new vs baseline: {ratio:.2f}x (wall), {cpu_ratio:.2f}x (CPU); "
                      f"outputs {'byte-identical' if same else 'DIFFER'}")
            if args.callgrind:
                if not shutil.which("valgrind"):
                    print("valgrind not found: no instruction counts")
                    continue
                small = os.path.join(work, "small.txt")
                n = min(args.lines, 100_000)
                with open(path) as src, open(small, "w") as dst:
                    for _, line in zip(range(n), src):
                        dst.write(line)
                for label, b in binaries:
                    print(f"{name:9} {label:8} {instructions(b, cmd, small) / n:7.0f} "
                          f"instructions a line (callgrind, {n} lines)")
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
