//! Joint angles of a whole trial from its marker trajectories: a segment frame per segment and frame, then eq. 1.15.
//!
//! [`trial_angles`] builds the proximal and distal segment frames
//! ([`segment_frame`]) in every row of a [`Trial`] and hands them to
//! [`trial_joint_angles`]: T_c = R_dist^T R_prox (eq. 1.15) decomposed in
//! the frame/intrinsic form of the chosen sequence. A row in which a marker
//! of either segment is missing stays in the output as `None`; nothing is
//! interpolated and nothing is dropped, so output index = row index.

use crate::joint::{TrialError, TrialFrame, trial_joint_angles};
use crate::markers::Trial;
use crate::segment::{
    Construction, DefinitionError, SegmentError, check_definition, segment_frame,
};
use nalgebra::{Rotation3, Vector3};
use rotseq::SequenceKind;
use std::error::Error;
use std::fmt;

/// One segment of a joint: the labels of its markers in the order its
/// [`Construction`] reads them (`O,X,Y,Z` or `O,A,P`).
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// Marker labels in construction order, as asked of [`crate::markers::load`].
    pub markers: Vec<String>,
    /// How the frame is built from them.
    pub construction: Construction,
}

/// Which of a joint's two segments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The proximal segment (R_prox of eq. 1.15).
    Proximal,
    /// The distal segment (R_dist of eq. 1.15).
    Distal,
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Side::Proximal => "proximal",
            Side::Distal => "distal",
        })
    }
}

/// Why [`trial_angles`] refused a trial.
#[derive(Clone, Debug, PartialEq)]
pub enum TrialAnglesError {
    /// A segment's marker was not among the labels the trial was read with.
    NotInTrial {
        /// The segment.
        side: Side,
        /// The label.
        label: String,
    },
    /// The markers of one row fix no segment frame (coincident, collinear,
    /// mislabelled, ...).
    Segment {
        /// The row's frame number ([`Trial::frames`]).
        frame: i64,
        /// The segment.
        side: Side,
        /// Its marker labels.
        markers: Vec<String>,
        /// What was wrong.
        error: SegmentError,
    },
    /// The joint rotation of a row could not be decomposed.
    Joint(TrialError),
    /// A segment's marker labels define no frame (a label named twice, the
    /// wrong number of labels): refused before any row is read.
    Definition {
        /// The segment.
        side: Side,
        /// Its marker labels.
        markers: Vec<String>,
        /// What was wrong.
        error: DefinitionError,
    },
}

impl fmt::Display for TrialAnglesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrialAnglesError::NotInTrial { side, label } => write!(
                f,
                "marker `{label}` of the {side} segment was not read into the trial"
            ),
            TrialAnglesError::Segment {
                frame,
                side,
                markers,
                error,
            } => write!(
                f,
                "frame {frame}: {side} segment ({}): {error}",
                markers.join(",")
            ),
            TrialAnglesError::Joint(e) => e.fmt(f),
            TrialAnglesError::Definition {
                side,
                markers,
                error,
            } => write!(f, "{side} segment ({}): {error}", markers.join(",")),
        }
    }
}

// The messages include the underlying error's text: no `source`, so a
// reporter that walks the chain does not print it twice.
impl Error for TrialAnglesError {}

impl From<TrialError> for TrialAnglesError {
    fn from(e: TrialError) -> Self {
        TrialAnglesError::Joint(e)
    }
}

/// A row whose markers are all present but fix no segment frame: the
/// geometry refused them (coincident, collinear, not finite, ...).
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal {
    /// The row's index in the trial.
    pub row: usize,
    /// The row's frame number ([`Trial::frames`]).
    pub frame: i64,
    /// The segment whose frame was refused.
    pub side: Side,
    /// Why.
    pub error: SegmentError,
}

/// The joint angles of a trial, with the rows the geometry refused: those
/// rows are `None` in `angles`, like rows with a missing marker.
#[derive(Clone, Debug)]
pub struct TrialAngles {
    /// One entry per row of the trial.
    pub angles: Vec<TrialFrame>,
    /// The refused rows, in order (a row refused for both segments appears
    /// once, for the proximal one; a row whose distal segment is refused
    /// but whose proximal segment misses a marker is a missing row, not
    /// listed here).
    pub refused: Vec<Refusal>,
}

