//! The command-line rows of the bad-input catalogue (docs/BAD_INPUT.md)
//! that cli.rs does not already cover: header rows, trailing separators,
//! a 10 MB line without --skip-invalid, decompose without a final
//! newline, non-rotations and extreme values on the command line, the
//! default tolerance against orthonormality 1e-6, 1e-9, 1e-12, and a real
//! `| head -1` pipeline.

use std::process::Command;

mod common;

use common::{BIN, run};

fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).unwrap()
}

const IDENTITY_OUT: &str = "0,0,0,none\n";

#[test]
fn header_row_without_hash_is_an_error_or_skipped() {
    let input = b"t11,t12,t13,t21,t22,t23,t31,t32,t33\n1 0 0 0 1 0 0 0 1\n";
    let o = run(&["decompose", "XYZ"], input);
    assert_eq!(o.status.code(), Some(1));
    assert!(o.stdout.is_empty());
    assert_eq!(
        text(&o.stderr),
        "error: line 1: field 1 is not a number: `t11`\n"
    );
    let o = run(&["decompose", "XYZ", "--skip-invalid"], input);
    assert!(o.status.success());
    assert_eq!(text(&o.stdout), IDENTITY_OUT);
    assert_eq!(
        text(&o.stderr),
        "skipped: line 1: field 1 is not a number: `t11`\n1 line(s) skipped\n"
    );
    // The same header as a comment is skipped silently.
    let o = run(
        &["decompose", "XYZ"],
        b"# t11,t12,t13,t21,t22,t23,t31,t32,t33\n1 0 0 0 1 0 0 0 1\n",
    );
    assert!(o.status.success());
    assert_eq!(text(&o.stdout), IDENTITY_OUT);
}

#[test]
fn trailing_separators() {
    // Trailing whitespace and one trailing comma: accepted.
    for ok in [
        &b"1 0 0 0 1 0 0 0 1 \t \n"[..],
        b"1,0,0,0,1,0,0,0,1,\n",
        b"1,0,0,0,1,0,0,0,1, \t\r\n",
    ] {
        let o = run(&["decompose", "XYZ"], ok);
        assert!(o.status.success(), "{ok:?}: {}", text(&o.stderr));
        assert_eq!(text(&o.stdout), IDENTITY_OUT);
    }
    // Two trailing commas make an empty tenth field.
    let o = run(&["decompose", "XYZ"], b"1,0,0,0,1,0,0,0,1,,\n");
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        text(&o.stderr),
        "error: line 1: field 10 is empty (a leading comma or two commas in a row)\n"
    );
    // A trailing semicolon is not a separator.
    let o = run(&["decompose", "XYZ"], b"1 0 0 0 1 0 0 0 1;\n");
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).starts_with("error: line 1: field 9 is not a number: `1;`"));
}

#[test]
fn ten_megabyte_line_stops_with_an_error() {
    let mut input = b"1 0 0 0 1 0 0 0 1\n".to_vec();
    input.extend(std::iter::repeat_n(b'0', 10 * 1024 * 1024));
    input.extend(b"\n1 0 0 0 1 0 0 0 1\n");
    let o = run(&["decompose", "XYZ"], &input);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(text(&o.stdout), IDENTITY_OUT);
    assert_eq!(
        text(&o.stderr),
        "error: line 2: line is longer than 1048576 bytes\n"
    );
}

#[test]
fn decompose_last_line_without_newline_and_crlf() {
    let o = run(
        &["decompose", "XYZ"],
        b"1 0 0 0 1 0 0 0 1\r\n1 0 0 0 1 0 0 0 1",
    );
    assert!(o.status.success());
    assert_eq!(text(&o.stdout), IDENTITY_OUT.repeat(2));
    // A lone `\r` (old Mac line ending) is whitespace, not a line break.
    let o = run(
        &["decompose", "XYZ"],
        b"1 0 0 0 1 0 0 0 1\r1 0 0 0 1 0 0 0 1\n",
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        text(&o.stderr),
        "error: line 1: found 18 fields, expected 9\n"
    );
}

