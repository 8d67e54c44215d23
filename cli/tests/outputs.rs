//! Outputs of every kind and exit statuses that tell (the "Output files"
//! and "Exit status" rows of docs/BAD_INPUT.md): devices, FIFOs, standard
//! output and `-` written directly and never replaced, `/dev/full`'s error
//! reported, a `--plot` that is a directory refused before `--output` is
//! touched, a marker named twice refused before the file is read, and a run
//! in which no frame yields an angle exiting 1.
//!
//! Nothing here depends on permissions, so it passes as root (CI) and as a
//! normal user alike.

#![cfg(unix)]

use std::fs::{self, File, OpenOptions};
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::thread;
use std::time::Duration;

mod common;

use common::{BIN, data, run_no_stdin, stderr, stdout};

/// The right hip of the c3d.org sample, Plug-in Gait's bone markers.
const HIP: [&str; 6] = [
    "--preset",
    "pig-right-hip",
    "--proximal",
    "PELO,PELA,PELL,PELP",
    "--distal",
    "RFEO,RFEA,RFEL,RFEP",
];

fn sample() -> String {
    data("c3d-org-sample03/gait-pig-nz.c3d")
        .to_str()
        .unwrap()
        .to_string()
}

/// `joint-angles` on the sample's right hip with `extra`.
fn hip(extra: &[&str]) -> Output {
    let file = sample();
    let mut args = vec!["joint-angles", file.as_str()];
    args.extend_from_slice(&HIP);
    args.extend_from_slice(extra);
    run_no_stdin(&args)
}

