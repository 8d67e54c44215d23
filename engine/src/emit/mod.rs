//! Code for other languages (C, NumPy, MATLAB/Octave, JavaScript), rendered from one language-neutral plan of each derivation.
//!
//! [`Plan::new`] reads a [`Derivation`] into the steps the generated Rust
//! decomposition runs (the macros' `decompose_fn` and
//! `rotseq::__private::middle` / `Middle::finish`): the signed entries of
//! the middle angle and the a3 pair, h, a2, the lock test, the scaling of
//! the pair when h > 1, a3, the residual's y and x, a1. The order and the
//! arithmetic of each step are fixed here, once; [`c`], [`numpy`],
//! [`matlab`] and [`js`] only spell each [`Step`] in their language, so the
//! emitted code computes what the Rust code computes, operation for
//! operation. One step is the emitters' own: [`Step::AnyNan`], the NaN rule
//! (a NaN in any entry gives NaN angles and the lock flag, where the Rust
//! unchecked path reads only the entries its formulas use).

pub mod c;
pub mod js;
pub mod matlab;
pub mod numpy;

use crate::derive::{Derivation, DeriveError, EntryRef, LockAt, MiddleTrig};
use crate::render::latex::{self, Style};
use crate::render::{Names, text};
use crate::sequence::{Form, Sequence};
use crate::symbolic::{Angle, Factor, Poly};

/// One factor of a product in an emitted expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Atom {
    /// The input entry `m[row][col]` (zero-based).
    Entry(usize, usize),
    /// `sn3`: h sin(a3) as the decomposition holds it (0 when locked).
    Sn3,
    /// `cn3`: h cos(a3) likewise (1 when locked).
    Cn3,
    /// `s1`, `s2`, `s3`: the sine of angle a(i+1) in compose.
    Sin(usize),
    /// `c1`, `c2`, `c3`: the cosine.
    Cos(usize),
    /// `d1`, `d2`, `d3`: the rate of angle a(i+1), in the rate functions.
    Rate(usize),
    /// `w1`, `w2`, `w3`: component i of the angular velocity given to the
    /// angle-rate function (moving coordinates).
    Omega(usize),
}

/// One signed product `coef * atom * atom ...` of an [`Expr`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Product {
    /// Subtracted (or, first, negated).
    pub negative: bool,
    /// The magnitude of the integer coefficient.
    pub coef: u64,
    /// The factors, left to right, repeated for powers.
    pub atoms: Vec<Atom>,
}

/// A sum of products, in the engine's term order: the Rust code evaluates
/// the same terms in the same order (`poly_tokens` in rotseq-macros).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Expr(pub Vec<Product>);

impl Expr {
    fn from_poly(p: &Poly, atom: &dyn Fn(&Factor) -> Option<Atom>) -> Result<Expr, DeriveError> {
        let mut out = Vec::new();
        for t in &p.terms {
            let mut atoms = Vec::new();
            for (f, k) in t.mono.powers() {
                let a = atom(f).ok_or_else(|| DeriveError(format!("no code for factor {f:?}")))?;
                atoms.extend(std::iter::repeat_n(a, k as usize));
            }
            out.push(Product {
                negative: t.coef < 0,
                coef: t.coef.unsigned_abs(),
                atoms,
            });
        }
        Ok(Expr(out))
    }

    /// The expression in a language: `atom` spells one factor, `times` is
    /// the product operator, `number` spells an integer constant. Built as
    /// the Rust generator builds it: `-(first)` for a negative first term,
    /// then ` - ` / ` + `, the factors left-associated.
    pub fn render(
        &self,
        atom: &dyn Fn(Atom) -> String,
        times: &str,
        number: &dyn Fn(u64) -> String,
    ) -> String {
        if self.0.is_empty() {
            return number(0);
        }
        let mut out = String::new();
        for (i, p) in self.0.iter().enumerate() {
            let mut parts: Vec<String> = Vec::new();
            if p.coef != 1 || p.atoms.is_empty() {
                parts.push(number(p.coef));
            }
            parts.extend(p.atoms.iter().map(|&a| atom(a)));
            let body = parts.join(&format!(" {times} "));
            match (i, p.negative) {
                (0, true) => out.push_str(&format!("-({body})")),
                (0, false) => out.push_str(&body),
                (_, true) => out.push_str(&format!(" - {body}")),
                (_, false) => out.push_str(&format!(" + {body}")),
            }
        }
        out
    }
}

