//! glam's matrices and quaternions as input and output, and its
//! `EulerRot` as (sequence, form).

use super::{QuaternionInput, RotationOutput, quaternion_rows, transpose};
use crate::check::RotationInput;
use crate::{Form, SequenceKind};
use glam::{DMat3, DQuat, EulerRot, Mat3, Quat};

/// The (sequence, form) of a glam `EulerRot`, as `Quat::from_euler`,
/// `Mat3::from_euler` and `to_euler` use it: glam's matrices rotate vectors;
/// `EulerRot::ZXY` is intrinsic ([`Form::VectorIntrinsic`]), `ZXYEx`
/// extrinsic ([`Form::VectorExtrinsic`]); the angles are in the same order
/// (a1 about the first letter).
///
/// ```
/// use glam::{EulerRot, Quat};
/// use rotseq::{Angles, interop};
///
/// let q = Quat::from_euler(EulerRot::ZXY, 0.3, -0.2, 1.1);
/// let (seq, form) = interop::glam(EulerRot::ZXY);
/// let d = seq.decompose(form, &q).unwrap();
/// assert!((d.angles.a1 - 0.3f32).abs() < 1e-6);
/// ```
pub fn glam(rot: EulerRot) -> (SequenceKind, Form) {
    use EulerRot::*;
    use SequenceKind as K;
    let (kind, extrinsic) = match rot {
        ZYX => (K::Zyx, false),
        ZXY => (K::Zxy, false),
        YXZ => (K::Yxz, false),
        YZX => (K::Yzx, false),
        XYZ => (K::Xyz, false),
        XZY => (K::Xzy, false),
        ZYZ => (K::Zyz, false),
        ZXZ => (K::Zxz, false),
        YXY => (K::Yxy, false),
        YZY => (K::Yzy, false),
        XYX => (K::Xyx, false),
        XZX => (K::Xzx, false),
        ZYXEx => (K::Zyx, true),
        ZXYEx => (K::Zxy, true),
        YXZEx => (K::Yxz, true),
        YZXEx => (K::Yzx, true),
        XYZEx => (K::Xyz, true),
        XZYEx => (K::Xzy, true),
        ZYZEx => (K::Zyz, true),
        ZXZEx => (K::Zxz, true),
        YXYEx => (K::Yxy, true),
        YZYEx => (K::Yzy, true),
        XYXEx => (K::Xyx, true),
        XZXEx => (K::Xzx, true),
    };
    let form = if extrinsic {
        Form::VectorExtrinsic
    } else {
        Form::VectorIntrinsic
    };
    (kind, form)
}

/// The glam `EulerRot` of a vector form; `None` for the frame forms (glam
/// has none: their matrix is the transpose, so give glam the inverse
/// rotation with the `EulerRot` of [`Form::transposed`]).
pub fn to_glam(kind: SequenceKind, form: Form) -> Option<EulerRot> {
    use EulerRot::*;
    let all = [
        ZYX, ZXY, YXZ, YZX, XYZ, XZY, ZYZ, ZXZ, YXY, YZY, XYX, XZX, ZYXEx, ZXYEx, YXZEx, YZXEx,
        XYZEx, XZYEx, ZYZEx, ZXZEx, YXYEx, YZYEx, XYXEx, XZXEx,
    ];
    all.into_iter().find(|&r| glam(r) == (kind, form))
}

impl RotationInput<f32> for Mat3 {
    /// glam stores columns: the rows are read across them.
    fn to_rows(&self) -> [[f32; 3]; 3] {
        transpose(&self.to_cols_array_2d())
    }
}

impl RotationInput<f64> for DMat3 {
    /// glam stores columns: the rows are read across them.
    fn to_rows(&self) -> [[f64; 3]; 3] {
        transpose(&self.to_cols_array_2d())
    }
}

impl RotationInput<f32> for Quat {
    /// The vector rotation of the quaternion
    /// ([`quaternion_rows`]).
    fn to_rows(&self) -> [[f32; 3]; 3] {
        let [x, y, z, w] = self.to_array();
        quaternion_rows(w, x, y, z)
    }
    /// Read by the direct route ([`super::quaternion`]).
    #[inline(always)]
    fn quaternion_wxyz(&self) -> Option<[f32; 4]> {
        Some(QuaternionInput::wxyz(self))
    }
}

impl RotationInput<f64> for DQuat {
    /// The vector rotation of the quaternion
    /// ([`quaternion_rows`]).
    fn to_rows(&self) -> [[f64; 3]; 3] {
        let [x, y, z, w] = self.to_array();
        quaternion_rows(w, x, y, z)
    }
    /// Read by the direct route ([`super::quaternion`]).
    #[inline(always)]
    fn quaternion_wxyz(&self) -> Option<[f64; 4]> {
        Some(QuaternionInput::wxyz(self))
    }
}

impl QuaternionInput<f32> for Quat {
    fn wxyz(&self) -> [f32; 4] {
        let [x, y, z, w] = self.to_array();
        [w, x, y, z]
    }
}

impl QuaternionInput<f64> for DQuat {
    fn wxyz(&self) -> [f64; 4] {
        let [x, y, z, w] = self.to_array();
        [w, x, y, z]
    }
}

impl RotationOutput<f32> for Mat3 {
    fn from_rows(rows: [[f32; 3]; 3]) -> Self {
        Mat3::from_cols_array_2d(&transpose(&rows))
    }
}

impl RotationOutput<f64> for DMat3 {
    fn from_rows(rows: [[f64; 3]; 3]) -> Self {
        DMat3::from_cols_array_2d(&transpose(&rows))
    }
}

impl RotationOutput<f32> for Quat {
    /// glam's `Quat::from_mat3` of the rotation.
    fn from_rows(rows: [[f32; 3]; 3]) -> Self {
        Quat::from_mat3(&<Mat3 as RotationOutput<f32>>::from_rows(rows))
    }
}

impl RotationOutput<f64> for DQuat {
    /// glam's `DQuat::from_mat3` of the rotation.
    fn from_rows(rows: [[f64; 3]; 3]) -> Self {
        DQuat::from_mat3(&<DMat3 as RotationOutput<f64>>::from_rows(rows))
    }
}
