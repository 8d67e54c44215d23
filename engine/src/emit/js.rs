//! The JavaScript ES module (and its TypeScript declarations): one matrix per call, 9 numbers row-major, no dependencies.
//!
//! JavaScript numbers are IEEE doubles and `Math.atan2`, `Math.sqrt` are
//! the usual functions, so the module runs the plan's steps as the C
//! double code does; only the libm behind `Math.sin`, `Math.atan2` is the
//! engine's own (V8's fdlibm port), a few ulps from glibc's at most.

use super::{Function, Options, Plan, Precision, Syntax, angle_call, header_lines, numbered};
use crate::derive::LockAt;

/// How the module indexes tIJ.
const INDEXING: &str = "m[3*i + j] = t(i+1)(j+1), zero-based, 9 numbers row-major";

/// The JavaScript spelling: plain doubles, a flat row-major matrix.
struct Js;

impl Syntax for Js {
    fn entry(&self, row: usize, col: usize) -> String {
        format!("m[{}]", 3 * row + col)
    }
    fn times(&self) -> &'static str {
        "*"
    }
    fn number(&self, n: u64) -> String {
        n.to_string()
    }
    fn assign(&self, name: &str, value: &str) -> String {
        format!("  const {name} = {value};\n")
    }
    fn sqrt(&self) -> String {
        "Math.sqrt".into()
    }
    fn atan2(&self) -> String {
        "Math.atan2".into()
    }
    fn lock(&self) -> String {
        self.assign("locked", "!(h > LOCK_THRESHOLD)")
    }
    fn scale(&self) -> String {
        "h <= 1 ? 1 : 1 / h".into()
    }
    fn unless_locked(&self, name: &str, value: &str, fallback: u64) -> String {
        self.assign(name, &format!("locked ? {fallback} : {value}"))
    }
    fn angle(&self, name: &str, y: &str, x: &str, guarded: bool) -> String {
        angle_call(self, name, &format!("atan2InRange({y}, {x})"), guarded)
    }
    fn any_nan(&self) -> String {
        let tests: Vec<String> = (0..9).map(|k| format!("Number.isNaN(m[{k}])")).collect();
        format!(
            "  const bad = {}\n    || {};\n",
            tests[..5].join(" || "),
            tests[5..].join(" || ")
        )
    }
}

/// A JSDoc block of `lines`, indented by `indent`.
fn jsdoc(out: &mut String, lines: &[String], indent: &str) {
    out.push_str(&format!("{indent}/**\n"));
    for l in lines {
        out.push_str(&format!("{indent} * {l}\n").replace(" * \n", " *\n"));
    }
    out.push_str(&format!("{indent} */\n"));
}

/// A JavaScript string literal (JSON's escapes are JavaScript's).
fn string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The doc block and signature of each function, shared by the module and
/// its declarations: (doc lines, name, parameters, TypeScript parameters,
/// TypeScript result).
struct Sig {
    doc: Vec<String>,
    name: String,
    params: &'static str,
    ts_params: &'static str,
    ts_result: &'static str,
}