/// A signed input entry `sign * m[row][col]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signed {
    /// Zero-based row.
    pub row: usize,
    /// Zero-based column.
    pub col: usize,
    /// Negated.
    pub negative: bool,
}

impl From<EntryRef> for Signed {
    fn from(e: EntryRef) -> Signed {
        Signed {
            row: e.row,
            col: e.col,
            negative: e.sign < 0,
        }
    }
}

/// One step of the decomposition, in the order every language runs them.
/// Variable names are fixed: `mid`, `es`, `ec`, `h`, `a2`, `locked`, `r`,
/// `a3`, `sn3`, `cn3`, `y`, `x`, `a1`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Step {
    /// `name = entry`: `mid` (sin a2 or cos a2), `es`, `ec` (h sin a3, h cos a3).
    Load {
        /// The variable.
        name: &'static str,
        /// The signed input entry.
        entry: Signed,
    },
    /// `h = sqrt(es*es + ec*ec)`: the distance to the singularity.
    Hypot,
    /// `a2 = atan2(mid, h)` when `sine_like` (Cardan), else `atan2(h, mid)`.
    Middle {
        /// Whether `mid` is sin(a2).
        sine_like: bool,
    },
    /// `locked = !(h > threshold)`: NaN counts as locked.
    Lock,
    /// `r = 1 / max(h, 1)`: the pair goes in unscaled for a rotation
    /// (h <= 1, r = 1 exactly) and scaled to at most 1 otherwise.
    Scale,
    /// `a3 = atan2_in_range(es, ec)`, `sn3 = es*r`, `cn3 = ec*r`; when
    /// locked `a3 = 0`, `sn3 = 0`, `cn3 = 1`.
    Outer,
    /// `y`, `x`: the residual entries a1 is the atan2 of.
    Residual {
        /// h sin(a1) (times the scale), linear in sn3, cn3.
        y: Expr,
        /// h cos(a1) likewise.
        x: Expr,
    },
    /// `a1 = atan2_in_range(y, x)`: at lock (sn3, cn3 = 0, 1) the
    /// combination a1 +- a3 with a3 = 0.
    First,
    /// `bad = any entry is NaN`: each language's function tail then gives
    /// NaN angles and the lock flag where `bad` holds. The steps above read
    /// only 5 to 7 of the 9 entries, so without it a NaN elsewhere (t11 of
    /// ZYX) would give finite angles, unflagged.
    AnyNan,
}

/// What is known at lock, for comments.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LockNote {
    /// The singular middle value.
    pub at: LockAt,
    /// a1 + a3 (true) or a1 - a3.
    pub sum: bool,
}

/// Everything emitted for one sequence in one form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Plan {
    /// The sequence.
    pub sequence: Sequence,
    /// The form.
    pub form: Form,
    /// `xyz_frame_intrinsic`: the name stem of every emitted function.
    pub stem: String,
    /// The decomposition's steps in order.
    pub steps: Vec<Step>,
    /// The compose matrix, row-major, in `s1..c3`.
    pub compose: [[Expr; 3]; 3],
    /// The two lock cases, in the order (pi/2, -pi/2) or (0, pi).
    pub locks: [LockNote; 2],
    /// The derivation in the text format (`tIJ = ...`, the three angle
    /// lines, the two lock lines), for the comment blocks.
    pub formulas: Vec<String>,
    /// The rate functions, from the engine's rate derivation.
    pub rates: RatePlan,
    /// The same formulas in LaTeX (the engine's renderer, `\\cos\\theta`
    /// style), for a page to typeset.
    pub latex: Latex,
}

/// The LaTeX of one form, each a display-formula body without delimiters,
/// as `rotseq formula --format latex` renders them (standard names
/// phi, theta, psi for a1, a2, a3).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Latex {
    /// `T = R_z(\psi) R_y(\theta) R_x(\phi) = \begin{bmatrix} ... \end{bmatrix}`.
    pub matrix: String,
    /// The formula of each angle, indexed by angle (a1, a2, a3), though
    /// evaluated a2, a3, a1.
    pub angles: [String; 3],
    /// The two lock cases, in the order of [`Plan::locks`]: the reduced
    /// matrix and the combination's formula.
    pub locks: [String; 2],
    /// w_m = E_m (rates), w_f = E_f (rates), the angle rates from w_m and
    /// from w_f, and where they are singular (the acceleration left out).
    pub rates: Vec<String>,
}

