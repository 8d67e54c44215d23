//! Euler and Cardan angles for all twelve rotation sequences, in all four
//! matrix forms, with code and documentation generated from one symbolic
//! derivation.
//!
//! A proc macro multiplies the elementary rotations symbolically, derives
//! each sequence's closed-form matrix, the inverse formulas and the reduced
//! matrix at gimbal lock, and emits specialised compose and decompose
//! functions for each form. The formulas are in the documentation of each
//! sequence type ([`Xyz`] ... [`Zyz`]) and in [`FORMULA_PAGE`].
//!
//! # Conventions
//!
//! - Frame (passive) elementary rotations R, eqs. 1.6-1.8 of the reference
//!   notes (named, with the whole contract, in `docs/CONVENTIONS.md` in
//!   the repository); vector (active) rotations V = R^T.
//! - Angles are named by order of application: a1 about the first axis, a2
//!   about the second, a3 about the third; radians (degree helpers on
//!   [`Angles`]). The formulas on the sequence pages call them φ, θ, ψ
//!   (sφ = sin φ, cθ = cos θ), as [`FORMULA_PAGE`] does; the machine text
//!   format ([`Formulas::text`], SymPy syntax) spells them `phi`, `theta`,
//!   `psi`.
//! - Four forms ([`form`]): frame intrinsic T = R3 R2 R1 (the default,
//!   eq. 1.9 for XYZ), frame extrinsic T = R1 R2 R3, vector intrinsic
//!   A = V1 V2 V3 (SciPy `from_euler("XYZ")`), vector extrinsic
//!   A = V3 V2 V1 (SciPy `from_euler("xyz")`).
//! - Decomposed ranges: Cardan a2 in [-π/2, π/2], Euler a2 in [0, π];
//!   a1, a3 in (-π, π].
//! - Input: `[[T; 3]; 3]` row-major (`m[i][j]` = t_{i+1,j+1}), nalgebra's
//!   `Matrix3`, `Rotation3`, `UnitQuaternion` and `Quaternion`; glam's
//!   `Mat3`, `DMat3`, `Quat`, `DQuat` (feature `glam`); mint's
//!   `RowMatrix3`, `ColumnMatrix3`, `Quaternion` (feature `mint`); single
//!   or as slices ([`BatchSequence::decompose_batch_of`]). Output: any of
//!   them ([`Sequence::compose_as`]). Quaternions are read through their
//!   rotation matrix, which the generated formulas then decompose.
//! - Angular velocity, angle rates and angular acceleration ([`rates`]):
//!   w = E (da1, da2, da3) in moving and fixed coordinates, and the angle
//!   rates back, reported singular at gimbal lock instead of inf or NaN.
//! - Gimbal lock (Cardan cos a2 = 0, Euler sin a2 = 0): a3 = 0 and a1 takes
//!   the combination a1 + a3 or a1 - a3 the matrix determines, reported in
//!   [`Decomposition::lock`]; see [`Real::LOCK_THRESHOLD`].
//!
//! # Examples
//!
//! ```
//! use rotseq::{Angles, FrameIntrinsic, Sequence, Zxy};
//!
//! let m = Zxy::compose(FrameIntrinsic, Angles::new(0.3, -0.2, 1.1));
//! let d = Zxy::decompose(FrameIntrinsic, &m).expect("a rotation");
//! assert!((d.angles.a1 - 0.3f64).abs() < 1e-15);
//! assert!(!d.lock.is_locked());
//! ```
//!
//! Coming from nalgebra, glam or SciPy: their matrices and quaternions
//! rotate vectors, so their Euler angles are the vector forms (the map is
//! [below](#other-libraries-conventions)):
//!
//! ```
//! use nalgebra::{Rotation3, UnitQuaternion, Vector3};
//!
//! let a = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3)
//!     * Rotation3::from_axis_angle(&Vector3::x_axis(), -0.2)
//!     * Rotation3::from_axis_angle(&Vector3::y_axis(), 1.1);
//! // SciPy's as_euler("ZXY"), glam's EulerRot::ZXY.
//! let (seq, form) = rotseq::scipy("ZXY")?;
//! let d = seq.decompose(form, &a).unwrap();
//! assert!((d.angles.a2 + 0.2f64).abs() < 1e-15);
//! let q = UnitQuaternion::from_rotation_matrix(&a);
//! let d = seq.decompose(form, &q).unwrap();
//! assert!((d.angles.a3 - 1.1f64).abs() < 1e-15);
//! # Ok::<(), rotseq::ParseSequenceError>(())
//! ```
//!
//! The sequence can also be chosen at run time:
//!
//! ```
//! use rotseq::{Angles, Form, SequenceKind};
//!
//! let seq: SequenceKind = "yxy".parse().unwrap();
//! let form: Form = "vector-intrinsic".parse().unwrap();
//! let m = seq.compose(form, Angles::new(0.5, 1.0, -0.25));
//! let d = seq.decompose(form, &m).unwrap();
//! assert!((d.angles.a3 + 0.25f64).abs() < 1e-15);
//! ```

