//! The scalar atan2 the decomposition uses: the batch kernel's reduction
//! and polynomial (`batch/atan.rs`) in plain float arithmetic, without libm.
//!
//! Why not libm: glibc's `atan2` costs about 17 ns a call and `atan2f` 23
//! ns, and a decomposition makes three calls, so libm set the scalar path's
//! pace (issue 15). This kernel is one division, a polynomial evaluated as
//! an Estrin tree (short dependency chains, so the three calls of one
//! decomposition overlap) and a table look-up for the quadrant, with no
//! data-dependent branch but the NaN test.
//!
//! - f64: the batch kernel's degree-21 polynomial, each step a separate
//!   multiply and add (no FMA: the baseline x86-64 target has none, and a
//!   software `mul_add` would cost more than libm). Within 2 ulp of libm's
//!   `atan2` over the dense and adversarial sets of `tests/tests/batch.rs`.
//! - f32: computed in f64 with a degree-11 polynomial (approximation error
//!   below 0.001 f32 ulp, fitted by `scripts/fit_atan.py`) and rounded once,
//!   so the result is within about half an ulp of the exact atan2: at
//!   least as close as glibc's `atan2f`, and cheaper than the f32 lanes'
//!   degree-8 kernel would be in accuracy.
//!
//! Special values follow libm: zeros of both signs give 0 or pi with the
//! sign of y (so -pi for (-0, x < 0), which the decomposition maps into
//! (-pi, pi]); infinite arguments give odd multiples of pi/4 or the axis
//! angles; NaN stays NaN.

use crate::batch::atan::F64;

/// f32's kernel, evaluated in f64: P of degree 11, constant term first
/// (`fit_atan.py`, "f32 scalar").
const F32_IN_F64: [f64; 12] = [
    -0.3333333332694414,
    0.19999998154086215,
    -0.14285624891483525,
    0.11109392308322223,
    -0.09073553118976409,
    0.0758665283364667,
    -0.06246315194128317,
    0.047294798621813336,
    -0.02991311194551696,
    0.014072923344697239,
    -0.0042216579909296476,
    0.0005930437556365282,
];

/// `c[0] + c[1] s + ... + c[21] s^21` as an Estrin tree: pairs combined
/// with s, pairs of those with s^2, then s^4, s^8, s^16, so the chain is
/// five multiply-adds long instead of 21 (Horner) and the three atan2
/// calls of a decomposition overlap. Written out level by level: a loop
/// over the levels was not unrolled by LLVM (it copied the coefficients to
/// the stack and looped, about 3x the instructions).
#[inline(always)]
fn estrin22(c: &[f64; 22], s: f64) -> f64 {
    let (s2, p) = (s * s, |i: usize| c[i] + c[i + 1] * s);
    let (s4, q) = (s2 * s2, |i: usize| p(i) + p(i + 2) * s2);
    let (s8, r) = (s4 * s4, |i: usize| q(i) + q(i + 4) * s4);
    let s16 = s8 * s8;
    // r(0) covers c[0..8], r(8) c[8..16]; c[16..22] is q(16) + p(20) s^4.
    let top = q(16) + p(20) * s4;
    (r(0) + r(8) * s8) + top * s16
}

/// `c[0] + ... + c[11] s^11` as an Estrin tree (see [`estrin22`]).
#[inline(always)]
fn estrin12(c: &[f64; 12], s: f64) -> f64 {
    let (s2, p) = (s * s, |i: usize| c[i] + c[i + 1] * s);
    let (s4, q) = (s2 * s2, |i: usize| p(i) + p(i + 2) * s2);
    let s8 = s4 * s4;
    // q(0) covers c[0..4], q(4) c[4..8], q(8) c[8..12].
    (q(0) + q(4) * s4) + q(8) * s8
}

/// Quadrant constants by `2 * swap + (x < 0)`: 0, pi, pi/2, pi/2, each as
/// hi + lo (see `batch/atan.rs` on why pi/2 - a needs the lo part).
const HI: [f64; 4] = [0.0, F64.pi.hi, F64.half_pi.hi, F64.half_pi.hi];
const LO: [f64; 4] = [0.0, F64.pi.lo, F64.half_pi.lo, F64.half_pi.lo];

/// atan2(y, x) in f64 with `poly` = P for atan(q) = q + q^3 P(q^2) on
/// [0, 1].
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
    // (0, 0): num = den = 0; any positive den gives q = 0. The smallest
    // subnormal leaves every other den as it is.
    let den = if den > 0.0 { den } else { f64::from_bits(1) };
    // (inf, inf): inf / inf is NaN; libm gives an odd multiple of pi/4, so
    // take q = 1 (the comparison is false for NaN). q <= 1 otherwise.
    let q = num / den;
    let q = if q <= 1.0 { q } else { 1.0 };
    let s = q * q;
    let a = q + (q * s) * poly(s);
    // Quadrants of (swap, x < 0): +a, pi - a, pi/2 - a, pi/2 + a.
    let x_neg = x.is_sign_negative();
    let flip = u64::from(swap ^ x_neg) << 63;
    let signed = f64::from_bits(a.to_bits() ^ flip);
    let i = 2 * usize::from(swap) + usize::from(x_neg);
    (HI[i] + (signed + LO[i])).copysign(y)
}

/// The scalar polynomial atan2 of f64: see the module documentation.
#[inline(always)]
pub(crate) fn atan2_f64(y: f64, x: f64) -> f64 {
    const C: [f64; 22] = {
        let mut c = [0.0; 22];
        let mut i = 0;
        while i < 22 {
            c[i] = F64.poly[i];
            i += 1;
        }
        c
    };
    atan2_with(y, x, |s| estrin22(&C, s))
}

/// The scalar polynomial atan2 of f32, computed in f64 and rounded once.
#[inline(always)]
pub(crate) fn atan2_f32(y: f32, x: f32) -> f32 {
    atan2_with(f64::from(y), f64::from(x), |s| estrin12(&F32_IN_F64, s)) as f32
}
