//! Marker trajectories in: C3D files, OpenSim TRC files and CSV files of `LABEL_x,LABEL_y,LABEL_z` columns.
//!
//! [`load`] reads only the markers asked for, in the order asked; a position
//! is `None` in a frame where the marker is missing (C3D: residual word
//! negative, or a non-finite coordinate; CSV and TRC: an empty or NaN
//! cell). Positions are in lab (global) coordinates, as the segment frames
//! of [`crate::segment`] expect them; C3D and CSV positions are in the
//! file's units (C3D files from motion-capture systems hold millimetres),
//! TRC positions are converted from the header's `Units` (mm, cm, m) to
//! millimetres.
//!
//! The readers are bounded: every size a C3D header or parameter section
//! implies is checked against the file's length before anything is
//! allocated from it, and a CSV or TRC is read one record (line) at a time
//! with a limit on the length of a line ([`MAX_LINE_BYTES`]), of a cell
//! ([`MAX_FIELD_BYTES`]) and on the number of columns ([`MAX_COLUMNS`]);
//! a TRC header's `NumFrames` reserves at most [`trc::CAPACITY_HINT`] rows.
//! Memory is the trajectories of the markers asked for plus one frame.
//!
//! Which reader a file goes to is [`detect`]ed from its extension and its
//! first bytes together (see there).

mod all;
mod c3d;
mod csv;
pub mod trc;

pub use all::{AllPoints, read_all};
pub use c3d::C3dError;

use nalgebra::Vector3;
use std::collections::HashMap;
use std::error::Error;
use std::fmt;
use std::fs::File;
use std::io::{self, Cursor, Read, Seek};
use std::path::{Path, PathBuf};

/// The longest CSV line (record) read, in bytes: longer is an error.
pub const MAX_LINE_BYTES: u64 = 8 << 20;
/// The longest CSV cell read, in bytes: longer is an error.
pub const MAX_FIELD_BYTES: usize = 4096;
/// The most columns a CSV header may have.
pub const MAX_COLUMNS: usize = 200_000;
/// How many characters of file content an error message quotes.
pub const QUOTE_CHARS: usize = 40;

/// The trajectories of the markers asked for, in the order asked.
#[derive(Debug)]
pub struct Trial {
    /// The labels asked for, in that order and spelled as asked (the file
    /// may differ in case or padding): `labels[m]` names `points[m]`.
    pub labels: Vec<String>,
    /// Frame number of each row (C3D: from the file's first frame; CSV: the
    /// `frame` column, or the row number from 1; TRC: the `Frame#` column).
    pub frames: Vec<i64>,
    /// Time of each row in seconds, when known (C3D: (frame - 1) / rate;
    /// CSV: the `time` column, or (frame - 1) / the rate given to [`load`];
    /// TRC: the `Time` column).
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

    /// An empty trial for `wanted`, with room for `rows` rows.
    fn with_capacity(wanted: &[String], rows: usize) -> Trial {
        Trial {
            labels: wanted.to_vec(),
            frames: Vec::with_capacity(rows),
            times: Vec::with_capacity(rows),
            points: (0..wanted.len())
                .map(|_| Vec::with_capacity(rows))
                .collect(),
        }
    }
}

/// Which reader a file goes to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A C3D file.
    C3d,
    /// A CSV of trajectories.
    Csv,
    /// A TRC file (OpenSim's marker trajectories).
    Trc,
}

