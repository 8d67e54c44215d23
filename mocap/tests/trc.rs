//! The TRC reader through `markers::load` and `load_bytes`: a TRC written
//! here from the c3d.org sample's markers reads back as those markers; the
//! fixtures of tests/data/opensim (hand-written in mm and m, and one written
//! by OpenSim 4.6's TRCFileAdapter) read as the values in them; each kind
//! of malformed file is its own one-line error.

use nalgebra::Vector3;
use rotseq_mocap::markers::{MarkerError, Trial, load, load_bytes, read_all};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(name)
}

fn strings(labels: &[&str]) -> Vec<String> {
    labels.iter().map(|s| s.to_string()).collect()
}

/// A TRC of `trial`'s markers, positions divided by `per_mm` (1 for mm,
/// 1000 for m), each number in Rust's shortest round-trip form; a missing
/// marker alternates between empty cells and `NaN`.
fn to_trc(trial: &Trial, rate: f64, units: &str, per_mm: f64) -> String {
    let n = trial.labels.len();
    let mut s = String::new();
    writeln!(s, "PathFileType\t4\t(X/Y/Z)\tsample.trc").unwrap();
    writeln!(s, "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames").unwrap();
    let rows = trial.frames.len();
    let first = trial.frames[0];
    writeln!(
        s,
        "{rate}\t{rate}\t{rows}\t{n}\t{units}\t{rate}\t{first}\t{rows}"
    )
    .unwrap();
    write!(s, "Frame#\tTime").unwrap();
    for l in &trial.labels {
        write!(s, "\t{l}\t\t").unwrap();
    }
    write!(s, "\n\t").unwrap();
    for m in 1..=n {
        write!(s, "\tX{m}\tY{m}\tZ{m}").unwrap();
    }
    s.push_str("\n\n");
    for row in 0..rows {
        write!(s, "{}\t{}", trial.frames[row], trial.times[row].unwrap()).unwrap();
        for (m, p) in trial.points.iter().enumerate() {
            match p[row] {
                Some(v) => {
                    for x in v.iter() {
                        write!(s, "\t{}", x / per_mm).unwrap();
                    }
                }
                None if (row + m) % 2 == 0 => s.push_str("\t\t\t"),
                None => s.push_str("\tNaN\tNaN\tNaN"),
            }
        }
        s.push('\n');
    }
    s
}

#[test]
fn a_trc_of_the_c3d_markers_reads_back_as_them() {
    let all = read_all(&data("c3d-org-sample03/gait-pig-nz.c3d")).unwrap();
    let c3d = &all.trial;
    let missing = c3d.points.iter().flatten().filter(|p| p.is_none()).count();
    assert!(missing > 100, "the sample has gaps to carry: {missing}");
    let trc = to_trc(c3d, all.rate, "mm", 1.0);

    // Through a file (load) and from memory (load_bytes), by extension and
    // by content alone.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let file = dir.join("gait-pig-nz.trc");
    std::fs::write(&file, &trc).unwrap();
    let from_file = load(&file, &c3d.labels, None).unwrap();
    let from_bytes = load_bytes(Path::new("noext"), trc.as_bytes(), &c3d.labels, None).unwrap();
    for t in [&from_file, &from_bytes] {
        assert_eq!(t.labels, c3d.labels);
        assert_eq!(t.frames, c3d.frames);
        assert_eq!(t.times, c3d.times);
        assert_eq!(
            t.points, c3d.points,
            "exact: shortest round-trip digits in mm"
        );
    }

    // In metres: each value divided by 1000 and multiplied back, two
    // roundings of at most half an ulp each.
    let trc_m = to_trc(c3d, all.rate, "m", 1000.0);
    let m = load_bytes(Path::new("m.trc"), trc_m.as_bytes(), &c3d.labels, None).unwrap();
    for (a, b) in m.points.iter().flatten().zip(c3d.points.iter().flatten()) {
        match (a, b) {
            (Some(a), Some(b)) => {
                for (x, y) in a.iter().zip(b.iter()) {
                    assert!((x - y).abs() <= 2.0 * f64::EPSILON * y.abs(), "{x} vs {y}");
                }
            }
            (None, None) => {}
            _ => panic!("a missing marker differs: {a:?} vs {b:?}"),
        }
    }
}

#[test]
fn the_mm_and_m_fixtures_read_as_the_same_millimetres() {
    let labels = strings(&["SACR", "LASI", "RASI"]);
    let mm = load(&data("opensim/walk-mm.trc"), &labels, None).unwrap();
    let m = load(&data("opensim/walk-m.trc"), &labels, None).unwrap();
    assert_eq!(mm.frames, [10, 11, 12, 13]);
    assert_eq!(mm.times, [Some(0.09), Some(0.1), Some(0.11), Some(0.12)]);
    // The numbers in walk-mm.trc.
    assert_eq!(
        mm.marker("LASI").unwrap()[0],
        Some(Vector3::new(125.5, -118.25, 951.75))
    );
    assert_eq!(
        mm.marker("SACR").unwrap(),
        [
            Some(Vector3::new(-40.5, 2.25, 975.5)),
            None,
            Some(Vector3::new(-20.0, 2.75, 976.0)),
            Some(Vector3::new(-10.25, 3.0, 976.5)),
        ]
    );
    assert_eq!(mm.marker("RASI").unwrap()[3], None, "NaN cells");
    assert_eq!(m.frames, mm.frames);
    assert_eq!(m.times, mm.times);
    for (a, b) in m.points.iter().flatten().zip(mm.points.iter().flatten()) {
        match (a, b) {
            (Some(a), Some(b)) => assert!((a - b).abs().max() <= 1e-12 * b.norm(), "{a} {b}"),
            (None, None) => {}
            _ => panic!("{a:?} vs {b:?}"),
        }
    }
}

