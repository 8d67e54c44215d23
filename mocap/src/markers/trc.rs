//! The TRC reader behind [`load`](super::load): OpenSim's (and Motion Analysis's) tab-separated marker trajectories, read one line at a time.
//!
//! Layout (as OpenSim's `TRCFileAdapter` writes and reads it):
//!
//! ```text
//! PathFileType  4  (X/Y/Z)  name.trc
//! DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  OrigDataStartFrame  OrigNumFrames
//! 120  120  301  2  mm  120  1  301
//! Frame#  Time  M1        M2
//!               X1 Y1 Z1  X2 Y2 Z2
//!
//! 1  0.0  1.5 2.5 3.5  4 5 6
//! ```
//!
//! Cells are tab separated (surrounding spaces trimmed, CRLF accepted). The
//! labels are the non-empty cells of line 4 after `Frame#` and `Time`, in
//! order; marker m's coordinates are cells 3 + 3m to 5 + 3m (1-based) of a
//! row. A row has 2 + 3 x NumMarkers cells; empty cells after those (the
//! trailing tab OpenSim writes) are ignored. Blank lines are skipped. An
//! empty or `NaN` coordinate is a missing marker (`None`), as in the CSV
//! reader. Positions are converted from the header's `Units` (`mm`, `cm`
//! or `m`) to millimetres.
//!
//! Bounded like the CSV reader: a line is read up to [`MAX_LINE_BYTES`],
//! a cell up to [`MAX_FIELD_BYTES`], line 4 up to [`MAX_COLUMNS`] cells.
//! `NumFrames` and `NumMarkers` are checked against the file, never used
//! to size an allocation beyond [`CAPACITY_HINT`] rows.

use super::{
    MAX_COLUMNS, MAX_FIELD_BYTES, MAX_LINE_BYTES, MarkerError, QUOTE_CHARS, Trial, quote, resolve,
    trim_label,
};
use nalgebra::Vector3;
use std::io::{BufRead, Read};
use std::path::Path;

/// The most rows reserved up front from a header's `NumFrames` (more are
/// read if the file holds them; a lying header costs at most this).
pub const CAPACITY_HINT: usize = 4096;

/// The first word of a TRC file.
pub(super) const SIGNATURE: &str = "PathFileType";

/// The factor from a TRC `Units` value to millimetres, if it is one we know.
fn to_millimetres(units: &str) -> Option<f64> {
    match units.to_ascii_lowercase().as_str() {
        "mm" | "millimeter" | "millimeters" | "millimetre" | "millimetres" => Some(1.0),
        "cm" | "centimeter" | "centimeters" | "centimetre" | "centimetres" => Some(10.0),
        "m" | "meter" | "meters" | "metre" | "metres" => Some(1000.0),
        _ => None,
    }
}

/// Whether the first bytes of a file start with the TRC signature word
/// (after an optional UTF-8 byte-order mark).
pub(super) fn has_signature(prefix: &[u8]) -> bool {
    let p = prefix.strip_prefix(b"\xef\xbb\xbf").unwrap_or(prefix);
    p.strip_prefix(SIGNATURE.as_bytes())
        .is_some_and(|rest| rest.first().is_none_or(|b| b.is_ascii_whitespace()))
}

/// One line at a time from `r`, each at most [`MAX_LINE_BYTES`] long.
struct Lines<R> {
    r: R,
    path: std::path::PathBuf,
    /// 1-based number of the line last read.
    line: u64,
    buf: Vec<u8>,
    /// Whether the line last read ended with a line feed.
    terminated: bool,
}

impl<R: BufRead> Lines<R> {
    /// The next line without its line ending, or `None` at the end.
    fn next(&mut self) -> Result<Option<String>, MarkerError> {
        self.buf.clear();
        let n = (&mut self.r)
            .take(MAX_LINE_BYTES + 1)
            .read_until(b'\n', &mut self.buf)
            .map_err(|error| MarkerError::Io {
                path: self.path.clone(),
                error,
            })?;
        if n == 0 {
            return Ok(None);
        }
        self.line += 1;
        self.terminated = self.buf.last() == Some(&b'\n');
        if !self.terminated && self.buf.len() as u64 > MAX_LINE_BYTES {
            return Err(MarkerError::CsvLimit {
                path: self.path.clone(),
                line: self.line,
                what: format!("the line is longer than {MAX_LINE_BYTES} bytes (the limit)"),
            });
        }
        while matches!(self.buf.last(), Some(b'\n' | b'\r')) {
            self.buf.pop();
        }
        let text = String::from_utf8_lossy(&self.buf);
        let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
        Ok(Some(text.to_string()))
    }