/// Why the markers could not be read. Each message is one line of at most
/// a few hundred characters, starts with the file's path where one is
/// involved, and quotes file content through [`quote`].
#[derive(Debug)]
pub enum MarkerError {
    /// Opening or reading the file failed.
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        error: io::Error,
    },
    /// The file is neither a C3D, a TRC nor a CSV of trajectories (by [`detect`]),
    /// or not the one its extension says.
    NotTrajectory {
        /// The file.
        path: PathBuf,
        /// What it is instead.
        why: String,
    },
    /// [`read_all`] was given a file that [`detect`] does not take for a
    /// C3D (a CSV, or not a regular file).
    NotC3d {
        /// The file.
        path: PathBuf,
        /// What it is instead.
        why: String,
    },
    /// The C3D file is malformed or inconsistent.
    C3d {
        /// The file.
        path: PathBuf,
        /// What is wrong, naming the field and its value.
        error: C3dError,
    },
    /// The file holds fewer frames than its header says (a cut file). The
    /// frames that are there are in `partial`, for a caller that wants them.
    Truncated {
        /// The file.
        path: PathBuf,
        /// Frames the header announces.
        expected: u64,
        /// Whole frames present.
        present: u64,
        /// The trajectories of the frames present.
        partial: Box<Trial>,
    },
    /// The CSV or TRC file ends inside its last row (fewer cells than the header:
    /// a cut file). The rows before it are in `partial`.
    CsvCut {
        /// The file.
        path: PathBuf,
        /// 1-based line of the cut row.
        line: u64,
        /// The trajectories of the whole rows.
        partial: Box<Trial>,
    },
    /// The CSV reader failed: a malformed header or row, or a line longer
    /// than [`MAX_LINE_BYTES`].
    Csv {
        /// The file.
        path: PathBuf,
        /// Whether the header row was being read.
        header: bool,
        /// The reader's error (with its position).
        error: ::csv::Error,
    },
    /// A CSV header or cell outside the limits ([`MAX_FIELD_BYTES`],
    /// [`MAX_COLUMNS`]).
    CsvLimit {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// What is too long or too many.
        what: String,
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
    /// A TRC file whose header or a row is malformed: a missing or
    /// unknown header key or unit, a `NumMarkers` that disagrees with the
    /// labels, a row with the wrong number of cells.
    Trc {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// What is wrong, quoting file content through [`quote`].
        why: String,
    },
    /// A CSV `frame` cell (TRC: `Frame#` cell) that is not a whole number.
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
    /// A label asked for that the file has twice (C3D: two points with the
    /// label after trimming; CSV: two columns for one coordinate, or two
    /// spellings that differ only in case).
    DuplicateLabel {
        /// The file.
        path: PathBuf,
        /// The label asked for.
        label: String,
        /// Where the first is (`point 3`, `column 7`, ...).
        first: String,
        /// Where the second is.
        second: String,
    },
}

impl fmt::Display for MarkerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MarkerError::Io { path, error } => write!(f, "reading {}: {error}", path.display()),
            MarkerError::NotTrajectory { path, why } => write!(
                f,
                "{}: not a C3D, CSV or TRC trajectory file: {why}",
                path.display()
            ),
            MarkerError::NotC3d { path, why } => {
                write!(f, "{}: not a C3D file: {why}", path.display())
            }
            MarkerError::C3d { path, error } => {
                write!(f, "{}: not a readable C3D file: {error}", path.display())
            }
            MarkerError::Truncated {
                path,
                expected,
                present,
                ..
            } => write!(
                f,
                "{}: truncated: the header says {expected} frames but the file holds {present} whole frames",
                path.display()
            ),
            MarkerError::CsvCut {
                path,
                line,
                partial,
            } => write!(
                f,
                "{}: truncated: the file ends inside the row of line {line}, after {} whole rows",
                path.display(),
                partial.frames.len()
            ),
            MarkerError::Csv {
                path,
                header: true,
                error,
            } => write!(
                f,
                "{}: reading the header: {}",
                path.display(),
                quote(&error.to_string(), 200)
            ),
            MarkerError::Csv {
                path,
                header: false,
                error,
            } => write!(f, "{}: {}", path.display(), quote(&error.to_string(), 200)),
            MarkerError::CsvLimit { path, line, what } => {
                write!(f, "{}: line {line}: {what}", path.display())
            }
            MarkerError::NotANumber {
                path,
                line,
                column,
                text,
            } => write!(
                f,
                "{}: line {line}: column `{}` holds `{}`, not a finite number",
                path.display(),
                quote(column, QUOTE_CHARS),
                quote(text, QUOTE_CHARS)
            ),
            MarkerError::Trc { path, line, why } => write!(
                f,
                "{}: not a readable TRC file: line {line}: {why}",
                path.display()
            ),
            MarkerError::FrameNotWhole { path, line, text } => write!(
                f,
                "{}: line {line}: the frame column holds `{}`, not a whole number",
                path.display(),
                quote(text, QUOTE_CHARS)
            ),
            MarkerError::UnknownLabel { label, closest } => {
                write!(f, "no marker `{}` in the file", quote(label, QUOTE_CHARS))?;
                if closest.is_empty() {
                    write!(f, " (it has no markers)")
                } else {
                    let shown: Vec<String> =
                        closest.iter().map(|l| quote(l, QUOTE_CHARS)).collect();
                    write!(f, "; closest labels: {}", shown.join(", "))
                }
            }
            MarkerError::DuplicateLabel {
                path,
                label,
                first,
                second,
            } => write!(
                f,
                "{}: marker `{}` is in the file twice ({first} and {second}); rename one",
                path.display(),
                quote(label, QUOTE_CHARS)
            ),
        }
    }
}

