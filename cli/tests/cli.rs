//! End-to-end tests of the `rotseq` binary: formulas, compose, decompose,
//! input format, errors, exit codes and a closed stdout.

use rotseq::{FORMULA_PAGE, Form, SequenceKind};
use std::io::{BufRead, BufReader, Write};
use std::process::Output;
use std::thread;

mod common;

use common::{form_flags, run, spawn, stderr, stdout};

/// Parses `a1,a2,a3,LOCK`.
fn decomposed(line: &str) -> ([f64; 3], String) {
    let f: Vec<&str> = line.split(',').collect();
    assert_eq!(f.len(), 4, "{line}");
    let a = [0, 1, 2].map(|i| f[i].parse::<f64>().unwrap_or_else(|_| panic!("{line}")));
    (a, f[3].to_string())
}

// ---------------------------------------------------------------- formula

#[test]
fn formula_text_xyz_has_the_14_line_shape() {
    let o = run(&["formula", "XYZ"], b"");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.ends_with('\n') && !text.ends_with("\n\n"));
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 14, "{text}");
    let mut k = 0;
    for i in 1..=3 {
        for j in 1..=3 {
            let want = format!("t{i}{j} = ");
            assert!(lines[k].starts_with(&want), "line {k}: {}", lines[k]);
            k += 1;
        }
    }
    assert!(lines[9].starts_with("theta = "));
    assert!(lines[10].starts_with("psi = "));
    assert!(lines[11].starts_with("phi = "));
    assert!(lines[12].starts_with("lock theta = pi/2: "));
    assert!(lines[13].starts_with("lock theta = -pi/2: "));
    // Exactly the library's string.
    let want = SequenceKind::Xyz
        .formulas()
        .get(Form::FrameIntrinsic, rotseq::FormulaFormat::Text);
    assert_eq!(text, want);
}

#[test]
fn formula_lowercase_euler_locks_at_0_and_pi() {
    let o = run(&["formula", "yxy"], b"");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 14, "{text}");
    assert!(lines[12].starts_with("lock theta = 0: "), "{}", lines[12]);
    assert!(lines[13].starts_with("lock theta = pi: "), "{}", lines[13]);
}

#[test]
fn formula_every_form_and_format_is_the_library_string() {
    use rotseq::FormulaFormat as F;
    for (kind, seq) in [(SequenceKind::Zxy, "zXy"), (SequenceKind::Zyz, "ZYZ")] {
        for form in Form::ALL {
            for (fmt, args) in [
                (F::Text, vec![]),
                (F::Text, vec!["--format", "text"]),
                (F::LatexShorthand, vec!["--format", "latex"]),
                (
                    F::LatexShorthand,
                    vec!["--format", "latex", "--latex-style", "shorthand"],
                ),
                (
                    F::LatexTrig,
                    vec!["--format", "latex", "--latex-style", "trig"],
                ),
                (F::Markdown, vec!["--format", "markdown"]),
            ] {
                let mut a = vec!["formula", seq];
                a.extend(form_flags(form));
                a.extend(args);
                let o = run(&a, b"");
                assert!(o.status.success(), "{a:?}: {}", stderr(&o));
                assert_eq!(stdout(&o), kind.formulas().get(form, fmt), "{a:?}");
            }
        }
    }
}

#[test]
fn formula_rates_every_form_and_format_is_the_library_string() {
    use rotseq::FormulaFormat as F;
    for (kind, seq) in [(SequenceKind::Xyz, "xyz"), (SequenceKind::Yxy, "YXY")] {
        for form in Form::ALL {
            for (fmt, args) in [
                (F::Text, vec![]),
                (F::LatexShorthand, vec!["--format", "latex"]),
                (
                    F::LatexTrig,
                    vec!["--format", "latex", "--latex-style", "trig"],
                ),
                (F::Markdown, vec!["--format", "markdown"]),
            ] {
                let mut a = vec!["formula", seq, "--rates"];
                a.extend(form_flags(form));
                a.extend(args);
                let o = run(&a, b"");
                assert!(o.status.success(), "{a:?}: {}", stderr(&o));
                assert_eq!(stdout(&o), kind.formulas().get_rates(form, fmt), "{a:?}");
            }
        }
    }
    // The text contract: 12 lines in a fixed order, then the singular line.
    let o = run(
        &["formula", "YXY", "--rates", "--vector", "--extrinsic"],
        b"",
    );
    let text = stdout(&o);
    let heads: Vec<&str> = text
        .lines()
        .map(|l| l.split(" = ").next().unwrap())
        .collect();
    assert_eq!(heads.len(), 13);
    assert_eq!(heads[0], "omega_moving_x");
    assert_eq!(heads[5], "omega_fixed_z");
    assert_eq!(&heads[6..9], ["dphi", "dtheta", "dpsi"]);
    assert_eq!(heads[11], "alpha_moving_z");
    assert_eq!(text.lines().last(), Some("singular when sin(theta) = 0"));
}

