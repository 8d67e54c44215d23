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
/// does not wait for it: the one branch is predicted). It accepts only
/// what the ordered checks accept: the largest of the six distinct entries
/// of |M M^T - I| (the symmetric M M^T) against the tolerance, with one
/// compare, and the sign of the determinant. A finite trace of M M^T (a
/// sum of squares) means finite entries, and so a finite maximum; a
/// non-finite trace makes the maximum NaN (trace - trace), which no
/// tolerance accepts. Everything else takes the ordered, out-of-line path,
/// whose answer is returned as it is: the first problem named as before,
/// or `Ok` where only the fast test was too strict (a trace that overflows
/// under an infinite tolerance).
///
/// `inline(always)`: with a plain `#[inline]` LLVM kept it out of line
/// (callgrind: about 105 instructions a call, plus the call and the
/// `Result` through memory).
#[inline(always)]
pub fn check_rotation<T: Real>(m: &[[T; 3]; 3], tolerance: T) -> Result<(), RotationError> {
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
    if (deviation <= tolerance) & positive {
        Ok(())
    } else {
        refusal(*m, tolerance)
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
