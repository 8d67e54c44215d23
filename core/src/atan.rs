//! The scalar atan2 the decomposition uses, without libm: one division, a
//! short polynomial and a table look-up for the quadrant, with no
//! data-dependent branch but the NaN test; and the same kernel on a pair
//! of arguments in one SSE2 register ([`atan2_pair_f64`]), which the
//! decomposition uses for a3 and a1 together.
//!
//! Why not libm: glibc's `atan2` costs about 17 ns a call and `atan2f` 23
//! ns, and a decomposition makes three calls, so libm set the scalar path's
//! pace (docs/design/scalar-atan2.md).
//!
//! Reduction (tighter than the batch kernel's [0, 1], chosen before the one
//! division so that it costs no second one): with num = min(|x|, |y|),
//! den = max(|x|, |y|) and q = num / den, either q < c = tan(1/2) and
//! t = q, or t = (num - den) / (num + den) = tan(atan q - pi/4) in
//! [-0.294, 0], and atan(q) = pi/4 + atan(t). `num - den` is exact there
//! (num >= den / 2, Sterbenz), so t carries only two roundings, and
//! pi/4 + atan(t) lies in [1/2, pi/4], one binade, so those roundings cost
//! at most about 0.6 ulp of the result. The pi/4 joins the quadrant's 0,
//! pi/2 or pi as one of eight multiples of pi/4, each hi + lo (see
//! `batch/atan.rs` on why pi/2 - a needs the lo part), added once.
//! atan(t) = t + t^3 P(t^2) with |t| < 0.5464 needs P of degree 12 in f64
//! (the batch kernel's [0, 1] needs 21), fitted by `scripts/fit_atan.py`.
//!
//! - f64: each polynomial step a separate multiply and add (no FMA: the
//!   baseline x86-64 target has none, and a software `mul_add` would cost
//!   more than libm). Within 2 ulp of libm's `atan2` over the dense and
//!   adversarial sets of `tests/tests/batch.rs` (plus pairs at the
//!   reduction's boundary).
//! - f32: computed in f64 with a degree-7 polynomial (approximation error
//!   below 0.0002 f32 ulp) and rounded once, so the result is within about
//!   half an ulp of the exact atan2: at least as close as glibc's `atan2f`.
//!
//! Special values follow libm: zeros of both signs give 0 or pi with the
//! sign of y (so -pi for (-0, x < 0), which the decomposition maps into
//! (-pi, pi]); infinite arguments give odd multiples of pi/4 or the axis
//! angles; NaN stays NaN.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use core::ops::{Add, Mul};

/// f64's P, constant term first (`fit_atan.py`, "f64 scalar"): atan(t) =
/// t + t^3 P(t^2) on |t| <= 0.5464.
const F64_POLY: [f64; 13] = [
    -0.3333333333333333,
    0.19999999999996634,
    -0.14285714285080275,
    0.11111111064033101,
    -0.09090907267577275,
    0.07692265465253435,
    -0.06666035001415486,
    0.05875965576498669,
    -0.05218364640082313,
    0.0454162512780988,
    -0.035887134330789536,
    0.021845877404232678,
    -0.007208510952107397,
];

/// f32's P, evaluated in f64 (`fit_atan.py`, "f32 scalar").
const F32_POLY: [f64; 8] = [
    -0.33333333329529585,
    0.19999998365791197,
    -0.1428559811117337,
    0.11107933189807905,
    -0.09047612127890024,
    0.07364443646759082,
    -0.05228234216015583,
    0.022312917437773607,
];

/// The reduction's threshold c = tan(1/2): q >= c takes the pi/4 branch,
/// whose result pi/4 + atan(t) is then at least 1/2.
const TAN_HALF: f64 = 0.5463024898437905;

/// Above this den, num + den (at most 2 den) could overflow.
const HUGE: f64 = f64::MAX / 4.0;

/// k pi/4 as hi + lo, by the index `4 * big + 2 * swap + (x < 0)`: the
/// quadrant's 0, pi, pi/2, pi/2 plus (or, where the sign flips, minus) the
/// reduction's pi/4.
const K_HI: [f64; 8] = [
    0.0,
    PI,
    FRAC_PI_2,
    FRAC_PI_2,
    FRAC_PI_4,
    2.356194490192345,
    FRAC_PI_4,
    2.356194490192345,
];
const K_LO: [f64; 8] = [
    0.0,
    1.2246467991473532e-16,
    6.123233995736766e-17,
    6.123233995736766e-17,
    3.061616997868383e-17,
    9.184850993605148e-17,
    3.061616997868383e-17,
    9.184850993605148e-17,
];

