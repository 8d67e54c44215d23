//! Joint angles from segment axes (eqs. 1.10-1.15 of the reference notes (docs/CONVENTIONS.md)).
//!
//! `R_prox` and `R_dist` hold a segment's unit axes i, j, k as columns, in
//! lab (global) coordinates (eqs. 1.10, 1.11). The joint's frame rotation is
//! T_c = R_dist^T R_prox (eq. 1.15); its frame/intrinsic decomposition in
//! the chosen sequence gives the joint angles.
//!
//! The same numbers come from SciPy as
//! `Rotation.from_matrix(R_prox.T @ R_dist).as_euler("XYZ")` (upper-case
//! sequence: vector, intrinsic), since the vector/intrinsic matrix of a
//! sequence is the transpose of its frame/intrinsic one.

use nalgebra::{Matrix3, Rotation3};
use rotseq::check::RotationInput;
use rotseq::{
    Decomposition, FrameIntrinsic, Real, RotationError, Sequence, SequenceKind, check_rotation,
};

/// T_c = R_dist^T R_prox (eq. 1.15): the frame rotation from the proximal
/// to the distal segment axes.
pub fn joint_rotation<T: Real>(r_prox: &Matrix3<T>, r_dist: &Matrix3<T>) -> Matrix3<T> {
    let p = r_prox.to_rows();
    let d = r_dist.to_rows();
    // (R_dist^T R_prox)_ij = sum_k d_ki p_kj.
    Matrix3::from_fn(|i, j| d[0][i] * p[0][j] + d[1][i] * p[1][j] + d[2][i] * p[2][j])
}

/// T_v = R_dist R_prox^T: the vector rotation that carries the proximal
/// axes onto the distal ones.
pub fn vector_joint_rotation<T: Real>(r_prox: &Matrix3<T>, r_dist: &Matrix3<T>) -> Matrix3<T> {
    let p = r_prox.to_rows();
    let d = r_dist.to_rows();
    Matrix3::from_fn(|i, j| d[i][0] * p[j][0] + d[i][1] * p[j][1] + d[i][2] * p[j][2])
}

/// Joint angles in sequence `S`: T_c = R_dist^T R_prox decomposed in the
/// frame/intrinsic form, after checking both segment matrices and T_c are
/// rotations (default tolerance).
///
/// ```
/// use nalgebra::Matrix3;
/// use rotseq_mocap::joint::joint_angles;
/// use rotseq::Zxy;
///
/// // Pelvis axes equal to the lab's; thigh flexed 30 degrees about z.
/// let r_prox = Matrix3::identity();
/// let (s, c) = 30f64.to_radians().sin_cos();
/// let r_dist = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
/// let hip = joint_angles::<Zxy, f64>(&r_prox, &r_dist).unwrap();
/// assert!((hip.angles.to_degrees()[0] - 30.0).abs() < 1e-12);
/// ```
pub fn joint_angles<S: Sequence, T: Real>(
    r_prox: &Matrix3<T>,
    r_dist: &Matrix3<T>,
) -> Result<Decomposition<T>, RotationError> {
    check_rotation(&r_prox.to_rows(), T::DEFAULT_TOLERANCE)?;
    check_rotation(&r_dist.to_rows(), T::DEFAULT_TOLERANCE)?;
    S::decompose(FrameIntrinsic, &joint_rotation(r_prox, r_dist))
}

/// One frame of [`trial_joint_angles`]: the decomposition of T_c (eq. 1.15),
/// or missing when either segment frame is.
pub type TrialFrame = Option<Decomposition<f64>>;

/// Why [`trial_joint_angles`] refused a trial.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrialError {
    /// The two segments' slices have different lengths.
    LengthMismatch {
        /// Frames of the proximal segment.
        proximal: usize,
        /// Frames of the distal segment.
        distal: usize,
    },
    /// A segment matrix of one frame is not a rotation (zero-based frame
    /// index). Frames built by [`crate::segment::segment_frame`] always are.
    NotRotation {
        /// Index of the frame in the slices.
        frame: usize,
        /// What was wrong with it.
        error: RotationError,
    },
}

impl core::fmt::Display for TrialError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            TrialError::LengthMismatch { proximal, distal } => write!(
                f,
                "the proximal segment has {proximal} frames and the distal one {distal}"
            ),
            TrialError::NotRotation { frame, error } => {
                write!(f, "frame index {frame}: {error}")
            }
        }
    }
}

impl std::error::Error for TrialError {}

/// Joint angles over a whole trial: for each frame, T_c = R_dist^T R_prox
/// (eq. 1.15) decomposed in the frame/intrinsic form of `kind` (eqs.
/// 1.9-1.14 give the formulas), with the gimbal-lock state of the frame in
/// [`Decomposition::lock`]. A frame in which either segment is `None`
/// (markers missing) stays in the output as `None`: nothing is
/// interpolated and nothing is dropped, so output index = input index.
///
/// Both segment matrices of every present frame are checked to be
/// rotations to within the default tolerance.
///
/// ```
/// use nalgebra::Rotation3;
/// use rotseq::SequenceKind;
/// use rotseq_mocap::joint::trial_joint_angles;
///
/// let pelvis = [Some(Rotation3::identity()), None, Some(Rotation3::identity())];
/// let thigh = [
///     Some(Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), 0.5)),
///     Some(Rotation3::identity()),
///     Some(Rotation3::identity()),
/// ];
/// let hip = trial_joint_angles(SequenceKind::Zxy, &pelvis, &thigh).unwrap();
/// assert_eq!(hip.len(), 3);
/// assert!((hip[0].unwrap().angles.a1 - 0.5).abs() < 1e-15);
/// assert!(hip[1].is_none());
/// ```
pub fn trial_joint_angles(
    kind: SequenceKind,
    proximal: &[Option<Rotation3<f64>>],
    distal: &[Option<Rotation3<f64>>],
) -> Result<Vec<TrialFrame>, TrialError> {
    if proximal.len() != distal.len() {
        return Err(TrialError::LengthMismatch {
            proximal: proximal.len(),
            distal: distal.len(),
        });
    }
    proximal
        .iter()
        .zip(distal)
        .enumerate()
        .map(|(frame, pair)| match pair {
            (Some(p), Some(d)) => {
                let err = |error| TrialError::NotRotation { frame, error };
                let (p, d) = (p.matrix(), d.matrix());
                check_rotation(&p.to_rows(), f64::DEFAULT_TOLERANCE).map_err(err)?;
                check_rotation(&d.to_rows(), f64::DEFAULT_TOLERANCE).map_err(err)?;
                kind.decompose(FrameIntrinsic, &joint_rotation(p, d))
                    .map(Some)
                    .map_err(err)
            }
            _ => Ok(None),
        })
        .collect()
}