#![doc = include_str!("interop/map.md")]
//!
//! # Features
//!
//! None is on by default; on docs.rs every item that needs one is marked.
//!
//! - `serde`: `Serialize`/`Deserialize` for [`SequenceKind`], [`Form`] (as
//!   their names, `"ZXY"`, `"frame-intrinsic"`), [`Angles`], [`Lock`],
//!   [`Decomposition`], and the named-angles structs of [`sequence!`].
//! - `rayon`: `par_decompose_batch`, the batch path on rayon's thread pool.
//! - `glam`: glam's `Mat3`, `DMat3`, `Quat`, `DQuat` (glam 0.30 to 0.34)
//!   as input (scalar and batch) and output; `interop::glam` maps an
//!   `EulerRot` to (sequence, form).
//! - `mint`: mint's `RowMatrix3`, `ColumnMatrix3`, `Quaternion` as input
//!   and output.
#![cfg_attr(docsrs, feature(doc_cfg))]

// The macros emit `::rotseq::...` paths; this makes them resolve inside
// this crate too.
extern crate self as rotseq;

mod angles;
mod atan;
pub mod batch;
pub mod check;
pub mod continuity;
mod decompose;
pub mod form;
mod formulas;
pub mod interop;
pub mod planar;
pub mod rates;
mod real;
mod sequence;
#[cfg(feature = "serde")]
mod serde_impls;
mod sincos;

#[doc(hidden)]
pub mod __private;
#[doc(hidden)]
pub mod ulps;

pub use angles::{Angles, Combination, Decomposition, Lock, LockAt};
pub use batch::BatchSequence;
pub use check::{RotationError, RotationInput, check_rotation, nearest_rotation};
pub use form::{
    Form, FormSpec, FrameExtrinsic, FrameIntrinsic, ParseFormError, VectorExtrinsic,
    VectorIntrinsic,
};
pub use formulas::{FormulaFormat, Formulas};
pub use interop::{RotationOutput, scipy};
pub use rates::{AngleRates, AngularAcceleration, AngularVelocity, RatesError};
pub use real::Real;
pub use sequence::{Axis, ParseSequenceError, Sequence};
pub use sincos::{SIN_COS_BOUND, sin_cos};

/// Defines a named rotation sequence in your crate, with code and
/// documentation generated from the symbolic derivation.
///
/// ```
/// rotseq::sequence! {
///     /// Thoracohumeral angles (ISB recommendation, Wu et al. 2005).
///     pub struct Thoracohumeral = YXY(plane_of_elevation, elevation, axial_rotation);
/// }
///
/// use rotseq::{Angles, FrameIntrinsic, Sequence};
/// let m = Thoracohumeral::compose(FrameIntrinsic, Angles::new(0.2, 1.2, -0.4));
/// let d = Thoracohumeral::decompose(FrameIntrinsic, &m).unwrap();
/// let named = ThoracohumeralAngles::from(d.angles);
/// assert!((named.elevation - 1.2f64).abs() < 1e-15);
/// ```
///
/// Syntax: outer attributes and doc comments, a visibility, `struct Name =`,
/// three axis letters (neighbours different), and optionally the three
/// angle names in order of application. The type implements [`Sequence`];
/// with names, `NameAngles<T>` holds the angles under those names.
pub use rotseq_macros::sequence;

// Generates the twelve sequence types `Xyz` .. `Zyz` (each with its formula
// rustdoc, `impl Sequence` and `impl batch::BatchSequence`), the run-time
// `SequenceKind` enum with its dispatch, and `FORMULA_PAGE`. To read what it
// expands to, open `snapshots/expand/builtin.snap` (the enum and dispatch)
// and `snapshots/expand/hip_zxy.snap` (one sequence type's code); the tokens
// are emitted by `builtin()` in `macros/src/expand.rs` from the derivations
// of `rotseq-engine` (`engine/src/derive.rs`, rendered by `engine/src/render/`).
rotseq_macros::__builtin_sequences!();