const SIGN: u64 = 1 << 63;

/// The arithmetic the polynomial needs, for f64 and for a pair of f64.
trait Arith: Copy + Add<Output = Self> + Mul<Output = Self> {
    fn splat(c: f64) -> Self;
}

impl Arith for f64 {
    #[inline(always)]
    fn splat(c: f64) -> Self {
        c
    }
}

/// `c[0] + c[1] s + ... + c[12] s^12` as an Estrin tree: pairs combined
/// with s, pairs of those with s^2, then s^4 and s^8, so the chain is four
/// multiply-adds long instead of twelve (Horner). Written out level by
/// level: a loop over the levels was not unrolled by LLVM (it copied the
/// coefficients to the stack and looped, about 3x the instructions).
#[inline(always)]
fn estrin13<V: Arith>(c: &[f64; 13], s: V) -> V {
    let k = |i: usize| V::splat(c[i]);
    let (s2, p) = (s * s, |i: usize| k(i) + k(i + 1) * s);
    let (s4, q) = (s2 * s2, |i: usize| p(i) + p(i + 2) * s2);
    let s8 = s4 * s4;
    // q(0) covers c[0..4], q(4) c[4..8], q(8) c[8..12].
    let top = q(8) + k(12) * s4;
    (q(0) + q(4) * s4) + top * s8
}

/// `c[0] + ... + c[7] s^7` as an Estrin tree (see [`estrin13`]).
#[inline(always)]
fn estrin8<V: Arith>(c: &[f64; 8], s: V) -> V {
    let k = |i: usize| V::splat(c[i]);
    let (s2, p) = (s * s, |i: usize| k(i) + k(i + 1) * s);
    let (s4, q) = (s2 * s2, |i: usize| p(i) + p(i + 2) * s2);
    q(0) + q(4) * s4
}

/// atan2(y, x) in f64 with `poly` = P for atan(t) = t + t^3 P(t^2).
#[inline(always)]
fn atan2_with(y: f64, x: f64, poly: impl Fn(f64) -> f64) -> f64 {
    if y.is_nan() || x.is_nan() {
        return y + x;
    }
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    // Written as comparisons (not f64::min/max, which carry NaN handling
    // that the test above made unnecessary) so they compile to minsd/maxsd.
    let num = if ay < ax { ay } else { ax };
    let den = if ay > ax { ay } else { ax };
    // (0, 0): any positive den gives t = 0; the smallest subnormal leaves
    // every other den as it is.
    let den = if den > f64::from_bits(1) {
        den
    } else {
        f64::from_bits(1)
    };
    // num + den below overflows past MAX / 2: scale both down by 16 (exact,
    // and it changes neither the ratio nor a num too small to matter
    // against such a den) when den is that large.
    let f = if den > HUGE { 1.0 / 16.0 } else { 1.0 };
    let (num, den) = (num * f, den * f);
    // Written as "not below c" so that (inf, inf), where c den = inf = num,
    // takes the pi/4 branch (libm's answer is an odd multiple of pi/4);
    // for (0, 0), c den is the smallest subnormal again (c > 1/2 rounds it
    // up), above num = 0.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let big = !(TAN_HALF * den > num);
    let (n, d) = if big {
        (num - den, num + den)
    } else {
        (num, den)
    };
    let t = n / d;
    // (inf, inf): inf - inf is NaN; t = 0 leaves pi/4.
    let t = if t.is_nan() { 0.0 } else { t };
    let s = t * t;
    let u = t + (t * s) * poly(s);
    let x_neg = x.is_sign_negative();
    let flip = u64::from(swap ^ x_neg) << 63;
    let signed = f64::from_bits(u.to_bits() ^ flip);
    let i = 4 * usize::from(big) + 2 * usize::from(swap) + usize::from(x_neg);
    // The sum is in [0, pi], so setting the sign bit is copysign.
    let r = K_HI[i] + (signed + K_LO[i]);
    f64::from_bits(r.to_bits() | (y.to_bits() & SIGN))
}

