//! The [`Sequence`] trait that every generated sequence type implements,
//! and the run-time [`SequenceKind`](crate::SequenceKind)'s parsing.

use crate::check::{self, RotationError, RotationInput};
use crate::{Angles, Decomposition, Form, FormSpec, Formulas, Real, SequenceKind};
use core::fmt;
use core::str::FromStr;
use nalgebra::Matrix3;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

/// A rotation sequence with generated, specialised code for each of the
/// four forms. Implemented by the twelve built-in types ([`Xyz`](crate::Xyz)
/// ... [`Zyz`](crate::Zyz)) and by types that downstream crates define with
/// [`sequence!`](crate::sequence!). Never implement it by hand: the
/// functions are the output of the symbolic derivation.
///
/// Matrices are `[[T; 3]; 3]` in row-major order (`m[i][j]` is t_{i+1,j+1})
/// or nalgebra types; angles are radians, in order of application.
pub trait Sequence: Copy + Default + 'static {
    /// `"XYZ"` and so on.
    const NAME: &'static str;
    /// The axes in order of application.
    const AXES: [Axis; 3];
    /// The built-in sequence with the same axes.
    const KIND: SequenceKind;
    /// The names of a1, a2, a3 (`phi`, `theta`, `psi` unless the
    /// definition chose others).
    const ANGLE_NAMES: [&'static str; 3];
    /// The derived formulas, as text, LaTeX and Markdown.
    const FORMULAS: Formulas;

    /// Generated: frame, intrinsic compose.
    fn compose_frame_intrinsic<T: Real>(angles: Angles<T>) -> [[T; 3]; 3];
    /// Generated: frame, intrinsic decompose (unchecked).
    fn decompose_frame_intrinsic<T: Real>(m: &[[T; 3]; 3]) -> Decomposition<T>;
    /// Generated: frame, extrinsic compose.
    fn compose_frame_extrinsic<T: Real>(angles: Angles<T>) -> [[T; 3]; 3];
    /// Generated: frame, extrinsic decompose (unchecked).
    fn decompose_frame_extrinsic<T: Real>(m: &[[T; 3]; 3]) -> Decomposition<T>;
    /// Generated: vector, intrinsic compose.
    fn compose_vector_intrinsic<T: Real>(angles: Angles<T>) -> [[T; 3]; 3];
    /// Generated: vector, intrinsic decompose (unchecked).
    fn decompose_vector_intrinsic<T: Real>(m: &[[T; 3]; 3]) -> Decomposition<T>;
    /// Generated: vector, extrinsic compose.
    fn compose_vector_extrinsic<T: Real>(angles: Angles<T>) -> [[T; 3]; 3];
    /// Generated: vector, extrinsic decompose (unchecked).
    fn decompose_vector_extrinsic<T: Real>(m: &[[T; 3]; 3]) -> Decomposition<T>;

    /// The matrix of `angles` (radians) in `form`, row-major.
    #[inline]
    fn compose_rows<F: FormSpec, T: Real>(form: F, angles: Angles<T>) -> [[T; 3]; 3] {
        form.compose::<Self, T>(angles)
    }

    /// The matrix of `angles` (radians) in `form`, as nalgebra's `Matrix3`.
    #[inline]
    fn compose<F: FormSpec, T: Real>(form: F, angles: Angles<T>) -> Matrix3<T> {
        let r = Self::compose_rows(form, angles);
        Matrix3::from_fn(|i, j| r[i][j])
    }

    /// Decomposes `m` in `form` after checking that it is a rotation to
    /// within [`Real::DEFAULT_TOLERANCE`]: finite entries, `M M^T = I` and
    /// `det M = 1`. See [`check::check_rotation`] for what each error means.
    ///
    /// ```
    /// use rotseq::{Angles, Lock, Sequence, VectorIntrinsic, Xyz, RotationError};
    /// use std::f64::consts::FRAC_PI_2;
    ///
    /// // At gimbal lock only a1 + a3 is determined: a3 is set to 0.
    /// let m = Xyz::compose(VectorIntrinsic, Angles::new(0.5, FRAC_PI_2, 0.25));
    /// let d = Xyz::decompose(VectorIntrinsic, &m)?;
    /// assert!(matches!(d.lock, Lock::Locked { .. }));
    /// assert_eq!(d.angles.a3, 0.0);
    /// let back = Xyz::compose(VectorIntrinsic, d.angles);
    /// assert!((back - m).abs().max() < 1e-15);
    ///
    /// // A reflection is refused.
    /// let e = Xyz::decompose(VectorIntrinsic, &(-m)).unwrap_err();
    /// assert!(matches!(e, RotationError::Reflection { .. }));
    /// # Ok::<(), RotationError>(())
    /// ```
    #[inline]
    fn decompose<F: FormSpec, T: Real, M: RotationInput<T>>(
        form: F,
        m: &M,
    ) -> Result<Decomposition<T>, RotationError> {
        Self::decompose_with_tolerance(form, m, T::DEFAULT_TOLERANCE)
    }

    /// [`Sequence::decompose`] with a tolerance of your choice.
    #[inline]
    fn decompose_with_tolerance<F: FormSpec, T: Real, M: RotationInput<T>>(
        form: F,
        m: &M,
        tolerance: T,
    ) -> Result<Decomposition<T>, RotationError> {
        let rows = m.to_rows();
        check::check_rotation(&rows, tolerance)?;
        Ok(form.decompose::<Self, T>(&rows))
    }

    /// Decomposes without checking: the fast path for callers who know
    /// their input is a rotation. For finite input the angles are finite
    /// (atan2 over sqrt, never asin/acos), whatever the matrix; for a
    /// matrix that is not a rotation they are the angles the formulas of
    /// [`Sequence::FORMULAS`] give, which rebuild some rotation, not `m`.
    /// A NaN or infinite entry that a formula reads gives NaN angles (one
    /// it does not read leaves them finite): use [`Sequence::decompose`]
    /// for input you do not control.
    ///
    /// ```
    /// use rotseq::{FrameIntrinsic, Sequence, Zyz};
    /// let garbage = [[3.0, -1.0, 0.5], [0.0, 0.0, 0.0], [1e300, 2.0, -7.0]];
    /// let d = Zyz::decompose_unchecked(FrameIntrinsic, &garbage);
    /// assert!(d.angles.to_array().iter().all(|a: &f64| a.is_finite()));
    /// ```
    #[inline]
    fn decompose_unchecked<F: FormSpec, T: Real, M: RotationInput<T>>(
        form: F,
        m: &M,
    ) -> Decomposition<T> {
        form.decompose::<Self, T>(&m.to_rows())
    }

    /// [`Sequence::decompose_unchecked`] on a row-major array.
    #[inline]
    fn decompose_rows_unchecked<F: FormSpec, T: Real>(
        form: F,
        m: &[[T; 3]; 3],
    ) -> Decomposition<T> {
        form.decompose::<Self, T>(m)
    }

    /// The text formulas of one form (the 14-line contract of `rotseq
    /// formula`).
    fn formula_text(form: Form) -> &'static str {
        Self::FORMULAS.text[form.index()]
    }
}

