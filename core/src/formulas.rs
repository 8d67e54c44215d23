//! The derived formulas of a sequence as strings, produced by the symbolic
//! engine at compile time.

use crate::Form;

/// Text, LaTeX and Markdown renderings of one sequence's derivation, one
/// per form (indexed by [`Form::index`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Formulas {
    /// The text contract, the machine format: nine lines `tIJ = EXPR`
    /// (row-major), three angle lines in evaluation order, two `lock` lines;
    /// SymPy syntax with ASCII names (`phi`), where every rendering for a
    /// reader writes φ (docs/CONVENTIONS.md, "Sequences and angles").
    pub text: [&'static str; 4],
    /// LaTeX with the notes' `c(\theta)` shorthand.
    pub latex_shorthand: [&'static str; 4],
    /// LaTeX with `\cos\theta`.
    pub latex_trig: [&'static str; 4],
    /// Markdown that reads without any script, in the display notation
    /// (φ, sφ, at most 80 columns where it can be helped).
    pub markdown: [&'static str; 4],
    /// The rates text contract (`rotseq formula SEQ --rates`): `omega_moving_*`,
    /// `omega_fixed_*`, `dphi`, `dtheta`, `dpsi` from `omega_moving_*`,
    /// `alpha_moving_*`, `singular when EXPR = 0`; SymPy syntax.
    pub rates_text: [&'static str; 4],
    /// The rates in LaTeX, `c(\theta)` shorthand.
    pub rates_latex_shorthand: [&'static str; 4],
    /// The rates in LaTeX, `\cos\theta`.
    pub rates_latex_trig: [&'static str; 4],
    /// The rates in Markdown.
    pub rates_markdown: [&'static str; 4],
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

    /// The rate formulas of one form in one format.
    pub fn get_rates(&self, form: Form, format: FormulaFormat) -> &'static str {
        let i = form.index();
        match format {
            FormulaFormat::Text => self.rates_text[i],
            FormulaFormat::LatexShorthand => self.rates_latex_shorthand[i],
            FormulaFormat::LatexTrig => self.rates_latex_trig[i],
            FormulaFormat::Markdown => self.rates_markdown[i],
        }
    }
}
