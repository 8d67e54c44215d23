//! The CSV reader behind [`load`](super::load): columns `LABEL_x,LABEL_y,LABEL_z`, optional `frame` and `time`, read one record at a time.
//!
//! Bounded: the `csv` crate's incremental reader holds one record; the
//! bytes read for one record are counted and a line longer than
//! [`MAX_LINE_BYTES`] stops the read (so a 200 MB cell or `/dev/zero` is
//! an error after 8 MiB, not an allocation failure); cells are limited to
//! [`MAX_FIELD_BYTES`] and the header to [`MAX_COLUMNS`] columns. The
//! header is matched in linear time (one hash map of labels).

use super::{
    MAX_COLUMNS, MAX_FIELD_BYTES, MAX_LINE_BYTES, MarkerError, QUOTE_CHARS, Trial, quote, resolve,
    trim_label,
};
use nalgebra::Vector3;
use std::cell::Cell;
use std::collections::HashMap;
use std::io::{self, Read};
use std::path::Path;
use std::rc::Rc;

/// The marker of our own "line too long" I/O error.
const TOO_LONG: &str = "rotseq: line too long";

/// A reader that fails once more than `limit` bytes have been read since
/// the counter was last reset (after each record). The `csv` reader reads
/// ahead by its buffer (8 KiB), so the bound is the limit plus that.
struct Limited<R> {
    inner: R,
    count: Rc<Cell<u64>>,
    limit: u64,
}

impl<R: Read> Read for Limited<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        if self.count.get() > self.limit {
            return Err(io::Error::new(io::ErrorKind::InvalidData, TOO_LONG));
        }
        let n = self.inner.read(buf)?;
        self.count.set(self.count.get() + n as u64);
        Ok(n)
    }
}

/// One label's columns (x, y, z), and the first pair of columns that
/// hold the same coordinate, if any.
#[derive(Default)]
struct Entry {
    label: String,
    cols: [Option<usize>; 3],
    dup: Option<(usize, usize)>,
}