/// The scalar polynomial atan2 of f64: see the module documentation.
///
/// On x86-64 it is the pair kernel with both lanes equal: written in
/// plain floats, LLVM compiled the reduction's choice into a branch, which
/// the data mispredict half the time (callgrind could not see it, the
/// clock could: 33 ns instead of 28 on three sequences).
#[inline(always)]
pub(crate) fn atan2_f64(y: f64, x: f64) -> f64 {
    if cfg!(target_arch = "x86_64") {
        atan2_pair_f64([y, y], [x, x])[0]
    } else {
        atan2_with(y, x, |s| estrin13(&F64_POLY, s))
    }
}

/// The scalar polynomial atan2 of f32, computed in f64 and rounded once
/// (on x86-64 through the pair kernel, as [`atan2_f64`]).
#[inline(always)]
pub(crate) fn atan2_f32(y: f32, x: f32) -> f32 {
    if cfg!(target_arch = "x86_64") {
        atan2_pair_f32([y, y], [x, x])[0]
    } else {
        atan2_with(f64::from(y), f64::from(x), |s| estrin8(&F32_POLY, s)) as f32
    }
}

/// [`atan2_f64`] on two pairs at once: `[atan2(y[0], x[0]), atan2(y[1],
/// x[1])]`, equal bit for bit to two calls of the portable scalar kernel
/// (`atan2_with`: the same operations in the same order).
#[inline(always)]
pub(crate) fn atan2_pair_f64(y: [f64; 2], x: [f64; 2]) -> [f64; 2] {
    let one = |y: f64, x: f64| atan2_with(y, x, |s| estrin13(&F64_POLY, s));
    pair::atan2_pair(y, x, |s| estrin13(&F64_POLY, s), one)
}

/// [`atan2_f32`] on two pairs at once, equal bit for bit to two calls.
#[inline(always)]
pub(crate) fn atan2_pair_f32(y: [f32; 2], x: [f32; 2]) -> [f32; 2] {
    let w = |v: [f32; 2]| v.map(f64::from);
    let one = |y: f64, x: f64| atan2_with(y, x, |s| estrin8(&F32_POLY, s));
    pair::atan2_pair(w(y), w(x), |s| estrin8(&F32_POLY, s), one).map(|a| a as f32)
}

/// The pair kernel on x86-64: SSE2 is part of the baseline target, so its
/// intrinsics need no run-time detection and are safe to call.
#[cfg(target_arch = "x86_64")]
mod pair {
    use super::{Arith, HUGE, K_HI, K_LO, TAN_HALF};
    use core::arch::x86_64::*;
    use core::ops::{Add, Mul};

    /// Two f64 lanes.
    #[derive(Clone, Copy)]
    pub(super) struct F2(__m128d);

    impl Add for F2 {
        type Output = F2;
        #[inline(always)]
        fn add(self, o: F2) -> F2 {
            // SAFETY: SSE2 is part of the x86-64 baseline.
            F2(unsafe { _mm_add_pd(self.0, o.0) })
        }
    }

    impl Mul for F2 {
        type Output = F2;
        #[inline(always)]
        fn mul(self, o: F2) -> F2 {
            // SAFETY: SSE2 is part of the x86-64 baseline.
            F2(unsafe { _mm_mul_pd(self.0, o.0) })
        }
    }

    impl Arith for F2 {
        #[inline(always)]
        fn splat(c: f64) -> Self {
            // SAFETY: SSE2 is part of the x86-64 baseline.
            F2(unsafe { _mm_set1_pd(c) })
        }
    }