impl Latex {
    fn new(d: &Derivation) -> Result<Latex, DeriveError> {
        let names = Names::standard();
        let e = latex::equations(d, Style::Trig, &names);
        let mut r = latex::rate_equations(d, Style::Trig, &names);
        if e.len() != 6 || r.len() != 6 {
            return Err(DeriveError(format!(
                "{}: {} LaTeX equations and {} rate equations, not 6 and 6",
                d.sequence,
                e.len(),
                r.len()
            )));
        }
        // The angular acceleration is not emitted.
        r.remove(4);
        Ok(Latex {
            matrix: e[0].clone(),
            angles: [e[3].clone(), e[1].clone(), e[2].clone()],
            locks: [e[4].clone(), e[5].clone()],
            rates: r,
        })
    }
}

/// The rate functions of one form: the angular velocity from the angle
/// rates, and the angle rates from the angular velocity in moving
/// coordinates with the singular factor as the one divisor, as the
/// generated Rust `angular_velocity_*` / `angle_rates_from_moving_*` compute
/// them (`rotseq::__private::finish_angle_rates` for the last step).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RatePlan {
    /// w_m = E_m (d1, d2, d3), in `s1..c3` and `d1..d3`.
    pub omega_moving: [Expr; 3],
    /// w_f = E_f (d1, d2, d3).
    pub omega_fixed: [Expr; 3],
    /// The part of each rate with no divisor, in `s1..c3` and `w1..w3`.
    pub whole: [Expr; 3],
    /// The part of each rate divided by the lock factor.
    pub over: [Expr; 3],
    /// The lock factor: `c2` (Cardan) or `s2` (Euler), signed as the
    /// inverse divides by it.
    pub lock: Atom,
    /// The engine's text rendering of the rates: the six angular-velocity
    /// lines, the three angle-rate lines and the singular line (the
    /// acceleration lines left out: not emitted).
    pub formulas: Vec<String>,
}

impl RatePlan {
    fn new(d: &Derivation) -> Result<RatePlan, DeriveError> {
        use crate::symbolic::{Symbol, VelocityFrame};
        let r = &d.rates;
        let atom = |f: &Factor| match f {
            Factor::Sin(a) => Some(Atom::Sin(a.single()?.index())),
            Factor::Cos(a) => Some(Atom::Cos(a.single()?.index())),
            Factor::Sym(Symbol::Rate(a)) => Some(Atom::Rate(a.index())),
            Factor::Sym(Symbol::Omega(VelocityFrame::Moving, i)) => {
                Some(Atom::Omega(usize::from(*i)))
            }
            Factor::Sym(_) | Factor::Entry(..) => None,
        };
        let exprs = |ps: &[Poly; 3]| -> Result<[Expr; 3], DeriveError> {
            Ok([
                Expr::from_poly(&ps[0], &atom)?,
                Expr::from_poly(&ps[1], &atom)?,
                Expr::from_poly(&ps[2], &atom)?,
            ])
        };
        let lock = atom(&r.lock_factor).ok_or_else(|| {
            DeriveError(format!("no code for the lock factor {:?}", r.lock_factor))
        })?;
        let text = text::rates(d, &Names::standard());
        // The text rendering: 6 angular-velocity lines, 3 angle-rate lines,
        // 3 acceleration lines, the singular line.
        let lines: Vec<&str> = text.lines().collect();
        if lines.len() != 13 {
            return Err(DeriveError(format!(
                "{}: the rate text has {} lines, not 13",
                d.sequence,
                lines.len()
            )));
        }
        let formulas = lines[..9]
            .iter()
            .chain(&lines[12..])
            .map(|l| l.to_string())
            .collect();
        Ok(RatePlan {
            omega_moving: exprs(&r.omega_moving)?,
            omega_fixed: exprs(&r.omega_fixed)?,
            whole: exprs(&r.from_moving.whole)?,
            over: exprs(&r.from_moving.over)?,
            lock,
            formulas,
        })
    }

    /// The comment lines above the angular-velocity function.
    pub fn velocity_doc(&self, p: &Plan) -> Vec<String> {
        let mut v = vec![
            format!(
                "{}, {}: the angular velocity from the angle rates.",
                p.sequence.name(),
                p.form.label()
            ),
            "w = E (dphi, dtheta, dpsi) in moving (body) and fixed (space) coordinates, (phi, theta, psi) = (a1, a2, a3):".into(),
        ];
        v.extend(self.formulas[..6].iter().map(|l| format!("  {l}")));
        v
    }

