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

#[test]
fn c_takes_functions_and_precision() {
    let out = run(
        &[
            "emit",
            "c",
            "--sequences",
            "ZYX",
            "--forms",
            "vector-intrinsic",
            "--functions",
            "compose,angle_rates",
            "--precision",
            "float",
        ],
        b"",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let h = text(&out.stdout);
    let defs: Vec<&str> = h
        .lines()
        .filter(|l| l.starts_with("static inline"))
        .collect();
    assert_eq!(
        defs,
        [
            "static inline void rotseq_zyx_vector_intrinsic_compose_f(const float angles[3], float m[3][3])",
            "static inline int rotseq_zyx_vector_intrinsic_angle_rates_f(const float angles[3], const float omega_moving[3], float rates[3])",
        ]
    );
    let out = run(&["emit", "c", "--precision", "double", "--checked"], b"");
    let h = text(&out.stdout);
    assert!(h.contains("rotseq_zyx_frame_intrinsic_decompose_checked(") && !h.contains("_f("));
    // The checked variant calls decompose: refused without it.
    let out = run(&["emit", "c", "--functions", "compose", "--checked"], b"");
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        text(&out.stderr).lines().count(),
        1,
        "{}",
        text(&out.stderr)
    );
    let out = run(&["emit", "c", "--functions", "invert"], b"");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn every_file_has_the_licence_the_address_and_the_warnings() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_headers");
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let out = run(
        &[
            "emit",
            "matlab",
            "--sequences",
            "XYZ",
            "--checked",
            "--out",
            d,
        ],
        b"",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut texts: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.display().to_string(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    assert_eq!(texts.len(), 20);
    for (lang, first) in [("c", "/* SPDX"), ("numpy", "# SPDX"), ("js", "// SPDX")] {
        let out = run(&["emit", lang, "--sequences", "XYZ"], b"");
        let t = text(&out.stdout);
        assert!(t.starts_with(first), "{lang}: {}", &t[..40]);
        texts.push((lang.into(), t));
    }
    let out = run(&["emit", "js", "--types", "--sequences", "XYZ"], b"");
    texts.push(("d.ts".into(), text(&out.stdout)));
    for (name, t) in &texts {
        assert!(
            t.contains("SPDX-License-Identifier: MIT OR Apache-2.0"),
            "{name}"
        );
        assert!(t.contains("rotseq: https://"), "{name}");
        assert!(
            t.contains("decompose does not check that m is a rotation"),
            "{name}"
        );
    }
}

#[test]
fn decompose_docs_name_the_equivalent_functions() {
    let out = run(&["emit", "numpy", "--sequences", "ZYX"], b"");
    let py = text(&out.stdout);
    let doc = |f: &str| {
        let start = py.find(&format!("def zyx_{f}_decompose(")).unwrap();
        py[start..start + py[start..].find("m = _matrices").unwrap()].to_string()
    };
    let vi = doc("vector_intrinsic");
    assert!(
        vi.contains("SciPy Rotation.from_matrix(m).as_euler('ZYX')"),
        "{vi}"
    );
    assert!(vi.contains("MATLAB rotm2eul(m, 'ZYX')"), "{vi}");
    let ve = doc("vector_extrinsic");
    assert!(
        ve.contains("as_euler('zyx')") && ve.contains("fliplr(rotm2eul(m, 'XYZ'))"),
        "{ve}"
    );
    let fi = doc("frame_intrinsic");
    assert!(
        fi.contains("Rotation.from_matrix(m.T).as_euler('ZYX') (of m transposed)"),
        "{fi}"
    );
    assert!(fi.contains("dcm2angle(m, 'ZYX')"), "{fi}");
    let fe = doc("frame_extrinsic");
    assert!(
        fe.contains("from_matrix(m.T).as_euler('zyx')") && !fe.contains("dcm2angle"),
        "{fe}"
    );
}

#[test]
fn js_module_and_types_go_to_stdout_or_a_file() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_js");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("rotseq.d.ts");
    let out = run(
        &["emit", "js", "--types", "--out", p.to_str().unwrap()],
        b"",
    );
    assert!(
        out.status.success() && out.stdout.is_empty(),
        "{}",
        text(&out.stderr)
    );
    let stdout = run(&["emit", "js", "--types"], b"").stdout;
    assert_eq!(std::fs::read(&p).unwrap(), stdout);
    let d = text(&stdout);
    assert_eq!(d.matches("export declare function ").count(), 192);
    assert!(d.contains(
        "export declare function zxy_frame_intrinsic_decompose(m: ArrayLike<number>): Decomposition;"
    ));
    let js = text(&run(&["emit", "js"], b"").stdout);
    assert_eq!(js.matches("\nexport function ").count(), 192);
    assert!(js.contains("export function zxy_frame_intrinsic_angle_rates(angles, omega_moving) {"));
    assert!(
        !js.lines().any(|l| l.starts_with("import ")) && !js.contains("require("),
        "the module has dependencies"
    );
    let checked = text(&run(&["emit", "js", "--checked", "--sequences", "ZXY"], b"").stdout);
    assert_eq!(checked.matches("\nexport function ").count(), 20);
}
