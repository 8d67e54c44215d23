//! The MATLAB / GNU Octave functions: one `.m` file per function, vectorised over 3x3xN arrays.

use super::{Expr, Function, Options, Plan, Precision, Syntax, header_lines, numbered};

/// How MATLAB indexes tIJ.
const INDEXING: &str = "m(i,j,k) = tij of matrix k, one-based";

/// The MATLAB spelling: one-based indexing over the third dimension,
/// elementwise operators; constants take the input's class (`cast`), so
/// single stays single.
struct Matlab;

impl Syntax for Matlab {
    fn entry(&self, row: usize, col: usize) -> String {
        format!("m({},{},:)", row + 1, col + 1)
    }
    fn times(&self) -> &'static str {
        ".*"
    }
    fn number(&self, n: u64) -> String {
        format!("cast({n}, cls)")
    }
    fn assign(&self, name: &str, value: &str) -> String {
        format!("  {name} = {value};\n")
    }
    fn sqrt(&self) -> String {
        "sqrt".into()
    }
    fn atan2(&self) -> String {
        "atan2".into()
    }
    // eps(cls): 2 eps of the input's class, rotseq's lock threshold.
    fn lock(&self) -> String {
        self.assign("locked", "~(h > 2 * eps(cls))")
    }
    // max ignores NaN here, unlike C's: a NaN h is locked, so r is unused then.
    fn scale(&self) -> String {
        "cast(1, cls) ./ max(h, cast(1, cls))".into()
    }
    fn unless_locked(&self, name: &str, value: &str, fallback: u64) -> String {
        self.assign(name, value) + &format!("  {name}(locked) = {fallback};\n")
    }
    // No in-range atan2 to call: -pi is mapped to pi in place.
    fn angle(&self, name: &str, y: &str, x: &str, guarded: bool) -> String {
        let mut s = self.assign(name, &format!("atan2({y}, {x})"));
        s.push_str(&format!(
            "  {name}({name} <= -cast(pi, cls)) = cast(pi, cls);\n"
        ));
        if guarded {
            s.push_str(&format!("  {name}(locked) = 0;\n"));
        }
        s
    }
    fn any_nan(&self) -> String {
        self.assign("bad", "any(any(isnan(m), 1), 2)")
    }
}

/// The usage line of a call with too few arguments, and the check of a
/// 3x3xN input that names what it got (`got 3x4 int32`): a 4-D array is
/// refused rather than read as N = its last two sizes' product.
fn check_matrices(out: &mut String, name: &str, usage: &str) {
    out.push_str(&format!(
        "  if nargin < 1\n\
         \x20   error('rotseq:usage', 'usage: {usage} = {name}(m), m a 3x3xN double or single array');\n\
         \x20 end\n\
         \x20 if ~isfloat(m) || size(m, 1) ~= 3 || size(m, 2) ~= 3 || ndims(m) > 3\n\
         \x20   error('rotseq:shape', '{name}: expected a 3x3xN double or single array, got %s %s', rotseq_size(m), class(m));\n\
         \x20 end\n"
    ));
}

/// The local function every file that checks its input ends with: the
/// size as `3x4x2`.
const SIZE_TEXT: &str =
    "\nfunction s = rotseq_size(x)\n  s = sprintf('%dx', size(x));\n  s = s(1:end-1);\nend\n";

/// What the help comment of one function says: its H1 line is ` NAME
/// <what> of <sequence> (<form>) from <from>`, `doc` follows.
struct Help<'a> {
    what: &'a str,
    from: &'a str,
    doc: Vec<String>,
}

/// Opens the file of `rotseq_<stem>_<function>`: the signature `function
/// <outputs> = NAME(<inputs>)`, the help comment and the file header.
/// Returns the function's name and the text so far.
fn open(
    p: &Plan,
    function: &str,
    outputs: &str,
    inputs: &str,
    help: Help,
    version: &str,
) -> (String, String) {
    let name = format!("rotseq_{}_{function}", p.stem);
    let mut out = format!("function {outputs} = {name}({inputs})\n");
    out.push_str(&format!(
        "% {} {} of {} ({}) from {}\n",
        name.to_uppercase(),
        help.what,
        p.sequence.name(),
        p.form.label(),
        help.from
    ));
    for l in &help.doc {
        out.push_str(&format!("%   {l}\n").replace("   \n", "\n"));
    }
    out.push_str("%\n");
    for l in header_lines(version, "matlab", INDEXING) {
        out.push_str(&format!("% {l}\n"));
    }
    // After the help block (whose first line is the H1 line `lookfor` reads).
    out.push_str(&format!(
        "\n% SPDX-License-Identifier: {}\n",
        super::LICENSE
    ));
    (name, out)
}

/// One `.m` file: (file name, contents).
pub type File = (String, String);