    /// The comment lines above the angle-rate function; `singular` says
    /// what the function does at the singularity in its language.
    pub fn rates_doc(&self, p: &Plan, singular: &str) -> Vec<String> {
        let mut v = vec![
            format!(
                "{}, {}: the angle rates from the angular velocity in moving coordinates.",
                p.sequence.name(),
                p.form.label()
            ),
            "(dphi, dtheta, dpsi) from omega_moving (w1, w2, w3 in the code), the singular factor the one divisor:".into(),
        ];
        v.extend(self.formulas[6..].iter().map(|l| format!("  {l}")));
        v.push(
            "Singular (as rotseq's angle_rates_from_moving): when the factor is exactly 0, or when"
                .into(),
        );
        v.push(
            "dividing by it overflows (a rate not finite); computed otherwise, however close (the error grows like eps / factor)."
                .into(),
        );
        v.push(singular.into());
        v
    }
}

impl Plan {
    /// Reads the plan from a derivation. Fails (an engine invariant) when
    /// the residual is not linear in sin a3, cos a3, which the unscaled
    /// pair relies on, as the Rust generator checks too.
    pub fn new(d: &Derivation) -> Result<Plan, DeriveError> {
        d.check_residual_linear()?;
        let residual_atom = |f: &Factor| match f {
            Factor::Entry(r, c) => Some(Atom::Entry(usize::from(*r), usize::from(*c))),
            Factor::Sin(a) if a.single() == Some(Angle::A3) => Some(Atom::Sn3),
            Factor::Cos(a) if a.single() == Some(Angle::A3) => Some(Atom::Cn3),
            _ => None,
        };
        let compose_atom = |f: &Factor| match f {
            Factor::Sin(a) => Some(Atom::Sin(a.single()?.index())),
            Factor::Cos(a) => Some(Atom::Cos(a.single()?.index())),
            Factor::Entry(..) | Factor::Sym(_) => None,
        };
        let [s3, c3] = d.a3_pair;
        let steps = vec![
            Step::Load {
                name: "mid",
                entry: d.middle.into(),
            },
            Step::Load {
                name: "es",
                entry: s3.into(),
            },
            Step::Load {
                name: "ec",
                entry: c3.into(),
            },
            Step::Hypot,
            Step::Middle {
                sine_like: d.middle_trig == MiddleTrig::SineLike,
            },
            Step::Lock,
            Step::Scale,
            Step::Outer,
            Step::Residual {
                y: Expr::from_poly(&d.a1_sin, &residual_atom)?,
                x: Expr::from_poly(&d.a1_cos, &residual_atom)?,
            },
            Step::First,
            Step::AnyNan,
        ];
        let mut compose: [[Expr; 3]; 3] = Default::default();
        for (i, row) in d.matrix.rows.iter().enumerate() {
            for (j, p) in row.iter().enumerate() {
                compose[i][j] = Expr::from_poly(p, &compose_atom)?;
            }
        }
        let locks = d.locks.clone().map(|l| LockNote {
            at: l.at,
            sum: l.combination_sign() > 0,
        });
        let formulas = text::derivation(d, &Names::standard())
            .lines()
            .map(String::from)
            .collect();
        Ok(Plan {
            sequence: d.sequence,
            form: d.form,
            stem: format!("{}_{}", d.sequence.name().to_lowercase(), d.form.snake()),
            steps,
            compose,
            locks,
            formulas,
            rates: RatePlan::new(d)?,
            latex: Latex::new(d)?,
        })
    }

    /// The plans for `sequences` x `forms`, sequence-major.
    pub fn select(sequences: &[Sequence], forms: &[Form]) -> Result<Vec<Plan>, DeriveError> {
        let mut out = Vec::new();
        for &s in sequences {
            for &f in forms {
                out.push(Plan::new(&Derivation::new(s, f)?)?);
            }
        }
        Ok(out)
    }

