//! One rule, one text: the axis rule in the macro's compile errors and in the run-time parse error.
//!
//! `rotseq-engine` exports the rule as `AXIS_RULE`; the `sequence!` parser
//! quotes it (its compile errors are pinned by the trybuild cases in
//! `tests/ui`), and `rotseq::ParseSequenceError` states the same rule in
//! its own words. These tests fail when one of them drifts.

use rotseq::SequenceKind;
use rotseq_engine::AXIS_RULE;

/// Inputs that break the rule in each way: repeated neighbours, too few or
/// too many axes, a letter that is not an axis.
const BAD: [&str; 6] = ["XXY", "xyy", "XY", "XYZX", "XYW", "123"];

#[test]
fn run_time_parse_error_states_the_engines_rule() {
    for s in BAD {
        let e = s.parse::<SequenceKind>().unwrap_err().to_string();
        assert!(e.ends_with(AXIS_RULE), "`{s}`: {e}");
    }
}

#[test]
fn engine_parse_error_states_the_rule() {
    for s in BAD {
        let e = rotseq_engine::Sequence::parse(s).unwrap_err().to_string();
        assert!(e.ends_with(AXIS_RULE), "`{s}`: {e}");
    }
}

/// Every compile-fail case about the axes prints the rule: the `.stderr`
/// files are what `sequence!` reports (trybuild checks them in `ui.rs`).
#[test]
fn macro_compile_errors_state_the_same_rule() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/ui");
    for case in [
        "repeated_neighbours",
        "two_axes",
        "four_axes",
        "unknown_letter",
        "not_axes",
        "two_problems",
    ] {
        let stderr = std::fs::read_to_string(format!("{dir}/{case}.stderr"))
            .unwrap_or_else(|e| panic!("{case}.stderr: {e}"));
        let first = stderr.lines().next().unwrap_or_default();
        assert!(
            first.starts_with("error: ") && first.ends_with(AXIS_RULE),
            "{case}: {first}"
        );
    }
}
