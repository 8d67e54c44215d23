//! Rendering of a derivation as text, an aligned layout, LaTeX and Markdown.
//!
//! The plain-text contract ([`text`]), an aligned readable layout
//! ([`pretty`]), LaTeX ([`latex`]) and Markdown ([`markdown`]), all with the
//! angle names of the caller ([`Names`]).

pub mod latex;
pub mod markdown;
pub mod pretty;
pub mod text;

use crate::derive::{Derivation, EntryRef, LockAt, MiddleTrig};
use crate::rates::{Inverse, RATES};
use crate::sequence::Rotating;
use crate::symbolic::{Angle, Arg, Factor, Poly, Symbol, VelocityFrame};

/// How the three angles are called in output.
///
/// Two spellings, never mixed in one rendering: the machine text format
/// ([`text`], SymPy syntax, parsed by other tools) is ASCII (`phi`), every
/// rendering meant for a reader ([`pretty`], [`markdown`], the rustdoc) uses
/// the display spelling (`φ`, with `sφ` for sin φ). A `sequence!` with its
/// own names uses them as they are in both.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Names {
    /// In the machine text format (`phi`): the Python names of the SymPy
    /// syntax, and `Sequence::ANGLE_NAMES`.
    pub text: [String; 3],
    /// In every rendering for a reader (`φ`).
    pub display: [String; 3],
    /// In LaTeX (`\phi`).
    pub latex: [String; 3],
}

impl Names {
    /// φ, θ, ψ (the notes' names), spelled phi, theta, psi in the text format.
    pub fn standard() -> Names {
        Names {
            text: ["phi", "theta", "psi"].map(String::from),
            display: ["φ", "θ", "ψ"].map(String::from),
            latex: [r"\phi", r"\theta", r"\psi"].map(String::from),
        }
    }

    /// User-chosen names (identifiers), used as they are everywhere.
    pub fn custom(names: [String; 3]) -> Names {
        let latex = names
            .clone()
            .map(|n| format!(r"\mathrm{{{}}}", n.replace('_', r"\_")));
        Names {
            display: names.clone(),
            text: names,
            latex,
        }
    }

    fn text_refs(&self) -> [&str; 3] {
        [&self.text[0], &self.text[1], &self.text[2]]
    }

    fn display_refs(&self) -> [&str; 3] {
        [&self.display[0], &self.display[1], &self.display[2]]
    }

    /// Whether these are user names (`\mathrm{...}` words) rather than
    /// single Greek letters.
    fn are_words(&self) -> bool {
        self.display.iter().any(|n| n.chars().count() > 1)
    }
}

/// The lines both spellings share (the inverse, the lock cases, the rates),
/// written once over the notation: [`text`] for the machine format,
/// [`pretty`] for readers.
pub(crate) trait Notation {
    /// The angles' names.
    fn names(&self) -> [&str; 3];
    /// A polynomial.
    fn poly(&self, p: &Poly) -> String;
    /// A rate, acceleration or angular-velocity symbol.
    fn symbol(&self, s: Symbol) -> String;
    /// Component `i` of the angular acceleration in moving coordinates.
    fn alpha(&self, i: u8) -> String;
    /// A lock value (`pi/2` in the machine format).
    fn value(&self, v: LockAt) -> String;
}

/// The three angle lines, in evaluation order (a2, a3, a1).
pub(crate) fn inverse_lines(d: &Derivation, n: &impl Notation) -> [String; 3] {
    let [n1, n2, n3] = n.names();
    let bare = |e: EntryRef| format!("t{}{}", e.row + 1, e.col + 1);
    let entry = |e: EntryRef| format!("{}{}", if e.sign < 0 { "-" } else { "" }, bare(e));
    let hyp = format!("hypot({}, {})", bare(d.a3_pair[0]), bare(d.a3_pair[1]));
    let mid = entry(d.middle);
    let a2 = match d.middle_trig {
        MiddleTrig::SineLike => format!("{n2} = atan2({mid}, {hyp})"),
        MiddleTrig::CosineLike => format!("{n2} = atan2({hyp}, {mid})"),
    };
    let a3 = format!(
        "{n3} = atan2({}, {})",
        entry(d.a3_pair[0]),
        entry(d.a3_pair[1])
    );
    let a1 = format!("{n1} = atan2({}, {})", n.poly(&d.a1_sin), n.poly(&d.a1_cos));
    [a2, a3, a1]
}

/// The two lock lines: `lock theta = pi/2: phi + psi = atan2(t12, t22)`.
pub(crate) fn lock_lines(d: &Derivation, n: &impl Notation) -> [String; 2] {
    let refs = n.names();
    let entry = |e: EntryRef| {
        format!(
            "{}t{}{}",
            if e.sign < 0 { "-" } else { "" },
            e.row + 1,
            e.col + 1
        )
    };
    d.locks.clone().map(|l| {
        format!(
            "lock {} = {}: {} = atan2({}, {})",
            refs[1],
            n.value(l.at),
            arg_text(&l.combination, &refs),
            entry(l.sin),
            entry(l.cos)
        )
    })
}