    /// The lanes of [`super::atan2_with`], step for step (the same
    /// operations in the same order, so the same roundings, where the
    /// scaling of huge arguments and the NaN fix-up of t change nothing);
    /// arguments that need them go to `one`, lane by lane.
    #[inline(always)]
    pub(super) fn atan2_pair(
        y: [f64; 2],
        x: [f64; 2],
        poly: impl Fn(F2) -> F2,
        one: impl Fn(f64, f64) -> f64,
    ) -> [f64; 2] {
        // SAFETY: SSE2 is part of the x86-64 baseline; nothing here reads
        // or writes memory through a pointer.
        unsafe {
            let (yv, xv) = (_mm_set_pd(y[1], y[0]), _mm_set_pd(x[1], x[0]));
            let sign = _mm_set1_pd(-0.0);
            let (ax, ay) = (_mm_andnot_pd(sign, xv), _mm_andnot_pd(sign, yv));
            // NaN, infinities and |x| or |y| above MAX / 4 (where num + den
            // could overflow) go to the scalar kernel, lane by lane: a
            // branch the data never take, so it costs the hot path two
            // compares instead of the scaling and the NaN fix-up of t
            // (which lengthened the chain before the division).
            let lim = _mm_set1_pd(HUGE);
            let rare = _mm_or_pd(_mm_cmpnle_pd(ax, lim), _mm_cmpnle_pd(ay, lim));
            if _mm_movemask_pd(rare) != 0 {
                return [one(y[0], x[0]), one(y[1], x[1])];
            }
            let swap = _mm_cmpgt_pd(ay, ax);
            let num = _mm_min_pd(ay, ax);
            let den = _mm_max_pd(_mm_max_pd(ay, ax), _mm_set1_pd(f64::from_bits(1)));
            let big = _mm_cmpnlt_pd(num, _mm_mul_pd(_mm_set1_pd(TAN_HALF), den));
            // Where big: num - den and num + den; elsewhere num - 0 and den + 0.
            let n = _mm_sub_pd(num, _mm_and_pd(big, den));
            let d = _mm_add_pd(den, _mm_and_pd(big, num));
            let t = _mm_div_pd(n, d);
            let s = F2(_mm_mul_pd(t, t));
            let u = _mm_add_pd(t, _mm_mul_pd(_mm_mul_pd(t, s.0), poly(s).0));
            let flip = _mm_xor_pd(_mm_and_pd(swap, sign), _mm_and_pd(xv, sign));
            let signed = _mm_xor_pd(u, flip);
            let (b, w, x_neg) = (
                _mm_movemask_pd(big) as usize,
                _mm_movemask_pd(swap) as usize,
                _mm_movemask_pd(xv) as usize,
            );
            let lane = |k: usize| 4 * (b >> k & 1) + 2 * (w >> k & 1) + (x_neg >> k & 1);
            let (i0, i1) = (lane(0), lane(1));
            let hi = _mm_set_pd(K_HI[i1], K_HI[i0]);
            let lo = _mm_set_pd(K_LO[i1], K_LO[i0]);
            let r = _mm_add_pd(hi, _mm_add_pd(signed, lo));
            let r = _mm_or_pd(r, _mm_and_pd(yv, sign));
            [_mm_cvtsd_f64(r), _mm_cvtsd_f64(_mm_unpackhi_pd(r, r))]
        }
    }
}

/// Elsewhere: the scalar kernel twice.
#[cfg(not(target_arch = "x86_64"))]
mod pair {
    pub(super) fn atan2_pair(
        y: [f64; 2],
        x: [f64; 2],
        _poly: impl Fn(f64) -> f64,
        one: impl Fn(f64, f64) -> f64,
    ) -> [f64; 2] {
        [one(y[0], x[0]), one(y[1], x[1])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The portable kernel (what other targets run, and the NaN lanes
    /// here) and the pair kernel agree bit for bit: a sweep of angles at
    /// several radii, the reduction's boundary, zeros and infinities, in
    /// every quadrant.
    #[test]
    fn portable_kernel_equals_pair_kernel() {
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
        ];
        for i in 0..4000 {
            let t = -3.2 + 6.4 * f64::from(i) / 4000.0;
            v.push(t.sin());
            v.push(t.cos() * 1e-3);
        }
        let c = 0.5f64.sin() / 0.5f64.cos();
        for k in -8..=8i64 {
            v.push(f64::from_bits((c.to_bits() as i64 + k) as u64));
        }
        let one64 = |y: f64, x: f64| atan2_with(y, x, |s| estrin13(&F64_POLY, s));
        let one32 = |y: f64, x: f64| atan2_with(y, x, |s| estrin8(&F32_POLY, s)) as f32;
        for w in v.windows(2) {
            for (y, x) in [(w[0], w[1]), (w[1], w[0]), (-w[0], -w[1]), (w[0], 1.0)] {
                let [a, _] = atan2_pair_f64([y, 0.3], [x, -0.7]);
                assert_eq!(a.to_bits(), one64(y, x).to_bits(), "({y:e}, {x:e})");
                let (y32, x32) = (y as f32, x as f32);
                let [_, b] = atan2_pair_f32([0.3, y32], [-0.7, x32]);
                let want = one32(f64::from(y32), f64::from(x32));
                assert_eq!(b.to_bits(), want.to_bits(), "f32 ({y32:e}, {x32:e})");
            }
        }
    }
}
