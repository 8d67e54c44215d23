//! The checked batch: [`check_rotations`] (the rotation check of
//! [`check_rotation`] over a slice, its accepting test on the batch lanes)
//! and the errors of [`BatchSequence::decompose_batch_checked`].
//!
//! Per block of [`BLOCK`] matrices the lanes run an accepting test over
//! the whole block without a branch (one mask AND per step of lanes); only
//! a block where some matrix was not accepted is then checked matrix by
//! matrix with [`check_rotation`], whose answer is returned as it is. What
//! the lanes accept, [`check_rotation`] accepts (each lane runs one of its
//! proven accepting tests: the generic one with the same IEEE operations,
//! the cross-product certificate with fused multiply-adds and its own
//! rounding bounds, below), so every answer, the first refused index and
//! its error, is [`check_rotation`]'s.
//!
//! The checked decomposition runs the first of those tests inside the
//! decomposition's lane loop ([`StepTest`], folded per step over the entry
//! vectors the decomposition reads, so a block is loaded and transposed
//! once), and only for a block that test did not accept whole the second
//! (generic) test over the block, then [`check_rotation`] matrix by
//! matrix.

use super::lanes::Lanes;
use super::{
    BatchReal, BatchSequence, LengthMismatch, SimdLevel, assert_available, check_len, far,
    run_checked_at, simd_level,
};
use crate::check::accepted_generic;
use crate::{FormSpec, RotationError, check_rotation};
use core::fmt;

/// Matrices per block of the checked batch: the accepting test runs over a
/// block before any matrix of it is checked one by one, and the checked
/// decomposition checks a block its fused test did not accept whole right
/// after decomposing it, while its 288 KiB (f64) are still in L2.
pub(crate) const BLOCK: usize = 4096;

/// A matrix of a batch that the rotation check refused: its index in the
/// slice and why ([`check_rotation`]'s error for it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refused {
    /// Zero-based index of the first refused matrix.
    pub index: usize,
    /// Why it was refused.
    pub error: RotationError,
}

impl fmt::Display for Refused {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "matrix {}: {}", self.index, self.error)
    }
}

impl std::error::Error for Refused {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.error)
    }
}

/// Why a checked batch decomposition
/// ([`BatchSequence::decompose_batch_checked`]) failed: the slices differ in
/// length (checked first; nothing is written then), or a matrix was refused
/// (the first one, by index).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CheckedBatchError {
    /// Input and output slices of different lengths: nothing written.
    LengthMismatch(LengthMismatch),
    /// The first matrix that is not a rotation to within the tolerance.
    Refused(Refused),
}

impl fmt::Display for CheckedBatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CheckedBatchError::LengthMismatch(e) => e.fmt(f),
            CheckedBatchError::Refused(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for CheckedBatchError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CheckedBatchError::LengthMismatch(e) => Some(e),
            CheckedBatchError::Refused(e) => Some(e),
        }
    }
}

impl From<LengthMismatch> for CheckedBatchError {
    fn from(e: LengthMismatch) -> Self {
        CheckedBatchError::LengthMismatch(e)
    }
}

impl From<Refused> for CheckedBatchError {
    fn from(e: Refused) -> Self {
        CheckedBatchError::Refused(e)
    }
}

