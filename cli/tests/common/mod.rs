//! Helpers shared by the integration tests of the `rotseq` binary.

use std::io::Write;
use std::process::{Command, Output, Stdio};
use std::thread;

/// The binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_rotseq");

/// Runs the binary with `args`, feeding `stdin` from a thread (so large
/// inputs and outputs cannot deadlock).
pub fn run(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(BIN)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn rotseq");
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
