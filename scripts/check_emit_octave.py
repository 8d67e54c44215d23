#!/usr/bin/env python3
"""Checks the MATLAB functions `rotseq emit matlab --out DIR` writes, run in
GNU Octave, against the Rust functions, for all 12 sequences x 4 forms: the
same inputs and comparisons as scripts/check_emit_numpy.py (lock flags,
angles within 4 eps, the recomposition guarantee, compose within 4 eps, and
the float32 / `single` recomposition guarantee), and the rate functions
against central differences of `rotseq compose` (the same checks as the
NumPy script: independent of the engine's rate derivation, FD_TOL, the
singular cases, single within 8 eps32 of double), the NaN rule (a NaN in
each of the 9 positions: NaN angles, locked), decompose_checked (flag 3
exactly where `rotseq decompose` refuses, as the NumPy check), and the
error messages: a 3x4 int32 is named as such, a 3x3x2x2 array is refused,
no argument gives a usage line. One Octave run does all 48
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
from check_emit_numpy import (EPS32, EPS64, RateWorst, Worst, cases,  # noqa: E402
                              check_answers, check_f32_recomposition,
                              check_rates, check_singular, checked_inputs,
                              fd_omega, inputs, lock_factor, nan_inputs,
                              rate_inputs, run, rust_accepts, rust_compose,
                              rust_decompose, singular_inputs)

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
x = dlmread('{d}/rin_{i}.txt', ' ');
[wm, wf] = rotseq_{stem}_angular_velocity(x(:, 1:3), x(:, 4:6));
[r, s] = rotseq_{stem}_angle_rates(x(:, 1:3), x(:, 7:9));
f = fopen('{d}/rout_{i}.txt', 'w'); fprintf(f, [repmat('%.17g ', 1, 9), '%d\\n'], [wm, wf, r, double(s)]'); fclose(f);
[wm, wf] = rotseq_{stem}_angular_velocity(single(x(:, 1:3)), single(x(:, 4:6)));
[r, s] = rotseq_{stem}_angle_rates(single(x(:, 1:3)), single(x(:, 7:9)));
if ~strcmp(class(wm), 'single') || ~strcmp(class(r), 'single'), error('single in, double out'); end
f = fopen('{d}/rout32_{i}.txt', 'w'); fprintf(f, [repmat('%.9g ', 1, 9), '%d\\n'], double([wm, wf, r, double(s)])'); fclose(f);
x = dlmread('{d}/sin_{i}.txt', ' ');
[r, s] = rotseq_{stem}_angle_rates(x(:, 1:3), x(:, 4:6));
f = fopen('{d}/sout_{i}.txt', 'w'); fprintf(f, '%.17g %.17g %.17g %d\\n', [r, double(s)]'); fclose(f);
x = dlmread('{d}/nan_{i}.txt', ' ');
[a, l] = rotseq_{stem}_decompose(permute(reshape(x', 3, 3, []), [2 1 3]));
f = fopen('{d}/nout_{i}.txt', 'w'); fprintf(f, '%.17g %.17g %.17g %d\\n', [a, double(l)]'); fclose(f);
x = dlmread('{d}/chk_{i}.txt', ' ');
[a, l] = rotseq_{stem}_decompose_checked(permute(reshape(x', 3, 3, []), [2 1 3]));
f = fopen('{d}/cout_{i}.txt', 'w'); fprintf(f, '%.17g %.17g %.17g %d\\n', [a, l]'); fclose(f);
"""

# Bad calls, each message (or NO ERROR) on its own line of errors.txt.
OCTAVE_ERRORS = """
calls = {{@() rotseq_zyx_vector_intrinsic_decompose(int32(zeros(3, 4))), ...
         @() rotseq_zyx_vector_intrinsic_decompose(zeros(3, 3, 2, 2)), ...
         @() rotseq_zyx_vector_intrinsic_decompose(), ...
         @() rotseq_zyx_vector_intrinsic_compose(zeros(2, 4, 'single')), ...
         @() rotseq_zyx_vector_intrinsic_angle_rates(zeros(2, 3), zeros(3, 3)), ...
         @() rotseq_zyx_vector_intrinsic_decompose_checked(true(3, 3))}};
f = fopen('{d}/errors.txt', 'w');
for k = 1:numel(calls)
  try
    calls{{k}}();
    fprintf(f, 'NO ERROR\\n');
  catch e
    fprintf(f, '%s\\n', e.message);
  end
end
fclose(f);
"""

ERRORS = [
    "rotseq_zyx_vector_intrinsic_decompose: expected a 3x3xN double or single array, got 3x4 int32",
    "rotseq_zyx_vector_intrinsic_decompose: expected a 3x3xN double or single array, got 3x3x2x2 double",
    "usage: [angles, locked] = rotseq_zyx_vector_intrinsic_decompose(m), m a 3x3xN double or single array",
    "rotseq_zyx_vector_intrinsic_compose: expected an Nx3 double or single array, got 2x4 single",
    "rotseq_zyx_vector_intrinsic_angle_rates: expected two Nx3 double or single arrays of the same size, "
    "got 2x3 double and 3x3 double",
    "rotseq_zyx_vector_intrinsic_decompose_checked: expected a 3x3xN double or single array, got 3x3 logical",
]


def write_rows(path, rows, digits=17):
    with open(path, "w") as f:
        for r in rows:
            # Octave's dlmread spells non-finite numbers NaN and Inf.
            f.write(" ".join(f"{float(x):.{digits}g}".replace("nan", "NaN").replace("inf", "Inf")
                             for x in r) + "\n")


