//! The NumPy module: functions vectorised over (..., 3, 3) and (..., 3) arrays, no Python loops.

use super::{Function, Options, Plan, Syntax, angle_call, header_lines, numbered};

/// How NumPy indexes tIJ.
const INDEXING: &str = "m[..., i, j] = t(i+1)(j+1), zero-based";

/// The NumPy spelling; integer constants as arrays of the input's type, so
/// that float32 stays float32 under every NumPy casting rule.
struct NumPy;

impl Syntax for NumPy {
    fn entry(&self, row: usize, col: usize) -> String {
        format!("m[..., {row}, {col}]")
    }
    fn times(&self) -> &'static str {
        "*"
    }
    fn number(&self, n: u64) -> String {
        format!("_const({n}, dt)")
    }
    fn assign(&self, name: &str, value: &str) -> String {
        format!("    {name} = {value}\n")
    }
    fn sqrt(&self) -> String {
        "np.sqrt".into()
    }
    fn atan2(&self) -> String {
        "np.arctan2".into()
    }
    fn lock(&self) -> String {
        self.assign("locked", "~(h > _threshold(dt))")
    }
    fn scale(&self) -> String {
        "_const(1, dt) / np.maximum(h, _const(1, dt))".into()
    }
    fn unless_locked(&self, name: &str, value: &str, fallback: u64) -> String {
        let fallback = self.number(fallback);
        self.assign(name, &format!("np.where(locked, {fallback}, {value})"))
    }
    fn angle(&self, name: &str, y: &str, x: &str, guarded: bool) -> String {
        angle_call(self, name, &format!("_atan2_in_range({y}, {x})"), guarded)
    }
    fn any_nan(&self) -> String {
        self.assign("bad", "np.isnan(m).any(axis=(-2, -1))")
    }
}

/// `def <stem>_<function>(<args>):` and its docstring: `lines` (the first
/// a summary line), then `extra`, the arguments and results, as a paragraph.
fn def(out: &mut String, p: &Plan, function: &str, args: &str, lines: &[String], extra: &str) {
    out.push_str(&format!("def {}_{function}({args}):\n", p.stem));
    out.push_str("    \"\"\"");
    for (i, l) in lines.iter().enumerate() {
        if i > 0 {
            out.push_str("    ");
        }
        out.push_str(l);
        out.push('\n');
        if i == 0 {
            out.push('\n');
        }
    }
    out.push_str(&format!("\n    {extra}\n"));
    out.push_str("    \"\"\"\n");
}

fn decompose(out: &mut String, p: &Plan) {
    def(
        out,
        p,
        "decompose",
        "m",
        &p.decompose_doc(INDEXING),
        "m: array of shape (..., 3, 3), float32 kept, anything else as float64.\n    Returns (angles, locked): angles (..., 3) of m's type, locked (...) bool.",
    );
    out.push_str("    m = _matrices(m)\n    dt = m.dtype\n");
    // Infinite or huge entries (inf * 0, overflowing squares) answer as the
    // Rust code does; NumPy's warnings about them would only be noise.
    out.push_str("    with np.errstate(invalid=\"ignore\", over=\"ignore\"):\n");
    let mut steps = String::new();
    NumPy.steps(&mut steps, &p.steps);
    for l in steps.lines() {
        out.push_str(&format!("    {l}\n"));
    }
    out.push_str(concat!(
        "    angles = np.stack([a1, a2, a3], axis=-1)\n",
        "    angles[bad] = np.nan\n",
        "    return angles, locked | bad\n\n\n",
    ));
}

fn decompose_checked(out: &mut String, p: &Plan) {
    let doc = vec![
        format!(
            "{}, {}: decompose, after checking that m is a rotation as rotseq's checked decompose does.",
            p.sequence.name(),
            p.form.label()
        ),
        "Every entry finite, det m >= 0, every entry of M M^T - I within rotseq's tolerance (1e-6 in".into(),
        "float64, 1e-4 in float32).".into(),
    ];
    def(
        out,
        p,
        "decompose_checked",
        "m",
        &doc,
        &format!(
            "Returns (angles, flag): flag (...) int8, 0 free, 1 locked, 3 not a rotation (angles NaN there).\n    Otherwise as {}_decompose.",
            p.stem
        ),
    );
    out.push_str(&format!(
        "    m = _matrices(m)\n    angles, locked = {}_decompose(m)\n    ok = _is_rotation(m)\n    angles[~ok] = np.nan\n    return angles, np.where(ok, locked.astype(np.int8), np.int8(3))\n\n\n",
        p.stem
    ));
}

