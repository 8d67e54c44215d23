//! The lane trait the generated batch decompositions are written against:
//! a few SIMD lanes of `f32` or `f64` with the arithmetic the derived
//! formulas use, masks and selects for the branch-free lock policy, and the
//! vectorised atan2.

use crate::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

pub(crate) mod sealed {
    /// Only rotseq's own lane types: each one may exist only where its CPU
    /// features were detected, which this crate alone guarantees.
    pub trait Sealed {}
}

/// A vector of lanes of `f32` or `f64` (hidden: implemented by rotseq's
/// AVX2 types only, and used by the code `sequence!` generates).
///
/// Masks only ever feed [`Lanes::select`], which reads the sign bit of each
/// mask lane; that lets a float's own sign bit serve as a mask.
pub trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + sealed::Sealed
{
    /// The float in each lane.
    type Scalar: Real;
    /// A per-lane condition.
    type Mask: Copy;
    /// 0 in every lane.
    const ZERO: Self;
    /// 1 in every lane.
    const ONE: Self;
    /// `x` in every lane.
    fn splat(x: Self::Scalar) -> Self;
    /// `x` (rounded to the lane type) in every lane; what generated
    /// coefficients use.
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        Self::splat(Self::Scalar::from_f64(x))
    }
    /// Square root (correctly rounded, as the scalar `sqrt`).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// The larger of each pair (`other` where either is NaN).
    fn max(self, other: Self) -> Self;
    /// The smaller of each pair (`other` where either is NaN).
    fn min(self, other: Self) -> Self;
    /// `self * a + b` with one rounding.
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// `self > other` (false for NaN).
    fn gt(self, other: Self) -> Self::Mask;
    /// `self <= other` (false for NaN).
    fn le(self, other: Self) -> Self::Mask;
    /// Lanes whose sign bit is set (-0.0 included).
    fn sign_mask(self) -> Self::Mask;
    /// Either mask but not both.
    fn mask_xor(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Both masks.
    fn mask_and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// `a` and not `b`.
    fn mask_andnot(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Whether `m` holds in every lane.
    fn all(m: Self::Mask) -> bool;
    /// `a` where `m`, else `b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// `self` (non-negative) with the sign bit of `y`.
    fn with_sign_of(self, y: Self) -> Self;
    /// Four-quadrant arctangent of `self / x` with the branch-free
    /// polynomial kernel (`batch/atan.rs`) at this lane type's precision;
    /// see [`crate::batch::atan2`] for the bound. Like libm it can give -pi
    /// (y = -0.0, x < 0): the decomposition maps that into (-pi, pi].
    fn atan2_poly(self, x: Self) -> Self;
}