/// A string that names no sequence.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseSequenceError {
    input: String,
    reason: &'static str,
}

impl fmt::Display for ParseSequenceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "`{}` is not a sequence: {}; expected three axes like `ZXY` or `YXY`; neighbouring axes must differ",
            self.input, self.reason
        )
    }
}

impl std::error::Error for ParseSequenceError {}

impl FromStr for SequenceKind {
    type Err = ParseSequenceError;

    /// Three axis letters, any case: `"ZXY"`, `"yxy"`.
    fn from_str(s: &str) -> Result<SequenceKind, ParseSequenceError> {
        let err = |reason| ParseSequenceError {
            input: s.to_string(),
            reason,
        };
        let up = s.to_ascii_uppercase();
        if up.chars().any(|c| !matches!(c, 'X' | 'Y' | 'Z')) {
            return Err(err("axes are X, Y and Z"));
        }
        if up.len() != 3 {
            return Err(err("a sequence has exactly three axes"));
        }
        let b = up.as_bytes();
        if b[0] == b[1] || b[1] == b[2] {
            return Err(err(
                "an axis follows itself, which is one rotation, not two",
            ));
        }
        SequenceKind::ALL
            .into_iter()
            .find(|k| k.name() == up)
            .ok_or_else(|| err("unknown sequence"))
    }
}

impl fmt::Display for SequenceKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl SequenceKind {
    /// Whether the first axis is repeated (proper Euler) rather than three
    /// different axes (Cardan).
    pub const fn is_euler(self) -> bool {
        let a = self.axes();
        a[0] as u8 == a[2] as u8
    }

    /// The matrix of `angles` in `form` as nalgebra's `Matrix3`.
    pub fn compose<F: FormSpec, T: Real>(self, form: F, angles: Angles<T>) -> Matrix3<T> {
        let r = self.compose_rows(form, angles);
        Matrix3::from_fn(|i, j| r[i][j])
    }

    /// Checked decomposition, as [`Sequence::decompose`].
    pub fn decompose<F: FormSpec, T: Real, M: RotationInput<T>>(
        self,
        form: F,
        m: &M,
    ) -> Result<Decomposition<T>, RotationError> {
        self.decompose_with_tolerance(form, m, T::DEFAULT_TOLERANCE)
    }

    /// Checked decomposition with a tolerance of your choice.
    pub fn decompose_with_tolerance<F: FormSpec, T: Real, M: RotationInput<T>>(
        self,
        form: F,
        m: &M,
        tolerance: T,
    ) -> Result<Decomposition<T>, RotationError> {
        let rows = m.to_rows();
        check::check_rotation(&rows, tolerance)?;
        Ok(self.decompose_rows_unchecked(form, &rows))
    }

    /// Unchecked decomposition, as [`Sequence::decompose_unchecked`].
    pub fn decompose_unchecked<F: FormSpec, T: Real, M: RotationInput<T>>(
        self,
        form: F,
        m: &M,
    ) -> Decomposition<T> {
        self.decompose_rows_unchecked(form, &m.to_rows())
    }
}
