//! Rendering of a derivation: the plain-text contract ([`text`]), an aligned
//! readable layout ([`pretty`]), LaTeX ([`latex`]) and Markdown
//! ([`markdown`]), all with the angle names of the caller.

pub mod latex;
pub mod markdown;
pub mod pretty;
pub mod text;

use crate::symbolic::Arg;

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

/// `phi + psi` with the given names.
pub fn arg_text(arg: &Arg, names: &[&str; 3]) -> String {
    let mut s = String::new();
    arg.write_with(&mut s, names, " + ", " - ")
        .expect("writing to a String cannot fail");
    s
}
