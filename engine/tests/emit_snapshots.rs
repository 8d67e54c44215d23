//! Snapshots of the emitted code, one Cardan (XYZ) and one Euler (ZXZ) sequence in all four forms, per language; the TypeScript declarations and the checked variants of XYZ.
//!
//! They live under `snapshots/emit/`; whether the code is right is checked
//! by compiling and running it (cli/tests/emit_c.rs,
//! scripts/check_emit_numpy.py, scripts/check_emit_octave.py,
//! scripts/ci/check_emit_js.sh); these
//! snapshots make every change to its text a reviewed one.

use rotseq_engine::emit::{Function, Options, Plan, c, js, matlab, numpy};
use rotseq_engine::{Form, Sequence};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../snapshots/emit");
const VERSION: &str = env!("CARGO_PKG_VERSION");

fn plans(seq: &str) -> Vec<Plan> {
    Plan::select(&[Sequence::parse(seq).unwrap()], &Form::ALL).expect("derives")
}

#[test]
fn emitted_code() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(DIR);
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| {
        for seq in ["XYZ", "ZXZ"] {
            let p = plans(seq);
            insta::assert_snapshot!(format!("c_{seq}"), c::header(&p, VERSION));
            insta::assert_snapshot!(format!("numpy_{seq}"), numpy::module(&p, VERSION));
            let files: String = matlab::files(&p, VERSION)
                .into_iter()
                .map(|(name, text)| format!("==> {name} <==\n{text}\n"))
                .collect();
            insta::assert_snapshot!(format!("matlab_{seq}"), files);
            insta::assert_snapshot!(format!("js_{seq}"), js::module(&p, VERSION));
        }
        let p = plans("XYZ");
        insta::assert_snapshot!(
            "dts_XYZ",
            js::declarations(&p, VERSION, &Options::default())
        );
        // The checked variants, decompose alone, in every language.
        let opts = Options {
            functions: vec![Function::Decompose],
            checked: true,
            ..Options::default()
        };
        let mut all = c::header_with(&p, VERSION, &opts);
        all.push_str(&numpy::module_with(&p, VERSION, &opts));
        for (name, text) in matlab::files_with(&p, VERSION, &opts) {
            all.push_str(&format!("==> {name} <==\n{text}\n"));
        }
        all.push_str(&js::module_with(&p, VERSION, &opts));
        insta::assert_snapshot!("checked_XYZ", all);
    });
    let mut found: Vec<String> = std::fs::read_dir(DIR)
        .expect("snapshot folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".snap"))
        .collect();
    found.sort();
    let mut want: Vec<String> = ["c", "numpy", "matlab", "js"]
        .iter()
        .flat_map(|l| ["XYZ", "ZXZ"].map(|s| format!("{l}_{s}.snap")))
        .chain(["dts_XYZ.snap".into(), "checked_XYZ.snap".into()])
        .collect();
    want.sort();
    assert_eq!(found, want, "snapshots/emit holds files no test writes");
}
