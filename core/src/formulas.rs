//! The derived formulas of a sequence as strings, produced by the symbolic
//! engine at compile time.

use crate::Form;

/// Text, LaTeX and Markdown renderings of one sequence's derivation, one
/// per form (indexed by [`Form::index`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Formulas {
    /// The text contract: nine lines `tIJ = EXPR` (row-major), three angle
    /// lines in evaluation order, two `lock` lines; SymPy syntax.
    pub text: [&'static str; 4],
    /// LaTeX with the notes' `c(\theta)` shorthand.
    pub latex_shorthand: [&'static str; 4],
    /// LaTeX with `\cos\theta`.
    pub latex_trig: [&'static str; 4],
    /// Markdown that reads without any script.
    pub markdown: [&'static str; 4],
}

/// An output format of the formulas.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FormulaFormat {
    /// The 14-line text contract.
    Text,
    /// LaTeX, `c(\theta)` shorthand.
    LatexShorthand,
    /// LaTeX, `\cos\theta`.
    LatexTrig,
    /// Markdown.
    Markdown,
}

impl Formulas {
    /// One form in one format.
    pub fn get(&self, form: Form, format: FormulaFormat) -> &'static str {
        let i = form.index();
        match format {
            FormulaFormat::Text => self.text[i],
            FormulaFormat::LatexShorthand => self.latex_shorthand[i],
            FormulaFormat::LatexTrig => self.latex_trig[i],
            FormulaFormat::Markdown => self.markdown[i],
        }
    }
}