/// The segment frame of `segment` in `rows` of `trial`, `None` where one
/// of its markers is missing or the geometry refuses them (those rows are
/// pushed to `refused`); `progress` is called with each row's index
/// before its frame is built.
pub(crate) fn segment_frames(
    trial: &Trial,
    segment: &Segment,
    side: Side,
    rows: std::ops::Range<usize>,
    progress: &mut impl FnMut(usize),
    refused: &mut Vec<Refusal>,
) -> Result<Vec<Option<Rotation3<f64>>>, TrialAnglesError> {
    check_definition(segment.construction, &segment.markers).map_err(|error| {
        TrialAnglesError::Definition {
            side,
            markers: segment.markers.clone(),
            error,
        }
    })?;
    let tracks = segment
        .markers
        .iter()
        .map(|label| {
            trial
                .marker(label)
                .ok_or_else(|| TrialAnglesError::NotInTrial {
                    side,
                    label: label.clone(),
                })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = Vec::with_capacity(rows.len());
    let mut markers: Vec<Vector3<f64>> = Vec::with_capacity(tracks.len());
    for row in rows {
        progress(row);
        markers.clear();
        markers.extend(tracks.iter().map_while(|t| t[row]));
        if markers.len() < tracks.len() {
            out.push(None);
            continue;
        }
        match segment_frame(segment.construction, &markers) {
            Ok(r) => out.push(Some(r)),
            Err(error) => {
                refused.push(Refusal {
                    row,
                    frame: trial.frames[row],
                    side,
                    error,
                });
                out.push(None);
            }
        }
    }
    Ok(out)
}

/// Both segments' frames in every row of `trial` (`None` where a marker is
/// missing or the geometry refuses them) and the refused rows, listed as
/// [`TrialAngles::refused`] lists them: both definitions checked before any
/// row; `progress` called with each row's index, for the proximal segment,
/// then the distal one.
#[allow(clippy::type_complexity)]
pub(crate) fn joint_frames(
    trial: &Trial,
    proximal: &Segment,
    distal: &Segment,
    mut progress: impl FnMut(usize),
) -> Result<
    (
        Vec<Option<Rotation3<f64>>>,
        Vec<Option<Rotation3<f64>>>,
        Vec<Refusal>,
    ),
    TrialAnglesError,
> {
    for (segment, side) in [(proximal, Side::Proximal), (distal, Side::Distal)] {
        check_definition(segment.construction, &segment.markers).map_err(|error| {
            TrialAnglesError::Definition {
                side,
                markers: segment.markers.clone(),
                error,
            }
        })?;
    }
    let rows = 0..trial.frames.len();
    let mut refused = Vec::new();
    let p = segment_frames(
        trial,
        proximal,
        Side::Proximal,
        rows.clone(),
        &mut progress,
        &mut refused,
    )?;
    let mut distal_refused = Vec::new();
    let d = segment_frames(
        trial,
        distal,
        Side::Distal,
        rows,
        &mut progress,
        &mut distal_refused,
    )?;
    // A row refused for both segments is reported once, for the proximal
    // one; a row with a proximal marker missing is a missing row.
    refused.extend(distal_refused.into_iter().filter(|r| p[r.row].is_some()));
    refused.sort_by_key(|r| r.row);
    Ok((p, d, refused))
}

/// The joint angles of every row of `trial`: both segments' frames from
/// their markers, then T_c = R_dist^T R_prox (eq. 1.15) decomposed in the
/// frame/intrinsic form of `kind`, with each row's gimbal-lock state in
/// [`rotseq::Decomposition::lock`]. `None` where a marker of either segment
/// is missing. `trial` must have been read with every label of both
/// segments ([`crate::markers::load`]).
///
/// ```
/// use rotseq_mocap::markers::load;
/// use rotseq_mocap::trial::{Segment, trial_angles};
/// use rotseq_mocap::{Construction, Preset};
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/arm-at-rest.csv");
/// let segment = |m: [&str; 4]| Segment {
///     markers: m.map(String::from).to_vec(),
///     construction: Construction::AxisPoints,
/// };
/// let thorax = segment(["THXO", "THXX", "THXY", "THXZ"]);
/// let humerus = segment(["HUMO", "HUMX", "HUMY", "HUMZ"]);
/// let labels: Vec<String> = [&thorax, &humerus].iter().flat_map(|s| s.markers.clone()).collect();
/// let trial = load(&file, &labels, None)?;
///
/// let shoulder = Preset::find("thoracohumeral").unwrap();
/// let angles = trial_angles(&trial, shoulder.kind, &thorax, &humerus)?;
/// assert_eq!(angles.len(), 100);
/// assert!(angles[46].is_none(), "HUMX is missing in frames 45-49");
/// let elevation = angles[50].unwrap().angles.to_degrees()[1];
/// assert!((elevation - 90.0).abs() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn trial_angles(
    trial: &Trial,
    kind: SequenceKind,
    proximal: &Segment,
    distal: &Segment,
) -> Result<Vec<TrialFrame>, TrialAnglesError> {
    trial_angles_with_progress(trial, kind, proximal, distal, |_| {})
}

/// Rows per chunk of [`trial_angles_lenient`].
const CHUNK: usize = 4096;

/// [`trial_angles`], calling `progress` with the index of each row before
/// its segment frame is built: for each chunk of 4096 rows, its rows for
/// the proximal segment, then again for the distal one (0 to n - 1 twice
/// for a trial of up to 4096 rows). Strict: the first row the geometry refuses is
/// an error ([`TrialAnglesError::Segment`]); [`trial_angles_lenient`]
/// keeps such rows as `None` instead.
pub fn trial_angles_with_progress(
    trial: &Trial,
    kind: SequenceKind,
    proximal: &Segment,
    distal: &Segment,
    progress: impl FnMut(usize),
) -> Result<Vec<TrialFrame>, TrialAnglesError> {
    let out = trial_angles_lenient(trial, kind, proximal, distal, progress)?;
    match out.refused.into_iter().min_by_key(|r| r.row) {
        Some(r) => Err(TrialAnglesError::Segment {
            frame: r.frame,
            side: r.side,
            markers: match r.side {
                Side::Proximal => proximal.markers.clone(),
                Side::Distal => distal.markers.clone(),
            },
            error: r.error,
        }),
        None => Ok(out.angles),
    }
}

/// [`trial_angles_with_progress`], but a row whose markers the geometry
/// refuses (for either segment) becomes `None`, like a row with a missing
/// marker, and is listed in [`TrialAngles::refused`]: one bad frame does
/// not lose the trial.
pub fn trial_angles_lenient(
    trial: &Trial,
    kind: SequenceKind,
    proximal: &Segment,
    distal: &Segment,
    mut progress: impl FnMut(usize),
) -> Result<TrialAngles, TrialAnglesError> {
    // Both definitions before any row: a bad distal one must not wait for
    // the proximal rows.
    for (segment, side) in [(proximal, Side::Proximal), (distal, Side::Distal)] {
        check_definition(segment.construction, &segment.markers).map_err(|error| {
            TrialAnglesError::Definition {
                side,
                markers: segment.markers.clone(),
                error,
            }
        })?;
    }
    let n = trial.frames.len();
    let mut angles = Vec::with_capacity(n);
    let mut refused = Vec::new();
    // In chunks of rows, so the segment frames in memory at once are a
    // chunk's, not the trial's (160 bytes a row for the two of them).
    let mut start = 0;
    loop {
        let rows = start..(start + CHUNK).min(n);
        let mut prox_refused = Vec::new();
        let p = segment_frames(
            trial,
            proximal,
            Side::Proximal,
            rows.clone(),
            &mut progress,
            &mut prox_refused,
        )?;
        let mut distal_refused = Vec::new();
        let d = segment_frames(
            trial,
            distal,
            Side::Distal,
            rows.clone(),
            &mut progress,
            &mut distal_refused,
        )?;
        refused.extend(prox_refused);
        // A row refused for both segments is reported once, for the
        // proximal one; a row with a proximal marker missing is a missing
        // row.
        refused.extend(
            distal_refused
                .into_iter()
                .filter(|r| p[r.row - start].is_some()),
        );
        let chunk = trial_joint_angles(kind, &p, &d).map_err(|e| match e {
            TrialError::NotRotation { frame, error } => TrialError::NotRotation {
                frame: frame + start,
                error,
            },
            e => e,
        })?;
        angles.extend(chunk);
        start = rows.end;
        if start >= n {
            break;
        }
    }
    refused.sort_by_key(|r| r.row);
    Ok(TrialAngles { angles, refused })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn four(prefix: &str) -> Segment {
        Segment {
            markers: ["O", "X", "Y", "Z"]
                .map(|s| format!("{prefix}{s}"))
                .to_vec(),
            construction: Construction::AxisPoints,
        }
    }

    fn trial(rows: Vec<[Option<Vector3<f64>>; 4]>) -> Trial {
        let labels = four("P").markers.into_iter().chain(four("D").markers);
        let n = rows.len();
        let mut points = vec![Vec::new(); 8];
        for r in &rows {
            for (m, p) in r.iter().enumerate() {
                // The distal segment is the proximal one, so the angles are 0.
                points[m].push(*p);
                points[m + 4].push(*p);
            }
        }
        Trial {
            labels: labels.collect(),
            frames: (1..=n as i64).collect(),
            times: vec![None; n],
            points,
        }
    }

    #[test]
    fn missing_markers_keep_their_rows_and_bad_ones_are_errors() {
        let o = Vector3::zeros();
        let good = [o, Vector3::x(), Vector3::y(), Vector3::z()].map(Some);
        let mut gap = good;
        gap[2] = None;
        let t = trial(vec![good, gap, good]);
        let mut ticks = Vec::new();
        let a = trial_angles_with_progress(&t, SequenceKind::Zxy, &four("P"), &four("D"), |r| {
            ticks.push(r)
        })
        .unwrap();
        assert_eq!(ticks, [0, 1, 2, 0, 1, 2]);
        assert!(a[0].unwrap().angles.to_array() == [0.0; 3]);
        assert!(a[1].is_none());

        let mut bad = good;
        bad[1] = Some(o);
        let t = trial(vec![good, bad]);
        let e = trial_angles(&t, SequenceKind::Zxy, &four("P"), &four("D")).unwrap_err();
        assert_eq!(
            e,
            TrialAnglesError::Segment {
                frame: 2,
                side: Side::Proximal,
                markers: four("P").markers,
                error: SegmentError::Coincident { marker: 1 },
            }
        );
        assert!(
            e.to_string()
                .starts_with("frame 2: proximal segment (PO,PX,PY,PZ): marker 2")
        );

        // Lenient: the refused row is None and listed, the others stay.
        let t = trial(vec![good, bad, good]);
        let out =
            trial_angles_lenient(&t, SequenceKind::Zxy, &four("P"), &four("D"), |_| {}).unwrap();
        assert!(out.angles[0].is_some() && out.angles[2].is_some());
        assert!(out.angles[1].is_none());
        assert_eq!(
            out.refused,
            [Refusal {
                row: 1,
                frame: 2,
                side: Side::Proximal,
                error: SegmentError::Coincident { marker: 1 },
            }],
            "once, though the distal segment (the same markers) is refused too"
        );

        // A label named twice: refused before any row, not row by row.
        let mut twice = four("D");
        twice.markers[2] = "DX".into();
        let e = trial_angles_lenient(&t, SequenceKind::Zxy, &four("P"), &twice, |_| {
            panic!("no row is read")
        })
        .unwrap_err();
        assert_eq!(
            e,
            TrialAnglesError::Definition {
                side: Side::Distal,
                markers: twice.markers.clone(),
                error: DefinitionError::RepeatedMarker {
                    label: "DX".into(),
                    first: 1,
                    second: 2
                },
            }
        );
        assert_eq!(
            e.to_string(),
            "distal segment (DO,DX,DX,DZ): marker `DX` is named twice (markers 2 and 3); the segment's frame needs different markers"
        );

        let t = trial(vec![good]);
        let e = trial_angles(&t, SequenceKind::Zxy, &four("P"), &four("Q")).unwrap_err();
        assert_eq!(
            e,
            TrialAnglesError::NotInTrial {
                side: Side::Distal,
                label: "QO".into()
            }
        );
    }
}
