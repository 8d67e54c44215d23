//! The derivation of one sequence in one form: its matrix, inverse formulas and gimbal-lock cases.
//!
//! Which entries give each angle, the residual that gives a1, and the two
//! singular cases: everything is found by inspecting the symbolic matrix;
//! nothing is tabulated per sequence.

use crate::rates::{self, Rates};
use crate::sequence::{Form, Sequence};
use crate::symbolic::pass;
use crate::symbolic::{Angle, Arg, Env, Factor, Mat3, Poly};
use std::fmt;

/// `sign * t_{row+1, col+1}`: one matrix entry with a sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EntryRef {
    /// Zero-based row.
    pub row: usize,
    /// Zero-based column.
    pub col: usize,
    /// +1 or -1.
    pub sign: i64,
}

impl EntryRef {
    /// Its value in a numeric matrix.
    pub fn eval(self, t: &[[f64; 3]; 3]) -> f64 {
        self.sign as f64 * t[self.row][self.col]
    }
}

/// Which trigonometric function of the middle angle a2 one matrix entry
/// equals alone: the sine (Cardan) or the cosine (Euler). It decides how
/// a2 is read back, its range, and where the sequence locks. (The generated
/// code passes the same fact as `SINE_LIKE` to `rotseq::__private::middle`.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MiddleTrig {
    /// An entry is +-sin(a2) (Cardan): a2 = atan2(entry, hypot(pair)),
    /// in [-pi/2, pi/2]; singular at cos(a2) = 0.
    SineLike,
    /// An entry is +-cos(a2) (Euler): a2 = atan2(hypot(pair), entry),
    /// in [0, pi]; singular at sin(a2) = 0.
    CosineLike,
}

/// A singular value of the middle angle, where the sequence is in gimbal
/// lock: the same concept, name and variants as `rotseq::LockAt`, which
/// reports it at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LockAt {
    /// a2 = pi/2.
    HalfPi,
    /// a2 = -pi/2.
    MinusHalfPi,
    /// a2 = 0.
    Zero,
    /// a2 = pi.
    Pi,
}

impl LockAt {
    /// (sin, cos) of the value, exactly.
    pub fn sin_cos(self) -> (i64, i64) {
        match self {
            LockAt::HalfPi => (1, 0),
            LockAt::MinusHalfPi => (-1, 0),
            LockAt::Zero => (0, 1),
            LockAt::Pi => (0, -1),
        }
    }

    /// `pi/2`, `-pi/2`, `0`, `pi`.
    pub fn text(self) -> &'static str {
        match self {
            LockAt::HalfPi => "pi/2",
            LockAt::MinusHalfPi => "-pi/2",
            LockAt::Zero => "0",
            LockAt::Pi => "pi",
        }
    }

    /// Radians.
    pub fn radians(self) -> f64 {
        use std::f64::consts::{FRAC_PI_2, PI};
        match self {
            LockAt::HalfPi => FRAC_PI_2,
            LockAt::MinusHalfPi => -FRAC_PI_2,
            LockAt::Zero => 0.0,
            LockAt::Pi => PI,
        }
    }
}

/// One singular case.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct LockCase {
    /// Where it sits: the middle angle's singular value (named `at` as in
    /// `rotseq::Lock::Locked`).
    pub at: LockAt,
    /// The matrix with that value substituted and angle sums folded.
    pub reduced: Mat3,
    /// The combination the reduced matrix depends on: a1 + a3 or a1 - a3.
    pub combination: Arg,
    /// Entry equal to sin(combination).
    pub sin: EntryRef,
    /// Entry equal to cos(combination).
    pub cos: EntryRef,
}

impl LockCase {
    /// +1 when the combination is a1 + a3, -1 for a1 - a3.
    pub fn combination_sign(&self) -> i32 {
        self.combination.terms()[1].1
    }
}

/// Which side the a3 rotation sits on in the product, and so how it is
/// undone to form the residual.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// M = E3 X: residual X = E3^T M.
    Left,
    /// M = X E3: residual X = M E3^T.
    Right,
}

