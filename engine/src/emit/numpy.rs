//! The NumPy module: functions vectorised over (..., 3, 3) and (..., 3) arrays, no Python loops.

use super::{Atom, Expr, Plan, Signed, Step, header_lines};

/// How NumPy indexes tIJ.
const INDEXING: &str = "m[..., i, j] = t(i+1)(j+1), zero-based";

fn entry(e: Signed) -> String {
    format!(
        "{}m[..., {}, {}]",
        if e.negative { "-" } else { "" },
        e.row,
        e.col
    )
}

fn atom(a: Atom) -> String {
    match a {
        Atom::Entry(r, c) => format!("m[..., {r}, {c}]"),
        Atom::Sn3 => "sn3".into(),
        Atom::Cn3 => "cn3".into(),
        Atom::Sin(i) => format!("s{}", i + 1),
        Atom::Cos(i) => format!("c{}", i + 1),
        Atom::Rate(i) => format!("d{}", i + 1),
        Atom::Omega(i) => format!("w{}", i + 1),
    }
}

/// Integer constants as arrays of the input's type, so that float32 stays
/// float32 under every NumPy casting rule.
fn num(n: u64) -> String {
    format!("_const({n}, dt)")
}

fn expr(e: &Expr) -> String {
    e.render(&atom, "*", &num)
}

fn docstring(out: &mut String, lines: &[String], extra: &[&str]) {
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
    for l in extra {
        out.push_str(&format!("\n    {l}\n"));
    }
    out.push_str("    \"\"\"\n");
}

fn decompose(out: &mut String, p: &Plan) {
    out.push_str(&format!("def {}_decompose(m):\n", p.stem));
    docstring(
        out,
        &p.decompose_doc(INDEXING),
        &[
            "m: array of shape (..., 3, 3), float32 kept, anything else as float64.\n    Returns (angles, locked): angles (..., 3) of m's type, locked (...) bool.",
        ],
    );
    out.push_str("    m = _matrices(m)\n    dt = m.dtype\n");
    for s in &p.steps {
        match s {
            Step::Load { name, entry: e } => out.push_str(&format!("    {name} = {}\n", entry(*e))),
            Step::Hypot => out.push_str("    h = np.sqrt(es * es + ec * ec)\n"),
            Step::Middle { sine_like } => {
                let (y, x) = if *sine_like {
                    ("mid", "h")
                } else {
                    ("h", "mid")
                };
                out.push_str(&format!("    a2 = np.arctan2({y}, {x})\n"));
            }
            Step::Lock => out.push_str("    locked = ~(h > _threshold(dt))\n"),
            Step::Scale => out.push_str("    r = _const(1, dt) / np.maximum(h, _const(1, dt))\n"),
            Step::Outer => out.push_str(
                "    a3 = np.where(locked, _const(0, dt), _atan2_in_range(es, ec))\n\
                 \x20   sn3 = np.where(locked, _const(0, dt), es * r)\n\
                 \x20   cn3 = np.where(locked, _const(1, dt), ec * r)\n",
            ),
            Step::Residual { y, x } => {
                out.push_str(&format!("    y = {}\n    x = {}\n", expr(y), expr(x)))
            }
            Step::First => out.push_str("    a1 = _atan2_in_range(y, x)\n"),
        }
    }
    out.push_str("    return np.stack([a1, a2, a3], axis=-1), locked\n\n\n");
}

