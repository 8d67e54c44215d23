//! `rotseq joint-angles` over whole trials: pelvis angles against the
//! walking direction (Vicon's RPelvisAngles/LPelvisAngles), --continuous on
//! the gait trial (unchanged) and on the arm at rest (continuous through
//! Y-X-Y lock), --velocity columns, and --compare-sequences.

use c3dio::C3d;
use std::path::PathBuf;
use std::process::Output;

mod common;

use common::{csv, data, run_no_stdin};

fn gait() -> String {
    data("c3d-org-sample03/gait-pig-nz.c3d")
        .to_str()
        .unwrap()
        .to_string()
}

fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// Vicon's point `label` in every frame, read with c3dio directly.
fn vicon(label: &str) -> Vec<[f64; 3]> {
    let c3d = C3d::load_path(gait().into()).unwrap();
    let p = &c3d.points;
    let c = p.labels.iter().position(|l| l.trim() == label).unwrap();
    (0..p.rows())
        .map(|r| p[(r, c)].point.map(f64::from))
        .collect()
}

fn angles(row: &[String]) -> [f64; 3] {
    [2, 3, 4].map(|i| row[i].parse::<f64>().unwrap_or_else(|_| panic!("{row:?}")))
}

const PELVIS: &str = "PELO,PELA,PELL,PELP";