def main():
    rotseq = sys.argv[1] if len(sys.argv) > 1 else "target/debug/rotseq"
    octave = sys.argv[2] if len(sys.argv) > 2 else "octave"
    rng = np.random.default_rng(13)
    w64, w32, wr = Worst(), Worst(), RateWorst()
    refused = checked_n = 0
    with tempfile.TemporaryDirectory() as d:
        mdir = os.path.join(d, "m")
        run(rotseq, ["emit", "matlab", "--checked", "--out", mdir], "")
        script = [f"addpath('{mdir}');"]
        data = []
        for i, (seq, form, flags) in enumerate(cases()):
            ms = inputs(rotseq, seq, flags, rng)
            ra, rl = rust_decompose(rotseq, seq, flags, ms)
            write_rows(os.path.join(d, f"in_{i}.txt"), ms.reshape(-1, 9))
            write_rows(os.path.join(d, f"ang_{i}.txt"), ra)
            script.append(OCTAVE_FORM.format(d=d, i=i, stem=f"{seq.lower()}_{form}"))
            # Rates: angles, rates, and the differenced w_m angle_rates gets
            # (in double, and rounded to single for the single check).
            angles, rates = rate_inputs(seq, rng)
            com = lambda a, seq=seq, flags=flags: rust_compose(rotseq, seq, flags, a)
            fd = fd_omega(com, form, angles, rates)
            write_rows(os.path.join(d, f"rin_{i}.txt"), np.hstack([angles, rates, fd[0]]))
            sa, sw, want = singular_inputs(seq, rng)
            write_rows(os.path.join(d, f"sin_{i}.txt"), np.hstack([sa, sw]))
            write_rows(os.path.join(d, f"nan_{i}.txt"), nan_inputs(ms).reshape(-1, 9))
            cm = checked_inputs(ms, rng)
            write_rows(os.path.join(d, f"chk_{i}.txt"), cm.reshape(-1, 9))
            data.append((ms, ra, rl, angles, rates, fd, sa, sw, want, cm, rust_accepts(rotseq, seq, flags, cm)))
        script.append(OCTAVE_ERRORS.format(d=d))
        with open(os.path.join(d, "check.m"), "w") as f:
            f.write("\n".join(script))
        subprocess.run([octave, "--no-gui", "--no-window-system", "--quiet", "--norc",
                        os.path.join(d, "check.m")], check=True, capture_output=True, text=True)
        for i, (seq, form, flags) in enumerate(cases()):
            label = f"{seq} {form} (Octave)"
            ms, ra, rl, rang, rates, fd, sa, sw, want, cm, ok = data[i]
            out = np.loadtxt(os.path.join(d, f"nout_{i}.txt"), ndmin=2)
            if not (np.isnan(out[:, :3]).all() and (out[:, 3] == 1).all()):
                sys.exit(f"FAIL {label}: a NaN entry gives {out.tolist()}")
            out = np.loadtxt(os.path.join(d, f"cout_{i}.txt"), ndmin=2)
            if not np.array_equal(out[:, 3] == 3, ~ok):
                sys.exit(f"FAIL {label}: decompose_checked flags {out[:, 3].tolist()} vs rotseq's refusals {(~ok).tolist()}")
            if not np.isnan(out[~ok, :3]).all():
                sys.exit(f"FAIL {label}: decompose_checked angles not NaN at flag 3")
            refused += int((~ok).sum())
            checked_n += len(ok)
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
            out = np.loadtxt(os.path.join(d, f"rout_{i}.txt"), ndmin=2)
            if out[:, 9].any():
                sys.exit(f"FAIL {label}: singular away from the singularity")
            check_rates(label, wr, seq, rang, rates, out[:, :3], out[:, 3:6], fd, out[:, 6:9])
            out = np.loadtxt(os.path.join(d, f"sout_{i}.txt"), ndmin=2)
            check_singular(label, wr, sa, sw, want, out[:, :3], out[:, 3] == 1)
            # single: the same velocity, and the rates from the differenced w_m
            # in single, against double (relative, times |lock| for the rates).
            o64 = np.loadtxt(os.path.join(d, f"rout_{i}.txt"), ndmin=2)
            o32 = np.loadtxt(os.path.join(d, f"rout32_{i}.txt"), ndmin=2)
            scale = np.abs(rates).max(axis=-1)
            keep = np.abs(lock_factor(seq, rang)) > 0.1
            dv = (np.abs(o32[:, :6] - o64[:, :6]).max(axis=-1) / scale).max()
            dr = (np.abs(o32[keep, 6:9] - o64[keep, 6:9]).max(axis=-1)
                  * np.abs(lock_factor(seq, rang[keep])) / scale[keep]).max()
            d32 = max(dv, dr) / EPS32
            wr.f32 = max(wr.f32, d32)
            if d32 > 8:
                sys.exit(f"FAIL {label}: single rates {d32:.3g} eps32 from double")
        with open(os.path.join(d, "errors.txt")) as f:
            got = f.read().splitlines()
        if got != ERRORS:
            sys.exit("FAIL Octave error messages:\n" + "\n".join(f"  got  {g}\n  want {w}" for g, w in zip(got, ERRORS)))
    print(f"octave double, all 48 forms: {w64}")
    print(f"octave single, all 48 forms: {w32.n} matrices: recomposition error beyond the input's "
          f"deviation {w32.excess:.3g} eps (float32)")
    print(f"octave rates, all 48 forms: {wr}")
    print("octave NaN rule: a NaN in each of the 9 positions, all 48 forms: NaN angles, locked")
    print(f"octave decompose_checked, all 48 forms: {checked_n} matrices, {refused} refused, "
          f"exactly where rotseq decompose refuses")
    print(f"octave error messages: the {len(ERRORS)} expected ones")


if __name__ == "__main__":
    main()
