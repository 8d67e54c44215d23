//! Segment orientation relative to the lab, and relative to the walking direction (the progression frame of Plug-in Gait's pelvis angles).
//!
//! A segment can be measured against a fixed frame instead of another
//! segment: T_c = R_seg^T R_ref (eq. 1.15 with the reference frame as
//! "proximal"), the same reference in every frame of the trial.
//!
//! - [`Reference::Lab`]: the lab axes themselves (R_ref = I).
//! - [`Reference::Progression`]: x a signed horizontal lab axis (+-X or
//!   +-Y, of the two horizontal axes), z the lab's vertical axis ([`Up`],
//!   +Z unless said otherwise), y = z x x. Vicon's rule
//!   ([`progression_rule`]): if the walker (`LASI` when the trial has it,
//!   else the segment's origin) moves more than [`WALKING_PROGRESSION`]
//!   (800 mm) horizontally between its first and last present frames, the
//!   horizontal axis nearest that displacement; otherwise (a static
//!   trial) the pelvis facing direction (mid-PSIS to mid-ASIS, see
//!   [`facing`]) averaged over the middle 10 % of the frames, snapped to
//!   the nearest signed axis. Plug-in Gait reports its pelvis, thorax,
//!   head and foot progression angles against it (Y-X-Z, frame intrinsic):
//!   tests/data's `gait-pig-nz.c3d` walks along -X and its
//!   `RPelvisAngles`/`LPelvisAngles` are reproduced to 1e-3 degrees
//!   (`mocap/tests/pelvis.rs`); the static trials of
//!   `tests/data/pycgm-full-body` take the facing branch
//!   (`mocap/tests/full_body.rs`).
//!
//! The vertical axis is the caller's to give: the marker readers do not
//! report a file's own vertical axis (C3D's `POINT:Y_SCREEN` hint), so
//! [`Up::default`] is +Z, the common lab convention.

use crate::joint::{TrialError, TrialFrame, trial_joint_angles};
use crate::markers::Trial;
use crate::trial::{Refusal, Segment, Side, TrialAngles, TrialAnglesError, segment_frames};
use nalgebra::{Matrix3, Rotation3, Vector3};
use rotseq::{Axis, SequenceKind};
use std::fmt;

/// What a segment's orientation is measured against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reference {
    /// The lab axes (R_ref = I).
    Lab,
    /// The walking direction: see the module documentation.
    Progression,
}

/// The lab's vertical axis, pointing up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Up {
    /// The axis.
    pub axis: Axis,
    /// Whether up is its positive direction.
    pub positive: bool,
}

impl Default for Up {
    /// +Z.
    fn default() -> Up {
        Up {
            axis: Axis::Z,
            positive: true,
        }
    }
}

impl Up {
    /// The unit vector up, lab coordinates.
    pub fn vector(self) -> Vector3<f64> {
        signed(self.axis, self.positive)
    }
}

fn signed(axis: Axis, positive: bool) -> Vector3<f64> {
    let mut v = Vector3::zeros();
    v[axis as usize] = if positive { 1.0 } else { -1.0 };
    v
}

/// Why no progression frame could be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProgressionError {
    /// The segment's origin is present in fewer than two frames.
    TooFewFrames {
        /// Frames in which it is present.
        present: usize,
    },
    /// The origin moved less than [`MIN_PROGRESSION`] horizontally between
    /// its first and last present frames (a standing trial): the walking
    /// direction is undefined.
    NoProgression {
        /// The horizontal net displacement, in the markers' unit.
        displacement: f64,
    },
    /// A static trial whose pelvis facing direction is missing in the
    /// middle 10 % of its frames, or not horizontal.
    NoFacing {
        /// Rows of the middle 10 % with a facing direction.
        rows: usize,
    },
}

