//! Snapshots of every derivation (12 sequences x 4 forms) in the readable layout.
//!
//! They live in the workspace's one `snapshots/` tree, under
//! `snapshots/derivation/`; the macro expansions are snapshotted by
//! `rotseq-macros` under `snapshots/expand/`.

use rotseq_engine::render::{Names, pretty};
use rotseq_engine::{Derivation, Form, Sequence};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../snapshots/derivation");
const RATES_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../snapshots/rates");

/// Snapshot files no test writes any more fail here, so the tree holds
/// only reviewed, referenced snapshots (what `cargo insta test
/// --unreferenced=reject` would check, without the extra tool).
fn assert_no_orphans(dir: &str, expected: &[String]) {
    let mut found: Vec<String> = std::fs::read_dir(dir)
        .expect("snapshot folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".snap"))
        .collect();
    found.sort();
    let mut want: Vec<String> = expected.iter().map(|n| format!("{n}.snap")).collect();
    want.sort();
    assert_eq!(found, want, "{dir} holds files no test writes");
}

#[test]
fn every_derivation() {
    let names = Names::standard();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(DIR);
    settings.set_prepend_module_to_snapshot(false);
    let all = Derivation::all().expect("all 48 derive");
    settings.bind(|| {
        for d in all.iter().cloned() {
            let name = format!("{}_{}", d.sequence, d.form.snake());
            insta::assert_snapshot!(name, pretty::derivation(&d, &names));
        }
    });
    let names: Vec<String> = all
        .iter()
        .map(|d| format!("{}_{}", d.sequence, d.form.snake()))
        .collect();
    assert_no_orphans(DIR, &names);
}

/// The rate formulas of a few forms, one of each kind: Cardan and Euler,
/// frame and vector, intrinsic and extrinsic.
#[test]
fn rates_of_a_few_forms() {
    let names = Names::standard();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(RATES_DIR);
    settings.set_prepend_module_to_snapshot(false);
    let picks = [
        ("XYZ", Form::FrameIntrinsic),
        ("ZXY", Form::FrameIntrinsic),
        ("YXY", Form::FrameIntrinsic),
        ("ZYX", Form::VectorExtrinsic),
        ("ZXZ", Form::VectorIntrinsic),
        ("XZY", Form::FrameExtrinsic),
    ];
    let mut written = Vec::new();
    settings.bind(|| {
        for (s, f) in picks {
            let d = Derivation::new(Sequence::parse(s).unwrap(), f).expect("derives");
            let name = format!("{}_{}", d.sequence, d.form.snake());
            insta::assert_snapshot!(name.clone(), pretty::rates(&d, &names));
            written.push(name);
        }
    });
    assert_no_orphans(RATES_DIR, &written);
}
