//! The vectorised atan2 kernel, generic over the lane type: one division,
//! a polynomial and a quadrant fix-up, with no branches.
//!
//! Reduction: with ax = |x|, ay = |y|, q = min / max in [0, 1] and
//! atan(q) = q + q^3 P(q^2), P of degree 21 (f64) or 8 (f32) fitted by
//! `scripts/fit_atan.py` (in the repository). The quadrant adds 0, pi/2 or pi, each
//! as a sum of two floats (hi + lo), so that pi/2 - atan(q), whose result
//! can be half of pi/2, loses nothing to the rounding of pi/2 (a single
//! rounded pi/2 costs a full ulp there). Worst measured error against libm
//! over dense and adversarial arguments: see `tests/tests/batch.rs`, which
//! holds it to 2 ulp.
//!
//! Infinite arguments give what libm gives (an odd multiple of pi/4 for
//! (inf, inf)), so the batch path keeps the unchecked path's promise of
//! finite angles for finite input whose intermediate sums overflow; NaN
//! stays NaN. (0, 0) gives 0 or pi with the signs libm uses.

use super::lanes::Lanes;

/// A float as hi + lo, hi the nearest float and lo the rounded remainder.
#[derive(Clone, Copy)]
pub(crate) struct Split<T> {
    pub hi: T,
    pub lo: T,
}

/// The constants of one precision.
pub(crate) struct AtanConsts<T: 'static> {
    /// P's coefficients, constant term first.
    pub poly: &'static [T],
    pub half_pi: Split<T>,
    pub pi: Split<T>,
}

/// Degree 21 on [0, 1]; approximation error about 0.2 of 2^-53 relative.
pub(crate) const F64: AtanConsts<f64> = AtanConsts {
    poly: &[
        -0.3333333333333333,
        0.1999999999999992,
        -0.14285714285701234,
        0.11111111110268297,
        -0.0909090906193528,
        0.07692307078827029,
        -0.06666657934573768,
        0.05882264416776449,
        -0.052624922290256754,
        0.04758080083637821,
        -0.043306538430670664,
        0.03938687540798632,
        -0.035271331066871296,
        0.030330719265790507,
        -0.024191345810140718,
        0.01718398172211335,
        -0.010412153260359241,
        0.005140912856746939,
        -0.0019612554271685326,
        0.0005376839297396244,
        -9.371186345052626e-05,
        7.767624330289919e-06,
    ],
    half_pi: Split {
        hi: core::f64::consts::FRAC_PI_2,
        lo: 6.123233995736766e-17,
    },
    pi: Split {
        hi: core::f64::consts::PI,
        lo: 1.2246467991473532e-16,
    },
};

/// Degree 8 on [0, 1]; approximation error about 0.4 of 2^-24 relative.
pub(crate) const F32: AtanConsts<f32> = AtanConsts {
    poly: &[
        -0.333_333_3,
        0.199_997_4,
        -0.142_785_68,
        0.110_337_645,
        -0.086_568_8,
        0.062_501_69,
        -0.035_871_54,
        0.013_507_771,
        -0.002_386_997_2,
    ],
    half_pi: Split {
        hi: core::f32::consts::FRAC_PI_2,
        lo: -4.371_139e-8,
    },
    pi: Split {
        hi: core::f32::consts::PI,
        lo: -8.742_278e-8,
    },
};

/// The polynomial kernel: atan2(y, x) in (-pi, pi] up to the sign of zero
/// results (-pi where libm gives -pi: the decomposition maps that as the
/// scalar path does), with the constants `k` of the lanes' precision. What
/// [`Lanes::atan2_poly`] runs.
#[inline(always)]
pub(crate) fn atan2_poly<L: Lanes>(y: L, x: L, k: &AtanConsts<L::Scalar>) -> L {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay.gt(ax);
    let num = ax.min(ay);
    let den = ax.max(ay);
    // den = 0 only for (0, 0), where num = 0 too: divide by 1 instead of
    // making 0/0 = NaN. NaN stays NaN through `num`.
    let den = L::select(den.gt(L::ZERO), den, L::ONE);
    let q = num / den;
    // (inf, inf): inf / inf is NaN, libm gives an odd multiple of pi/4.
    // Take q = 1 there, so finite input whose sums overflow (the unchecked
    // path's promise) still gives a finite angle; a NaN argument stays NaN.
    let q = L::select(q.le(L::ONE), q, L::select(num.le(num), L::ONE, q));
    let s = q * q;
    // Estrin in pairs: half the dependency chain of Horner.
    let s2 = s * s;
    let n = k.poly.len();
    let pair = |i: usize| {
        let c0 = L::splat(k.poly[i]);
        if i + 1 < n {
            L::splat(k.poly[i + 1]).mul_add(s, c0)
        } else {
            c0
        }
    };
    let mut last = (n - 1) / 2 * 2;
    let mut p = pair(last);
    while last >= 2 {
        last -= 2;
        p = p.mul_add(s2, pair(last));
    }
    let a = (q * s).mul_add(p, q);
    // Quadrants of (|x| sign, swap): +a, pi/2 - a, pi - a, pi/2 + a.
    let x_neg = x.sign_mask();
    let negate = L::mask_xor(swap, x_neg);
    let signed = L::select(negate, -a, a);
    let hi = L::select(
        swap,
        L::splat(k.half_pi.hi),
        L::select(x_neg, L::splat(k.pi.hi), L::ZERO),
    );
    let lo = L::select(
        swap,
        L::splat(k.half_pi.lo),
        L::select(x_neg, L::splat(k.pi.lo), L::ZERO),
    );
    (hi + (signed + lo)).with_sign_of(y)
}
