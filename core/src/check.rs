//! Input: the matrix types accepted, the rotation check of the checked
//! entry points, and projection of a measured matrix onto the nearest
//! rotation.

use crate::Real;
use core::fmt;
use nalgebra::{Matrix3, Rotation3};

/// Something a 3x3 rotation can be read from, as row-major rows.
pub trait RotationInput<T> {
    /// The rows: `rows()[i][j]` is t_{i+1,j+1}.
    fn to_rows(&self) -> [[T; 3]; 3];

    /// `Some([w, x, y, z])` for a quaternion, which the scalar
    /// decompositions then read by the direct route
    /// ([`crate::interop::quaternion`]); `None`, the default, for a matrix.
    /// A constant per type, so the test folds away.
    #[inline(always)]
    fn quaternion_wxyz(&self) -> Option<[T; 4]> {
        None
    }
}

impl<T: Copy> RotationInput<T> for [[T; 3]; 3] {
    fn to_rows(&self) -> [[T; 3]; 3] {
        *self
    }
}

impl<T: Real> RotationInput<T> for Matrix3<T> {
    fn to_rows(&self) -> [[T; 3]; 3] {
        core::array::from_fn(|i| core::array::from_fn(|j| self[(i, j)]))
    }
}

impl<T: Real> RotationInput<T> for Rotation3<T> {
    fn to_rows(&self) -> [[T; 3]; 3] {
        self.matrix().to_rows()
    }
}

/// Why a matrix was refused by a checked entry point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotationError {
    /// An entry is NaN or infinite (zero-based row and column).
    NonFinite {
        /// Row of the first such entry.
        row: usize,
        /// Column of the first such entry.
        col: usize,
    },
    /// The determinant is negative: a reflection (or a rotation times one),
    /// not a rotation.
    Reflection {
        /// The determinant.
        determinant: f64,
    },
    /// Rows are not orthonormal to within the tolerance (a scaled, sheared
    /// or otherwise deformed matrix).
    NotOrthonormal {
        /// The largest entry of |M M^T - I|.
        deviation: f64,
        /// The tolerance it was checked against.
        tolerance: f64,
    },
}

impl fmt::Display for RotationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RotationError::NonFinite { row, col } => write!(
                f,
                "not a rotation: entry t{}{} is NaN or infinite",
                row + 1,
                col + 1
            ),
            RotationError::Reflection { determinant } => write!(
                f,
                "not a rotation: the determinant is {determinant} (negative: a reflection)"
            ),
            RotationError::NotOrthonormal {
                deviation,
                tolerance,
            } => write!(
                f,
                "not a rotation: rows are orthonormal only to {deviation:.3e} (largest entry of |M M^T - I|), tolerance {tolerance:.1e}; project it with rotseq::nearest_rotation if it is a measured rotation"
            ),
        }
    }
}

impl std::error::Error for RotationError {}

