//! The scalar decomposition steps every generated `decompose_*` shares: the
//! middle angle, the outer angle a3 from its pair, and the gimbal-lock
//! policy that turns the angles and the singularity distance h into a
//! [`Decomposition`].
//!
//! The generated code passes constant entries and signs, so after inlining
//! each function is straight-line code. The batch path's lane twin is
//! `batch/decompose.rs`; it ends here too, so that both paths report lock
//! the same way: a tail block through [`finish_lane`], a full block by
//! selecting per lane among the lock words [`locked_at`] builds (with the
//! comparisons of [`is_locked`] and of `mid > 0`), written whole.

use crate::{Angles, Combination, Decomposition, Lock, LockAt, Real};

/// An atan2 result mapped into (-pi, pi], the range the conventions give
/// a1 and a3: [`Real::atan2_poly`] (like libm) gives -pi for y = -0.0 with
/// x < 0 (or a y too small to move -pi), which that range excludes.
///
/// The polynomial kernel, not libm's `atan2`, is the scalar path's atan2
/// (libm cost most of a decomposition: docs/design/scalar-atan2.md); its bound is in
/// `core/src/atan.rs`, and the recomposition guarantee is measured with it
/// in ACCURACY.md.
#[inline(always)]
pub(crate) fn in_range<T: Real>(a: T) -> T {
    if a <= -T::PI { T::PI } else { a }
}

/// Whether the distance h to the singularity counts as gimbal lock: at or
/// below [`Real::LOCK_THRESHOLD`]. Written `!(h > t)` so that the NaN of a
/// non-finite input takes the locked path too, which needs no division.
/// The lane path decides with the same comparison, per lane.
#[inline(always)]
pub(crate) fn is_locked<T: Real>(h: T) -> bool {
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let locked = !(h > T::LOCK_THRESHOLD);
    locked
}

/// The middle angle, the sine and cosine of a3, and what a3 is read
/// from: a3's atan2 waits for [`Middle::finish`], which computes it with
/// a1's as one pair ([`Real::atan2_poly_pair`]: two of the three atan2 of a
/// decomposition for about the price of one).
#[derive(Clone, Copy, Debug)]
pub struct Middle<T> {
    a2: T,
    /// a3's pair (h sin a3, h cos a3) as read from the matrix.
    es: T,
    ec: T,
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
    // a2's range ([-pi/2, pi/2] or [0, pi], h >= 0) never reaches -pi, so
    // the kernel's atan2 needs no mapping here.
    let a2 = if SINE_LIKE {
        mid.atan2_poly(h)
    } else {
        h.atan2_poly(mid)
    };
    let locked = is_locked(h);
    // The residual entries a1 is read from are linear in (sin a3, cos a3)
    // (the generator checks this), and atan2(y, x) does not change when both
    // are scaled by the same positive factor: so for a rotation (h <= 1) the
    // pair goes in as it is, h (sin a3, cos a3), with no division. Only
    // when h > 1 (not a rotation) is it scaled down by 1/h: with both at
    // most 1 in size, each residual product stays finite for finite input,
    // so y and x are never inf - inf (the unchecked path's promise).
    let (sin3, cos3) = if locked {
        (T::ZERO, T::ONE)
    } else if h <= T::ONE {
        (es, ec)
    } else {
        let r = T::ONE / h;
        (es * r, ec * r)
    };
    Middle {
        a2,
        es,
        ec,
        sin3,
        cos3,
        h,
        mid,
        sine_like: SINE_LIKE,
        locked,
    }
}

impl<T: Real> Middle<T> {
    /// Assembles the result from the residual pair (y, x) that a1 is the
    /// atan2 of (the same signature as the lane twin's `finish`, so the
    /// generated scalar and lane code differ only in types); `combos` are
    /// the combinations the engine found at the two singular values, in the
    /// order (pi/2, -pi/2) or (0, pi).
    #[inline(always)]
    pub fn finish(self, y: T, x: T, combos: [Combination; 2]) -> Decomposition<T> {
        // a3 and a1 in one pair; a3 is computed at lock too (the pair costs
        // no more) and replaced by the policy's 0.
        let [a3, a1] = T::atan2_poly_pair([self.es, y], [self.ec, x]);
        let a3 = if self.locked { T::ZERO } else { in_range(a3) };
        apply_lock_policy(
            in_range(a1),
            self.a2,
            a3,
            self.h,
            self.mid,
            self.locked,
            self.sine_like,
            combos,
        )
    }
}

/// [`Middle::finish`] for one lane of a batch, after the lanes are stored
/// back to scalars: locked exactly when the scalar path is (the same
/// [`is_locked`] on the same h, NaN included).
#[inline(always)]
pub(crate) fn finish_lane<T: Real>(
    a1: T,
    a2: T,
    a3: T,
    h: T,
    mid: T,
    sine_like: bool,
    combos: [Combination; 2],
) -> Decomposition<T> {
    apply_lock_policy(a1, a2, a3, h, mid, is_locked(h), sine_like, combos)
}

/// The gimbal-lock policy: the one place that turns angles and the
/// distance h into a [`Decomposition`], shared by the scalar and the batch
/// path so that both report lock the same way.
///
/// When locked, a3 is already 0 and a1 holds the combination a1 + a3 or
/// a1 - a3 the matrix determines; which singular value (and so which of
/// the two `combos`) is the sign of `mid`, the entry equal to sin a2
/// (Cardan: pi/2 or -pi/2) or cos a2 (Euler: 0 or pi).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn apply_lock_policy<T: Real>(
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
        locked_at(sine_like, mid > T::ZERO, combos, a1)
    } else {
        Lock::Free
    };
    Decomposition {
        angles: Angles::new(a1, a2, a3),
        lock,
        singularity_distance: h,
        euler: !sine_like,
    }
}

/// The lock case of [`apply_lock_policy`]: `first` is whether `mid` > 0
/// (the singular value pi/2 or 0, else -pi/2 or pi, NaN included), which
/// also picks the combination of `combos`; `value` is a1. The batch lanes
/// build their per-lane lock words from these same values.
#[inline(always)]
pub(crate) fn locked_at<T>(
    sine_like: bool,
    first: bool,
    combos: [Combination; 2],
    value: T,
) -> Lock<T> {
    let at = match (sine_like, first) {
        (true, true) => LockAt::HalfPi,
        (true, false) => LockAt::MinusHalfPi,
        (false, true) => LockAt::Zero,
        (false, false) => LockAt::Pi,
    };
    Lock::Locked {
        at,
        combination: combos[usize::from(!first)],
        value,
    }
}
