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
        Atom::Rate(i) => format!("d{}", i + 1),
        Atom::Omega(i) => format!("w{}", i + 1),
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

/// The argument checks and the common class of two Nx3 inputs.
fn pair(out: &mut String, name: &str, x: &str, y: &str) {
    out.push_str(&format!(
        "  if ~isfloat({x}) || ~isfloat({y}) || size({x}, 2) ~= 3 || ndims({x}) ~= 2 || ~isequal(size({x}), size({y}))\n\
         \x20   error('rotseq:shape', '{name}: expected two Nx3 double or single arrays of the same size');\n\
         \x20 end\n\
         \x20 if isa({x}, 'single') && isa({y}, 'single'), cls = 'single'; else, cls = 'double'; end\n\
         \x20 {x} = cast({x}, cls);\n  {y} = cast({y}, cls);\n"
    ));
}

fn trig(out: &mut String) {
    for k in 1..=3 {
        out.push_str(&format!(
            "  s{k} = sin(angles(:, {k}));\n  c{k} = cos(angles(:, {k}));\n"
        ));
    }
}

/// The expression as a column of n entries: a constant one (no factor)
/// would be a scalar, so it is spread over the rows.
fn column(e: &Expr) -> String {
    if e.0.iter().all(|p| p.atoms.is_empty()) {
        format!("({}) .* ones(n, 1, cls)", expr(e))
    } else {
        expr(e)
    }
}

fn angular_velocity(p: &Plan, version: &str) -> File {
    let r = &p.rates;
    let name = format!("rotseq_{}_angular_velocity", p.stem);
    let mut out = format!("function [omega_moving, omega_fixed] = {name}(angles, rates)\n");
    let mut doc = r.velocity_doc(p);
    doc.push(String::new());
    doc.push("angles, rates: Nx3 (double or single; single when both are), [a1 a2 a3] and".into());
    doc.push("[da1 da2 da3] per row; omega_moving, omega_fixed: Nx3.".into());
    comment(
        &mut out,
        &format!(
            " {} angular velocity of {} ({}) from Nx3 angles and rates",
            name.to_uppercase(),
            p.sequence.name(),
            p.form.label()
        ),
        &doc,
    );
    header(&mut out, version);
    pair(&mut out, &name, "angles", "rates");
    out.push_str("  n = size(angles, 1);\n");
    trig(&mut out);
    for k in 1..=3 {
        out.push_str(&format!("  d{k} = rates(:, {k});\n"));
    }
    for (v, es) in [("wm", &r.omega_moving), ("wf", &r.omega_fixed)] {
        for (i, e) in es.iter().enumerate() {
            out.push_str(&format!("  {v}{i} = {};\n", column(e)));
        }
    }
    out.push_str("  omega_moving = [wm0, wm1, wm2];\n  omega_fixed = [wf0, wf1, wf2];\nend\n");
    (format!("{name}.m"), out)
}

fn angle_rates(p: &Plan, version: &str) -> File {
    let r = &p.rates;
    let name = format!("rotseq_{}_angle_rates", p.stem);
    let mut out = format!("function [rates, singular] = {name}(angles, omega_moving)\n");
    let mut doc = r.rates_doc(
        p,
        "rates: Nx3, NaN in the rows that are singular or have a NaN or infinite input;",
    );
    doc.push("singular: Nx1 logical, true where rotseq returns RatesError::Singular.".into());
    doc.push(String::new());
    doc.push("angles, omega_moving: Nx3 (double or single; single when both are).".into());
    comment(
        &mut out,
        &format!(
            " {} angle rates of {} ({}) from Nx3 angles and moving-frame angular velocities",
            name.to_uppercase(),
            p.sequence.name(),
            p.form.label()
        ),
        &doc,
    );
    header(&mut out, version);
    pair(&mut out, &name, "angles", "omega_moving");
    out.push_str("  n = size(angles, 1);\n");
    for k in 1..=3 {
        out.push_str(&format!("  w{k} = omega_moving(:, {k});\n"));
    }
    trig(&mut out);
    out.push_str(&format!("  lock = {};\n", atom(r.lock)));
    for (v, es) in [("whole", &r.whole), ("over", &r.over)] {
        for (i, e) in es.iter().enumerate() {
            out.push_str(&format!("  {v}{i} = {};\n", column(e)));
        }
    }
    out.push_str(
        "  rates = [whole0 + over0 ./ lock, whole1 + over1 ./ lock, whole2 + over2 ./ lock];\n\
         \x20 finite = all(isfinite(angles), 2) & all(isfinite(omega_moving), 2);\n\
         \x20 singular = finite & (lock == 0 | ~all(isfinite(rates), 2));\n\
         \x20 rates(~finite | singular, :) = NaN;\n\
         end\n",
    );
    (format!("{name}.m"), out)
}

/// Every file for `plans`, generated by rotseq `version`: decompose,
/// compose, angular velocity and angle rates per plan, in order.
pub fn files(plans: &[Plan], version: &str) -> Vec<File> {
    plans
        .iter()
        .flat_map(|p| {
            [
                decompose(p, version),
                compose(p, version),
                angular_velocity(p, version),
                angle_rates(p, version),
            ]
        })
        .collect()
}