/// The CSV the hip writes to stdout without `--output` (the reference the
/// other outputs must equal byte for byte).
fn reference_csv() -> Vec<u8> {
    let o = hip(&[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.starts_with(b"frame,time,"));
    assert_eq!(o.stdout.iter().filter(|&&b| b == b'\n').count(), 302);
    o.stdout
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn dev_null_stays_a_character_device() {
    let null = Path::new("/dev/null");
    assert!(
        fs::symlink_metadata(null)
            .unwrap()
            .file_type()
            .is_char_device()
    );
    let o = hip(&["--output", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
    assert!(o.stdout.is_empty());
    let after = fs::symlink_metadata(null).unwrap();
    assert!(after.file_type().is_char_device(), "{after:?}");
    // No temporary file was made next to it.
    let leftovers: Vec<_> = fs::read_dir("/dev")
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(".rotseq-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // Also as the plot (a character device may take two outputs), and for
    // `emit`.
    let o = hip(&["--output", "-", "--plot", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = hip(&["--output", "/dev/null", "--plot", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    let o = run_no_stdin(&["emit", "c", "--sequences", "XYZ", "--out", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        fs::symlink_metadata(null)
            .unwrap()
            .file_type()
            .is_char_device()
    );
}

#[test]
fn dev_full_is_an_error_with_the_path_and_the_os_message() {
    let full = Path::new("/dev/full");
    assert!(
        fs::symlink_metadata(full)
            .unwrap()
            .file_type()
            .is_char_device(),
        "this test needs /dev/full"
    );
    let o = hip(&["--output", "/dev/full"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.starts_with("error: writing /dev/full: No space left on device"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        fs::symlink_metadata(full)
            .unwrap()
            .file_type()
            .is_char_device()
    );
    // A plot on /dev/full with a regular --output: the CSV is not replaced.
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("hip.csv");
    fs::write(&csv, "old\n").unwrap();
    let o = hip(&["--output", s(&csv), "--plot", "/dev/full"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).starts_with("error: writing /dev/full: No space left on device"),
        "{}",
        stderr(&o)
    );
    assert_eq!(fs::read(&csv).unwrap(), b"old\n");
    let o = run_no_stdin(&["emit", "numpy", "--sequences", "XYZ", "--out", "/dev/full"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).starts_with("error: writing /dev/full: No space left on device"),
        "{}",
        stderr(&o)
    );
}

/// Opens `fifo` for writing without blocking and closes it, so a reader
/// still waiting in `open` is released (fails harmlessly when none is).
fn release(fifo: &Path) {
    const O_NONBLOCK: i32 = 0o4000;
    let _ = OpenOptions::new()
        .write(true)
        .custom_flags(O_NONBLOCK)
        .open(fifo);
}

#[test]
fn a_fifo_is_written_not_replaced_and_its_reader_gets_the_csv() {
    let expected = reference_csv();
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("angles.fifo");
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo");
    assert!(made.success());
    let path = fifo.clone();
    let reader = thread::spawn(move || {
        let mut got = Vec::new();
        File::open(&path).unwrap().read_to_end(&mut got).unwrap();
        got
    });
    let o = hip(&["--output", s(&fifo)]);
    // A run that failed before opening the FIFO must not hang the test.
    while !reader.is_finished() {
        release(&fifo);
        thread::sleep(Duration::from_millis(10));
    }
    assert!(o.status.success(), "{}", stderr(&o));
    let got = reader.join().unwrap();
    assert_eq!(got.len(), expected.len());
    assert!(got == expected, "the FIFO's reader got another CSV");
    assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    let names: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(names.len(), 1, "no temporary file: {names:?}");
}

#[test]
fn dash_dev_stdout_and_proc_self_fd_are_standard_output() {
    let expected = reference_csv();
    for out in ["-", "/dev/stdout", "/proc/self/fd/1"] {
        let o = hip(&["--output", out]);
        assert!(o.status.success(), "{out}: {}", stderr(&o));
        assert!(o.stdout == expected, "{out}: another CSV on stdout");
    }
    // `--plot -` puts the SVG on stdout when the CSV goes to a file.
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("hip.csv");
    let o = hip(&["--output", s(&csv), "--plot", "-"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).starts_with("<svg"));
    assert!(fs::read(&csv).unwrap() == expected);
    // `emit --out -` is stdout too.
    let o = run_no_stdin(&["emit", "c", "--sequences", "XYZ", "--out", "-"]);
    let plain = run_no_stdin(&["emit", "c", "--sequences", "XYZ"]);
    assert!(o.status.success() && plain.status.success());
    assert!(!o.stdout.is_empty() && o.stdout == plain.stdout);
}

#[test]
fn dev_stdout_on_a_regular_file_is_appended_to_not_replaced() {
    let expected = reference_csv();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("log.txt");
    fs::write(&log, "before\n").unwrap();
    let ino = |p: &Path| std::os::unix::fs::MetadataExt::ino(&fs::metadata(p).unwrap());
    let inode = ino(&log);
    // As a shell's `>> log.txt` would give it.
    let appending = OpenOptions::new().append(true).open(&log).unwrap();
    let mut args = vec!["joint-angles".to_string(), sample()];
    args.extend(HIP.iter().map(|a| a.to_string()));
    args.extend(["--output".into(), "/dev/stdout".into()]);
    let o = Command::new(BIN)
        .args(&args)
        .stdout(Stdio::from(appending))
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let mut want = b"before\n".to_vec();
    want.extend_from_slice(&expected);
    assert!(fs::read(&log).unwrap() == want, "appended, not replaced");
    assert_eq!(
        ino(&log),
        inode,
        "the same file, not a new one renamed over it"
    );
}

#[test]
fn two_outputs_on_standard_output_are_refused() {
    for extra in [
        &["--plot", "-"][..],
        &["--output", "-", "--plot", "-"],
        &["--output", "-", "--plot", "/dev/stdout"],
    ] {
        let o = hip(extra);
        assert_eq!(o.status.code(), Some(1), "{extra:?}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{extra:?}: nothing written");
        let e = stderr(&o);
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(
            e.contains("both write to standard output") || e.contains("are the same file"),
            "{extra:?}: {e}"
        );
    }
}

#[test]
fn a_plot_that_is_a_directory_leaves_the_old_csv_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("hip.csv");
    fs::write(&csv, "old\n").unwrap();
    let files = dir.path().join("files");
    fs::create_dir(&files).unwrap();
    let o = hip(&["--output", s(&csv), "--plot", s(&files)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(
        stderr(&o),
        format!(
            "error: --plot {} is a directory; give a file name\n",
            files.display()
        )
    );
    assert_eq!(fs::read(&csv).unwrap(), b"old\n");
    assert!(files.is_dir());
    assert_eq!(fs::read_dir(&files).unwrap().count(), 0);
    assert_eq!(
        fs::read_dir(dir.path()).unwrap().count(),
        2,
        "no temporary file"
    );
    // --output a directory, likewise.
    let o = hip(&["--output", s(&files)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is a directory"), "{}", stderr(&o));
}

#[test]
fn a_symlink_to_a_regular_file_keeps_the_link_and_replaces_the_target() {
    let expected = reference_csv();
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.csv");
    let link = dir.path().join("link.csv");
    fs::write(&target, "old\n").unwrap();
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = hip(&["--output", s(&link)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(fs::read(&target).unwrap() == expected);
}

#[test]
fn a_marker_named_twice_is_refused_before_the_file_is_read() {
    // The file does not exist: the definition is refused first.
    let missing = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no-such-trial.c3d");
    for (side, markers, label) in [
        ("proximal", "PELO,PELO,PELL,PELP", "PELO"),
        ("proximal", "PELO,PELO,PELO,PELO", "PELO"),
        ("distal", "RFEO,RFEA,RFEL,RFEA", "RFEA"),
    ] {
        let (proximal, distal) = if side == "proximal" {
            (markers, "RFEO,RFEA,RFEL,RFEP")
        } else {
            ("PELO,PELA,PELL,PELP", markers)
        };
        let o = run_no_stdin(&[
            "joint-angles",
            s(&missing),
            "--preset",
            "pig-right-hip",
            "--proximal",
            proximal,
            "--distal",
            distal,
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(o.stdout.is_empty());
        let e = stderr(&o);
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(
            e.starts_with(&format!(
                "error: {side} segment (--{side} {markers}): marker `{label}` is named twice"
            )),
            "{e}"
        );
    }
}

/// A CSV of `frames` frames: a three-marker proximal segment PO, PA, PP
/// (collinear in the frames `collinear` selects) and a four-marker distal
/// one DO, DX, DY, DZ on the lab axes.
fn three_marker_csv(frames: usize, collinear: impl Fn(usize) -> bool) -> String {
    let mut text = String::from("frame");
    for l in ["PO", "PA", "PP", "DO", "DX", "DY", "DZ"] {
        text.push_str(&format!(",{l}_x,{l}_y,{l}_z"));
    }
    text.push('\n');
    for f in 1..=frames {
        let pp = if collinear(f) { "0,0,2" } else { "1,0,0" };
        text.push_str(&format!("{f},0,0,0,0,0,1,{pp},0,0,0,1,0,0,0,1,0,0,0,1\n"));
    }
    text
}

fn run_csv(path: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "joint-angles",
        s(path),
        "--sequence",
        "ZXY",
        "--proximal",
        "PO,PA,PP",
        "--proximal-axes",
        "z,x",
        "--distal",
        "DO,DX,DY,DZ",
    ];
    args.extend_from_slice(extra);
    run_no_stdin(&args)
}

#[test]
fn a_run_in_which_no_frame_yields_an_angle_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("hip.csv");
    fs::write(&csv, "old\n").unwrap();
    // Axis markers in the wrong order: left-handed in all 301 frames.
    let file = sample();
    let o = run_no_stdin(&[
        "joint-angles",
        &file,
        "--preset",
        "pig-right-hip",
        "--proximal",
        "PELO,PELL,PELA,PELP",
        "--distal",
        "RFEO,RFEA,RFEL,RFEP",
        "--output",
        s(&csv),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 2, "{e}");
    assert!(
        lines[0].starts_with(
            "301 of 301 frame(s) refused by the segment geometry (301 proximal, first frame "
        ) && lines[0].contains("left-handed"),
        "{e}"
    );
    assert_eq!(
        lines[1],
        "error: no frame yields an angle: all 301 frame(s) are missing a marker or refused by the segment geometry; nothing written"
    );
    assert_eq!(fs::read(&csv).unwrap(), b"old\n", "nothing written");

    // Collinear markers in every frame of a CSV; stdout gets nothing.
    let all = dir.path().join("collinear.csv");
    fs::write(&all, three_marker_csv(5, |_| true)).unwrap();
    let o = run_csv(&all, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    let e = stderr(&o);
    assert!(
        e.starts_with("5 of 5 frame(s) refused by the segment geometry (5 proximal, first frame 1: the segment's markers are collinear"),
        "{e}"
    );
    assert!(e.contains("collinear"), "{e}");
    assert!(e.ends_with("error: no frame yields an angle: all 5 frame(s) are missing a marker or refused by the segment geometry; nothing written\n"), "{e}");

    // One good frame of three: exit 0 with the summary, 1 with --strict.
    let some = dir.path().join("some.csv");
    fs::write(&some, three_marker_csv(3, |f| f != 2)).unwrap();
    let o = run_csv(&some, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let rows: Vec<&str> = out.lines().collect();
    assert_eq!(rows.len(), 4);
    assert_eq!(rows[1], "1,,,,,missing");
    assert!(rows[2].ends_with(",none"), "{out}");
    assert!(
        stderr(&o).starts_with("2 of 3 frame(s) refused by the segment geometry: written with empty angles and lock `missing` (2 proximal, first frame 1: "),
        "{}",
        stderr(&o)
    );
    let o = run_csv(&some, &["--strict"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(o.stdout.is_empty());
}

#[test]
fn a_socket_is_a_one_line_error_and_stays_a_socket() {
    let dir = tempfile::tempdir().unwrap();
    let sock = dir.path().join("angles.sock");
    let _listener = std::os::unix::net::UnixListener::bind(&sock).unwrap();
    let o = hip(&["--output", s(&sock)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // open(2) cannot open a socket: ENXIO.
    assert_eq!(
        stderr(&o).lines().collect::<Vec<_>>(),
        [format!(
            "error: opening --output {}: No such device or address (os error 6)",
            sock.display()
        )]
    );
    assert!(fs::symlink_metadata(&sock).unwrap().file_type().is_socket());
}

#[test]
fn the_other_modes_exit_1_when_no_frame_yields_an_angle() {
    let file = sample();
    // Against the lab axes, and the sequence comparison.
    for extra in [
        &["--sequence", "ZXY", "--proximal", "lab"][..],
        &["--compare-sequences", "--proximal", "PELO,PELL,PELA,PELP"],
    ] {
        let mut args = vec!["joint-angles", file.as_str()];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--distal", "RFEO,RFEL,RFEA,RFEP"]);
        let o = run_no_stdin(&args);
        assert_eq!(o.status.code(), Some(1), "{extra:?}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{extra:?}");
        let e = stderr(&o);
        assert!(
            e.ends_with("error: no frame yields an angle: all 301 frame(s) are missing a marker or refused by the segment geometry; nothing written\n")
                || e == "error: no frame of the trial has both segments: nothing to compare\n",
            "{extra:?}: {e}"
        );
    }
}
