//! Segment orientation relative to the lab, and relative to the walking direction (the progression frame of Plug-in Gait's pelvis angles).
//!
//! A segment can be measured against a fixed frame instead of another
//! segment: T_c = R_seg^T R_ref (eq. 1.15 with the reference frame as
//! "proximal"), the same reference in every frame of the trial.
//!
//! - [`Reference::Lab`]: the lab axes themselves (R_ref = I).
//! - [`Reference::Progression`]: x along the lab's horizontal axis (+-X or
//!   +-Y, of the two horizontal axes) nearest the net displacement of the
//!   segment's origin over the trial, z the lab's vertical axis ([`Up`],
//!   +Z unless said otherwise), y = z x x. Plug-in Gait reports its pelvis
//!   angles so (Y-X-Z, frame intrinsic): tests/data's `gait-pig-nz.c3d`
//!   walks along -X, and its `RPelvisAngles`/`LPelvisAngles` are
//!   reproduced to 1e-3 degrees (`mocap/tests/pelvis.rs`).
//!
//! The vertical axis is the caller's to give: the marker readers do not
//! report a file's own vertical axis (C3D's `POINT:Y_SCREEN` hint), so
//! [`Up::default`] is +Z, the common lab convention.

use crate::joint::{TrialError, TrialFrame, trial_joint_angles};
use crate::markers::Trial;
use crate::trial::{Segment, Side, TrialAnglesError, segment_frames};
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
    let axis = [Axis::X, Axis::Y, Axis::Z]
        .into_iter()
        .filter(|a| *a != up.axis)
        .fold(None::<Axis>, |best, a| match best {
            Some(b) if horizontal[b as usize].abs() >= horizontal[a as usize].abs() => Some(b),
            _ => Some(a),
        })
        .unwrap_or(Axis::X);
    let x = signed(axis, horizontal[axis as usize] > 0.0);
    let y = z.cross(&x);
    Ok(Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        x, y, z,
    ])))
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
    let (reference, segment) = reference_and_segment(trial, reference, up, segment)?;
    Ok(trial_joint_angles(kind, &reference, &segment)?)
}

/// The reference frame repeated for every row (as the "proximal" segment),
/// and the segment's frames.
#[allow(clippy::type_complexity)]
pub fn reference_and_segment(
    trial: &Trial,
    reference: Reference,
    up: Up,
    segment: &Segment,
) -> Result<(Vec<Option<Rotation3<f64>>>, Vec<Option<Rotation3<f64>>>), FrameAnglesError> {
    // Strict, as before the lenient segment frames (branch hostile): the
    // first row the geometry refuses is an error.
    let mut refused = Vec::new();
    let distal = segment_frames(
        trial,
        segment,
        Side::Distal,
        0..trial.frames.len(),
        &mut |_| {},
        &mut refused,
    )
    .map_err(FrameAnglesError::Trial)?;
    if let Some(r) = refused.into_iter().next() {
        return Err(FrameAnglesError::Trial(TrialAnglesError::Segment {
            frame: r.frame,
            side: r.side,
            markers: segment.markers.clone(),
            error: r.error,
        }));
    }
    let r = match reference {
        Reference::Lab => Rotation3::identity(),
        Reference::Progression => {
            let origin = trial.marker(&segment.markers[0]).ok_or_else(|| {
                FrameAnglesError::Trial(TrialAnglesError::NotInTrial {
                    side: Side::Distal,
                    label: segment.markers[0].clone(),
                })
            })?;
            progression_frame(origin, up).map_err(FrameAnglesError::Progression)?
        }
    };
    Ok((vec![Some(r); distal.len()], distal))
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
}