/// Checks every matrix of `ms` (row-major) as [`check_rotation`] checks it
/// with `tolerance`: `Ok(())` if all pass, else the first refused matrix,
/// by index, with [`check_rotation`]'s error for it. The same answer as
/// `check_rotation` on each matrix in turn, for every input.
///
/// The accepting test runs on the batch lanes (picked at run time as for
/// [`BatchSequence::decompose_batch`]: AVX-512 8 f64 or 16 f32 matrices per
/// step, AVX2 4 or 8), branch-free over each block of 4096 matrices; a
/// block where some matrix was not accepted is checked matrix by matrix
/// with [`check_rotation`]. The lane tests, each proven never to accept
/// what `check_rotation` refuses:
/// - `tolerance` in [2^-44, 1/16] for f64, [2^-15, 1/16] for f32: first
///   the cross-product certificate of `check_rotation`'s SSE2 test
///   (`accepted_f64` in `core/src/check.rs`: rows 0 and 1 orthonormal and
///   row 2 their cross product to within an eighth of the tolerance),
///   computed with fused multiply-adds (the rounding bounds that proof
///   needs, for both types, are shown at the lane version, `certificate`
///   in `core/src/batch/checked.rs`), then, for a block it did not accept
///   whole, the entries of M M^T and the determinant (`accepted_generic`),
///   which measured rotations with noise between an eighth of the
///   tolerance and the tolerance pass;
/// - outside that range: the entries of M M^T and the determinant
///   (`accepted_generic`'s operations, the same IEEE operations in the
///   same order, so its proof applies lane by lane), proven there for
///   every tolerance.
///
/// Without the lanes (another CPU) the test is the scalar accepting test
/// of `check_rotation` itself, then the generic one, each folded over the
/// block without a branch.
///
/// ```
/// use rotseq::batch;
/// use rotseq::{Angles, FrameIntrinsic, RotationError, Sequence, Zxy};
///
/// let mut ms: Vec<[[f64; 3]; 3]> = (0..10)
///     .map(|i| Zxy::compose_rows(FrameIntrinsic, Angles::new(0.1 * i as f64, 0.2, -0.3)))
///     .collect();
/// assert_eq!(batch::check_rotations(&ms, 1e-6), Ok(()));
/// ms[7][1][2] = f64::NAN;
/// let r = batch::check_rotations(&ms, 1e-6).unwrap_err();
/// assert_eq!(r.index, 7);
/// assert_eq!(r.error, RotationError::NonFinite { row: 1, col: 2 });
/// ```
///
/// # Errors
/// [`Refused`]: the first matrix (lowest index) that is not a rotation to
/// within `tolerance`, and [`check_rotation`]'s error for it.
pub fn check_rotations<T: BatchReal>(ms: &[[[T; 3]; 3]], tolerance: T) -> Result<(), Refused> {
    check_rotations_at(simd_level(), ms, tolerance)
}

/// [`check_rotations`] on the lanes of `level` (hidden: what the tests use
/// to run every level of [`levels`](super::levels)).
///
/// # Errors
/// [`Refused`] as for [`check_rotations`].
///
/// # Panics
/// If `level` is not available ([`SimdLevel::available`]), even for an
/// empty slice: no other level runs in its place.
#[doc(hidden)]
pub fn check_rotations_at<T: BatchReal>(
    level: SimdLevel,
    ms: &[[[T; 3]; 3]],
    tolerance: T,
) -> Result<(), Refused> {
    assert_available(level);
    for (b, block) in ms.chunks(BLOCK).enumerate() {
        check_block(level, block, tolerance).map_err(|r| Refused {
            index: b * BLOCK + r.index,
            error: r.error,
        })?;
    }
    Ok(())
}

/// One block (at most [`BLOCK`] matrices) of [`check_rotations_at`].
#[inline]
fn check_block<T: BatchReal>(
    level: SimdLevel,
    ms: &[[[T; 3]; 3]],
    tolerance: T,
) -> Result<(), Refused> {
    if T::accepted_slice_at(level, ms, tolerance) {
        Ok(())
    } else {
        first_refused(ms, tolerance)
    }
}

/// `check_rotation` on each matrix in turn: the answer for a block the
/// lanes did not accept whole.
#[cold]
#[inline(never)]
fn first_refused<T: BatchReal>(ms: &[[[T; 3]; 3]], tolerance: T) -> Result<(), Refused> {
    for (index, m) in ms.iter().enumerate() {
        check_rotation(m, tolerance).map_err(|error| Refused { index, error })?;
    }
    Ok(())
}

/// The scalar accepting test of [`check_rotation`] over a slice, without a
/// branch, then (for a slice it did not accept whole, as on the lanes) the
/// generic one: what [`check_rotations`] runs without lanes.
#[inline]
pub(crate) fn accepted_scalar<T: BatchReal>(ms: &[[[T; 3]; 3]], tolerance: T) -> bool {
    ms.iter()
        .fold(true, |ok, m| ok & T::rotation_accepted(m, tolerance))
        || generic_scalar(ms, tolerance)
}