#[test]
fn a_trc_written_by_opensim_reads_as_its_values() {
    let t = load(
        &data("opensim/opensim-4.6-adapter.trc"),
        &strings(&["PELO", "RFEO", "LTOE"]),
        None,
    )
    .unwrap();
    // OpenSim renumbers frames from 1 and writes 16 significant digits.
    assert_eq!(t.frames, [1, 2, 3]);
    assert_eq!(
        t.times,
        [Some(2.491666666666667), Some(2.5), Some(2.508333333333333)]
    );
    assert_eq!(t.points[0][0], Some(Vector3::new(116.44, 1072.125, 839.5)));
    assert_eq!(
        t.points[1],
        [
            Some(Vector3::new(99.25, 955.75, 1040.0)),
            Some(Vector3::new(100.0, 956.0, -1041.5)),
            None
        ]
    );
    assert_eq!(t.points[2][0], None, "`nan` cells");
    assert_eq!(t.points[2][2], Some(Vector3::new(311.0, 12.5, 55.125)));
}

/// The header of a TRC of markers A, B in mm with `frames` announced.
fn header(frames: &str, markers: &str, units: &str) -> String {
    format!(
        "PathFileType\t4\t(X/Y/Z)\tt.trc\n\
         DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n\
         100\t100\t{frames}\t{markers}\t{units}\t100\t1\t2\n\
         Frame#\tTime\tA\t\t\tB\t\t\t\n\
         \t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n\n"
    )
}

fn good() -> String {
    header("2", "2", "mm") + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\t5\t6\n"
}

fn read(text: &str, wanted: &[&str]) -> Result<Trial, MarkerError> {
    load_bytes(Path::new("t.trc"), text.as_bytes(), &strings(wanted), None)
}

/// The message of reading `text`, checked to be one short line.
fn error(text: &str, wanted: &[&str]) -> (MarkerError, String) {
    let Err(e) = read(text, wanted) else {
        panic!("read: {text:?}");
    };
    let msg = e.to_string();
    assert!(msg.chars().count() <= 400, "{msg}");
    assert!(!msg.chars().any(char::is_control), "{msg:?}");
    (e, msg)
}

#[test]
fn malformed_files_are_each_their_own_error() {
    assert!(read(&good(), &["A", "B"]).is_ok());
    let cases: Vec<(String, &str)> = vec![
        (
            good().replace("\t2\tmm\t", "\t3\tmm\t"),
            "t.trc: not a readable TRC file: line 4: 2 marker labels, but NumMarkers (line 3) is 3",
        ),
        (
            good().replace("2\t0.01\t1\t2\t3\t4\t5\t6\n", "2\t0.01\t1\t2\t3\t4\t5\n"),
            "t.trc: not a readable TRC file: line 8: 7 cells, but Frame#, Time and 2 markers make 8",
        ),
        (
            good().replace(
                "2\t0.01\t1\t2\t3\t4\t5\t6\n",
                "2\t0.01\t1\t2\t3\t4\t5\t6\t7\n",
            ),
            "t.trc: not a readable TRC file: line 8: 9 cells, but Frame#, Time and 2 markers make 8",
        ),
        (
            good().replace("1\t0\t1\t2\t3\t4\t5\t6", "1\t0\t1\t2\t3\t4\t5x\t6"),
            "t.trc: line 7: column `B Y2` holds `5x`, not a finite number",
        ),
        (
            good().replace("1\t0\t1\t2\t3", "1\t0\tinf\t2\t3"),
            "t.trc: line 7: column `A X1` holds `inf`, not a finite number",
        ),
        (
            good().replace("2\t0.01\t", "2\tsoon\t"),
            "t.trc: line 8: column `Time` holds `soon`, not a finite number",
        ),
        (
            good().replace("2\t0.01\t", "2.5\t0.01\t"),
            "t.trc: line 8: the frame column holds `2.5`, not a whole number",
        ),
        (
            good().replace("2\t0.01\t", "\t0.01\t"),
            "t.trc: line 8: the frame column holds ``, not a whole number",
        ),
        (
            header("2", "2", "inch") + "1\t0\t1\t2\t3\t4\t5\t6\n",
            "t.trc: not a readable TRC file: line 3: Units is `inch`, not mm, cm or m",
        ),
        (
            header("2", "two", "mm"),
            "t.trc: not a readable TRC file: line 3: NumMarkers is `two`, not a whole number",
        ),
        (
            header("-1", "2", "mm"),
            "t.trc: not a readable TRC file: line 3: NumFrames is `-1`, not a whole number",
        ),
        (
            good().replace("Units\t", "Unit\t"),
            "t.trc: not a readable TRC file: line 2: no Units key",
        ),
        (
            good().replace("100\t100\t2\t2\tmm\t100\t1\t2\n", "100\t100\t2\t2\tmm\n"),
            "t.trc: not a readable TRC file: line 3: 5 values for the 8 keys of line 2",
        ),
        (
            good().replace("Frame#\tTime", "Time\tFrame#"),
            "t.trc: not a readable TRC file: line 4: the labels line starts `Time`, `Frame#`, not `Frame#`, `Time`",
        ),
        (
            good().replace("\t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n", "1\t0\t1\t2\t3\t4\t5\t6\n"),
            "t.trc: not a readable TRC file: line 5: a data row where the X1 Y1 Z1 ... line should be",
        ),
        (
            good().split_inclusive('\n').take(3).collect(),
            "t.trc: not a readable TRC file: line 4: the file ends before the Frame# Time labels line",
        ),
        (
            good()
                .replace("1\t0\t1\t2\t3", "1\t0\t1e308\t2\t3")
                .replace("mm", "m"),
            "t.trc: not a readable TRC file: line 7: marker `A` is not finite in millimetres (1e308 x 1000)",
        ),
        (
            good().replace("PathFileType", "PathFileType4"),
            "t.trc: not a C3D, CSV or TRC trajectory file: named `.trc` but it does not start with `PathFileType`",
        ),
    ];
    for (text, expected) in &cases {
        let (_, msg) = error(text, &["A", "B"]);
        assert_eq!(&msg, expected);
    }
    let (_, msg) = error(&good().replace("\tB\t", "\tA\t"), &["A"]);
    assert_eq!(
        msg,
        "t.trc: marker `A` is in the file twice (label 1 of line 4 and label 2 of line 4); rename one"
    );
    let (e, msg) = error(&good(), &["C"]);
    assert!(matches!(e, MarkerError::UnknownLabel { .. }), "{msg}");
    assert_eq!(msg, "no marker `C` in the file; closest labels: A, B");
}

