//! The direct quaternion route: Euler and Cardan angles read from the
//! quaternion's components without forming its rotation matrix, in the
//! spirit of Bernardes & Viollet ("Quaternion to Euler angles conversion:
//! a direct, general and computationally efficient method", PLoS ONE,
//! 2022), derived here for rotseq's four forms and lock policy.
//!
//! Nothing is tabulated per sequence: one function of the sequence's axes
//! (data: which axis comes first, second, third, and the parity of the
//! first two) and of the form does all 48 cases; with constant axes and a
//! form marker it folds to straight-line code.
//!
//! # The derivation
//!
//! The quaternion is read as the vector rotation it applies (`q v q*`), so
//! an elementary vector rotation V_e(a) is cos(a/2) + sin(a/2) e, and the
//! frame rotation R_e(a) is V_e(-a). Every form reduces to the vector
//! intrinsic one, q = q_p1(b1) q_p2(b2) q_p3(b3):
//!
//! - a frame form's matrix is the transpose of the vector form's
//!   (docs/CONVENTIONS.md), so it is decomposed from the conjugate q*;
//! - an extrinsic form with angles (a1, a2, a3) is the intrinsic form of
//!   the reversed axes with (a3, a2, a1).
//!
//! With c = cos(b2/2), s = sin(b2/2), t+ = (b1 + b3)/2, t- = (b1 - b3)/2,
//! and e the parity (e_p1 e_p2 = e e_k, k the remaining axis), multiplying
//! out the three elementary quaternions gives two complex numbers u, v made
//! of the components:
//!
//! - proper Euler (p3 = p1): u = w + i q_p1 = c e^(i t+),
//!   v = q_p2 + i e q_k = s e^(i t-);
//! - Cardan: u = (w + e q_p2) + i (q_p1 + q_p3) = (c + e s) e^(i t+),
//!   v = (w - e q_p2) + i (q_p1 - q_p3) = (c - e s) e^(i t-).
//!
//! Then b1 = arg(u v) and b3 = arg(u conj(v)), one atan2 each of products
//! of components (Bernardes & Viollet take t+ and t- and add them; the
//! products avoid the sum's rounding and the wrap back into (-pi, pi]).
//! With A = |u|^2 and C = |v|^2, the middle angle's pair is
//! 2 sqrt(A) sqrt(C) and A - C, proportional to sin b2 and cos b2 (Euler)
//! or cos b2 and e sin b2 (Cardan), so the middle angle is one atan2 as on
//! the matrix route, and 2 sqrt(A) sqrt(C) / (A + C) is the singularity
//! distance h, computed from products with relative accuracy rather than
//! from matrix entries with absolute rounding.
//!
//! # Measured
//!
//! `cargo run --release -p rotseq-benches --example quaternion_route`
//! (`benches/examples/quaternion_route.rs`; ZXY, 4096 uniform quaternions,
//! min of 300 interleaved rounds, on a shared 2-core machine; the run in
//! BENCHMARKS.md, with the scalar atan2 pair kernel): f64 28.6 ns per
//! quaternion against 34.0 ns by the matrix route (0.84x; decomposing a
//! ready matrix 24.8 ns), checked 30.9 ns against 47.6 ns (0.65x;
//! `Zxy::decompose(&UnitQuaternion)`, which takes this route, 30.2 ns);
//! f32 26.6 ns against 30.1 ns (0.89x). Instructions (callgrind, load
//! independent, measured before the pair kernel): 394 against 438 (f64),
//! 421 against 571 (checked), 310 against 371 (f32). Accuracy over all 48
//! forms, 2000 quaternions each,
//! uniform, 1e-13 to 1e-7 rad from lock and at lock: the rebuilt
//! quaternion within 2.02 eps of the input (the matrix route 2.14) in
//! f64, 1.53 eps (1.58) in f32; the rebuilt matrix within 3.05 eps of the
//! input's (f32, against f64 arithmetic; the matrix route 3.00): inside
//! the 4 eps guarantee. Where the two routes' lock states differ (exact
//! lock in f64: 867 of 96000; f32 1e-7 rad from lock: 36 of 96000) the
//! direct route's h is below the threshold (0.35 to 1.77 eps) and the
//! matrix route's is pushed above it by its entries' rounding; the test
//! `lock_decision_follows_the_true_distance` shows the direct route's
//! decision is the one the true distance gives.
//!
//! # Gimbal lock
//!
//! The lock decision and the result are the matrix route's: the same h
//! compared with [`Real::LOCK_THRESHOLD`] by `decompose::is_locked`, and the
//! same `decompose::finish_lane` building the [`Decomposition`] (which
//! singular value, which combination, its value). At lock one of u, v is
//! (nearly) zero; replacing it by the other makes u conj(v) real and
//! positive, so the form's a3 is 0, and a1 = arg(u^2) or arg(v^2) is the
//! combination the remaining pair determines: a1 + a3 when v vanishes,
//! a1 - a3 when u does.