    /// The comment lines every language puts above the decompose function;
    /// `indexing` says how the language indexes the entry tIJ.
    pub fn decompose_doc(&self, indexing: &str) -> Vec<String> {
        let name = self.sequence.name();
        let mut v = vec![
            format!(
                "{name}, {}: decomposes a matrix ({indexing}) into (a1, a2, a3) = (phi, theta, psi).",
                self.form.label()
            ),
            "Formulas (hypot(p, q) evaluated as sqrt(p*p + q*q); psi's pair scaled by 1/h when h > 1):".into(),
        ];
        v.extend(self.formulas[9..].iter().map(|l| format!("  {l}")));
        v.push(
            "Locked when h = hypot(psi's pair) is not above 2 eps (NaN too): then psi = 0 and phi holds the combination."
                .into(),
        );
        v.push(
            "A NaN in any of the nine entries gives NaN angles and the lock flag. m is not checked to be a rotation."
                .into(),
        );
        v.extend(self.equivalents());
        v
    }

    /// What other libraries' functions give these angles, from the
    /// convention map of docs/CONVENTIONS.md: SciPy's and MATLAB's Euler
    /// angles are those of the vector forms (upper case intrinsic, lower
    /// case extrinsic; `rotm2eul` intrinsic, its extrinsic the reversed
    /// sequence with the angles reversed), and a frame form's matrix is the
    /// transpose of the vector form's for the same angles.
    pub fn equivalents(&self) -> Vec<String> {
        let seq = self.sequence.name();
        let rev: String = seq.chars().rev().collect();
        let (m, mt) = match self.form {
            Form::FrameIntrinsic | Form::FrameExtrinsic => ("m.T", "m.'"),
            Form::VectorIntrinsic | Form::VectorExtrinsic => ("m", "m"),
        };
        let (scipy, matlab) = match self.form {
            Form::FrameIntrinsic | Form::VectorIntrinsic => (
                format!("Rotation.from_matrix({m}).as_euler('{seq}')"),
                format!("rotm2eul({mt}, '{seq}')"),
            ),
            Form::FrameExtrinsic | Form::VectorExtrinsic => (
                format!(
                    "Rotation.from_matrix({m}).as_euler('{}')",
                    seq.to_lowercase()
                ),
                format!("fliplr(rotm2eul({mt}, '{rev}'))"),
            ),
        };
        let frame = matches!(self.form, Form::FrameIntrinsic | Form::FrameExtrinsic);
        let mut v = vec![format!(
            "Equivalent, away from gimbal lock: SciPy {scipy}{}",
            if frame { " (of m transposed)" } else { "" }
        )];
        let mut ml = format!("and MATLAB {matlab} (Robotics System Toolbox");
        if self.sequence.family() == crate::sequence::Family::Euler {
            ml.push_str("; it may return the other solution");
        }
        ml.push(')');
        if self.form == Form::FrameIntrinsic {
            ml.push_str(&format!(
                ", [a1, a2, a3] = dcm2angle(m, '{seq}') (Aerospace Toolbox)"
            ));
        }
        ml.push('.');
        v.push(ml);
        v
    }

    /// The comment lines above the compose function.
    pub fn compose_doc(&self) -> Vec<String> {
        let mut v = vec![format!(
            "{}, {}: composes the matrix (entries tIJ) from (a1, a2, a3) = (phi, theta, psi), radians:",
            self.sequence.name(),
            self.form.label()
        )];
        v.extend(self.formulas[..9].iter().map(|l| format!("  {l}")));
        v.extend(self.compose_equivalents());
        v
    }

    /// What other libraries' functions give this matrix, read off the same
    /// convention map as [`Plan::equivalents`].
    pub fn compose_equivalents(&self) -> Vec<String> {
        let seq = self.sequence.name();
        let rev: String = seq.chars().rev().collect();
        let frame = matches!(self.form, Form::FrameIntrinsic | Form::FrameExtrinsic);
        let (t, tm) = if frame { (".T", ".'") } else { ("", "") };
        let (scipy, matlab) = match self.form {
            Form::FrameIntrinsic | Form::VectorIntrinsic => (
                format!("Rotation.from_euler('{seq}', angles).as_matrix(){t}"),
                format!("eul2rotm(angles, '{seq}'){tm}"),
            ),
            Form::FrameExtrinsic | Form::VectorExtrinsic => (
                format!(
                    "Rotation.from_euler('{}', angles).as_matrix(){t}",
                    seq.to_lowercase()
                ),
                format!("eul2rotm(fliplr(angles), '{rev}'){tm}"),
            ),
        };
        let mut ml = format!("and MATLAB {matlab} (Robotics System Toolbox)");
        if self.form == Form::FrameIntrinsic {
            ml.push_str(&format!(
                ", angle2dcm(a1, a2, a3, '{seq}') (Aerospace Toolbox)"
            ));
        }
        ml.push('.');
        vec![
            format!(
                "Equivalent: SciPy {scipy}{}",
                if frame { " (transposed)" } else { "" }
            ),
            ml,
        ]
    }
}

