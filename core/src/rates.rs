//! Angular velocity, angle rates and angular acceleration: the result types of the generated rate functions.
//!
//! Definitions (CONVENTIONS.md, "Rates and angular velocity"): in frame
//! forms the moving frame's orientation is Q = T^T, `[w_m]x = T dT^T` and
//! `[w_f]x = dT^T T`; in vector forms Q = A, `[w_f]x = dA A^T` and
//! `[w_m]x = A^T dA`; `[w]x` is the skew matrix with w = (S32, S13, S21).
//! Then w_m = E_m (da1, da2, da3), w_f = E_f (da1, da2, da3), and det E is
//! +-cos a2 (Cardan) or +-sin a2 (Euler): the angle rates from an angular
//! velocity are singular exactly at gimbal lock. The matrices, their
//! inverses and the singular factor are derived by the engine for every
//! sequence and form and shown in each sequence type's documentation.
//!
//! ```
//! use rotseq::{Angles, FrameIntrinsic, Sequence, Xyz};
//!
//! let angles = Angles::new(0.3, -0.4, 1.1);
//! let rates = Angles::new(0.5, -1.0, 2.0);
//! let w = Xyz::angular_velocity(FrameIntrinsic, angles, rates);
//! let back = Xyz::angle_rates_from_moving(FrameIntrinsic, angles, w.moving).unwrap();
//! assert!((back.rates.a3 - 2.0f64).abs() < 1e-14);
//! // cos(a2) is the distance to the singularity of XYZ.
//! assert!((back.singularity_distance - 0.4f64.cos()).abs() < 1e-15);
//! ```

use crate::{Angles, Real};
use core::fmt;

/// An angular velocity (rad/s when the rates are) in both frames.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngularVelocity<T> {
    /// w_m: in moving (distal, body) coordinates.
    pub moving: [T; 3],
    /// w_f: in fixed (proximal, space) coordinates.
    pub fixed: [T; 3],
}

/// An angular acceleration in both frames: the time derivatives of the
/// components of [`AngularVelocity`] (alpha_m = d/dt w_m, alpha_f = d/dt w_f).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngularAcceleration<T> {
    /// alpha_m = E_m (dda) + dE_m (da).
    pub moving: [T; 3],
    /// alpha_f = E_f (dda) + dE_f (da).
    pub fixed: [T; 3],
}

/// Angle rates from an angular velocity, with how far the angles are from
/// the singularity where they stop being determined.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngleRates<T> {
    /// da1/dt, da2/dt, da3/dt.
    pub rates: Angles<T>,
    /// |det E| = |cos a2| (Cardan) or |sin a2| (Euler): the same quantity
    /// as [`Decomposition::singularity_distance`](crate::Decomposition),
    /// here computed from the angles. The rates are divided by it, so
    /// their rounding error grows like eps / distance.
    pub singularity_distance: T,
}

/// Why angle rates could not be computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RatesError {
    /// The angles are at gimbal lock (or so close that dividing by the
    /// distance overflowed): only a combination of the outer rates is
    /// determined there.
    Singular {
        /// |det E| at the given angles.
        singularity_distance: f64,
    },
    /// An angle or angular-velocity component is NaN or infinite.
    NonFinite,
}

impl fmt::Display for RatesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RatesError::Singular {
                singularity_distance,
            } => write!(
                f,
                "the angles are at gimbal lock (distance to the singularity {singularity_distance:e}): the angle rates are not determined there"
            ),
            RatesError::NonFinite => {
                f.write_str("an angle or angular-velocity component is NaN or infinite")
            }
        }
    }
}

impl std::error::Error for RatesError {}

/// The last step of every generated `angle_rates_from_*` function:
/// `rates_i = whole_i + over_i / lock`, where `lock` is the signed
/// singular factor (cos a2 or sin a2) and `inputs` the angles and the
/// angular velocity, checked so no NaN or infinity comes out silently.
#[doc(hidden)]
#[inline]
pub fn finish_angle_rates<T: Real>(
    lock: T,
    whole: [T; 3],
    over: [T; 3],
    inputs: [T; 6],
) -> Result<AngleRates<T>, RatesError> {
    if !inputs.iter().all(|x| x.is_finite()) {
        return Err(RatesError::NonFinite);
    }
    let singularity_distance = lock.abs();
    let singular = RatesError::Singular {
        singularity_distance: singularity_distance.to_f64(),
    };
    if singularity_distance == T::ZERO {
        return Err(singular);
    }
    let r: [T; 3] = core::array::from_fn(|i| whole[i] + over[i] / lock);
    if !r.iter().all(|x| x.is_finite()) {
        return Err(singular);
    }
    Ok(AngleRates {
        rates: Angles::new(r[0], r[1], r[2]),
        singularity_distance,
    })
}