/// Everything derived for one sequence in one form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Derivation {
    /// The sequence.
    pub sequence: Sequence,
    /// The form.
    pub form: Form,
    /// The closed-form matrix in a1, a2, a3.
    pub matrix: Mat3,
    /// Whether the middle entry is sin(a2) or cos(a2).
    pub middle_trig: MiddleTrig,
    /// The entry equal to sin(a2) or cos(a2).
    pub middle: EntryRef,
    /// Entries equal to f(a2) sin(a3) and f(a2) cos(a3), f = cos (Cardan) or
    /// sin (Euler), non-negative over the range of a2.
    pub a3_pair: [EntryRef; 2],
    /// The same for a1, from the middle entry's other line (documentation
    /// and cross-checks; the decomposition takes a1 from the residual).
    pub a1_pair: [EntryRef; 2],
    /// Where the a3 rotation is undone.
    pub residual_side: Side,
    /// The residual as polynomials in t11..t33, sin(a3) and cos(a3).
    pub residual: Mat3,
    /// The residual as a function of a1 and a2 alone.
    pub residual_angles: Mat3,
    /// sin(a1) as an expression in the residual entries (t and a3).
    pub a1_sin: Poly,
    /// cos(a1) likewise.
    pub a1_cos: Poly,
    /// The two singular cases, in the order (pi/2, -pi/2) or (0, pi).
    pub locks: [LockCase; 2],
    /// Angular velocity, angle rates and angular acceleration.
    pub rates: Rates,
}

/// A structure the engine expected but did not find: a broken invariant of
/// the engine, never a mistake of the caller (every valid sequence
/// derives). Front ends report it as an internal error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeriveError(pub String);

impl fmt::Display for DeriveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DeriveError {}

fn err<T>(msg: impl Into<String>) -> Result<T, DeriveError> {
    Err(DeriveError(msg.into()))
}

/// `Some((sign, factor))` when `p` is +-factor.
fn unit_factor(p: &Poly) -> Option<(i64, &Factor)> {
    p.as_single_factor().filter(|(c, _)| c.abs() == 1)
}

/// For `p = +-f2 * trig(x)`, returns (sign, is_sine, x).
fn scaled_outer(p: &Poly, f2: &Factor) -> Option<(i64, bool, Angle)> {
    let [t] = p.terms.as_slice() else { return None };
    if t.coef.abs() != 1 || t.mono.degree() != 2 || t.mono.power(f2) != 1 {
        return None;
    }
    let rest = t.mono.without(f2, 1)?;
    let (f, _) = rest.powers().next()?;
    match f {
        Factor::Sin(a) => Some((t.coef, true, a.single()?)),
        Factor::Cos(a) => Some((t.coef, false, a.single()?)),
        Factor::Entry(..) | Factor::Sym(..) => None,
    }
}

/// A pair of cells `f2 sin(x)`, `f2 cos(x)` for one outer angle x.
fn outer_pair(m: &Mat3, cells: [(usize, usize); 2], f2: &Factor) -> Option<(Angle, [EntryRef; 2])> {
    let mut sin = None;
    let mut cos = None;
    let mut angle = None;
    for (r, c) in cells {
        let (sign, is_sine, x) = scaled_outer(&m.rows[r][c], f2)?;
        if angle.is_some_and(|a| a != x) {
            return None;
        }
        angle = Some(x);
        let e = EntryRef {
            row: r,
            col: c,
            sign,
        };
        if is_sine {
            sin = Some(e)
        } else {
            cos = Some(e)
        }
    }
    Some((angle?, [sin?, cos?]))
}

/// The first entry (positive ones first, then row-major) equal to +-sin(arg) or +-cos(arg) for an arg
/// accepted by `want`.
fn find_unit(m: &Mat3, sine: bool, want: impl Fn(&Arg) -> bool) -> Option<(EntryRef, Arg)> {
    // A positive entry reads better in a formula: try those first.
    for positive in [true, false] {
        if let Some(hit) = find_unit_signed(m, sine, &want, positive) {
            return Some(hit);
        }
    }
    None
}

fn find_unit_signed(
    m: &Mat3,
    sine: bool,
    want: &impl Fn(&Arg) -> bool,
    positive: bool,
) -> Option<(EntryRef, Arg)> {
    for r in 0..3 {
        for c in 0..3 {
            if let Some((sign, f)) =
                unit_factor(&m.rows[r][c]).filter(|(s, _)| (*s > 0) == positive)
            {
                let hit = match (f, sine) {
                    (Factor::Sin(a), true) | (Factor::Cos(a), false) => want(a).then(|| a.clone()),
                    _ => None,
                };
                if let Some(a) = hit {
                    return Some((
                        EntryRef {
                            row: r,
                            col: c,
                            sign,
                        },
                        a,
                    ));
                }
            }
        }
    }
    None
}