/// The file header every language opens with: the version, the
/// conventions of docs/CONVENTIONS.md that the emitted code follows and
/// the project's address (each language puts the SPDX licence line first
/// itself); `indexing` says how the language indexes the entry tIJ.
pub fn header_lines(version: &str, language: &str, indexing: &str) -> Vec<String> {
    vec![
        format!("Generated by rotseq {version} (`rotseq emit {language}`) from its symbolic derivation; do not edit."),
        "Conventions (docs/CONVENTIONS.md of rotseq):".into(),
        format!("- matrices: {indexing}, tIJ the entry in row I, column J (rotseq's row-major t11 t12 ... t33);"),
        "- angles a1, a2, a3 in radians, in order of application (a1 about the first axis);".into(),
        "- forms: frame (passive) intrinsic T = R3(a3) R2(a2) R1(a1), frame extrinsic T = R1 R2 R3,".into(),
        "  vector (active) rotations V = R^T: vector intrinsic A = V1 V2 V3, vector extrinsic A = V3 V2 V1;".into(),
        "- ranges: a1, a3 in (-pi, pi] (-pi maps to pi); a2 in [-pi/2, pi/2] (Cardan) or [0, pi] (Euler);".into(),
        "- gimbal lock: when h, the hypot of a3's pair of entries, is at most 2 machine epsilons".into(),
        "  (2 DBL_EPSILON in double, 2 FLT_EPSILON in float) or NaN, a3 = 0 and a1 takes the combination".into(),
        "  a1 + a3 or a1 - a3 the matrix determines; the decomposition reports it (locked = 1 / true).".into(),
        "- accuracy: the angles rebuild the input to within 4 eps plus its own deviation from orthonormality.".into(),
        "- NaN: a NaN in any entry gives NaN angles and the lock flag (locked = 1 / true).".into(),
        "- decompose does not check that m is a rotation: a matrix that is not gives angles without error".into(),
        "  (`--checked` adds decompose_checked: flag 3 and NaN angles when m is not a rotation within".into(),
        "  rotseq's tolerance, 1e-6 in double and 1e-4 in float on every entry of M M^T - I, det >= 0).".into(),
        format!("rotseq: {PROJECT_URL}"),
    ]
}

/// The licence of the emitted code: rotseq's own, as its generator.
pub const LICENSE: &str = "MIT OR Apache-2.0";

/// The address named in every emitted file: rotseq's documentation (the
/// workspace declares no repository URL).
pub const PROJECT_URL: &str = "https://docs.rs/rotseq";

/// The functions an emitter can write for each form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Function {
    /// `decompose`: the angles and the lock flag of a matrix.
    Decompose,
    /// `compose`: the matrix of the angles.
    Compose,
    /// `angular_velocity`: w_m and w_f from the angles and their rates.
    AngularVelocity,
    /// `angle_rates`: the angle rates from w_m.
    AngleRates,
}

impl Function {
    /// All four, in the order every emitter writes them.
    pub const ALL: [Function; 4] = [
        Function::Decompose,
        Function::Compose,
        Function::AngularVelocity,
        Function::AngleRates,
    ];
}

/// What an emitter writes besides the plans: which functions, which
/// precisions (the C header; the other languages follow their input's
/// type), and whether the checked decompose is added.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// The functions written per form.
    pub functions: Vec<Function>,
    /// The precisions written (C only): double, float or both.
    pub precisions: Vec<Precision>,
    /// Adds `decompose_checked` (needs [`Function::Decompose`]).
    pub checked: bool,
}

impl Default for Options {
    /// Every function, both precisions, no checked variant.
    fn default() -> Options {
        Options {
            functions: Function::ALL.to_vec(),
            precisions: vec![Precision::F64, Precision::F32],
            checked: false,
        }
    }
}

impl Options {
    /// Whether `f` is written.
    pub fn has(&self, f: Function) -> bool {
        self.functions.contains(&f)
    }
}