#[test]
fn pelvis_relative_to_the_walking_direction_is_vicons() {
    let file = gait();
    for (preset, label) in [
        ("pig-right-pelvis", "RPelvisAngles"),
        ("pig-left-pelvis", "LPelvisAngles"),
    ] {
        let out = ok(&run_no_stdin(&[
            "joint-angles",
            &file,
            "--preset",
            preset,
            "--proximal",
            "progression",
            "--distal",
            PELVIS,
            "--degrees",
        ]));
        let (header, rows) = csv(&out);
        assert_eq!(
            header,
            ["frame", "time", "tilt", "obliquity", "rotation", "lock"]
        );
        let v = vicon(label);
        assert_eq!(rows.len(), 301);
        for (row, v) in rows.iter().zip(&v) {
            let a = angles(row);
            for k in 0..3 {
                assert!(
                    (a[k] - v[k]).abs() <= 1e-3,
                    "{label} frame {}: {a:?} vs {v:?}",
                    row[0]
                );
            }
        }
    }
    // Against the lab axes the subject, walking along -X, is turned by
    // 180 degrees: a different, valid answer.
    let out = ok(&run_no_stdin(&[
        "joint-angles",
        &file,
        "--preset",
        "pig-right-pelvis",
        "--proximal",
        "lab",
        "--distal",
        PELVIS,
        "--degrees",
    ]));
    let (_, rows) = csv(&out);
    let a = angles(&rows[0]);
    let v = vicon("RPelvisAngles")[0];
    assert!((a[2] - v[2]).abs() > 90.0, "{a:?}");
    // A reference frame takes no --proximal-axes.
    let out = run_no_stdin(&[
        "joint-angles",
        &file,
        "--preset",
        "pig-right-pelvis",
        "--proximal",
        "lab",
        "--proximal-axes",
        "z,x",
        "--distal",
        PELVIS,
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn continuous_leaves_the_gait_hips_and_knees_unchanged() {
    let file = gait();
    for (preset, prox, dist) in [
        ("pig-right-hip", "PEL", "RFE"),
        ("pig-left-hip", "PEL", "LFE"),
        ("pig-right-knee", "RFE", "RTI"),
        ("pig-left-knee", "LFE", "LTI"),
    ] {
        let bone = |p: &str| ["O", "A", "L", "P"].map(|s| format!("{p}{s}")).join(",");
        let (p, d) = (bone(prox), bone(dist));
        let args = [
            "joint-angles",
            &file,
            "--preset",
            preset,
            "--proximal",
            &p,
            "--distal",
            &d,
        ];
        let plain = ok(&run_no_stdin(&args));
        let mut with = args.to_vec();
        with.push("--continuous");
        assert_eq!(ok(&run_no_stdin(&with)), plain, "{preset}: they never wrap");
    }
}

#[test]
fn the_arm_at_rest_is_continuous_through_yxy_lock() {
    let file = data("arm-at-rest.csv");
    let args = [
        "joint-angles",
        file.to_str().unwrap(),
        "--preset",
        "thoracohumeral",
        "--proximal",
        "THXO,THXX,THXY,THXZ",
        "--distal",
        "HUMO,HUMX,HUMY,HUMZ",
        "--degrees",
    ];
    let largest_step = |text: &str| {
        let (_, rows) = csv(text);
        let mut worst = 0.0f64;
        let mut prev: Option<[f64; 3]> = None;
        for r in &rows {
            if r[5] == "missing" {
                prev = None;
                continue;
            }
            let a = angles(r);
            if let Some(p) = prev {
                worst = (0..3).map(|k| (a[k] - p[k]).abs()).fold(worst, f64::max);
            }
            prev = Some(a);
        }
        worst
    };
    let canonical = ok(&run_no_stdin(&args));
    let mut with = args.to_vec();
    with.push("--continuous");
    let out = run_no_stdin(&with);
    let continuous = ok(&out);
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("41 frame(s) at gimbal lock: a3 kept from the previous frame"),
        "{err}"
    );
    // Canonically the plane of elevation and the axial rotation jump by
    // tens of degrees where the arm leaves and reaches rest; continuous,
    // no frame-to-frame change is larger than the movement's own (the
    // elevation moves by up to 6.3 degrees a frame in this trial).
    let (c, s) = (largest_step(&canonical), largest_step(&continuous));
    eprintln!(
        "arm at rest: largest frame-to-frame change {c:.1} degrees canonical, {s:.1} continuous"
    );
    assert!(c > 15.0, "{c}");
    assert!(s < 6.5, "{s}");
    // The lock column is unchanged.
    let locks = |t: &str| csv(t).1.iter().map(|r| r[5].clone()).collect::<Vec<_>>();
    assert_eq!(locks(&canonical), locks(&continuous));
}

#[test]
fn velocity_columns_are_named_and_central() {
    let file = gait();
    let out = ok(&run_no_stdin(&[
        "joint-angles",
        &file,
        "--preset",
        "pig-right-knee",
        "--proximal",
        "RFEO,RFEA,RFEL,RFEP",
        "--distal",
        "RTIO,RTIA,RTIL,RTIP",
        "--velocity",
        "--degrees",
    ]));
    let (header, rows) = csv(&out);
    assert_eq!(
        header[6..],
        [
            "w_distal_x",
            "w_distal_y",
            "w_distal_z",
            "w_proximal_x",
            "w_proximal_y",
            "w_proximal_z"
        ]
    );
    assert!(rows[0][6..].iter().all(String::is_empty));
    assert!(rows[300][6..].iter().all(String::is_empty));
    // Plug-in Gait's Y-X-Z: R_prox^T R_dist = V_y(a1) V_x(a2) V_z(a3), so
    // in proximal coordinates w_y = a1' - a3' sin(a2) (the x turn keeps
    // the y axis; the z axis, turned by a2 about x, has y part -sin a2).
    // The angle rates by central differences of the angle columns must
    // agree with the rotation's own central difference to the order of the
    // step (120 Hz).
    let mut worst: f64 = 0.0;
    let mut peak: f64 = 0.0;
    for i in 1..300 {
        let (b, a, n) = (angles(&rows[i - 1]), angles(&rows[i]), angles(&rows[i + 1]));
        let rate = |k: usize| (n[k] - b[k]) * 60.0;
        let want = rate(0) - rate(2) * a[1].to_radians().sin();
        let w: f64 = rows[i][10].parse().unwrap();
        worst = worst.max((want - w).abs());
        peak = peak.max(w.abs());
    }
    eprintln!("knee: w_proximal_y vs angle rates: worst {worst:.3} deg/s, peak {peak:.1} deg/s");
    assert!(worst < 0.005 * peak, "{worst} of {peak}");
}

#[test]
fn compare_sequences_ranks_the_hip_and_a_shoulder_abduction() {
    let out = ok(&run_no_stdin(&[
        "joint-angles",
        &gait(),
        "--proximal",
        PELVIS,
        "--distal",
        "RFEO,RFEA,RFEL,RFEP",
        "--compare-sequences",
    ]));
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 14, "{out}");
    assert!(lines[0].starts_with("| rank | sequence |"));
    // Cardan sequences first: the hip's middle angles stay far from 90;
    // every Euler sequence comes within 3 degrees of its lock.
    for line in &lines[2..8] {
        assert!(line.contains("| Cardan |"), "{out}");
    }
    for line in &lines[8..] {
        assert!(line.contains("| Euler |"), "{out}");
    }
    assert!(lines[2].starts_with("| 1 | YXZ | Cardan |"), "{out}");
}

/// A synthetic shoulder abduction: the humerus turns about the thorax's
/// anterior x axis (ISB thorax: x anterior, y up, z right) from 0 to 90
/// degrees, one degree a frame, written as a marker CSV.
fn abduction_csv() -> PathBuf {
    let mut text = String::from("frame,time");
    for seg in ["THX", "HUM"] {
        for m in ["O", "X", "Y", "Z"] {
            for c in ["x", "y", "z"] {
                text.push_str(&format!(",{seg}{m}_{c}"));
            }
        }
    }
    text.push('\n');
    for i in 0..=90 {
        let (s, c) = f64::from(i).to_radians().sin_cos();
        // Rx(theta) e_y and Rx(theta) e_z.
        let axes = [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]];
        let thorax = [
            [0.0, 0.0, 1000.0],
            [100.0, 0.0, 1000.0],
            [0.0, 100.0, 1000.0],
            [0.0, 0.0, 1100.0],
        ];
        let o = [0.0, 1300.0, 150.0];
        let mut row = format!("{},{}", i + 1, f64::from(i) / 100.0);
        for p in thorax {
            row.push_str(&format!(",{},{},{}", p[0], p[1], p[2]));
        }
        row.push_str(&format!(",{},{},{}", o[0], o[1], o[2]));
        for a in axes {
            row.push_str(&format!(
                ",{},{},{}",
                o[0] + 100.0 * a[0],
                o[1] + 100.0 * a[1],
                o[2] + 100.0 * a[2]
            ));
        }
        text.push_str(&row);
        text.push('\n');
    }
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("abduction.csv");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn compare_sequences_on_a_shoulder_abduction_to_90_degrees() {
    let file = abduction_csv();
    let out = ok(&run_no_stdin(&[
        "joint-angles",
        file.to_str().unwrap(),
        "--proximal",
        "THXO,THXX,THXY,THXZ",
        "--distal",
        "HUMO,HUMX,HUMY,HUMZ",
        "--compare-sequences",
    ]));
    eprintln!("{out}");
    let rows: Vec<Vec<&str>> = out
        .lines()
        .skip(2)
        .map(|l| l.split('|').map(str::trim).collect())
        .collect();
    let rank = |seq: &str| rows.iter().position(|r| r[2] == seq).unwrap();
    let closest = |seq: &str| rows[rank(seq)][4].parse::<f64>().unwrap();
    // A turn about x alone: the four Cardan sequences with x first or last
    // keep their middle angle at 0, 90 degrees from lock, and rank first;
    // x in the middle (YXZ, ZXY) reaches lock at 90; the Euler sequences
    // with x in the middle (YXY, ZXZ) start at lock (0), those with x
    // outside (XYX, XZX) never leave it.
    for seq in ["XYZ", "XZY", "YZX", "ZYX"] {
        assert!(rank(seq) < 4, "{seq}: {out}");
        assert!((closest(seq) - 90.0).abs() < 1e-6, "{seq}: {out}");
    }
    for seq in ["YXZ", "ZXY", "YXY", "ZXZ", "XYX", "XZX"] {
        assert!(closest(seq) < 1e-6, "{seq}: {out}");
    }
    // YXY (the ISB shoulder sequence) spends its first 10 frames within
    // 10 degrees of lock (0 to 9 degrees of elevation) and 11 of 91 frames
    // have an elevation of 10 or less.
    assert_eq!(rows[rank("YXY")][5], format!("{:.1}%", 100.0 * 11.0 / 91.0));
    assert_eq!(rows[rank("XYX")][5], "100.0%");
    // With --plot the summary figure.
    let svg = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("compare.svg");
    ok(&run_no_stdin(&[
        "joint-angles",
        file.to_str().unwrap(),
        "--proximal",
        "THXO,THXX,THXY,THXZ",
        "--distal",
        "HUMO,HUMX,HUMY,HUMZ",
        "--compare-sequences",
        "--plot",
        svg.to_str().unwrap(),
    ]));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("YXY"));
}