#[inline(always)]
fn det<T: Real>(m: &[[T; 3]; 3]) -> T {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The largest entry of |M M^T - I|: 0 for an exact rotation or reflection.
pub fn orthonormality_deviation<T: Real>(m: &[[T; 3]; 3]) -> T {
    let mut worst = T::ZERO;
    for i in 0..3 {
        for j in 0..3 {
            let dot = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
            let want = if i == j { T::ONE } else { T::ZERO };
            let d = (dot - want).abs();
            if d > worst {
                worst = d;
            }
        }
    }
    worst
}

/// Checks that `m` is a rotation: every entry finite, the determinant
/// positive, and `M M^T = I` to within `tolerance` in every entry (which
/// also bounds |det M - 1| by about 1.5 tolerance).
///
/// The accepting path is straight-line and inlined into the checked
/// decompositions, where it overlaps with the decomposition itself (which
/// does not wait for it: the one branch is predicted). Everything it does
/// not accept takes the ordered, out-of-line path, whose answer is
/// returned as it is: the first problem named, or `Ok` where only the fast
/// test was too strict. The accepting test is, for f64 on x86-64, an SSE2
/// certificate (rows 0 and 1 orthonormal, row 2 their cross product, to
/// within an eighth of the tolerance, for tolerances from 2^-44 to 1/16;
/// about 40% fewer instructions than the entries of M M^T and the
/// determinant), else those entries and the determinant themselves; the
/// proofs that neither accepts what the ordered checks refuse are at
/// `accepted_f64` and `accepted_generic` in `core/src/check.rs`.
///
/// `inline(always)`: with a plain `#[inline]` LLVM kept it out of line
/// (callgrind: about 105 instructions a call, plus the call and the
/// `Result` through memory).
#[inline(always)]
pub fn check_rotation<T: Real>(m: &[[T; 3]; 3], tolerance: T) -> Result<(), RotationError> {
    if T::rotation_accepted(m, tolerance) {
        Ok(())
    } else {
        refusal(*m, tolerance)
    }
}

/// The accepting test for f32, and for f64 off x86-64: the largest of the
/// six distinct entries of |M M^T - I| (the symmetric M M^T) against the
/// tolerance, with one compare, and the sign of the determinant. A finite
/// trace of M M^T (a sum of squares) means finite entries, and so a finite
/// maximum; a non-finite trace makes the maximum NaN (trace - trace), which
/// no tolerance accepts. The dots and the determinant are the ones
/// [`refusal`] computes, so what this accepts, it accepts too.
#[inline(always)]
pub(crate) fn accepted_generic<T: Real>(m: &[[T; 3]; 3], tolerance: T) -> bool {
    let dot = |i: usize, j: usize| m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
    // Comparisons, not `max`: every operand is finite or the sum below is
    // NaN anyway, so `max`'s NaN handling would be wasted instructions.
    let max = |a: T, b: T| if a > b { a } else { b };
    let (d0, d1, d2) = (dot(0, 0), dot(1, 1), dot(2, 2));
    let (o01, o02, o12) = (dot(0, 1), dot(0, 2), dot(1, 2));
    let diagonal = max(
        max((d0 - T::ONE).abs(), (d1 - T::ONE).abs()),
        (d2 - T::ONE).abs(),
    );
    let off = max(max(o01.abs(), o02.abs()), o12.abs());
    let trace = d0 + d1 + d2;
    // + 0 where the trace is finite (exact: the maximum is >= 0), NaN where
    // it is not; `<=` is false for NaN.
    #[allow(clippy::eq_op)]
    let deviation = max(diagonal, off) + (trace - trace);
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let positive = !(det(m) < T::ZERO);
    (deviation <= tolerance) & positive
}

/// The accepting test for f64: on x86-64 in SSE2 (part of the baseline
/// target, so no run-time detection), elsewhere [`accepted_generic`].
///
/// Not M M^T and det M (27 products, and the shuffles and copies pairs of
/// lanes need: no faster than [`accepted_generic`]), but a certificate with
/// 15 products: rows 0 and 1 orthonormal, and row 2 equal to their cross
/// product c = r0 x r1. With the tolerance t in [2^-44, 1/16] (else the
/// limit is NaN, nothing passes and [`refusal`] answers), accepted iff,
/// in floating point,
/// |d0 - 1|^2 + |r2_0 - c_0|^2 + |e8 - c_2|^2 <= (t/8)^2 and
/// |d1 - 1|^2 + |r2_1 - c_1|^2 + |o01|^2 <= (t/8)^2, the lanes of three
/// SSE2 pairs: (d0 - 1, d1 - 1), (e6 - c0, e7 - c1), (e8 - c2, o01).
///
/// Why that never accepts what [`refusal`] refuses (u = 2^-53; the steps
/// use only t >= 512u and t <= 1/16, so the batch lanes' version,
/// `certificate` in `core/src/batch/checked.rs`, reuses them for f32 with
/// u = 2^-24 and t in [2^-15, 1/16]):
/// * a NaN or infinity anywhere makes a lane's sum NaN or infinite, which
///   `<=` refuses: an entry of row 0 or 1 enters c0 or c1 (e0, e3 in c1;
///   e1, e4 in c0; e2, e5 in both), and a non-finite operand makes its
///   product and difference non-finite (inf * 0 is NaN); e6, e7 and e8
///   are in a lane themselves. So accepted means every entry finite.
/// * Each of the six values is then within t/8 (1 + 2u) in magnitude (a
///   sum of squares within (t/8)^2 bounds each). With rounding (each at
///   most a few u, against t >= 2^-44 = 512u), in exact arithmetic:
///   |d0 - 1|, |d1 - 1|, |o01| <= a = t/8 + 4u, and delta = r2 - c has
///   |delta_k| <= b = t/8 + 6u.
/// * |c|^2 = d0 d1 - o01^2 (Lagrange) lies in [1 - 2a, (1 + a)^2], and
///   d2 = |c + delta|^2, so |d2 - 1| is at most
///   2a + a^2 + 2 sqrt(3) b (1 + a) + 3 b^2 <= 0.7 t + 30u (t <= 1/16).
///   o02 = r0 . r2 = r0 . delta (as r0 . c = 0), so |o02| is at most
///   sqrt(3 (1 + a)) b <= 0.22 t + 12u, and o12 alike. The dots as
///   [`refusal`] computes them differ by at most 4u more: all six are
///   <= t, as 34u <= 0.3 t for t >= 2^-44.
/// * det M = r2 . c = |c|^2 + delta . c >= 1 - 2a - a^2 - sqrt(3) b (1 + a)
///   > 0.96, and [`det`]'s rounding is below 100u: not a reflection.
///
/// Stricter than the ordered checks (answered exactly by [`refusal`]):
/// deviations between about t/8 and t, tolerances outside [2^-44, 1/16].
/// Measured (callgrind, `profile checked ZXY`): 67 instructions a check,
/// was 109 with the generic test.
#[inline(always)]
pub(crate) fn accepted_f64(m: &[[f64; 3]; 3], tolerance: f64) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        sse2::accepted(m, tolerance)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        accepted_generic(m, tolerance)
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) mod sse2 {
    use core::arch::x86_64::*;

    /// The tolerances the SSE2 test is proven for (see
    /// [`super::accepted_f64`]): 2^-44 (about 5.7e-14) to 1/16.
    pub(crate) const RANGE: (f64, f64) = (1.0 / 17_592_186_044_416.0, 0.0625);

    /// [`super::accepted_f64`] in SSE2.
    #[inline(always)]
    pub(super) fn accepted(m: &[[f64; 3]; 3], tolerance: f64) -> bool {
        // Outside the proven range (or NaN) the limit is NaN, which no
        // value passes, so that the ordered checks answer.
        let limit = if (tolerance >= RANGE.0) & (tolerance <= RANGE.1) {
            tolerance * 0.125
        } else {
            f64::NAN
        };
        let p = m.as_flattened().as_ptr();
        // SAFETY: SSE2 is part of the x86-64 baseline; every load reads
        // within the nine entries. Pairs at even offsets only: the
        // caller's copy of the rows may be on the stack, stored in pairs,
        // and a load across two stores misses store forwarding.
        unsafe {
            let a = _mm_loadu_pd(p); // (e0, e1)
            let b = _mm_loadu_pd(p.add(2)); // (e2, e3)
            let c = _mm_loadu_pd(p.add(4)); // (e4, e5)
            let d = _mm_loadu_pd(p.add(6)); // (e6, e7)
            let e8 = _mm_load_sd(p.add(8)); // (e8, 0)
            let x = _mm_shuffle_pd::<0b10>(a, b); // (e0, e3)
            let y = _mm_shuffle_pd::<0b01>(a, c); // (e1, e4)
            let z = _mm_shuffle_pd::<0b10>(b, c); // (e2, e5)
            // (d0, d1), summed as `orthonormality_deviation` sums them
            let v1 = _mm_add_pd(
                _mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y)),
                _mm_mul_pd(z, z),
            );
            // (c0, c1) of c = row 0 x row 1: (e1 e5 - e2 e4, e2 e3 - e0 e5)
            let c01 = _mm_sub_pd(
                _mm_mul_pd(_mm_shuffle_pd::<0b01>(a, b), _mm_shuffle_pd::<0b11>(c, b)),
                _mm_mul_pd(_mm_unpacklo_pd(b, a), c),
            );
            // (e6 - c0, e7 - c1)
            let r01 = _mm_sub_pd(d, c01);
            let g = _mm_shuffle_pd::<0b01>(b, c); // (e3, e4)
            let pp = _mm_mul_pd(x, _mm_shuffle_pd::<0b01>(y, y)); // (e0 e4, e3 e1)
            let qq = _mm_mul_pd(a, g); // (e0 e3, e1 e4)
            // (e1 e3 - e0 e4, e0 e3 + e1 e4) = (-c2, first two terms of o01)
            let v = _mm_add_pd(
                _mm_unpackhi_pd(pp, qq),
                _mm_xor_pd(_mm_unpacklo_pd(pp, qq), _mm_setr_pd(-0.0, 0.0)),
            );
            // (e8 - c2, o01): + (e8 1, e2 e5)
            let w = _mm_add_pd(
                v,
                _mm_mul_pd(
                    _mm_unpacklo_pd(e8, b),
                    _mm_shuffle_pd::<0b10>(_mm_set1_pd(1.0), c),
                ),
            );
            // The sum of the three squares in each lane against limit^2:
            // false (a set sign bit after the compare) for NaN and for
            // infinity, which limit^2 (finite, or NaN) never passes.
            let sq = |v: __m128d| _mm_mul_pd(v, v);
            let u = _mm_sub_pd(v1, _mm_set1_pd(1.0));
            let sum = _mm_add_pd(_mm_add_pd(sq(u), sq(r01)), sq(w));
            let bad = _mm_cmpnle_pd(sum, _mm_set1_pd(limit * limit));
            _mm_movemask_pd(bad) == 0
        }
    }
}

