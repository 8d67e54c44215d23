//! Proc macros of rotseq, and the symbolic engine they stand on.
//!
//! The entry points only parse and hand over. The engine
//! (`symbolic`, `sequence`, `solve`, `render`) is plain Rust with no
//! proc-macro types in it; `input` parses and `expand` is the only module
//! that builds tokens. Use the macros through `rotseq`, which re-exports
//! them; the generated code refers to `::rotseq` paths.

mod expand;
mod input;
// The engine's numeric side (`eval`, the reference `Derivation::decompose`)
// exists for its tests, which compare symbolic and numeric results; the
// macros themselves only derive and render.
#[cfg_attr(not(test), allow(dead_code))]
mod render;
#[cfg_attr(not(test), allow(dead_code))]
mod sequence;
#[cfg_attr(not(test), allow(dead_code))]
mod solve;
#[cfg_attr(not(test), allow(dead_code))]
mod symbolic;

use proc_macro::TokenStream;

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
                let msg = e.to_string();
                quote::quote!(::core::compile_error!(#msg); #fallback).into()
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

/// The twelve built-in sequences; invoked once, inside `rotseq`.
#[doc(hidden)]
#[proc_macro]
pub fn __builtin_sequences(input: TokenStream) -> TokenStream {
    if !input.is_empty() {
        return quote::quote!(::core::compile_error!("`__builtin_sequences!` takes no input");)
            .into();
    }
    match expand::builtin() {
        Ok(ts) => ts.into(),
        Err(e) => {
            let msg = e.to_string();
            quote::quote!(::core::compile_error!(#msg);).into()
        }
    }
}

#[cfg(test)]
mod engine_tests;
#[cfg(test)]
mod snapshot_tests;