fn signatures(p: &Plan, opts: &Options) -> Vec<(Function, bool, Sig)> {
    let r = &p.rates;
    let mut v = Vec::new();
    let mut doc = p.decompose_doc(INDEXING);
    doc.push(String::new());
    doc.push("@param m 9 numbers, row-major (an Array or a Float64Array).".into());
    doc.push(
        "@returns angles [a1, a2, a3] in radians; locked true at gimbal lock (and for NaN input)."
            .into(),
    );
    v.push((
        Function::Decompose,
        false,
        Sig {
            doc,
            name: format!("{}_decompose", p.stem),
            params: "m",
            ts_params: "m: ArrayLike<number>",
            ts_result: "Decomposition",
        },
    ));
    if opts.checked {
        v.push((
            Function::Decompose,
            true,
            Sig {
                doc: vec![
                    format!(
                        "{}, {}: decompose, after checking that m is a rotation as rotseq's checked decompose does:",
                        p.sequence.name(),
                        p.form.label()
                    ),
                    format!(
                        "every entry finite, det m >= 0, every entry of M M^T - I within TOLERANCE ({}).",
                        Precision::F64.tolerance()
                    ),
                    String::new(),
                    "@param m 9 numbers, row-major (an Array or a Float64Array).".into(),
                    "@returns flag 3 and NaN angles when m is not a rotation; else decompose's answer, flag 0 or 1.".into(),
                ],
                name: format!("{}_decompose_checked", p.stem),
                params: "m",
                ts_params: "m: ArrayLike<number>",
                ts_result: "CheckedDecomposition",
            },
        ));
    }
    let mut doc = p.compose_doc();
    doc.push(String::new());
    doc.push("@param angles [a1, a2, a3] in radians (an Array or a Float64Array).".into());
    doc.push("@returns the matrix, 9 numbers row-major.".into());
    v.push((
        Function::Compose,
        false,
        Sig {
            doc,
            name: format!("{}_compose", p.stem),
            params: "angles",
            ts_params: "angles: ArrayLike<number>",
            ts_result: "Matrix9",
        },
    ));
    let mut doc = r.velocity_doc(p);
    doc.push(String::new());
    doc.push("@param angles [a1, a2, a3] in radians.".into());
    doc.push("@param rates [da1, da2, da3].".into());
    doc.push(
        "@returns moving (body) and fixed (space) coordinates of the angular velocity.".into(),
    );
    v.push((
        Function::AngularVelocity,
        false,
        Sig {
            doc,
            name: format!("{}_angular_velocity", p.stem),
            params: "angles, rates",
            ts_params: "angles: ArrayLike<number>, rates: ArrayLike<number>",
            ts_result: "AngularVelocity",
        },
    ));
    let mut doc = r.rates_doc(
        p,
        "Then singular is true and the rates are NaN; NaN or infinite input gives NaN rates, singular false.",
    );
    doc.push(String::new());
    doc.push("@param angles [a1, a2, a3] in radians.".into());
    doc.push("@param omega_moving the angular velocity in moving coordinates.".into());
    doc.push("@returns rates [da1, da2, da3]; singular as rotseq's RatesError::Singular.".into());
    v.push((
        Function::AngleRates,
        false,
        Sig {
            doc,
            name: format!("{}_angle_rates", p.stem),
            params: "angles, omega_moving",
            ts_params: "angles: ArrayLike<number>, omega_moving: ArrayLike<number>",
            ts_result: "AngleRates",
        },
    ));
    v.retain(|(f, _, _)| opts.has(*f));
    v
}

fn decompose_body(out: &mut String, p: &Plan, name: &str) {
    out.push_str(&format!("  matrix(m, \"{name}\");\n"));
    Js.steps(out, &p.steps);
    out.push_str(concat!(
        "  if (bad) {\n",
        "    return { angles: [NaN, NaN, NaN], locked: true };\n",
        "  }\n",
        "  return { angles: [a1, a2, a3], locked };\n",
    ));
}

fn checked_body(out: &mut String, p: &Plan, name: &str) {
    out.push_str(&format!(
        "  matrix(m, \"{name}\");\n\
         \x20 if (!isRotation(m)) {{\n\
         \x20   return {{ angles: [NaN, NaN, NaN], locked: false, flag: 3 }};\n\
         \x20 }}\n\
         \x20 const d = {}_decompose(m);\n\
         \x20 return {{ angles: d.angles, locked: d.locked, flag: d.locked ? 1 : 0 }};\n",
        p.stem
    ));
}

fn compose_body(out: &mut String, p: &Plan, name: &str) {
    out.push_str(&format!("  vector(angles, \"{name}\", \"angles\");\n"));
    let all: Vec<&super::Expr> = p.compose.iter().flatten().collect();
    used_trig(out, &all);
    out.push_str("  return [\n");
    for row in &p.compose {
        for e in row {
            out.push_str(&format!("    {},\n", Js.expr(e)));
        }
    }
    out.push_str("  ];\n");
}