impl Derivation {
    /// Derives everything for `sequence` in `form`.
    pub fn new(sequence: Sequence, form: Form) -> Result<Derivation, DeriveError> {
        let matrix = form.matrix(sequence);
        let what = format!("{sequence} ({})", form.label());

        // 1. The entry that is +-sin(a2) or +-cos(a2) alone.
        let mut middle = None;
        for r in 0..3 {
            for c in 0..3 {
                if let Some((sign, f)) = unit_factor(&matrix.rows[r][c]) {
                    let trig = match f {
                        Factor::Sin(a) if a.single() == Some(Angle::A2) => MiddleTrig::SineLike,
                        Factor::Cos(a) if a.single() == Some(Angle::A2) => MiddleTrig::CosineLike,
                        _ => continue,
                    };
                    if middle.is_some() {
                        return err(format!("{what}: two entries hold the middle angle alone"));
                    }
                    middle = Some((
                        trig,
                        EntryRef {
                            row: r,
                            col: c,
                            sign,
                        },
                    ));
                }
            }
        }
        let Some((middle_trig, mid)) = middle else {
            return err(format!("{what}: no entry holds the middle angle alone"));
        };

        // 2. Its row and column pair to give the outer angles, scaled by the
        // cofactor f2 that is non-negative over the range of a2.
        let f2 = match middle_trig {
            MiddleTrig::SineLike => Factor::cos(Angle::A2),
            MiddleTrig::CosineLike => Factor::sin(Angle::A2),
        };
        let others = |i: usize| -> [usize; 2] {
            let v: Vec<usize> = (0..3).filter(|&k| k != i).collect();
            [v[0], v[1]]
        };
        let [c0, c1] = others(mid.col);
        let [r0, r1] = others(mid.row);
        let row_pair = outer_pair(&matrix, [(mid.row, c0), (mid.row, c1)], &f2);
        let col_pair = outer_pair(&matrix, [(r0, mid.col), (r1, mid.col)], &f2);
        let (Some(row_pair), Some(col_pair)) = (row_pair, col_pair) else {
            return err(format!(
                "{what}: the middle entry's row and column do not pair up"
            ));
        };
        let (a3_pair, a1_pair) = match (row_pair.0, col_pair.0) {
            (Angle::A3, Angle::A1) => (row_pair.1, col_pair.1),
            (Angle::A1, Angle::A3) => (col_pair.1, row_pair.1),
            _ => return err(format!("{what}: the pairs do not hold a1 and a3")),
        };

        // 3. The residual: undo the a3 rotation, symbolically in t and in
        // the angles.
        let factors = form.factors(sequence);
        let (side, e3) = if factors[0].angle == Angle::A3 {
            (Side::Left, factors[0].matrix())
        } else if factors[2].angle == Angle::A3 {
            (Side::Right, factors[2].matrix())
        } else {
            return err(format!("{what}: the a3 rotation is not at either end"));
        };
        let undo = |m: &Mat3| match side {
            Side::Left => e3.transpose().mul(m),
            Side::Right => m.mul(&e3.transpose()),
        };
        let residual = undo(&Mat3::entries());
        let residual_angles = undo(&matrix);
        if residual_angles
            .rows
            .iter()
            .flatten()
            .any(|p| p.mentions(Angle::A3))
        {
            return err(format!(
                "{what}: undoing the a3 rotation left a3 in the residual"
            ));
        }
        let is_a1 = |a: &Arg| a.single() == Some(Angle::A1);
        let (Some((s1, _)), Some((c1, _))) = (
            find_unit(&residual_angles, true, is_a1),
            find_unit(&residual_angles, false, is_a1),
        ) else {
            return err(format!("{what}: no residual entry holds a1 alone"));
        };
        let a1_sin = residual.rows[s1.row][s1.col].scale(s1.sign);
        let a1_cos = residual.rows[c1.row][c1.col].scale(c1.sign);

        // 4. The singular cases.
        let values = match middle_trig {
            MiddleTrig::SineLike => [LockAt::HalfPi, LockAt::MinusHalfPi],
            MiddleTrig::CosineLike => [LockAt::Zero, LockAt::Pi],
        };
        let locks = [
            lock_case(&matrix, values[0], &what)?,
            lock_case(&matrix, values[1], &what)?,
        ];

        // 5. The rates: det E must vanish exactly where the decomposition
        // locks, at f2 = 0.
        let rates = rates::derive(&matrix, form, f2.clone(), &what).map_err(DeriveError)?;

        Ok(Derivation {
            rates,
            sequence,
            form,
            matrix,
            middle_trig,
            middle: mid,
            a3_pair,
            a1_pair,
            residual_side: side,
            residual,
            residual_angles,
            a1_sin,
            a1_cos,
            locks,
        })
    }