#[test]
fn formula_rates_is_for_one_sequence() {
    let o = run(&["formula", "--all", "--rates"], b"");
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
}

#[test]
fn formula_all_markdown_is_the_formula_page() {
    let o = run(&["formula", "--all", "--format", "markdown"], b"");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(o.stdout, FORMULA_PAGE.as_bytes());
}

#[test]
fn formula_all_text_and_latex() {
    let o = run(&["formula", "--all"], b"");
    assert!(o.status.success());
    let text = stdout(&o);
    let headers: Vec<&str> = text.lines().filter(|l| l.starts_with("# ")).collect();
    assert_eq!(headers.len(), 48);
    assert_eq!(headers[0], "# XYZ frame-intrinsic");
    assert_eq!(headers[47], "# ZYZ vector-extrinsic");
    // 48 blocks of 14 lines, a header each, 47 blank separators.
    assert_eq!(text.lines().count(), 48 * 15 + 47);

    let o = run(
        &[
            "formula",
            "--all",
            "--format",
            "latex",
            "--latex-style",
            "trig",
        ],
        b"",
    );
    assert!(o.status.success());
    let tex = stdout(&o);
    assert_eq!(tex.lines().filter(|l| l.starts_with("% ")).count(), 48);
    assert!(tex.contains("\\cos"));
}

#[test]
fn formula_needs_exactly_one_of_seq_and_all() {
    for args in [
        vec!["formula"],
        vec!["formula", "XYZ", "--all"],
        vec!["formula", "--all", "--vector"],
    ] {
        let o = run(&args, b"");
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(o.stdout.is_empty());
    }
}

#[test]
fn bad_sequence_is_one_stderr_line_and_exit_2() {
    for seq in ["XXY", "XY", "XYW", "XYZX", "xyzx", ""] {
        for cmd in ["formula", "compose", "decompose"] {
            let o = run(&[cmd, seq], b"0 0 0\n");
            assert_eq!(o.status.code(), Some(2), "{cmd} {seq:?}");
            assert!(o.stdout.is_empty(), "{cmd} {seq:?}");
            let err = stderr(&o);
            assert_eq!(err.lines().count(), 1, "{cmd} {seq:?}: {err}");
            assert!(err.ends_with('\n'));
            assert!(err.starts_with("error: "), "{err}");
            assert!(err.contains("expected three axes"), "{err}");
            let want = seq.parse::<SequenceKind>().unwrap_err();
            assert_eq!(err, format!("error: {want}\n"));
        }
    }
}

// ------------------------------------------------------- compose/decompose

