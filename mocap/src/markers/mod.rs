//! Marker trajectories in: C3D files and CSV files of `LABEL_x,LABEL_y,LABEL_z` columns.
//!
//! [`load`] reads only the markers asked for, in the order asked; a position
//! is `None` in a frame where the marker is missing (C3D: residual word
//! negative, see [`c3d_point_missing`]; CSV: an empty or NaN cell). Positions
//! are in the file's units and lab (global) coordinates, as the segment
//! frames of [`crate::segment`] expect them.

mod c3d;
mod csv;

pub use c3d::c3d_point_missing;

use nalgebra::Vector3;
use std::error::Error;
use std::fmt;
use std::io;
use std::path::{Path, PathBuf};

/// The trajectories of the markers asked for, in the order asked.
#[derive(Debug)]
pub struct Trial {
    /// The labels asked for, in that order and spelled as asked (the file
    /// may differ in case or padding): `labels[m]` names `points[m]`.
    pub labels: Vec<String>,
    /// Frame number of each row (C3D: from the file's first frame; CSV: the
    /// `frame` column, or the row number from 1).
    pub frames: Vec<i64>,
    /// Time of each row in seconds, when known (C3D: (frame - 1) / rate;
    /// CSV: the `time` column, or (frame - 1) / the rate given to [`load`]).
    pub times: Vec<Option<f64>>,
    /// `points[m][row]`: marker m (in the order asked) in that row, or
    /// `None` where it is missing.
    pub points: Vec<Vec<Option<Vector3<f64>>>>,
}

impl Trial {
    /// The trajectory of the marker asked for as `label` (exactly as it was
    /// asked), if it was.
    pub fn marker(&self, label: &str) -> Option<&[Option<Vector3<f64>>]> {
        self.labels
            .iter()
            .position(|l| l == label)
            .map(|m| self.points[m].as_slice())
    }
}

/// Why the markers could not be read. Each message is one line and starts
/// with the file's path where one is involved.
#[derive(Debug)]
pub enum MarkerError {
    /// Opening or reading the file failed.
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        error: io::Error,
    },
    /// The C3D reader refused the file.
    C3d {
        /// The file.
        path: PathBuf,
        /// The reader's error; `None` when it failed without one (it
        /// panicked on a truncated or corrupt file, which [`load`] catches).
        /// Boxed: c3dio's error is over a hundred bytes.
        error: Option<Box<c3dio::C3dParseError>>,
    },
    /// A C3D file with more point labels than points of data.
    C3dLabels {
        /// The file.
        path: PathBuf,
        /// Labels in the POINT group.
        labels: usize,
        /// Points of data per frame.
        points: usize,
    },
    /// The CSV reader failed: a malformed header or row.
    Csv {
        /// The file.
        path: PathBuf,
        /// Whether the header row was being read.
        header: bool,
        /// The reader's error (with its position).
        error: ::csv::Error,
    },
    /// A CSV cell that is neither empty, NaN nor a finite number.
    NotANumber {
        /// The file.
        path: PathBuf,
        /// 1-based line of the row.
        line: u64,
        /// The column's header.
        column: String,
        /// The cell's text.
        text: String,
    },
    /// A CSV `frame` cell that is not a whole number.
    FrameNotWhole {
        /// The file.
        path: PathBuf,
        /// 1-based line of the row.
        line: u64,
        /// The cell's text.
        text: String,
    },
    /// A label the file does not have, with the closest ones it does.
    UnknownLabel {
        /// The label asked for.
        label: String,
        /// The file's closest labels, best first.
        closest: Vec<String>,
    },
}

impl fmt::Display for MarkerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MarkerError::Io { path, error } => write!(f, "reading {}: {error}", path.display()),
            MarkerError::C3d {
                path,
                error: Some(e),
            } => write!(f, "{}: not a readable C3D file: {e}", path.display()),
            MarkerError::C3d { path, error: None } => write!(
                f,
                "{}: not a readable C3D file (the C3D reader failed on its contents)",
                path.display()
            ),
            MarkerError::C3dLabels {
                path,
                labels,
                points,
            } => write!(
                f,
                "{}: {labels} labels but data for {points} points",
                path.display()
            ),
            MarkerError::Csv {
                path,
                header: true,
                error,
            } => write!(f, "{}: reading the header: {error}", path.display()),
            MarkerError::Csv {
                path,
                header: false,
                error,
            } => write!(f, "{}: {error}", path.display()),
            MarkerError::NotANumber {
                path,
                line,
                column,
                text,
            } => write!(
                f,
                "{}: line {line}: column `{column}` holds `{text}`, not a finite number",
                path.display()
            ),
            MarkerError::FrameNotWhole { path, line, text } => write!(
                f,
                "{}: line {line}: the frame column holds `{text}`, not a whole number",
                path.display()
            ),
            MarkerError::UnknownLabel { label, closest } => {
                write!(f, "no marker `{label}` in the file")?;
                if closest.is_empty() {
                    write!(f, " (it has no markers)")
                } else {
                    write!(f, "; closest labels: {}", closest.join(", "))
                }
            }
        }
    }
}

