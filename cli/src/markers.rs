//! Marker trajectories in: C3D files (read with `c3dio`) and CSV files with
//! columns `LABEL_x,LABEL_y,LABEL_z`. Only the markers asked for are kept;
//! a position is `None` in a frame where the marker is missing.

use nalgebra::Vector3;
use std::fmt;
use std::path::Path;

/// The trajectories of the markers asked for, in the order asked.
#[derive(Debug)]
pub struct Trial {
    /// Frame number of each row (C3D: from the file's first frame; CSV: the
    /// `frame` column, or the row number from 1).
    pub frames: Vec<i64>,
    /// Time of each row in seconds, when known (C3D: (frame - 1) / rate;
    /// CSV: the `time` column, or (frame - 1) / --rate).
    pub times: Vec<Option<f64>>,
    /// `points[m][row]`: marker m (in the order asked) in that row, or
    /// `None` where it is missing.
    pub points: Vec<Vec<Option<Vector3<f64>>>>,
}

/// Why the markers could not be read.
#[derive(Debug)]
pub enum MarkerError {
    /// Opening or reading the file failed.
    Io(String),
    /// The C3D parser refused the file.
    C3d(String),
    /// A CSV problem, with its 1-based line when known.
    Csv(String),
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
            MarkerError::Io(e) | MarkerError::C3d(e) | MarkerError::Csv(e) => f.write_str(e),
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
pub fn load(path: &Path, wanted: &[String], rate: Option<f64>) -> Result<Trial, MarkerError> {
    let bytes = std::fs::read(path)
        .map_err(|e| MarkerError::Io(format!("reading {}: {e}", path.display())))?;
    let c3d_name = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("c3d"));
    // A C3D file's second byte is 0x50, the C3D signature.
    let c3d_magic = bytes.len() >= 512 && bytes[1] == 0x50;
    if c3d_name || c3d_magic {
        load_c3d(path, &bytes, wanted)
    } else {
        load_csv(path, &bytes, wanted, rate)
    }
}

/// Whether a C3D point is missing: its residual word is negative.
///
/// The C3D format marks an invalid point by a negative fourth word (-1 in
/// practice); its low byte is the residual, its high byte the cameras that
/// saw the point. `c3dio` 0.8 reports `residual` as that low byte read as a
/// signed byte: correct for integer files, but in floating-point files it is
/// negative for every valid point whose residual byte is 128 or more (all
/// the physical markers of the c3d.org sample are such points, with their
/// camera masks varying from frame to frame). So in a floating-point file a
/// point is missing when the word `c3dio` decoded is -1 (residual byte 0xFF,
/// all seven camera bits set), the value every writer uses; in an integer
/// file, when the residual is negative.
pub fn c3d_point_missing(p: &c3dio::data::MarkerPoint, float: bool, scale: f32) -> bool {
    if p.residual >= 0.0 || p.residual.is_nan() {
        return false;
    }
    if !float {
        return true;
    }
    let byte = if scale > 0.0 {
        (p.residual / scale).round()
    } else {
        -1.0
    };
    byte == -1.0 && p.cameras.iter().all(|&c| c)
}

