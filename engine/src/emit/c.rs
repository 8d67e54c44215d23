//! The C99 / C++11 header: `static inline` double and float functions over `<math.h>` alone.

use super::{Plan, Precision, Syntax, angle_call, header_lines, numbered};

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
    out.push_str("    angles[0] = a1;\n    angles[1] = a2;\n    angles[2] = a3;\n");
    out.push_str("    return locked;\n}\n\n");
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

/// The whole header for `plans`, generated by rotseq `version`.
pub fn header(plans: &[Plan], version: &str) -> String {
    let mut out = String::new();
    let mut head = header_lines(version, "c", INDEXING);
    head.extend([
        String::new(),
        "C99 and C++11; needs <math.h> only (link with -lm where libm is separate).".into(),
        "For each sequence <seq> (xyz, ..., zyz) and form <form> (frame_intrinsic, frame_extrinsic,".into(),
        "vector_intrinsic, vector_extrinsic):".into(),
        "  int  rotseq_<seq>_<form>_decompose(const double m[3][3], double angles[3]);  0 free, 1 locked".into(),
        "  void rotseq_<seq>_<form>_compose(const double angles[3], double m[3][3]);".into(),
        "  void rotseq_<seq>_<form>_angular_velocity(const double angles[3], const double rates[3],".into(),
        "                                             double omega_moving[3], double omega_fixed[3]);".into(),
        "  int  rotseq_<seq>_<form>_angle_rates(const double angles[3], const double omega_moving[3],".into(),
        "                                       double rates[3]);  0 ok, 1 singular, 2 NaN/inf input".into(),
        "and the float versions rotseq_<seq>_<form>_decompose_f / _compose_f / _angular_velocity_f /".into(),
        "_angle_rates_f (atan2f, sqrtf, sinf, cosf).".into(),
        "Compile without -ffast-math: the lock test relies on NaN comparing false.".into(),
    ]);
    comment(&mut out, &head);
    out.push_str("#ifndef ROTSEQ_EMIT_H\n#define ROTSEQ_EMIT_H\n\n#include <math.h>\n\n");
    out.push_str(&format!(
        "/* rotseq's lock threshold: 2 DBL_EPSILON and 2 FLT_EPSILON. */\n\
         #define ROTSEQ_LOCK_THRESHOLD {}\n#define ROTSEQ_LOCK_THRESHOLD_F {}f\n\n",
        Precision::F64.threshold(),
        Precision::F32.threshold()
    ));
    for t in [&F64, &F32] {
        let (ty, l, o) = (t.name, t.libm, t.own);
        let pi = match t.prec {
            Precision::F64 => Precision::F64.pi(),
            Precision::F32 => format!("{}f", Precision::F32.pi()),
        };
        out.push_str(&format!(
            "/* atan2{l} mapped into (-pi, pi]: libm gives -pi for y = -0 with x < 0. */\n\
             static inline {ty} rotseq_atan2_in_range{o}({ty} y, {ty} x)\n{{\n\
             \x20   const {ty} a = atan2{l}(y, x);\n\
             \x20   return a <= -{pi} ? {pi} : a;\n}}\n\n"
        ));
    }
    for p in plans {
        for t in [&F64, &F32] {
            decompose(&mut out, p, t);
            compose(&mut out, p, t);
            angular_velocity(&mut out, p, t);
            angle_rates(&mut out, p, t);
        }
    }
    out.push_str("#endif /* ROTSEQ_EMIT_H */\n");
    out
}