fn compose(out: &mut String, p: &Plan) {
    def(
        out,
        p,
        "compose",
        "angles",
        &p.compose_doc(),
        "angles: array of shape (..., 3); returns (..., 3, 3) of its type.",
    );
    out.push_str("    a = _angles(angles)\n    dt = a.dtype\n");
    trig(out);
    out.push_str("    m = np.empty(a.shape[:-1] + (3, 3), dtype=dt)\n");
    for (i, row) in p.compose.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            out.push_str(&NumPy.assign(&NumPy.entry(i, j), &NumPy.expr(e)));
        }
    }
    out.push_str("    return m\n\n\n");
}

fn trig(out: &mut String) {
    out.push_str("    with np.errstate(invalid=\"ignore\"):\n");
    for i in 0..3 {
        out.push_str(&format!(
            "        s{n} = np.sin(a[..., {i}])\n        c{n} = np.cos(a[..., {i}])\n",
            n = i + 1
        ));
    }
}

fn angular_velocity(out: &mut String, p: &Plan) {
    let r = &p.rates;
    def(
        out,
        p,
        "angular_velocity",
        "angles, rates",
        &r.velocity_doc(p),
        "angles, rates: arrays of shape (..., 3), broadcast together; float32 kept when both are.\n    Returns (omega_moving, omega_fixed), each (..., 3).",
    );
    out.push_str("    a, d = _pair(angles, rates)\n    dt = a.dtype\n");
    trig(out);
    for i in 0..3 {
        out.push_str(&format!("    d{n} = d[..., {i}]\n", n = i + 1));
    }
    for (name, e) in numbered([("wm", &r.omega_moving), ("wf", &r.omega_fixed)]) {
        out.push_str(&NumPy.assign(&name, &NumPy.expr(e)));
    }
    out.push_str("    return _stack3(wm0, wm1, wm2, a), _stack3(wf0, wf1, wf2, a)\n\n\n");
}

fn angle_rates(out: &mut String, p: &Plan) {
    let r = &p.rates;
    def(
        out,
        p,
        "angle_rates",
        "angles, omega_moving",
        &r.rates_doc(p, "Returns (rates, singular): rates (..., 3), NaN where singular or where an input is NaN or infinite."),
        "angles, omega_moving: arrays of shape (..., 3), broadcast together; float32 kept when both are.\n    singular (...) bool: True where rotseq returns RatesError::Singular (False for NaN/inf input).",
    );
    out.push_str("    a, w = _pair(angles, omega_moving)\n    dt = a.dtype\n");
    for i in 0..3 {
        out.push_str(&format!("    w{n} = w[..., {i}]\n", n = i + 1));
    }
    trig(out);
    out.push_str(&format!("    lock = {}\n", NumPy.atom(r.lock)));
    out.push_str("    with np.errstate(divide=\"ignore\", invalid=\"ignore\", over=\"ignore\"):\n");
    for (name, e) in numbered([("whole", &r.whole), ("over", &r.over)]) {
        // One level deeper: inside the errstate block.
        out.push_str(&format!("    {}", NumPy.assign(&name, &NumPy.expr(e))));
    }
    out.push_str(
        concat!(
            "        rates = _stack3(whole0 + over0 / lock, whole1 + over1 / lock, whole2 + over2 / lock, a)\n",
            "    finite = np.all(np.isfinite(a), axis=-1) & np.all(np.isfinite(w), axis=-1)\n",
            "    singular = finite & ((lock == 0) | ~np.all(np.isfinite(rates), axis=-1))\n",
            "    rates[~finite | singular] = np.nan\n",
            "    return rates, singular\n\n\n",
        ),
    );
}

const PRELUDE: &str = r#"import numpy as np


def _float_type(x):
    return np.float32 if x.dtype == np.float32 else np.float64


def _matrices(m):
    m = np.asarray(m)
    m = m.astype(_float_type(m), copy=False)
    if m.ndim < 2 or m.shape[-2:] != (3, 3):
        raise ValueError(f"expected an array of shape (..., 3, 3), got {m.shape}")
    return m


def _angles(a):
    a = np.asarray(a)
    a = a.astype(_float_type(a), copy=False)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise ValueError(f"expected an array of shape (..., 3), got {a.shape}")
    return a


def _pair(x, y):
    # Two (..., 3) arrays in one type (float32 when both are), broadcast together.
    x, y = np.asarray(x), np.asarray(y)
    dt = np.float32 if x.dtype == np.float32 and y.dtype == np.float32 else np.float64
    x, y = _angles(x.astype(dt, copy=False)), _angles(y.astype(dt, copy=False))
    return np.broadcast_arrays(x, y)


