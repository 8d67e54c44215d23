//! Snapshots of the macro expansions: `sequence!` for a Cardan and an Euler sequence, and the built-in sequences.
//!
//! `prettyplease::unparse` of the emitted tokens (as borsh-derive's
//! `test_helpers.rs` does), in the workspace's one `snapshots/` tree under
//! `snapshots/expand/`. The derivations themselves are snapshotted by
//! `rotseq-engine` under `snapshots/derivation/`.

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../snapshots/expand");

/// Runs `f` with insta bound to `snapshots/expand`.
fn in_snapshots(f: impl FnOnce()) {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(DIR);
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(f);
}

/// Snapshot files no test writes any more fail here, so the tree holds
/// only reviewed, referenced snapshots (what `cargo insta test
/// --unreferenced=reject` would check, without the extra tool).
fn assert_no_orphans(expected: &[&str]) {
    let mut found: Vec<String> = std::fs::read_dir(DIR)
        .expect("snapshot folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".snap"))
        .collect();
    found.sort();
    let mut want: Vec<String> = expected.iter().map(|n| format!("{n}.snap")).collect();
    want.sort();
    assert_eq!(found, want, "snapshots/expand holds files no test writes");
}

fn strip_docs(attrs: &mut Vec<syn::Attribute>) {
    attrs.retain(|a| !a.path().is_ident("doc"));
}

/// The expansion of `sequence!` with the doc attributes taken out (the
/// formula documentation is checked through `docs/FORMULAS.md`), so the
/// snapshot shows the generated code itself.
fn expansion(input: &str) -> String {
    let def: crate::input::SequenceDef = syn::parse_str(input).expect("valid input");
    let ts = crate::expand::sequence(&def).expect("derives");
    let mut file: syn::File = syn::parse2(ts).expect("generated code parses");
    for item in &mut file.items {
        match item {
            syn::Item::Struct(s) => {
                strip_docs(&mut s.attrs);
                for f in &mut s.fields {
                    strip_docs(&mut f.attrs);
                }
            }
            syn::Item::Impl(i) => {
                for it in &mut i.items {
                    if let syn::ImplItem::Fn(f) = it {
                        strip_docs(&mut f.attrs);
                    }
                    if let syn::ImplItem::Const(c) = it
                        && c.ident == "FORMULAS"
                    {
                        c.expr = syn::parse_quote!(FORMULAS_ELIDED_IN_THIS_SNAPSHOT);
                    }
                }
            }
            _ => {}
        }
    }
    prettyplease::unparse(&file)
}

/// The expansion of `__builtin_sequences!()`, what the last line of
/// `core/src/lib.rs` compiles in, reduced to what is particular to it:
/// the twelve structs keep their declarations (their formula rustdoc taken
/// out), while their `impl Sequence` and `impl BatchSequence` blocks, the
/// same code as `hip_zxy.snap` shows for one sequence, are left out; the
/// `SequenceKind` enum and its dispatch are shown whole, docs included;
/// `FORMULA_PAGE` (`docs/FORMULAS.md` byte for byte) is elided.
fn builtin_expansion() -> String {
    let ts = crate::expand::builtin().expect("derives");
    let mut file: syn::File = syn::parse2(ts).expect("generated code parses");
    let mut sequence_impls = 0;
    file.items.retain_mut(|item| match item {
        syn::Item::Struct(s) => {
            strip_docs(&mut s.attrs);
            true
        }
        syn::Item::Impl(i) if i.trait_.is_some() => {
            sequence_impls += 1;
            false
        }
        syn::Item::Const(c) => {
            assert_eq!(c.ident, "FORMULA_PAGE");
            c.expr = syn::parse_quote!(FORMULA_PAGE_ELIDED_IN_THIS_SNAPSHOT);
            true
        }
        _ => true,
    });
    assert_eq!(sequence_impls, 24, "two trait impls per built-in sequence");
    prettyplease::unparse(&file)
}

#[test]
fn expansion_of_a_cardan_and_an_euler_sequence() {
    in_snapshots(|| {
        insta::assert_snapshot!(
            "hip_zxy",
            expansion("pub struct Hip = ZXY(flexion, adduction, internal_rotation);")
        );
        insta::assert_snapshot!("shoulder_yxy", expansion("pub struct Shoulder = yxy;"));
    });
}

#[test]
fn expansion_of_the_builtin_sequences() {
    in_snapshots(|| insta::assert_snapshot!("builtin", builtin_expansion()));
}

#[test]
fn no_orphan_snapshots() {
    assert_no_orphans(&["builtin", "hip_zxy", "shoulder_yxy"]);
}

/// The rustdoc of the type a `sequence!` defines, as its doc attributes
/// hold it, one attribute a line.
fn type_doc(input: &str, ident: &str) -> String {
    let def: crate::input::SequenceDef = syn::parse_str(input).expect("valid input");
    let file: syn::File = syn::parse2(crate::expand::sequence(&def).expect("derives")).unwrap();
    let s = file
        .items
        .iter()
        .find_map(|i| match i {
            syn::Item::Struct(s) if s.ident == ident => Some(s),
            _ => None,
        })
        .expect("the type");
    s.attrs
        .iter()
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) if nv.path.is_ident("doc") => match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(l),
                    ..
                }) => Some(l.value()),
                _ => None,
            },
            _ => None,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn long_angle_names_fit_the_page_in_one_notation() {
    let doc = type_doc(
        "pub struct Thoracohumeral = YXY(plane_of_elevation, elevation, axial_rotation);",
        "Thoracohumeral",
    );
    // The formula blocks (```text) and the Rust examples (```).
    let (mut formulas, mut rust) = (Vec::new(), Vec::new());
    let mut inside = None;
    for l in doc.lines() {
        match (inside, l) {
            (None, "```text") => inside = Some(true),
            (None, "```") => inside = Some(false),
            (Some(_), "```") => inside = None,
            (Some(true), l) => formulas.push(l),
            (Some(false), l) => rust.push(l),
            _ => {}
        }
    }
    assert!(formulas.len() > 100, "{} formula lines", formulas.len());
    for l in &formulas {
        assert!(
            l.chars().count() <= 80,
            "{} columns: {l}",
            l.chars().count()
        );
        // One notation: the user's names in the display notation, no
        // standard ASCII names or SymPy syntax.
        for machine in ["phi", "theta", "psi", "sin(", "cos(", "*", "omega"] {
            assert!(!l.contains(machine), "{machine:?} in {l}");
        }
    }
    // YXY frame intrinsic: t22 = cos(elevation) (Rx alone), listed.
    assert!(formulas.contains(&"t22 = c(elevation)"));
    // Parts laid out for the width have no TeX twin, which would run off
    // the page.
    assert!(!doc.contains("rotseq-tex"));
    assert!(doc.contains("`elevation` in [0, π]"));
    // The Rust examples fit too (the named-angles assert is split); lines
    // starting with `# ` are hidden on the page.
    assert!(rust.len() > 10, "{} Rust lines", rust.len());
    for l in rust.into_iter().filter(|l| !l.starts_with("# ")) {
        assert!(
            l.chars().count() <= 80,
            "{} columns: {l}",
            l.chars().count()
        );
    }
}

#[test]
fn standard_names_are_greek_on_the_page_and_ascii_where_machines_read() {
    let doc = type_doc("pub struct Hip = ZXY;", "Hip");
    assert!(doc.contains("φ (a1) about Z, then θ (a2) about X, then ψ (a3) about Y."));
    assert!(doc.contains("they are spelled `phi`, `theta`, `psi`"));
    // ZXY frame intrinsic, T = Ry(ψ) Rx(θ) Rz(φ): t23 = sin θ.
    assert!(doc.contains("`T = Ry(ψ) Rx(θ) Rz(φ)`"));
    assert!(doc.contains("θ = atan2(t23, hypot("), "{doc}");
    // Every plain part has its TeX twin.
    assert_eq!(doc.matches("<div class=\"rotseq-plain\">").count(), 16);
    assert_eq!(doc.matches("<div class=\"rotseq-tex\" hidden>").count(), 16);
}