/// Declarations of `s1..c3` that the expressions do not use are left out
/// (a linter would flag them; unlike C there is no `(void)`).
fn used_trig(out: &mut String, exprs: &[&super::Expr]) {
    use super::Atom;
    for i in 0..3 {
        let n = i + 1;
        let uses = |want: fn(usize) -> Atom| {
            exprs
                .iter()
                .any(|e| e.0.iter().any(|p| p.atoms.contains(&want(i))))
        };
        if uses(Atom::Sin) {
            out.push_str(&format!("  const s{n} = Math.sin(angles[{i}]);\n"));
        }
        if uses(Atom::Cos) {
            out.push_str(&format!("  const c{n} = Math.cos(angles[{i}]);\n"));
        }
    }
}

fn velocity_body(out: &mut String, p: &Plan, name: &str) {
    let r = &p.rates;
    out.push_str(&format!(
        "  vector(angles, \"{name}\", \"angles\");\n  vector(rates, \"{name}\", \"rates\");\n"
    ));
    let all: Vec<&super::Expr> = r.omega_moving.iter().chain(&r.omega_fixed).collect();
    used_trig(out, &all);
    for i in 0..3 {
        if all
            .iter()
            .any(|e| e.0.iter().any(|p| p.atoms.contains(&super::Atom::Rate(i))))
        {
            out.push_str(&format!("  const d{n} = rates[{i}];\n", n = i + 1));
        }
    }
    for (v, e) in numbered([("wm", &r.omega_moving), ("wf", &r.omega_fixed)]) {
        out.push_str(&Js.assign(&v, &Js.expr(e)));
    }
    out.push_str("  return { moving: [wm0, wm1, wm2], fixed: [wf0, wf1, wf2] };\n");
}

fn rates_body(out: &mut String, p: &Plan, name: &str) {
    let r = &p.rates;
    out.push_str(&format!(
        "  vector(angles, \"{name}\", \"angles\");\n  vector(omega_moving, \"{name}\", \"omega_moving\");\n"
    ));
    for i in 0..3 {
        out.push_str(&format!("  const w{n} = omega_moving[{i}];\n", n = i + 1));
    }
    let mut all: Vec<&super::Expr> = r.whole.iter().chain(&r.over).collect();
    let lock = super::Expr(vec![super::Product {
        negative: false,
        coef: 1,
        atoms: vec![r.lock],
    }]);
    all.push(&lock);
    used_trig(out, &all);
    out.push_str(&format!("  const lock = {};\n", Js.atom(r.lock)));
    for (v, e) in numbered([("whole", &r.whole), ("over", &r.over)]) {
        out.push_str(&Js.assign(&v, &Js.expr(e)));
    }
    out.push_str(concat!(
        "  const r0 = whole0 + over0 / lock;\n",
        "  const r1 = whole1 + over1 / lock;\n",
        "  const r2 = whole2 + over2 / lock;\n",
        "  const finite = Number.isFinite(angles[0]) && Number.isFinite(angles[1]) && Number.isFinite(angles[2])\n",
        "    && Number.isFinite(w1) && Number.isFinite(w2) && Number.isFinite(w3);\n",
        "  const singular = finite\n",
        "    && (lock === 0 || !(Number.isFinite(r0) && Number.isFinite(r1) && Number.isFinite(r2)));\n",
        "  if (!finite || singular) {\n",
        "    return { rates: [NaN, NaN, NaN], singular };\n",
        "  }\n",
        "  return { rates: [r0, r1, r2], singular: false };\n",
    ));
}

fn lock_value(at: LockAt) -> &'static str {
    match at {
        LockAt::HalfPi => "1.5707963267948966",
        LockAt::MinusHalfPi => "-1.5707963267948966",
        LockAt::Zero => "0",
        LockAt::Pi => "3.141592653589793",
    }
}

