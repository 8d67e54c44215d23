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
    /// h sin(a3): the pair's sine-like entry itself (scaled by 1/h when
    /// h > 1; 0 when locked).
    pub sin3: T,
    /// h cos(a3): the pair's cosine-like entry itself (1 when locked).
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
    // The residual entries a1 is read from are linear in (sin a3, cos a3)
    // (the generator checks this), and atan2(y, x) does not change when both
    // are scaled by the same positive factor: so for a rotation (h <= 1) the
    // pair goes in as it is, h (sin a3, cos a3), with no division. Only
    // when h > 1 (not a rotation) is it scaled down by 1/h: with both at
    // most 1 in size, each residual product stays finite for finite input,
    // so y and x are never inf - inf (the unchecked path's promise).
    let (a3, sin3, cos3) = if locked {
        (T::ZERO, T::ZERO, T::ONE)
    } else if h <= T::ONE {
        (atan2(es, ec), es, ec)
    } else {
        let r = T::ONE / h;
        (atan2(es, ec), es * r, ec * r)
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
        assemble_locked(
            a1,
            self.a2,
            self.a3,
            self.h,
            self.mid,
            self.locked,
            self.sine_like,
            combos,
        )
    }
}

/// The one place that turns angles and the distance h into a
/// [`Decomposition`], shared by the scalar and the batch path so that both
/// report lock the same way.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn assemble_locked<T: Real>(
    a1: T,
    a2: T,
    a3: T,
    h: T,
    mid: T,
    locked: bool,
    sine_like: bool,
    combos: [Combination; 2],
) -> Decomposition<T> {
    let lock = if locked {
        let first = mid > T::ZERO;
        let at = match (sine_like, first) {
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
        angles: Angles::new(a1, a2, a3),
        lock,
        singularity_distance: h,
    }
}

/// [`Middle::finish`] for one lane of a batch: locked exactly when the
/// scalar path is (`!(h > LOCK_THRESHOLD)`, NaN included).
#[inline(always)]
pub(crate) fn assemble<T: Real>(
    a1: T,
    a2: T,
    a3: T,
    h: T,
    mid: T,
    sine_like: bool,
    combos: [Combination; 2],
) -> Decomposition<T> {
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let locked = !(h > T::LOCK_THRESHOLD);
    assemble_locked(a1, a2, a3, h, mid, locked, sine_like, combos)
}

pub use crate::batch::lanes::Lanes;

/// [`atan2`] on lanes, mapped into (-pi, pi] the same way.
#[inline(always)]
fn atan2_lanes<L: Lanes>(y: L, x: L) -> L {
    let a = y.atan2(x);
    let pi = L::splat(L::Scalar::PI);
    L::select(a.le(-pi), pi, a)
}

/// [`Middle`] on lanes: the same steps, with selects for the lock branch.
#[derive(Clone, Copy)]
pub struct LaneMiddle<L: Lanes> {
    a2: L,
    a3: L,
    /// h sin(a3), the pair's entry (0 where locked); see [`Middle::sin3`].
    pub sin3: L,
    /// h cos(a3), the pair's entry (1 where locked).
    pub cos3: L,
    h: L,
    mid: L,
    sine_like: bool,
}

/// [`middle`] on lanes. h is computed with the same operations as the
/// scalar path (no fused multiply-add), so the lock decision is bit for bit
/// the same; sin3 and cos3 are the pair's entries, as there.
#[inline(always)]
pub fn middle_lanes<L: Lanes, const SINE_LIKE: bool>(mid: L, es: L, ec: L) -> LaneMiddle<L> {
    let h = (es * es + ec * ec).sqrt();
    let a2 = if SINE_LIKE {
        mid.atan2(h)
    } else {
        h.atan2(mid)
    };
    let free = h.gt(L::splat(L::Scalar::LOCK_THRESHOLD));
    let small = h.le(L::ONE);
    let r = L::ONE / h;
    LaneMiddle {
        a2,
        a3: L::select(free, atan2_lanes(es, ec), L::ZERO),
        // As in the scalar path: the pair itself for a rotation, scaled by
        // 1/h where h > 1, with the same operations so lanes and scalar
        // agree bit for bit.
        sin3: L::select(free, L::select(small, es, es * r), L::ZERO),
        cos3: L::select(free, L::select(small, ec, ec * r), L::ONE),
        h,
        mid,
        sine_like: SINE_LIKE,
    }
}

/// The lanes of a batch decomposition before they are written out as one
/// [`Decomposition`] per matrix.
#[derive(Clone, Copy)]
pub struct LaneDecomposition<L: Lanes> {
    pub(crate) a1: L,
    pub(crate) a2: L,
    pub(crate) a3: L,
    pub(crate) h: L,
    pub(crate) mid: L,
    pub(crate) sine_like: bool,
    pub(crate) combos: [Combination; 2],
}

impl<L: Lanes> LaneMiddle<L> {
    /// a1 = atan2(y, x) from the residual, and the rest as they are.
    #[inline(always)]
    pub fn finish(self, y: L, x: L, combos: [Combination; 2]) -> LaneDecomposition<L> {
        LaneDecomposition {
            a1: atan2_lanes(y, x),
            a2: self.a2,
            a3: self.a3,
            h: self.h,
            mid: self.mid,
            sine_like: self.sine_like,
            combos,
        }
    }
}
