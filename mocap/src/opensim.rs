//! OpenSim motion (`.mot`) and storage (`.sto`) files out: a table of a `time` column and named columns of numbers.
//!
//! The layout is the one OpenSim's inverse kinematics writes and its
//! `STOFileAdapter` (behind `TimeSeriesTable(file)`) reads:
//!
//! ```text
//! NAME
//! version=1
//! nRows=R
//! nColumns=C          (time included)
//! inDegrees=yes|no
//! DataType=double     (.sto only)
//! endheader
//! time<TAB>c1<TAB>c2...
//! 0<TAB>12.5<TAB>NaN
//! ```
//!
//! The reader takes each header line with an `=` for a key and value and
//! stops at the first line that contains `endheader`; the rest is tab
//! separated, one row a line, every cell a number (`NaN` for a missing
//! value: it refuses an empty cell), times strictly increasing. So
//! [`write_table`] checks everything before it writes a byte: a name or a
//! column label that would break that layout, a row of the wrong length, a
//! time that is not finite or not after the previous one, an infinite
//! value. Numbers are written in their shortest round-trip form (`{}` for
//! magnitudes in [1e-5, 1e16), else `{:e}`), so the file holds exactly the
//! values given, -0 written as 0.

use crate::markers::quote;
use std::fmt;
use std::io::{self, Write};
use std::path::Path;

/// Which of OpenSim's two table files to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OpenSimKind {
    /// A motion file (`.mot`): the header of OpenSim's inverse kinematics output.
    Mot,
    /// A storage file (`.sto`): the same header with `DataType=double`,
    /// which `STOFileAdapter` writes and reads to choose the table's type.
    Sto,
}

impl OpenSimKind {
    /// The kind a file name's extension asks for (`.mot` or `.sto`, any
    /// case), if it asks for one.
    ///
    /// ```
    /// use rotseq_mocap::opensim::OpenSimKind;
    /// use std::path::Path;
    /// assert_eq!(OpenSimKind::from_path(Path::new("a/hip.MOT")), Some(OpenSimKind::Mot));
    /// assert_eq!(OpenSimKind::from_path(Path::new("hip.sto")), Some(OpenSimKind::Sto));
    /// assert_eq!(OpenSimKind::from_path(Path::new("hip.csv")), None);
    /// ```
    pub fn from_path(path: &Path) -> Option<OpenSimKind> {
        let ext = path.extension()?.to_str()?;
        if ext.eq_ignore_ascii_case("mot") {
            Some(OpenSimKind::Mot)
        } else if ext.eq_ignore_ascii_case("sto") {
            Some(OpenSimKind::Sto)
        } else {
            None
        }
    }

    /// The file extension, without the dot: `mot` or `sto`.
    pub fn extension(self) -> &'static str {
        match self {
            OpenSimKind::Mot => "mot",
            OpenSimKind::Sto => "sto",
        }
    }
}

/// Why a table was not written. Each message is one line; text from the
/// caller is quoted through [`quote`]. Rows are numbered from 1.
#[derive(Debug)]
pub enum OpenSimError {
    /// Writing failed.
    Io(io::Error),
    /// The table's name (the first line) is empty, holds a control
    /// character, an `=` (the reader would take it for a key) or
    /// `endheader` (the reader would end the header there).
    Name {
        /// The name.
        name: String,
    },
    /// A column label is empty, holds a control character (a tab would
    /// split it), is `time`, or repeats an earlier label.
    Column {
        /// 1-based position among the columns after `time`.
        index: usize,
        /// The label.
        label: String,
        /// What is wrong with it.
        why: &'static str,
    },
    /// A row without one value for `time` and each column.
    RowLength {
        /// The row.
        row: usize,
        /// Values a row needs: 1 + the number of columns.
        expected: usize,
        /// Values the row has.
        found: usize,
    },
    /// A time that is not finite, or not after the previous row's (the
    /// reader needs strictly increasing times).
    Time {
        /// The row.
        row: usize,
        /// Its time.
        time: f64,
        /// The previous row's time, when that is the problem.
        previous: Option<f64>,
    },
    /// An infinite value (missing values are NaN).
    Infinite {
        /// The row.
        row: usize,
        /// The column's label.
        label: String,
        /// The value.
        value: f64,
    },
}

impl fmt::Display for OpenSimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OpenSimError::Io(e) => write!(f, "writing the OpenSim file: {e}"),
            OpenSimError::Name { name } => write!(
                f,
                "OpenSim table name `{}`: it must be one non-empty line without `=` or `endheader`",
                quote(name, 40)
            ),
            OpenSimError::Column { index, label, why } => {
                write!(f, "OpenSim column {index} `{}`: {why}", quote(label, 40))
            }
            OpenSimError::RowLength {
                row,
                expected,
                found,
            } => write!(
                f,
                "OpenSim table row {row}: {found} values, but time and the columns make {expected}"
            ),
            OpenSimError::Time {
                row,
                time,
                previous: None,
            } => write!(f, "OpenSim table row {row}: the time is {time}, not finite"),
            OpenSimError::Time {
                row,
                time,
                previous: Some(p),
            } => write!(
                f,
                "OpenSim table row {row}: the time {time} is not after the previous row's {p} (OpenSim needs increasing times)"
            ),
            OpenSimError::Infinite { row, label, value } => write!(
                f,
                "OpenSim table row {row}: column `{}` is {value} (only finite numbers and NaN for missing)",
                quote(label, 40)
            ),
        }
    }
}

