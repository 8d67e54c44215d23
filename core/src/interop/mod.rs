//! Other libraries' conventions and types: which (sequence, form) their
//! Euler-angle calls mean, and their rotations as input and output.
//!
//! The map of conventions, each row tested against the library it names,
//! is on the [crate root page](crate#other-libraries-conventions) and in
//! `docs/CONVENTIONS.md`.
//!
//! Quaternions have two routes, measured against each other in
//! `benches/examples/quaternion_route.rs`. The direct route,
//! [`quaternion`], reads the angles from the quaternion's components (one
//! atan2 each of products of them, after Bernardes & Viollet 2022, the
//! method SciPy uses since 1.11), with the same lock policy: 0.83x the
//! time of the matrix route in f64 (0.68x checked, 0.74x in f32), inside
//! the same 4 eps accuracy guarantee (the figures are in [`quaternion`]'s
//! documentation).
//! It is the default for quaternion input: `Sequence::decompose(form, &q)`
//! and `decompose_unchecked` of a quaternion type take it (through
//! [`RotationInput::quaternion_wxyz`]), as does
//! [`quaternion::decompose`]`::<Zxy, _, _, _>(form, &q)`. The matrix route,
//! the quaternion's rotation matrix ([`quaternion_rows`], the vector
//! rotation it applies, `q v q*`) decomposed by the generated formulas, is
//! what the batch path (`decompose_batch_of`, SIMD) still takes.

#[cfg(feature = "glam")]
mod glam_types;
#[cfg(feature = "mint")]
mod mint_types;
pub mod quaternion;

#[cfg(feature = "glam")]
pub use glam_types::{glam, to_glam};
pub use quaternion::QuaternionInput;

use crate::check::RotationInput;
use crate::sequence::parse_letters;
use crate::{Form, ParseSequenceError, Real, SequenceKind};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion};

/// The (sequence, form) of a SciPy sequence string, as
/// `Rotation.from_euler(seq, angles)` and `Rotation.as_euler(seq)` read it:
/// upper case (`"ZXY"`) is intrinsic, lower case (`"zxy"`) extrinsic, and
/// SciPy's matrices rotate vectors, so the form is
/// [`Form::VectorIntrinsic`] or [`Form::VectorExtrinsic`]. Mixed case is an
/// error, as in SciPy. Hyphens (`"Z-X-Y"`) and surrounding spaces are
/// accepted.
///
/// ```
/// use rotseq::{Form, SequenceKind, scipy};
///
/// // Rotation.from_euler("zxy", [0.3, -0.2, 1.1]).as_matrix()
/// let (seq, form) = scipy("zxy")?;
/// assert_eq!((seq, form), (SequenceKind::Zxy, Form::VectorExtrinsic));
/// let m = seq.compose(form, rotseq::Angles::new(0.3, -0.2, 1.1));
/// let d = seq.decompose(form, &m).unwrap();
/// assert!((d.angles.a3 - 1.1f64).abs() < 1e-15);
/// assert!(scipy("zXy").is_err());
/// # Ok::<(), rotseq::ParseSequenceError>(())
/// ```
///
/// # Errors
/// [`ParseSequenceError`] for a string that is not three axes with
/// different neighbours, or that mixes upper and lower case.
pub fn scipy(seq: &str) -> Result<(SequenceKind, Form), ParseSequenceError> {
    let (axes, upper) = parse_letters(seq)?;
    let form = match upper {
        [true, true, true] => Form::VectorIntrinsic,
        [false, false, false] => Form::VectorExtrinsic,
        _ => {
            return Err(ParseSequenceError::new(
                seq,
                "it mixes upper case (SciPy: intrinsic) and lower case (extrinsic)",
            ));
        }
    };
    let kind = SequenceKind::from_axes(axes)
        .ok_or_else(|| ParseSequenceError::new(seq, "not one of the twelve sequences"))?;
    Ok((kind, form))
}

/// The SciPy sequence string of a vector form (`"ZXY"` for vector
/// intrinsic, `"zxy"` for vector extrinsic); `None` for the frame forms,
/// which SciPy has no string for: their matrix is the transpose, so use
/// `Rotation.from_matrix(t).inv().as_euler(...)` with the string of
/// [`Form::transposed`].
pub fn to_scipy(kind: SequenceKind, form: Form) -> Option<String> {
    match form {
        Form::VectorIntrinsic => Some(kind.name().to_string()),
        Form::VectorExtrinsic => Some(kind.name().to_ascii_lowercase()),
        Form::FrameIntrinsic | Form::FrameExtrinsic => None,
    }
}