def _stack3(p, q, r, like):
    # A constant component (a scalar) takes the shape of the others.
    shape = like.shape[:-1]
    return np.stack([np.broadcast_to(v, shape) for v in (p, q, r)], axis=-1).astype(like.dtype)


def _const(n, dt):
    return dt.type(n)


def _threshold(dt):
    # rotseq's lock threshold: 2 eps of the type.
    return dt.type(2) * np.finfo(dt).eps


def _is_rotation(m):
    # rotseq's checked path: finite entries, det >= 0, |M M^T - I| within
    # Real::DEFAULT_TOLERANCE in every entry, in the same order of operations.
    dt = m.dtype
    tol = dt.type(1e-4) if dt == np.float32 else dt.type(1e-6)
    with np.errstate(invalid="ignore", over="ignore"):
        def dot(i, j):
            return m[..., i, 0] * m[..., j, 0] + m[..., i, 1] * m[..., j, 1] + m[..., i, 2] * m[..., j, 2]
        one = dt.type(1)
        dev = np.maximum.reduce([np.abs(dot(0, 0) - one), np.abs(dot(1, 1) - one), np.abs(dot(2, 2) - one),
                                 np.abs(dot(0, 1)), np.abs(dot(0, 2)), np.abs(dot(1, 2))])
        det = (m[..., 0, 0] * (m[..., 1, 1] * m[..., 2, 2] - m[..., 1, 2] * m[..., 2, 1])
               - m[..., 0, 1] * (m[..., 1, 0] * m[..., 2, 2] - m[..., 1, 2] * m[..., 2, 0])
               + m[..., 0, 2] * (m[..., 1, 0] * m[..., 2, 1] - m[..., 1, 1] * m[..., 2, 0]))
        return np.isfinite(m).all(axis=(-2, -1)) & (dev <= tol) & ~(det < 0)


def _atan2_in_range(y, x):
    # arctan2 mapped into (-pi, pi]: it gives -pi for y = -0 with x < 0.
    a = np.arctan2(y, x)
    pi = a.dtype.type(np.pi)
    return np.where(a <= -pi, pi, a)


"#;

/// The whole module for `plans`, generated by rotseq `version`.
pub fn module(plans: &[Plan], version: &str) -> String {
    module_with(plans, version, &Options::default())
}

/// The module for `plans` with `opts`' functions and checked variant
/// (NumPy follows its input's type: the precisions are not read).
pub fn module_with(plans: &[Plan], version: &str, opts: &Options) -> String {
    let mut out = format!("# SPDX-License-Identifier: {}\n\"\"\"", super::LICENSE);
    let mut head = header_lines(version, "numpy", INDEXING);
    head.extend([
        String::new(),
        "For each sequence <seq> (xyz, ..., zyz) and form <form> (frame_intrinsic, ...):".into(),
        "  <seq>_<form>_decompose(m) -> (angles, locked), m of shape (..., 3, 3);".into(),
        "  <seq>_<form>_decompose_checked(m) -> (angles, flag), flag 3 where m is not a rotation (--checked);".into(),
        "  <seq>_<form>_compose(angles) -> m, angles of shape (..., 3);".into(),
        "  <seq>_<form>_angular_velocity(angles, rates) -> (omega_moving, omega_fixed), (..., 3) each;".into(),
        "  <seq>_<form>_angle_rates(angles, omega_moving) -> (rates, singular).".into(),
        "Vectorised: no Python loop over matrices. float32 input stays float32 (threshold 2 eps of"
            .into(),
        "float32), anything else is computed in float64.".into(),
    ]);
    out.push_str(&head.join("\n"));
    out.push_str("\n\"\"\"\n\n");
    out.push_str(PRELUDE);
    let mut names = Vec::new();
    for p in plans {
        if opts.has(Function::Decompose) {
            decompose(&mut out, p);
            names.push(format!("{}_decompose", p.stem));
            if opts.checked {
                decompose_checked(&mut out, p);
                names.push(format!("{}_decompose_checked", p.stem));
            }
        }
        if opts.has(Function::Compose) {
            compose(&mut out, p);
            names.push(format!("{}_compose", p.stem));
        }
        if opts.has(Function::AngularVelocity) {
            angular_velocity(&mut out, p);
            names.push(format!("{}_angular_velocity", p.stem));
        }
        if opts.has(Function::AngleRates) {
            angle_rates(&mut out, p);
            names.push(format!("{}_angle_rates", p.stem));
        }
    }
    out.push_str("__all__ = [\n");
    for n in names {
        out.push_str(&format!("    \"{n}\",\n"));
    }
    out.push_str("]\n");
    out
}