impl fmt::Display for ProgressionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProgressionError::TooFewFrames { present } => write!(
                f,
                "the walking direction needs the segment origin in two frames or more; it is present in {present}"
            ),
            ProgressionError::NoProgression { displacement } => write!(
                f,
                "the segment origin moved only {displacement:.3} horizontally over the trial: no walking direction (use the lab frame)"
            ),
            ProgressionError::NoFacing { rows } => write!(
                f,
                "a static trial: the progression frame needs the pelvis facing direction (RASI, LASI and RPSI, LPSI or SACR; or PELO, PELA) in the middle 10 % of the frames; {rows} frame(s) there have it, none horizontal"
            ),
        }
    }
}

impl std::error::Error for ProgressionError {}

/// The least horizontal net displacement of a walking direction, in the
/// markers' unit (1 mm for files in millimetres; a walk covers metres).
pub const MIN_PROGRESSION: f64 = 1.0;

/// The progression frame (axes as columns, lab coordinates) from the
/// trajectory of a segment's origin: x the horizontal lab axis, signed,
/// nearest the net displacement from the first to the last present frame
/// (on an exact tie between the two, the first in x, y, z order); z up;
/// y = z x x.
///
/// ```
/// use nalgebra::Vector3;
/// use rotseq_mocap::frames::{Up, progression_frame};
///
/// // Walking along -X, drifting a little in Y.
/// let origin = [Some(Vector3::new(0.0, 0.0, 900.0)), None, Some(Vector3::new(-2000.0, 150.0, 905.0))];
/// let r = progression_frame(&origin, Up::default()).unwrap();
/// assert_eq!(r.matrix().column(0), Vector3::new(-1.0, 0.0, 0.0));
/// assert_eq!(r.matrix().column(1), Vector3::new(0.0, -1.0, 0.0));
/// ```
pub fn progression_frame(
    origin: &[Option<Vector3<f64>>],
    up: Up,
) -> Result<Rotation3<f64>, ProgressionError> {
    let present = origin.iter().flatten().count();
    let (Some(first), Some(last)) = (
        origin.iter().flatten().next(),
        origin.iter().flatten().next_back(),
    ) else {
        return Err(ProgressionError::TooFewFrames { present });
    };
    if present < 2 {
        return Err(ProgressionError::TooFewFrames { present });
    }
    let z = up.vector();
    let d = last - first;
    let horizontal = d - z * z.dot(&d);
    let displacement = horizontal.norm();
    // `!(a >= b)` also refuses a NaN displacement.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(displacement >= MIN_PROGRESSION) {
        return Err(ProgressionError::NoProgression { displacement });
    }
    Ok(frame_of(snap(&horizontal, up), up))
}

/// The walker's least horizontal displacement over a walking trial, in
/// the markers' unit (mm): Vicon's threshold between a walk and a static
/// trial.
pub const WALKING_PROGRESSION: f64 = 800.0;

/// The signed horizontal lab axis nearest `v` (on an exact tie, the first
/// in x, y, z order), as a unit vector.
fn snap(v: &Vector3<f64>, up: Up) -> Vector3<f64> {
    let axis = [Axis::X, Axis::Y, Axis::Z]
        .into_iter()
        .filter(|a| *a != up.axis)
        .fold(None::<Axis>, |best, a| match best {
            Some(b) if v[b as usize].abs() >= v[a as usize].abs() => Some(b),
            _ => Some(a),
        })
        .unwrap_or(Axis::X);
    signed(axis, v[axis as usize] > 0.0)
}

/// The frame of x axis `x` (horizontal, unit) and z up.
fn frame_of(x: Vector3<f64>, up: Up) -> Rotation3<f64> {
    let z = up.vector();
    let y = z.cross(&x);
    Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]))
}

