//! The proc macros of rotseq: a thin front end that parses, calls `rotseq-engine`, and emits tokens.
//!
//! Two modules, one phase each, as in thiserror's `impl` crate:
//!
//! - `input` parses `sequence!` into a checked model (an
//!   [`rotseq_engine::Sequence`] and the angle names), reporting every
//!   problem at the user's tokens;
//! - `expand` is the only module that builds tokens: it asks the engine
//!   for the [`rotseq_engine::Derivation`] of each form and renders its
//!   formulas, then emits the compose and decompose functions.
//!
//! All the mathematics (symbolic matrices, simplification, inverse and
//! gimbal-lock formulas, their text, LaTeX and Markdown) is in
//! `rotseq-engine`, a plain library the CLI calls too. Use the macros
//! through `rotseq`, which re-exports them; the generated code refers to
//! `::rotseq` paths.

mod expand;
mod input;

use proc_macro::TokenStream;
use rotseq_engine::DeriveError;

/// Defines a named rotation sequence in a downstream crate: a type that
/// implements `rotseq::Sequence` with code and documentation generated from
/// the symbolic derivation, using your angle names.
///
/// ```ignore
/// rotseq::sequence! {
///     /// Thoracohumeral angles (ISB, Wu et al. 2005).
///     pub struct Thoracohumeral = YXY(plane_of_elevation, elevation, axial_rotation);
/// }
/// ```
///
/// The axes are three letters, neighbours different; the names (optional)
/// are the angles in order of application. With names, a struct
/// `<Name>Angles` with those fields is generated too.
#[proc_macro]
pub fn sequence(input: TokenStream) -> TokenStream {
    let fallback = stub(input.clone().into());
    match syn::parse::<input::SequenceDef>(input) {
        Ok(def) => match expand::sequence(&def) {
            Ok(ts) => ts.into(),
            Err(e) => {
                let err = internal_error(&e);
                quote::quote!(#err #fallback).into()
            }
        },
        Err(e) => {
            let err = e.to_compile_error();
            quote::quote!(#err #fallback).into()
        }
    }
}

/// A unit struct with the user's name, so that a bad invocation shows one
/// error rather than a cascade at every use of the name.
fn stub(input: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    let mut prev_struct = false;
    for tt in input {
        if let proc_macro2::TokenTree::Ident(i) = &tt {
            if prev_struct {
                return quote::quote!(#[allow(dead_code)] struct #i;);
            }
            prev_struct = i == "struct";
        }
    }
    proc_macro2::TokenStream::new()
}

/// The message for a broken engine invariant. Input that parsed is a valid
/// sequence and every valid sequence derives, so a [`DeriveError`] is a bug
/// in rotseq, not the user's mistake: say so, and ask for a report.
fn internal_error_message(e: &DeriveError) -> String {
    format!("internal error in rotseq-macros (please report): {e}")
}

/// `compile_error!` with [`internal_error_message`].
fn internal_error(e: &DeriveError) -> proc_macro2::TokenStream {
    let msg = internal_error_message(e);
    quote::quote!(::core::compile_error!(#msg);)
}

/// Generates the twelve built-in sequences; invoked once, on the last line
/// of `core/src/lib.rs`, and nowhere else.
///
/// What it expands to (see `expand::builtin` in `macros/src/expand.rs`):
///
/// - the twelve sequence types `Xyz` .. `Zyz`, each a unit struct with its
///   formula rustdoc, `impl Sequence` (compose and decompose in all four
///   forms) and `impl batch::BatchSequence` (the lane functions), the same
///   code `sequence!` generates for a downstream type;
/// - `enum SequenceKind` (one variant per type) with `ALL`, `name`, `axes`,
///   `formulas` and the run-time dispatch `compose_rows`,
///   `decompose_rows_unchecked` and `__visit_batch`;
/// - `const FORMULA_PAGE`, the Markdown of `docs/FORMULAS.md`.
///
/// To read the expansion, open `snapshots/expand/builtin.snap` (the enum
/// and its dispatch; the types' code is what `snapshots/expand/hip_zxy.snap`
/// shows for one sequence). The formulas come from `rotseq-engine`
/// (`engine/src/derive.rs`, rendered by `engine/src/render/`).
#[doc(hidden)]
#[proc_macro]
pub fn __builtin_sequences(input: TokenStream) -> TokenStream {
    if !input.is_empty() {
        return quote::quote!(::core::compile_error!("`__builtin_sequences!` takes no input");)
            .into();
    }
    match expand::builtin() {
        Ok(ts) => ts.into(),
        Err(e) => internal_error(&e).into(),
    }
}

#[cfg(test)]
mod snapshot_tests;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn engine_failures_read_as_internal_errors() {
        let e = DeriveError("XYZ (frame, intrinsic): no entry holds the middle angle alone".into());
        assert_eq!(
            internal_error_message(&e),
            "internal error in rotseq-macros (please report): \
             XYZ (frame, intrinsic): no entry holds the middle angle alone"
        );
        let tokens = internal_error(&e).to_string();
        assert!(tokens.starts_with(":: core :: compile_error !"), "{tokens}");
        assert!(
            tokens.contains("\"internal error in rotseq-macros (please report): XYZ"),
            "{tokens}"
        );
    }

    #[test]
    fn stub_names_the_users_type() {
        let input: proc_macro2::TokenStream = "pub struct Hip = ZXZX;".parse().unwrap();
        assert_eq!(
            stub(input).to_string(),
            "# [allow (dead_code)] struct Hip ;"
        );
    }
}