    /// Derivations for all 12 sequences in all 4 forms, in listing order.
    pub fn all() -> Result<Vec<Derivation>, DeriveError> {
        let mut v = Vec::new();
        for s in Sequence::all() {
            for f in Form::ALL {
                v.push(Derivation::new(s, f)?);
            }
        }
        Ok(v)
    }

    /// Checks that the residual entries for a1 are linear in sin(a3),
    /// cos(a3): the generated code (the macros' Rust, the emitted C, NumPy
    /// and MATLAB) feeds them the unscaled pair h sin(a3), h cos(a3), which
    /// is exact only then (both carry the same h > 0, which atan2 ignores).
    /// An engine invariant every code generator checks, in one place.
    #[doc(hidden)]
    pub fn check_residual_linear(&self) -> Result<(), DeriveError> {
        let (s, c) = (Factor::sin(Angle::A3), Factor::cos(Angle::A3));
        for p in [&self.a1_sin, &self.a1_cos] {
            if p.terms
                .iter()
                .any(|t| t.mono.power(&s) + t.mono.power(&c) != 1)
            {
                return Err(DeriveError(format!(
                    "{} ({}): the residual entries for a1 are not linear in sin(a3), cos(a3)",
                    self.sequence,
                    self.form.label()
                )));
            }
        }
        Ok(())
    }

    /// Evaluates the derived formulas on a numeric matrix, with the lock
    /// policy of docs/CONVENTIONS.md: when the cofactor `h` (distance to the
    /// singularity) is at most `threshold`, a3 = 0 and a1 takes the
    /// combination. Returns (angles, h). This is the reference the
    /// generated code is tested against.
    pub fn decompose(&self, t: &[[f64; 3]; 3], threshold: f64) -> ([f64; 3], f64) {
        let [s3, c3] = self.a3_pair.map(|e| e.eval(t));
        let h = s3.hypot(c3);
        let m = self.middle.eval(t);
        let a2 = match self.middle_trig {
            MiddleTrig::SineLike => m.atan2(h),
            MiddleTrig::CosineLike => h.atan2(m),
        };
        let (a3, sin3, cos3) = if h <= threshold {
            (0.0, 0.0, 1.0)
        } else {
            (s3.atan2(c3), s3 / h, c3 / h)
        };
        // The residual is linear in sin(a3), cos(a3): evaluate it at the
        // sine and cosine read from the pair, as the generated code does.
        let env = Env {
            entries: *t,
            ..Env::angles([0.0, 0.0, a3])
        };
        let sc = |p: &Poly| eval_with_a3(p, &env, sin3, cos3);
        let a1 = sc(&self.a1_sin).atan2(sc(&self.a1_cos));
        ([a1, a2, a3], h)
    }
}

/// Evaluates a polynomial in t and trig(a3) with given sin(a3), cos(a3).
pub fn eval_with_a3(p: &Poly, env: &Env, sin3: f64, cos3: f64) -> f64 {
    let s = Factor::sin(Angle::A3);
    let c = Factor::cos(Angle::A3);
    p.terms
        .iter()
        .map(|t| {
            let mut v = t.coef as f64;
            for (f, k) in t.mono.powers() {
                let x = if *f == s {
                    sin3
                } else if *f == c {
                    cos3
                } else {
                    f.eval(env)
                };
                v *= x.powi(k as i32);
            }
            v
        })
        .sum()
}

fn lock_case(matrix: &Mat3, at: LockAt, what: &str) -> Result<LockCase, DeriveError> {
    let (s, c) = at.sin_cos();
    let reduced = matrix.map(|p| pass::simplify_with_angle_sums(&p.substitute(Angle::A2, s, c)));
    let is_comb = |a: &Arg| matches!(a.terms(), [(Angle::A1, 1), (Angle::A3, k)] if k.abs() == 1);
    let (Some((sin, comb)), Some((cos, comb2))) = (
        find_unit(&reduced, true, is_comb),
        find_unit(&reduced, false, is_comb),
    ) else {
        return err(format!(
            "{what}: at a2 = {} no entry holds a1 +- a3 alone",
            at.text()
        ));
    };
    if comb != comb2 {
        return err(format!(
            "{what}: at a2 = {} sine and cosine disagree",
            at.text()
        ));
    }
    // Every angle left must be inside the combination: the matrix depends
    // on it alone.
    for p in reduced.rows.iter().flatten() {
        for t in &p.terms {
            for (f, _) in t.mono.powers() {
                if f.arg() != Some(&comb) {
                    return err(format!(
                        "{what}: at a2 = {} the reduced matrix still holds separate angles",
                        at.text()
                    ));
                }
            }
        }
    }
    Ok(LockCase {
        at,
        reduced,
        combination: comb,
        sin,
        cos,
    })
}