/// Reads `wanted` from the CSV `r` (named `path`); `rate` (Hz) gives rows
/// a time when there is no `time` column.
pub(super) fn read<R: Read>(
    path: &Path,
    r: R,
    wanted: &[String],
    rate: Option<f64>,
) -> Result<Trial, MarkerError> {
    let count = Rc::new(Cell::new(0));
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(::csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(Limited {
            inner: r,
            count: Rc::clone(&count),
            limit: MAX_LINE_BYTES,
        });
    let mut line = 1;
    let csv_err = |error: ::csv::Error, header: bool, line: u64| match error.kind() {
        ::csv::ErrorKind::Io(e) if e.to_string() == TOO_LONG => MarkerError::CsvLimit {
            path: path.to_path_buf(),
            line,
            what: format!("the line is longer than {MAX_LINE_BYTES} bytes (the limit)"),
        },
        _ => MarkerError::Csv {
            path: path.to_path_buf(),
            header,
            error,
        },
    };
    let header = reader
        .byte_headers()
        .map_err(|e| csv_err(e, true, 1))?
        .clone();
    let limit = |line: u64, what: String| MarkerError::CsvLimit {
        path: path.to_path_buf(),
        line,
        what,
    };
    if header.len() > MAX_COLUMNS {
        return Err(limit(
            1,
            format!(
                "the header has {} columns, more than {MAX_COLUMNS} (the limit)",
                header.len()
            ),
        ));
    }
    if let Some((i, f)) = header
        .iter()
        .enumerate()
        .find(|(_, f)| f.len() > MAX_FIELD_BYTES)
    {
        return Err(limit(
            1,
            format!(
                "header column {} is {} bytes long, more than {MAX_FIELD_BYTES} (the limit)",
                i + 1,
                f.len()
            ),
        ));
    }
    let names: Vec<String> = header
        .iter()
        .map(|f| String::from_utf8_lossy(f).into_owned())
        .collect();
    drop(header);
    // Marker labels: columns LABEL_x, LABEL_y, LABEL_z (the axis letter
    // in either case), matched by the label ignoring ASCII case.
    let mut index: HashMap<String, usize> = HashMap::new();
    let mut entries: Vec<Entry> = Vec::new();
    for (i, h) in names.iter().enumerate() {
        let Some((label, axis)) = h.len().checked_sub(2).and_then(|n| {
            let (l, a) = (h.get(..n)?, h.get(n..)?);
            let k = match a {
                "_x" | "_X" => 0,
                "_y" | "_Y" => 1,
                "_z" | "_Z" => 2,
                _ => return None,
            };
            Some((trim_label(l), k))
        }) else {
            continue;
        };
        let e = *index.entry(label.to_ascii_uppercase()).or_insert_with(|| {
            entries.push(Entry {
                label: label.to_string(),
                ..Entry::default()
            });
            entries.len() - 1
        });
        let entry = &mut entries[e];
        match entry.cols[axis] {
            Some(j) => {
                entry.dup.get_or_insert((j, i));
            }
            None => entry.cols[axis] = Some(i),
        }
    }
    drop(index);
    let complete: Vec<&Entry> = entries
        .iter()
        .filter(|e| e.cols.iter().all(Option::is_some))
        .collect();
    if complete.is_empty() {
        let first: Vec<&str> = names.iter().take(4).map(String::as_str).collect();
        return Err(MarkerError::NotTrajectory {
            path: path.to_path_buf(),
            why: if names.iter().all(String::is_empty) {
                "it is empty, or its first line is".into()
            } else {
                format!(
                    "its first line (`{}`) has no LABEL_x,LABEL_y,LABEL_z columns",
                    quote(&first.join(","), QUOTE_CHARS)
                )
            },
        });
    }
    let labels: Vec<String> = complete.iter().map(|e| e.label.clone()).collect();
    let found = resolve(path, wanted, &labels, |i| format!("label {}", i + 1))?;
    let mut cols: Vec<[usize; 3]> = Vec::with_capacity(found.len());
    for (w, &i) in wanted.iter().zip(&found) {
        let e = complete[i];
        if let Some((a, b)) = e.dup {
            let col = |c: usize| format!("column {} (`{}`)", c + 1, quote(&names[c], QUOTE_CHARS));
            return Err(MarkerError::DuplicateLabel {
                path: path.to_path_buf(),
                label: w.clone(),
                first: col(a),
                second: col(b),
            });
        }
        cols.push(e.cols.map(|c| c.unwrap_or(0)));
    }
    drop(labels);
    drop(entries);
    let frame_col = names.iter().position(|h| h.eq_ignore_ascii_case("frame"));
    let time_col = names.iter().position(|h| h.eq_ignore_ascii_case("time"));

    let mut trial = Trial::with_capacity(wanted, 0);
    let mut record = ::csv::ByteRecord::new();
    let mut row: i64 = 0;
    loop {
        count.set(0);
        match reader.read_byte_record(&mut record) {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => {
                // A short last row: the file was cut inside it.
                if matches!(e.kind(), ::csv::ErrorKind::UnequalLengths { .. })
                    && matches!(reader.read_byte_record(&mut record), Ok(false))
                {
                    return Err(MarkerError::CsvCut {
                        path: path.to_path_buf(),
                        line: e.position().map_or(line + 1, |p| p.line()),
                        partial: Box::new(trial),
                    });
                }
                return Err(csv_err(e, false, line + 1));
            }
        }
        row += 1;
        line = record.position().map_or(line + 1, |p| p.line());
        if let Some((c, f)) = record
            .iter()
            .enumerate()
            .find(|(_, f)| f.len() > MAX_FIELD_BYTES)
        {
            return Err(limit(
                line,
                format!(
                    "the cell of column `{}` is {} bytes long, more than {MAX_FIELD_BYTES} (the limit)",
                    quote(names.get(c).map_or("?", String::as_str), QUOTE_CHARS),
                    f.len()
                ),
            ));
        }
        let cell = |c: usize| record.get(c).unwrap_or(b"");
        let number = |c: usize| -> Result<Option<f64>, MarkerError> {
            let bytes = cell(c);
            let text = std::str::from_utf8(bytes).ok();
            // Empty cells (and NaN, which spreadsheet and pandas exports
            // write for gaps) mark a missing value.
            if bytes.is_empty() || text.is_some_and(|t| t.eq_ignore_ascii_case("nan")) {
                return Ok(None);
            }
            match text.map(str::parse::<f64>) {
                Some(Ok(v)) if v.is_finite() => Ok(Some(v)),
                _ => Err(MarkerError::NotANumber {
                    path: path.to_path_buf(),
                    line,
                    column: names.get(c).map_or("?", String::as_str).to_string(),
                    text: String::from_utf8_lossy(bytes).into_owned(),
                }),
            }
        };
        let frame = match frame_col {
            Some(c) => match number(c)? {
                Some(f) if f.fract() == 0.0 && f.abs() < 9e15 => f as i64,
                _ => {
                    return Err(MarkerError::FrameNotWhole {
                        path: path.to_path_buf(),
                        line,
                        text: String::from_utf8_lossy(cell(c)).into_owned(),
                    });
                }
            },
            None => row,
        };
        let time = match time_col {
            Some(c) => number(c)?,
            None => rate.map(|r| (frame - 1) as f64 / r),
        };
        trial.frames.push(frame);
        trial.times.push(time);
        for (m, c) in cols.iter().enumerate() {
            let xyz = [number(c[0])?, number(c[1])?, number(c[2])?];
            trial.points[m].push(match xyz {
                [Some(x), Some(y), Some(z)] => Some(Vector3::new(x, y, z)),
                _ => None,
            });
        }
    }
    Ok(trial)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(csv: &str, wanted: &[&str]) -> Result<Trial, MarkerError> {
        let wanted: Vec<String> = wanted.iter().map(|s| s.to_string()).collect();
        read(Path::new("t.csv"), csv.as_bytes(), &wanted, None)
    }

    #[test]
    fn csv_gaps_and_labels() {
        let csv = "frame,time,A_x,A_y,A_z,B_x,B_y,B_z\n1,0,1,2,3,4,5,6\n2,0.01,,2,3,4,5,6\n";
        let t = load(csv, &["b", "A"]).unwrap();
        assert_eq!(t.frames, [1, 2]);
        assert_eq!(t.times, [Some(0.0), Some(0.01)]);
        assert_eq!(t.points[0][1], Some(Vector3::new(4.0, 5.0, 6.0)));
        assert_eq!(t.points[1][1], None);
        assert_eq!(t.labels, ["b", "A"]);
        let e = load(csv, &["AA"]).unwrap_err();
        assert!(e.to_string().contains("closest labels: A, B"), "{e}");
        let e = load("A_x,A_y,A_z\n1,x,3\n", &["A"]).unwrap_err();
        assert!(
            e.to_string().contains("line 2: column `A_y` holds `x`"),
            "{e}"
        );
        assert!(matches!(e, MarkerError::NotANumber { line: 2, .. }));
    }

    #[test]
    fn a_cut_last_row_keeps_the_whole_rows() {
        match load("A_x,A_y,A_z\n1,2,3\n4,5,6\n7,8", &["A"]) {
            Err(MarkerError::CsvCut {
                line: 4, partial, ..
            }) => {
                assert_eq!(partial.frames, [1, 2]);
            }
            other => panic!("{other:?}"),
        }
        // A short row that is not the last is a malformed file.
        let e = load("A_x,A_y,A_z\n1,2\n4,5,6\n", &["A"]).unwrap_err();
        assert!(matches!(e, MarkerError::Csv { header: false, .. }), "{e}");
    }

    #[test]
    fn duplicate_columns_are_named() {
        let e = load("A_x,A_y,A_z,a_x\n1,2,3,4\n", &["A"]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.csv: marker `A` is in the file twice (column 1 (`A_x`) and column 4 (`a_x`)); rename one"
        );
        // A duplicate of a marker not asked for does not matter.
        assert!(load("A_x,A_y,A_z,B_x,B_x,B_y,B_z\n1,2,3,4,5,6,7\n", &["A"]).is_ok());
    }

    #[test]
    fn not_a_trajectory_file() {
        let e = load("Dear diary, today\nI walked.\n", &["A"]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("t.csv: not a C3D, CSV or TRC trajectory file: its first line"),
            "{e}"
        );
        assert!(matches!(
            load("", &["A"]),
            Err(MarkerError::NotTrajectory { .. })
        ));
    }

    #[test]
    fn limits_on_lines_cells_and_columns() {
        let long = format!("A_x,A_y,A_z\n1,2,{}\n", "3".repeat(MAX_FIELD_BYTES + 1));
        let e = load(&long, &["A"]).unwrap_err();
        assert!(
            e.to_string()
                .contains("line 2: the cell of column `A_z` is 4097 bytes long"),
            "{e}"
        );
        // One line longer than the line limit, never held whole.
        let huge = vec![b'1'; MAX_LINE_BYTES as usize + 100_000];
        let mut csv = b"A_x,A_y,A_z\n".to_vec();
        csv.extend_from_slice(&huge);
        let wanted = ["A".to_string()];
        let e = read(Path::new("t.csv"), &csv[..], &wanted, None).unwrap_err();
        assert!(
            e.to_string()
                .contains("line 2: the line is longer than 8388608 bytes"),
            "{e}"
        );
        let many = format!("{}\n", vec!["c"; MAX_COLUMNS + 1].join(","));
        let e = load(&many, &["A"]).unwrap_err();
        assert!(e.to_string().contains("200001 columns"), "{e}");
    }
}
