//! The CSV reader behind [`load`](super::load): columns `LABEL_x,LABEL_y,LABEL_z`, optional `frame` and `time`.

use super::{MarkerError, Trial, resolve};
use nalgebra::Vector3;
use std::path::Path;

/// Reads `wanted` from the CSV file `bytes` (read from `path`); `rate` (Hz)
/// gives rows a time when there is no `time` column.
pub(super) fn load(
    path: &Path,
    bytes: &[u8],
    wanted: &[String],
    rate: Option<f64>,
) -> Result<Trial, MarkerError> {
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(::csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(bytes);
    let header: Vec<String> = reader
        .headers()
        .map_err(|error| MarkerError::Csv {
            path: path.to_path_buf(),
            header: true,
            error,
        })?
        .iter()
        .map(str::to_string)
        .collect();
    // Marker labels: columns LABEL_x, LABEL_y, LABEL_z.
    let column = |label: &str, axis: char| {
        header.iter().position(|h| {
            h.len() == label.len() + 2
                && h.is_char_boundary(label.len())
                && h[..label.len()].eq_ignore_ascii_case(label)
                && h[label.len()..].eq_ignore_ascii_case(&format!("_{axis}"))
        })
    };
    let mut labels: Vec<String> = Vec::new();
    for h in &header {
        if let Some(l) = h.strip_suffix("_x").or_else(|| h.strip_suffix("_X")) {
            if column(l, 'y').is_some() && column(l, 'z').is_some() {
                labels.push(l.to_string());
            }
        }
    }
    let found = resolve(wanted, &labels)?;
    let cols: Vec<[usize; 3]> = found
        .iter()
        .map(|&i| {
            let l = &labels[i];
            // resolve() found the label among those with all three columns.
            ['x', 'y', 'z'].map(|a| column(l, a).unwrap_or(0))
        })
        .collect();
    let frame_col = header.iter().position(|h| h.eq_ignore_ascii_case("frame"));
    let time_col = header.iter().position(|h| h.eq_ignore_ascii_case("time"));
    let mut frames = Vec::new();
    let mut times = Vec::new();
    let mut points: Vec<Vec<Option<Vector3<f64>>>> = vec![Vec::new(); wanted.len()];
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|error| MarkerError::Csv {
            path: path.to_path_buf(),
            header: false,
            error,
        })?;
        let line = record.position().map_or(row as u64 + 2, |p| p.line());
        let cell = |c: usize| record.get(c).unwrap_or("");
        let number = |c: usize| -> Result<Option<f64>, MarkerError> {
            let text = cell(c);
            // Empty cells (and NaN, which spreadsheet and pandas exports
            // write for gaps) mark a missing value.
            if text.is_empty() || text.eq_ignore_ascii_case("nan") {
                return Ok(None);
            }
            match text.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Some(v)),
                _ => Err(MarkerError::NotANumber {
                    path: path.to_path_buf(),
                    line,
                    column: header.get(c).map_or("?", String::as_str).to_string(),
                    text: text.to_string(),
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
                        text: cell(c).to_string(),
                    });
                }
            },
            None => row as i64 + 1,
        };
        let time = match time_col {
            Some(c) => number(c)?,
            None => rate.map(|r| (frame - 1) as f64 / r),
        };
        frames.push(frame);
        times.push(time);
        for (m, c) in cols.iter().enumerate() {
            let xyz = [number(c[0])?, number(c[1])?, number(c[2])?];
            points[m].push(match xyz {
                [Some(x), Some(y), Some(z)] => Some(Vector3::new(x, y, z)),
                _ => None,
            });
        }
    }
    Ok(Trial {
        labels: wanted.to_vec(),
        frames,
        times,
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_gaps_and_labels() {
        let csv = "frame,time,A_x,A_y,A_z,B_x,B_y,B_z\n1,0,1,2,3,4,5,6\n2,0.01,,2,3,4,5,6\n";
        let t = load(
            Path::new("t.csv"),
            csv.as_bytes(),
            &["b".into(), "A".into()],
            None,
        )
        .unwrap();
        assert_eq!(t.frames, [1, 2]);
        assert_eq!(t.times, [Some(0.0), Some(0.01)]);
        assert_eq!(t.points[0][1], Some(Vector3::new(4.0, 5.0, 6.0)));
        assert_eq!(t.points[1][1], None);
        assert_eq!(t.labels, ["b", "A"]);
        let e = load(Path::new("t.csv"), csv.as_bytes(), &["AA".into()], None).unwrap_err();
        assert!(e.to_string().contains("closest labels: A, B"), "{e}");
        let bad = "A_x,A_y,A_z\n1,x,3\n";
        let e = load(Path::new("t.csv"), bad.as_bytes(), &["A".into()], None).unwrap_err();
        assert!(
            e.to_string().contains("line 2: column `A_y` holds `x`"),
            "{e}"
        );
        assert!(matches!(e, MarkerError::NotANumber { line: 2, .. }));
    }
}
