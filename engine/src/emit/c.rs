//! The C99 / C++11 header: `static inline` double and float functions over `<math.h>` alone.

use super::{Function, Options, Plan, Precision, Syntax, angle_call, header_lines, numbered};

/// Type names, function suffixes and literals of one precision.
struct Ty {
    prec: Precision,
    /// `double` or `float`.
    name: &'static str,
    /// `""` or `"f"`: the libm suffix (atan2f, sqrtf, sinf).
    libm: &'static str,
    /// `""` or `"_f"`: the suffix of rotseq's own names.
    own: &'static str,
}

const F64: Ty = Ty {
    prec: Precision::F64,
    name: "double",
    libm: "",
    own: "",
};
const F32: Ty = Ty {
    prec: Precision::F32,
    name: "float",
    libm: "f",
    own: "_f",
};

impl Ty {
    fn num(&self, n: u64) -> String {
        match self.prec {
            Precision::F64 => format!("{n}.0"),
            Precision::F32 => format!("{n}.0f"),
        }
    }
}

/// How C indexes tIJ.
const INDEXING: &str = "m[i][j] = t(i+1)(j+1), zero-based";

impl Syntax for Ty {
    fn entry(&self, row: usize, col: usize) -> String {
        format!("m[{row}][{col}]")
    }
    fn times(&self) -> &'static str {
        "*"
    }
    fn number(&self, n: u64) -> String {
        self.num(n)
    }
    fn assign(&self, name: &str, value: &str) -> String {
        format!("    const {} {name} = {value};\n", self.name)
    }
    fn sqrt(&self) -> String {
        format!("sqrt{}", self.libm)
    }
    fn atan2(&self) -> String {
        format!("atan2{}", self.libm)
    }
    fn lock(&self) -> String {
        format!(
            "    const int locked = !(h > ROTSEQ_LOCK_THRESHOLD{});\n",
            self.own.to_uppercase()
        )
    }
    fn scale(&self) -> String {
        format!("h <= {one} ? {one} : {one} / h", one = self.num(1))
    }
    fn unless_locked(&self, name: &str, value: &str, fallback: u64) -> String {
        self.assign(name, &format!("locked ? {} : {value}", self.num(fallback)))
    }
    fn angle(&self, name: &str, y: &str, x: &str, guarded: bool) -> String {
        let call = format!("rotseq_atan2_in_range{}({y}, {x})", self.own);
        angle_call(self, name, &call, guarded)
    }
    fn any_nan(&self) -> String {
        let tests: Vec<String> = (0..9)
            .map(|k| format!("isnan({})", self.entry(k / 3, k % 3)))
            .collect();
        format!(
            "    const int bad = {}\n        || {};\n",
            tests[..5].join(" || "),
            tests[5..].join(" || ")
        )
    }
}

fn comment(out: &mut String, lines: &[String]) {
    out.push_str("/*\n");
    for l in lines {
        out.push_str(&format!(" * {l}\n").replace(" \n", "\n"));
    }
    out.push_str(" */\n");
}

/// The comment `doc`, then `static inline <ret> rotseq_<stem>_<function>(<params>)`
/// with the precision's suffix, and the opening brace.
fn open(
    out: &mut String,
    p: &Plan,
    t: &Ty,
    doc: &[String],
    ret: &str,
    function: &str,
    params: &str,
) {
    comment(out, doc);
    out.push_str(&format!(
        "static inline {ret} rotseq_{}_{function}{}({params})\n{{\n",
        p.stem, t.own
    ));
}

fn decompose(out: &mut String, p: &Plan, t: &Ty) {
    let mut doc = p.decompose_doc(INDEXING);
    doc.push(format!(
        "Returns 0 when free, 1 when locked; angles = {{a1, a2, a3}} ({}).",
        t.name
    ));
    let ty = t.name;
    open(
        out,
        p,
        t,
        &doc,
        "int",
        "decompose",
        &format!("const {ty} m[3][3], {ty} angles[3]"),
    );
    t.steps(out, &p.steps);
    let nan = format!("({})NAN", t.name);
    out.push_str(&format!(
        "    angles[0] = bad ? {nan} : a1;\n    angles[1] = bad ? {nan} : a2;\n    angles[2] = bad ? {nan} : a3;\n"
    ));
    out.push_str("    return locked | bad;\n}\n\n");
}

