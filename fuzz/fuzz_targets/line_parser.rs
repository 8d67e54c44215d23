//! Fuzzes rotseq-text's line parser and the CLI's whole streaming loop on
//! arbitrary bytes: nothing may panic, every parsed value is finite, the loop's
//! output has one line per accepted record, and an invalid line is
//! reported with its number.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::io::Cursor;

use rotseq_text::parse;

// The streaming loop is the CLI's (a binary crate, and the loop is about
// rotations, so not in rotseq-text): compiled into the fuzz target as it is.
#[path = "../../cli/src/stream.rs"]
#[allow(dead_code)]
mod stream;

fuzz_target!(|data: &[u8]| {
    // The parser on its own, for both record widths.
    if !parse::is_skippable(data) {
        if let Ok(v) = parse::parse_numbers::<3>(data) {
            assert!(v.iter().all(|x| x.is_finite()));
        }
        if let Ok(v) = parse::parse_numbers::<9>(data) {
            assert!(v.iter().all(|x| x.is_finite()));
        }
    }
    // The loop, with a small line limit so the too-long path is reached.
    for skip in [false, true] {
        let options = stream::Options {
            skip_invalid: skip,
            max_line_bytes: 64,
            source: None,
        };
        let conversion = stream::Conversion {
            kind: rotseq::SequenceKind::Zxz,
            form: rotseq::Form::VectorExtrinsic,
            degrees: skip,
        };
        let (mut out, mut err) = (Vec::new(), Vec::new());
        let o = stream::Decomposer::new(conversion, 1e-6, false).run(
            Cursor::new(data),
            &mut out,
            &mut err,
            options,
        );
        check(o, &out, &err, skip, 4);
        let (mut out, mut err) = (Vec::new(), Vec::new());
        let o = stream::compose(conversion, Cursor::new(data), &mut out, &mut err, options);
        check(o, &out, &err, skip, 9);
    }
});

fn check(o: stream::Outcome, out: &[u8], err: &[u8], skip: bool, fields: usize) {
    let out = std::str::from_utf8(out).expect("output is UTF-8");
    for line in out.lines() {
        assert_eq!(line.split(',').count(), fields, "{line}");
        for f in line.split(',').take(fields.min(9)) {
            if let Ok(x) = f.parse::<f64>() {
                assert!(x.is_finite(), "{line}");
            }
        }
    }
    let err = std::str::from_utf8(err).expect("diagnostics are UTF-8");
    match o {
        stream::Outcome::Finished => assert!(skip || err.is_empty(), "{err}"),
        stream::Outcome::Invalid => {
            assert!(!skip);
            assert!(err.starts_with("error: line "), "{err}");
            assert_eq!(err.lines().count(), 1, "{err}");
        }
        other => panic!("in-memory I/O cannot fail: {other:?}"),
    }
}
