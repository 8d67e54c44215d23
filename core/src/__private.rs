//! Support for generated code; not public API (hidden, may change).
//!
//! The steps every generated decomposition shares: the middle angle, the
//! outer angle a3 from its pair, and the lock policy. The generated code
//! passes constant entries and signs, so after inlining each function is
//! straight-line code.

use crate::{Angles, Combination, Decomposition, Lock, LockAt, Real};

/// `atan2(y, x)` mapped into (-pi, pi]: atan2 gives -pi for y = -0.0 (or
/// a y too small to move -pi), which the conventions exclude.
#[inline(always)]
pub fn atan2<T: Real>(y: T, x: T) -> T {
    let a = y.atan2(x);
    if a <= -T::PI { T::PI } else { a }
}

/// The middle angle, a3 and the sine and cosine of a3.
#[derive(Clone, Copy, Debug)]
pub struct Middle<T> {
    a2: T,
    a3: T,
    /// sin(a3), read from its pair (0 when locked).
    pub sin3: T,
    /// cos(a3), read from its pair (1 when locked).
    pub cos3: T,
    h: T,
    mid: T,
    sine_like: bool,
    locked: bool,
}

/// `mid` is the entry equal to sin a2 (`SINE_LIKE`, Cardan) or cos a2
/// (Euler); `(es, ec)` the signed pair equal to h sin a3, h cos a3 with
/// h = cos a2 or sin a2 >= 0.
#[inline(always)]
pub fn middle<T: Real, const SINE_LIKE: bool>(mid: T, es: T, ec: T) -> Middle<T> {
    // sqrt rather than hypot: the entries of a rotation are bounded by 1, so
    // the squares neither overflow nor underflow harmfully, and hypot costs
    // more (see BENCHMARKS.md).
    let h = (es * es + ec * ec).sqrt();
    let a2 = if SINE_LIKE {
        mid.atan2(h)
    } else {
        h.atan2(mid)
    };
    // `!(h > t)` also takes the NaN of a non-finite input down the locked
    // path, which needs no division.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let locked = !(h > T::LOCK_THRESHOLD);
    let (a3, sin3, cos3) = if locked {
        (T::ZERO, T::ZERO, T::ONE)
    } else {
        (atan2(es, ec), es / h, ec / h)
    };
    Middle {
        a2,
        a3,
        sin3,
        cos3,
        h,
        mid,
        sine_like: SINE_LIKE,
        locked,
    }
}

impl<T: Real> Middle<T> {
    /// Assembles the result; `combos` are the combinations the engine found
    /// at the two singular values, in the order (pi/2, -pi/2) or (0, pi).
    #[inline(always)]
    pub fn finish(self, a1: T, combos: [Combination; 2]) -> Decomposition<T> {
        let lock = if self.locked {
            let first = self.mid > T::ZERO;
            let at = match (self.sine_like, first) {
                (true, true) => LockAt::HalfPi,
                (true, false) => LockAt::MinusHalfPi,
                (false, true) => LockAt::Zero,
                (false, false) => LockAt::Pi,
            };
            Lock::Locked {
                at,
                combination: combos[usize::from(!first)],
                value: a1,
            }
        } else {
            Lock::Free
        };
        Decomposition {
            angles: Angles::new(a1, self.a2, self.a3),
            lock,
            singularity_distance: self.h,
        }
    }
}