fn decompose_checked(out: &mut String, p: &Plan, t: &Ty) {
    let doc = vec![
        format!(
            "{}, {}: decompose, after checking that m is a rotation as rotseq's checked decompose does:",
            p.sequence.name(),
            p.form.label()
        ),
        "every entry finite, det m >= 0, every entry of M M^T - I within ROTSEQ_TOLERANCE (1e-6,".into(),
        "float: ROTSEQ_TOLERANCE_F, 1e-4; define either before the #include to change it).".into(),
        "Returns 3 and angles = {NaN, NaN, NaN} when it is not; else what decompose returns (0, 1).".into(),
    ];
    let ty = t.name;
    open(
        out,
        p,
        t,
        &doc,
        "int",
        "decompose_checked",
        &format!("const {ty} m[3][3], {ty} angles[3]"),
    );
    out.push_str(&format!(
        "    if (!rotseq_is_rotation{o}(m, ROTSEQ_TOLERANCE{O})) {{\n         \x20       angles[0] = ({ty})NAN;\n        angles[1] = ({ty})NAN;\n        angles[2] = ({ty})NAN;\n         \x20       return 3;\n    }}\n         \x20   return rotseq_{stem}_decompose{o}(m, angles);\n}}\n\n",
        o = t.own,
        O = t.own.to_uppercase(),
        stem = p.stem
    ));
}

/// `rotseq_is_rotation`: the test of rotseq's checked path
/// (`check::accepted_generic` and its ordered refusal in core): finite
/// entries, a determinant not negative, the six distinct entries of
/// |M M^T - I| within the tolerance, the dots and the determinant in the
/// same order of operations.
fn is_rotation(out: &mut String, t: &Ty) {
    let (ty, o, l) = (t.name, t.own, t.libm);
    let one = t.num(1);
    let zero = t.num(0);
    let dot = |i: usize, j: usize| {
        format!("m[{i}][0] * m[{j}][0] + m[{i}][1] * m[{j}][1] + m[{i}][2] * m[{j}][2]")
    };
    let finite: Vec<String> = (0..9)
        .map(|k| format!("isfinite(m[{}][{}])", k / 3, k % 3))
        .collect();
    out.push_str(&format!(
        "/* Whether m is a rotation within tolerance, as rotseq's checked decompose decides. */\n         static inline int rotseq_is_rotation{o}(const {ty} m[3][3], {ty} tolerance)\n{{\n         \x20   if (!({} && {})) {{\n        return 0;\n    }}\n",
        finite[..5].join(" && "),
        finite[5..].join(" && ")
    ));
    for (name, i, j) in [
        ("d0", 0, 0),
        ("d1", 1, 1),
        ("d2", 2, 2),
        ("o01", 0, 1),
        ("o02", 0, 2),
        ("o12", 1, 2),
    ] {
        out.push_str(&format!("    const {ty} {name} = {};\n", dot(i, j)));
    }
    out.push_str(&format!(
        "    const {ty} det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])\n         \x20       - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])\n         \x20       + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);\n         \x20   return fabs{l}(d0 - {one}) <= tolerance && fabs{l}(d1 - {one}) <= tolerance\n         \x20       && fabs{l}(d2 - {one}) <= tolerance && fabs{l}(o01) <= tolerance\n         \x20       && fabs{l}(o02) <= tolerance && fabs{l}(o12) <= tolerance && !(det < {zero});\n}}\n\n"
    ));
}

fn compose(out: &mut String, p: &Plan, t: &Ty) {
    let mut doc = p.compose_doc();
    doc.push(format!("m[i][j] = t(i+1)(j+1) ({}).", t.name));
    let ty = t.name;
    open(
        out,
        p,
        t,
        &doc,
        "void",
        "compose",
        &format!("const {ty} angles[3], {ty} m[3][3]"),
    );
    sines(out, t);
    for (i, row) in p.compose.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            out.push_str(&format!("    {} = {};\n", t.entry(i, j), t.expr(e)));
        }
    }
    out.push_str("}\n\n");
}

/// s1, c1, ..., c3 from `angles`.
fn sines(out: &mut String, t: &Ty) {
    for i in 0..3 {
        let n = i + 1;
        out.push_str(&t.assign(&format!("s{n}"), &format!("sin{}(angles[{i}])", t.libm)));
        out.push_str(&t.assign(&format!("c{n}"), &format!("cos{}(angles[{i}])", t.libm)));
    }
}

fn trig(out: &mut String, t: &Ty) {
    sines(out, t);
    // Not every form uses every sine and cosine: silence -Wunused.
    out.push_str("    (void)s1; (void)c1; (void)s2; (void)c2; (void)s3; (void)c3;\n");
}