use crate::check::{self, RotationError};
use crate::decompose::{finish_lane, in_range, is_locked};
use crate::{Axis, Combination, Decomposition, Form, FormSpec, Real, Sequence};

/// A quaternion type rotseq reads the components of: w + xi + yj + zk, the
/// vector rotation `q v q*` (as nalgebra, glam, mint and SciPy read it).
pub trait QuaternionInput<T> {
    /// `[w, x, y, z]`: the scalar part first.
    fn wxyz(&self) -> [T; 4];
}

impl<T: Copy> QuaternionInput<T> for [T; 4] {
    /// Already `[w, x, y, z]`.
    fn wxyz(&self) -> [T; 4] {
        *self
    }
}

/// The direct route for the axes and form as values (the built-in
/// sequences pass constants, so after inlining only arithmetic is left).
/// q need not be a unit quaternion: every quantity is a ratio, so q / |q|
/// and -q give the same angles.
#[inline(always)]
pub(crate) fn direct<T: Real>(
    axes: [Axis; 3],
    form: Form,
    [w, x, y, z]: [T; 4],
) -> Decomposition<T> {
    let frame = matches!(form, Form::FrameIntrinsic | Form::FrameExtrinsic);
    let reversed = matches!(form, Form::FrameExtrinsic | Form::VectorExtrinsic);
    // The frame forms' matrix is the transpose: decompose the conjugate.
    let q = if frame { [-x, -y, -z] } else { [x, y, z] };
    let [p1, p2, p3] = if reversed {
        [axes[2] as usize, axes[1] as usize, axes[0] as usize]
    } else {
        [axes[0] as usize, axes[1] as usize, axes[2] as usize]
    };
    let euler = p1 == p3;
    // e_p1 e_p2 = -e_k for the anticyclic pairs (x z, z y, y x).
    let odd = (p2 + 3 - p1) % 3 == 2;
    let e = |t: T| if odd { -t } else { t };
    let ((ur, ui), (vr, vi)) = if euler {
        ((w, q[p1]), (q[p2], e(q[3 - p1 - p2])))
    } else {
        ((w + e(q[p2]), q[p1] + q[p3]), (w - e(q[p2]), q[p1] - q[p3]))
    };
    // Reversed: b1 (from u v) is the form's a3 and b3 (from u conj v) its
    // a1, so conjugating v here lets one formula serve both.
    let vi = if reversed { -vi } else { vi };
    let (big_a, big_c) = (ur * ur + ui * ui, vr * vr + vi * vi);
    // The middle angle's pair, unnormalised (atan2 does not need it):
    // two square roots rather than sqrt(A C), whose product could
    // underflow for a small quaternion.
    let pair = (T::ONE + T::ONE) * (big_a.sqrt() * big_c.sqrt());
    let diff = big_a - big_c;
    let (a2, mid) = if euler {
        (pair.atan2_poly(diff), diff)
    } else {
        let mid = e(diff);
        (mid.atan2_poly(pair), mid)
    };
    let h = pair / (big_a + big_c);
    // The zero quaternion (or NaN components) makes h NaN; carrying it into
    // a2 keeps such input from returning plausible angles (h - h is 0 for
    // any finite h, so a2 is otherwise unchanged).
    #[allow(clippy::eq_op)] // h - h is the point: 0, or NaN for NaN h.
    let a2 = a2 + (h - h);
    let locked = is_locked(h);
    // At lock the vanishing pair is replaced by the other (see the module
    // documentation): a3 = 0 and a1 the combination.
    let v_small = big_a > big_c;
    let (ur, ui, vr, vi) = match (locked, v_small) {
        (false, _) => (ur, ui, vr, vi),
        (true, true) => (ur, ui, ur, ui),
        (true, false) => (vr, vi, vr, vi),
    };
    // a1 and a3 as one pair ([`Real::atan2_poly_pair`]: two atan2 for
    // about the price of one, as the matrix route computes them).
    let [a1, a3] = T::atan2_poly_pair(
        [ur * vi + ui * vr, ui * vr - ur * vi],
        [ur * vr - ui * vi, ur * vr + ui * vi],
    );
    let a1 = in_range(a1);
    let a3 = if locked { T::ZERO } else { in_range(a3) };
    // Which combination each singular value determines: v vanishes at the
    // first (pi/2 or 0) unless a Cardan sequence is odd.
    let combos = if euler || !odd {
        [Combination::Sum, Combination::Difference]
    } else {
        [Combination::Difference, Combination::Sum]
    };
    finish_lane(a1, a2, a3, h, mid, !euler, combos)
}

