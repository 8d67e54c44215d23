//! The float types rotseq computes in: `f32` and `f64`, behind a small
//! sealed trait so generated code is generic yet monomorphises to plain
//! float arithmetic.

use core::fmt::{Debug, Display};
use core::ops::{Add, Div, Mul, Neg, Sub};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// `f32` or `f64`.
pub trait Real:
    Copy
    + PartialOrd
    + Debug
    + Display
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + nalgebra::Scalar
    + sealed::Sealed
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// pi.
    const PI: Self;
    /// Machine epsilon.
    const EPSILON: Self;
    /// The distance to the singularity (cos a2 for Cardan, sin a2 for
    /// Euler, read from the matrix) at or below which a decomposition is
    /// reported locked and a3 is set to 0: two machine epsilons.
    ///
    /// Setting a3 = 0 moves the rebuilt matrix by about this distance, so
    /// forcing it adds at most about 2 eps to the recomposition error
    /// (measured in `ACCURACY.md`, which also shows the cost growing
    /// linearly for larger thresholds). Above it the individual angles are
    /// still determined by the data and returned as they are. Either way
    /// the angles rebuild the input to within 4 eps plus the input's own
    /// deviation from orthonormality (the largest entry of |M M^T - I|).
    const LOCK_THRESHOLD: Self;
    /// Default tolerance of the checked entry points: the largest entry of
    /// `|M M^T - I|` accepted (a positive determinant is required too; the
    /// tolerance then bounds `|det M - 1|` by about 1.5 times itself). 1e-6
    /// for f64, so matrices built from single-precision measurements pass,
    /// 1e-4 for f32.
    const DEFAULT_TOLERANCE: Self;

    /// (sin, cos).
    fn sin_cos(self) -> (Self, Self);
    /// Four-quadrant arctangent of `self / x`: the standard library's
    /// (libm's) `atan2`, in [-pi, pi]: -pi where x < 0 and y is -0.0 or a
    /// negative too small to move it.
    fn atan2(self, x: Self) -> Self;
    /// Four-quadrant arctangent of `self / x` with rotseq's polynomial
    /// kernel, what the scalar decomposition uses (`core/src/atan.rs`): within 2 ulp of libm's
    /// `atan2` for f64 and within about half an ulp of the exact value for
    /// f32 (computed in f64), several times cheaper than libm; in [-pi, pi]
    /// with the same special values as [`Real::atan2`] (see the tests in
    /// `tests/tests/batch.rs`).
    fn atan2_poly(self, x: Self) -> Self;
    /// [`Real::atan2_poly`] of two pairs at once, `[atan2(y[0], x[0]),
    /// atan2(y[1], x[1])]`, equal bit for bit to two calls (on x86-64 in
    /// one SSE2 register, which costs about what one call does).
    fn atan2_poly_pair(y: [Self; 2], x: [Self; 2]) -> [Self; 2];
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Neither NaN nor infinite.
    fn is_finite(self) -> bool;
    /// Conversion from f64 (rounding for f32).
    fn from_f64(x: f64) -> Self;
    /// Conversion to f64.
    fn to_f64(self) -> f64;
    /// The accepting test of [`crate::check_rotation`]: `true` only if the
    /// check accepts `m` (see there); `false` sends the caller to the exact,
    /// ordered answer. Per type, so that f64 on x86-64 can take SSE2.
    #[doc(hidden)]
    fn rotation_accepted(m: &[[Self; 3]; 3], tolerance: Self) -> bool;
}

macro_rules! impl_real {
    ($t:ident, $tol:expr, $poly:path, $pair:path, $accepted:path) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const PI: Self = core::$t::consts::PI;
            const EPSILON: Self = $t::EPSILON;
            const LOCK_THRESHOLD: Self = 2.0 * $t::EPSILON;
            const DEFAULT_TOLERANCE: Self = $tol;
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                $t::sin_cos(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                $t::atan2(self, x)
            }
            #[inline(always)]
            fn atan2_poly(self, x: Self) -> Self {
                $poly(self, x)
            }
            #[inline(always)]
            fn atan2_poly_pair(y: [Self; 2], x: [Self; 2]) -> [Self; 2] {
                $pair(y, x)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $t::sqrt(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $t::abs(self)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
            #[inline(always)]
            fn rotation_accepted(m: &[[Self; 3]; 3], tolerance: Self) -> bool {
                $accepted(m, tolerance)
            }
        }
    };
}

impl_real!(
    f32,
    1e-4,
    crate::atan::atan2_f32,
    crate::atan::atan2_pair_f32,
    crate::check::accepted_generic
);
impl_real!(
    f64,
    1e-6,
    crate::atan::atan2_f64,
    crate::atan::atan2_pair_f64,
    crate::check::accepted_f64
);