// The messages above already include the underlying error's text, so
// `source` is left unset: a reporter that walks the chain would print it
// twice.
impl Error for MarkerError {}

/// Edit distance between `a` and `b`, ignoring ASCII case.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().map(|c| c.to_ascii_uppercase()).collect();
    let b: Vec<char> = b.chars().map(|c| c.to_ascii_uppercase()).collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// How many labels an unknown-label error lists.
const CLOSEST: usize = 5;

/// The file's labels closest to `label` (edit distance, ignoring case;
/// labels that contain it or that it contains count as closer), best first.
pub fn closest_labels<'a>(label: &str, labels: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let up = label.to_ascii_uppercase();
    let mut scored: Vec<(usize, &str)> = labels
        .into_iter()
        .map(|l| {
            let lu = l.to_ascii_uppercase();
            let d = distance(label, l);
            let contained = !lu.is_empty() && (lu.contains(&up) || up.contains(&lu));
            (if contained { d.min(1) } else { d }, l)
        })
        .collect();
    scored.sort();
    scored.dedup_by(|a, b| a.1 == b.1);
    scored
        .into_iter()
        .take(CLOSEST)
        .map(|(_, l)| l.to_string())
        .collect()
}

/// Finds each of `wanted` in `labels` (exact match after trimming, then
/// ignoring ASCII case).
fn resolve(wanted: &[String], labels: &[String]) -> Result<Vec<usize>, MarkerError> {
    wanted
        .iter()
        .map(|w| {
            labels
                .iter()
                .position(|l| l == w)
                .or_else(|| labels.iter().position(|l| l.eq_ignore_ascii_case(w)))
                .ok_or_else(|| MarkerError::UnknownLabel {
                    label: w.clone(),
                    closest: closest_labels(w, labels.iter().map(String::as_str)),
                })
        })
        .collect()
}

/// Reads `wanted` from `path`: C3D when the name ends in `.c3d` (any case)
/// or the file starts like one, CSV otherwise. `rate` (Hz) gives CSV rows a
/// time when the file has no `time` column.
///
/// ```
/// use rotseq_mocap::markers::load;
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/arm-at-rest.csv");
/// let trial = load(&file, &["THXO".into(), "HUMX".into()], None).unwrap();
/// assert_eq!(trial.frames.len(), 100);
/// assert!(trial.marker("HUMX").unwrap()[45].is_none(), "missing in frames 45-49");
/// ```
pub fn load(path: &Path, wanted: &[String], rate: Option<f64>) -> Result<Trial, MarkerError> {
    let bytes = std::fs::read(path).map_err(|error| MarkerError::Io {
        path: path.to_path_buf(),
        error,
    })?;
    let c3d_name = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("c3d"));
    // A C3D file's second byte is 0x50, the C3D signature.
    let c3d_magic = bytes.len() >= 512 && bytes[1] == 0x50;
    if c3d_name || c3d_magic {
        c3d::load(path, &bytes, wanted)
    } else {
        csv::load(path, &bytes, wanted, rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_labels_rank_by_distance() {
        let labels = ["RFEO", "RFEA", "LFEO", "PELO", "RTIO", "RKneeAngles"];
        let c = closest_labels("RFE0", labels);
        // Distance 1 each, ties alphabetical.
        assert_eq!(c[..2], ["RFEA", "RFEO"]);
        assert!(c.len() <= CLOSEST);
        assert_eq!(closest_labels("rkneeangle", labels)[0], "RKneeAngles");
    }

    #[test]
    fn trial_markers_by_label() {
        let t = Trial {
            labels: vec!["A".into(), "b".into()],
            frames: vec![1],
            times: vec![None],
            points: vec![vec![None], vec![Some(Vector3::x())]],
        };
        assert_eq!(t.marker("b").unwrap(), [Some(Vector3::x())]);
        assert!(t.marker("B").is_none(), "as asked, not ignoring case");
    }
}
