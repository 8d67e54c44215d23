//! The lane (SIMD) twin of `crate::decompose`: the same middle-angle and
//! a3 steps on a few matrices at once, with selects where the scalar path
//! branches on lock. The lock policy itself is not repeated here: a full
//! block's records are written from the lanes with lock words built by the
//! scalar policy's own `locked_at`, selected per lane with its comparisons
//! (`batch/x86.rs`), and a tail's lanes are stored back to scalars and go
//! through the scalar policy ([`crate::decompose::finish_lane`]), so lock
//! is reported the same way on every path.

use super::lanes::Lanes;
use crate::{Combination, Real};

/// [`Real::atan2_poly`] mapped into (-pi, pi], on lanes: the polynomial
/// kernel ([`Lanes::atan2_poly`]) mapped into (-pi, pi] the same way, where
/// the kernel gives -pi as libm does.
#[inline(always)]
fn atan2_lanes_in_range<L: Lanes>(y: L, x: L) -> L {
    let a = y.atan2_poly(x);
    let pi = L::splat(L::Scalar::PI);
    L::select(a.le(-pi), pi, a)
}

/// [`Middle`](crate::decompose::Middle) on lanes: the same steps, with
/// selects for the lock branch.
#[derive(Clone, Copy)]
pub struct LaneMiddle<L: Lanes> {
    a2: L,
    a3: L,
    /// h sin(a3), the pair's entry (0 where locked); see
    /// [`Middle::sin3`](crate::decompose::Middle::sin3).
    pub sin3: L,
    /// h cos(a3), the pair's entry (1 where locked).
    pub cos3: L,
    h: L,
    mid: L,
    sine_like: bool,
}

/// [`middle`](crate::decompose::middle) on lanes. h is computed with the
/// same operations as the scalar path (no fused multiply-add), so the lock
/// decision is bit for bit the same; sin3 and cos3 are the pair's entries,
/// as there.
#[inline(always)]
pub fn middle_lanes<L: Lanes, const SINE_LIKE: bool>(mid: L, es: L, ec: L) -> LaneMiddle<L> {
    let h = (es * es + ec * ec).sqrt();
    // As in the scalar path, a2's range never reaches -pi: no mapping.
    let a2 = if SINE_LIKE {
        mid.atan2_poly(h)
    } else {
        h.atan2_poly(mid)
    };
    // `h > t` is false for NaN: such lanes are locked, as in `is_locked`.
    let free = h.gt(L::splat(L::Scalar::LOCK_THRESHOLD));
    let small = h.le(L::ONE);
    // As in the scalar path: the pair itself for a rotation, scaled by 1/h
    // where h > 1, with the same operations so lanes and scalar agree bit
    // for bit. h > 1 needs input off a rotation (or a rounding at a2 near
    // its free extreme), so the division (it shares the divider with the
    // three atan2 quotients and the sqrt) runs only for blocks with such a
    // lane.
    let (sin3, cos3) = if L::all(small) {
        (es, ec)
    } else {
        let r = L::ONE / h;
        (L::select(small, es, es * r), L::select(small, ec, ec * r))
    };
    LaneMiddle {
        a2,
        a3: L::select(free, atan2_lanes_in_range(es, ec), L::ZERO),
        sin3: L::select(free, sin3, L::ZERO),
        cos3: L::select(free, cos3, L::ONE),
        h,
        mid,
        sine_like: SINE_LIKE,
    }
}

/// The lanes of a batch decomposition before they are written out as one
/// [`Decomposition`](crate::Decomposition) per matrix.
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
            a1: atan2_lanes_in_range(y, x),
            a2: self.a2,
            a3: self.a3,
            h: self.h,
            mid: self.mid,
            sine_like: self.sine_like,
            combos,
        }
    }
}
