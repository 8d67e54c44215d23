//! Rendering of a derivation as text, an aligned layout, LaTeX and Markdown.
//!
//! The plain-text contract ([`text`]), an aligned readable layout
//! ([`pretty`]), LaTeX ([`latex`]) and Markdown ([`markdown`]), all with the
//! angle names of the caller ([`Names`]).

pub mod latex;
pub mod markdown;
pub mod pretty;
pub mod text;

use crate::derive::Derivation;
use crate::sequence::Rotating;
use crate::symbolic::{Angle, Arg, Factor, Poly, Symbol, VelocityFrame};

/// How the three angles are called in output.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Names {
    /// In expressions (`phi`); also the Python names of the text format.
    pub text: [String; 3],
    /// In the aligned layout (`φ`).
    pub short: [String; 3],
    /// In LaTeX (`\phi`).
    pub latex: [String; 3],
}

impl Names {
    /// phi, theta, psi: the names of the notes and of the text format.
    pub fn standard() -> Names {
        Names {
            text: ["phi", "theta", "psi"].map(String::from),
            short: ["φ", "θ", "ψ"].map(String::from),
            latex: [r"\phi", r"\theta", r"\psi"].map(String::from),
        }
    }

    /// User-chosen names (identifiers), used as they are everywhere.
    pub fn custom(names: [String; 3]) -> Names {
        let latex = names
            .clone()
            .map(|n| format!(r"\mathrm{{{}}}", n.replace('_', r"\_")));
        Names {
            short: names.clone(),
            text: names,
            latex,
        }
    }

    fn text_refs(&self) -> [&str; 3] {
        [&self.text[0], &self.text[1], &self.text[2]]
    }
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
