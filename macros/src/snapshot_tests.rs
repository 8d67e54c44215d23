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

#[test]
fn every_derivation() {
    let names = Names::standard();
    in_snapshots("derivation", || {
        for d in Derivation::all().expect("all 48 derive") {
            let name = format!("{}_{}", d.sequence, d.form.snake());
            insta::assert_snapshot!(name, pretty::derivation(&d, &names));
        }
    });
}