/// How one language spells the code every language shares: the atoms of
/// an [`Expr`] and the statements of the decompose [`Step`]s. The walk over
/// the steps ([`Syntax::steps`]) is written once here, so the languages
/// differ only in spelling, not in what they compute or in what order.
pub(crate) trait Syntax {
    /// The input entry `m[row][col]` (zero-based) as the language indexes it.
    fn entry(&self, row: usize, col: usize) -> String;
    /// The elementwise product operator.
    fn times(&self) -> &'static str;
    /// An integer constant of the computation's floating-point type.
    fn number(&self, n: u64) -> String;
    /// The statement `name = value` (declaring `name` where the language
    /// declares), indented, ended and with its newline.
    fn assign(&self, name: &str, value: &str) -> String;
    /// The square root function.
    fn sqrt(&self) -> String;
    /// The plain atan2 function (range [-pi, pi]: -pi for y = -0, x < 0).
    fn atan2(&self) -> String;
    /// The [`Step::Lock`] statement: `locked = !(h > threshold)`.
    fn lock(&self) -> String;
    /// The value of `r` in [`Step::Scale`].
    fn scale(&self) -> String;
    /// `name = value`, but `fallback` where `locked`.
    fn unless_locked(&self, name: &str, value: &str, fallback: u64) -> String;
    /// `name = atan2(y, x)` mapped into (-pi, pi]; 0 where `locked` when
    /// `guarded`.
    fn angle(&self, name: &str, y: &str, x: &str, guarded: bool) -> String;
    /// The [`Step::AnyNan`] statement: `bad` true where any of the nine
    /// entries is NaN.
    fn any_nan(&self) -> String;

    /// One factor: the entries as the language indexes them, the rest by
    /// the names every language shares.
    fn atom(&self, a: Atom) -> String {
        match a {
            Atom::Entry(r, c) => self.entry(r, c),
            Atom::Sn3 => "sn3".into(),
            Atom::Cn3 => "cn3".into(),
            Atom::Sin(i) => format!("s{}", i + 1),
            Atom::Cos(i) => format!("c{}", i + 1),
            Atom::Rate(i) => format!("d{}", i + 1),
            Atom::Omega(i) => format!("w{}", i + 1),
        }
    }

    /// A signed input entry.
    fn signed(&self, e: Signed) -> String {
        format!(
            "{}{}",
            if e.negative { "-" } else { "" },
            self.entry(e.row, e.col)
        )
    }

    /// An expression in the language.
    fn expr(&self, e: &Expr) -> String {
        e.render(&|a| self.atom(a), self.times(), &|n| self.number(n))
    }

    /// The statements of `steps`, in order.
    fn steps(&self, out: &mut String, steps: &[Step]) {
        let t = self.times();
        for s in steps {
            out.push_str(&match s {
                Step::Load { name, entry } => self.assign(name, &self.signed(*entry)),
                Step::Hypot => self.assign("h", &format!("{}(es {t} es + ec {t} ec)", self.sqrt())),
                Step::Middle { sine_like } => {
                    let (y, x) = if *sine_like {
                        ("mid", "h")
                    } else {
                        ("h", "mid")
                    };
                    self.assign("a2", &format!("{}({y}, {x})", self.atan2()))
                }
                Step::Lock => self.lock(),
                Step::Scale => self.assign("r", &self.scale()),
                Step::Outer => [
                    self.angle("a3", "es", "ec", true),
                    self.unless_locked("sn3", &format!("es {t} r"), 0),
                    self.unless_locked("cn3", &format!("ec {t} r"), 1),
                ]
                .concat(),
                Step::Residual { y, x } => {
                    self.assign("y", &self.expr(y)) + &self.assign("x", &self.expr(x))
                }
                Step::First => self.angle("a1", "y", "x", false),
                Step::AnyNan => self.any_nan(),
            });
        }
    }
}

/// `name = value`, guarded by [`Syntax::unless_locked`] (fallback 0) when
/// `guarded`: [`Syntax::angle`] for a language with an in-range atan2
/// function to call.
pub(crate) fn angle_call<S: Syntax + ?Sized>(
    s: &S,
    name: &str,
    value: &str,
    guarded: bool,
) -> String {
    if guarded {
        s.unless_locked(name, value, 0)
    } else {
        s.assign(name, value)
    }
}

/// The three expressions of each group, named `{group}0` to `{group}2`
/// (`wm0`, `whole1`, ...), as the rate functions of every language hold
/// them.
pub(crate) fn numbered<'a>(
    groups: [(&'a str, &'a [Expr; 3]); 2],
) -> impl Iterator<Item = (String, &'a Expr)> {
    groups.into_iter().flat_map(|(name, es)| {
        es.iter()
            .enumerate()
            .map(move |(i, e)| (format!("{name}{i}"), e))
    })
}