/// The pelvis facing direction in every row of `trial`, from the markers
/// it has: mid-PSIS (`RPSI`, `LPSI`; else `SACR`) to mid-ASIS (`RASI`,
/// `LASI`); else the pelvis bone markers `PELO` to `PELA` (its x axis);
/// `None` in a row missing one of them, or for the whole trial when it
/// has neither set.
pub fn facing(trial: &Trial) -> Option<Vec<Option<Vector3<f64>>>> {
    let rows = trial.frames.len();
    let get = |labels: &[&str]| -> Option<Vec<&[Option<Vector3<f64>>]>> {
        labels.iter().map(|l| trial.marker(l)).collect()
    };
    let mean = |ms: &[&[Option<Vector3<f64>>]], r: usize| -> Option<Vector3<f64>> {
        let mut sum = Vector3::zeros();
        for m in ms {
            sum += m[r]?;
        }
        Some(sum / ms.len() as f64)
    };
    let pair = |front: Vec<&[Option<Vector3<f64>>]>, back: Vec<&[Option<Vector3<f64>>]>| {
        (0..rows)
            .map(|r| Some(mean(&front, r)? - mean(&back, r)?))
            .collect()
    };
    let asis = get(&["RASI", "LASI"]);
    let psis = get(&["RPSI", "LPSI"]).or_else(|| get(&["SACR"]));
    if let (Some(front), Some(back)) = (asis, psis) {
        return Some(pair(front, back));
    }
    let (o, a) = (get(&["PELO"])?, get(&["PELA"])?);
    Some(pair(a, o))
}

/// Vicon's progression frame (see the module documentation): from the
/// walker's trajectory if it moves more than [`WALKING_PROGRESSION`]
/// horizontally between its first and last present frames, else from
/// `facing` (per row, lab coordinates) averaged over the middle 10 % of
/// the rows (at least one), snapped to the nearest signed horizontal lab
/// axis. Without `facing`, a walker that moves at least
/// [`MIN_PROGRESSION`] still gives its axis ([`progression_frame`]).
///
/// ```
/// use nalgebra::Vector3;
/// use rotseq_mocap::frames::{Up, progression_rule};
///
/// // Standing still, facing 35 degrees off +X: the frame is +X's.
/// let still = vec![Some(Vector3::new(0.0, 0.0, 900.0)); 10];
/// let f = Vector3::new(35f64.to_radians().cos(), 35f64.to_radians().sin(), 0.0);
/// let r = progression_rule(&still, Some(&vec![Some(f); 10]), Up::default()).unwrap();
/// assert_eq!(r.matrix().column(0), Vector3::x());
/// ```
///
/// # Errors
/// [`ProgressionError`]: a static trial without facing rows in the middle
/// 10 %, or whose mean facing is not horizontal; without `facing`, as
/// [`progression_frame`].
pub fn progression_rule(
    walker: &[Option<Vector3<f64>>],
    facing: Option<&[Option<Vector3<f64>>]>,
    up: Up,
) -> Result<Rotation3<f64>, ProgressionError> {
    let z = up.vector();
    let horizontal = |d: Vector3<f64>| d - z * z.dot(&d);
    if let (Some(first), Some(last)) = (
        walker.iter().flatten().next(),
        walker.iter().flatten().next_back(),
    ) {
        let d = horizontal(last - first);
        if d.norm() > WALKING_PROGRESSION {
            return Ok(frame_of(snap(&d, up), up));
        }
    }
    let Some(facing) = facing else {
        return progression_frame(walker, up);
    };
    let n = facing.len();
    let lo = (n as f64 * 0.45).floor() as usize;
    let hi = ((n as f64 * 0.55).ceil() as usize).max(lo + 1).min(n);
    let mut sum = Vector3::zeros();
    let mut count = 0usize;
    for f in facing[lo.min(n)..hi].iter().flatten() {
        sum += horizontal(*f);
        count += 1;
    }
    let mean = if count > 0 { sum / count as f64 } else { sum };
    let size = mean.norm();
    // `!(a > 0)` also refuses a NaN mean.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(size > 0.0) {
        return Err(ProgressionError::NoFacing { rows: count });
    }
    Ok(frame_of(snap(&mean, up), up))
}