fn formulas(out: &mut String, plans: &[Plan]) {
    jsdoc(
        out,
        &[
            "The formulas of each form as LaTeX display-formula bodies (no delimiters), as".into(),
            "`rotseq formula --format latex` renders them, keyed by `<seq>_<form>` (e.g. zxy_frame_intrinsic):".into(),
            "sequence (\"ZXY\"), form (\"frame_intrinsic\"), names (the LaTeX of a1, a2, a3), matrix (the".into(),
            "product and its closed-form matrix), angles (the formula of a1, a2, a3, by index; evaluated".into(),
            "a2, a3, a1), locks (the two gimbal-lock cases: reduced matrix and the combination), lock_at".into(),
            "(the middle angle's two singular values), lock_sum (true where a1 + a3 is determined, false".into(),
            "for a1 - a3), rates (w_m = E_m rates, w_f = E_f rates, the rates from w_m, from w_f, where".into(),
            "singular).".into(),
        ],
        "",
    );
    out.push_str("export const formulas = {\n");
    for p in plans {
        let l = &p.latex;
        let list = |xs: &[String]| {
            xs.iter()
                .map(|x| format!("      {},\n", string(x)))
                .collect::<String>()
        };
        out.push_str(&format!(
            "  {stem}: {{\n    sequence: \"{seq}\",\n    form: \"{form}\",\n    names: [\"\\\\phi\", \"\\\\theta\", \"\\\\psi\"],\n    matrix: {matrix},\n    angles: [\n{angles}    ],\n    locks: [\n{locks}    ],\n    lock_at: [{at0}, {at1}],\n    lock_sum: [{sum0}, {sum1}],\n    rates: [\n{rates}    ],\n  }},\n",
            stem = p.stem,
            seq = p.sequence.name(),
            form = p.form.snake(),
            matrix = string(&l.matrix),
            angles = list(&l.angles),
            locks = list(&l.locks),
            at0 = lock_value(p.locks[0].at),
            at1 = lock_value(p.locks[1].at),
            sum0 = p.locks[0].sum,
            sum1 = p.locks[1].sum,
            rates = list(&l.rates),
        ));
    }
    out.push_str("};\n");
}

const PRELUDE: &str = r#"/** rotseq's lock threshold: 2 eps of a double (Number.EPSILON). */
export const LOCK_THRESHOLD = 4.440892098500626e-16;

/** Math.atan2 mapped into (-pi, pi]: it gives -pi for y = -0 with x < 0. */
function atan2InRange(y, x) {
  const a = Math.atan2(y, x);
  return a <= -Math.PI ? Math.PI : a;
}

/** Throws a TypeError unless m holds 9 entries. */
function matrix(m, name) {
  if (m == null || m.length !== 9) {
    const got = m == null ? String(m) : `length ${m.length}`;
    throw new TypeError(`${name}: expected a matrix of 9 numbers, row-major, got ${got}`);
  }
}

/** Throws a TypeError unless v holds 3 entries. */
function vector(v, name, what) {
  if (v == null || v.length !== 3) {
    const got = v == null ? String(v) : `length ${v.length}`;
    throw new TypeError(`${name}: expected ${what} of 3 numbers, got ${got}`);
  }
}
"#;

const IS_ROTATION: &str = r#"
/** rotseq's default tolerance of the checked path (Real::DEFAULT_TOLERANCE for f64). */
export const TOLERANCE = 1e-6;

/**
 * Whether m is a rotation within TOLERANCE, as rotseq's checked decompose
 * decides: finite entries, det m >= 0, the six distinct entries of
 * |M M^T - I| within it, in the same order of operations.
 */
function isRotation(m) {
  for (let k = 0; k < 9; k++) {
    if (!Number.isFinite(m[k])) {
      return false;
    }
  }
  const dot = (i, j) => m[3 * i] * m[3 * j] + m[3 * i + 1] * m[3 * j + 1] + m[3 * i + 2] * m[3 * j + 2];
  const det = m[0] * (m[4] * m[8] - m[5] * m[7])
    - m[1] * (m[3] * m[8] - m[5] * m[6])
    + m[2] * (m[3] * m[7] - m[4] * m[6]);
  return Math.abs(dot(0, 0) - 1) <= TOLERANCE && Math.abs(dot(1, 1) - 1) <= TOLERANCE
    && Math.abs(dot(2, 2) - 1) <= TOLERANCE && Math.abs(dot(0, 1)) <= TOLERANCE
    && Math.abs(dot(0, 2)) <= TOLERANCE && Math.abs(dot(1, 2)) <= TOLERANCE && !(det < 0);
}
"#;