/// Which floating-point type a scalar rendering is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// IEEE double.
    F64,
    /// IEEE single.
    F32,
}

impl Precision {
    /// The lock threshold: `Real::LOCK_THRESHOLD` of rotseq, 2 eps.
    pub fn threshold(self) -> String {
        match self {
            Precision::F64 => format!("{:e}", 2.0 * f64::EPSILON),
            Precision::F32 => format!("{:e}", 2.0 * f32::EPSILON),
        }
    }

    /// The checked decomposition's tolerance: `Real::DEFAULT_TOLERANCE` of
    /// rotseq, the largest entry of |M M^T - I| accepted.
    pub fn tolerance(self) -> &'static str {
        match self {
            Precision::F64 => "1e-6",
            Precision::F32 => "1e-4",
        }
    }

    /// pi rounded to the type, spelled so that it parses back exactly.
    pub fn pi(self) -> String {
        match self {
            Precision::F64 => format!("{:?}", std::f64::consts::PI),
            Precision::F32 => format!("{:?}", std::f32::consts::PI),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xyz_plan_reads_the_derivation() {
        let d = Derivation::new(Sequence::parse("XYZ").unwrap(), Form::FrameIntrinsic).unwrap();
        let p = Plan::new(&d).unwrap();
        assert_eq!(p.stem, "xyz_frame_intrinsic");
        // t31 = sin(theta): the middle entry, as the text format says.
        assert_eq!(
            p.steps[0],
            Step::Load {
                name: "mid",
                entry: Signed {
                    row: 2,
                    col: 0,
                    negative: false
                }
            }
        );
        let Step::Residual { y, .. } = &p.steps[8] else {
            panic!("step 8 is the residual")
        };
        let spelled = y.render(&|a| format!("{a:?}"), "*", &|n| n.to_string());
        assert!(
            spelled.contains("Sn3") || spelled.contains("Cn3"),
            "{spelled}"
        );
        assert_eq!(p.formulas.len(), 14);
    }

    #[test]
    fn rate_plan_reads_the_rate_derivation() {
        let d = Derivation::new(Sequence::parse("XYZ").unwrap(), Form::FrameIntrinsic).unwrap();
        let r = Plan::new(&d).unwrap().rates;
        assert_eq!(r.lock, Atom::Cos(1));
        // dtheta has no divisor: nothing of it is over cos(theta).
        assert!(r.over[1].0.is_empty() && !r.whole[1].0.is_empty());
        assert_eq!(r.formulas.len(), 10);
        assert!(r.formulas[6].starts_with("dphi = "), "{:?}", r.formulas);
        assert_eq!(r.formulas[9], "singular when cos(theta) = 0");
        let d = Derivation::new(Sequence::parse("ZXZ").unwrap(), Form::VectorExtrinsic).unwrap();
        assert_eq!(Plan::new(&d).unwrap().rates.lock, Atom::Sin(1));
    }

    #[test]
    fn render_orders_signs_like_the_rust_generator() {
        let e = Expr(vec![
            Product {
                negative: true,
                coef: 1,
                atoms: vec![Atom::Entry(0, 1), Atom::Sn3],
            },
            Product {
                negative: false,
                coef: 2,
                atoms: vec![Atom::Cn3],
            },
            Product {
                negative: true,
                coef: 1,
                atoms: vec![],
            },
        ]);
        let s = e.render(&|a| format!("{a:?}"), "*", &|n| format!("{n}.0"));
        assert_eq!(s, "-(Entry(0, 1) * Sn3) + 2.0 * Cn3 - 1.0");
        assert_eq!(
            Expr(vec![]).render(&|_| String::new(), "*", &|n| n.to_string()),
            "0"
        );
    }

    #[test]
    fn thresholds_are_two_eps() {
        assert_eq!(
            Precision::F64.threshold().parse::<f64>().unwrap(),
            2.0 * f64::EPSILON
        );
        assert_eq!(
            Precision::F32.threshold().parse::<f32>().unwrap(),
            2.0 * f32::EPSILON
        );
        assert_eq!(
            Precision::F32.pi().parse::<f32>().unwrap(),
            std::f32::consts::PI
        );
    }
}