/// Why `m` is refused, in the order the checks are documented: a
/// non-finite entry (the first, row by row), a reflection, then the
/// deviation. Reached only when [`check_rotation`]'s accepting test fails;
/// `m` by value, so that the hot path keeps the caller's matrix where it
/// is (by reference, the copy `to_rows` makes had to be stored for it).
#[cold]
#[inline(never)]
fn refusal<T: Real>(m: [[T; 3]; 3], tolerance: T) -> Result<(), RotationError> {
    for (row, r) in m.iter().enumerate() {
        for (col, x) in r.iter().enumerate() {
            if !x.is_finite() {
                return Err(RotationError::NonFinite { row, col });
            }
        }
    }
    let d = det(&m);
    if d < T::ZERO {
        return Err(RotationError::Reflection {
            determinant: d.to_f64(),
        });
    }
    let dev = orthonormality_deviation(&m);
    // `!(dev <= tol)` also refuses a NaN deviation from overflowing squares.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let refused = !(dev <= tolerance);
    if refused {
        return Err(RotationError::NotOrthonormal {
            deviation: dev.to_f64(),
            tolerance: tolerance.to_f64(),
        });
    }
    Ok(())
}

/// The rotation nearest to `m` in the Frobenius norm (the orthogonal factor
/// of the polar decomposition, from nalgebra's SVD: R = U V^T, with the sign
/// of the smallest singular direction flipped when det(U V^T) < 0), for
/// measured matrices that are only nearly orthonormal.
///
/// Errors for non-finite entries, and for a matrix of rank below 2 (the
/// nearest rotation is then not unique), reported as `NotOrthonormal`.
///
/// ```
/// use nalgebra::Matrix3;
/// use rotseq::{FrameIntrinsic, Sequence, Zxy, nearest_rotation};
///
/// // A measured rotation, orthonormal only to about 1e-3.
/// let measured = Matrix3::new(0.999, 0.001, 0.0, -0.002, 1.0, 0.001, 0.0, 0.0, 1.001);
/// assert!(Zxy::decompose(FrameIntrinsic, &measured).is_err());
/// let r = nearest_rotation(&measured).unwrap();
/// let d = Zxy::decompose(FrameIntrinsic, &r).unwrap();
/// assert!(d.angles.a1.abs() < 1e-2);
/// ```
pub fn nearest_rotation(m: &Matrix3<f64>) -> Result<Rotation3<f64>, RotationError> {
    for i in 0..3 {
        for j in 0..3 {
            if !m[(i, j)].is_finite() {
                return Err(RotationError::NonFinite { row: i, col: j });
            }
        }
    }
    let svd = m.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Err(RotationError::NotOrthonormal {
            deviation: f64::INFINITY,
            tolerance: 0.0,
        });
    };
    let s = svd.singular_values;
    // Singular values come sorted in no guaranteed order: find the smallest.
    let (k, _) =
        s.iter().enumerate().fold(
            (0, f64::INFINITY),
            |acc, (i, &x)| {
                if x < acc.1 { (i, x) } else { acc }
            },
        );
    let mut sorted: Vec<f64> = s.iter().copied().collect();
    sorted.sort_by(f64::total_cmp);
    if sorted[1] <= f64::EPSILON * sorted[2] {
        return Err(RotationError::NotOrthonormal {
            deviation: orthonormality_deviation(&m.to_rows()),
            tolerance: 0.0,
        });
    }
    let mut d = Matrix3::identity();
    if (u * v_t).determinant() < 0.0 {
        d[(k, k)] = -1.0;
    }
    Ok(Rotation3::from_matrix_unchecked(u * d * v_t))
}