fn head(version: &str, what: &str) -> Vec<String> {
    let mut head = header_lines(version, "js", INDEXING);
    head.extend([
        String::new(),
        what.into(),
        "For each sequence <seq> (xyz, ..., zyz) and form <form> (frame_intrinsic, frame_extrinsic,".into(),
        "vector_intrinsic, vector_extrinsic):".into(),
        "  <seq>_<form>_decompose(m) -> {angles: [a1, a2, a3], locked}, m 9 numbers row-major;".into(),
        "  <seq>_<form>_decompose_checked(m) -> {angles, locked, flag}, flag 3 where m is not a rotation".into(),
        "    (with --checked);".into(),
        "  <seq>_<form>_compose(angles) -> 9 numbers row-major;".into(),
        "  <seq>_<form>_angular_velocity(angles, rates) -> {moving: [3], fixed: [3]};".into(),
        "  <seq>_<form>_angle_rates(angles, omega_moving) -> {rates: [3], singular};".into(),
        "and `formulas`, the LaTeX of each form keyed by <seq>_<form>. Arrays and Float64Arrays are".into(),
        "both accepted; a wrong length throws a TypeError. No dependencies.".into(),
    ]);
    head
}

/// The whole ES module for `plans`, generated by rotseq `version`.
pub fn module(plans: &[Plan], version: &str) -> String {
    module_with(plans, version, &Options::default())
}

/// The ES module with `opts`' functions and checked variant (one
/// precision: JavaScript's numbers are doubles).
pub fn module_with(plans: &[Plan], version: &str, opts: &Options) -> String {
    let mut out = format!("// SPDX-License-Identifier: {}\n", super::LICENSE);
    jsdoc(
        &mut out,
        &head(
            version,
            "An ES module (`import { zxy_frame_intrinsic_decompose } from \"./rotseq.mjs\"`), double precision.",
        ),
        "",
    );
    out.push('\n');
    out.push_str(PRELUDE);
    if opts.checked {
        out.push_str(IS_ROTATION);
    }
    out.push('\n');
    for p in plans {
        for (f, checked, sig) in signatures(p, opts) {
            jsdoc(&mut out, &sig.doc, "");
            out.push_str(&format!(
                "export function {}({}) {{\n",
                sig.name, sig.params
            ));
            match (f, checked) {
                (Function::Decompose, false) => decompose_body(&mut out, p, &sig.name),
                (Function::Decompose, true) => checked_body(&mut out, p, &sig.name),
                (Function::Compose, _) => compose_body(&mut out, p, &sig.name),
                (Function::AngularVelocity, _) => velocity_body(&mut out, p, &sig.name),
                (Function::AngleRates, _) => rates_body(&mut out, p, &sig.name),
            }
            out.push_str("}\n\n");
        }
    }
    formulas(&mut out, plans);
    out
}