#[test]
fn compose_then_decompose_round_trips() {
    let radians = [[0.3, 1.2, -0.4], [-2.5, 0.7, 3.0], [1.0, 0.2, -1.4]];
    let degrees = [
        [17.0, 63.0, -128.0],
        [-170.0, 10.0, 45.0],
        [90.0, 30.5, 179.0],
    ];
    for kind in SequenceKind::ALL {
        for form in Form::ALL {
            for (unit, angles) in [(None, radians), (Some("--degrees"), degrees)] {
                let mut args = vec![kind.name()];
                args.extend(form_flags(form));
                args.extend(unit);
                let input: String = angles
                    .iter()
                    .map(|a| format!("{} {} {}\n", a[0], a[1], a[2]))
                    .collect();
                let c = run(&[&["compose"], &args[..]].concat(), input.as_bytes());
                assert!(c.status.success(), "{args:?}: {}", stderr(&c));
                let matrices = stdout(&c);
                assert_eq!(matrices.lines().count(), angles.len());
                for line in matrices.lines() {
                    assert_eq!(line.split(',').count(), 9, "{line}");
                }
                let d = run(&[&["decompose"], &args[..]].concat(), matrices.as_bytes());
                assert!(d.status.success(), "{args:?}: {}", stderr(&d));
                assert_eq!(stderr(&d), "");
                let out = stdout(&d);
                assert_eq!(out.lines().count(), angles.len());
                for (line, want) in out.lines().zip(angles) {
                    let (got, lock) = decomposed(line);
                    assert_eq!(lock, "none", "{args:?} {line}");
                    for i in 0..3 {
                        assert!(
                            (got[i] - want[i]).abs() < 1e-12,
                            "{args:?}: {line} vs {want:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn compose_output_is_exact_display() {
    let o = run(&["compose", "XYZ"], b"0 0 0\n");
    assert_eq!(stdout(&o), "1,0,0,0,1,0,0,0,1\n");
    // Every printed number parses back to the library's f64.
    let o = run(&["compose", "ZXZ", "--vector"], b"0.1 0.2 0.3\n");
    let m =
        SequenceKind::Zxz.compose_rows(Form::VectorIntrinsic, rotseq::Angles::new(0.1, 0.2, 0.3));
    let got: Vec<f64> = stdout(&o)
        .trim_end()
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(got, m.as_flattened());
}

#[test]
fn decompose_exact_lock_reports_it() {
    // XYZ frame intrinsic at theta = pi/2: t31 = 1.
    let o = run(&["decompose", "XYZ"], b"0 0 -1 0 1 0 1 0 0\n");
    assert!(o.status.success(), "{}", stderr(&o));
    let (a, lock) = decomposed(stdout(&o).trim_end());
    assert_eq!(lock, "pi/2:sum");
    assert_eq!(a[2], 0.0);
    assert!((a[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);

    let o = run(&["decompose", "xyz", "--degrees"], b"0 0 1 0 1 0 -1 0 0\n");
    let (a, lock) = decomposed(stdout(&o).trim_end());
    assert_eq!(lock, "-pi/2:difference");
    assert!((a[1] + 90.0).abs() < 1e-12);

    // Euler: the identity is locked at 0.
    let o = run(&["decompose", "zyz"], b"1 0 0 0 1 0 0 0 1\n");
    let (_, lock) = decomposed(stdout(&o).trim_end());
    assert_ne!(lock, "none");
    assert!(lock.starts_with("0:"), "{lock}");
}

#[test]
fn malformed_lines_stop_with_line_number_and_exit_1() {
    let ok = "1 0 0 0 1 0 0 0 1\n";
    let cases: &[(&str, &str)] = &[
        (
            "1 0 0 0 1 0 0 0\n",
            "error: line 3: found 8 fields, expected 9",
        ),
        (
            "1 0 0 0 1 0 0 0 1 0\n",
            "error: line 3: found 10 fields, expected 9",
        ),
        (
            "1 0 0 0 one 0 0 0 1\n",
            "error: line 3: field 5 is not a number: `one`",
        ),
        (
            "1 0 0 0 1 0 0 0 inf\n",
            "error: line 3: field 9 is not finite: `inf`",
        ),
        (
            "1 0 0 0 1 0 0 0 NaN\n",
            "error: line 3: field 9 is not finite: `NaN`",
        ),
        (
            "1 0 0 0 1 0 0 0 -Infinity\n",
            "error: line 3: field 9 is not finite",
        ),
        ("1,,0 0 0 1 0 0 0 1\n", "error: line 3: field 2 is empty"),
        (
            "2 0 0 0 2 0 0 0 2\n",
            "error: line 3: not a rotation: rows are orthonormal only to",
        ),
        (
            "-1 0 0 0 1 0 0 0 1\n",
            "error: line 3: not a rotation: the determinant is -1",
        ),
    ];
    for (bad, want) in cases {
        let input = format!("{ok}# comment\n{bad}{ok}");
        let o = run(&["decompose", "XYZ"], input.as_bytes());
        assert_eq!(o.status.code(), Some(1), "{bad}");
        // The line before the error was written; the one after was not.
        assert_eq!(stdout(&o), "0,0,0,none\n", "{bad}");
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with(want), "{bad}: {err}");
    }
    let long = format!("0 0 {}\n", "x".repeat(100));
    let o = run(&["compose", "XYZ"], long.as_bytes());
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o),
        format!(
            "error: line 1: field 3 is not a number: `{}...`\n",
            "x".repeat(40)
        )
    );
    let o = run(&["compose", "XYZ"], b"0 0 \xff\xfe\n");
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).starts_with("error: line 1: line is not valid UTF-8"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn skip_invalid_goes_on() {
    let input = b"0 0 0\n1 2\nnan 0 0\n0 0 0\nx y z\n0 0 0";
    let o = run(&["compose", "XYZ", "--skip-invalid"], input);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1,0,0,0,1,0,0,0,1\n".repeat(3));
    let err = stderr(&o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 4, "{err}");
    assert_eq!(lines[0], "skipped: line 2: found 2 fields, expected 3");
    assert!(lines[1].starts_with("skipped: line 3: field 1 is not finite"));
    assert_eq!(lines[2], "skipped: line 5: field 1 is not a number: `x`");
    assert_eq!(lines[3], "3 line(s) skipped");

    // Nothing skipped: no summary.
    let o = run(&["compose", "XYZ", "--skip-invalid"], b"0 0 0\n");
    assert!(o.status.success());
    assert_eq!(stderr(&o), "");

    // A non-rotation is skipped too.
    let o = run(
        &["decompose", "XYZ", "--skip-invalid"],
        b"2 0 0 0 2 0 0 0 2\n1 0 0 0 1 0 0 0 1\n",
    );
    assert!(o.status.success());
    assert_eq!(stdout(&o), "0,0,0,none\n");
    assert!(stderr(&o).starts_with("skipped: line 1: not a rotation"));
    assert!(stderr(&o).ends_with("1 line(s) skipped\n"));
}

#[test]
fn input_format_variants() {
    let want = "1,0,0,0,1,0,0,0,1\n";
    let cases: &[&[u8]] = &[
        b"0 0 0\n",
        b"0,0,0\n",
        b"0, 0,\t0\n",
        b"  0 0 0  \n",
        b"0 0 0\r\n",
        b"0,0,0,\r\n", // a trailing comma is tolerated
        b"0 0 0 , \n", // also with whitespace around it
        b"0 0 0",      // no final newline
        b"# a1,a2,a3\n0 0 0\n",
        b"  # comment\r\n\r\n   \n\t\n0 0 0\r\n# trailing comment",
        b"0\t0\t0\n\n",
    ];
    for input in cases {
        let o = run(&["compose", "xyz"], input);
        assert!(o.status.success(), "{input:?}: {}", stderr(&o));
        assert_eq!(stdout(&o), want, "{input:?}");
        assert_eq!(stderr(&o), "", "{input:?}");
    }
    // Mixed separators in a matrix, CRLF throughout, a header comment.
    let input =
        b"# t11,t12,t13,t21,t22,t23,t31,t32,t33\r\n1,0,0 0 1 0, 0,0,1\r\n1 0 0  0 1 0  0 0 1,\r\n";
    let o = run(&["decompose", "XYZ"], input);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "0,0,0,none\n".repeat(2));
    // Line numbers count comment and blank lines.
    let o = run(&["compose", "XYZ"], b"# header\n\n0 0 0\r\n0 0\r\n");
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stderr(&o), "error: line 4: found 2 fields, expected 3\n");
    // A leading comma is an empty field.
    let o = run(&["compose", "XYZ"], b",0 0 0\n");
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).starts_with("error: line 1: field 1 is empty"));
}

#[test]
fn empty_input_is_no_output_and_success() {
    for cmd in ["compose", "decompose"] {
        for input in [&b""[..], b"\n", b"# only a comment\n", b"\r\n\r\n"] {
            let o = run(&[cmd, "ZXY"], input);
            assert!(o.status.success(), "{cmd} {input:?}");
            assert!(o.stdout.is_empty());
            assert!(o.stderr.is_empty());
        }
    }
}

#[test]
fn tolerance_option() {
    // Off by 1e-5: refused by default (1e-6), accepted with 1e-4.
    let m = b"1.00001 0 0 0 1 0 0 0 1\n";
    let o = run(&["decompose", "XYZ"], m);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("tolerance 1.0e-6"), "{}", stderr(&o));
    let o = run(&["decompose", "XYZ", "--tolerance", "1e-4"], m);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "0,0,0,none\n");
    for bad in ["-1", "nan", "abc"] {
        let o = run(&["decompose", "XYZ", "--tolerance", bad], m);
        assert_eq!(o.status.code(), Some(2), "{bad}");
    }
}

