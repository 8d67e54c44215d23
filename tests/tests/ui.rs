//! Compile-fail tests of `rotseq::sequence!`: each malformed invocation
//! gives one clear error at the offending token (`tests/ui/*.rs` with the
//! expected `*.stderr` beside it).

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*.rs");
}