// The messages above already include the underlying error's text, so
// `source` is left unset: a reporter that walks the chain would print it
// twice.
impl Error for MarkerError {}

/// `text` made safe to quote in a one-line message: control characters
/// (newlines, NUL, escape sequences, ...) escaped as `\n`, `\u{0}`, ...,
/// and cut with an ellipsis where the escaped text would pass `max`
/// characters.
///
/// ```
/// use rotseq_mocap::markers::quote;
/// assert_eq!(quote("a\nb\0c", 40), "a\\nb\\u{0}c");
/// assert_eq!(quote("abcdef", 3), "abc…");
/// ```
pub fn quote(text: &str, max: usize) -> String {
    let mut out = String::new();
    // Counted after escaping, so a text of control characters cannot
    // make a quote five times longer (found by fuzzing).
    let mut n = 0;
    for c in text.chars() {
        let piece: String = if c.is_control() {
            c.escape_default().collect()
        } else {
            c.into()
        };
        let len = piece.chars().count();
        if n + len > max {
            out.push('…');
            break;
        }
        n += len;
        out.push_str(&piece);
    }
    out
}

/// Edit distance between `a` and `b` (already upper-cased).
fn distance(a: &[char], b: &[char]) -> usize {
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

/// How many labels an unknown-label error lists.
const CLOSEST: usize = 5;
/// Characters of a label the suggestion compares (longer labels are cut):
/// keeps each comparison O(64 x 64) whatever the file holds.
const SUGGEST_CHARS: usize = 64;
/// Labels the suggestion looks at (the file's first ones): bounds its time
/// on a file with a huge header.
const SUGGEST_LABELS: usize = 20_000;

/// The file's labels closest to `label` (edit distance, ignoring case;
/// labels that contain it or that it contains count as closer), best first.
/// Bounded: compares at most the first 64 characters of at most the first
/// 20 000 labels.
pub fn closest_labels<'a>(label: &str, labels: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let cut = |s: &str| -> Vec<char> {
        s.chars()
            .take(SUGGEST_CHARS)
            .map(|c| c.to_ascii_uppercase())
            .collect()
    };
    let up = cut(label);
    let up_s: String = up.iter().collect();
    let mut scored: Vec<(usize, &str)> = labels
        .into_iter()
        .take(SUGGEST_LABELS)
        .map(|l| {
            let lu = cut(l);
            let d = distance(&up, &lu);
            let lu_s: String = lu.iter().collect();
            let contained = !lu_s.is_empty() && (lu_s.contains(&up_s) || up_s.contains(&lu_s));
            (if contained { d.min(1) } else { d }, l)
        })
        .collect();
    scored.sort();
    scored.dedup_by(|a, b| a.1 == b.1);
    scored
        .into_iter()
        .take(CLOSEST)
        .map(|(_, l)| l.chars().take(SUGGEST_CHARS).collect())
        .collect()
}