/// [`BatchSequence::decompose_batch_checked`] on the lanes of `level`
/// (hidden: what the tests use to run every level of
/// [`levels`](super::levels)).
///
/// # Errors
/// [`CheckedBatchError`] as for [`BatchSequence::decompose_batch_checked`].
///
/// # Panics
/// If `level` is not available, as [`check_rotations_at`].
#[doc(hidden)]
pub fn decompose_batch_checked_at<S: BatchSequence, F: FormSpec, T: BatchReal>(
    level: SimdLevel,
    form: F,
    input: &[[[T; 3]; 3]],
    out: &mut [crate::Decomposition<T>],
    tolerance: T,
) -> Result<(), CheckedBatchError> {
    assert_available(level);
    check_len(input.len(), out.len())?;
    // The prefetch as for the whole slice: each block alone is in cache.
    let far = far(input);
    for (b, (ms, o)) in input.chunks(BLOCK).zip(out.chunks_mut(BLOCK)).enumerate() {
        // One pass: each lane step loads and transposes its matrices once
        // for the decomposition and the accepting test (the second pass
        // over the block this replaces measured 1.5 ns a matrix).
        // Only a block the test did not accept whole is then checked
        // again, while it is in L2. Decomposing a matrix that is then
        // refused is harmless: the unchecked path is defined for any input.
        if !run_checked_at::<S, F, T>(level, form, ms, o, far, tolerance) {
            not_accepted(level, ms, tolerance).map_err(|r| Refused {
                index: b * BLOCK + r.index,
                error: r.error,
            })?;
        }
    }
    Ok(())
}

/// A block the checked decomposition's fused test did not accept whole:
/// the generic lane test over it (which accepts measured rotations with
/// noise between an eighth of the tolerance and the tolerance, where the
/// certificate does not), then, if that does not accept it whole either,
/// [`check_rotation`] matrix by matrix (the answer). Where the fused test
/// was the generic one (outside the certificate's range), its second run
/// here repeats it: only on blocks it refused, where the per-matrix check
/// follows anyway.
#[cold]
#[inline(never)]
fn not_accepted<T: BatchReal>(
    level: SimdLevel,
    ms: &[[[T; 3]; 3]],
    tolerance: T,
) -> Result<(), Refused> {
    if T::generic_slice_at(level, ms, tolerance) {
        Ok(())
    } else {
        first_refused(ms, tolerance)
    }
}

/// The checked decomposition of a block without lanes: the scalar loop
/// with `check_rotation`'s own accepting test folded over it, without a
/// branch; true only if every matrix is accepted.
pub(crate) fn scalar_checked<S: crate::Sequence, F: super::LaneForm, T: BatchReal>(
    input: &[[[T; 3]; 3]],
    out: &mut [crate::Decomposition<T>],
    tolerance: T,
) -> bool {
    let mut ok = true;
    for (m, o) in input.iter().zip(out) {
        *o = F::default().decompose::<S, T>(m);
        ok &= T::rotation_accepted(m, tolerance);
    }
    ok
}

/// The generic accepting test of `check_rotation` over a slice, without
/// a branch: the second test without lanes.
#[inline]
pub(crate) fn generic_scalar<T: BatchReal>(ms: &[[[T; 3]; 3]], tolerance: T) -> bool {
    ms.iter()
        .fold(true, |ok, m| ok & accepted_generic(m, tolerance))
}

/// The element types the lanes' cross-product certificate ([`certificate`])
/// runs on, with the tolerances its proof covers for each.
pub(crate) trait CertificateRange: crate::Real {
    /// The tolerances t the certificate is proven for: t >= 512u (so the
    /// lanes' few roundings, some u each, are small against t) and
    /// t <= 1/16 (so the squares of the deviations are small against
    /// them), u the unit roundoff.
    const RANGE: (Self, Self);
}

/// u = 2^-53: 2^-44 to 1/16, the range of `check_rotation`'s SSE2 test
/// (`check::sse2::RANGE`), whose proof the certificate's builds on.
#[cfg(target_arch = "x86_64")]
impl CertificateRange for f64 {
    const RANGE: (f64, f64) = crate::check::sse2::RANGE;
}

/// u = 2^-24: 2^-15 (about 3.1e-5) to 1/16; f32's default tolerance,
/// 1e-4, is in it.
#[cfg(target_arch = "x86_64")]
impl CertificateRange for f32 {
    const RANGE: (f32, f32) = (1.0 / 32_768.0, 0.0625);
}