    /// The next line, which the header needs: its end is an error naming `what`.
    fn header(&mut self, what: &str) -> Result<String, MarkerError> {
        match self.next()? {
            Some(l) => Ok(l),
            None => Err(self.malformed(
                self.line + 1,
                format!("the file ends before the {what} line"),
            )),
        }
    }

    fn malformed(&self, line: u64, why: String) -> MarkerError {
        MarkerError::Trc {
            path: self.path.clone(),
            line,
            why,
        }
    }
}

/// The tab-separated cells of `line`, trimmed; a cell longer than
/// [`MAX_FIELD_BYTES`] is an error.
fn cells<'a>(lines: &Lines<impl BufRead>, line: &'a str) -> Result<Vec<&'a str>, MarkerError> {
    let cells: Vec<&str> = line.split('\t').map(str::trim).collect();
    if let Some((i, c)) = cells
        .iter()
        .enumerate()
        .find(|(_, c)| c.len() > MAX_FIELD_BYTES)
    {
        return Err(MarkerError::CsvLimit {
            path: lines.path.clone(),
            line: lines.line,
            what: format!(
                "cell {} is {} bytes long, more than {MAX_FIELD_BYTES} (the limit)",
                i + 1,
                c.len()
            ),
        });
    }
    Ok(cells)
}

/// A header count (`NumMarkers`, `NumFrames`): a whole number.
fn count(lines: &Lines<impl BufRead>, key: &str, text: &str) -> Result<u64, MarkerError> {
    let v: Option<f64> = text.parse().ok();
    match v {
        Some(v) if v >= 0.0 && v.fract() == 0.0 && v < 9e15 => Ok(v as u64),
        _ => Err(lines.malformed(
            lines.line,
            format!(
                "{key} is `{}`, not a whole number",
                quote(text, QUOTE_CHARS)
            ),
        )),
    }
}

