//! `rotseq joint-angles --model plug-in-gait` against Vicon's outputs stored in the full-body trials of tests/data/pycgm-full-body, read with `c3dio` (independently of rotseq-mocap's reader).

mod common;

use c3dio::C3d;
use common::run;
use std::path::{Path, PathBuf};

const TOLERANCE_DEG: f64 = 1e-3;

/// Vicon's 26 outputs in Vicon's order: the CSV's columns must be these.
const VICON: [&str; 26] = [
    "LHipAngles",
    "RHipAngles",
    "LKneeAngles",
    "RKneeAngles",
    "LAnkleAngles",
    "RAnkleAngles",
    "LAbsAnkleAngle",
    "RAbsAnkleAngle",
    "LPelvisAngles",
    "RPelvisAngles",
    "LFootProgressAngles",
    "RFootProgressAngles",
    "LNeckAngles",
    "RNeckAngles",
    "LSpineAngles",
    "RSpineAngles",
    "LShoulderAngles",
    "RShoulderAngles",
    "LElbowAngles",
    "RElbowAngles",
    "LWristAngles",
    "RWristAngles",
    "LThoraxAngles",
    "RThoraxAngles",
    "LHeadAngles",
    "RHeadAngles",
];

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(name)
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotseq-pig-model-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Vicon's output `label` per frame, `None` where its residual is -1.
fn vicon(c3d: &C3d, label: &str) -> Vec<Option<[f64; 3]>> {
    let p = &c3d.points;
    let c = p
        .labels
        .iter()
        .position(|l| l.trim() == label)
        .unwrap_or_else(|| panic!("no {label}"));
    (0..p.rows())
        .map(|r| {
            let m = &p[(r, c)];
            let missing = m.residual < 0.0 && m.cameras.iter().all(|&b| b);
            (!missing).then(|| m.point.map(f64::from))
        })
        .collect()
}

/// A CSV as its header and rows of cells.
fn csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

