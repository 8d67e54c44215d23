//! `rotseq emit`: the selection flags, the files it writes, and its one-line errors.

mod common;

use common::run;
use std::path::Path;

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn selection_picks_sequences_and_forms() {
    let out = run(
        &[
            "emit",
            "c",
            "--sequences",
            "zxy,XYX",
            "--forms",
            "vector-extrinsic",
        ],
        b"",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let h = text(&out.stdout);
    let defs: Vec<&str> = h
        .lines()
        .filter(|l| l.starts_with("static inline") && !l.contains("atan2_in_range"))
        .collect();
    // 2 forms x (decompose, compose, angular_velocity, angle_rates) x (double, float).
    assert_eq!(defs.len(), 16, "{defs:#?}");
    for name in [
        "rotseq_zxy_vector_extrinsic_decompose(",
        "rotseq_zxy_vector_extrinsic_compose_f(",
        "rotseq_xyx_vector_extrinsic_decompose_f(",
        "rotseq_xyx_vector_extrinsic_angle_rates_f(",
        "rotseq_zxy_vector_extrinsic_angular_velocity(",
    ] {
        assert!(defs.iter().any(|d| d.contains(name)), "{name} missing");
    }
    let all = run(&["emit", "numpy"], b"");
    let py = text(&all.stdout);
    assert_eq!(
        py.matches("\ndef ").count() - py.matches("\ndef _").count(),
        192
    );
}

#[test]
fn bad_sequence_is_a_one_line_usage_error() {
    let out = run(&["emit", "numpy", "--sequences", "XYZ,XXY"], b"");
    assert_eq!(out.status.code(), Some(2));
    let e = text(&out.stderr);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(e.starts_with("error: --sequences: "), "{e}");
    assert!(out.stdout.is_empty());
    let out = run(&["emit", "c", "--forms", "frame"], b"");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn matlab_writes_one_file_per_function_and_no_temporaries() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_matlab_files");
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let out = run(&["emit", "matlab", "--sequences", "ZYZ", "--out", d], b"");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    // decompose, compose, angular_velocity, angle_rates for each of 4 forms.
    assert_eq!(names.len(), 16, "{names:?}");
    assert!(
        names
            .iter()
            .all(|n| n.starts_with("rotseq_zyz_") && n.ends_with(".m"))
    );
    let f = std::fs::read_to_string(dir.join("rotseq_zyz_frame_intrinsic_decompose.m")).unwrap();
    assert!(f.starts_with("function [angles, locked] = rotseq_zyz_frame_intrinsic_decompose(m)\n"));
    let f = std::fs::read_to_string(dir.join("rotseq_zyz_vector_extrinsic_angle_rates.m")).unwrap();
    assert!(f.starts_with(
        "function [rates, singular] = rotseq_zyz_vector_extrinsic_angle_rates(angles, omega_moving)\n"
    ));
    // A folder that cannot be created: a one-line error, status 1.
    let blocker = dir.join("rotseq_zyz_frame_intrinsic_compose.m").join("sub");
    let out = run(&["emit", "matlab", "--out", blocker.to_str().unwrap()], b"");
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(text(&out.stderr).lines().count(), 1);
}

#[test]
fn out_file_holds_what_stdout_would() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_out_file");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("rotseq.h");
    let out = run(&["emit", "c", "--out", p.to_str().unwrap()], b"");
    assert!(out.status.success() && out.stdout.is_empty());
    let stdout = run(&["emit", "c"], b"").stdout;
    assert_eq!(std::fs::read(&p).unwrap(), stdout);
    assert!(!dir.join(".rotseq.h.tmp").exists());
}
