//! The [`Sequence`] trait that every generated sequence type implements,
//! and the run-time [`SequenceKind`]'s parsing.

use crate::check::{self, RotationError, RotationInput};
use crate::{
    AngleRates, Angles, AngularAcceleration, AngularVelocity, Decomposition, Form, FormSpec,
    Formulas, RatesError, Real, SequenceKind,
};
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

    /// Generated: frame, intrinsic angular velocity from angles and their rates.
    fn angular_velocity_frame_intrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T>;
    /// Generated: frame, intrinsic angle rates from the moving-frame angular velocity.
    fn angle_rates_from_moving_frame_intrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: frame, intrinsic angle rates from the fixed-frame angular velocity.
    fn angle_rates_from_fixed_frame_intrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: frame, intrinsic angular acceleration.
    fn angular_acceleration_frame_intrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T>;
    /// Generated: frame, extrinsic angular velocity from angles and their rates.
    fn angular_velocity_frame_extrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T>;
    /// Generated: frame, extrinsic angle rates from the moving-frame angular velocity.
    fn angle_rates_from_moving_frame_extrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: frame, extrinsic angle rates from the fixed-frame angular velocity.
    fn angle_rates_from_fixed_frame_extrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: frame, extrinsic angular acceleration.
    fn angular_acceleration_frame_extrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T>;
    /// Generated: vector, intrinsic angular velocity from angles and their rates.
    fn angular_velocity_vector_intrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T>;
    /// Generated: vector, intrinsic angle rates from the moving-frame angular velocity.
    fn angle_rates_from_moving_vector_intrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: vector, intrinsic angle rates from the fixed-frame angular velocity.
    fn angle_rates_from_fixed_vector_intrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: vector, intrinsic angular acceleration.
    fn angular_acceleration_vector_intrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T>;
    /// Generated: vector, extrinsic angular velocity from angles and their rates.
    fn angular_velocity_vector_extrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T>;
    /// Generated: vector, extrinsic angle rates from the moving-frame angular velocity.
    fn angle_rates_from_moving_vector_extrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: vector, extrinsic angle rates from the fixed-frame angular velocity.
    fn angle_rates_from_fixed_vector_extrinsic<T: Real>(
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// Generated: vector, extrinsic angular acceleration.
    fn angular_acceleration_vector_extrinsic<T: Real>(
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T>;

    /// The angular velocity in moving and fixed coordinates of a motion
    /// with these `angles` changing at these `rates` (rad/s), in `form`:
    /// w = E (da1, da2, da3), with E derived per form (see the type's
    /// documentation and [`crate::rates`]).
    #[inline]
    fn angular_velocity<F: FormSpec, T: Real>(
        form: F,
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T> {
        form.angular_velocity::<Self, T>(angles, rates)
    }

    /// The angle rates E_m^-1 w_m from the angular velocity in moving
    /// coordinates (the kinematic differential equation), with the
    /// distance to the singularity; an error at gimbal lock or for
    /// non-finite input, never inf or NaN.
    #[inline]
    fn angle_rates_from_moving<F: FormSpec, T: Real>(
        form: F,
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError> {
        form.angle_rates_from_moving::<Self, T>(angles, omega)
    }

    /// The angle rates E_f^-1 w_f from the angular velocity in fixed
    /// coordinates, as [`Sequence::angle_rates_from_moving`].
    #[inline]
    fn angle_rates_from_fixed<F: FormSpec, T: Real>(
        form: F,
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError> {
        form.angle_rates_from_fixed::<Self, T>(angles, omega)
    }

    /// The angular acceleration in both frames from the angles, their
    /// rates and their second derivatives `accels`: alpha = E (dda) + dE (da).
    #[inline]
    fn angular_acceleration<F: FormSpec, T: Real>(
        form: F,
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T> {
        form.angular_acceleration::<Self, T>(angles, rates, accels)
    }

    /// The text rate formulas of one form (the `rotseq formula --rates`
    /// contract).
    fn rates_text(form: Form) -> &'static str {
        Self::FORMULAS.rates_text[form.index()]
    }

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

    /// The matrix of `angles` (radians) in `form` as any
    /// [`RotationOutput`](crate::RotationOutput): `[[T; 3]; 3]`,
    /// nalgebra's `Matrix3`, `Rotation3` and `UnitQuaternion`, glam's and
    /// mint's types under their features. A quaternion is that of the
    /// matrix read as a vector rotation: for the vector forms the rotation
    /// SciPy, glam and nalgebra build from the same angles.
    ///
    /// ```
    /// use nalgebra::{Rotation3, UnitQuaternion, Vector3};
    /// use rotseq::{Angles, Sequence, VectorIntrinsic, Zxy};
    ///
    /// let a = Angles::new(0.3, -0.2, 1.1);
    /// let r: Rotation3<f64> = Zxy::compose_as(VectorIntrinsic, a);
    /// let q: UnitQuaternion<f64> = Zxy::compose_as(VectorIntrinsic, a);
    /// let want = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3)
    ///     * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -0.2)
    ///     * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 1.1);
    /// assert!(q.angle_to(&want) < 1e-15);
    /// assert!((r.matrix() - want.to_rotation_matrix().matrix()).abs().max() < 1e-15);
    /// ```
    #[inline]
    fn compose_as<O: crate::RotationOutput<T>, F: FormSpec, T: Real>(
        form: F,
        angles: Angles<T>,
    ) -> O {
        O::from_rows(Self::compose_rows(form, angles))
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
        if let Some(q) = m.quaternion_wxyz() {
            return crate::interop::quaternion::checked(Self::AXES, form.form(), q, tolerance);
        }
        let rows = m.to_rows();
        // Decomposed first, checked after (the decomposition reads any
        // matrix without panicking, and its result is dropped if refused):
        // the same instructions, scheduled better (interleaved
        // checked/unchecked 1.12-1.18 -> 1.08-1.16, callgrind 4 fewer).
        let d = form.decompose::<Self, T>(&rows);
        check::check_rotation(&rows, tolerance)?;
        Ok(d)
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
        if let Some(q) = m.quaternion_wxyz() {
            return crate::interop::quaternion::direct(Self::AXES, form.form(), q);
        }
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

/// A string that names no sequence: the message says what was wrong with
/// it (its length, a letter that is not an axis, an axis that follows
/// itself) and then states the rule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseSequenceError {
    input: String,
    reason: String,
}

impl ParseSequenceError {
    pub(crate) fn new(input: &str, reason: impl Into<String>) -> ParseSequenceError {
        ParseSequenceError {
            input: input.to_string(),
            reason: reason.into(),
        }
    }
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

/// The axis letters of `s` with their case: surrounding white space
/// trimmed, and either three letters (`ZXY`) or letters separated by single
/// hyphens (`Z-X-Y`, the notation of the documentation).
pub(crate) fn parse_letters(s: &str) -> Result<([Axis; 3], [bool; 3]), ParseSequenceError> {
    let err = |reason: String| ParseSequenceError::new(s, reason);
    let t = s.trim();
    if t.is_empty() {
        return Err(err("it is empty".into()));
    }
    let letters: Vec<char> = if t.contains('-') {
        let parts: Vec<&str> = t.split('-').collect();
        if let Some(p) = parts.iter().find(|p| p.chars().count() != 1) {
            return Err(err(if p.is_empty() {
                "two hyphens or a hyphen at an end (write `Z-X-Y` or `ZXY`)".into()
            } else {
                format!("`{p}` between hyphens is not one axis letter (write `Z-X-Y` or `ZXY`)")
            }));
        }
        parts.iter().filter_map(|p| p.chars().next()).collect()
    } else {
        t.chars().collect()
    };
    let mut axes = Vec::with_capacity(3);
    let mut upper = Vec::with_capacity(3);
    for (i, &c) in letters.iter().enumerate() {
        let axis = match c.to_ascii_uppercase() {
            'X' => Axis::X,
            'Y' => Axis::Y,
            'Z' => Axis::Z,
            _ => {
                return Err(err(format!(
                    "`{c}` (character {}) is not an axis: axes are X, Y and Z",
                    i + 1
                )));
            }
        };
        axes.push(axis);
        upper.push(c.is_ascii_uppercase());
    }
    if axes.len() != 3 {
        return Err(err(format!(
            "it has {} ax{}, a sequence has 3",
            axes.len(),
            if axes.len() == 1 { "is" } else { "es" }
        )));
    }
    for i in 0..2 {
        if axes[i] == axes[i + 1] {
            return Err(err(format!(
                "axis {:?} follows itself (axes {} and {}), which is one rotation, not two",
                axes[i],
                i + 1,
                i + 2
            )));
        }
    }
    Ok(([axes[0], axes[1], axes[2]], [upper[0], upper[1], upper[2]]))
}

impl FromStr for SequenceKind {
    type Err = ParseSequenceError;

    /// Three axis letters, any case, optionally separated by hyphens, with
    /// surrounding white space ignored: `"ZXY"`, `"yxy"`, `"Z-X-Y"`,
    /// `" z-x-y "`. The case carries no meaning here (for SciPy's, where
    /// lower case means extrinsic, see [`scipy`](crate::scipy)).
    fn from_str(s: &str) -> Result<SequenceKind, ParseSequenceError> {
        let (axes, _) = parse_letters(s)?;
        SequenceKind::from_axes(axes)
            .ok_or_else(|| ParseSequenceError::new(s, "not one of the twelve sequences"))
    }
}

impl SequenceKind {
    /// The sequence of three axes, if neighbours differ (then every triple
    /// is one of the twelve).
    pub fn from_axes(axes: [Axis; 3]) -> Option<SequenceKind> {
        SequenceKind::ALL.into_iter().find(|k| k.axes() == axes)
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

    /// The matrix as any [`RotationOutput`](crate::RotationOutput), as
    /// [`Sequence::compose_as`].
    pub fn compose_as<O: crate::RotationOutput<T>, F: FormSpec, T: Real>(
        self,
        form: F,
        angles: Angles<T>,
    ) -> O {
        O::from_rows(self.compose_rows(form, angles))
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
        if let Some(q) = m.quaternion_wxyz() {
            return crate::interop::quaternion::checked(self.axes(), form.form(), q, tolerance);
        }
        let rows = m.to_rows();
        // Decomposed first, checked after: see `Sequence::decompose_with_tolerance`.
        let d = self.decompose_rows_unchecked(form, &rows);
        check::check_rotation(&rows, tolerance)?;
        Ok(d)
    }

    /// Unchecked decomposition, as [`Sequence::decompose_unchecked`].
    pub fn decompose_unchecked<F: FormSpec, T: Real, M: RotationInput<T>>(
        self,
        form: F,
        m: &M,
    ) -> Decomposition<T> {
        if let Some(q) = m.quaternion_wxyz() {
            return crate::interop::quaternion::direct(self.axes(), form.form(), q);
        }
        self.decompose_rows_unchecked(form, &m.to_rows())
    }
}
