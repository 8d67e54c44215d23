//! `rotseq formula`: the formulas of one sequence in one form, or of all twelve in all four, derived at run time.
//!
//! The derivation and its renderings come straight from `rotseq-engine`,
//! the library the proc macros call at compile time; the strings the macros
//! bake into `rotseq` (`Formulas`, `FORMULA_PAGE`, for the library's own
//! rustdoc) are the same bytes, which the tests below check for every
//! sequence, form and format.

use rotseq::{Form, FormulaFormat, SequenceKind};
use rotseq_engine::render::latex::{self, Style};
use rotseq_engine::render::{Names, markdown, text};
use rotseq_engine::{Derivation, DeriveError};

/// The engine's name for one of the four forms.
fn engine_form(form: Form) -> rotseq_engine::Form {
    match form {
        Form::FrameIntrinsic => rotseq_engine::Form::FrameIntrinsic,
        Form::FrameExtrinsic => rotseq_engine::Form::FrameExtrinsic,
        Form::VectorIntrinsic => rotseq_engine::Form::VectorIntrinsic,
        Form::VectorExtrinsic => rotseq_engine::Form::VectorExtrinsic,
    }
}

/// The derivation of `kind` in `form`.
fn derive(kind: SequenceKind, form: Form) -> Result<Derivation, DeriveError> {
    let sequence = rotseq_engine::Sequence::parse(kind.name())
        .map_err(|e| DeriveError(format!("`{kind}` is not an engine sequence: {e}")))?;
    Derivation::new(sequence, engine_form(form))
}

/// One derivation in one format, with the standard angle names (phi,
/// theta, psi), ending with a newline.
fn render(d: &Derivation, format: FormulaFormat) -> String {
    let names = Names::standard();
    match format {
        FormulaFormat::Text => text::derivation(d, &names),
        FormulaFormat::LatexShorthand => latex::derivation(d, Style::Shorthand, &names),
        FormulaFormat::LatexTrig => latex::derivation(d, Style::Trig, &names),
        FormulaFormat::Markdown => markdown::section(d, &names, "###"),
    }
}

/// The formulas of `kind` in `form` (ending with a newline). An error is a
/// broken invariant of the engine, not a mistake of the user.
pub fn one(kind: SequenceKind, form: Form, format: FormulaFormat) -> Result<String, DeriveError> {
    Ok(render(&derive(kind, form)?, format))
}

/// The rate formulas of one derivation in one format.
fn render_rates(d: &Derivation, format: FormulaFormat) -> String {
    let names = Names::standard();
    match format {
        FormulaFormat::Text => text::rates(d, &names),
        FormulaFormat::LatexShorthand => latex::rates(d, Style::Shorthand, &names),
        FormulaFormat::LatexTrig => latex::rates(d, Style::Trig, &names),
        FormulaFormat::Markdown => markdown::rates_section(d, &names, "###"),
    }
}

/// The rate formulas of `kind` in `form` (`rotseq formula SEQ --rates`),
/// ending with a newline.
pub fn rates(kind: SequenceKind, form: Form, format: FormulaFormat) -> Result<String, DeriveError> {
    Ok(render_rates(&derive(kind, form)?, format))
}

/// Every sequence in every form, in the order of [`SequenceKind::ALL`] and
/// [`Form::ALL`]:
///
/// - Markdown: the reference page, byte for byte `docs/FORMULAS.md` (and
///   `rotseq::FORMULA_PAGE`).
/// - Text: each block preceded by a line `# XYZ frame-intrinsic`, blocks
///   separated by one blank line.
/// - LaTeX: the blocks (each already opens with a `%` comment naming the
///   sequence and form) separated by one blank line.
pub fn all(format: FormulaFormat) -> Result<String, DeriveError> {
    let mut derivations = Vec::new();
    for kind in SequenceKind::ALL {
        for form in Form::ALL {
            derivations.push((kind, form, derive(kind, form)?));
        }
    }
    if format == FormulaFormat::Markdown {
        let ds: Vec<Derivation> = derivations.into_iter().map(|(_, _, d)| d).collect();
        return Ok(markdown::page(&ds, &Names::standard()));
    }
    let mut out = String::new();
    for (kind, form, d) in &derivations {
        if !out.is_empty() {
            out.push('\n');
        }
        if format == FormulaFormat::Text {
            out.push_str(&format!("# {kind} {form}\n"));
        }
        out.push_str(&render(d, format));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotseq::FORMULA_PAGE;

    const FORMATS: [FormulaFormat; 4] = [
        FormulaFormat::Text,
        FormulaFormat::LatexShorthand,
        FormulaFormat::LatexTrig,
        FormulaFormat::Markdown,
    ];

    /// The two paths to a formula: rendered here at run time, and baked
    /// into `rotseq` by the macros at compile time. They must never drift.
    #[test]
    fn run_time_rendering_is_the_baked_strings_for_all_48_forms() {
        for kind in SequenceKind::ALL {
            for form in Form::ALL {
                for format in FORMATS {
                    assert_eq!(
                        one(kind, form, format).unwrap(),
                        kind.formulas().get(form, format),
                        "{kind} {form} {format:?}"
                    );
                }
            }
        }
    }

    /// The same for the rate formulas (`--rates`).
    #[test]
    fn run_time_rates_are_the_baked_strings_for_all_48_forms() {
        for kind in SequenceKind::ALL {
            for form in Form::ALL {
                for format in FORMATS {
                    assert_eq!(
                        rates(kind, form, format).unwrap(),
                        kind.formulas().get_rates(form, format),
                        "{kind} {form} {format:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn all_markdown_is_the_baked_page() {
        assert_eq!(all(FormulaFormat::Markdown).unwrap(), FORMULA_PAGE);
    }

    #[test]
    fn all_text_has_48_headed_blocks() {
        let text = all(FormulaFormat::Text).unwrap();
        let headers: Vec<&str> = text.lines().filter(|l| l.starts_with("# ")).collect();
        assert_eq!(headers.len(), 48);
        assert_eq!(headers[0], "# XYZ frame-intrinsic");
        assert!(text.starts_with(&format!(
            "# XYZ frame-intrinsic\n{}\n# XYZ frame-extrinsic\n",
            one(SequenceKind::Xyz, Form::FrameIntrinsic, FormulaFormat::Text).unwrap()
        )));
        assert!(text.ends_with('\n') && !text.ends_with("\n\n"));
    }

    #[test]
    fn all_latex_concatenates_blocks() {
        let tex = all(FormulaFormat::LatexTrig).unwrap();
        let first = one(
            SequenceKind::Xyz,
            Form::FrameIntrinsic,
            FormulaFormat::LatexTrig,
        )
        .unwrap();
        assert!(tex.starts_with(&first));
        assert_eq!(tex.matches("generated by rotseq").count(), 48);
    }
}