#[test]
fn cut_and_lying_files_keep_the_whole_rows() {
    // Fewer rows than NumFrames: truncated, the rows present kept. A
    // NumFrames of 4e15 reserves at most CAPACITY_HINT rows.
    for frames in ["3", "4000000000000000"] {
        match read(
            &good().replace("100\t2\t2\tmm", &format!("100\t{frames}\t2\tmm")),
            &["A"],
        ) {
            Err(MarkerError::Truncated {
                expected,
                present: 2,
                partial,
                ..
            }) => {
                assert_eq!(expected.to_string(), frames);
                assert_eq!(partial.frames, [1, 2]);
                assert!(partial.points[0].capacity() <= rotseq_mocap::markers::trc::CAPACITY_HINT);
            }
            other => panic!("{other:?}"),
        }
    }
    // Cut inside the last line.
    let text = good();
    let (e, msg) = error(&text[..text.len() - 4], &["A"]);
    match e {
        MarkerError::CsvCut {
            line: 8, partial, ..
        } => assert_eq!(partial.frames, [1]),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        msg,
        "t.trc: truncated: the file ends inside the row of line 8, after 1 whole rows"
    );
    // More rows than NumFrames are all read.
    let more = good().replace("100\t2\t2\tmm", "100\t1\t2\tmm");
    assert_eq!(read(&more, &["A"]).unwrap().frames, [1, 2]);
}

#[test]
fn limits_on_lines_and_cells() {
    let long_cell = good().replace("1\t0\t1\t", &format!("1\t0\t{}1\t", "0".repeat(5000)));
    let (_, msg) = error(&long_cell, &["A"]);
    assert_eq!(
        msg,
        "t.trc: line 7: cell 3 is 5001 bytes long, more than 4096 (the limit)"
    );
    // A line of 9 MiB without a line feed is refused after 8 MiB.
    let mut huge = header("2", "2", "mm").into_bytes();
    huge.resize(huge.len() + (9 << 20), b'1');
    let e = load_bytes(Path::new("t.trc"), &huge, &strings(&["A"]), None).unwrap_err();
    assert_eq!(
        e.to_string(),
        "t.trc: line 7: the line is longer than 8388608 bytes (the limit)"
    );
    // Empty, binary and blank-line-only files.
    for (bytes, expected) in [
        (
            &b""[..],
            "t.trc: not a C3D, CSV or TRC trajectory file: the `.trc` file is empty",
        ),
        (
            &b"PathFileType\0"[..],
            "t.trc: not a C3D, CSV or TRC trajectory file: named `.trc` but it holds binary content (byte 13 is 0x00)",
        ),
    ] {
        let e = load_bytes(Path::new("t.trc"), bytes, &strings(&["A"]), None).unwrap_err();
        assert_eq!(e.to_string(), expected);
    }
    let header_only = header("0", "2", "mm");
    let t = read(&header_only, &["A"]).unwrap();
    assert!(t.frames.is_empty());
}