/// The squared limit of the cross-product certificate for `tolerance`
/// ((tolerance / 8)^2, as `check_rotation`'s SSE2 test computes it for
/// f64), or `None` outside the tolerances it is proven for
/// ([`CertificateRange::RANGE`]; NaN included).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) fn certificate_limit2<T: CertificateRange>(tolerance: T) -> Option<T> {
    let (lo, hi) = T::RANGE;
    // Exact: a power of two, and t/8 (at least 2^-47 for f64, 2^-18 for
    // f32) is far from underflow, as is its square.
    let limit = tolerance * T::from_f64(0.125);
    ((tolerance >= lo) & (tolerance <= hi)).then_some(limit * limit)
}

/// The cross-product certificate of `check_rotation`'s SSE2 test
/// (`accepted_f64` in `core/src/check.rs`) on lanes of matrices, f64 or
/// f32, one matrix per lane, with fused multiply-adds (every lane level
/// has FMA): the same six values as there, with c = r0 x r1,
/// d0 - 1, d1 - 1, o01 = r0 . r1, and e6 - c0, e7 - c1, e8 - c2, in two
/// sums of three squares, lane A |d0 - 1|^2 + |e6 - c0|^2 + |e8 - c2|^2,
/// lane B |d1 - 1|^2 + |e7 - c1|^2 + |o01|^2, each against `limit2`
/// ((tolerance / 8)^2, from [`certificate_limit2`]): 30 operations a lane
/// step against 42 with separate products and sums.
///
/// Why it never accepts what `check_rotation`'s ordered checks refuse, for
/// both types: u is the unit roundoff of the lane type (2^-53 for f64,
/// 2^-24 for f32) and t is in [`CertificateRange::RANGE`], [512u, 1/16]
/// (f64 [2^-44, 1/16], f32 [2^-15, 1/16]). The proof at `accepted_f64`
/// is in units of u and uses only t >= 512u and t <= 1/16, so it holds
/// for f32 as written once its two premises hold: an accepted lane has
/// every entry finite and, in exact arithmetic, |d0 - 1|, |d1 - 1|,
/// |o01| <= t/8 + 4u and |e6 - c0|, |e7 - c1|, |e8 - c2| <= t/8 + 6u; and
/// `check_rotation`'s ordered checks (`refusal`) run in the matrix's own
/// type, so their dots are within 4u of exact with that type's u. Here:
/// * every entry enters a value squared (e0..e5 in d0 - 1 or d1 - 1) or as
///   the addend of a residual (e6, e7, e8), so a NaN or infinity makes a
///   lane's sum NaN or infinite, which `<=` refuses; so does an overflow
///   (large finite entries, nearer for f32): an infinite product or
///   partial stays infinite or NaN through every later sum, product and
///   square, never finite again;
/// * a sum accepted in floating point (three roundings of non-negative
///   terms, and limit2 = (t/8)^2 rounded once, a normal number for both
///   types: at least 2^-36) bounds each computed value by t/8 (1 + 3u); a
///   square that underflows is of a value below 2^-63 (f32), far below
///   t/8;
/// * d0 - 1 is fma(e2, e2, fma(e1, e1, fma(e0, e0, -1))): three roundings,
///   of partial values in [-1, t/8 + 4u] (squares only add), so within 3u
///   of the exact value; o01 = fma(e2, e5, fma(e1, e4, e0 e3)): partials
///   at most 1 + t/8 + 4u in size (Cauchy-Schwarz with |r0|, |r1| <=
///   1 + t/8 + 4u), within 2.1u; each residual, e.g.
///   fma(e2, e4, e6) - e1 e5 for e6 - c0, has the product e1 e5 (at most
///   1.01) and the partial e6 + e2 e4 (at most 1.1, since the residual is
///   small) rounded, and the residual itself: within 2.2u. Subnormal
///   entries or results add at most half the smallest subnormal (2^-150
///   for f32) a rounding, far below u. So the bounds hold, with room.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
#[inline(always)]
pub(crate) fn certificate<L: Lanes>(m: &[[L; 3]; 3], limit2: L) -> L::Mask {
    let [[e0, e1, e2], [e3, e4, e5], [e6, e7, e8]] = *m;
    let minus_one = L::ZERO - L::ONE;
    // d0 - 1 and d1 - 1, from -1 up, so no separate subtraction.
    let u0 = e2.mul_add(e2, e1.mul_add(e1, e0.mul_add(e0, minus_one)));
    let u1 = e5.mul_add(e5, e4.mul_add(e4, e3.mul_add(e3, minus_one)));
    let o01 = e2.mul_add(e5, e1.mul_add(e4, e0 * e3));
    // e6 - c0 = e6 + e2 e4 - e1 e5, e7 - c1 = e7 + e0 e5 - e2 e3,
    // e8 - c2 = e8 + e1 e3 - e0 e4.
    let r0 = e2.mul_add(e4, e6) - e1 * e5;
    let r1 = e0.mul_add(e5, e7) - e2 * e3;
    let w0 = e1.mul_add(e3, e8) - e0 * e4;
    let s0 = w0.mul_add(w0, r0.mul_add(r0, u0 * u0));
    let s1 = o01.mul_add(o01, r1.mul_add(r1, u1 * u1));
    // `<=` is false for NaN.
    L::mask_and(s0.le(limit2), s1.le(limit2))
}