/// Reads `wanted` from the TRC `r` (named `path`).
pub(super) fn read<R: BufRead>(path: &Path, r: R, wanted: &[String]) -> Result<Trial, MarkerError> {
    let mut lines = Lines {
        r,
        path: path.to_path_buf(),
        line: 0,
        buf: Vec::new(),
        terminated: false,
    };

    // Line 1: `PathFileType 4 (X/Y/Z) name`.
    let first = lines.header("PathFileType")?;
    let word = first.split_whitespace().next().unwrap_or("");
    if word != SIGNATURE {
        return Err(lines.malformed(
            1,
            format!(
                "the first word is `{}`, not `{SIGNATURE}`",
                quote(word, QUOTE_CHARS)
            ),
        ));
    }

    // Lines 2 and 3: the header's keys and their values.
    let keys_line = lines.header("DataRate ... NumMarkers Units ... keys")?;
    let keys: Vec<String> = cells(&lines, &keys_line)?
        .into_iter()
        .filter(|c| !c.is_empty())
        .map(String::from)
        .collect();
    let values_line = lines.header("header values")?;
    let values: Vec<&str> = cells(&lines, &values_line)?
        .into_iter()
        .filter(|c| !c.is_empty())
        .collect();
    if values.len() != keys.len() {
        return Err(lines.malformed(
            3,
            format!(
                "{} values for the {} keys of line 2",
                values.len(),
                keys.len()
            ),
        ));
    }
    let value = |key: &str| {
        keys.iter()
            .position(|k| k.eq_ignore_ascii_case(key))
            .map(|i| values[i])
    };
    let Some(num_markers) = value("NumMarkers") else {
        return Err(lines.malformed(2, "no NumMarkers key".into()));
    };
    let num_markers = count(&lines, "NumMarkers", num_markers)?;
    let num_frames = value("NumFrames")
        .map(|v| count(&lines, "NumFrames", v))
        .transpose()?;
    let Some(units) = value("Units") else {
        return Err(lines.malformed(2, "no Units key".into()));
    };
    let Some(scale) = to_millimetres(units) else {
        return Err(lines.malformed(
            3,
            format!("Units is `{}`, not mm, cm or m", quote(units, QUOTE_CHARS)),
        ));
    };
    drop(values);
    drop(values_line);

    // Line 4: `Frame# Time M1 M2 ...`, the labels spaced by empty cells.
    let labels_line = lines.header("Frame# Time labels")?;
    let label_cells = cells(&lines, &labels_line)?;
    if label_cells.len() > MAX_COLUMNS {
        return Err(MarkerError::CsvLimit {
            path: path.to_path_buf(),
            line: 4,
            what: format!(
                "the labels line has {} cells, more than {MAX_COLUMNS} (the limit)",
                label_cells.len()
            ),
        });
    }
    let mut named = label_cells.into_iter().filter(|c| !c.is_empty());
    let (frame_head, time_head) = (named.next().unwrap_or(""), named.next().unwrap_or(""));
    if !frame_head.to_ascii_lowercase().starts_with("frame")
        || !time_head.eq_ignore_ascii_case("time")
    {
        return Err(lines.malformed(
            4,
            format!(
                "the labels line starts `{}`, `{}`, not `Frame#`, `Time`",
                quote(frame_head, QUOTE_CHARS),
                quote(time_head, QUOTE_CHARS)
            ),
        ));
    }
    let labels: Vec<String> = named.map(|l| trim_label(l).to_string()).collect();
    drop(labels_line);
    if labels.len() as u64 != num_markers {
        return Err(lines.malformed(
            4,
            format!(
                "{} marker labels, but NumMarkers (line 3) is {num_markers}",
                labels.len()
            ),
        ));
    }
    let found = resolve(path, wanted, &labels, |i| {
        format!("label {} of line 4", i + 1)
    })?;

    // Line 5: `X1 Y1 Z1 X2 ...`; a data row here means the line is missing.
    let axes_line = lines.header("X1 Y1 Z1 ...")?;
    let axes_first = axes_line.split('\t').next().unwrap_or("").trim();
    if !axes_first.is_empty() && axes_first.parse::<f64>().is_ok() {
        return Err(lines.malformed(5, "a data row where the X1 Y1 Z1 ... line should be".into()));
    }
    drop(axes_line);

    // The rows.
    let expected = 2 + 3 * labels.len();
    let rows_hint = num_frames.map_or(0, |n| n.min(CAPACITY_HINT as u64) as usize);
    let mut trial = Trial::with_capacity(wanted, rows_hint);
    while let Some(text) = lines.next()? {
        if text.trim().is_empty() {
            continue;
        }
        let line = lines.line;
        let row = cells(&lines, &text)?;
        let mut n = row.len();
        while n > expected && row[n - 1].is_empty() {
            n -= 1;
        }
        if n < expected && !lines.terminated {
            // The last line, without its line feed and short: a cut file.
            return Err(MarkerError::CsvCut {
                path: path.to_path_buf(),
                line,
                partial: Box::new(trial),
            });
        }
        if n != expected {
            return Err(lines.malformed(
                line,
                format!(
                    "{n} cells, but Frame#, Time and {} markers make {expected}",
                    labels.len()
                ),
            ));
        }
        let number = |c: usize, column: &dyn Fn() -> String| -> Result<Option<f64>, MarkerError> {
            let cell = row[c];
            if cell.is_empty() || cell.eq_ignore_ascii_case("nan") {
                return Ok(None);
            }
            match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Some(v)),
                _ => Err(MarkerError::NotANumber {
                    path: path.to_path_buf(),
                    line,
                    column: column(),
                    text: cell.to_string(),
                }),
            }
        };
        let frame = match number(0, &|| "Frame#".into()) {
            Ok(Some(f)) if f.fract() == 0.0 && f.abs() < 9e15 => f as i64,
            Ok(_) | Err(MarkerError::NotANumber { .. }) => {
                return Err(MarkerError::FrameNotWhole {
                    path: path.to_path_buf(),
                    line,
                    text: row[0].to_string(),
                });
            }
            Err(e) => return Err(e),
        };
        let time = number(1, &|| "Time".into())?;
        trial.frames.push(frame);
        trial.times.push(time);
        for (m, &i) in found.iter().enumerate() {
            let c = 2 + 3 * i;
            let axis = |k: usize| {
                let label = &labels[i];
                move || format!("{label} {}{}", ["X", "Y", "Z"][k], i + 1)
            };
            let xyz = [
                number(c, &axis(0))?,
                number(c + 1, &axis(1))?,
                number(c + 2, &axis(2))?,
            ];
            let point = match xyz {
                [Some(x), Some(y), Some(z)] => Some(Vector3::new(x, y, z) * scale),
                _ => None,
            };
            if let Some(p) = point
                && !p.iter().all(|v| v.is_finite())
            {
                return Err(lines.malformed(
                    line,
                    format!(
                        "marker `{}` is not finite in millimetres ({} x {scale})",
                        quote(&labels[i], QUOTE_CHARS),
                        quote(row[c], QUOTE_CHARS)
                    ),
                ));
            }
            trial.points[m].push(point);
        }
    }
    if let Some(expected) = num_frames {
        let present = trial.frames.len() as u64;
        if present < expected {
            return Err(MarkerError::Truncated {
                path: path.to_path_buf(),
                expected,
                present,
                partial: Box::new(trial),
            });
        }
    }
    Ok(trial)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(trc: &str, wanted: &[&str]) -> Result<Trial, MarkerError> {
        let wanted: Vec<String> = wanted.iter().map(|s| s.to_string()).collect();
        read(Path::new("t.trc"), trc.as_bytes(), &wanted)
    }

    /// A TRC of markers A and B in `units`, two rows, B missing in row 2.
    fn sample(units: &str, frames: u64) -> String {
        format!(
            "PathFileType\t4\t(X/Y/Z)\tt.trc\n\
             DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n\
             100\t100\t{frames}\t2\t{units}\t100\t1\t2\n\
             Frame#\tTime\tA\t\t\tB\t\t\t\n\
             \t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n\
             \n\
             7\t0.06\t1\t2\t3\t4\t5\t6\t\n\
             8\t0.07\t1.5\t-2\t3e-1\t\t\t\t\n"
        )
    }

    #[test]
    fn signature_detection() {
        assert!(has_signature(b"PathFileType\t4"));
        assert!(has_signature(b"\xef\xbb\xbfPathFileType 4"));
        assert!(has_signature(b"PathFileType"));
        assert!(!has_signature(b"PathFileTypes\t4"));
        assert!(!has_signature(b"frame,A_x"));
    }

    #[test]
    fn millimetres_and_metres() {
        let mm = load(&sample("mm", 2), &["B", "a"]).unwrap();
        assert_eq!(mm.frames, [7, 8]);
        assert_eq!(mm.times, [Some(0.06), Some(0.07)]);
        assert_eq!(mm.labels, ["B", "a"]);
        assert_eq!(mm.points[0], [Some(Vector3::new(4.0, 5.0, 6.0)), None]);
        assert_eq!(mm.points[1][1], Some(Vector3::new(1.5, -2.0, 0.3)));
        let m = load(&sample("m", 2), &["A"]).unwrap();
        assert_eq!(m.points[0][1], Some(Vector3::new(1500.0, -2000.0, 300.0)));
        let cm = load(&sample("CM", 2), &["A"]).unwrap();
        assert_eq!(cm.points[0][0], Some(Vector3::new(10.0, 20.0, 30.0)));
        let e = load(&sample("in", 2), &["A"]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.trc: not a readable TRC file: line 3: Units is `in`, not mm, cm or m"
        );
    }

    #[test]
    fn crlf_nan_and_no_trailing_tab() {
        let trc = sample("mm", 2)
            .replace("\t\n", "\n")
            .replace("\t4\t5\t6", "\tNaN\t5\t6")
            .replace('\n', "\r\n");
        let t = load(&trc, &["A", "B"]).unwrap();
        assert_eq!(t.points[1], [None, None]);
        assert_eq!(t.points[0][0], Some(Vector3::new(1.0, 2.0, 3.0)));
    }

    #[test]
    fn fewer_rows_than_num_frames_is_truncated() {
        match load(&sample("mm", 3), &["A"]) {
            Err(MarkerError::Truncated {
                expected: 3,
                present: 2,
                partial,
                ..
            }) => assert_eq!(partial.frames, [7, 8]),
            other => panic!("{other:?}"),
        }
        // A cut last line keeps the whole rows before it.
        let cut = sample("mm", 2);
        let cut = &cut[..cut.len() - 8];
        match load(cut, &["A"]) {
            Err(MarkerError::CsvCut {
                line: 8, partial, ..
            }) => assert_eq!(partial.frames, [7]),
            other => panic!("{other:?}"),
        }
    }
}
