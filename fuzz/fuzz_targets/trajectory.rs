//! Fuzzes the C3D, CSV and TRC trajectory readers (`rotseq_mocap::markers`)
//! on arbitrary bytes, named `.c3d`, `.csv`, `.trc` or without an extension
//! (so the content detection is fuzzed too): nothing panics; a read trial
//! has one entry per row in every column and only finite positions; a
//! refusal is one line of at most 400 characters with no control
//! characters. Run with `-malloc_limit_mb` (fuzz/run.sh does) so an
//! allocation sized from a lying header is a crash.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rotseq_mocap::markers::{MarkerError, load_bytes};
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Some((&selector, bytes)) = data.split_first() else {
        return;
    };
    // Bit 3 names the bytes `.trc`; the other selectors keep the names
    // fuzz/run.sh's seeds were made for.
    let name = if selector & 8 != 0 {
        "f.trc"
    } else {
        ["f.c3d", "f.csv", "f"][usize::from(selector % 3)]
    };
    // Labels of the c3d.org sample and of tests/data/arm-at-rest.csv.
    let wanted: Vec<String> = if selector & 4 == 0 {
        ["RFEO", "RFEA", "LASI"].map(String::from).to_vec()
    } else {
        ["THXO", "HUMX"].map(String::from).to_vec()
    };
    match load_bytes(Path::new(name), bytes, &wanted, Some(100.0)) {
        Ok(t) => check(&t),
        Err(e) => {
            if let MarkerError::Truncated { partial, .. } | MarkerError::CsvCut { partial, .. } = &e
            {
                check(partial);
            }
            let msg = e.to_string();
            assert!(!msg.is_empty());
            assert!(msg.chars().count() <= 400, "{} chars: {msg}", msg.len());
            assert!(!msg.chars().any(char::is_control), "{msg:?}");
        }
    }
});

fn check(t: &rotseq_mocap::Trial) {
    let n = t.frames.len();
    assert_eq!(t.times.len(), n);
    for p in &t.points {
        assert_eq!(p.len(), n);
        for v in p.iter().flatten() {
            assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
        }
    }
    for x in t.times.iter().flatten() {
        assert!(x.is_finite());
    }
}
