//! `cargo run --release -p rotseq-accuracy > ACCURACY.md`: measures and
//! prints the accuracy report.

use rotseq_accuracy::report::{self, Config};
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    match report::run(&Config::FULL) {
        Ok(text) => {
            let mut out = std::io::stdout().lock();
            if out
                .write_all(text.as_bytes())
                .and_then(|()| out.flush())
                .is_err()
            {
                return ExitCode::FAILURE;
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