fn angular_velocity(out: &mut String, p: &Plan, t: &Ty) {
    let r = &p.rates;
    let mut doc = r.velocity_doc(p);
    doc.push(format!(
        "angles, rates = {{a1, a2, a3}}, {{da1, da2, da3}} ({}); the outputs may alias the inputs.",
        t.name
    ));
    let ty = t.name;
    open(
        out,
        p,
        t,
        &doc,
        "void",
        "angular_velocity",
        &format!(
            "const {ty} angles[3], const {ty} rates[3], {ty} omega_moving[3], {ty} omega_fixed[3]"
        ),
    );
    trig(out, t);
    out.push_str(&format!(
        "    const {ty} d1 = rates[0];\n    const {ty} d2 = rates[1];\n    const {ty} d3 = rates[2];\n"
    ));
    for (name, e) in numbered([("wm", &r.omega_moving), ("wf", &r.omega_fixed)]) {
        out.push_str(&t.assign(&name, &t.expr(e)));
    }
    for i in 0..3 {
        out.push_str(&format!(
            "    omega_moving[{i}] = wm{i};\n    omega_fixed[{i}] = wf{i};\n"
        ));
    }
    out.push_str("}\n\n");
}

fn angle_rates(out: &mut String, p: &Plan, t: &Ty) {
    let r = &p.rates;
    let mut doc = r.rates_doc(
        p,
        "Returns 0 and writes rates = {da1, da2, da3}; 1 when singular, 2 when an input is NaN or",
    );
    doc.push(format!(
        "infinite (rotseq's RatesError::Singular / NonFinite), rates untouched then ({}).",
        t.name
    ));
    let ty = t.name;
    open(
        out,
        p,
        t,
        &doc,
        "int",
        "angle_rates",
        &format!("const {ty} angles[3], const {ty} omega_moving[3], {ty} rates[3]"),
    );
    out.push_str(&format!(
        "    const {ty} w1 = omega_moving[0];\n    const {ty} w2 = omega_moving[1];\n    const {ty} w3 = omega_moving[2];\n"
    ));
    out.push_str(concat!(
        "    if (!(isfinite(angles[0]) && isfinite(angles[1]) && isfinite(angles[2])\n",
        "          && isfinite(w1) && isfinite(w2) && isfinite(w3))) {\n",
        "        return 2;\n",
        "    }\n",
    ));
    trig(out, t);
    out.push_str(&format!(
        "    const {ty} lock = {};\n    if (lock == {}) {{\n        return 1;\n    }}\n",
        t.atom(r.lock),
        t.num(0)
    ));
    for (name, e) in numbered([("whole", &r.whole), ("over", &r.over)]) {
        out.push_str(&t.assign(&name, &t.expr(e)));
    }
    for i in 0..3 {
        out.push_str(&format!(
            "    const {ty} r{i} = whole{i} + over{i} / lock;\n"
        ));
    }
    out.push_str(
        "    if (!(isfinite(r0) && isfinite(r1) && isfinite(r2))) {\n        return 1;\n    }\n",
    );
    out.push_str(
        "    rates[0] = r0;\n    rates[1] = r1;\n    rates[2] = r2;\n    return 0;\n}\n\n",
    );
}

/// The whole header for `plans`, generated by rotseq `version`: every
/// function, double and float.
pub fn header(plans: &[Plan], version: &str) -> String {
    header_with(plans, version, &Options::default())
}