fn decompose(p: &Plan, version: &str) -> File {
    let mut doc = p.decompose_doc(INDEXING);
    doc.push(String::new());
    doc.push("m: 3x3xN (double or single); angles: Nx3 of its class, [a1 a2 a3] per row;".into());
    doc.push("locked: Nx1 logical.".into());
    let help = Help {
        what: "angles",
        from: "3x3xN rotation matrices",
        doc,
    };
    let (name, mut out) = open(p, "decompose", "[angles, locked]", "m", help, version);
    check_matrices(&mut out, &name, "[angles, locked]");
    out.push_str("  cls = class(m);\n  m = reshape(m, 3, 3, []);\n");
    Matlab.steps(&mut out, &p.steps);
    out.push_str(concat!(
        "  bad = bad(:);\n",
        "  angles = [a1(:), a2(:), a3(:)];\n",
        "  angles(bad, :) = NaN;\n",
        "  locked = locked(:) | bad;\n",
        "end\n",
    ));
    out.push_str(SIZE_TEXT);
    (format!("{name}.m"), out)
}

fn decompose_checked(p: &Plan, version: &str) -> File {
    let doc = vec![
        "decompose, after checking that m is a rotation as rotseq's checked decompose does: every".into(),
        format!(
            "entry finite, det >= 0, every entry of M M^T - I within rotseq's tolerance ({} in double, {} in single).",
            Precision::F64.tolerance(),
            Precision::F32.tolerance()
        ),
        String::new(),
        "m: 3x3xN (double or single); angles: Nx3 of its class, NaN rows where m is not a rotation;".into(),
        "flag: Nx1 double, 0 free, 1 locked, 3 not a rotation.".into(),
    ];
    let help = Help {
        what: "angles, checked,",
        from: "3x3xN matrices",
        doc,
    };
    let (name, mut out) = open(p, "decompose_checked", "[angles, flag]", "m", help, version);
    check_matrices(&mut out, &name, "[angles, flag]");
    out.push_str(&format!(
        "  [angles, locked] = rotseq_{stem}_decompose(m);\n\
         \x20 m = reshape(m, 3, 3, []);\n\
         \x20 if isa(m, 'single'), tol = single({t32}); else, tol = {t64}; end\n\
         \x20 d = @(i, j) m(i,1,:) .* m(j,1,:) + m(i,2,:) .* m(j,2,:) + m(i,3,:) .* m(j,3,:);\n\
         \x20 dev = max(max(max(abs(d(1,1) - 1), abs(d(2,2) - 1)), max(abs(d(3,3) - 1), abs(d(1,2)))), max(abs(d(1,3)), abs(d(2,3))));\n\
         \x20 dt = m(1,1,:) .* (m(2,2,:) .* m(3,3,:) - m(2,3,:) .* m(3,2,:)) ...\n\
         \x20   - m(1,2,:) .* (m(2,1,:) .* m(3,3,:) - m(2,3,:) .* m(3,1,:)) ...\n\
         \x20   + m(1,3,:) .* (m(2,1,:) .* m(3,2,:) - m(2,2,:) .* m(3,1,:));\n\
         \x20 ok = all(all(isfinite(m), 1), 2) & dev <= tol & ~(dt < 0);\n\
         \x20 ok = ok(:);\n\
         \x20 flag = double(locked);\n\
         \x20 flag(~ok) = 3;\n\
         \x20 angles(~ok, :) = NaN;\n\
         end\n",
        stem = p.stem,
        t32 = Precision::F32.tolerance(),
        t64 = Precision::F64.tolerance(),
    ));
    out.push_str(SIZE_TEXT);
    (format!("{name}.m"), out)
}

fn compose(p: &Plan, version: &str) -> File {
    let mut doc = p.compose_doc();
    doc.push(String::new());
    doc.push("angles: Nx3 (double or single), [a1 a2 a3] per row; m: 3x3xN of its class.".into());
    let help = Help {
        what: "3x3xN rotation matrices",
        from: "Nx3 angles",
        doc,
    };
    let (name, mut out) = open(p, "compose", "m", "angles", help, version);
    out.push_str(&format!(
        "  if nargin < 1\n\
         \x20   error('rotseq:usage', 'usage: m = {name}(angles), angles an Nx3 double or single array');\n\
         \x20 end\n\
         \x20 if ~isfloat(angles) || size(angles, 2) ~= 3 || ndims(angles) ~= 2\n\
         \x20   error('rotseq:shape', '{name}: expected an Nx3 double or single array, got %s %s', rotseq_size(angles), class(angles));\n\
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
            out.push_str(&Matlab.assign(&Matlab.entry(i, j), &Matlab.expr(e)));
        }
    }
    out.push_str("end\n");
    out.push_str(SIZE_TEXT);
    (format!("{name}.m"), out)
}