fn load_c3d(path: &Path, bytes: &[u8], wanted: &[String]) -> Result<Trial, MarkerError> {
    // c3dio may index out of bounds on a truncated or corrupt file: turn a
    // panic there into an error, without the panic message.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let parsed =
        std::panic::catch_unwind(|| c3dio::C3d::from_bytes(bytes).map_err(|e| e.to_string()));
    std::panic::set_hook(hook);
    let c3d = match parsed {
        Ok(Ok(c3d)) => c3d,
        Ok(Err(e)) => {
            return Err(MarkerError::C3d(format!(
                "{}: not a readable C3D file: {e}",
                path.display()
            )));
        }
        Err(_) => {
            return Err(MarkerError::C3d(format!(
                "{}: not a readable C3D file (the C3D reader failed on its contents)",
                path.display()
            )));
        }
    };
    let points = &c3d.points;
    // C3D labels are padded with spaces: trim them.
    let labels: Vec<String> = points.labels.iter().map(|l| l.trim().to_string()).collect();
    let columns = resolve(wanted, &labels)?;
    let rows = points.rows();
    if points.cols() < labels.len() {
        return Err(MarkerError::C3d(format!(
            "{}: {} labels but data for {} points",
            path.display(),
            labels.len(),
            points.cols()
        )));
    }
    let rate = f64::from(points.frame_rate);
    let first = i64::from(points.first_frame);
    let float = matches!(points.format, c3dio::data::DataFormat::Float);
    let scale = points.scale_factor;
    let frames: Vec<i64> = (0..rows as i64).map(|i| first + i).collect();
    let times = frames
        .iter()
        .map(|&f| (rate > 0.0).then(|| (f - 1) as f64 / rate))
        .collect();
    let points = columns
        .iter()
        .map(|&c| {
            (0..rows)
                .map(|r| {
                    let p = &points[(r, c)];
                    let v = Vector3::new(
                        f64::from(p.point[0]),
                        f64::from(p.point[1]),
                        f64::from(p.point[2]),
                    );
                    (!c3d_point_missing(p, float, scale)).then_some(v)
                })
                .collect()
        })
        .collect();
    Ok(Trial {
        frames,
        times,
        points,
    })
}

fn load_csv(
    path: &Path,
    bytes: &[u8],
    wanted: &[String],
    rate: Option<f64>,
) -> Result<Trial, MarkerError> {
    let name = path.display();
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(bytes);
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| MarkerError::Csv(format!("{name}: reading the header: {e}")))?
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
        let record = record.map_err(|e| MarkerError::Csv(format!("{name}: {e}")))?;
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
                _ => Err(MarkerError::Csv(format!(
                    "{name}: line {line}: column `{}` holds `{text}`, not a finite number",
                    header.get(c).map_or("?", String::as_str)
                ))),
            }
        };
        let frame = match frame_col {
            Some(c) => match number(c)? {
                Some(f) if f.fract() == 0.0 && f.abs() < 9e15 => f as i64,
                _ => {
                    return Err(MarkerError::Csv(format!(
                        "{name}: line {line}: the frame column holds `{}`, not a whole number",
                        cell(c)
                    )));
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
        frames,
        times,
        points,
    })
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
    fn csv_gaps_and_labels() {
        let csv = "frame,time,A_x,A_y,A_z,B_x,B_y,B_z\n1,0,1,2,3,4,5,6\n2,0.01,,2,3,4,5,6\n";
        let t = load_csv(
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
        let e = load_csv(Path::new("t.csv"), csv.as_bytes(), &["AA".into()], None).unwrap_err();
        assert!(e.to_string().contains("closest labels: A, B"), "{e}");
        let bad = "A_x,A_y,A_z\n1,x,3\n";
        let e = load_csv(Path::new("t.csv"), bad.as_bytes(), &["A".into()], None).unwrap_err();
        assert!(
            e.to_string().contains("line 2: column `A_y` holds `x`"),
            "{e}"
        );
    }

    #[test]
    fn c3d_missing_rule() {
        use c3dio::data::MarkerPoint;
        let mut p = MarkerPoint::new(1.0, 2.0, 3.0);
        assert!(!c3d_point_missing(&p, true, 0.1));
        // Valid float point with residual byte 242 (as c3dio decodes it).
        p.residual = -1.4;
        p.cameras = [true, true, true, true, true, false, true];
        assert!(!c3d_point_missing(&p, true, 0.1));
        // The word -1.
        p.residual = -0.1;
        p.cameras = [true; 7];
        assert!(c3d_point_missing(&p, true, 0.1));
        // Integer files: c3dio's sign is the word's.
        p.residual = -1.4;
        assert!(c3d_point_missing(&p, false, 0.1));
    }
}