impl std::error::Error for OpenSimError {}

impl From<io::Error> for OpenSimError {
    fn from(e: io::Error) -> Self {
        OpenSimError::Io(e)
    }
}

/// `x` as OpenSim's reader reads it back exactly: shortest round-trip
/// digits, `NaN` for NaN, 0 for -0.
pub fn format_number(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    let x = x + 0.0;
    let a = x.abs();
    if a == 0.0 || (1e-5..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Checks the table as [`write_table`] documents it.
fn check<S: AsRef<str>, R: AsRef<[f64]>>(
    name: &str,
    columns: &[S],
    rows: &[R],
) -> Result<(), OpenSimError> {
    if name.is_empty()
        || name.chars().any(char::is_control)
        || name.contains('=')
        || name.contains("endheader")
    {
        return Err(OpenSimError::Name { name: name.into() });
    }
    let mut seen = std::collections::HashSet::new();
    for (i, c) in columns.iter().enumerate() {
        let label = c.as_ref();
        let why = if label.is_empty() {
            Some("an empty label")
        } else if label.chars().any(char::is_control) {
            Some("a label holds a control character (a tab would split it)")
        } else if label == "time" {
            Some("`time` is the first column already")
        } else if !seen.insert(label) {
            Some("the label repeats an earlier column's")
        } else {
            None
        };
        if let Some(why) = why {
            return Err(OpenSimError::Column {
                index: i + 1,
                label: label.into(),
                why,
            });
        }
    }
    let expected = columns.len() + 1;
    let mut previous: Option<f64> = None;
    for (r, row) in rows.iter().enumerate() {
        let row = row.as_ref();
        let n = r + 1;
        if row.len() != expected {
            return Err(OpenSimError::RowLength {
                row: n,
                expected,
                found: row.len(),
            });
        }
        let time = row[0];
        if !time.is_finite() {
            return Err(OpenSimError::Time {
                row: n,
                time,
                previous: None,
            });
        }
        if let Some(p) = previous
            && time <= p
        {
            return Err(OpenSimError::Time {
                row: n,
                time,
                previous: Some(p),
            });
        }
        previous = Some(time);
        if let Some((c, &value)) = row[1..].iter().enumerate().find(|(_, v)| v.is_infinite()) {
            return Err(OpenSimError::Infinite {
                row: n,
                label: columns[c].as_ref().into(),
                value,
            });
        }
    }
    Ok(())
}

/// Writes an OpenSim motion or storage file to `out`: the header (`name`
/// on the first line, `inDegrees=yes` if `in_degrees` else `no`), then
/// `time` and `columns` as the header row, then `rows`, each
/// `[time, value per column]` (NaN for a missing value).
///
/// The whole table is checked first, so an error writes nothing: a `name`
/// that is empty or holds a control character, `=` or `endheader`; a
/// column label that is empty, holds a control character, is `time` or
/// repeats; a row whose length is not 1 + `columns.len()`; a time that is
/// not finite or not greater than the previous row's; an infinite value.
/// `out` is buffered here and flushed at the end.
///
/// ```
/// use rotseq_mocap::opensim::{OpenSimKind, write_table};
///
/// let mut mot = Vec::new();
/// let rows = [[0.0, 12.5, f64::NAN], [0.01, 13.0, -2.25]];
/// write_table(&mut mot, OpenSimKind::Mot, "hip", true, &["flexion", "adduction"], &rows)?;
/// assert_eq!(
///     String::from_utf8(mot)?,
///     "hip\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n\
///      time\tflexion\tadduction\n0\t12.5\tNaN\n0.01\t13\t-2.25\n"
/// );
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_table<W: Write, S: AsRef<str>, R: AsRef<[f64]>>(
    out: W,
    kind: OpenSimKind,
    name: &str,
    in_degrees: bool,
    columns: &[S],
    rows: &[R],
) -> Result<(), OpenSimError> {
    check(name, columns, rows)?;
    let mut out = io::BufWriter::with_capacity(64 * 1024, out);
    writeln!(out, "{name}")?;
    writeln!(out, "version=1")?;
    writeln!(out, "nRows={}", rows.len())?;
    writeln!(out, "nColumns={}", columns.len() + 1)?;
    writeln!(out, "inDegrees={}", if in_degrees { "yes" } else { "no" })?;
    if kind == OpenSimKind::Sto {
        writeln!(out, "DataType=double")?;
    }
    writeln!(out, "endheader")?;
    write!(out, "time")?;
    for c in columns {
        write!(out, "\t{}", c.as_ref())?;
    }
    writeln!(out)?;
    for row in rows {
        let row = row.as_ref();
        write!(out, "{}", format_number(row[0]))?;
        for &v in &row[1..] {
            write!(out, "\t{}", format_number(v))?;
        }
        writeln!(out)?;
    }
    out.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -2.5,
            0.1,
            1e-5,
            9.999e-6,
            2e-300,
            f64::MIN_POSITIVE,
            5e-324,
            1e16,
            123456789012345.67,
            f64::MAX,
            std::f64::consts::PI,
            -179.99999999999997,
        ] {
            let s = format_number(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{x} -> {s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(format_number(-0.0), "0");
        assert_eq!(format_number(f64::NAN), "NaN");
        assert_eq!(format_number(2e-300), "2e-300");
        assert_eq!(format_number(0.5), "0.5");
    }
}