/// One angle rate from an inverse: `WHOLE + (OVER)/cos(theta)`, the
/// singular factor written once as the divisor.
pub(crate) fn inverse_rate(inv: &Inverse, i: usize, lock: &Factor, n: &impl Notation) -> String {
    let whole = &inv.whole[i];
    let over = &inv.over[i];
    let divisor = n.poly(&Poly::factor(lock.clone()));
    match (whole.is_zero(), over.is_zero()) {
        (_, true) => n.poly(whole),
        (true, false) => format!("({})/{divisor}", n.poly(over)),
        (false, false) => format!("{} + ({})/{divisor}", n.poly(whole), n.poly(over)),
    }
}

/// The rate lines, each ending in a newline: the angular velocity in
/// moving then fixed coordinates, the angle rates from the moving one, the
/// angular acceleration in moving coordinates, and where it is singular.
pub(crate) fn rate_lines(d: &Derivation, n: &impl Notation) -> String {
    let r = &d.rates;
    let mut out = String::new();
    for (frame, w) in [
        (VelocityFrame::Moving, &r.omega_moving),
        (VelocityFrame::Fixed, &r.omega_fixed),
    ] {
        for (i, p) in w.iter().enumerate() {
            let lhs = n.symbol(Symbol::Omega(frame, i as u8));
            out.push_str(&format!("{lhs} = {}\n", n.poly(p)));
        }
    }
    for (i, s) in RATES.iter().enumerate() {
        out.push_str(&format!(
            "{} = {}\n",
            n.symbol(*s),
            inverse_rate(&r.from_moving, i, &r.lock_factor, n)
        ));
    }
    for (i, p) in r.alpha_moving.iter().enumerate() {
        out.push_str(&format!("{} = {}\n", n.alpha(i as u8), n.poly(p)));
    }
    out.push_str(&format!(
        "singular when {} = 0\n",
        n.poly(&Poly::factor(r.lock_factor.clone()))
    ));
    out
}

/// The name of a rate symbol in the text format: `dphi`, `ddphi`,
/// `omega_moving_x`, `omega_fixed_z`.
pub fn symbol_text(s: Symbol, names: &Names) -> String {
    match s {
        Symbol::Rate(a) => format!("d{}", names.text[a.index()]),
        Symbol::Accel(a) => format!("dd{}", names.text[a.index()]),
        Symbol::Omega(frame, i) => format!("omega_{}_{}", frame_word(frame), axis_letter(i)),
    }
}

/// `moving` or `fixed`.
pub fn frame_word(frame: VelocityFrame) -> &'static str {
    match frame {
        VelocityFrame::Moving => "moving",
        VelocityFrame::Fixed => "fixed",
    }
}

/// `x`, `y` or `z` for a component index.
pub fn axis_letter(i: u8) -> char {
    ['x', 'y', 'z'][usize::from(i)]
}

/// `phi + psi` with the given names.
pub fn arg_text(arg: &Arg, names: &[&str; 3]) -> String {
    let mut s = String::new();
    arg.write_with(&mut s, names, " + ", " - ")
        .expect("writing to a String cannot fail");
    s
}

/// Writes a polynomial term by term, the part every notation shares: signs
/// between terms (` + `, ` - `, a leading `-`), the coefficient when it is
/// not 1, and the factors joined by `times`. `factor` writes one factor to
/// a power.
pub fn poly_with(p: &Poly, times: &str, factor: impl Fn(&Factor, u32) -> String) -> String {
    if p.terms.is_empty() {
        return "0".into();
    }
    let mut out = String::new();
    for (i, t) in p.terms.iter().enumerate() {
        let factors: Vec<String> = t.mono.powers().map(|(f, k)| factor(f, k)).collect();
        let mag = t.coef.unsigned_abs();
        let body = match (mag, factors.is_empty()) {
            (_, true) => mag.to_string(),
            (1, false) => factors.join(times),
            (_, false) => format!("{mag}{times}{}", factors.join(times)),
        };
        match (i, t.coef < 0) {
            (0, true) => out.push('-'),
            (0, false) => {}
            (_, true) => out.push_str(" - "),
            (_, false) => out.push_str(" + "),
        }
        out.push_str(&body);
    }
    out
}

/// The product a form's matrix is, as its parts: the matrix's letter (`T`
/// for frame forms, `A` for vector forms), the rotations' letter (`R` or
/// `V`), and each factor's axis (lower case) and angle, left to right.
pub fn product_parts(d: &Derivation) -> (&'static str, &'static str, Vec<(char, Angle)>) {
    let (lhs, r) = match d.form.rotating() {
        Rotating::Frame => ("T", "R"),
        Rotating::Vector => ("A", "V"),
    };
    let factors = d
        .form
        .factors(d.sequence)
        .iter()
        .map(|e| (e.axis.letter().to_ascii_lowercase(), e.angle))
        .collect();
    (lhs, r, factors)
}
