//! Emission: the only module that builds tokens, from the engine's derivations.
//!
//! Turns each [`Derivation`] into the specialised compose and decompose
//! functions, the formula strings and the rustdoc of a sequence type, and
//! the twelve built-in types into `SequenceKind` and its dispatch.

use crate::input::SequenceDef;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use rotseq_engine::derive::LockCase;
use rotseq_engine::rates::Inverse;
use rotseq_engine::render::latex::{self, Style};
use rotseq_engine::render::{Names, markdown, text};
use rotseq_engine::symbolic::{Angle, Factor, Poly, Symbol};
use rotseq_engine::{Axis, Derivation, DeriveError, Family, Form, MiddleTrig, Sequence};

/// Tokens for a polynomial, each factor mapped by `factor`.
fn poly_tokens(
    p: &Poly,
    factor: &dyn Fn(&Factor) -> Option<TokenStream>,
) -> Result<TokenStream, DeriveError> {
    if p.terms.is_empty() {
        return Ok(quote!(T::ZERO));
    }
    let mut out = TokenStream::new();
    for (i, t) in p.terms.iter().enumerate() {
        let mut fs = Vec::new();
        for (f, k) in t.mono.powers() {
            let Some(tok) = factor(f) else {
                return Err(DeriveError(format!("no code for factor {f:?}")));
            };
            for _ in 0..k {
                fs.push(tok.clone());
            }
        }
        let mag = t.coef.unsigned_abs();
        let mut body = if mag == 1 && !fs.is_empty() {
            None
        } else if mag == 1 {
            Some(quote!(T::ONE))
        } else {
            let l = Literal::f64_unsuffixed(mag as f64);
            Some(quote!(T::from_f64(#l)))
        };
        for f in fs {
            body = Some(match body {
                None => f,
                Some(b) => quote!(#b * #f),
            });
        }
        let body = body.expect("a term has a coefficient or a factor");
        out = match (i, t.coef < 0) {
            (0, true) => quote!(-(#body)),
            (0, false) => body,
            (_, true) => quote!(#out - #body),
            (_, false) => quote!(#out + #body),
        };
    }
    Ok(out)
}

fn trig_names(a: Angle) -> (proc_macro2::Ident, proc_macro2::Ident) {
    let i = a.index() + 1;
    (format_ident!("s{}", i), format_ident!("c{}", i))
}

/// The compose function of `d` on `path`: the entries of the closed-form
/// matrix as products of s1..c3. The scalar function takes the angles and
/// computes the sines and cosines with `rotseq::sin_cos` (the polynomial
/// kernel); the lane twin takes them computed (the lane kernel runs in the
/// batch loop), so both paths share every line that comes from the
/// derivation.
fn compose_fn(d: &Derivation, path: Path) -> Result<TokenStream, DeriveError> {
    let factor = |f: &Factor| -> Option<TokenStream> {
        let (a, sine) = match f {
            Factor::Sin(a) => (a.single()?, true),
            Factor::Cos(a) => (a.single()?, false),
            Factor::Entry(..) | Factor::Sym(..) => return None,
        };
        let (sn, cn) = trig_names(a);
        Some(if sine { quote!(#sn) } else { quote!(#cn) })
    };
    // Each entry gets its own binding: the array then holds plain names,
    // which reads better in expansions and keeps lints that inspect array
    // elements (`possible_missing_comma`) away from generated signs.
    let mut lets = Vec::new();
    let mut rows = Vec::new();
    for (i, r) in d.matrix.rows.iter().enumerate() {
        let mut cells = Vec::new();
        for (j, p) in r.iter().enumerate() {
            let var = format_ident!("t{}{}", i + 1, j + 1);
            let value = poly_tokens(p, &factor)?;
            lets.push(quote!(let #var = #value;));
            cells.push(var);
        }
        rows.push(quote!([#(#cells),*]));
    }
    let label = d.form.label();
    Ok(match path {
        Path::Scalar => {
            let name = format_ident!("compose_{}", d.form.snake());
            let doc = format!(
                "Composes the {label} matrix from (a1, a2, a3) in radians; generated from the symbolic derivation (see the type's documentation)."
            );
            quote! {
                #[doc = #doc]
                #[inline]
                fn #name<T: ::rotseq::Real>(angles: ::rotseq::Angles<T>) -> [[T; 3]; 3] {
                    let (s1, c1) = ::rotseq::sin_cos(angles.a1);
                    let (s2, c2) = ::rotseq::sin_cos(angles.a2);
                    let (s3, c3) = ::rotseq::sin_cos(angles.a3);
                    let _ = (s1, c1, s2, c2, s3, c3);
                    #(#lets)*
                    [#(#rows),*]
                }
            }
        }
        // `inline(always)`, as the lane decompositions: the body must land
        // inside the caller's `#[target_feature]` loop.
        Path::Lanes => {
            let name = format_ident!("compose_lanes_{}", d.form.snake());
            let doc = format!(
                "Composes {label} matrices on SIMD lanes from the sines and cosines of (a1, a2, a3) (batch path); generated from the same derivation as the scalar function."
            );
            quote! {
                #[doc = #doc]
                #[inline(always)]
                fn #name<T: ::rotseq::__private::Lanes>(s: [T; 3], c: [T; 3]) -> [[T; 3]; 3] {
                    let ([s1, s2, s3], [c1, c2, c3]) = (s, c);
                    let _ = (s1, c1, s2, c2, s3, c3);
                    #(#lets)*
                    [#(#rows),*]
                }
            }
        }
    })
}

/// Tokens for the factors of the rate formulas: s1..c3 for sin and cos of
/// one angle, d1..d3 for the rates, dd1..dd3 for the accelerations, w0..w2
/// for the angular-velocity components.
fn rate_factor(f: &Factor) -> Option<TokenStream> {
    Some(match f {
        Factor::Sin(a) => {
            let (sn, _) = trig_names(a.single()?);
            quote!(#sn)
        }
        Factor::Cos(a) => {
            let (_, cn) = trig_names(a.single()?);
            quote!(#cn)
        }
        Factor::Sym(Symbol::Rate(a)) => {
            let id = format_ident!("d{}", a.index() + 1);
            quote!(#id)
        }
        Factor::Sym(Symbol::Accel(a)) => {
            let id = format_ident!("dd{}", a.index() + 1);
            quote!(#id)
        }
        Factor::Sym(Symbol::Omega(_, i)) => {
            let id = format_ident!("w{}", i);
            quote!(#id)
        }
        Factor::Entry(..) => return None,
    })
}

/// Three polynomials as let-bound names `prefix0..2` (as in compose: plain
/// names in the arrays).
fn vec_lets(
    ps: &[Poly; 3],
    prefix: &str,
) -> Result<(Vec<TokenStream>, Vec<proc_macro2::Ident>), DeriveError> {
    let mut lets = Vec::new();
    let mut names = Vec::new();
    for (i, p) in ps.iter().enumerate() {
        let var = format_ident!("{}{}", prefix, i);
        let value = poly_tokens(p, &rate_factor)?;
        lets.push(quote!(let #var = #value;));
        names.push(var);
    }
    Ok((lets, names))
}

/// The four rate functions of one derivation: angular velocity, angle
/// rates from w_m and from w_f, angular acceleration.
fn rate_fns(d: &Derivation) -> Result<Vec<TokenStream>, DeriveError> {
    let r = &d.rates;
    let (form, label) = (d.form.snake(), d.form.label());
    // libm's sin_cos (`Real::sin_cos`), not compose's polynomial kernel:
    // the emitted C, NumPy and Octave rate functions call libm, and near
    // lock the rates' numerators cancel, so a kernel 1 ulp from libm moved
    // the Rust rates 22 eps away from the emitted C's (cli/tests/emit_c.rs
    // allows 4), for no speed that matters here.
    let trig = quote! {
        let (s1, c1) = angles.a1.sin_cos();
        let (s2, c2) = angles.a2.sin_cos();
        let (s3, c3) = angles.a3.sin_cos();
        let _ = (s1, c1, s2, c2, s3, c3);
    };
    let rates = quote! {
        let (d1, d2, d3) = (rates.a1, rates.a2, rates.a3);
        let _ = (d1, d2, d3);
    };
    let mut out = Vec::new();

    let (lm, m) = vec_lets(&r.omega_moving, "wm")?;
    let (lf, f) = vec_lets(&r.omega_fixed, "wf")?;
    let name = format_ident!("angular_velocity_{form}");
    let doc = format!(
        "The {label} angular velocity in moving and fixed coordinates, w = E (da1, da2, da3); generated from the symbolic derivation (see the type's documentation)."
    );
    out.push(quote! {
        #[doc = #doc]
        #[inline]
        fn #name<T: ::rotseq::Real>(
            angles: ::rotseq::Angles<T>,
            rates: ::rotseq::Angles<T>,
        ) -> ::rotseq::AngularVelocity<T> {
            #trig
            #rates
            #(#lm)*
            #(#lf)*
            ::rotseq::AngularVelocity { moving: [#(#m),*], fixed: [#(#f),*] }
        }
    });

    let lock = rate_factor(&r.lock_factor)
        .ok_or_else(|| DeriveError(format!("no code for the lock factor {:?}", r.lock_factor)))?;
    for (inv, which) in [(&r.from_moving, "moving"), (&r.from_fixed, "fixed")] {
        let Inverse { whole, over, .. } = inv;
        let (lw, w) = vec_lets(whole, "whole")?;
        let (lo, o) = vec_lets(over, "over")?;
        let name = format_ident!("angle_rates_from_{which}_{form}");
        let doc = format!(
            "The {label} angle rates from the angular velocity in {which} coordinates, with the singular factor as the one divisor; an error at gimbal lock, never inf or NaN. Generated from the symbolic derivation (see the type's documentation)."
        );
        out.push(quote! {
            #[doc = #doc]
            #[inline]
            fn #name<T: ::rotseq::Real>(
                angles: ::rotseq::Angles<T>,
                omega: [T; 3],
            ) -> ::core::result::Result<::rotseq::AngleRates<T>, ::rotseq::RatesError> {
                #trig
                let [w0, w1, w2] = omega;
                let _ = (w0, w1, w2);
                #(#lw)*
                #(#lo)*
                ::rotseq::__private::finish_angle_rates(
                    #lock,
                    [#(#w),*],
                    [#(#o),*],
                    [angles.a1, angles.a2, angles.a3, w0, w1, w2],
                )
            }
        });
    }

    let (lm, m) = vec_lets(&r.alpha_moving, "am")?;
    let (lf, f) = vec_lets(&r.alpha_fixed, "af")?;
    let name = format_ident!("angular_acceleration_{form}");
    let doc = format!(
        "The {label} angular acceleration in moving and fixed coordinates, alpha = E (dda) + dE (da); generated from the symbolic derivation (see the type's documentation)."
    );
    out.push(quote! {
        #[doc = #doc]
        #[inline]
        fn #name<T: ::rotseq::Real>(
            angles: ::rotseq::Angles<T>,
            rates: ::rotseq::Angles<T>,
            accels: ::rotseq::Angles<T>,
        ) -> ::rotseq::AngularAcceleration<T> {
            #trig
            #rates
            let (dd1, dd2, dd3) = (accels.a1, accels.a2, accels.a3);
            let _ = (dd1, dd2, dd3);
            #(#lm)*
            #(#lf)*
            ::rotseq::AngularAcceleration { moving: [#(#m),*], fixed: [#(#f),*] }
        }
    });
    Ok(out)
}

fn entry_tokens(r: usize, c: usize, sign: i64) -> TokenStream {
    let (r, c) = (Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
    if sign < 0 {
        quote!(-m[#r][#c])
    } else {
        quote!(m[#r][#c])
    }
}

fn lock_tokens(l: &LockCase) -> TokenStream {
    if l.combination_sign() > 0 {
        quote!(::rotseq::Combination::Sum)
    } else {
        quote!(::rotseq::Combination::Difference)
    }
}

/// The y and x of a1 = atan2(y, x), read from the residual matrix: the
/// entries and sn3, cn3, which the generated code sets to the a3 pair's
/// entries h sin(a3), h cos(a3) without dividing by h. That is exact only
/// because y and x are linear in (sin a3, cos a3), so both carry the same
/// factor h > 0 and atan2 ignores it: checked here
/// ([`Derivation::check_residual_linear`]), for every derivation.
fn residual_tokens(d: &Derivation) -> Result<(TokenStream, TokenStream), DeriveError> {
    d.check_residual_linear()?;
    let factor = |f: &Factor| -> Option<TokenStream> {
        match f {
            Factor::Entry(r, c) => Some(entry_tokens(usize::from(*r), usize::from(*c), 1)),
            Factor::Sin(a) if a.single() == Some(Angle::A3) => Some(quote!(sn3)),
            Factor::Cos(a) if a.single() == Some(Angle::A3) => Some(quote!(cn3)),
            _ => None,
        }
    };
    Ok((
        poly_tokens(&d.a1_sin, &factor)?,
        poly_tokens(&d.a1_cos, &factor)?,
    ))
}

/// The two compose and the two decompose functions generated from each
/// derivation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Path {
    /// `Sequence::compose_*`, `Sequence::decompose_*`: one matrix of
    /// `T: Real`.
    Scalar,
    /// `BatchSequence::compose_lanes_*`, `BatchSequence::decompose_lanes_*`,
    /// the batch path: the same body written against
    /// `::rotseq::__private::Lanes`, so one function serves every lane type
    /// (AVX2 and AVX-512, f64 and f32).
    Lanes,
}

/// The decompose function of `d` on `path`. Both paths share every line
/// that comes from the derivation (the signed entries of the middle angle
/// and the a3 pair, the residual's y and x for a1, the lock combinations),
/// built by the same token functions; they differ only in the signature
/// and types; the last step is `finish(y, x, combos)` of
/// `rotseq::__private::Middle` or its lane twin `LaneMiddle`.
/// The lane type is named `T` like the scalar one so that `poly_tokens`'
/// `T::ZERO` and `T::from_f64` apply to both.
fn decompose_fn(d: &Derivation, path: Path) -> Result<TokenStream, DeriveError> {
    let [s3, c3] = d.a3_pair;
    let (y, x) = residual_tokens(d)?;
    let mid = entry_tokens(d.middle.row, d.middle.col, d.middle.sign);
    let es = entry_tokens(s3.row, s3.col, s3.sign);
    let ec = entry_tokens(c3.row, c3.col, c3.sign);
    let sine_like = d.middle_trig == MiddleTrig::SineLike;
    let [l0, l1] = [lock_tokens(&d.locks[0]), lock_tokens(&d.locks[1])];
    let (form, label) = (d.form.snake(), d.form.label());
    let (name, doc, inline, signature, middle) = match path {
        Path::Scalar => (
            format_ident!("decompose_{form}"),
            format!(
                "Decomposes a {label} matrix (row-major, not checked) into (a1, a2, a3) with the derived formulas; generated from the symbolic derivation (see the type's documentation)."
            ),
            // `inline(always)`: with `#[inline]` LLVM kept it out of line
            // in the checked path (a call, and the result through memory:
            // checked cost 1.4x unchecked).
            quote!(#[inline(always)]),
            quote!(<T: ::rotseq::Real>(m: &[[T; 3]; 3]) -> ::rotseq::Decomposition<T>),
            quote!(::rotseq::__private::middle),
        ),
        // `inline(always)`: the body must land inside the caller's
        // `#[target_feature]` loop, where the lane intrinsics inline too.
        Path::Lanes => (
            format_ident!("decompose_lanes_{form}"),
            format!(
                "Decomposes {label} matrices on SIMD lanes with the derived formulas (batch path); generated from the same derivation as the scalar function."
            ),
            quote!(#[inline(always)]),
            quote! {
                <T: ::rotseq::__private::Lanes>(
                    m: &[[T; 3]; 3],
                ) -> ::rotseq::__private::LaneDecomposition<T>
            },
            quote!(::rotseq::__private::middle_lanes),
        ),
    };
    Ok(quote! {
        #[doc = #doc]
        #inline
        fn #name #signature {
            let mid = #mid;
            let es = #es;
            let ec = #ec;
            let middle = #middle::<T, #sine_like>(mid, es, ec);
            let (sn3, cn3) = (middle.sin3, middle.cos3);
            let y = #y;
            let x = #x;
            middle.finish(y, x, [#l0, #l1])
        }
    })
}

fn kind_variant(seq: Sequence) -> proc_macro2::Ident {
    format_ident!("{}", seq.type_name())
}

fn axis_tokens(a: Axis) -> TokenStream {
    match a {
        Axis::X => quote!(::rotseq::Axis::X),
        Axis::Y => quote!(::rotseq::Axis::Y),
        Axis::Z => quote!(::rotseq::Axis::Z),
    }
}

/// The derivations of one sequence in the four forms.
fn derive_all(seq: Sequence) -> Result<Vec<Derivation>, DeriveError> {
    Form::ALL.iter().map(|&f| Derivation::new(seq, f)).collect()
}

fn intro(seq: Sequence, names: &Names) -> String {
    let [a, b, c] = seq.axes().map(|x| x.letter());
    let family = match seq.family() {
        Family::Cardan => "Cardan (Tait-Bryan)",
        Family::Euler => "proper Euler",
    };
    // The display notation of the formulas below (engine `Names`): Greek
    // letters as they are, a user's names as code, as in the formulas.
    let words = names.display.iter().any(|n| n.chars().count() > 1);
    let [n1, n2, n3] = names
        .display
        .clone()
        .map(|n| if words { format!("`{n}`") } else { n });
    let short = if words {
        format!("s({0}) = sin({0}), c({0}) = cos({0})", names.display[1])
    } else {
        format!(
            "s{0} = sin {0}, c{1} = cos {1}",
            names.display[0], names.display[1]
        )
    };
    let range2 = match seq.family() {
        Family::Cardan => "[-π/2, π/2]",
        Family::Euler => "[0, π]",
    };
    let ascii = if names.display == names.text {
        String::new()
    } else {
        let [t1, t2, t3] = &names.text;
        format!(
            " In ASCII (`ANGLE_NAMES`, and the machine text format of `Formulas::text` and \
             `rotseq formula`) they are spelled `{t1}`, `{t2}`, `{t3}`."
        )
    };
    format!(
        "The {a}-{b}-{c} {family} sequence: {n1} (a1) about {a}, then {n2} (a2) about {b}, then {n3} (a3) about {c}.{ascii}\n\n\
         Decomposition returns {n2} in {range2} and {n1}, {n3} in (-π, π], in radians. \
         Frame rotations are the passive matrices of eqs. 1.6-1.8 of the reference notes (R; see docs/CONVENTIONS.md), vector rotations their \
         transposes (V); the four forms are listed below, each with its closed-form matrix, the \
         inverse formulas in the order they are evaluated (`tIJ` is the entry in row I, column J \
         of the input) and the two gimbal-lock cases, where the decomposition sets {n3} = 0 \
         and gives {n1} the combined angle. Short forms: {short}.\n\n\
         Everything below was derived by the symbolic engine `rotseq-engine` and the code \
         of this type was generated from the same derivation.\n\n"
    )
}

fn formulas_tokens(ds: &[Derivation], names: &Names) -> TokenStream {
    let text: Vec<String> = ds.iter().map(|d| text::derivation(d, names)).collect();
    let lat = |style| -> Vec<String> {
        ds.iter()
            .map(|d| latex::derivation(d, style, names))
            .collect()
    };
    let short = lat(Style::Shorthand);
    let trig = lat(Style::Trig);
    let md: Vec<String> = ds
        .iter()
        .map(|d| markdown::section(d, names, "###"))
        .collect();
    let rtext: Vec<String> = ds.iter().map(|d| text::rates(d, names)).collect();
    let rlat =
        |style| -> Vec<String> { ds.iter().map(|d| latex::rates(d, style, names)).collect() };
    let rshort = rlat(Style::Shorthand);
    let rtrig = rlat(Style::Trig);
    let rmd: Vec<String> = ds
        .iter()
        .map(|d| markdown::rates_section(d, names, "###"))
        .collect();
    quote! {
        ::rotseq::Formulas {
            text: [#(#text),*],
            latex_shorthand: [#(#short),*],
            latex_trig: [#(#trig),*],
            markdown: [#(#md),*],
            rates_text: [#(#rtext),*],
            rates_latex_shorthand: [#(#rshort),*],
            rates_latex_trig: [#(#rtrig),*],
            rates_markdown: [#(#rmd),*],
        }
    }
}

/// Everything generated for one sequence type.
fn sequence_type(
    attrs: &[syn::Attribute],
    vis: &syn::Visibility,
    ident: &proc_macro2::Ident,
    seq: Sequence,
    names: &Names,
    user_doc: bool,
) -> Result<TokenStream, DeriveError> {
    let ds = derive_all(seq)?;
    let mut doc = String::new();
    if !user_doc {
        doc.push_str(&intro(seq, names));
    } else {
        doc.push_str(&format!("\n\n# Formulas\n\n{}", intro(seq, names)));
    }
    doc.push_str(&example_doc(seq, ident, attrs.is_empty()));
    doc.push_str(&markdown::rustdoc(&ds, names));
    let mut fns = Vec::new();
    let mut lane_fns = Vec::new();
    for d in &ds {
        fns.push(compose_fn(d, Path::Scalar)?);
        fns.push(decompose_fn(d, Path::Scalar)?);
        fns.extend(rate_fns(d)?);
        lane_fns.push(decompose_fn(d, Path::Lanes)?);
        lane_fns.push(compose_fn(d, Path::Lanes)?);
    }
    let variant = kind_variant(seq);
    let axes = seq.axes().map(axis_tokens);
    let name_strs = names.text.clone();
    let formulas = formulas_tokens(&ds, names);
    let seq_name = seq.name();
    Ok(quote! {
        #(#attrs)*
        #[doc = #doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #ident;

        impl ::rotseq::Sequence for #ident {
            const NAME: &'static str = #seq_name;
            const AXES: [::rotseq::Axis; 3] = [#(#axes),*];
            const KIND: ::rotseq::SequenceKind = ::rotseq::SequenceKind::#variant;
            const ANGLE_NAMES: [&'static str; 3] = [#(#name_strs),*];
            const FORMULAS: ::rotseq::Formulas = #formulas;
            #(#fns)*
        }

        impl ::rotseq::batch::BatchSequence for #ident {
            #(#lane_fns)*
        }
    })
}

/// `sequence!`: a downstream named sequence.
pub fn sequence(def: &SequenceDef) -> Result<TokenStream, DeriveError> {
    let names = match &def.names {
        Some(ns) => Names::custom(ns.clone().map(|n| n.to_string())),
        None => Names::standard(),
    };
    let user_doc = def.attrs.iter().any(|a| a.path().is_ident("doc"));
    let mut attrs = def.attrs.clone();
    if let Some(ns) = &def.names {
        let text = named_paragraph(&def.ident, def.sequence, ns);
        attrs.push(syn::parse_quote!(#[doc = #text]));
    }
    let ty = sequence_type(&attrs, &def.vis, &def.ident, def.sequence, &names, user_doc)?;
    let Some(ns) = &def.names else { return Ok(ty) };
    let named = named_angles(def, ns);
    Ok(quote! {
        #ty

        #named
    })
}

/// The example on every sequence type's page: compose and decompose in the
/// default form, and the vector form other libraries use. A type of
/// rotseq's is imported; a downstream type is defined again inside the
/// doctest (hidden lines), since its crate's path is not known here.
fn example_doc(seq: Sequence, ident: &proc_macro2::Ident, builtin: bool) -> String {
    let (a, check) = match seq.family() {
        Family::Cardan => ("0.3, -0.2, 1.1", "a2 + 0.2"),
        Family::Euler => ("0.3, 1.1, -0.2", "a2 - 1.1"),
    };
    let import = if builtin {
        format!("use rotseq::{{Angles, FrameIntrinsic, Sequence, VectorIntrinsic, {ident}}};\n")
    } else {
        format!(
            "# rotseq::sequence! {{ struct {ident} = {}; }}\n\
             use rotseq::{{Angles, FrameIntrinsic, Sequence, VectorIntrinsic}};\n",
            seq.name()
        )
    };
    let (first, rest) = check.split_at(2);
    format!(
        "# Example\n\n\
         ```\n\
         {import}\n\
         let m = {ident}::compose(FrameIntrinsic, Angles::new({a}));\n\
         let d = {ident}::decompose(FrameIntrinsic, &m)?;\n\
         assert!((d.angles.{first}{rest}f64).abs() < 1e-15);\n\
         // SciPy's as_euler(\"{n}\"), glam's EulerRot::{n}: the vector intrinsic form,\n\
         // whose matrix is the transpose for the same angles.\n\
         let d = {ident}::decompose(VectorIntrinsic, &m.transpose())?;\n\
         assert!((d.angles.a1 - 0.3f64).abs() < 1e-15);\n\
         # Ok::<(), rotseq::RotationError>(())\n\
         ```\n\n",
        n = seq.name()
    )
}

/// The paragraph on the sequence type's page that points to its named
/// angles, with an example.
fn named_paragraph(ident: &proc_macro2::Ident, seq: Sequence, ns: &[syn::Ident; 3]) -> String {
    let [n1, n2, n3] = ns.clone().map(|n| n.to_string());
    format!(
        "\n\nIts angles by name are [`{ident}Angles`]: `{n1}`, `{n2}`, `{n3}`, in radians \
         (degree helpers, `Display`, serde under rotseq's `serde` feature, conversions to and \
         from [`rotseq::Angles`](::rotseq::Angles) and `[T; 3]`):\n\n\
         ```\n\
         # rotseq::sequence! {{ struct {ident} = {}({n1}, {n2}, {n3}); }}\n\
         use rotseq::FrameIntrinsic;\n\
         let named = {ident}Angles::from_degrees(10.0, 20.0, 30.0);\n\
         let m: [[f64; 3]; 3] = named.compose(FrameIntrinsic);\n\
         let back = {ident}Angles::decompose(FrameIntrinsic, &m)?;\n\
         assert_eq!(\n    format!(\"{{back:.3}}\"),\n    \"{n1} 0.175, {n2} 0.349, {n3} 0.524 (rad)\"\n);\n\
         # Ok::<(), rotseq::RotationError>(())\n\
         ```\n",
        seq.name()
    )
}

/// `NameAngles<T>`: the angles of a named `sequence!` under their names.
/// The struct goes through `::rotseq::__private::named_angles_struct!`,
/// which adds serde's derives when rotseq's `serde` feature is on: the
/// feature is decided in rotseq, not in the crate the macro expands in.
fn named_angles(def: &SequenceDef, ns: &[syn::Ident; 3]) -> TokenStream {
    let ident = &def.ident;
    let vis = &def.vis;
    let named = format_ident!("{}Angles", ident);
    let [n1, n2, n3] = ns;
    let axes = def.sequence.axes().map(|a| a.letter());
    let d1 = format!("a1, the first rotation, about {} (radians).", axes[0]);
    let d2 = format!("a2, the middle rotation, about {} (radians).", axes[1]);
    let d3 = format!("a3, the last rotation, about {} (radians).", axes[2]);
    let sdoc = format!(
        "The angles of [`{ident}`] by name, in radians: `{n1}` about {}, `{n2}` about {}, \
         `{n3}` about {} (in order of application). Converts to and from \
         [`rotseq::Angles`](::rotseq::Angles) and `[T; 3]`; `Display` prints \
         `{n1} 0.1, {n2} 0.2, {n3} 0.3 (rad)` (a precision such as `{{:.3}}` applies to each \
         angle); with rotseq's `serde` feature it serializes as a struct with these field names.",
        axes[0], axes[1], axes[2]
    );
    let (s1, s2, s3) = (n1.to_string(), n2.to_string(), n3.to_string());
    quote! {
        ::rotseq::__private::named_angles_struct! {
            #[doc = #sdoc]
            #[derive(Clone, Copy, Debug, Default, PartialEq)]
            #vis struct #named<T> {
                #[doc = #d1]
                pub #n1: T,
                #[doc = #d2]
                pub #n2: T,
                #[doc = #d3]
                pub #n3: T,
            }
        }

        impl<T> ::core::convert::From<::rotseq::Angles<T>> for #named<T> {
            fn from(a: ::rotseq::Angles<T>) -> Self {
                #named { #n1: a.a1, #n2: a.a2, #n3: a.a3 }
            }
        }

        impl<T> ::core::convert::From<#named<T>> for ::rotseq::Angles<T> {
            fn from(a: #named<T>) -> Self {
                ::rotseq::Angles { a1: a.#n1, a2: a.#n2, a3: a.#n3 }
            }
        }

        impl<T> ::core::convert::From<[T; 3]> for #named<T> {
            fn from([a1, a2, a3]: [T; 3]) -> Self {
                #named { #n1: a1, #n2: a2, #n3: a3 }
            }
        }

        impl<T> ::core::convert::From<#named<T>> for [T; 3] {
            fn from(a: #named<T>) -> Self {
                [a.#n1, a.#n2, a.#n3]
            }
        }

        impl<T: ::core::fmt::Display> ::core::fmt::Display for #named<T> {
            /// Each angle with the formatter's options, then the unit.
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.write_str(#s1)?;
                f.write_str(" ")?;
                ::core::fmt::Display::fmt(&self.#n1, f)?;
                f.write_str(concat!(", ", #s2, " "))?;
                ::core::fmt::Display::fmt(&self.#n2, f)?;
                f.write_str(concat!(", ", #s3, " "))?;
                ::core::fmt::Display::fmt(&self.#n3, f)?;
                f.write_str(" (rad)")
            }
        }

        impl<T: ::rotseq::Real> #named<T> {
            /// From the three angles in radians.
            pub const fn new(#n1: T, #n2: T, #n3: T) -> Self {
                #named { #n1, #n2, #n3 }
            }

            /// From the three angles in degrees.
            pub fn from_degrees(#n1: T, #n2: T, #n3: T) -> Self {
                ::rotseq::Angles::from_degrees(#n1, #n2, #n3).into()
            }

            /// The three angles in degrees, in order of application.
            pub fn to_degrees(self) -> [T; 3] {
                ::rotseq::Angles::from(self).to_degrees()
            }

            /// The matrix of these angles in `form`, as any
            /// [`RotationOutput`](::rotseq::RotationOutput) (nalgebra's
            /// `Matrix3`, `Rotation3`, `UnitQuaternion`, `[[T; 3]; 3]`, ...).
            pub fn compose<O: ::rotseq::RotationOutput<T>, F: ::rotseq::FormSpec>(
                self,
                form: F,
            ) -> O {
                <#ident as ::rotseq::Sequence>::compose_as(form, self.into())
            }

            /// Checked decomposition of `m` in `form`, the angles by name
            /// ([`Sequence::decompose`](::rotseq::Sequence::decompose); its
            /// `Decomposition` also reports gimbal lock).
            ///
            /// # Errors
            /// [`RotationError`](::rotseq::RotationError) when `m` is not a
            /// rotation.
            pub fn decompose<F: ::rotseq::FormSpec, M: ::rotseq::RotationInput<T>>(
                form: F,
                m: &M,
            ) -> ::core::result::Result<Self, ::rotseq::RotationError> {
                <#ident as ::rotseq::Sequence>::decompose(form, m).map(|d| d.angles.into())
            }
        }
    }
}

/// The twelve built-in sequence types, the run-time enum's dispatch, and the
/// formula reference page: what `rotseq` compiles in.
pub fn builtin() -> Result<TokenStream, DeriveError> {
    let names = Names::standard();
    let mut items = Vec::new();
    let mut variants = Vec::new();
    let mut all = Vec::new();
    for seq in Sequence::all() {
        let ident = kind_variant(seq);
        let vis: syn::Visibility = syn::parse_quote!(pub);
        items.push(sequence_type(&[], &vis, &ident, seq, &names, false)?);
        variants.push(ident);
        all.extend(derive_all(seq)?);
    }
    let page = markdown::page(&all, &names);
    let kind_docs: Vec<String> = Sequence::all()
        .iter()
        .map(|s| {
            let [a, b, c] = s.axes().map(|x| x.letter());
            format!(" {a}-{b}-{c}, see [`{}`].", s.type_name())
        })
        .collect();
    let names_str: Vec<String> = Sequence::all().iter().map(|s| s.name()).collect();
    Ok(quote! {
        #(#items)*

        /// One of the twelve sequences, chosen at run time. Parses from and
        /// prints as three upper-case axis letters (`"ZXY"`; parsing ignores
        /// case) and dispatches to the same generated functions as the
        /// types, once per call.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum SequenceKind {
            #(#[doc = #kind_docs] #variants,)*
        }

        impl SequenceKind {
            /// All twelve: the six Cardan sequences, then the six Euler ones.
            pub const ALL: [SequenceKind; 12] = [#(SequenceKind::#variants),*];

            /// `"XYZ"` and so on.
            pub const fn name(self) -> &'static str {
                match self { #(SequenceKind::#variants => #names_str,)* }
            }

            /// The axes in order of application.
            pub const fn axes(self) -> [Axis; 3] {
                match self { #(SequenceKind::#variants => <#variants as Sequence>::AXES,)* }
            }

            /// The derived formulas of this sequence.
            pub const fn formulas(self) -> &'static Formulas {
                match self { #(SequenceKind::#variants => &<#variants as Sequence>::FORMULAS,)* }
            }

            /// [`Sequence::compose_rows`] for the sequence chosen at run time.
            pub fn compose_rows<F: FormSpec, T: Real>(self, form: F, angles: Angles<T>) -> [[T; 3]; 3] {
                match self { #(SequenceKind::#variants => form.compose::<#variants, T>(angles),)* }
            }

            /// [`Sequence::angular_velocity`] for the sequence chosen at run time.
            pub fn angular_velocity<F: FormSpec, T: Real>(self, form: F, angles: Angles<T>, rates: Angles<T>) -> AngularVelocity<T> {
                match self { #(SequenceKind::#variants => form.angular_velocity::<#variants, T>(angles, rates),)* }
            }

            /// [`Sequence::angle_rates_from_moving`] for the sequence chosen at run time.
            pub fn angle_rates_from_moving<F: FormSpec, T: Real>(self, form: F, angles: Angles<T>, omega: [T; 3]) -> ::core::result::Result<AngleRates<T>, RatesError> {
                match self { #(SequenceKind::#variants => form.angle_rates_from_moving::<#variants, T>(angles, omega),)* }
            }

            /// [`Sequence::angle_rates_from_fixed`] for the sequence chosen at run time.
            pub fn angle_rates_from_fixed<F: FormSpec, T: Real>(self, form: F, angles: Angles<T>, omega: [T; 3]) -> ::core::result::Result<AngleRates<T>, RatesError> {
                match self { #(SequenceKind::#variants => form.angle_rates_from_fixed::<#variants, T>(angles, omega),)* }
            }

            /// [`Sequence::angular_acceleration`] for the sequence chosen at run time.
            pub fn angular_acceleration<F: FormSpec, T: Real>(self, form: F, angles: Angles<T>, rates: Angles<T>, accels: Angles<T>) -> AngularAcceleration<T> {
                match self { #(SequenceKind::#variants => form.angular_acceleration::<#variants, T>(angles, rates, accels),)* }
            }

            /// Runs `v` with the type of this sequence: the one dispatch of the
            /// run-time batch methods (hidden; see `rotseq::batch`).
            #[doc(hidden)]
            #[inline]
            pub fn __visit_batch<V: ::rotseq::batch::KindVisitor>(self, v: V) -> V::Output {
                match self { #(SequenceKind::#variants => v.visit::<#variants>(),)* }
            }

            /// [`Sequence::decompose_rows_unchecked`] for the sequence chosen at run time.
            pub fn decompose_rows_unchecked<F: FormSpec, T: Real>(self, form: F, m: &[[T; 3]; 3]) -> Decomposition<T> {
                match self { #(SequenceKind::#variants => form.decompose::<#variants, T>(m),)* }
            }
        }

        /// The formula reference for all twelve sequences in all four forms,
        /// as Markdown: what `rotseq formula --all --format markdown` prints
        /// and `docs/FORMULAS.md` holds.
        pub const FORMULA_PAGE: &str = #page;
    })
}
