//! The scalar sine and cosine compose uses: a Cody-Waite reduction by
//! multiples of pi/2 and two short polynomials, without libm.
//!
//! Why not libm: compose makes three `sin_cos` calls and glibc's `sincos`
//! set its pace (it tied nalgebra and glam, which make the same calls;
//! docs/design/sincos.md). This kernel has no data-dependent branch within its range but
//! the range test itself (taken the same way by every angle a rotation
//! has).
//!
//! - Range: |x| <= [`SIN_COS_BOUND`] (65536 rad, over 10,000 turns).
//!   Beyond it, and for NaN and infinities, libm's `sin_cos` is called, so
//!   non-finite angles give NaN exactly as before.
//! - f64: x - k pi/2 with pi/2 as four parts (three of 33 bits, whose
//!   products with k < 2^20 are exact, and a 53-bit tail), the two
//!   subtractions that may round done as exact two-sums, so the reduced
//!   argument is a double-double accurate to about 2^-106 relative even at
//!   the doubles nearest a multiple of pi/2 (2^-60.5 from 29 pi/2 is the
//!   closest below the bound). Then sin r = r + r^3 S(r^2) (7
//!   coefficients) and cos r = 1 - r^2/2 + r^4 C(r^2) (6), fitted by
//!   `scripts/fit_sincos.py`, the double-double's low part carried as a
//!   first-order correction. Within 1 ulp of libm's `sin` and `cos` over the
//!   dense and adversarial sets of `tests/tests/sincos.rs`.
//! - f32: computed in f64 (a two-part reduction, 4 + 4 coefficients whose
//!   approximation error is below 0.001 f32 ulp) and rounded once, so
//!   within about half an ulp of the exact value.
//! - Signs: sin(-0.0) = -0.0, as libm; every result is in [-1, 1].

use crate::Real;

/// The largest |x| the polynomial kernel takes; beyond it (and for NaN and
/// infinities) [`sin_cos`] calls libm.
pub const SIN_COS_BOUND: f64 = 65536.0;

/// 1.5 * 2^52: x + SHIFT - SHIFT rounds x to an integer (ties to even) for
/// |x| < 2^51, and the low bits of x + SHIFT hold that integer.
pub(crate) const SHIFT: f64 = 6755399441055744.0;
/// pi/2 = P1 + P2 + P3 + P4 to about 2^-156: P1..P3 have 33 significant
/// bits (so k Pi is exact for |k| < 2^20), P4 is the rounded rest.
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487111665e-21;
const P4: f64 = 8.4784276603689e-32;
/// pi/2 - P1, rounded: the f32 kernel's second part.
const P2_F32: f64 = 6.077100506506192e-11;

/// sin r = r + r^3 S(r^2), f64 (`fit_sincos.py`, "f64").
pub(crate) const S64: [f64; 7] = [
    -0.16666666666666666,
    0.008333333333333331,
    -0.00019841269841264567,
    2.7557319218954762e-06,
    -2.505210610025599e-08,
    1.6058510875319195e-10,
    -7.585486485235938e-13,
];
/// cos r = 1 - r^2/2 + r^4 C(r^2), f64.
pub(crate) const C64: [f64; 6] = [
    0.041666666666666664,
    -0.0013888888888887241,
    2.480158729853226e-05,
    -2.7557317151858866e-07,
    2.0876121534608454e-09,
    -1.1380868171449914e-11,
];
/// The f32 kernel's S and C, evaluated in f64 ("f32 scalar").
const S32: [f64; 4] = [
    -0.1666666666362283,
    0.008333331785217696,
    -0.00019840038872556747,
    2.724378140946123e-06,
];
const C32: [f64; 4] = [
    0.04166666666412721,
    -0.001388888759732781,
    2.4800560429914505e-05,
    -2.7295830827614617e-07,
];

/// `a + b` as the rounded sum and its exact error (Knuth's two-sum: no
/// condition on the magnitudes, which here may be close).
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// k = round(x 2/pi) as a float and its value mod 4.
#[inline(always)]
fn quadrant(x: f64) -> (f64, u64) {
    let shifted = x * core::f64::consts::FRAC_2_PI + SHIFT;
    (shifted - SHIFT, shifted.to_bits() & 3)
}

/// cos(q pi/2) and sin(q pi/2) by quadrant: sin(r + q pi/2) = sin r
/// `COS_Q[q]` + cos r `SIN_Q[q]`, and cos likewise; every product is exact
/// (by 0 or +-1), so this is the quadrant's swap and signs without a branch.
const COS_Q: [f64; 4] = [1.0, 0.0, -1.0, 0.0];
const SIN_Q: [f64; 4] = [0.0, 1.0, 0.0, -1.0];