/// A label as stored in a file, trimmed of the spaces and NUL bytes C3D
/// writers pad with (and any other surrounding whitespace).
fn trim_label(s: &str) -> &str {
    s.trim_matches(|c: char| c == '\0' || c.is_whitespace())
}

/// Finds each of `wanted` among `labels` (already trimmed): an exact
/// match, else the one label equal ignoring ASCII case. Linear in the
/// number of labels (one hash map). Two labels that both match (exactly,
/// or ignoring case when neither is exact) are a
/// [`MarkerError::DuplicateLabel`], `place(i)` naming where label i is.
fn resolve(
    path: &Path,
    wanted: &[String],
    labels: &[String],
    place: impl Fn(usize) -> String,
) -> Result<Vec<usize>, MarkerError> {
    let mut exact: HashMap<&str, Vec<usize>> = HashMap::new();
    let mut folded: HashMap<String, Vec<usize>> = HashMap::new();
    for (i, l) in labels.iter().enumerate() {
        exact.entry(l.as_str()).or_default().push(i);
        folded.entry(l.to_ascii_uppercase()).or_default().push(i);
    }
    wanted
        .iter()
        .map(|w| {
            let w_trim = trim_label(w);
            let hits = exact
                .get(w_trim)
                .filter(|v| !v.is_empty())
                .or_else(|| folded.get(&w_trim.to_ascii_uppercase()));
            match hits.map(Vec::as_slice) {
                Some([i]) => Ok(*i),
                Some([i, j, ..]) => Err(MarkerError::DuplicateLabel {
                    path: path.to_path_buf(),
                    label: w.clone(),
                    first: place(*i),
                    second: place(*j),
                }),
                _ => Err(MarkerError::UnknownLabel {
                    label: w.clone(),
                    closest: closest_labels(w, labels.iter().map(String::as_str)),
                }),
            }
        })
        .collect()
}

/// Whether byte `b` is a control byte that text does not hold (all but
/// tab, line feed, carriage return and form feed).
fn is_control(b: u8) -> bool {
    (b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c)) || b == 0x7f
}

/// Whether `prefix` (the first bytes of a file) reads as text: no control
/// bytes but tab, LF, CR and FF. Bytes of 0x80 and above are allowed, so
/// a CSV in Latin-1 or cut inside a UTF-8 character is still text; a C3D
/// header (mostly 16-bit words, its unused words zero) always has some
/// zero bytes.
fn is_text(prefix: &[u8]) -> bool {
    !prefix.iter().any(|&b| is_control(b))
}

/// How many first bytes of a file [`detect`] looks at.
pub const SNIFF_BYTES: usize = 512;