/// The generic accepting test of `check_rotation` (`accepted_generic` in
/// `core/src/check.rs`, where the proof is) on lanes, one matrix per lane:
/// the same dots, maxima, trace and determinant in the same order, so each
/// lane's answer is that test's. The lanes' `max(a, b)` is `a` where
/// `a > b`, else `b` (NaN and equal operands included), as the scalar
/// comparison there.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
#[inline(always)]
pub(crate) fn generic<L: Lanes>(m: &[[L; 3]; 3], tolerance: L) -> L::Mask {
    let [r0, r1, r2] = m;
    let (d0, d1, d2) = (dot(r0, r0), dot(r1, r1), dot(r2, r2));
    let (o01, o02, o12) = (dot(r0, r1), dot(r0, r2), dot(r1, r2));
    let diagonal = ((d0 - L::ONE).abs().max((d1 - L::ONE).abs())).max((d2 - L::ONE).abs());
    let off = (o01.abs().max(o02.abs())).max(o12.abs());
    let trace = d0 + d1 + d2;
    // + 0 where the trace is finite, NaN where it is not (as there).
    #[allow(clippy::eq_op)]
    let deviation = diagonal.max(off) + (trace - trace);
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    // deviation <= tolerance and !(det < 0), i.e. not (0 > det).
    L::mask_andnot(deviation.le(tolerance), L::ZERO.gt(det))
}

/// An accepting test folded over the lane steps of the decomposition loop
/// (`batch/x86.rs`): each step gives it the entry vectors the
/// decomposition reads (transposed once), it ANDs its mask into what it
/// carries, without a branch. [`Unchecked`] carries nothing and compiles
/// out: the unchecked loop is the same code with it.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) trait StepTest<L: Lanes>: Copy {
    /// The test of one step of lanes folded in.
    fn step(self, m: &[[L; 3]; 3]) -> Self;
}

/// No test: what [`BatchSequence::decompose_batch`]'s loop folds.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
#[derive(Clone, Copy)]
pub(crate) struct Unchecked;

impl<L: Lanes> StepTest<L> for Unchecked {
    #[inline(always)]
    fn step(self, _: &[[L; 3]; 3]) -> Self {
        self
    }
}

/// [`certificate`] against `limit2`, the mask of every step so far in
/// `ok`.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
#[derive(Clone, Copy)]
pub(crate) struct Certified<L: Lanes> {
    pub(crate) limit2: L,
    pub(crate) ok: L::Mask,
}

impl<L: Lanes> StepTest<L> for Certified<L> {
    #[inline(always)]
    fn step(self, m: &[[L; 3]; 3]) -> Self {
        Certified {
            limit2: self.limit2,
            ok: L::mask_and(self.ok, certificate(m, self.limit2)),
        }
    }
}

/// [`generic`] against `tolerance`, the mask of every step so far in
/// `ok`.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
#[derive(Clone, Copy)]
pub(crate) struct Generic<L: Lanes> {
    pub(crate) tolerance: L,
    pub(crate) ok: L::Mask,
}

impl<L: Lanes> StepTest<L> for Generic<L> {
    #[inline(always)]
    fn step(self, m: &[[L; 3]; 3]) -> Self {
        Generic {
            tolerance: self.tolerance,
            ok: L::mask_and(self.ok, generic(m, self.tolerance)),
        }
    }
}

/// `a . b` summed left to right, as `accepted_generic` sums its dots (a
/// function, not a closure: a closure would not inline into the lanes'
/// target features).
#[inline(always)]
fn dot<L: Lanes>(a: &[L; 3], b: &[L; 3]) -> L {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
