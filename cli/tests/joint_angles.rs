//! Joint angles from real motion capture: `rotseq joint-angles` against
//! Vicon's Plug-in Gait on the c3d.org sample `gait-pig-nz.c3d` (tests/data;
//! the library's own check is mocap/tests/plug_in_gait.rs); and the
//! command's behaviour on CSV input, missing markers, gimbal lock and bad
//! labels.

use rotseq_mocap::Preset;
use std::path::PathBuf;
use std::process::Command;

#[path = "../../mocap/tests/common/vicon.rs"]
mod vicon;
use vicon::{JOINTS, Sample, TOLERANCE_DEG, bone, deviation, sample};

mod common;

use common::{BIN, SAMPLE_HIP, csv, data, run_no_stdin};

#[test]
fn command_matches_vicon_for_each_preset() {
    let s = Sample::load();
    let file = sample();
    for (preset, prox, dist, vicon) in JOINTS {
        let out = run_no_stdin(&[
            "joint-angles",
            file.to_str().unwrap(),
            "--preset",
            preset,
            "--proximal",
            &bone(prox).join(","),
            "--distal",
            &bone(dist).join(","),
            "--degrees",
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            out.stderr.is_empty(),
            "nothing missing, nothing locked: quiet"
        );
        let (header, rows) = csv(std::str::from_utf8(&out.stdout).unwrap());
        let names = Preset::find(preset).unwrap().angle_names;
        assert_eq!(
            header,
            ["frame", "time", names[0], names[1], names[2], "lock"]
        );
        assert_eq!(rows.len(), 301);
        assert_eq!(rows[0][0], "300");
        assert_eq!(rows[0][1].parse::<f64>().unwrap(), 299.0 / 120.0);
        let ours: Vec<Option<[f64; 3]>> = rows
            .iter()
            .map(|r| {
                assert_eq!(r[5], "none");
                Some([2, 3, 4].map(|i| r[i].parse::<f64>().unwrap()))
            })
            .collect();
        let (worst, compared) = deviation(&ours, &s.point(vicon));
        assert_eq!(compared, 301);
        assert!(
            worst.iter().all(|&w| w <= TOLERANCE_DEG),
            "{vicon}: {worst:?}"
        );
    }
}

#[test]
fn plot_and_output_file() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let csv_path = dir.join("right-hip.csv");
    let svg_path = dir.join("right-hip.svg");
    let out = run_no_stdin(&[
        "joint-angles",
        sample().to_str().unwrap(),
        "--preset",
        "pig-right-hip",
        "--proximal",
        "PELO,PELA,PELL,PELP",
        "--distal",
        "RFEO,RFEA,RFEL,RFEP",
        "--degrees",
        "--output",
        csv_path.to_str().unwrap(),
        "--plot",
        svg_path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty());
    let text = std::fs::read_to_string(&csv_path).unwrap();
    assert_eq!(text.lines().count(), 302);
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.starts_with("<svg"));
    for label in [
        "a1: flexion",
        "time (s)",
        "marker missing (0 frames)",
        "gimbal lock",
    ] {
        assert!(svg.contains(label), "{label}");
    }
}