/// sin and cos from the values at r and the quadrant q: (s, c), (c, -s),
/// (-s, -c), (-c, s).
#[inline(always)]
fn place(s: f64, c: f64, q: u64) -> (f64, f64) {
    let (a, b) = (COS_Q[q as usize], SIN_Q[q as usize]);
    (s * a + c * b, c * a - s * b)
}

/// The f64 kernel for |x| <= [`SIN_COS_BOUND`].
#[inline(always)]
fn kernel_f64(x: f64) -> (f64, f64) {
    let (k, q) = quadrant(x);
    // x - k P1 is exact (k P1 is exact and near x); hi + lo is then
    // x - k (P1 + P2 + P3 + P4) to about 2^-106 relative.
    let t = x - k * P1;
    let m = k * P2;
    let (hi, lo) = if t.abs() > 1e-5 {
        // |t| > |k P2| (below 2.6e-6 in range): the cheaper two-sum is
        // exact, and r > 1e-5 makes the rest of pi/2 a correction that
        // needs no exact arithmetic (its rounding is 1e-27 of r).
        let hi = t - m;
        (hi, ((t - hi) - m) - k * P3)
    } else {
        // Next to a multiple of pi/2 (one angle in about 10^5): every
        // step exact.
        let (b, eb) = two_sum(t, -m);
        let (hi, ec) = two_sum(b, -(k * P3));
        (hi, (eb + ec) - k * P4)
    };
    // Renormalise (|lo| is far below |hi| unless both are 0).
    let r = hi + lo;
    let rl = lo - (r - hi);
    let z = r * r;
    let z2 = z * z;
    // S and C in Estrin form: short chains, so the three calls of a compose
    // overlap.
    let sp = (S64[0] + S64[1] * z)
        + z2 * ((S64[2] + S64[3] * z) + z2 * ((S64[4] + S64[5] * z) + z2 * S64[6]));
    let cp = (C64[0] + C64[1] * z) + z2 * ((C64[2] + C64[3] * z) + z2 * (C64[4] + C64[5] * z));
    // sin(r + rl) = sin r + rl cos r, cos r ~ 1 - z/2 at rl's size.
    let s = r + ((r * z) * sp + rl * (1.0 - 0.5 * z));
    // cos: 1 - z/2 split so that its rounding error is kept.
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + (z2 * cp - r * rl));
    let (s, c) = place(s, c, q);
    // x = +-0: s is +0 (-0 + +0 on the way); libm keeps the sign.
    (if x == 0.0 { x } else { s }, c)
}

/// The f32 kernel for |x| <= [`SIN_COS_BOUND`], x an f32 value in f64;
/// the results are rounded to f32 by the caller.
#[inline(always)]
fn kernel_f32(x: f64) -> (f64, f64) {
    let (k, q) = quadrant(x);
    // An f32 is never nearer a multiple of pi/2 than about 2^-30 relative
    // below the bound, so one rounding after the exact x - k P1 is plenty.
    let r = (x - k * P1) - k * P2_F32;
    let z = r * r;
    let z2 = z * z;
    let sp = (S32[0] + S32[1] * z) + z2 * (S32[2] + S32[3] * z);
    let cp = (C32[0] + C32[1] * z) + z2 * (C32[2] + C32[3] * z);
    let s = r + (r * z) * sp;
    let c = (1.0 - 0.5 * z) + z2 * cp;
    let (s, c) = place(s, c, q);
    (if x == 0.0 { x } else { s }, c)
}

/// libm's `sin_cos`, out of line: the rare path, kept out of the kernel's
/// register allocation.
#[cold]
#[inline(never)]
fn libm<T: Real>(x: T) -> (T, T) {
    x.sin_cos()
}

/// (sin x, cos x) with rotseq's polynomial kernel, what compose uses: see
/// the bounds in the module documentation (within 1 ulp of libm in f64,
/// about half an ulp of the exact value in f32, for |x| <=
/// [`SIN_COS_BOUND`]; libm itself beyond, and for NaN and infinities,
/// which give NaN).
///
/// ```
/// let (s, c) = rotseq::sin_cos(0.5f64);
/// assert!((s - 0.5f64.sin()).abs() <= f64::EPSILON * 0.5);
/// assert!((c - 0.5f64.cos()).abs() <= f64::EPSILON);
/// assert!(rotseq::sin_cos(f64::NAN).0.is_nan());
/// ```
#[inline(always)]
pub fn sin_cos<T: Real>(x: T) -> (T, T) {
    // Folded at compile time: T is f32 or f64 (`Real` is sealed), and both
    // conversions are exact or the one rounding of the f32 result.
    let v = x.to_f64();
    let wide = core::mem::size_of::<T>() == 8;
    // False for NaN: NaN and infinities go to libm with the huge angles.
    let in_range = v.abs() <= SIN_COS_BOUND;
    if !in_range {
        return libm(x);
    }
    let (s, c) = if wide { kernel_f64(v) } else { kernel_f32(v) };
    (T::from_f64(s), T::from_f64(c))
}
