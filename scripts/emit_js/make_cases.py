#!/usr/bin/env python3
"""Writes the cases and the expected answers the JavaScript module `rotseq
emit js` is checked against (scripts/emit_js/emit.test.mjs), computed by the
NumPy module `rotseq emit numpy --checked`, itself checked against the Rust
functions by scripts/check_emit_numpy.py.

Per form (all 12 sequences x 4 forms), on the sets of check_emit_numpy.py
(the same generator `inputs`: 200 uniform rotations, 16 per singular value
at 1e-1 ... 1e-16 from it with 2 eps of entry noise, 10 per singular value
exactly at lock, the a3 pair exactly zero):

- decompose: the NumPy angles and lock flags;
- compose: the NumPy compose of those angles;
- angular_velocity, angle_rates: rate_inputs (100 random, 8 per singular
  value at 1e-1 ... 1e-8 from it) and singular_inputs (Euler at sin(0) = 0,
  a 1e300 w_m next to lock, NaN and infinite components);
- decompose with a NaN in each of the 9 positions of a rotation (the NaN
  rule: NaN angles and the lock flag);
- decompose_checked on rotations, exact-lock rotations, multiples (3 m,
  1e-20 m), reflections (-m), rotations with 1e-5 added to one entry
  (outside the 1e-6 tolerance) and 1e-8 (inside), and infinite entries.

JSON has no NaN or infinity: they are written as the strings "NaN",
"Infinity", "-Infinity", and floats in Python's shortest round-trip form.

Usage: python3 scripts/emit_js/make_cases.py path/to/rotseq OUT_DIR
(OUT_DIR gets rotseq_emitted.py and cases.json)
"""

import importlib.util
import json
import os
import sys
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from check_emit_numpy import cases, inputs, rate_inputs, run, singular_inputs  # noqa: E402


def num(x):
    x = float(x)
    if np.isnan(x):
        return "NaN"
    if np.isinf(x):
        return "Infinity" if x > 0 else "-Infinity"
    return x


def rows(a, width):
    return [[num(x) for x in r] for r in np.asarray(a, dtype=np.float64).reshape(-1, width)]


def checked_inputs(ms, rng):
    """Rotations and what rotseq's checked path refuses, with the expected flag
    computed by the emitted NumPy checked decompose (asserted by kind here)."""
    pick = ms[rng.choice(200, 4, replace=False)]
    exact = ms[-1:]
    out = [pick, exact, 3 * pick[:2], 1e-20 * pick[:1], -pick[:2]]
    far = pick[:2].copy()
    far[:, 0, 1] += 1e-5
    near = pick[:2].copy()
    near[:, 1, 2] += 1e-8
    inf = pick[:1].copy()
    inf[0, 2, 2] = np.inf
    out += [far, near, inf]
    kinds = ["rotation"] * 5 + ["not"] * 5 + ["not"] * 2 + ["rotation"] * 2 + ["not"]
    return np.concatenate(out), kinds


def main():
    rotseq, out_dir = sys.argv[1], sys.argv[2]
    # NumPy warns of inf * 0 on the infinite inputs, whose answers are the point.
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "rotseq_emitted.py")
    with open(path, "w") as f:
        f.write(run(rotseq, ["emit", "numpy", "--checked"], ""))
    spec = importlib.util.spec_from_file_location("rotseq_emitted", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    rng = np.random.default_rng(28)
    forms = []
    for seq, form, flags in cases():
        stem = f"{seq.lower()}_{form}"
        f = {name: getattr(mod, f"{stem}_{name}") for name in
             ["decompose", "decompose_checked", "compose", "angular_velocity", "angle_rates"]}
        ms = inputs(rotseq, seq, flags, rng)
        n_uniform, n_near = 200, 32
        sets = {"uniform": slice(0, n_uniform), "near": [], "exact": []}
        # inputs() appends, per singular value, 16 near then 10 exact.
        i = n_uniform
        for _ in range(2):
            sets["near"] += list(range(i, i + 16))
            sets["exact"] += list(range(i + 16, i + 26))
            i += 26
        assert i == len(ms) and len(sets["near"]) == n_near
        angles, locked = f["decompose"](ms)
        rates_a, rates = rate_inputs(seq, rng)
        wm, wf = f["angular_velocity"](rates_a, rates)
        back, singular = f["angle_rates"](rates_a, wm)
        sa, sw, want = singular_inputs(seq, rng)
        sback, ssing = f["angle_rates"](sa, sw)
        assert np.array_equal(ssing, want)
        nan_ms = np.repeat(ms[:1], 9, axis=0)
        for k in range(9):
            nan_ms[k, k // 3, k % 3] = np.nan
        nan_a, nan_l = f["decompose"](nan_ms)
        assert np.isnan(nan_a).all() and nan_l.all(), stem
        cm, kinds = checked_inputs(ms, rng)
        ca, cflag = f["decompose_checked"](cm)
        want_not = np.array([k == "not" for k in kinds])
        assert np.array_equal(cflag == 3, want_not), (stem, cflag.tolist())
        sets_out = {}
        for name, idx in sets.items():
            sel = ms[idx]
            sets_out[name] = {
                "m": rows(sel, 9),
                "angles": rows(angles[idx], 3),
                "locked": [bool(x) for x in locked[idx]],
                "compose": rows(f["compose"](angles[idx]), 9),
            }
        forms.append({
            "stem": stem,
            "sets": sets_out,
            "velocity": {"angles": rows(rates_a, 3), "rates": rows(rates, 3),
                         "moving": rows(wm, 3), "fixed": rows(wf, 3),
                         "back": rows(back, 3), "singular": [bool(x) for x in singular]},
            "singular": {"angles": rows(sa, 3), "omega": rows(sw, 3),
                         "rates": rows(sback, 3), "singular": [bool(x) for x in ssing]},
            "nan": {"m": rows(nan_ms, 9)},
            "checked": {"m": rows(cm, 9), "angles": rows(ca, 3), "flag": [int(x) for x in cflag]},
        })
    with open(os.path.join(out_dir, "cases.json"), "w") as fh:
        json.dump({"forms": forms}, fh)
    n = sum(len(s["m"]) for fm in forms for s in fm["sets"].values())
    print(f"{len(forms)} forms, {n} matrices, cases in {out_dir}/cases.json")


if __name__ == "__main__":
    main()