/// The joint angles of `segment` relative to `reference` in every row of
/// `trial`: T_c = R_seg^T R_ref (eq. 1.15, the reference as the proximal
/// frame), decomposed frame/intrinsic in `kind`; `None` where a marker is
/// missing. The progression frame is built from the segment's first marker
/// (its origin O).
///
/// # Errors
/// As [`crate::trial::trial_angles`], and [`FrameAnglesError::Progression`]
/// when the trial has no walking direction.
pub fn trial_angles_in(
    trial: &Trial,
    kind: SequenceKind,
    reference: Reference,
    up: Up,
    segment: &Segment,
) -> Result<Vec<TrialFrame>, FrameAnglesError> {
    let TrialAngles { angles, refused } =
        trial_angles_in_lenient(trial, kind, reference, up, segment)?;
    match refused.first() {
        None => Ok(angles),
        Some(r) => Err(FrameAnglesError::Trial(TrialAnglesError::Segment {
            frame: r.frame,
            side: r.side,
            markers: segment.markers.clone(),
            error: r.error,
        })),
    }
}

/// [`trial_angles_in`], with the rows whose markers the geometry refuses
/// as `None` and listed in [`TrialAngles::refused`] (as
/// [`crate::trial::trial_angles_lenient`] does for two segments).
///
/// # Errors
/// A marker not in the trial, an undecomposable row, or no walking
/// direction.
pub fn trial_angles_in_lenient(
    trial: &Trial,
    kind: SequenceKind,
    reference: Reference,
    up: Up,
    segment: &Segment,
) -> Result<TrialAngles, FrameAnglesError> {
    let mut refused = Vec::new();
    let (reference, segment) = reference_and_segment(trial, reference, up, segment, &mut refused)?;
    Ok(TrialAngles {
        angles: trial_joint_angles(kind, &reference, &segment)?,
        refused,
    })
}

/// The reference frame repeated for every row (as the "proximal" segment),
/// and the segment's frames (`None` where a marker is missing, or where the
/// geometry refuses the markers: those rows are pushed to `refused`).
#[allow(clippy::type_complexity)]
pub fn reference_and_segment(
    trial: &Trial,
    reference: Reference,
    up: Up,
    segment: &Segment,
    refused: &mut Vec<Refusal>,
) -> Result<(Vec<Option<Rotation3<f64>>>, Vec<Option<Rotation3<f64>>>), FrameAnglesError> {
    let rows = 0..trial.frames.len();
    let distal = segment_frames(trial, segment, Side::Distal, rows, &mut |_| {}, refused)
        .map_err(FrameAnglesError::Trial)?;
    let r = match reference {
        Reference::Lab => Rotation3::identity(),
        Reference::Progression => trial_progression(trial, up, segment)?,
    };
    Ok((vec![Some(r); distal.len()], distal))
}

/// The progression frame of `trial` ([`progression_rule`]): the walker is
/// `LASI` when the trial has it, else `segment`'s origin; the facing
/// direction is [`facing`]'s, else (a trial without pelvis markers) the
/// segment's own x axis when its first two markers are O and the x axis
/// point (four-marker segments).
///
/// # Errors
/// The segment's origin not in the trial, or [`progression_rule`]'s.
pub fn trial_progression(
    trial: &Trial,
    up: Up,
    segment: &Segment,
) -> Result<Rotation3<f64>, FrameAnglesError> {
    let origin = trial.marker(&segment.markers[0]).ok_or_else(|| {
        FrameAnglesError::Trial(TrialAnglesError::NotInTrial {
            side: Side::Distal,
            label: segment.markers[0].clone(),
        })
    })?;
    let walker = trial.marker("LASI").unwrap_or(origin);
    let own = || -> Option<Vec<Option<Vector3<f64>>>> {
        if segment.construction != crate::segment::Construction::AxisPoints {
            return None;
        }
        let x = trial.marker(&segment.markers[1])?;
        Some(
            origin
                .iter()
                .zip(x)
                .map(|(o, x)| Some((*x)? - (*o)?))
                .collect(),
        )
    };
    let facing = facing(trial).or_else(own);
    progression_rule(walker, facing.as_deref(), up).map_err(FrameAnglesError::Progression)
}

/// Why [`trial_angles_in`] refused a trial.
#[derive(Clone, Debug, PartialEq)]
pub enum FrameAnglesError {
    /// The segment's markers or frames (as for two segments).
    Trial(TrialAnglesError),
    /// No walking direction.
    Progression(ProgressionError),
}

