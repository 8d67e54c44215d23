//! `rotseq joint-angles A.c3d B.c3d ... --output-dir DIR`: the single-file run of `joint_angles.rs` over many trials, in parallel.
//!
//! Every file gets the same [`Job`] (parsed once, before anything is read)
//! and its own output DIR/<stem>.<ext>, written by the very function a
//! single run uses ([`run_file`]), so each output is byte for byte what
//! `rotseq joint-angles FILE --output DIR/<stem>.<ext>` writes. A file that
//! fails is one `error: FILE: ...` line on stderr and leaves nothing in DIR
//! (its output is staged and only renamed into place when complete); the
//! others go on. Two files with the same stem would write one output, so
//! they are refused before anything runs.

use crate::joint_angles::{Destinations, Failure, Format, JointAnglesArgs, job, run_file, usage};
use rayon::prelude::*;
use std::collections::HashMap;
use std::ffi::OsStr;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The output of each file in `dir`: DIR/<stem>.<ext>.
///
/// # Errors
/// A file without a name, or two files with the same stem (a usage error,
/// before anything runs).
fn targets(files: &[PathBuf], dir: &Path, ext: &str) -> Result<Vec<PathBuf>, Failure> {
    let mut seen: HashMap<&OsStr, &Path> = HashMap::new();
    let mut out = Vec::with_capacity(files.len());
    for file in files {
        let stem = file.file_stem().ok_or_else(|| {
            usage(format!(
                "FILE {} has no file name to name its output after",
                file.display()
            ))
        })?;
        let mut name = stem.to_os_string();
        name.push(".");
        name.push(ext);
        let target = dir.join(name);
        if let Some(first) = seen.insert(stem, file) {
            return Err(usage(format!(
                "{} and {} have the same stem `{}`: both would be written to {}; rename one or run them separately",
                first.display(),
                file.display(),
                stem.to_string_lossy(),
                target.display()
            )));
        }
        out.push(target);
    }
    Ok(out)
}

/// `--output-dir`: every FILE to DIR/<stem>.<ext>, in parallel. Failed
/// files are named on stderr as they finish; the error (exit 1) counts
/// them.
pub fn run(args: &JointAnglesArgs) -> Result<(), Failure> {
    let Some(dir) = args.output_dir.as_deref() else {
        return Err(usage("--output-dir is not given".into()));
    };
    for (flag, given) in [
        ("--plot", args.plot.is_some()),
        ("--plot-velocity", args.plot_velocity.is_some()),
    ] {
        if given {
            return Err(usage(format!(
                "{flag} draws one trial and is not for --output-dir; run that FILE alone with --output to plot it"
            )));
        }
    }
    let job = job(args)?;
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => {
            return Err(Failure(
                format!("--output-dir {} is not a directory", dir.display()),
                1,
            ));
        }
        Err(e) => {
            return Err(Failure(format!("--output-dir {}: {e}", dir.display()), 1));
        }
    }
    let format = args.format.unwrap_or(Format::Csv);
    let ext = if args.compare_sequences {
        "md"
    } else {
        format.extension()
    };
    let targets = targets(&args.files, dir, ext)?;
    let failures = AtomicUsize::new(0);
    args.files
        .par_iter()
        .zip(&targets)
        .for_each(|(file, target)| {
            let to = Destinations {
                output: Some(target),
                format,
                plot: None,
                plot_velocity: None,
                progress: false,
            };
            let shown = file.display();
            let mut lines = Vec::new();
            let result = run_file(args, &job, file, &to, &mut |l| {
                lines.push(format!("{shown}: {l}"));
            });
            if let Err(Failure(msg, _)) = result {
                failures.fetch_add(1, Ordering::Relaxed);
                // The readers' messages start with the path already.
                let named = format!("{shown}: ");
                if msg.starts_with(&named) {
                    lines.push(format!("error: {msg}"));
                } else {
                    lines.push(format!("error: {named}{msg}"));
                }
            }
            // One file's lines together, whichever thread finishes first.
            let mut err = io::stderr().lock();
            for l in lines {
                let _ = writeln!(err, "{l}");
            }
        });
    match failures.into_inner() {
        0 => Ok(()),
        n => Err(Failure(
            format!(
                "{n} of {} file(s) failed (named above); the others were written to {}",
                args.files.len(),
                dir.display()
            ),
            1,
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_are_named_by_stem_and_a_stem_twice_is_refused() {
        let files: Vec<PathBuf> = ["a/walk.c3d", "b/run.csv"].map(PathBuf::from).to_vec();
        let t = targets(&files, Path::new("out"), "mot").unwrap_or_else(|_| panic!());
        assert_eq!(
            t,
            [PathBuf::from("out/walk.mot"), PathBuf::from("out/run.mot")]
        );
        let files: Vec<PathBuf> = ["a/walk.c3d", "b/walk.csv"].map(PathBuf::from).to_vec();
        let Err(Failure(msg, code)) = targets(&files, Path::new("out"), "csv") else {
            panic!("same stem accepted")
        };
        assert_eq!(code, 2);
        assert_eq!(
            msg,
            "a/walk.c3d and b/walk.csv have the same stem `walk`: both would be written to out/walk.csv; rename one or run them separately"
        );
    }
}