/// The matrix of the quaternion w + xi + yj + zk, row-major: the rotation it
/// applies to vectors (`q v q*`, as nalgebra, glam and SciPy read it),
/// divided by |q|^2 so that a quaternion rounded off the unit sphere still
/// gives a rotation. q and -q give the same matrix. The zero quaternion
/// gives NaN entries, which the checked entry points refuse.
#[inline]
pub fn quaternion_rows<T: Real>(w: T, x: T, y: T, z: T) -> [[T; 3]; 3] {
    let n = w * w + x * x + y * y + z * z;
    let s = (T::ONE + T::ONE) / n;
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    let (xx, xy, xz) = (x * xs, x * ys, x * zs);
    let (yy, yz, zz) = (y * ys, y * zs, z * zs);
    [
        [T::ONE - (yy + zz), xy - wz, xz + wy],
        [xy + wz, T::ONE - (xx + zz), yz - wx],
        [xz - wy, yz + wx, T::ONE - (xx + yy)],
    ]
}

#[cfg(any(feature = "glam", feature = "mint"))]
pub(crate) fn transpose<T: Copy>(m: &[[T; 3]; 3]) -> [[T; 3]; 3] {
    core::array::from_fn(|i| core::array::from_fn(|j| m[j][i]))
}

impl<T: Real> RotationInput<T> for UnitQuaternion<T> {
    /// The vector rotation of the quaternion ([`quaternion_rows`]).
    fn to_rows(&self) -> [[T; 3]; 3] {
        let c = &self.as_ref().coords;
        quaternion_rows(c[3], c[0], c[1], c[2])
    }
    /// Read by the direct route ([`quaternion`]).
    #[inline(always)]
    fn quaternion_wxyz(&self) -> Option<[T; 4]> {
        Some(QuaternionInput::wxyz(self))
    }
}

impl<T: Real> RotationInput<T> for Quaternion<T> {
    /// The vector rotation of the quaternion, normalised
    /// ([`quaternion_rows`]).
    fn to_rows(&self) -> [[T; 3]; 3] {
        let c = &self.coords;
        quaternion_rows(c[3], c[0], c[1], c[2])
    }
    /// Read by the direct route ([`quaternion`]).
    #[inline(always)]
    fn quaternion_wxyz(&self) -> Option<[T; 4]> {
        Some(QuaternionInput::wxyz(self))
    }
}

impl<T: Real> QuaternionInput<T> for UnitQuaternion<T> {
    fn wxyz(&self) -> [T; 4] {
        let c = &self.as_ref().coords;
        [c[3], c[0], c[1], c[2]]
    }
}

impl<T: Real> QuaternionInput<T> for Quaternion<T> {
    fn wxyz(&self) -> [T; 4] {
        let c = &self.coords;
        [c[3], c[0], c[1], c[2]]
    }
}

/// A rotation type that a composed matrix can be returned as: see
/// [`Sequence::compose_as`](crate::Sequence::compose_as).
pub trait RotationOutput<T>: Sized {
    /// From the row-major rows of a rotation matrix (`rows[i][j]` is
    /// t_{i+1,j+1}).
    fn from_rows(rows: [[T; 3]; 3]) -> Self;
}

impl<T: Copy> RotationOutput<T> for [[T; 3]; 3] {
    fn from_rows(rows: [[T; 3]; 3]) -> Self {
        rows
    }
}

impl<T: Real> RotationOutput<T> for Matrix3<T> {
    fn from_rows(rows: [[T; 3]; 3]) -> Self {
        Matrix3::from_fn(|i, j| rows[i][j])
    }
}

impl<T: Real> RotationOutput<T> for Rotation3<T> {
    /// The composed matrix, which is a rotation to rounding.
    fn from_rows(rows: [[T; 3]; 3]) -> Self {
        Rotation3::from_matrix_unchecked(Matrix3::from_fn(|i, j| rows[i][j]))
    }
}

macro_rules! quaternion_output {
    ($t:ty) => {
        impl RotationOutput<$t> for UnitQuaternion<$t> {
            /// The quaternion of the vector rotation the rows apply (sign
            /// as nalgebra's `from_rotation_matrix` chooses it).
            fn from_rows(rows: [[$t; 3]; 3]) -> Self {
                UnitQuaternion::from_rotation_matrix(
                    &<Rotation3<$t> as RotationOutput<$t>>::from_rows(rows),
                )
            }
        }
    };
}
quaternion_output!(f32);
quaternion_output!(f64);