impl fmt::Display for FrameAnglesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FrameAnglesError::Trial(e) => e.fmt(f),
            FrameAnglesError::Progression(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for FrameAnglesError {}

impl From<TrialError> for FrameAnglesError {
    fn from(e: TrialError) -> Self {
        FrameAnglesError::Trial(TrialAnglesError::Joint(e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progression_axes_and_errors() {
        let p = |x: f64, y: f64| Some(Vector3::new(x, y, 900.0));
        let r = progression_frame(&[p(0.0, 0.0), p(100.0, -300.0)], Up::default()).unwrap();
        assert_eq!(r.matrix().column(0), Vector3::new(0.0, -1.0, 0.0));
        assert_eq!(r.matrix().column(1), Vector3::new(1.0, 0.0, 0.0));
        assert!((r.matrix().determinant() - 1.0).abs() < 1e-15);
        let r = progression_frame(&[p(0.0, 0.0), p(300.0, 300.0)], Up::default()).unwrap();
        assert_eq!(r.matrix().column(0), Vector3::x());
        // Y up: horizontal axes X and Z.
        let up = Up {
            axis: Axis::Y,
            positive: true,
        };
        let q = |x: f64, z: f64| Some(Vector3::new(x, 900.0, z));
        let r = progression_frame(&[q(0.0, 0.0), q(10.0, 2000.0)], up).unwrap();
        assert_eq!(r.matrix().column(0), Vector3::z());
        assert_eq!(r.matrix().column(2), Vector3::y());
        assert_eq!(r.matrix().column(1), Vector3::x());
        assert_eq!(
            progression_frame(&[p(0.0, 0.0), None], Up::default()),
            Err(ProgressionError::TooFewFrames { present: 1 })
        );
        let e = progression_frame(&[p(0.0, 0.0), p(0.5, 0.0)], Up::default()).unwrap_err();
        assert!(e.to_string().contains("no walking direction"), "{e}");
        let e = progression_frame(&[p(0.0, 0.0), p(f64::NAN, 0.0)], Up::default()).unwrap_err();
        assert!(matches!(e, ProgressionError::NoProgression { .. }));
    }

    #[test]
    fn vicon_rule_walk_or_facing() {
        let p = |x: f64, y: f64| Some(Vector3::new(x, y, 900.0));
        let up = Up::default();
        // Walking 900 mm along -Y: the displacement, whatever the facing.
        let walk = [p(0.0, 0.0), p(10.0, -900.0)];
        let facing = [Some(Vector3::x()); 2];
        let r = progression_rule(&walk, Some(&facing), up).unwrap();
        assert_eq!(r.matrix().column(0), -Vector3::y());
        // 799 mm is a static trial: the facing direction, snapped.
        let still = [p(0.0, 0.0), p(0.0, -799.0)];
        let r = progression_rule(&still, Some(&facing), up).unwrap();
        assert_eq!(r.matrix().column(0), Vector3::x());
        // Only the middle 10 % of the rows count: rows 45..55 of 100.
        let mut facing = vec![Some(Vector3::new(-1.0, 0.2, 0.3)); 100];
        facing[..45].fill(Some(Vector3::y()));
        facing[55..].fill(Some(Vector3::y()));
        let still = vec![p(0.0, 0.0); 100];
        let r = progression_rule(&still, Some(&facing), up).unwrap();
        assert_eq!(r.matrix().column(0), -Vector3::x());
        assert!((r.matrix().determinant() - 1.0).abs() < 1e-15);
        // No facing row there: an error, not a guess.
        facing[40..60].fill(None);
        assert_eq!(
            progression_rule(&still, Some(&facing), up),
            Err(ProgressionError::NoFacing { rows: 0 })
        );
        // Without facing, a walker under 800 mm still gives its axis.
        let r = progression_rule(&[p(0.0, 0.0), p(0.0, 300.0)], None, up).unwrap();
        assert_eq!(r.matrix().column(0), Vector3::y());
    }
}
