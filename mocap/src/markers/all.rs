//! Every point of a C3D file with the frame rate, for callers that want the whole file (the Python `read_c3d`).

use super::c3d::{Select, read_points};
use super::{FileKind, MarkerError, SNIFF_BYTES, Trial, detect};
use std::fs::File;
use std::io::{self, Read};
use std::path::Path;

/// All points of a C3D file.
#[derive(Debug)]
pub struct AllPoints {
    /// Every point, in file order: `trial.labels[m]` is the file's label of
    /// point m (trimmed; a point without a label is `point M`, 1-based; a
    /// label the file holds twice appears twice).
    pub trial: Trial,
    /// The header's point frame rate in Hz (0 when the file gives none).
    pub rate: f64,
}

/// Reads every point of the C3D file `path` through the bounded reader
/// that [`super::load`] uses, with the same rules (the residual rule for a
/// missing point, the header checked against the parameters and the file
/// length, a cut file a [`MarkerError::Truncated`]). A file that
/// [`detect`] does not take for a C3D is an error
/// ([`MarkerError::NotTrajectory`], or [`MarkerError::NotC3d`] for a CSV).
///
/// ```
/// use rotseq_mocap::markers::read_all;
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR"))
///     .join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d");
/// let all = read_all(&file).unwrap();
/// assert_eq!((all.trial.labels.len(), all.trial.frames.len(), all.rate), (85, 301, 120.0));
/// ```
pub fn read_all(path: &Path) -> Result<AllPoints, MarkerError> {
    let io_err = |error| MarkerError::Io {
        path: path.to_path_buf(),
        error,
    };
    let mut file = File::open(path).map_err(io_err)?;
    let meta = file.metadata().map_err(io_err)?;
    let mut prefix = Vec::with_capacity(SNIFF_BYTES);
    (&mut file)
        .take(SNIFF_BYTES as u64)
        .read_to_end(&mut prefix)
        .map_err(io_err)?;
    let not_c3d = |why: &str| MarkerError::NotC3d {
        path: path.to_path_buf(),
        why: why.into(),
    };
    match detect(path, &prefix)? {
        FileKind::C3d if meta.is_file() => {}
        FileKind::C3d => {
            return Err(not_c3d(
                "a C3D file must be a regular file (it is read by offset)",
            ));
        }
        FileKind::Csv => {
            return Err(not_c3d(
                "its first bytes are text (a CSV?); read_all reads C3D files only",
            ));
        }
        FileKind::Trc => {
            return Err(not_c3d(
                "it is a TRC file (it starts with `PathFileType`); read_all reads C3D files only",
            ));
        }
    }
    // Read from the start again: `read_points` seeks by offset.
    let file = File::open(path).map_err(io_err)?;
    let (trial, rate) = read_points(path, io::BufReader::new(file), meta.len(), Select::All)?;
    Ok(AllPoints { trial, rate })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::markers::load;
    use std::path::PathBuf;

    fn sample() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d")
    }

    #[test]
    fn all_points_equal_those_load_reads() {
        let all = read_all(&sample()).unwrap();
        let t = &all.trial;
        assert_eq!(t.labels.len(), 85);
        assert_eq!(t.frames.first(), Some(&300));
        assert_eq!(t.frames.last(), Some(&600));
        assert_eq!(all.rate, 120.0);
        // The same points as load gives for a few labels, missing ones included.
        let some: Vec<String> = ["PELO", "RFEO", "RHipAngles", "LTOE"]
            .map(String::from)
            .to_vec();
        let l = load(&sample(), &some, None).unwrap();
        assert_eq!(l.frames, t.frames);
        assert_eq!(l.times, t.times);
        for label in &some {
            let m = t.labels.iter().position(|x| x == label).unwrap();
            assert_eq!(l.marker(label).unwrap(), t.points[m].as_slice(), "{label}");
        }
        let missing: usize = t.points.iter().flatten().filter(|p| p.is_none()).count();
        assert!(missing > 0, "the sample has missing points");
    }

    #[test]
    fn a_csv_or_a_missing_file_is_an_error() {
        let csv = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/arm-at-rest.csv");
        let e = read_all(&csv).unwrap_err().to_string();
        assert!(e.contains("not a C3D file"), "{e}");
        let e = read_all(Path::new("/nonexistent/x.c3d")).unwrap_err();
        assert!(matches!(e, MarkerError::Io { .. }), "{e}");
    }
}
