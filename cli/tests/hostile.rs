//! Hostile inputs and output safety for `rotseq joint-angles` (the
//! "Hostile trajectory files" and "Output files" rows of docs/BAD_INPUT.md):
//! memory bombs from lying C3D headers, truncation, header/parameter
//! mismatches, duplicate and NUL-padded labels, file-type
//! detection, huge CSV headers, lines and cells, control characters in
//! messages, refused geometry, and outputs that are the input or each
//! other. The bomb cases run under `prlimit --as` (256 MiB of address
//! space) where prlimit exists, so an allocation sized from a lying header
//! fails the test.
//!
//! `ROTSEQ_BOMB_DIR=DIR cargo test -p rotseq-cli --test hostile -- --ignored`
//! writes the bomb files to DIR for scripts/measure_hostile.sh.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

mod common;

use common::{BIN, SAMPLE_HIP, data};

/// Address-space limit for the bomb runs.
const AS_LIMIT: &str = "--as=268435456";

fn sample() -> Vec<u8> {
    fs::read(data("c3d-org-sample03/gait-pig-nz.c3d")).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("hostile");
    fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Runs the binary, under prlimit when it is installed; returns the output
/// and the wall time.
fn run(args: &[&str]) -> (Output, Duration) {
    let limited = Path::new("/usr/bin/prlimit").exists();
    let mut cmd = if limited {
        let mut c = Command::new("/usr/bin/prlimit");
        c.arg(AS_LIMIT).arg(BIN);
        c
    } else {
        Command::new(BIN)
    };
    let start = Instant::now();
    let out = cmd.args(args).output().expect("run rotseq");
    (out, start.elapsed())
}

/// The hip of the sample: markers of the sample's pelvis and right femur.
fn hip(file: &Path, extra: &[&str]) -> (Output, Duration) {
    let mut args = vec!["joint-angles", file.to_str().unwrap()];
    args.extend_from_slice(&SAMPLE_HIP);
    args.extend_from_slice(extra);
    run(&args)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn rows(o: &Output) -> usize {
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .count()
        .saturating_sub(1)
}

/// A refusal: exit 1, one `error:` line of at most 400 characters with no
/// control characters, containing `needle`; nothing on stdout.
fn refused(o: &Output, needle: &str) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(o.stdout.is_empty());
    assert!(e.starts_with("error: ") && e.ends_with('\n'), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    let line = e.trim_end();
    assert!(line.chars().count() <= 400, "{} chars: {line}", line.len());
    assert!(!line.chars().any(char::is_control), "{line:?}");
    assert!(line.contains(needle), "{line}");
}

/// Sets header word `w` (1-based, little-endian: the sample is Intel).
fn word(b: &mut [u8], w: usize, v: u16) {
    b[2 * w - 2..2 * w].copy_from_slice(&v.to_le_bytes());
}

/// Byte offset of the data of parameter GROUP:NAME in the sample (a walk
/// of the parameter section written here, independent of the reader).
fn param(b: &[u8], group: &str, name: &str) -> usize {
    let mut p = 512 + 4;
    let mut groups = Vec::new();
    let mut params = Vec::new();
    loop {
        let n = usize::from((b[p] as i8).unsigned_abs());
        let id = b[p + 1] as i8;
        if n == 0 {
            break;
        }
        let nm = String::from_utf8_lossy(&b[p + 2..p + 2 + n]).to_string();
        let off = usize::from(u16::from_le_bytes([b[p + 2 + n], b[p + 3 + n]]));
        if id < 0 {
            groups.push((-id, nm));
        } else {
            let q = p + 4 + n;
            let nd = usize::from(b[q + 1]);
            params.push((id, nm, q + 2 + nd));
        }
        if off == 0 {
            break;
        }
        p = p + 2 + n + off;
    }
    let g = groups.iter().find(|(_, n)| n == group).unwrap().0;
    params
        .iter()
        .find(|(id, n, _)| *id == g && n == name)
        .unwrap()
        .2
}

/// The bomb files, each an edit of the sample.
fn bombs() -> Vec<(&'static str, Vec<u8>)> {
    let s = sample();
    let edit = |f: &dyn Fn(&mut Vec<u8>)| {
        let mut b = s.clone();
        f(&mut b);
        b
    };
    vec![
        (
            "points-65535-frames-65535.c3d",
            edit(&|b| {
                word(b, 2, 65535);
                word(b, 4, 1);
                word(b, 5, 65535);
            }),
        ),
        (
            "analog-per-channel-65535.c3d",
            edit(&|b| word(b, 10, 65535)),
        ),
        (
            "points-1500-frames-65535.c3d",
            edit(&|b| {
                word(b, 2, 1500);
                word(b, 4, 1);
                word(b, 5, 65535);
            }),
        ),
        (
            "analog-used-32767.c3d",
            edit(&|b| {
                let at = param(b, "ANALOG", "USED");
                b[at..at + 2].copy_from_slice(&32767i16.to_le_bytes());
            }),
        ),
        (
            "analog-used-minus-1.c3d",
            edit(&|b| {
                let at = param(b, "ANALOG", "USED");
                b[at..at + 2].copy_from_slice(&(-1i16).to_le_bytes());
            }),
        ),
    ]
}

#[test]
fn memory_bombs_are_clear_errors_before_any_allocation() {
    let expect = [
        "header word 2 (points per frame) is 65535 but POINT:USED is 85",
        "header word 3 (analog samples per frame) is 270 but ANALOG:USED x header word 10 (samples per channel) is 1179630",
        "header word 2 (points per frame) is 1500 but POINT:USED is 85",
        "header word 3 (analog samples per frame) is 270 but ANALOG:USED x header word 10 (samples per channel) is 491505",
        "ANALOG:USED is -1: a channel count cannot be negative",
    ];
    for ((name, bytes), needle) in bombs().into_iter().zip(expect) {
        let path = tmp(name);
        fs::write(&path, bytes).unwrap();
        let (o, t) = hip(&path, &[]);
        refused(&o, needle);
        assert!(t < Duration::from_secs(10), "{name}: {t:?}");
    }
}

#[test]
fn truncation_is_an_error_or_with_allow_partial_a_warning() {
    let s = sample();
    // 150 whole frames of 2440 bytes after the 37 blocks before the data.
    let cut = tmp("cut-150.c3d");
    fs::write(&cut, &s[..18944 + 150 * 2440]).unwrap();
    let (o, _) = hip(&cut, &[]);
    refused(
        &o,
        "truncated: the header says 301 frames but the file holds 150 whole frames; nothing written (--allow-partial",
    );
    let (o, _) = hip(&cut, &["--allow-partial"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&o), 150);
    assert!(
        stderr(&o).starts_with("warning: ") && stderr(&o).contains("150 whole frames"),
        "{}",
        stderr(&o)
    );
    // A CSV cut inside its last row.
    let mut text = csv(&SEG, 10);
    text.truncate(text.len() - 4);
    let cut_csv = tmp("cut.csv");
    fs::write(&cut_csv, text).unwrap();
    let (o, _) = angles(&cut_csv, &[]);
    refused(
        &o,
        "truncated: the file ends inside the row of line 11, after 9 whole rows; nothing written",
    );
    let (o, _) = angles(&cut_csv, &["--allow-partial"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&o), 9);
    assert!(stderr(&o).starts_with("warning: "), "{}", stderr(&o));
    // A cut inside a frame: the partial frame is not read.
    let mid = tmp("cut-mid.c3d");
    fs::write(&mid, &s[..18944 + 150 * 2440 + 1000]).unwrap();
    let (o, _) = hip(&mid, &["--allow-partial"]);
    assert_eq!(rows(&o), 150);
}

#[test]
fn header_points_against_point_used_is_an_error() {
    let mut b = sample();
    word(&mut b, 2, 1000);
    let path = tmp("points-1000.c3d");
    fs::write(&path, b).unwrap();
    let (o, _) = hip(&path, &[]);
    refused(
        &o,
        "header word 2 (points per frame) is 1000 but POINT:USED is 85",
    );
}

/// The sample with label `k` (0-based) of POINT:LABELS replaced by `label`
/// (padded with `pad` to the 30 bytes of a label).
fn relabel(k: usize, label: &str, pad: u8) -> Vec<u8> {
    let mut b = sample();
    let at = param(&b, "POINT", "LABELS") + 30 * k;
    let mut l = label.as_bytes().to_vec();
    l.resize(30, pad);
    b[at..at + 30].copy_from_slice(&l);
    b
}

#[test]
fn duplicate_labels_are_named_and_padding_is_trimmed() {
    // Label 0 is RKNE, label 6 is RASI: a second RASI.
    let path = tmp("dup.c3d");
    fs::write(&path, relabel(0, "RASI", b' ')).unwrap();
    let (o, _) = hip(&path, &[]);
    refused(
        &o,
        "marker `RASI` is in the file twice (point 1 and point 7)",
    );
    // RASI padded with NUL bytes instead of spaces still matches.
    let path = tmp("nul.c3d");
    fs::write(&path, relabel(6, "RASI", 0)).unwrap();
    let (o, _) = hip(&path, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&o), 301);
}

#[test]
fn wrong_parameter_type_is_one_line() {
    let mut b = sample();
    // The type byte of POINT:USED (two bytes before its dimension count).
    let at = param(&b, "POINT", "USED");
    b[at - 3] = 7;
    let path = tmp("type.c3d");
    fs::write(&path, b).unwrap();
    let (o, _) = hip(&path, &[]);
    refused(&o, "a parameter type byte is not -1, 1, 2 or 4");
}

/// A CSV of `markers` 4-marker segments, all frames the identity frame.
fn csv(labels: &[&str], frames: usize) -> String {
    let mut s = String::from("frame");
    for l in labels {
        s.push_str(&format!(",{l}_x,{l}_y,{l}_z"));
    }
    s.push('\n');
    let pos = |l: &str| match l.chars().last() {
        Some('X') => "1,0,0",
        Some('Y') => "0,1,0",
        Some('Z') => "0,0,1",
        _ => "0,0,0",
    };
    for f in 1..=frames {
        s.push_str(&f.to_string());
        for l in labels {
            s.push(',');
            s.push_str(pos(l));
        }
        s.push('\n');
    }
    s
}

const SEG: [&str; 8] = ["RPSO", "RPSX", "RPSY", "RPSZ", "DO", "DX", "DY", "DZ"];

fn angles(file: &Path, extra: &[&str]) -> (Output, Duration) {
    let mut args = vec![
        "joint-angles",
        file.to_str().unwrap(),
        "--sequence",
        "ZXY",
        "--proximal",
        "RPSO,RPSX,RPSY,RPSZ",
        "--distal",
        "DO,DX,DY,DZ",
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn csv_detection_by_content_and_extension() {
    // First column RPSO_x: second byte `P`, as in RPSI, LPSI, SPINE.
    let body = csv(&SEG, 200);
    for name in ["rpsi", "rpsi.csv", "rpsi.txt", "rpsi.dat"] {
        let path = tmp(name);
        fs::write(&path, &body).unwrap();
        let (o, _) = angles(&path, &[]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert_eq!(rows(&o), 200);
    }
    let text = tmp("notes");
    fs::write(&text, "Trial notes\nThe subject walked twice.\n".repeat(20)).unwrap();
    let (o, _) = angles(&text, &[]);
    refused(&o, "not a C3D, CSV or TRC trajectory file: its first line");
    let (o, t) = angles(Path::new("/dev/zero"), &[]);
    refused(
        &o,
        "/dev/zero: not a C3D, CSV or TRC trajectory file: binary content (byte 1 is 0x00)",
    );
    assert!(t < Duration::from_secs(5));
    // A C3D named .csv, and a CSV named .c3d.
    let c3d_as_csv = tmp("sample.csv");
    fs::write(&c3d_as_csv, sample()).unwrap();
    let (o, _) = angles(&c3d_as_csv, &[]);
    refused(&o, "named as a CSV but it holds binary content");
    let csv_as_c3d = tmp("table.c3d");
    fs::write(&csv_as_c3d, &body).unwrap();
    let (o, _) = angles(&csv_as_c3d, &[]);
    refused(
        &o,
        "named `.c3d` but its second byte is 0x72, not the C3D signature 0x50",
    );
}

#[test]
fn huge_csv_headers_are_linear() {
    // 100 000 `*_x` columns: no marker at all.
    let mut h: Vec<String> = (0..100_000).map(|i| format!("M{i}_x")).collect();
    let path = tmp("100k-x.csv");
    fs::write(&path, format!("{}\n", h.join(","))).unwrap();
    let (o, t) = angles(&path, &[]);
    refused(&o, "no LABEL_x,LABEL_y,LABEL_z columns");
    assert!(t < Duration::from_secs(10), "{t:?}");
    // 33 333 complete markers plus the eight wanted at the end.
    h.clear();
    for i in 0..33_333 {
        h.extend(["x", "y", "z"].map(|a| format!("M{i}_{a}")));
    }
    let base = csv(&SEG, 3);
    let mut lines = base.lines();
    let header = format!("{},{}", lines.next().unwrap(), h.join(","));
    let zeros = ",0".repeat(h.len());
    let mut text = header + "\n";
    for l in lines {
        text.push_str(l);
        text.push_str(&zeros);
        text.push('\n');
    }
    let path = tmp("100k-markers.csv");
    fs::write(&path, text).unwrap();
    let (o, t) = angles(&path, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&o), 3);
    assert!(t < Duration::from_secs(10), "{t:?}");
    // An unknown label among them: bounded suggestions, quickly.
    let (o, t) = run(&[
        "joint-angles",
        path.to_str().unwrap(),
        "--sequence",
        "ZXY",
        "--proximal",
        "M1,M2,M3,NOPE",
        "--distal",
        "DO,DX,DY,DZ",
    ]);
    refused(&o, "no marker `NOPE` in the file; closest labels:");
    assert!(t < Duration::from_secs(10), "{t:?}");
}

#[test]
fn huge_lines_cells_and_labels_are_bounded_and_quoted() {
    // A 20 MB cell: refused at the line limit, not echoed.
    let mut text = csv(&SEG, 2);
    text.push_str(&"7".repeat(20 << 20));
    text.push('\n');
    let path = tmp("huge-cell.csv");
    fs::write(&path, text).unwrap();
    let (o, _) = angles(&path, &[]);
    refused(
        &o,
        "line 4: the line is longer than 8388608 bytes (the limit)",
    );
    // A 70 KB unknown label asked for: quoted cut, suggestions bounded.
    let label = "Q".repeat(70_000);
    let path = tmp("small.csv");
    fs::write(&path, csv(&SEG, 2)).unwrap();
    let prox = format!("{label},RPSX,RPSY,RPSZ");
    let (o, _) = run(&[
        "joint-angles",
        path.to_str().unwrap(),
        "--sequence",
        "ZXY",
        "--proximal",
        &prox,
        "--distal",
        "DO,DX,DY,DZ",
    ]);
    refused(&o, "no marker `QQQQ");
    assert!(stderr(&o).contains("…"));
    // Control characters and a quoted newline in a cell (after the first
    // 512 bytes, which must read as text) are escaped.
    let mut text = csv(&SEG, 20);
    assert!(text.len() > 512);
    text.push_str("21,\"\x1b[31m\nred\0\",0,0");
    text.push_str(&",0".repeat(SEG.len() * 3 - 3));
    text.push('\n');
    let path = tmp("control.csv");
    fs::write(&path, text).unwrap();
    let (o, _) = angles(&path, &[]);
    refused(
        &o,
        "column `RPSO_x` holds `\\u{1b}[31m\\nred\\u{0}`, not a finite number",
    );
}

#[test]
fn a_frame_the_geometry_refuses_is_a_missing_row() {
    // Frame 2: RPSX on the origin.
    let mut text = String::new();
    for (i, l) in csv(&SEG, 3).lines().enumerate() {
        if i == 2 {
            text.push_str(&l.replacen(",0,0,0,1,0,0,", ",0,0,0,0,0,0,", 1));
        } else {
            text.push_str(l);
        }
        text.push('\n');
    }
    let path = tmp("coincident.csv");
    fs::write(&path, text).unwrap();
    let (o, _) = angles(&path, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 4);
    assert_eq!(lines[2], "2,,,,,missing");
    assert!(lines[1].ends_with(",none") && lines[3].ends_with(",none"));
    assert_eq!(
        stderr(&o),
        "1 of 3 frame(s) refused by the segment geometry: written with empty angles and lock `missing` \
         (1 proximal, first frame 2: marker 2 of the segment coincides with its origin (marker 1), so it gives no axis direction)\n"
    );
    let (o, _) = angles(&path, &["--strict"]);
    refused(
        &o,
        "frame 2: proximal segment (RPSO,RPSX,RPSY,RPSZ): marker 2",
    );
}

#[test]
fn outputs_never_destroy_the_input_or_each_other() {
    let dir = tmp("out");
    fs::create_dir_all(&dir).unwrap();
    let input = dir.join("trial.c3d");
    fs::write(&input, sample()).unwrap();
    let before = fs::read(&input).unwrap();
    // --output the input, spelled differently.
    let spelled = dir.join(".").join("trial.c3d");
    let (o, _) = hip(&input, &["--output", spelled.to_str().unwrap()]);
    refused(&o, "is the input file; refusing to overwrite it");
    let (o, _) = hip(&input, &["--plot", input.to_str().unwrap()]);
    refused(&o, "--plot");
    assert_eq!(fs::read(&input).unwrap(), before);
    // --plot equal to --output.
    let csv_out = dir.join("hip.csv");
    fs::write(&csv_out, "old\n").unwrap();
    let (o, _) = hip(
        &input,
        &[
            "--output",
            csv_out.to_str().unwrap(),
            "--plot",
            dir.join("..").join("out").join("hip.csv").to_str().unwrap(),
        ],
    );
    refused(&o, "are the same file");
    assert_eq!(fs::read(&csv_out).unwrap(), b"old\n");
    // A --plot that cannot be written leaves the old CSV as it was.
    let (o, _) = hip(
        &input,
        &[
            "--output",
            csv_out.to_str().unwrap(),
            "--plot",
            dir.join("no-such-dir").join("hip.svg").to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(fs::read(&csv_out).unwrap(), b"old\n");
    // Success replaces both, and leaves no temporary file behind.
    let svg = dir.join("hip.svg");
    let (o, _) = hip(
        &input,
        &[
            "--output",
            csv_out.to_str().unwrap(),
            "--plot",
            svg.to_str().unwrap(),
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        fs::read_to_string(&csv_out)
            .unwrap()
            .starts_with("frame,time,")
    );
    assert!(fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    let names: Vec<String> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(!names.iter().any(|n| n.contains(".rotseq-")), "{names:?}");
}

#[test]
fn plot_with_time_at_f64_max_finishes() {
    let mut text = String::from("time");
    for l in SEG {
        text.push_str(&format!(",{l}_x,{l}_y,{l}_z"));
    }
    text.push('\n');
    let row = csv(&SEG, 1)
        .lines()
        .nth(1)
        .unwrap()
        .split_once(',')
        .unwrap()
        .1
        .to_string();
    for t in ["0", "1", "1.7976931348623157e308"] {
        text.push_str(&format!("{t},{row}\n"));
    }
    let path = tmp("max-time.csv");
    fs::write(&path, text).unwrap();
    let svg = tmp("max-time.svg");
    let (o, t) = angles(&path, &["--plot", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(t < Duration::from_secs(10), "{t:?}");
    assert!(fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

#[test]
fn seeded_mutants_through_the_binary_under_a_memory_limit() {
    // 40 mutants of S (the mocap mutation test runs 500 in-process with a
    // counting allocator; these check the command's exit and stderr).
    let s = sample();
    let mut state: u64 = 16;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as usize
    };
    let (mut ok, mut refused_n) = (0, 0);
    for i in 0..40 {
        let mut m = s.clone();
        match i % 4 {
            0 => word(&mut m, 1 + next() % 12, next() as u16),
            1 => m.truncate(next() % s.len()),
            2 => {
                let at = 512 + next() % (18944 - 512);
                m[at] = next() as u8;
            }
            _ => {
                let at = next() % 512;
                m[at] = next() as u8;
            }
        }
        let path = tmp(&format!("mutant-{i}.c3d"));
        fs::write(&path, &m).unwrap();
        let (o, t) = hip(&path, &["--allow-partial"]);
        assert!(t < Duration::from_secs(10), "mutant {i}: {t:?}");
        match o.status.code() {
            Some(0) => ok += 1,
            Some(1) => {
                let e = stderr(&o);
                assert_eq!(e.lines().count(), 1, "mutant {i}: {e}");
                let line = e.trim_end();
                assert!(line.starts_with("error: "), "mutant {i}: {line}");
                assert!(line.chars().count() <= 400, "mutant {i}: {line}");
                assert!(!line.chars().any(char::is_control), "mutant {i}: {line:?}");
                refused_n += 1;
            }
            other => panic!("mutant {i}: exit {other:?}: {}", stderr(&o)),
        }
    }
    assert!(ok > 0 && refused_n > 0, "{ok} read, {refused_n} refused");
}

/// Writes the bomb files, a 100k-column header and a 1M-frame CSV to
/// `$ROTSEQ_BOMB_DIR` for scripts/measure_hostile.sh.
#[test]
#[ignore = "writes measurement files; run by scripts/measure_hostile.sh"]
fn write_bomb_files() {
    let Ok(dir) = std::env::var("ROTSEQ_BOMB_DIR") else {
        panic!("set ROTSEQ_BOMB_DIR");
    };
    let dir = PathBuf::from(dir);
    fs::create_dir_all(&dir).unwrap();
    for (name, bytes) in bombs() {
        fs::write(dir.join(name), bytes).unwrap();
    }
    fs::write(dir.join("sample.c3d"), sample()).unwrap();
    let h: Vec<String> = (0..100_000).map(|i| format!("M{i}_x")).collect();
    fs::write(dir.join("header-100k-x.csv"), format!("{}\n", h.join(","))).unwrap();
    fs::write(dir.join("frames-1M.csv"), csv(&SEG, 1_000_000)).unwrap();
    fs::write(dir.join("frames-1k.csv"), csv(&SEG, 1_000)).unwrap();
}