#[test]
fn velocity_without_times_is_a_one_line_error() {
    // The abduction CSV without its frame and time columns: rows have no
    // time, and no --rate is given.
    let text = std::fs::read_to_string(abduction_csv()).unwrap();
    let stripped: String = text
        .lines()
        .map(|l| l.splitn(3, ',').nth(2).unwrap().to_string() + "\n")
        .collect();
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("abduction-no-time.csv");
    std::fs::write(&path, stripped).unwrap();
    let args = [
        "joint-angles",
        path.to_str().unwrap(),
        "--sequence",
        "xyz",
        "--proximal",
        "THXO,THXX,THXY,THXZ",
        "--distal",
        "HUMO,HUMX,HUMY,HUMZ",
        "--velocity",
    ];
    let out = run_no_stdin(&args);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("error: --velocity needs the time of every frame"),
        "{err}"
    );
    // With --rate it works: the abduction is 1 degree a frame about x, at
    // 100 Hz 100 deg/s about the distal and proximal x.
    let mut with = args.to_vec();
    with.extend(["--rate", "100", "--degrees"]);
    let (_, rows) = csv(&ok(&run_no_stdin(&with)));
    for r in &rows[1..90] {
        let w: Vec<f64> = r[6..].iter().map(|c| c.parse().unwrap()).collect();
        for (k, want) in [100.0, 0.0, 0.0, 100.0, 0.0, 0.0].iter().enumerate() {
            assert!((w[k] - want).abs() < 1e-9, "{r:?}");
        }
    }
}