/// Which reader `path` goes to, from its extension and `prefix`, its first
/// [`SNIFF_BYTES`] bytes (fewer if the file is shorter). The rule:
///
/// - name ending `.c3d` (any case): C3D, if the second byte is the C3D
///   signature 0x50; else an error;
/// - name ending `.trc`: TRC, if the first bytes are text starting with
///   the word `PathFileType`; else an error;
/// - any other name whose first bytes are text starting with the word
///   `PathFileType`: TRC;
/// - name ending `.csv` or `.txt`: CSV, if the first bytes are text; else
///   an error;
/// - any other name: CSV if the first bytes are text (no control bytes
///   other than tab, CR, LF, FF: a C3D header always holds some zero
///   bytes), else C3D if the file has a 512-byte header whose second byte
///   is 0x50, else neither (an error).
///
/// So a CSV whose first column is `RPSI_x` (second byte `P`, 0x50) is a
/// CSV, and a binary file is never handed to the CSV reader.
pub fn detect(path: &Path, prefix: &[u8]) -> Result<FileKind, MarkerError> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let text = is_text(prefix);
    let c3d_signature = prefix.len() >= 2 && prefix[1] == 0x50;
    let trc = trc::has_signature(prefix);
    let not = |why: String| MarkerError::NotTrajectory {
        path: path.to_path_buf(),
        why,
    };
    let binary = || {
        let (i, b) = prefix
            .iter()
            .enumerate()
            .find(|(_, b)| is_control(**b))
            .map_or((0, 0), |(i, b)| (i, *b));
        format!("binary content (byte {} is 0x{b:02x})", i + 1)
    };
    match ext.as_deref() {
        Some("c3d") if c3d_signature => Ok(FileKind::C3d),
        Some("c3d") if prefix.is_empty() => Err(not("the `.c3d` file is empty".into())),
        Some("c3d") => Err(not(format!(
            "named `.c3d` but its second byte is 0x{:02x}, not the C3D signature 0x50",
            prefix.get(1).copied().unwrap_or(0)
        ))),
        Some("trc") if text && trc => Ok(FileKind::Trc),
        Some("trc") if prefix.is_empty() => Err(not("the `.trc` file is empty".into())),
        Some("trc") if text => Err(not(format!(
            "named `.trc` but it does not start with `{}`",
            trc::SIGNATURE
        ))),
        Some("trc") => Err(not(format!("named `.trc` but it holds {}", binary()))),
        _ if text && trc => Ok(FileKind::Trc),
        Some("csv" | "txt") if text => Ok(FileKind::Csv),
        Some("csv" | "txt") => Err(not(format!("named as a CSV but it holds {}", binary()))),
        _ if text => Ok(FileKind::Csv),
        _ if c3d_signature && prefix.len() >= SNIFF_BYTES => Ok(FileKind::C3d),
        _ => Err(not(format!(
            "{} and no C3D signature (second byte 0x50)",
            binary()
        ))),
    }
}

/// Reads `wanted` from `path`: a C3D, a TRC or a CSV by [`detect`]. `rate` (Hz)
/// gives CSV rows a time when the file has no `time` column. A C3D file
/// with fewer frames than its header says is a
/// [`MarkerError::Truncated`] holding the frames that are there (so is a
/// TRC file with fewer rows than its `NumFrames`); a CSV or TRC that ends
/// inside its last row a [`MarkerError::CsvCut`] holding the whole rows.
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
    match detect(path, &prefix)? {
        FileKind::C3d => {
            if !meta.is_file() {
                return Err(MarkerError::NotTrajectory {
                    path: path.to_path_buf(),
                    why: "a C3D file must be a regular file (it is read by offset)".into(),
                });
            }
            file.rewind().map_err(io_err)?;
            c3d::read(path, io::BufReader::new(file), meta.len(), wanted)
        }
        FileKind::Csv => csv::read(path, Cursor::new(prefix).chain(file), wanted, rate),
        FileKind::Trc => trc::read(
            path,
            io::BufReader::new(Cursor::new(prefix).chain(file)),
            wanted,
        ),
    }
}

