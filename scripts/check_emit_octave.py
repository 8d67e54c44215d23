#!/usr/bin/env python3
"""Checks the MATLAB functions `rotseq emit matlab --out DIR` writes, run in
GNU Octave, against the Rust functions, for all 12 sequences x 4 forms: the
same inputs and comparisons as scripts/check_emit_numpy.py (lock flags,
angles within 4 eps, the recomposition guarantee, compose within 4 eps, and
the float32 / `single` recomposition guarantee). One Octave run does all 48
forms: Python writes the inputs as text with 17 significant digits (exact
for float64), Octave writes its answers likewise.

Usage: python3 scripts/check_emit_octave.py path/to/rotseq [path/to/octave]
"""

import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_emit_numpy import (EPS64, Worst, cases, check_answers,  # noqa: E402
                              check_f32_recomposition, inputs, run,
                              rust_compose, rust_decompose)

# Per form: read N x 9 row-major rows, decompose in double and single,
# compose the Rust angles; write angles and flags, and compose's 9 entries.
OCTAVE_FORM = """
x = dlmread('{d}/in_{i}.txt', ' ');
m = permute(reshape(x', 3, 3, []), [2 1 3]);
[a, l] = rotseq_{stem}_decompose(m);
f = fopen('{d}/dec_{i}.txt', 'w'); fprintf(f, '%.17g %.17g %.17g %d\\n', [a, double(l)]'); fclose(f);
[a, l] = rotseq_{stem}_decompose(single(m));
if ~strcmp(class(a), 'single'), error('single in, %s out', class(a)); end
f = fopen('{d}/dec32_{i}.txt', 'w'); fprintf(f, '%.9g %.9g %.9g %d\\n', [double(a), double(l)]'); fclose(f);
r = dlmread('{d}/ang_{i}.txt', ' ');
c = rotseq_{stem}_compose(r);
c = reshape(permute(c, [2 1 3]), 9, [])';
f = fopen('{d}/com_{i}.txt', 'w'); fprintf(f, [repmat('%.17g ', 1, 8), '%.17g\\n'], c'); fclose(f);
"""


def write_rows(path, rows, digits=17):
    with open(path, "w") as f:
        for r in rows:
            f.write(" ".join(f"{float(x):.{digits}g}" for x in r) + "\n")


def main():
    rotseq = sys.argv[1] if len(sys.argv) > 1 else "target/debug/rotseq"
    octave = sys.argv[2] if len(sys.argv) > 2 else "octave"
    rng = np.random.default_rng(13)
    w64, w32 = Worst(), Worst()
    with tempfile.TemporaryDirectory() as d:
        mdir = os.path.join(d, "m")
        run(rotseq, ["emit", "matlab", "--out", mdir], "")
        script = [f"addpath('{mdir}');"]
        data = []
        for i, (seq, form, flags) in enumerate(cases()):
            ms = inputs(rotseq, seq, flags, rng)
            ra, rl = rust_decompose(rotseq, seq, flags, ms)
            write_rows(os.path.join(d, f"in_{i}.txt"), ms.reshape(-1, 9))
            write_rows(os.path.join(d, f"ang_{i}.txt"), ra)
            script.append(OCTAVE_FORM.format(d=d, i=i, stem=f"{seq.lower()}_{form}"))
            data.append((ms, ra, rl))
        with open(os.path.join(d, "check.m"), "w") as f:
            f.write("\n".join(script))
        subprocess.run([octave, "--no-gui", "--no-window-system", "--quiet", "--norc",
                        os.path.join(d, "check.m")], check=True, capture_output=True, text=True)
        for i, (seq, form, flags) in enumerate(cases()):
            label = f"{seq} {form} (Octave)"
            ms, ra, rl = data[i]
            out = np.loadtxt(os.path.join(d, f"dec_{i}.txt"), ndmin=2)
            angles, locked = out[:, :3], out[:, 3] == 1
            check_answers(label, w64, ms, angles, locked, ra, rl, rust_compose(rotseq, seq, flags, angles))
            com = np.loadtxt(os.path.join(d, f"com_{i}.txt"), ndmin=2).reshape(-1, 3, 3)
            c = np.abs(com - rust_compose(rotseq, seq, flags, ra)).max() / EPS64
            w64.compose = max(w64.compose, c)
            if c > 4:
                sys.exit(f"FAIL {label}: compose differs from rotseq compose by {c:.3g} eps")
            out32 = np.loadtxt(os.path.join(d, f"dec32_{i}.txt"), ndmin=2)
            a32 = out32[:, :3].astype(np.float32)
            # %.9g round-trips float32: a32 is exactly what Octave computed.
            check_f32_recomposition(label, w32, ms.astype(np.float32), a32,
                                    rust_compose(rotseq, seq, flags, a32))
    print(f"octave double, all 48 forms: {w64}")
    print(f"octave single, all 48 forms: {w32.n} matrices: recomposition error beyond the input's "
          f"deviation {w32.excess:.3g} eps (float32)")


if __name__ == "__main__":
    main()