/// The argument checks and the common class of two Nx3 inputs.
fn pair(out: &mut String, name: &str, outputs: &str, x: &str, y: &str) {
    out.push_str(&format!(
        "  if nargin < 2\n\
         \x20   error('rotseq:usage', 'usage: {outputs} = {name}({x}, {y}), two Nx3 double or single arrays');\n\
         \x20 end\n\
         \x20 if ~isfloat({x}) || ~isfloat({y}) || size({x}, 2) ~= 3 || ndims({x}) ~= 2 || ~isequal(size({x}), size({y}))\n\
         \x20   error('rotseq:shape', '{name}: expected two Nx3 double or single arrays of the same size, got %s %s and %s %s', rotseq_size({x}), class({x}), rotseq_size({y}), class({y}));\n\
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
        format!("({}) .* ones(n, 1, cls)", Matlab.expr(e))
    } else {
        Matlab.expr(e)
    }
}

fn angular_velocity(p: &Plan, version: &str) -> File {
    let r = &p.rates;
    let mut doc = r.velocity_doc(p);
    doc.push(String::new());
    doc.push("angles, rates: Nx3 (double or single; single when both are), [a1 a2 a3] and".into());
    doc.push("[da1 da2 da3] per row; omega_moving, omega_fixed: Nx3.".into());
    let help = Help {
        what: "angular velocity",
        from: "Nx3 angles and rates",
        doc,
    };
    let (name, mut out) = open(
        p,
        "angular_velocity",
        "[omega_moving, omega_fixed]",
        "angles, rates",
        help,
        version,
    );
    pair(
        &mut out,
        &name,
        "[omega_moving, omega_fixed]",
        "angles",
        "rates",
    );
    out.push_str("  n = size(angles, 1);\n");
    trig(&mut out);
    for k in 1..=3 {
        out.push_str(&format!("  d{k} = rates(:, {k});\n"));
    }
    for (v, e) in numbered([("wm", &r.omega_moving), ("wf", &r.omega_fixed)]) {
        out.push_str(&Matlab.assign(&v, &column(e)));
    }
    out.push_str("  omega_moving = [wm0, wm1, wm2];\n  omega_fixed = [wf0, wf1, wf2];\nend\n");
    out.push_str(SIZE_TEXT);
    (format!("{name}.m"), out)
}

fn angle_rates(p: &Plan, version: &str) -> File {
    let r = &p.rates;
    let mut doc = r.rates_doc(
        p,
        "rates: Nx3, NaN in the rows that are singular or have a NaN or infinite input;",
    );
    doc.push("singular: Nx1 logical, true where rotseq returns RatesError::Singular.".into());
    doc.push(String::new());
    doc.push("angles, omega_moving: Nx3 (double or single; single when both are).".into());
    let help = Help {
        what: "angle rates",
        from: "Nx3 angles and moving-frame angular velocities",
        doc,
    };
    let (name, mut out) = open(
        p,
        "angle_rates",
        "[rates, singular]",
        "angles, omega_moving",
        help,
        version,
    );
    pair(
        &mut out,
        &name,
        "[rates, singular]",
        "angles",
        "omega_moving",
    );
    out.push_str("  n = size(angles, 1);\n");
    for k in 1..=3 {
        out.push_str(&format!("  w{k} = omega_moving(:, {k});\n"));
    }
    trig(&mut out);
    out.push_str(&format!("  lock = {};\n", Matlab.atom(r.lock)));
    for (v, e) in numbered([("whole", &r.whole), ("over", &r.over)]) {
        out.push_str(&Matlab.assign(&v, &column(e)));
    }
    out.push_str(
        "  rates = [whole0 + over0 ./ lock, whole1 + over1 ./ lock, whole2 + over2 ./ lock];\n\
         \x20 finite = all(isfinite(angles), 2) & all(isfinite(omega_moving), 2);\n\
         \x20 singular = finite & (lock == 0 | ~all(isfinite(rates), 2));\n\
         \x20 rates(~finite | singular, :) = NaN;\n\
         end\n",
    );
    out.push_str(SIZE_TEXT);
    (format!("{name}.m"), out)
}

/// Every file for `plans`, generated by rotseq `version`: decompose,
/// compose, angular velocity and angle rates per plan, in order.
pub fn files(plans: &[Plan], version: &str) -> Vec<File> {
    files_with(plans, version, &Options::default())
}

/// The files for `plans` with `opts`' functions and checked variant
/// (MATLAB follows its input's class: the precisions are not read).
pub fn files_with(plans: &[Plan], version: &str, opts: &Options) -> Vec<File> {
    let mut v = Vec::new();
    for p in plans {
        if opts.has(Function::Decompose) {
            v.push(decompose(p, version));
            if opts.checked {
                v.push(decompose_checked(p, version));
            }
        }
        if opts.has(Function::Compose) {
            v.push(compose(p, version));
        }
        if opts.has(Function::AngularVelocity) {
            v.push(angular_velocity(p, version));
        }
        if opts.has(Function::AngleRates) {
            v.push(angle_rates(p, version));
        }
    }
    v
}