/// The TypeScript declarations (`.d.ts`) of [`module_with`]'s module for
/// the same `plans` and `opts`.
pub fn declarations(plans: &[Plan], version: &str, opts: &Options) -> String {
    let mut out = format!("// SPDX-License-Identifier: {}\n", super::LICENSE);
    jsdoc(
        &mut out,
        &head(
            version,
            "TypeScript declarations of the ES module `rotseq emit js` writes (`rotseq emit js --types`).",
        ),
        "",
    );
    out.push_str(concat!(
        "\n/** Three numbers: angles [a1, a2, a3] in radians, or a vector. */\n",
        "export type Vec3 = [number, number, number];\n\n",
        "/** A 3x3 matrix as 9 numbers, row-major: m[3*i + j] = t(i+1)(j+1). */\n",
        "export type Matrix9 = [number, number, number, number, number, number, number, number, number];\n\n",
        "/** What decompose returns. */\n",
        "export interface Decomposition {\n",
        "  /** [a1, a2, a3] in radians; NaN for NaN input. */\n",
        "  angles: Vec3;\n",
        "  /** At gimbal lock (a3 = 0, a1 the combination), and for NaN input. */\n",
        "  locked: boolean;\n",
        "}\n\n",
        "/** What decompose_checked returns: flag 0 free, 1 locked, 3 not a rotation (NaN angles). */\n",
        "export interface CheckedDecomposition extends Decomposition {\n",
        "  flag: 0 | 1 | 3;\n",
        "}\n\n",
        "/** The angular velocity in moving (body) and fixed (space) coordinates. */\n",
        "export interface AngularVelocity {\n",
        "  moving: Vec3;\n",
        "  fixed: Vec3;\n",
        "}\n\n",
        "/** The angle rates [da1, da2, da3]: NaN where singular or for NaN or infinite input. */\n",
        "export interface AngleRates {\n",
        "  rates: Vec3;\n",
        "  /** Where rotseq's angle_rates_from_moving returns RatesError::Singular. */\n",
        "  singular: boolean;\n",
        "}\n\n",
        "/** The LaTeX of one form (see `formulas`). */\n",
        "export interface Formulas {\n",
        "  sequence: string;\n",
        "  form: \"frame_intrinsic\" | \"frame_extrinsic\" | \"vector_intrinsic\" | \"vector_extrinsic\";\n",
        "  names: [string, string, string];\n",
        "  matrix: string;\n",
        "  angles: [string, string, string];\n",
        "  locks: [string, string];\n",
        "  lock_at: [number, number];\n",
        "  lock_sum: [boolean, boolean];\n",
        "  rates: string[];\n",
        "}\n\n",
        "/** rotseq's lock threshold: 2 eps of a double. */\n",
        "export declare const LOCK_THRESHOLD: number;\n\n",
    ));
    if opts.checked {
        out.push_str("/** rotseq's default tolerance of the checked path. */\nexport declare const TOLERANCE: number;\n\n");
    }
    for p in plans {
        for (_, _, sig) in signatures(p, opts) {
            jsdoc(&mut out, &sig.doc, "");
            out.push_str(&format!(
                "export declare function {}({}): {};\n\n",
                sig.name, sig.ts_params, sig.ts_result
            ));
        }
    }
    out.push_str("/** The formulas of each form as LaTeX, keyed by `<seq>_<form>`. */\n");
    out.push_str("export declare const formulas: {\n");
    for p in plans {
        out.push_str(&format!("  readonly {}: Formulas;\n", p.stem));
    }
    out.push_str("};\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Form, Sequence};

    #[test]
    fn strings_escape_backslashes_and_quotes() {
        assert_eq!(string(r#"\frac{"a"}"#), r#""\\frac{\"a\"}""#);
    }

    #[test]
    fn every_declared_function_is_exported() {
        let plans = Plan::select(&[Sequence::parse("ZXY").unwrap()], &Form::ALL).unwrap();
        let opts = Options {
            checked: true,
            ..Options::default()
        };
        let m = module_with(&plans, "0", &opts);
        let d = declarations(&plans, "0", &opts);
        let exported: Vec<&str> = m
            .lines()
            .filter_map(|l| l.strip_prefix("export function "))
            .map(|l| &l[..l.find('(').unwrap()])
            .collect();
        let declared: Vec<&str> = d
            .lines()
            .filter_map(|l| l.strip_prefix("export declare function "))
            .map(|l| &l[..l.find('(').unwrap()])
            .collect();
        assert_eq!(exported.len(), 20);
        assert_eq!(exported, declared);
        for any in [": any", "<any", "any[]", "any;", "any)"] {
            assert!(!d.contains(any), "a type is any: {any}");
        }
    }
}
