// The ES module `rotseq emit js --checked` writes, against the emitted NumPy
// module on the cases scripts/emit_js/make_cases.py writes (see there), for
// all 48 forms: the same lock flags, angles within 1e-12 (modulo 2 pi),
// compose, angular_velocity within 1e-12 (relative to the largest component
// where that is above 1), angle_rates likewise times |lock factor| (their
// conditioning near lock), the same singular flags and NaN
// exactly where NumPy has NaN; a NaN in each of the 9 positions gives NaN
// angles and the lock flag; decompose_checked gives the NumPy flags (3 for
// what is not a rotation); Arrays and Float64Arrays give the same answers;
// a wrong length throws a TypeError. Prints the largest differences per set.
//
// Run by scripts/ci/check_emit_js.sh: ROTSEQ_JS_DIR=DIR node --test
// scripts/emit_js/, DIR holding rotseq.mjs and cases.json.

import { test, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";

const TOL = 1e-12;
const dir = process.env.ROTSEQ_JS_DIR;
if (!dir) {
  throw new Error("set ROTSEQ_JS_DIR to the folder with rotseq.mjs and cases.json");
}
const mod = await import(pathToFileURL(resolve(join(dir, "rotseq.mjs"))).href);
const data = JSON.parse(readFileSync(join(dir, "cases.json"), "utf8"));

const decode = (x) => (typeof x === "string" ? Number(x) : x);
const rows = (r) => r.map((v) => v.map(decode));

function angleDiff(a, b) {
  let d = (a - b) % (2 * Math.PI);
  if (d < 0) d += 2 * Math.PI;
  return Math.min(d, 2 * Math.PI - d);
}

/** Largest difference of two vectors, relative to the larger of 1 and the expected size; NaN must match NaN. */
function diff(got, want, what) {
  assert.equal(got.length, want.length, what);
  const scale = Math.max(1, ...want.filter(Number.isFinite).map(Math.abs));
  let worst = 0;
  for (let i = 0; i < want.length; i++) {
    if (Number.isNaN(want[i])) {
      assert.ok(Number.isNaN(got[i]), `${what}: component ${i} is ${got[i]}, NumPy NaN`);
      continue;
    }
    worst = Math.max(worst, Math.abs(got[i] - want[i]) / scale);
  }
  return worst;
}

const worst = {};
function record(key, d) {
  worst[key] = Math.max(worst[key] ?? 0, d);
}

after(() => {
  for (const [k, v] of Object.entries(worst)) {
    console.log(`max difference JS vs NumPy, ${k}: ${v.toExponential(3)}`);
  }
});

test("the module exports 5 functions for each of the 48 forms, and their formulas", () => {
  assert.equal(data.forms.length, 48);
  for (const { stem } of data.forms) {
    for (const f of ["decompose", "decompose_checked", "compose", "angular_velocity", "angle_rates"]) {
      assert.equal(typeof mod[`${stem}_${f}`], "function", `${stem}_${f}`);
    }
    const fm = mod.formulas[stem];
    assert.ok(fm.matrix.includes("\\begin{bmatrix}"), stem);
    assert.equal(fm.angles.length, 3);
    assert.ok(fm.angles[1].startsWith("\\theta = \\operatorname{atan2}"), fm.angles[1]);
    assert.equal(fm.locks.length, 2);
    assert.equal(fm.sequence.toLowerCase() + "_" + fm.form, stem);
  }
  assert.equal(Object.keys(mod.formulas).length, 48);
});

for (const form of data.forms) {
  const s = form.stem;
  test(`${s}: decompose, compose, rates against NumPy`, () => {
    const decompose = mod[`${s}_decompose`];
    const compose = mod[`${s}_compose`];
    for (const [name, set] of Object.entries(form.sets)) {
      const ms = rows(set.m);
      const want = rows(set.angles);
      const composed = rows(set.compose);
      ms.forEach((m, i) => {
        const got = decompose(m);
        assert.equal(got.locked, set.locked[i], `${s} ${name} ${i}: lock flag on ${m}`);
        assert.deepEqual(decompose(Float64Array.from(m)), got, `${s}: Float64Array differs`);
        let d = 0;
        for (let j = 0; j < 3; j++) d = Math.max(d, angleDiff(got.angles[j], want[i][j]));
        record(`decompose ${name}`, d);
        assert.ok(d <= TOL, `${s} ${name} ${i}: angles ${got.angles} vs NumPy ${want[i]} (${d})`);
        const c = compose(want[i]);
        assert.equal(c.length, 9);
        const dc = diff(c, composed[i], `${s} compose`);
        record(`compose ${name}`, dc);
        assert.ok(dc <= TOL, `${s} ${name} ${i}: compose differs by ${dc}`);
      });
    }
    const v = form.velocity;
    const [va, vr, vm, vf, vb] = [v.angles, v.rates, v.moving, v.fixed, v.back].map(rows);
    // The rates' own error grows like eps / |lock factor| (cos a2 Cardan,
    // sin a2 Euler: docs/EMIT.md), so near lock two libms' sin and cos
    // differ by that much: the difference is compared times the factor.
    const euler = s[0] === s[2];
    va.forEach((a, i) => {
      const w = mod[`${s}_angular_velocity`](a, vr[i]);
      const dv = Math.max(diff(w.moving, vm[i], `${s} moving`), diff(w.fixed, vf[i], `${s} fixed`));
      record("angular_velocity", dv);
      assert.ok(dv <= TOL, `${s} ${i}: angular velocity differs by ${dv}`);
      const r = mod[`${s}_angle_rates`](a, vm[i]);
      assert.equal(r.singular, v.singular[i]);
      const raw = diff(r.rates, vb[i], `${s} rates`);
      const lock = Math.abs(euler ? Math.sin(a[1]) : Math.cos(a[1]));
      const dr = raw * Math.min(1, lock);
      record("angle_rates (raw, near lock up to 1e-8 from it)", raw);
      record("angle_rates times |lock factor|", dr);
      assert.ok(dr <= TOL, `${s} ${i}: angle rates differ by ${raw} (${dr} times the lock factor): ${r.rates} vs ${vb[i]}`);
    });
    const g = form.singular;
    const [ga, gw, gr] = [g.angles, g.omega, g.rates].map(rows);
    ga.forEach((a, i) => {
      const r = mod[`${s}_angle_rates`](Float64Array.from(a), gw[i]);
      assert.equal(r.singular, g.singular[i], `${s}: singular at ${a}, ${gw[i]}`);
      const nan = gr[i].map(Number.isNaN);
      assert.deepEqual(r.rates.map(Number.isNaN), nan, `${s}: NaN rates ${r.rates} vs NumPy ${gr[i]}`);
    });
  });

  test(`${s}: a NaN in each of the 9 entries gives NaN angles and the lock flag`, () => {
    const ms = rows(form.nan.m);
    assert.equal(ms.length, 9);
    ms.forEach((m, k) => {
      assert.ok(Number.isNaN(m[k]));
      const got = mod[`${s}_decompose`](m);
      assert.equal(got.locked, true, `${s}: NaN at ${k} not flagged`);
      assert.ok(got.angles.every(Number.isNaN), `${s}: NaN at ${k} gives ${got.angles}`);
      const c = mod[`${s}_decompose_checked`](m);
      assert.equal(c.flag, 3);
    });
  });

  test(`${s}: decompose_checked flags what is not a rotation as NumPy does`, () => {
    const ms = rows(form.checked.m);
    const want = rows(form.checked.angles);
    let threes = 0;
    ms.forEach((m, i) => {
      const got = mod[`${s}_decompose_checked`](m);
      assert.equal(got.flag, form.checked.flag[i], `${s}: flag on ${m}`);
      if (got.flag === 3) {
        threes++;
        assert.ok(got.angles.every(Number.isNaN) && !got.locked);
      } else {
        assert.equal(got.locked, got.flag === 1);
        assert.deepEqual(got.angles, mod[`${s}_decompose`](m).angles);
        for (let j = 0; j < 3; j++) assert.ok(angleDiff(got.angles[j], want[i][j]) <= TOL);
      }
    });
    assert.equal(threes, 8);
  });
}

test("a wrong length is a TypeError naming the function and what it got", () => {
  assert.throws(() => mod.zyx_vector_intrinsic_decompose([1, 0, 0]),
    { name: "TypeError", message: "zyx_vector_intrinsic_decompose: expected a matrix of 9 numbers, row-major, got length 3" });
  assert.throws(() => mod.zyx_vector_intrinsic_compose(undefined), TypeError);
  assert.throws(() => mod.zyx_vector_intrinsic_angle_rates([0, 0, 0], [1, 2]), /omega_moving of 3 numbers, got length 2/);
});