#[test]
fn huge_line_is_malformed_not_fatal() {
    let mut input = vec![b'1'; 10 * 1024 * 1024];
    input.extend(b"\n0 0 0\n");
    let o = run(&["compose", "XYZ", "--skip-invalid"], &input);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1,0,0,0,1,0,0,0,1\n");
    assert!(
        stderr(&o).starts_with("skipped: line 1: line is longer than"),
        "{}",
        stderr(&o)
    );
}

/// Starts `args` with a stream of `line` on stdin, reads one line of
/// output, closes the pipe and returns how the process ended.
fn close_stdout_early(args: &[&str], line: &'static str) -> Output {
    let mut child = spawn(args);
    let mut input = child.stdin.take().unwrap();
    let writer = thread::spawn(move || {
        let chunk = line.repeat(1000);
        for _ in 0..500 {
            if input.write_all(chunk.as_bytes()).is_err() {
                break;
            }
        }
    });
    let mut reader = BufReader::new(child.stdout.take().unwrap());
    let mut first = String::new();
    reader.read_line(&mut first).unwrap();
    assert!(first.ends_with('\n') && first.len() > 10, "{first:?}");
    drop(reader);
    let out = child.wait_with_output().expect("wait for rotseq");
    writer.join().unwrap();
    out
}

#[test]
fn closed_stdout_exits_quietly() {
    for (args, line) in [
        (&["compose", "XYZ"][..], "0.1 0.2 0.3\n"),
        (
            &["decompose", "zyz", "--degrees"][..],
            "1 0 0 0 1 0 0 0 1\n",
        ),
    ] {
        let o = close_stdout_early(args, line);
        let err = stderr(&o);
        assert!(!err.contains("panicked"), "{err}");
        assert!(o.status.success(), "{args:?}: {:?} {err}", o.status);
        assert_eq!(err, "");
    }
}
