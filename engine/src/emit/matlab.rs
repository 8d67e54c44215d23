//! The MATLAB / GNU Octave functions: one `.m` file per function, vectorised over 3x3xN arrays.

use super::{Atom, Expr, Plan, Signed, Step, header_lines};

/// How MATLAB indexes tIJ.
const INDEXING: &str = "m(i,j,k) = tij of matrix k, one-based";

fn entry(e: Signed) -> String {
    format!(
        "{}m({},{},:)",
        if e.negative { "-" } else { "" },
        e.row + 1,
        e.col + 1
    )
}

fn atom(a: Atom) -> String {
    match a {
        Atom::Entry(r, c) => format!("m({},{},:)", r + 1, c + 1),
        Atom::Sn3 => "sn3".into(),
        Atom::Cn3 => "cn3".into(),
        Atom::Sin(i) => format!("s{}", i + 1),
        Atom::Cos(i) => format!("c{}", i + 1),
    }
}

/// Constants take the input's class (`cast`), so single stays single.
fn num(n: u64) -> String {
    format!("cast({n}, cls)")
}

fn expr(e: &Expr) -> String {
    e.render(&atom, ".*", &num)
}

fn comment(out: &mut String, first: &str, lines: &[String]) {
    out.push_str(&format!("%{first}\n"));
    for l in lines {
        out.push_str(&format!("%   {l}\n").replace("   \n", "\n"));
    }
}

fn header(out: &mut String, version: &str) {
    out.push_str("%\n");
    for l in header_lines(version, "matlab", INDEXING) {
        out.push_str(&format!("% {l}\n"));
    }
}

/// One `.m` file: (file name, contents).
pub type File = (String, String);

fn decompose(p: &Plan, version: &str) -> File {
    let name = format!("rotseq_{}_decompose", p.stem);
    let mut out = format!("function [angles, locked] = {name}(m)\n");
    let mut doc = p.decompose_doc(INDEXING);
    doc.push(String::new());
    doc.push("m: 3x3xN (double or single); angles: Nx3 of its class, [a1 a2 a3] per row;".into());
    doc.push("locked: Nx1 logical.".into());
    comment(
        &mut out,
        &format!(
            " {} angles of {} ({}) from 3x3xN rotation matrices",
            name.to_uppercase(),
            p.sequence.name(),
            p.form.label()
        ),
        &doc,
    );
    header(&mut out, version);
    out.push_str(&format!(
        "  if ~isfloat(m) || size(m, 1) ~= 3 || size(m, 2) ~= 3\n\
         \x20   error('rotseq:shape', '{name}: expected a 3x3xN double or single array');\n\
         \x20 end\n"
    ));
    out.push_str("  cls = class(m);\n  m = reshape(m, 3, 3, []);\n");
    for s in &p.steps {
        match s {
            Step::Load { name, entry: e } => out.push_str(&format!("  {name} = {};\n", entry(*e))),
            Step::Hypot => out.push_str("  h = sqrt(es .* es + ec .* ec);\n"),
            Step::Middle { sine_like } => {
                let (y, x) = if *sine_like {
                    ("mid", "h")
                } else {
                    ("h", "mid")
                };
                out.push_str(&format!("  a2 = atan2({y}, {x});\n"));
            }
            // eps(cls): 2 eps of the input's class, rotseq's lock threshold.
            Step::Lock => out.push_str("  locked = ~(h > 2 * eps(cls));\n"),
            // max ignores NaN here, unlike C's: a NaN h is locked, so r is unused then.
            Step::Scale => out.push_str("  r = cast(1, cls) ./ max(h, cast(1, cls));\n"),
            Step::Outer => out.push_str(
                "  a3 = atan2(es, ec);\n\
                 \x20 a3(a3 <= -cast(pi, cls)) = cast(pi, cls);\n\
                 \x20 a3(locked) = 0;\n\
                 \x20 sn3 = es .* r;\n\
                 \x20 sn3(locked) = 0;\n\
                 \x20 cn3 = ec .* r;\n\
                 \x20 cn3(locked) = 1;\n",
            ),
            Step::Residual { y, x } => {
                out.push_str(&format!("  y = {};\n  x = {};\n", expr(y), expr(x)))
            }
            Step::First => out.push_str(
                "  a1 = atan2(y, x);\n\
                 \x20 a1(a1 <= -cast(pi, cls)) = cast(pi, cls);\n",
            ),
        }
    }
    out.push_str("  angles = [a1(:), a2(:), a3(:)];\n  locked = locked(:);\nend\n");
    (format!("{name}.m"), out)
}

fn compose(p: &Plan, version: &str) -> File {
    let name = format!("rotseq_{}_compose", p.stem);
    let mut out = format!("function m = {name}(angles)\n");
    let mut doc = p.compose_doc();
    doc.push(String::new());
    doc.push("angles: Nx3 (double or single), [a1 a2 a3] per row; m: 3x3xN of its class.".into());
    comment(
        &mut out,
        &format!(
            " {} 3x3xN rotation matrices of {} ({}) from Nx3 angles",
            name.to_uppercase(),
            p.sequence.name(),
            p.form.label()
        ),
        &doc,
    );
    header(&mut out, version);
    out.push_str(&format!(
        "  if ~isfloat(angles) || size(angles, 2) ~= 3 || ndims(angles) ~= 2\n\
         \x20   error('rotseq:shape', '{name}: expected an Nx3 double or single array');\n\
         \x20 end\n"
    ));
    out.push_str("  cls = class(angles);\n  n = size(angles, 1);\n");
    for i in 0..3 {
        out.push_str(&format!(
            "  s{k} = reshape(sin(angles(:, {k})), 1, 1, n);\n  c{k} = reshape(cos(angles(:, {k})), 1, 1, n);\n",
            k = i + 1
        ));
    }
    out.push_str("  m = zeros(3, 3, n, cls);\n");
    for (i, row) in p.compose.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            out.push_str(&format!("  m({},{},:) = {};\n", i + 1, j + 1, expr(e)));
        }
    }
    out.push_str("end\n");
    (format!("{name}.m"), out)
}

/// Every file for `plans`, generated by rotseq `version`: decompose and
/// compose per plan, in order.
pub fn files(plans: &[Plan], version: &str) -> Vec<File> {
    plans
        .iter()
        .flat_map(|p| [decompose(p, version), compose(p, version)])
        .collect()
}