#[test]
fn unknown_label_lists_the_closest() {
    let out = run_no_stdin(&[
        "joint-angles",
        sample().to_str().unwrap(),
        "--sequence",
        "yxz",
        "--proximal",
        "PELO,PELA,PELL,PELX",
        "--distal",
        "RFEO,RFEA,RFEL,RFEP",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with(
            "error: no marker `PELX` in the file; closest labels: PELA, PELL, PELO, PELP"
        ),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn raw_markers_are_valid_in_the_sample_and_the_unlabelled_ones_missing() {
    // The physical markers have residual bytes of 128 and more (c3dio reads
    // them as negative), but varying camera masks: they are valid. `*5` is
    // -1 in every frame.
    let file = sample();
    let hip = [&["joint-angles", file.to_str().unwrap()][..], &SAMPLE_HIP].concat();
    let out = run_no_stdin(&hip);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty());
    let unlabelled: Vec<&str> = hip
        .iter()
        .map(|&a| {
            if a == "SACR,RASI,LASI" {
                "SACR,RASI,*5"
            } else {
                a
            }
        })
        .collect();
    assert_ne!(unlabelled, hip);
    // `*5` missing in every frame: no frame yields an angle, so the run
    // fails (exit 1, nothing written) after the usual summary line.
    let out = run_no_stdin(&unlabelled);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    assert_eq!(
        String::from_utf8(out.stderr).unwrap(),
        "301 of 301 frame(s) missing a marker\n\
         error: no frame yields an angle: all 301 frame(s) are missing a marker or refused by the segment geometry; nothing written\n"
    );
}

#[test]
fn csv_input_with_gaps_and_the_arm_at_rest() {
    // Thoracohumeral Y-X-Y locks with the arm hanging at rest (elevation 0);
    // HUMX is missing in frames 45-49.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let svg_path = dir.join("arm.svg");
    let out = run_no_stdin(&[
        "joint-angles",
        data("arm-at-rest.csv").to_str().unwrap(),
        "--preset",
        "thoracohumeral",
        "--proximal",
        "THXO,THXX,THXY,THXZ",
        "--distal",
        "HUMO,HUMX,HUMY,HUMZ",
        "--degrees",
        "--plot",
        svg_path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("5 of 100 frame(s) missing a marker"), "{err}");
    assert!(err.contains("41 frame(s) at gimbal lock"), "{err}");
    let (header, rows) = csv(std::str::from_utf8(&out.stdout).unwrap());
    assert_eq!(
        header,
        [
            "frame",
            "time",
            "plane_of_elevation",
            "elevation",
            "axial_rotation",
            "lock"
        ]
    );
    assert_eq!(rows.len(), 100);
    for r in &rows {
        let frame: usize = r[0].parse().unwrap();
        match frame {
            45..=49 => assert_eq!(r[2..], ["", "", "", "missing"]),
            1..=21 | 81..=100 => {
                assert_eq!(r[5], "0:sum", "frame {frame}");
                assert_eq!(r[4], "0", "a3 = 0 at lock");
            }
            _ => assert_eq!(r[5], "none", "frame {frame}"),
        }
    }
    // Away from lock the angles are the ones the file was made from.
    let r = &rows[50];
    assert_eq!(r[0], "51");
    let a: Vec<f64> = r[2..5].iter().map(|x| x.parse().unwrap()).collect();
    assert!((a[1] - 90.0).abs() < 1e-9, "{a:?}");
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.contains("marker missing (5 frames)"));
    assert!(svg.contains("gimbal lock, a3 = 0 (41 frames)"));
}

#[test]
fn usage_errors() {
    let file = sample();
    let f = file.to_str().unwrap();
    for (args, needle) in [
        (
            vec![
                "--preset",
                "shoulder",
                "--proximal",
                "A,B,C,D",
                "--distal",
                "A,B,C,D",
            ],
            "unknown preset `shoulder`",
        ),
        (
            vec![
                "--sequence",
                "xxz",
                "--proximal",
                "A,B,C,D",
                "--distal",
                "A,B,C,D",
            ],
            "is not a sequence",
        ),
        (
            vec![
                "--sequence",
                "xyz",
                "--proximal",
                "A,B,C",
                "--distal",
                "A,B,C,D",
            ],
            "--proximal-axes",
        ),
        (
            vec![
                "--sequence",
                "xyz",
                "--proximal",
                "A,B",
                "--distal",
                "A,B,C,D",
            ],
            "names 2 marker(s)",
        ),
    ] {
        let mut all = vec!["joint-angles", f];
        all.extend(args);
        let out = run_no_stdin(&all);
        assert_eq!(out.status.code(), Some(2), "{all:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains(needle), "{err}");
    }
    let out = run_no_stdin(&[
        "joint-angles",
        "/nonexistent.c3d",
        "--sequence",
        "xyz",
        "--proximal",
        "A,B,C,D",
        "--distal",
        "A,B,C,D",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .starts_with("error: reading /nonexistent.c3d")
    );
}

#[test]
fn closed_stdout_is_quiet() {
    use std::process::Stdio;
    let mut child = Command::new(BIN)
        .args([
            "joint-angles",
            sample().to_str().unwrap(),
            "--preset",
            "pig-right-knee",
            "--proximal",
            "RFEO,RFEA,RFEL,RFEP",
            "--distal",
            "RTIO,RTIA,RTIL,RTIP",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Closed before the command writes anything: its writes fail with a
    // broken pipe, which ends it quietly with status 0.
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
