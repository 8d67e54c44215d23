//! Snapshots of every derivation (12 sequences x 4 forms) in the readable
//! layout, and of the macro expansion. They live in the workspace's one
//! `snapshots/` tree.

use crate::render::{Names, pretty};
use crate::solve::Derivation;

/// Runs `f` with insta bound to `snapshots/<area>`.
pub(crate) fn in_snapshots(area: &str, f: impl FnOnce()) {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(format!(
        "{}/../snapshots/{area}",
        env!("CARGO_MANIFEST_DIR")
    ));
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(f);
}

/// Snapshot files no test writes any more fail here, so the tree holds
/// only reviewed, referenced snapshots (what `cargo insta test
/// --unreferenced=reject` would check, without the extra tool).
fn assert_no_orphans(area: &str, expected: &[String]) {
    let dir = format!("{}/../snapshots/{area}", env!("CARGO_MANIFEST_DIR"));
    let mut found: Vec<String> = std::fs::read_dir(&dir)
        .expect("snapshot folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".snap"))
        .collect();
    found.sort();
    let mut want: Vec<String> = expected.iter().map(|n| format!("{n}.snap")).collect();
    want.sort();
    assert_eq!(found, want, "snapshots/{area} holds files no test writes");
}

#[test]
fn every_derivation() {
    let names = Names::standard();
    in_snapshots("derivation", || {
        for d in Derivation::all().expect("all 48 derive") {
            let name = format!("{}_{}", d.sequence, d.form.snake());
            insta::assert_snapshot!(name, pretty::derivation(&d, &names));
        }
    });
    let names: Vec<String> = Derivation::all()
        .expect("all 48 derive")
        .iter()
        .map(|d| format!("{}_{}", d.sequence, d.form.snake()))
        .collect();
    assert_no_orphans("derivation", &names);
}

/// The expansion of `sequence!` with the doc attributes taken out (the
/// formula documentation is checked through `docs/FORMULAS.md`), so the
/// snapshot shows the generated code itself.
fn expansion(input: &str) -> String {
    let def: crate::input::SequenceDef = syn::parse_str(input).expect("valid input");
    let ts = crate::expand::sequence(&def).expect("derives");
    let mut file: syn::File = syn::parse2(ts).expect("generated code parses");
    let strip = |attrs: &mut Vec<syn::Attribute>| attrs.retain(|a| !a.path().is_ident("doc"));
    for item in &mut file.items {
        match item {
            syn::Item::Struct(s) => {
                strip(&mut s.attrs);
                for f in &mut s.fields {
                    strip(&mut f.attrs);
                }
            }
            syn::Item::Impl(i) => {
                for it in &mut i.items {
                    if let syn::ImplItem::Fn(f) = it {
                        strip(&mut f.attrs);
                    }
                    if let syn::ImplItem::Const(c) = it {
                        if c.ident == "FORMULAS" {
                            c.expr = syn::parse_quote!(FORMULAS_ELIDED_IN_THIS_SNAPSHOT);
                        }
                    }
                }
            }
            _ => {}
        }
    }
    prettyplease::unparse(&file)
}

#[test]
fn expansion_of_a_cardan_and_an_euler_sequence() {
    in_snapshots("expand", || {
        insta::assert_snapshot!(
            "hip_zxy",
            expansion("pub struct Hip = ZXY(flexion, adduction, internal_rotation);")
        );
        insta::assert_snapshot!("shoulder_yxy", expansion("pub struct Shoulder = yxy;"));
    });
    assert_no_orphans("expand", &["hip_zxy".into(), "shoulder_yxy".into()]);
}