/// Decomposes a quaternion in `S` and `form` by the direct route, without
/// checking it: the zero quaternion and NaN components give NaN in a2
/// and the singularity distance (never a panic, never plausible angles).
///
/// ```
/// use nalgebra::UnitQuaternion;
/// use rotseq::interop::quaternion;
/// use rotseq::{Angles, Sequence, VectorIntrinsic, Zxy};
///
/// let q: UnitQuaternion<f64> = Zxy::compose_as(VectorIntrinsic, Angles::new(0.3, -0.2, 1.1));
/// let d = quaternion::decompose_unchecked::<Zxy, _, _, _>(VectorIntrinsic, &q);
/// assert!((d.angles.a3 - 1.1).abs() < 1e-15);
/// ```
#[inline]
pub fn decompose_unchecked<S: Sequence, F: FormSpec, T: Real, Q: QuaternionInput<T>>(
    form: F,
    q: &Q,
) -> Decomposition<T> {
    direct(S::AXES, form.form(), q.wxyz())
}

/// Decomposes a quaternion in `S` and `form` by the direct route, after
/// checking it as the matrix route does: a NaN or infinite component, or
/// the zero quaternion, is refused with the error
/// [`Sequence::decompose_with_tolerance`] gives on the quaternion's matrix
/// ([`RotationError::NonFinite`]).
///
/// A finite quaternion whose squared norm n has a finite 2 / n gives a
/// matrix orthonormal to a few eps (at most 16 eps: the test
/// `quaternion_matrix_deviation_is_small` in `tests/tests/quaternion.rs`),
/// so with a tolerance of at least 16 eps it is accepted without forming
/// the matrix. A tolerance below 16 eps is checked on the matrix, as
/// before. A finite, non-zero quaternion whose squared norm under- or
/// overflows is divided by its largest component first (the angles do not
/// depend on the norm): the matrix route refused the tiny ones as
/// non-finite and read the huge ones as the identity.
///
/// # Errors
/// [`RotationError::NonFinite`] for a non-finite component or the zero
/// quaternion; [`RotationError::NotOrthonormal`] only for a tolerance
/// below the matrix's rounding.
///
/// `inline(always)`: with a plain `#[inline]` LLVM kept it out of line
/// (as with `check_rotation`), which cost more time than the check.
#[inline(always)]
pub fn decompose_with_tolerance<S: Sequence, F: FormSpec, T: Real, Q: QuaternionInput<T>>(
    form: F,
    q: &Q,
    tolerance: T,
) -> Result<Decomposition<T>, RotationError> {
    checked(S::AXES, form.form(), q.wxyz(), tolerance)
}

/// [`decompose_with_tolerance`] for the axes and form as values.
#[inline(always)]
pub(crate) fn checked<T: Real>(
    axes: [Axis; 3],
    form: Form,
    c: [T; 4],
    tolerance: T,
) -> Result<Decomposition<T>, RotationError> {
    let [w, x, y, z] = c;
    let n = w * w + x * x + y * y + z * z;
    // `n` finite rules out non-finite components; `2 / n` finite a zero or
    // subnormal norm, where the matrix is NaN.
    let normal = n.is_finite() & ((T::ONE + T::ONE) / n).is_finite();
    let c = if normal & (tolerance >= T::from_f64(16.0) * T::EPSILON) {
        c
    } else {
        checked_slow(c, normal, tolerance)?
    };
    Ok(direct(axes, form, c))
}

/// The checked path's rare cases, out of line: a norm that is not normal
/// (rescaled when finite and not zero), or a tolerance below the matrix's
/// rounding. Returns the components to decompose.
#[cold]
#[inline(never)]
fn checked_slow<T: Real>(c: [T; 4], normal: bool, tolerance: T) -> Result<[T; 4], RotationError> {
    let big = c
        .iter()
        .fold(T::ZERO, |m, x| if x.abs() > m { x.abs() } else { m });
    let c = if normal || !big.is_finite() || big == T::ZERO {
        c
    } else {
        c.map(|x| x / big)
    };
    check::check_rotation(&super::quaternion_rows(c[0], c[1], c[2], c[3]), tolerance)?;
    Ok(c)
}

/// [`decompose_with_tolerance`] with [`Real::DEFAULT_TOLERANCE`].
///
/// # Errors
/// As [`decompose_with_tolerance`].
#[inline]
pub fn decompose<S: Sequence, F: FormSpec, T: Real, Q: QuaternionInput<T>>(
    form: F,
    q: &Q,
) -> Result<Decomposition<T>, RotationError> {
    decompose_with_tolerance::<S, F, T, Q>(form, q, T::DEFAULT_TOLERANCE)
}

/// The direct route for a run-time sequence: [`decompose_unchecked`] with
/// the axes of `kind`.
#[inline]
pub fn decompose_kind_unchecked<T: Real, Q: QuaternionInput<T>>(
    kind: crate::SequenceKind,
    form: Form,
    q: &Q,
) -> Decomposition<T> {
    direct(kind.axes(), form, q.wxyz())
}