fn model_csv(file: &Path, extra: &[&str], out: &Path) -> (String, String) {
    let mut args = vec![
        "joint-angles",
        file.to_str().unwrap(),
        "--model",
        "plug-in-gait",
        "--output",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    let o = run(&args, b"");
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert!(o.status.success(), "{stderr}");
    (std::fs::read_to_string(out).unwrap(), stderr)
}

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

#[test]
fn every_output_of_both_trials_within_1e_3_degrees_of_vicon() {
    let mut overall = 0.0f64;
    for name in ["static-trial.c3d", "static-59993.c3d"] {
        let file = data(&format!("pycgm-full-body/{name}"));
        let (text, stderr) = model_csv(&file, &["--degrees"], &tmp(&format!("{name}.csv")));
        assert_eq!(stderr, "", "every segment is in the file");
        let (header, rows) = csv(&text);
        let mut expected = vec!["frame".to_string(), "time".to_string()];
        for v in VICON {
            expected.extend(["x", "y", "z"].map(|k| format!("{v}_{k}")));
        }
        assert_eq!(header, expected);
        let c3d = C3d::load_path(file.clone()).unwrap();
        assert_eq!(rows.len(), c3d.points.rows());
        for (i, v) in VICON.iter().enumerate() {
            let reference = vicon(&c3d, v);
            let mut worst = 0.0f64;
            let mut compared = 0;
            for (row, r) in rows.iter().zip(&reference) {
                let Some(r) = r else { continue };
                compared += 1;
                for k in 0..3 {
                    let cell = &row[2 + 3 * i + k];
                    let ours: f64 = cell.parse().unwrap_or_else(|_| panic!("{v}: `{cell}`"));
                    worst = worst.max(angle_diff(ours, r[k]));
                }
            }
            assert!(compared > 0, "{name} {v}");
            assert!(worst <= TOLERANCE_DEG, "{name} {v}: {worst}");
            overall = overall.max(worst);
        }
    }
    eprintln!("worst difference over both trials: {overall:.2e} degrees");
}

#[test]
fn an_output_is_its_preset() {
    // The model's column and --preset with the same segments print the
    // same digits.
    let file = data("pycgm-full-body/static-59993.c3d");
    let (text, _) = model_csv(&file, &["--degrees"], &tmp("preset-model.csv"));
    let (header, rows) = csv(&text);
    for (preset, proximal, distal, name) in [
        (
            "pig-right-ankle",
            "RTIO,RTIA,RTIL,RTIP",
            "RFOO,RFOA,RFOL,RFOP",
            "RAnkleAngles",
        ),
        (
            "pig-left-shoulder",
            "TRXO,TRXA,TRXL,TRXP",
            "LHUO,LHUA,LHUL,LHUP",
            "LShoulderAngles",
        ),
        (
            "pig-left-abs-ankle",
            "LTIO,LTIA,LTIL,LTIP",
            "LFOO,LFOA,LFOL,LFOP",
            "LAbsAnkleAngle",
        ),
        // Against the walking direction: the same rule from the same
        // markers (the static branch, the pelvis facing direction).
        (
            "pig-right-foot-progression",
            "progression",
            "RFOO,RFOA,RFOL,RFOP",
            "RFootProgressAngles",
        ),
        (
            "pig-left-thorax",
            "progression",
            "TRXO,TRXA,TRXL,TRXP",
            "LThoraxAngles",
        ),
        (
            "pig-right-head",
            "progression",
            "HEDO,HEDA,HEDL,HEDP",
            "RHeadAngles",
        ),
    ] {
        let o = run(
            &[
                "joint-angles",
                file.to_str().unwrap(),
                "--preset",
                preset,
                "--proximal",
                proximal,
                "--distal",
                distal,
                "--degrees",
            ],
            b"",
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let (_, single) = csv(&String::from_utf8(o.stdout).unwrap());
        let c = header
            .iter()
            .position(|h| *h == format!("{name}_x"))
            .unwrap();
        for (m, s) in rows.iter().zip(&single) {
            assert_eq!(m[c..c + 3], s[2..5], "{preset}");
        }
    }
}

#[test]
fn absent_segments_are_left_out_and_named_once() {
    // The walking sample has the lower body only.
    let file = data("c3d-org-sample03/gait-pig-nz.c3d");
    let (text, stderr) = model_csv(&file, &["--degrees"], &tmp("gait.csv"));
    let (header, _) = csv(&text);
    let names: Vec<&str> = header[2..]
        .chunks(3)
        .map(|c| c[0].strip_suffix("_x").unwrap())
        .collect();
    assert_eq!(names, VICON[..12]);
    for v in &VICON[12..] {
        assert_eq!(
            stderr
                .matches(&format!("{v} left out: the trial has no "))
                .count(),
            1,
            "{stderr}"
        );
    }
    assert_eq!(stderr.lines().count(), 14, "{stderr}");
}

#[test]
fn a_missing_marker_empties_its_outputs_cells_in_that_frame() {
    // A CSV of the pelvis and right femur bone markers (frames 1-20 of
    // static-trial.c3d), RFEA missing in frame 5: RHipAngles and the two
    // pelvis outputs (the progression frame from PELO and PELA), the
    // femur's cells empty in frame 5 only; the same numbers as the C3D.
    let file = data("pycgm-full-body/static-trial.c3d");
    let c3d = C3d::load_path(file.clone()).unwrap();
    let labels: Vec<String> = ["PEL", "RFE"]
        .iter()
        .flat_map(|s| ["O", "A", "L", "P"].map(|k| format!("{s}{k}")))
        .collect();
    let columns: Vec<Vec<Option<[f64; 3]>>> = labels.iter().map(|l| vicon(&c3d, l)).collect();
    let mut text = String::from("frame");
    for l in &labels {
        text.push_str(&format!(",{l}_x,{l}_y,{l}_z"));
    }
    text.push('\n');
    for r in 0..20 {
        text.push_str(&(r + 1).to_string());
        for (l, c) in labels.iter().zip(&columns) {
            match c[r] {
                Some(p) if !(l == "RFEA" && r == 4) => {
                    text.push_str(&format!(",{},{},{}", p[0], p[1], p[2]))
                }
                _ => text.push_str(",,,"),
            }
        }
        text.push('\n');
    }
    let input = tmp("pel-rfe.csv");
    std::fs::write(&input, text).unwrap();
    let (out, stderr) = model_csv(
        &input,
        &["--degrees", "--rate", "120"],
        &tmp("pel-rfe-out.csv"),
    );
    let (header, rows) = csv(&out);
    assert_eq!(
        header[2..],
        [
            "RHipAngles_x",
            "RHipAngles_y",
            "RHipAngles_z",
            "LPelvisAngles_x",
            "LPelvisAngles_y",
            "LPelvisAngles_z",
            "RPelvisAngles_x",
            "RPelvisAngles_y",
            "RPelvisAngles_z",
        ]
    );
    assert!(
        stderr.contains("RHipAngles: 1 of 20 frame(s) missing a marker"),
        "{stderr}"
    );
    assert_eq!(rows[4][2..5], ["", "", ""]);
    assert!(rows[4][5..].iter().all(|c| !c.is_empty()));
    let rhip = vicon(&c3d, "RHipAngles");
    for (r, row) in rows.iter().enumerate().filter(|(r, _)| *r != 4) {
        for k in 0..3 {
            let ours: f64 = row[2 + k].parse().unwrap();
            assert!(angle_diff(ours, rhip[r].unwrap()[k]) <= TOLERANCE_DEG);
        }
    }
}

#[test]
fn formats_report_page_and_usage() {
    let file = data("pycgm-full-body/static-59993.c3d");
    let f = file.to_str().unwrap();
    // MOT: time and the 78 columns.
    let (mot, _) = model_csv(&file, &["--degrees"], &tmp("m.mot"));
    let head = mot.lines().find(|l| l.starts_with("time\t")).unwrap();
    assert_eq!(head.split('\t').count(), 1 + 78);
    assert!(mot.contains("inDegrees=yes"));
    // JSON: the same cells as the CSV.
    let (json, _) = model_csv(&file, &["--degrees"], &tmp("m.json"));
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(doc["model"], "plug-in-gait");
    assert_eq!(doc["outputs"].as_array().unwrap().len(), 26);
    assert_eq!(doc["outputs"][8]["proximal"], serde_json::Value::Null);
    assert_eq!(doc["rows"].as_array().unwrap().len(), 371);
    // The report page: a panel per joint and plane (AbsAnkle x only).
    let svg = tmp("report.svg");
    let o = run(
        &[
            "joint-angles",
            f,
            "--model",
            "plug-in-gait",
            "--degrees",
            "--output",
            "-",
            "--plot",
            svg.to_str().unwrap(),
        ],
        b"",
    );
    assert!(o.status.success());
    let svg = std::fs::read_to_string(svg).unwrap();
    for caption in [
        "Pelvis sagittal (x)",
        "Hip frontal (y)",
        "Wrist transverse (z)",
        "Absolute ankle sagittal (x)",
        "time (s)",
    ] {
        assert!(svg.contains(caption), "{caption}");
    }
    assert!(!svg.contains("Absolute ankle frontal"));
    assert_eq!(svg.matches("sagittal (x)").count(), 13);
    // A file without any segment's bone markers: exit 1, nothing written.
    let arm = data("arm-at-rest.csv");
    let none = tmp("none.csv");
    let o = run(
        &[
            "joint-angles",
            arm.to_str().unwrap(),
            "--model",
            "plug-in-gait",
            "--output",
            none.to_str().unwrap(),
        ],
        b"",
    );
    assert_eq!(o.status.code(), Some(1));
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert!(
        stderr.contains("LHipAngles left out: the trial has no PELO"),
        "{stderr}"
    );
    assert!(
        stderr.ends_with("error: no Plug-in Gait output: the trial has the bone markers of none of its segments; nothing written\n"),
        "{stderr}"
    );
    assert!(!none.exists());
    // --model takes no segments.
    let o = run(
        &[
            "joint-angles",
            f,
            "--model",
            "plug-in-gait",
            "--proximal",
            "lab",
        ],
        b"",
    );
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["joint-angles", f, "--model", "nosuch"], b"");
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn continuous_and_output_dir_work_per_output() {
    let a = data("pycgm-full-body/static-trial.c3d");
    let b = data("pycgm-full-body/static-59993.c3d");
    let dir = tmp("out-dir");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let o = run(
        &[
            "joint-angles",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "--model",
            "plug-in-gait",
            "--degrees",
            "--continuous",
            "--output-dir",
            dir.to_str().unwrap(),
        ],
        b"",
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [&a, &b] {
        let stem = f.file_stem().unwrap().to_str().unwrap();
        let batch = std::fs::read_to_string(dir.join(format!("{stem}.csv"))).unwrap();
        let (single, _) = model_csv(
            f,
            &["--degrees", "--continuous"],
            &tmp(&format!("{stem}-c.csv")),
        );
        assert_eq!(batch, single);
        // These static trials stay away from +-180: continuous equals wrapped.
        let (wrapped, _) = model_csv(f, &["--degrees"], &tmp(&format!("{stem}-w.csv")));
        assert_eq!(single, wrapped);
    }
}