#[test]
fn non_rotations_and_extreme_values() {
    let cases: &[(&[u8], &str)] = &[
        (
            b"0 0 0 0 0 0 0 0 0\n",
            "error: line 1: not a rotation: rows are orthonormal only to 1.000e0",
        ),
        (
            b"1 0.01 0 0 1 0 0 0 1\n",
            "error: line 1: not a rotation: rows are orthonormal only to 1.000e-2",
        ),
        (
            b"1 0 0 0 1 0 0 0 -1\n",
            "error: line 1: not a rotation: the determinant is -1 (negative: a reflection)",
        ),
        (
            b"1e308 0 0 0 1e308 0 0 0 1e308\n",
            "error: line 1: not a rotation: rows are orthonormal only to inf",
        ),
        (
            b"1 0 0 0 1 0 0 0 1e309\n",
            "error: line 1: field 9 is not finite: `1e309` parses as inf",
        ),
    ];
    for (input, want) in cases {
        let o = run(&["decompose", "ZYZ"], input);
        assert_eq!(o.status.code(), Some(1), "{input:?}");
        assert!(o.stdout.is_empty());
        assert!(
            text(&o.stderr).starts_with(want),
            "{input:?}: {}",
            text(&o.stderr)
        );
    }
    // Subnormal noise on a rotation is accepted.
    let o = run(&["decompose", "XYZ"], b"1 5e-324 0 -5e-324 1 0 0 0 1\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    // Huge and subnormal angles compose to finite rotations.
    let o = run(&["compose", "XYZ"], b"1e300 -1e300 5e-324\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    for v in text(&o.stdout).trim_end().split(',') {
        assert!(v.parse::<f64>().unwrap().abs() <= 1.0, "{v}");
    }
}

/// The identity scaled so that max |M M^T - I| is about `delta`.
fn off_by(delta: f64) -> String {
    let k = (1.0 + delta).sqrt();
    format!("{k} 0 0 0 {k} 0 0 0 {k}\n")
}

#[test]
fn default_tolerance_against_near_orthonormal_input() {
    for (delta, ok) in [(1e-12, true), (1e-9, true), (0.9e-6, true), (1.1e-6, false)] {
        let o = run(&["decompose", "XYZ"], off_by(delta).as_bytes());
        assert_eq!(o.status.success(), ok, "{delta}: {}", text(&o.stderr));
        if !ok {
            assert!(
                text(&o.stderr).contains("tolerance 1.0e-6"),
                "{}",
                text(&o.stderr)
            );
        }
    }
    // --tolerance moves the line both ways.
    let o = run(
        &["decompose", "XYZ", "--tolerance", "1e-12"],
        off_by(1e-9).as_bytes(),
    );
    assert_eq!(o.status.code(), Some(1));
    let o = run(
        &["decompose", "XYZ", "--tolerance", "1e-5"],
        off_by(1e-6 * 5.0).as_bytes(),
    );
    assert!(o.status.success());
}

#[test]
fn closed_stdout_in_a_shell_pipeline_exits_quietly() {
    let dir = std::env::temp_dir().join(format!("rotseq-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.txt");
    std::fs::write(&big, "1 0 0 0 1 0 0 0 1\n".repeat(200_000)).unwrap();
    // bash reports the exit status of each side of the pipe.
    let script = format!(
        "'{BIN}' decompose XYZ < '{}' 2> '{}' | head -1; echo \"status=${{PIPESTATUS[0]}}\"",
        big.display(),
        dir.join("err.txt").display()
    );
    let o = Command::new("bash")
        .arg("-c")
        .arg(&script)
        .output()
        .expect("bash");
    let out = text(&o.stdout);
    assert_eq!(out, format!("{IDENTITY_OUT}status=0\n"), "{out}");
    let err = std::fs::read_to_string(dir.join("err.txt")).unwrap();
    assert_eq!(err, "", "stderr of rotseq: {err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Compose's bad-input rows: a NaN or infinite angle is refused with the
/// field named; a huge finite angle (beyond the polynomial sin/cos's
/// range, where libm takes over) still gives a rotation.
#[test]
fn compose_refuses_non_finite_angles_and_takes_huge_ones() {
    for (input, want) in [
        (
            &b"nan 0 0\n"[..],
            "error: line 1: field 1 is not finite: `nan`",
        ),
        (b"0 inf 0\n", "error: line 1: field 2 is not finite: `inf`"),
        (
            b"0 0 1e309\n",
            "error: line 1: field 3 is not finite: `1e309`",
        ),
    ] {
        let o = run(&["compose", "ZXY"], input);
        assert_eq!(o.status.code(), Some(1), "{input:?}");
        assert!(o.stdout.is_empty());
        assert!(text(&o.stderr).starts_with(want), "{}", text(&o.stderr));
    }
    let o = run(&["compose", "ZXY"], b"1e300 -1e200 70000.5\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let m: Vec<f64> = text(&o.stdout)
        .trim_end()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(m.len(), 9);
    // Rows orthonormal to a few eps: a rotation, whatever the angles.
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| m[3 * i + k] * m[3 * j + k]).sum();
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((dot - want).abs() < 1e-15, "row {i}.{j}: {dot}");
        }
    }
}