fn compose(out: &mut String, p: &Plan) {
    out.push_str(&format!("def {}_compose(angles):\n", p.stem));
    docstring(
        out,
        &p.compose_doc(),
        &["angles: array of shape (..., 3); returns (..., 3, 3) of its type."],
    );
    out.push_str("    a = _angles(angles)\n    dt = a.dtype\n");
    out.push_str("    with np.errstate(invalid=\"ignore\"):\n");
    for i in 0..3 {
        out.push_str(&format!(
            "        s{n} = np.sin(a[..., {i}])\n        c{n} = np.cos(a[..., {i}])\n",
            n = i + 1
        ));
    }
    out.push_str("    m = np.empty(a.shape[:-1] + (3, 3), dtype=dt)\n");
    for (i, row) in p.compose.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            out.push_str(&format!("    m[..., {i}, {j}] = {}\n", expr(e)));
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
    out.push_str(&format!(
        "def {}_angular_velocity(angles, rates):\n",
        p.stem
    ));
    docstring(
        out,
        &r.velocity_doc(p),
        &[
            "angles, rates: arrays of shape (..., 3), broadcast together; float32 kept when both are.\n    Returns (omega_moving, omega_fixed), each (..., 3).",
        ],
    );
    out.push_str("    a, d = _pair(angles, rates)\n    dt = a.dtype\n");
    trig(out);
    for i in 0..3 {
        out.push_str(&format!("    d{n} = d[..., {i}]\n", n = i + 1));
    }
    for (name, es) in [("wm", &r.omega_moving), ("wf", &r.omega_fixed)] {
        for (i, e) in es.iter().enumerate() {
            out.push_str(&format!("    {name}{i} = {}\n", expr(e)));
        }
    }
    out.push_str("    return _stack3(wm0, wm1, wm2, a), _stack3(wf0, wf1, wf2, a)\n\n\n");
}

fn angle_rates(out: &mut String, p: &Plan) {
    let r = &p.rates;
    out.push_str(&format!(
        "def {}_angle_rates(angles, omega_moving):\n",
        p.stem
    ));
    docstring(
        out,
        &r.rates_doc(p, "Returns (rates, singular): rates (..., 3), NaN where singular or where an input is NaN or infinite."),
        &["angles, omega_moving: arrays of shape (..., 3), broadcast together; float32 kept when both are.\n    singular (...) bool: True where rotseq returns RatesError::Singular (False for NaN/inf input)."],
    );
    out.push_str("    a, w = _pair(angles, omega_moving)\n    dt = a.dtype\n");
    for i in 0..3 {
        out.push_str(&format!("    w{n} = w[..., {i}]\n", n = i + 1));
    }
    trig(out);
    out.push_str(&format!("    lock = {}\n", atom(r.lock)));
    out.push_str("    with np.errstate(divide=\"ignore\", invalid=\"ignore\", over=\"ignore\"):\n");
    for (name, es) in [("whole", &r.whole), ("over", &r.over)] {
        for (i, e) in es.iter().enumerate() {
            out.push_str(&format!("        {name}{i} = {}\n", expr(e)));
        }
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


def _atan2_in_range(y, x):
    # arctan2 mapped into (-pi, pi]: it gives -pi for y = -0 with x < 0.
    a = np.arctan2(y, x)
    pi = a.dtype.type(np.pi)
    return np.where(a <= -pi, pi, a)


"#;

/// The whole module for `plans`, generated by rotseq `version`.
pub fn module(plans: &[Plan], version: &str) -> String {
    let mut out = String::from("\"\"\"");
    let mut head = header_lines(version, "numpy", INDEXING);
    head.extend([
        String::new(),
        "For each sequence <seq> (xyz, ..., zyz) and form <form> (frame_intrinsic, ...):".into(),
        "  <seq>_<form>_decompose(m) -> (angles, locked), m of shape (..., 3, 3);".into(),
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
        decompose(&mut out, p);
        compose(&mut out, p);
        names.push(format!("{}_decompose", p.stem));
        angular_velocity(&mut out, p);
        angle_rates(&mut out, p);
        names.push(format!("{}_compose", p.stem));
        names.push(format!("{}_angular_velocity", p.stem));
        names.push(format!("{}_angle_rates", p.stem));
    }
    out.push_str("__all__ = [\n");
    for n in names {
        out.push_str(&format!("    \"{n}\",\n"));
    }
    out.push_str("]\n");
    out
}
