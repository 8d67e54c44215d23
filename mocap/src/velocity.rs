//! Joint angular velocity over a trial: central differences of the relative rotation through the log map, in distal and in proximal coordinates.
//!
//! The relative rotation R_rel = R_prox^T R_dist (the distal axes in
//! proximal coordinates; the transpose of T_c of eq. 1.15) satisfies
//! dR_rel/dt = `R_rel [w_d]x = [w_p]x R_rel`, with w_d the angular velocity
//! of the distal segment relative to the proximal one in distal
//! coordinates and w_p = R_rel w_d the same vector in proximal coordinates.
//! At frame k, w_d = log(R_rel(k-1)^T R_rel(k+1)) / (t(k+1) - t(k-1)):
//! exact for a constant w_d, second order in the step otherwise
//! (`mocap/tests/velocity.rs` measures the error against the analytic w
//! at two step sizes). No angle enters, so the result has no gimbal lock
//! and no wrap.
//!
//! The first and last frames, and the frames next to a missing one, have
//! no central difference and are `None`.

use nalgebra::{Matrix3, Rotation3, Vector3};
use std::fmt;

/// The angular velocity of the distal segment relative to the proximal
/// one, radians per second (per unit of the times given).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointVelocity {
    /// In distal-segment coordinates.
    pub distal: Vector3<f64>,
    /// In proximal-segment coordinates.
    pub proximal: Vector3<f64>,
}

/// Why [`joint_angular_velocity`] refused a trial.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VelocityError {
    /// The slices have different lengths.
    LengthMismatch {
        /// Proximal frames.
        proximal: usize,
        /// Distal frames.
        distal: usize,
        /// Times.
        times: usize,
    },
    /// The times do not increase strictly (or are not finite) at a frame.
    Times {
        /// Zero-based index of the later of the two frames.
        frame: usize,
    },
}

impl fmt::Display for VelocityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VelocityError::LengthMismatch {
                proximal,
                distal,
                times,
            } => write!(
                f,
                "{proximal} proximal frames, {distal} distal frames and {times} times: they must be as many"
            ),
            VelocityError::Times { frame } => write!(
                f,
                "the time of frame index {frame} is not after the one before: angular velocity needs increasing times"
            ),
        }
    }
}

impl std::error::Error for VelocityError {}

/// The rotation vector (axis times angle, radians) of `r`: the log map.
/// Read as atan2(|v|, (tr - 1) / 2) from the skew part v = sin(angle) axis,
/// which keeps small angles (a frame's change) accurate to rounding, where
/// acos((tr - 1) / 2) loses half the digits.
pub fn log_map(r: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let s = v.norm();
    let c = (r.trace() - 1.0) * 0.5;
    let angle = s.atan2(c);
    if angle < 3.0 {
        if s == 0.0 { v } else { v * (angle / s) }
    } else {
        // Near a half turn the skew part vanishes: nalgebra reads the axis
        // from the symmetric part. A frame-to-frame change never gets here.
        Rotation3::from_matrix_unchecked(*r).scaled_axis()
    }
}

/// The joint angular velocity in every frame (see the module
/// documentation): `None` at the ends, next to a missing frame, and where
/// either segment is missing.
///
/// # Errors
/// [`VelocityError`] for slices of different lengths or times that do not
/// increase.
///
/// ```
/// use nalgebra::{Rotation3, Vector3};
/// use rotseq_mocap::velocity::joint_angular_velocity;
///
/// // The distal segment turns at 2 rad/s about the proximal x axis.
/// let times: Vec<f64> = (0..5).map(|k| k as f64 * 0.01).collect();
/// let prox = vec![Some(Rotation3::identity()); 5];
/// let dist: Vec<_> = times.iter().map(|t| Some(Rotation3::from_axis_angle(&Vector3::x_axis(), 2.0 * t))).collect();
/// let w = joint_angular_velocity(&prox, &dist, &times).unwrap();
/// assert!(w[0].is_none());
/// assert!((w[2].unwrap().proximal - Vector3::new(2.0, 0.0, 0.0)).norm() < 1e-12);
/// ```
pub fn joint_angular_velocity(
    proximal: &[Option<Rotation3<f64>>],
    distal: &[Option<Rotation3<f64>>],
    times: &[f64],
) -> Result<Vec<Option<JointVelocity>>, VelocityError> {
    let n = proximal.len();
    if distal.len() != n || times.len() != n {
        return Err(VelocityError::LengthMismatch {
            proximal: n,
            distal: distal.len(),
            times: times.len(),
        });
    }
    for k in 1..n {
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(times[k] > times[k - 1]) || !times[k].is_finite() {
            return Err(VelocityError::Times { frame: k });
        }
    }
    let rel: Vec<Option<Matrix3<f64>>> = proximal
        .iter()
        .zip(distal)
        .map(|(p, d)| match (p, d) {
            (Some(p), Some(d)) => Some(p.matrix().transpose() * d.matrix()),
            _ => None,
        })
        .collect();
    Ok((0..n)
        .map(|k| {
            if k == 0 || k + 1 == n {
                return None;
            }
            let (before, here, after) = (rel[k - 1]?, rel[k]?, rel[k + 1]?);
            let w_d = log_map(&(before.transpose() * after)) / (times[k + 1] - times[k - 1]);
            Some(JointVelocity {
                distal: w_d,
                proximal: here * w_d,
            })
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_map_small_and_large_angles() {
        for angle in [0.0, 1e-9, 1e-3, 0.5, 2.9, 3.1] {
            let axis = Vector3::new(0.3, -0.4, 0.866).normalize();
            let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle);
            let got = log_map(r.matrix());
            assert!(
                (got - axis * angle).norm() <= 1e-15 + 1e-12 * angle,
                "{angle}"
            );
        }
    }

    #[test]
    fn errors_and_gaps() {
        let r = Some(Rotation3::identity());
        assert!(matches!(
            joint_angular_velocity(&[r, r], &[r], &[0.0, 1.0]),
            Err(VelocityError::LengthMismatch { .. })
        ));
        let e = joint_angular_velocity(&[r, r], &[r, r], &[0.0, 0.0]).unwrap_err();
        assert_eq!(e, VelocityError::Times { frame: 1 });
        assert!(e.to_string().contains("increasing"));
        let w = joint_angular_velocity(&[r, r, None, r, r, r], &[r; 6], &[0., 1., 2., 3., 4., 5.])
            .unwrap();
        let present: Vec<bool> = w.iter().map(Option::is_some).collect();
        assert_eq!(present, [false, false, false, false, true, false]);
    }
}
