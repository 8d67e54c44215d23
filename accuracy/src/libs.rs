//! The three libraries behind one call: decompose a row-major matrix in a
//! case's form and return (a1, a2, a3) in rotseq's convention, so the
//! same `compose` rebuilds every library's answer.
//!
//! Mapping, checked by [`check_mapping`] before anything is measured:
//!
//! - glam: `EulerRot::XYZ` (intrinsic) is Rx(a) Ry(b) Rz(c) of active
//!   rotations, rotseq's vector intrinsic A = V1 V2 V3; `EulerRot::XYZEx`
//!   is Rz(c) Ry(b) Rx(a), the vector extrinsic A = V3 V2 V1. The frame
//!   forms are the transposes, so glam gets M^T.
//! - nalgebra: `Rotation3::euler_angles_ordered(axes, false)` is the
//!   vector intrinsic form, `(axes, true)` the vector extrinsic one; frame
//!   forms again via M^T. It asserts that the first and last axes are
//!   orthogonal, so it panics on every proper Euler sequence: those are
//!   not measured (see [`nalgebra_supports`]).

use crate::{Case, M3, Prec, matrices};
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use rotseq::{Angles, Axis, Form, SequenceKind};

/// A library under test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lib {
    /// This workspace.
    Rotseq,
    /// glam 0.30, `Mat3::to_euler` / `DMat3::to_euler`.
    Glam,
    /// nalgebra 0.34, `Rotation3::euler_angles_ordered`.
    Nalgebra,
}

impl Lib {
    /// All three, in report order.
    pub const ALL: [Lib; 3] = [Lib::Rotseq, Lib::Glam, Lib::Nalgebra];

    /// The name in the report.
    pub fn name(self) -> &'static str {
        match self {
            Lib::Rotseq => "rotseq",
            Lib::Glam => "glam",
            Lib::Nalgebra => "nalgebra",
        }
    }

    /// Whether the library can decompose `case` at all.
    pub fn supports(self, case: Case) -> bool {
        match self {
            Lib::Nalgebra => nalgebra_supports(case.kind),
            _ => true,
        }
    }
}

/// nalgebra decomposes Cardan sequences only: for a proper Euler sequence
/// `euler_angles_ordered` fails its `assert_relative_eq!(n3.dot(n1), 0)`.
pub fn nalgebra_supports(kind: SequenceKind) -> bool {
    !kind.is_euler()
}

/// rotseq's matrix of `a` in `case`'s form: the recomposition every
/// library's answer is measured with.
pub fn compose<T: Prec>(case: Case, a: [T; 3]) -> M3<T> {
    case.kind.compose_rows(case.form, Angles::from(a))
}

/// `lib`'s angles for `m` in rotseq's convention, or `None` when the
/// library does not support the case. rotseq's unchecked path: for
/// rotations it returns exactly what the checked path returns (the
/// property tests assert so), and the non-orthonormal class is measured
/// beyond the default tolerance on purpose.
pub fn decompose<T: Prec>(lib: Lib, case: Case, m: &M3<T>) -> Option<[T; 3]> {
    if !lib.supports(case) {
        return None;
    }
    let vector_input = match case.form {
        Form::VectorIntrinsic | Form::VectorExtrinsic => *m,
        Form::FrameIntrinsic | Form::FrameExtrinsic => matrices::transpose(m),
    };
    let extrinsic = matches!(case.form, Form::FrameExtrinsic | Form::VectorExtrinsic);
    Some(match lib {
        Lib::Rotseq => case
            .kind
            .decompose_rows_unchecked(case.form, m)
            .angles
            .to_array(),
        Lib::Glam => T::glam_to_euler(&vector_input, glam_order(case.kind, extrinsic)),
        Lib::Nalgebra => {
            let r = Rotation3::from_matrix_unchecked(Matrix3::from_fn(|i, j| vector_input[i][j]));
            r.euler_angles_ordered(case.kind.axes().map(unit::<T>), extrinsic)
                .0
        }
    })
}

fn unit<T: Prec>(a: Axis) -> Unit<Vector3<T>> {
    match a {
        Axis::X => Vector3::x_axis(),
        Axis::Y => Vector3::y_axis(),
        Axis::Z => Vector3::z_axis(),
    }
}

/// glam's name for `kind`, intrinsic or extrinsic.
pub fn glam_order(kind: SequenceKind, extrinsic: bool) -> glam::EulerRot {
    use SequenceKind as K;
    use glam::EulerRot as E;
    match (kind, extrinsic) {
        (K::Xyz, false) => E::XYZ,
        (K::Xzy, false) => E::XZY,
        (K::Yxz, false) => E::YXZ,
        (K::Yzx, false) => E::YZX,
        (K::Zxy, false) => E::ZXY,
        (K::Zyx, false) => E::ZYX,
        (K::Xyx, false) => E::XYX,
        (K::Xzx, false) => E::XZX,
        (K::Yxy, false) => E::YXY,
        (K::Yzy, false) => E::YZY,
        (K::Zxz, false) => E::ZXZ,
        (K::Zyz, false) => E::ZYZ,
        (K::Xyz, true) => E::XYZEx,
        (K::Xzy, true) => E::XZYEx,
        (K::Yxz, true) => E::YXZEx,
        (K::Yzx, true) => E::YZXEx,
        (K::Zxy, true) => E::ZXYEx,
        (K::Zyx, true) => E::ZYXEx,
        (K::Xyx, true) => E::XYXEx,
        (K::Xzx, true) => E::XZXEx,
        (K::Yxy, true) => E::YXYEx,
        (K::Yzy, true) => E::YZYEx,
        (K::Zxz, true) => E::ZXZEx,
        (K::Zyz, true) => E::ZYZEx,
    }
}

/// Checks that every supported (library, case) returns the angles of a
/// generic rotation in rotseq's convention, so the figures compare like
/// with like: the angles recompose the matrix to 1e-12 (f64) and equal
/// the composed ones or their twin (the other triple of the same rotation).
pub fn check_mapping() -> Result<(), String> {
    let a = [0.4f64, 0.7, -0.3];
    for case in Case::all() {
        let m = compose(case, a);
        for lib in Lib::ALL {
            let Some(got) = decompose(lib, case, &m) else {
                continue;
            };
            let err = matrices::max_diff(&compose(case, got), &m);
            // glam returns the other triple of the rotation for proper
            // Euler sequences (a2 in [-pi, 0]); either is the same rotation.
            let near =
                |w: [f64; 3]| (0..3).all(|i| crate::inputs::wrap(got[i] - w[i]).abs() < 1e-12);
            let same = near(a) || near(crate::inputs::twin(case.kind.is_euler(), a));
            if err > 1e-12 || !same {
                return Err(format!(
                    "{} maps {} wrongly: {a:?} -> {got:?} (recomposition error {err:e})",
                    lib.name(),
                    case.label()
                ));
            }
        }
    }
    Ok(())
}
