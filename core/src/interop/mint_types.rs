//! mint's matrices and quaternion as input and output, so that any crate
//! speaking mint (cgmath, ultraviolet, glam with its `mint` feature, ...)
//! can hand rotations over.

use super::{QuaternionInput, RotationOutput, quaternion_rows};
use crate::Real;
use crate::check::RotationInput;
use mint::{ColumnMatrix3, Quaternion, RowMatrix3, Vector3};

fn v<T: Copy>(a: [T; 3]) -> Vector3<T> {
    Vector3 {
        x: a[0],
        y: a[1],
        z: a[2],
    }
}

fn a<T: Copy>(v: &Vector3<T>) -> [T; 3] {
    [v.x, v.y, v.z]
}

impl<T: Real> RotationInput<T> for RowMatrix3<T> {
    /// `x`, `y`, `z` are the rows.
    fn to_rows(&self) -> [[T; 3]; 3] {
        [a(&self.x), a(&self.y), a(&self.z)]
    }
}

impl<T: Real> RotationInput<T> for ColumnMatrix3<T> {
    /// `x`, `y`, `z` are the columns.
    fn to_rows(&self) -> [[T; 3]; 3] {
        super::transpose(&[a(&self.x), a(&self.y), a(&self.z)])
    }
}

impl<T: Real> RotationInput<T> for Quaternion<T> {
    /// The vector rotation of `s + v` ([`quaternion_rows`]).
    fn to_rows(&self) -> [[T; 3]; 3] {
        quaternion_rows(self.s, self.v.x, self.v.y, self.v.z)
    }
    /// Read by the direct route ([`super::quaternion`]).
    #[inline(always)]
    fn quaternion_wxyz(&self) -> Option<[T; 4]> {
        Some(QuaternionInput::wxyz(self))
    }
}

impl<T: Real> QuaternionInput<T> for Quaternion<T> {
    fn wxyz(&self) -> [T; 4] {
        [self.s, self.v.x, self.v.y, self.v.z]
    }
}

impl<T: Real> RotationOutput<T> for RowMatrix3<T> {
    fn from_rows(r: [[T; 3]; 3]) -> Self {
        RowMatrix3 {
            x: v(r[0]),
            y: v(r[1]),
            z: v(r[2]),
        }
    }
}

impl<T: Real> RotationOutput<T> for ColumnMatrix3<T> {
    fn from_rows(r: [[T; 3]; 3]) -> Self {
        let c = super::transpose(&r);
        ColumnMatrix3 {
            x: v(c[0]),
            y: v(c[1]),
            z: v(c[2]),
        }
    }
}

macro_rules! quaternion_output {
    ($t:ty) => {
        impl RotationOutput<$t> for Quaternion<$t> {
            /// nalgebra's `UnitQuaternion::from_rotation_matrix` of the
            /// rotation, as mint's `s + v`.
            fn from_rows(r: [[$t; 3]; 3]) -> Self {
                let q: nalgebra::UnitQuaternion<$t> = RotationOutput::from_rows(r);
                let c = q.as_ref().coords;
                Quaternion {
                    v: Vector3 {
                        x: c[0],
                        y: c[1],
                        z: c[2],
                    },
                    s: c[3],
                }
            }
        }
    };
}
quaternion_output!(f32);
quaternion_output!(f64);
