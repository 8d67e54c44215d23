//! Planar rotations (eqs. 1.1-1.4 of the reference notes (docs/CONVENTIONS.md)) and Winter's
//! local-to-global transform with an offset (appendix, eqs. A.1-A.5).
//!
//! In 2D the vector rotation by +theta is eq. 1.1, R_v = [c -s; s c]; the
//! frame rotation is eq. 1.4, R_c = [c s; -s c] = R_v(-theta) = R_v^T.
//! (The notes print "R_c(theta) equals R_c(-theta)"; it should read
//! R_c(theta) = R_v(-theta). Their first component formula for v2 is also
//! misprinted; eq. 1.1 is right.)

use crate::Real;
use nalgebra::{Matrix2, Vector2};

/// R_v(theta) (eq. 1.1): rotates vectors by +theta (counter-clockwise).
///
/// ```
/// use nalgebra::Vector2;
/// let v = rotseq::planar::vector_rotation(std::f64::consts::FRAC_PI_2) * Vector2::new(1.0, 0.0);
/// assert!((v - Vector2::new(0.0, 1.0)).norm() < 1e-15);
/// ```
pub fn vector_rotation<T: Real>(theta: T) -> Matrix2<T> {
    let (s, c) = theta.sin_cos();
    Matrix2::new(c, -s, s, c)
}

/// R_c(theta) (eq. 1.4): coordinates of a fixed vector in axes rotated by
/// +theta; equal to R_v(-theta) = R_v(theta)^T.
pub fn frame_rotation<T: Real>(theta: T) -> Matrix2<T> {
    let (s, c) = theta.sin_cos();
    Matrix2::new(c, s, -s, c)
}

/// A local reference system in the plane: origin R_2 in global coordinates
/// and axes rotated by `angle` from the global ones (Winter's LRS2, fig. A2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalFrame<T: Real> {
    /// The local origin in global coordinates (R_2).
    pub origin: Vector2<T>,
    /// Rotation of the local axes relative to the global axes, radians.
    pub angle: T,
}

impl<T: Real> LocalFrame<T> {
    /// A = [c -s; s c] (eq. A.4): local to global.
    pub fn local_to_global_matrix(&self) -> Matrix2<T> {
        vector_rotation(self.angle)
    }

    /// R_a = R_2 + A r_2a (eq. A.5): a point given in local coordinates,
    /// in global coordinates.
    pub fn to_global(&self, local: Vector2<T>) -> Vector2<T> {
        let a = self.local_to_global_matrix();
        Vector2::new(
            self.origin.x + a[(0, 0)] * local.x + a[(0, 1)] * local.y,
            self.origin.y + a[(1, 0)] * local.x + a[(1, 1)] * local.y,
        )
    }

    /// r_2a = A^T (R_a - R_2): the inverse of [`LocalFrame::to_global`]
    /// (A is a rotation, so A^-1 = A^T = R_c, eq. 1.4).
    pub fn to_local(&self, global: Vector2<T>) -> Vector2<T> {
        let r = frame_rotation(self.angle);
        let (dx, dy) = (global.x - self.origin.x, global.y - self.origin.y);
        Vector2::new(
            r[(0, 0)] * dx + r[(0, 1)] * dy,
            r[(1, 0)] * dx + r[(1, 1)] * dy,
        )
    }
}
