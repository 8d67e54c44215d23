//! `joint-angles --format csv|mot|sto|json` and the format chosen by
//! `--output`'s extension: every format carries the CSV's numbers (parsed
//! back here and compared exactly), OpenSim's header says the unit, a
//! missing frame is NaN in MOT/STO and null in JSON, and JSON's raw angles
//! and T_c agree with the reported ones (signs) and with each other
//! (composing the raw angles gives T_c).

mod common;

use common::{csv, data, run_no_stdin, stderr};
use rotseq::Form;
use std::fs;
use std::path::Path;

const ARM: [&str; 6] = [
    "--preset",
    "thoracohumeral",
    "--proximal",
    "THXO,THXX,THXY,THXZ",
    "--distal",
    "HUMO,HUMX,HUMY,HUMZ",
];

const HIP: [&str; 6] = [
    "--preset",
    "pig-left-hip",
    "--proximal",
    "PELO,PELA,PELL,PELP",
    "--distal",
    "LFEO,LFEA,LFEL,LFEP",
];

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs `joint-angles FILE opts... extra...` and returns the output file's text.
fn angles_to(file: &Path, opts: &[&str], extra: &[&str], out: &Path) -> String {
    let mut args = vec!["joint-angles", s(file)];
    args.extend_from_slice(opts);
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--output", s(out)]);
    let o = run_no_stdin(&args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    fs::read_to_string(out).unwrap()
}

/// A CSV cell as a number (NaN for an empty one).
fn num(cell: &str) -> f64 {
    if cell.is_empty() {
        f64::NAN
    } else {
        cell.parse().unwrap()
    }
}

fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

/// An OpenSim file: the header lines, the column labels, the rows.
fn opensim(text: &str) -> (Vec<&str>, Vec<&str>, Vec<Vec<f64>>) {
    let (header, body) = text.split_once("endheader\n").expect("endheader");
    let mut lines = body.lines();
    let columns = lines.next().unwrap().split('\t').collect();
    let rows = lines
        .map(|l| l.split('\t').map(|c| c.parse::<f64>().unwrap()).collect())
        .collect();
    (header.lines().collect(), columns, rows)
}

#[test]
fn mot_and_sto_carry_the_csv_angles_with_nan_for_missing_frames() {
    let dir = tempfile::tempdir().unwrap();
    let arm = data("arm-at-rest.csv");
    for (degrees, velocity) in [(true, false), (false, true)] {
        let mut extra = vec![];
        if degrees {
            extra.push("--degrees");
        }
        if velocity {
            extra.push("--velocity");
        }
        let reference = angles_to(&arm, &ARM, &extra, &dir.path().join("arm.csv"));
        let (header, rows) = csv(&reference);
        let mot = angles_to(&arm, &ARM, &extra, &dir.path().join("arm.mot"));
        // --format forces the format whatever the extension says.
        let mut forced = extra.clone();
        forced.extend(["--format", "sto"]);
        let sto = angles_to(&arm, &ARM, &forced, &dir.path().join("arm-sto.csv"));
        for (text, kind) in [(&mot, "mot"), (&sto, "sto")] {
            let (head, columns, values) = opensim(text);
            let unit = if degrees { "yes" } else { "no" };
            let mut expected = vec![
                // The table is named after the input's stem.
                "arm-at-rest".to_string(),
                "version=1".into(),
                format!("nRows={}", rows.len()),
                format!("nColumns={}", columns.len()),
                format!("inDegrees={unit}"),
            ];
            if kind == "sto" {
                expected.push("DataType=double".into());
            }
            assert_eq!(head, expected, "{kind}");
            // time, then the CSV's numeric columns (frame and lock left out).
            let numeric: Vec<&str> = header
                .iter()
                .map(String::as_str)
                .filter(|c| !["frame", "lock"].contains(c))
                .collect();
            assert_eq!(columns, numeric, "{kind}");
            assert_eq!(values.len(), rows.len());
            let mut nan_rows = 0;
            for (row, v) in rows.iter().zip(&values) {
                let cells: Vec<f64> = row
                    .iter()
                    .zip(&header)
                    .filter(|(_, h)| !["frame", "lock"].contains(&h.as_str()))
                    .map(|(c, _)| num(c))
                    .collect();
                assert_eq!(cells.len(), v.len());
                for (a, b) in cells.iter().zip(v) {
                    assert!(same(*a, *b), "{kind} {row:?} {v:?}");
                }
                if row[5] == "missing" {
                    nan_rows += 1;
                    assert!(v[1..4].iter().all(|x| x.is_nan()));
                }
            }
            assert_eq!(nan_rows, 5, "HUMX is missing in frames 45-49");
        }
    }
}

#[test]
fn an_opensim_file_needs_times_and_writes_nothing_without_them() {
    let dir = tempfile::tempdir().unwrap();
    // The arm trial without its time column.
    let text = fs::read_to_string(data("arm-at-rest.csv")).unwrap();
    let untimed: String = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(1);
            cells.join(",") + "\n"
        })
        .collect();
    let file = dir.path().join("untimed.csv");
    fs::write(&file, untimed).unwrap();
    let out = dir.path().join("untimed.mot");
    let mut args = vec!["joint-angles", s(&file)];
    args.extend_from_slice(&ARM);
    args.extend_from_slice(&["--output", s(&out)]);
    let o = run_no_stdin(&args);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).ends_with(
            "error: a MOT or STO file needs the time of every frame: give --rate HZ for a CSV without a `time` column\n"
        ),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    args.extend_from_slice(&["--rate", "50"]);
    let o = run_no_stdin(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, _, rows) = opensim(&fs::read_to_string(&out).unwrap());
    assert_eq!(rows[1][0], 0.02);
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn json_holds_the_reported_and_raw_angles_lock_and_t_c_of_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    for (file, opts, degrees) in [
        (data("arm-at-rest.csv"), &ARM, false),
        (data("c3d-org-sample03/gait-pig-nz.c3d"), &HIP, true),
    ] {
        let extra: &[&str] = if degrees {
            &["--degrees", "--velocity"]
        } else {
            &[]
        };
        let reference = angles_to(&file, opts, extra, &dir.path().join("t.csv"));
        let (header, rows) = csv(&reference);
        let text = angles_to(&file, opts, extra, &dir.path().join("t.json"));
        let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
        let preset = rotseq_mocap::Preset::find(opts[1]).unwrap();
        assert_eq!(doc["sequence"], preset.kind.to_string());
        assert_eq!(doc["form"], "frame-intrinsic");
        assert_eq!(doc["preset"], preset.name);
        assert_eq!(doc["unit"], if degrees { "degrees" } else { "radians" });
        assert_eq!(numbers(&doc["signs"]), preset.signs);
        let names: Vec<&str> = doc["names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        assert_eq!(names, preset.angle_names);
        let columns: Vec<&str> = doc["columns"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        assert_eq!(columns, header);
        let json_rows = doc["rows"].as_array().unwrap();
        assert_eq!(json_rows.len(), rows.len());
        let k = if degrees {
            180.0 / std::f64::consts::PI
        } else {
            1.0
        };
        let mut missing = 0;
        for (row, j) in rows.iter().zip(json_rows) {
            assert_eq!(j["frame"].as_i64().unwrap().to_string(), row[0]);
            let t = num(&row[1]);
            assert!((j["time"].as_f64().unwrap() - t).abs() <= 4.0 * f64::EPSILON * t);
            assert_eq!(j["lock"], row[5].as_str());
            if row[5] == "missing" {
                missing += 1;
                for key in ["angles", "raw", "T_c"] {
                    assert!(j[key].is_null(), "{key}");
                }
                continue;
            }
            let angles = numbers(&j["angles"]);
            for i in 0..3 {
                // serde_json's default parser may be an ulp off: exact
                // below, on the text.
                let c = num(&row[2 + i]);
                assert!((angles[i] - c).abs() <= 4.0 * f64::EPSILON * c.abs());
            }
            // Textually the same digits as the CSV's cells.
            let line = text
                .lines()
                .find(|l| l.starts_with(&format!("{{\"frame\":{},", row[0])))
                .unwrap();
            assert!(
                line.contains(&format!("\"angles\":[{},{},{}]", row[2], row[3], row[4])),
                "{line}"
            );
            let raw = numbers(&j["raw"]);
            for i in 0..3 {
                // The reported angle is the signed raw one in the unit.
                assert!((preset.signs[i] * raw[i] * k - angles[i]).abs() <= 1e-12 * k);
            }
            let t_c = numbers(&j["T_c"]);
            let back = preset.kind.compose_rows(
                Form::FrameIntrinsic,
                rotseq::Angles::new(raw[0], raw[1], raw[2]),
            );
            let locked = row[5] != "none";
            for (i, t) in t_c.iter().enumerate() {
                // At lock a3 is set to 0 and a1 holds the combination: the
                // composition is still T_c.
                assert!(
                    (back[i / 3][i % 3] - t).abs() < 1e-9,
                    "{row:?} locked {locked}"
                );
            }
            if degrees {
                if row[6].is_empty() {
                    assert!(j["velocity_distal"].is_null());
                } else {
                    let w = numbers(&j["velocity_distal"]);
                    let c = num(&row[6]);
                    assert!((w[0] - c).abs() <= 4.0 * f64::EPSILON * c.abs());
                }
            }
        }
        assert_eq!(missing > 0, !degrees, "the arm trial has missing frames");
    }
}

#[test]
fn the_comparison_takes_no_format() {
    let mut args = vec!["joint-angles"];
    let arm = data("arm-at-rest.csv");
    args.push(s(&arm));
    args.extend_from_slice(&ARM[2..]);
    args.extend_from_slice(&["--compare-sequences", "--format", "json"]);
    let o = run_no_stdin(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}