/// The header for `plans` with `opts`' functions, precisions and checked
/// variant.
pub fn header_with(plans: &[Plan], version: &str, opts: &Options) -> String {
    let tys: Vec<&Ty> = [&F64, &F32]
        .into_iter()
        .filter(|t| opts.precisions.contains(&t.prec))
        .collect();
    let mut out = format!("/* SPDX-License-Identifier: {} */\n", super::LICENSE);
    let mut head = header_lines(version, "c", INDEXING);
    head.extend([
        String::new(),
        "C99 and C++11; needs <math.h> only (link with -lm where libm is separate).".into(),
        "For each sequence <seq> (xyz, ..., zyz) and form <form> (frame_intrinsic, frame_extrinsic,".into(),
        "vector_intrinsic, vector_extrinsic):".into(),
        "  int  rotseq_<seq>_<form>_decompose(const double m[3][3], double angles[3]);  0 free, 1 locked".into(),
        "  int  rotseq_<seq>_<form>_decompose_checked(const double m[3][3], double angles[3]);  3 not a rotation".into(),
        "       (with --checked)".into(),
        "  void rotseq_<seq>_<form>_compose(const double angles[3], double m[3][3]);".into(),
        "  void rotseq_<seq>_<form>_angular_velocity(const double angles[3], const double rates[3],".into(),
        "                                             double omega_moving[3], double omega_fixed[3]);".into(),
        "  int  rotseq_<seq>_<form>_angle_rates(const double angles[3], const double omega_moving[3],".into(),
        "                                       double rates[3]);  0 ok, 1 singular, 2 NaN/inf input".into(),
        "and the float versions rotseq_<seq>_<form>_decompose_f / _compose_f / _angular_velocity_f /".into(),
        "_angle_rates_f (atan2f, sqrtf, sinf, cosf).".into(),
    ]);
    let names = |f: Function| match f {
        Function::Decompose => "decompose",
        Function::Compose => "compose",
        Function::AngularVelocity => "angular_velocity",
        Function::AngleRates => "angle_rates",
    };
    let mut these: Vec<&str> = Function::ALL
        .into_iter()
        .filter(|&f| opts.has(f))
        .map(names)
        .collect();
    if opts.checked {
        these.push("decompose_checked");
    }
    let precs: Vec<&str> = tys.iter().map(|t| t.name).collect();
    head.push(format!(
        "This header holds: {} in {}.",
        these.join(", "),
        precs.join(" and ")
    ));
    head.push(
        "Refuses -ffast-math and -ffinite-math-only (#error): the lock test and the NaN rule rely on".into(),
    );
    head.push(
        "NaN comparing false; define ROTSEQ_ALLOW_FAST_MATH to compile anyway, NaN input then undefined.".into(),
    );
    comment(&mut out, &head);
    out.push_str("#ifndef ROTSEQ_EMIT_H\n#define ROTSEQ_EMIT_H\n\n");
    out.push_str(concat!(
        "/* gcc and clang define __FAST_MATH__ under -ffast-math and __FINITE_MATH_ONLY__ = 1 under\n",
        " * -ffinite-math-only (which -ffast-math implies): then isnan is folded to 0 and h > threshold\n",
        " * is true for a NaN h, so NaN input would give finite angles, unflagged. */\n",
        "#if (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)) \\\n",
        "    && !defined(ROTSEQ_ALLOW_FAST_MATH)\n",
        "#error \"rotseq.h: compiled with -ffast-math or -ffinite-math-only, under which NaN input gives wrong answers; compile it without them, or define ROTSEQ_ALLOW_FAST_MATH to accept that\"\n",
        "#endif\n\n",
        "#include <math.h>\n\n",
    ));
    out.push_str(&format!(
        "/* rotseq's lock threshold: 2 DBL_EPSILON and 2 FLT_EPSILON. */\n\
         #define ROTSEQ_LOCK_THRESHOLD {}\n#define ROTSEQ_LOCK_THRESHOLD_F {}f\n\n",
        Precision::F64.threshold(),
        Precision::F32.threshold()
    ));
    if opts.checked {
        out.push_str(&format!(
            "/* rotseq's default tolerance of the checked path (Real::DEFAULT_TOLERANCE). */\n\
             #ifndef ROTSEQ_TOLERANCE\n#define ROTSEQ_TOLERANCE {}\n#endif\n\
             #ifndef ROTSEQ_TOLERANCE_F\n#define ROTSEQ_TOLERANCE_F {}f\n#endif\n\n",
            Precision::F64.tolerance(),
            Precision::F32.tolerance()
        ));
    }
    for t in &tys {
        let (ty, l, o) = (t.name, t.libm, t.own);
        let pi = match t.prec {
            Precision::F64 => Precision::F64.pi(),
            Precision::F32 => format!("{}f", Precision::F32.pi()),
        };
        if opts.has(Function::Decompose) {
            out.push_str(&format!(
                "/* atan2{l} mapped into (-pi, pi]: libm gives -pi for y = -0 with x < 0. */\n\
                 static inline {ty} rotseq_atan2_in_range{o}({ty} y, {ty} x)\n{{\n\
                 \x20   const {ty} a = atan2{l}(y, x);\n\
                 \x20   return a <= -{pi} ? {pi} : a;\n}}\n\n"
            ));
        }
        if opts.checked {
            is_rotation(&mut out, t);
        }
    }
    for p in plans {
        for t in &tys {
            if opts.has(Function::Decompose) {
                decompose(&mut out, p, t);
                if opts.checked {
                    decompose_checked(&mut out, p, t);
                }
            }
            if opts.has(Function::Compose) {
                compose(&mut out, p, t);
            }
            if opts.has(Function::AngularVelocity) {
                angular_velocity(&mut out, p, t);
            }
            if opts.has(Function::AngleRates) {
                angle_rates(&mut out, p, t);
            }
        }
    }
    out.push_str("#endif /* ROTSEQ_EMIT_H */\n");
    out
}