/// [`load`] on a file's contents already in memory (`path` names it in
/// messages and, by its extension, takes part in [`detect`]).
pub fn load_bytes(
    path: &Path,
    bytes: &[u8],
    wanted: &[String],
    rate: Option<f64>,
) -> Result<Trial, MarkerError> {
    let prefix = &bytes[..bytes.len().min(SNIFF_BYTES)];
    match detect(path, prefix)? {
        FileKind::C3d => c3d::read(path, Cursor::new(bytes), bytes.len() as u64, wanted),
        FileKind::Csv => csv::read(path, bytes, wanted, rate),
        FileKind::Trc => trc::read(path, bytes, wanted),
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

    #[test]
    fn detection_by_extension_and_content() {
        let c3d_header = {
            let mut h = vec![0u8; 512];
            h[0] = 2;
            h[1] = 0x50;
            h
        };
        let p = Path::new;
        assert_eq!(detect(p("a"), &c3d_header).unwrap(), FileKind::C3d);
        assert_eq!(detect(p("a.C3D"), &c3d_header).unwrap(), FileKind::C3d);
        assert!(detect(p("a.csv"), &c3d_header).is_err());
        // Standard marker names whose second letter is P: always CSV.
        for first in ["RPSI_x,RPSI_y", "LPSI_x", "SPINE_x"] {
            let mut csv = first.as_bytes().to_vec();
            csv.resize(600, b'1');
            assert_eq!(detect(p("t"), &csv[..512]).unwrap(), FileKind::Csv);
            assert_eq!(detect(p("t.csv"), &csv[..512]).unwrap(), FileKind::Csv);
        }
        let e = detect(p("zero"), &[0; 512]).unwrap_err();
        assert!(e.to_string().contains("not a C3D, CSV or TRC"), "{e}");
        assert!(detect(p("a.c3d"), b"frame,A_x\n").is_err());
        // Latin-1, and a UTF-8 character cut by the prefix: still text.
        assert!(is_text(b"Gen\xe8ve_x,Gen\xe8ve_y\r\n"));
        assert!(is_text("ab\u{e9}".as_bytes().split_last().unwrap().1));
        assert!(!is_text(b"a,b\x1b[0m"));
        // TRC: by extension, or by its first word whatever the name.
        let trc = b"PathFileType\t4\t(X/Y/Z)\tt.trc\n";
        for name in ["t.trc", "t.TRC", "t", "t.txt", "t.csv", "t.data"] {
            assert_eq!(detect(p(name), trc).unwrap(), FileKind::Trc, "{name}");
        }
        assert!(detect(p("t.c3d"), trc).is_err());
        let e = detect(p("t.trc"), b"frame,A_x\n").unwrap_err();
        assert!(
            e.to_string()
                .contains("named `.trc` but it does not start with `PathFileType`"),
            "{e}"
        );
        let e = detect(p("t.trc"), &c3d_header).unwrap_err();
        assert!(
            e.to_string()
                .contains("named `.trc` but it holds binary content"),
            "{e}"
        );
        assert!(detect(p("t.trc"), b"").is_err());
    }

    #[test]
    fn quoting_escapes_and_cuts() {
        assert_eq!(quote("\x1b[31mred", 40), "\\u{1b}[31mred");
        assert_eq!(quote(&"x".repeat(1000), 5), "xxxxx…");
        assert_eq!(quote("", 5), "");
        // The limit counts escapes: NUL bytes are five characters each.
        assert_eq!(quote("\0\0\0", 12), "\\u{0}\\u{0}…");
        assert!(quote(&"\u{1}".repeat(100), 40).chars().count() <= 41);
    }

    #[test]
    fn resolution_is_exact_then_case_folded_and_names_duplicates() {
        let labels: Vec<String> = ["A", "a", "B", "C", "C"].map(String::from).to_vec();
        let place = |i: usize| format!("point {}", i + 1);
        let p = Path::new("f");
        assert_eq!(resolve(p, &["a".into()], &labels, place).unwrap(), [1]);
        assert_eq!(resolve(p, &["b".into()], &labels, place).unwrap(), [2]);
        let e = resolve(p, &["C".into()], &labels, place).unwrap_err();
        assert_eq!(
            e.to_string(),
            "f: marker `C` is in the file twice (point 4 and point 5); rename one"
        );
        // Two spellings that differ only in case, neither exact.
        let labels: Vec<String> = ["Ab", "aB"].map(String::from).to_vec();
        assert!(matches!(
            resolve(p, &["ab".into()], &labels, place),
            Err(MarkerError::DuplicateLabel { .. })
        ));
    }
}
