//! Helpers shared by the integration tests of the `rotseq` binary.

// Each test binary includes this module and uses a part of it.
#![allow(dead_code)]

use rotseq::Form;
use std::io::Write;
use std::path::PathBuf;
use std::process::{Child, Command, Output, Stdio};
use std::thread;

/// The binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_rotseq");

/// Starts the binary with `args`, stdin, stdout and stderr piped.
pub fn spawn(args: &[&str]) -> Child {
    Command::new(BIN)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn rotseq")
}

/// Runs the binary with `args`, feeding `stdin` from a thread (so large
/// inputs and outputs cannot deadlock).
pub fn run(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = spawn(args);
    let mut input = child.stdin.take().unwrap();
    let data = stdin.to_vec();
    let writer = thread::spawn(move || {
        // The child may stop reading early (on an error); that is fine.
        let _ = input.write_all(&data);
    });
    let out = child.wait_with_output().expect("wait for rotseq");
    writer.join().unwrap();
    out
}

/// Runs the binary with `args` and no stdin (reads of it see end of file).
pub fn run_no_stdin(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("run rotseq")
}

/// The captured stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}

/// The captured stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("stderr is UTF-8")
}

/// The command-line flags that select `form`.
pub fn form_flags(form: Form) -> Vec<&'static str> {
    match form {
        Form::FrameIntrinsic => vec![],
        Form::FrameExtrinsic => vec!["--extrinsic"],
        Form::VectorIntrinsic => vec!["--vector"],
        Form::VectorExtrinsic => vec!["--vector", "--extrinsic"],
    }
}

/// The file `name` of the repository's tests/data.
pub fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(name)
}

/// Parses the CSV that `joint-angles` writes: header and rows of fields.
pub fn csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

/// The `joint-angles` options for the hip of the c3d.org sample
/// (tests/data/c3d-org-sample03/gait-pig-nz.c3d) from its raw markers: the
/// pelvis from SACR, RASI, LASI, the right femur from Plug-in Gait's.
pub const SAMPLE_HIP: [&str; 8] = [
    "--preset",
    "hip",
    "--proximal",
    "SACR,RASI,LASI",
    "--proximal-axes",
    "z,x",
    "--distal",
    "RFEO,RFEA,RFEL,RFEP",
];
