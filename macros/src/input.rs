//! Parsing of `sequence!` input into a checked model, every problem reported at the user's tokens.
//!
//! ```text
//! sequence! {
//!     /// docs
//!     pub struct Thoracohumeral = YXY(plane_of_elevation, elevation, axial_rotation);
//! }
//! ```

use rotseq_engine::{AXIS_RULE, Sequence, SequenceError};
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{Attribute, Ident, Token, Visibility, parenthesized};

/// The shape of a definition, quoted in syntax errors.
const EXAMPLE: &str = "pub struct Shoulder = YXY(plane_of_elevation, elevation, axial_rotation);";

/// A checked `sequence!` invocation.
pub struct SequenceDef {
    /// Outer attributes, doc comments included; passed through.
    pub attrs: Vec<Attribute>,
    /// Visibility of the generated items.
    pub vis: Visibility,
    /// The type to generate.
    pub ident: Ident,
    /// The checked sequence.
    pub sequence: Sequence,
    /// Angle names, in order of application, when given.
    pub names: Option<[Ident; 3]>,
}

impl Parse for SequenceDef {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        if input.is_empty() {
            return Err(input.error(format!("expected a sequence definition like `{EXAMPLE}`")));
        }
        let vis: Visibility = input.parse()?;
        input.parse::<Token![struct]>().map_err(|e| {
            syn::Error::new(e.span(), format!("expected `struct`, as in `{EXAMPLE}`"))
        })?;
        let ident: Ident = input.parse()?;
        input.parse::<Token![=]>().map_err(|e| {
            syn::Error::new(
                e.span(),
                format!("expected `=` before the axes, as in `{EXAMPLE}`"),
            )
        })?;
        let axes: Ident = input.parse().map_err(|e| {
            syn::Error::new(e.span(), format!("not a sequence after `=`: {AXIS_RULE}"))
        })?;
        let mut errors: Option<syn::Error> = None;
        let mut push = |e: syn::Error| match &mut errors {
            Some(all) => all.combine(e),
            None => errors = Some(e),
        };
        let sequence = match Sequence::parse(&axes.to_string()) {
            Ok(s) => Some(s),
            Err(e) => {
                push(syn::Error::new(axes.span(), sequence_message(&e)));
                None
            }
        };
        let names = if input.peek(syn::token::Paren) {
            let content;
            let paren = parenthesized!(content in input);
            let list: Punctuated<Ident, Token![,]> = content
                .parse_terminated(Ident::parse, Token![,])
                .map_err(|e| {
                    syn::Error::new(
                        e.span(),
                        "expected an angle name (an identifier such as `elevation`)",
                    )
                })?;
            let v: Vec<Ident> = list.into_iter().collect();
            for (i, n) in v.iter().enumerate() {
                if v[..i].contains(n) {
                    push(syn::Error::new(
                        n.span(),
                        format!(
                            "angle name `{n}` is used twice; the three angles need three names"
                        ),
                    ));
                }
            }
            match <[Ident; 3]>::try_from(v) {
                Ok(a) => Some(a),
                Err(v) => {
                    push(syn::Error::new(
                        paren.span.join(),
                        format!(
                            "expected three angle names, one per axis in order of application, found {}",
                            v.len()
                        ),
                    ));
                    None
                }
            }
        } else {
            None
        };
        input.parse::<Token![;]>()?;
        if !input.is_empty() {
            return Err(input.error("expected one sequence definition per `sequence!`"));
        }
        if let Some(e) = errors {
            return Err(e);
        }
        Ok(SequenceDef {
            attrs,
            vis,
            ident,
            sequence: sequence.expect("no error means the sequence parsed"),
            names,
        })
    }
}

fn sequence_message(e: &SequenceError) -> String {
    // Lower-case first letter: the style of rustc's messages.
    let s = e.to_string();
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_lowercase().collect::<String>() + c.as_str(),
        None => s,
    }
}
