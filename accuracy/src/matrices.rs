//! Matrices built independently of rotseq's generated code: the
//! elementary rotations of docs/CONVENTIONS.md multiplied in the order of each
//! form, over any number type (f32, f64 or the high-precision reference),
//! and the small matrix helpers the input classes need.

use crate::M3;
use rotseq::{Axis, Form, SequenceKind};

/// The arithmetic the products need, for f32, f64 and
/// [`crate::reference::Big`].
pub trait Ring: Clone {
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
    /// `self + b`.
    fn add(&self, b: &Self) -> Self;
    /// `self * b`.
    fn mul(&self, b: &Self) -> Self;
    /// `-self`.
    fn neg(&self) -> Self;
}

macro_rules! ring {
    ($t:ty) => {
        impl Ring for $t {
            fn zero() -> Self {
                0.0
            }
            fn one() -> Self {
                1.0
            }
            fn add(&self, b: &Self) -> Self {
                self + b
            }
            fn mul(&self, b: &Self) -> Self {
                self * b
            }
            fn neg(&self) -> Self {
                -self
            }
        }
    };
}
ring!(f32);
ring!(f64);

/// The frame (passive) elementary rotation about `axis` with the given
/// sine and cosine, eqs. 1.6-1.8.
pub fn frame_elementary<R: Ring>(axis: Axis, s: &R, c: &R) -> M3<R> {
    let (o, l) = (R::zero(), R::one());
    let ns = s.neg();
    let (s, c) = (s.clone(), c.clone());
    match axis {
        Axis::X => [
            [l, o.clone(), o.clone()],
            [o.clone(), c.clone(), s],
            [o, ns, c],
        ],
        Axis::Y => [
            [c.clone(), o.clone(), ns],
            [o.clone(), l, o.clone()],
            [s, o, c],
        ],
        Axis::Z => [
            [c.clone(), s, o.clone()],
            [ns, c, o.clone()],
            [o.clone(), o, l],
        ],
    }
}

/// `a b`.
pub fn mul<R: Ring>(a: &M3<R>, b: &M3<R>) -> M3<R> {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            a[i][0]
                .mul(&b[0][j])
                .add(&a[i][1].mul(&b[1][j]))
                .add(&a[i][2].mul(&b[2][j]))
        })
    })
}

/// `m^T`.
pub fn transpose<R: Clone>(m: &M3<R>) -> M3<R> {
    core::array::from_fn(|i| core::array::from_fn(|j| m[j][i].clone()))
}

/// The matrix of `kind` in `form` from the sines and cosines of a1, a2,
/// a3, as the product the conventions define: frame intrinsic R3 R2 R1,
/// frame extrinsic R1 R2 R3, vector intrinsic V1 V2 V3, vector extrinsic
/// V3 V2 V1 (V = R^T). Taking (sin, cos) rather than angles lets the
/// inputs put the middle rotation exactly at, or a chosen distance from,
/// gimbal lock.
pub fn compose_sc<R: Ring>(kind: SequenceKind, form: Form, sc: [(R, R); 3]) -> M3<R> {
    let axes = kind.axes();
    let r: [M3<R>; 3] = core::array::from_fn(|i| frame_elementary(axes[i], &sc[i].0, &sc[i].1));
    let [r1, r2, r3] = r;
    match form {
        Form::FrameIntrinsic => mul(&mul(&r3, &r2), &r1),
        Form::FrameExtrinsic => mul(&mul(&r1, &r2), &r3),
        Form::VectorIntrinsic => transpose(&mul(&mul(&r3, &r2), &r1)),
        Form::VectorExtrinsic => transpose(&mul(&mul(&r1, &r2), &r3)),
    }
}

/// Each entry converted with `f`.
pub fn map<A, B>(m: &M3<A>, f: impl Fn(&A) -> B) -> M3<B> {
    core::array::from_fn(|i| core::array::from_fn(|j| f(&m[i][j])))
}

/// The largest entry of |a - b|, computed in f64 (exact for f32 inputs).
pub fn max_diff<T: rotseq::Real>(a: &M3<T>, b: &M3<T>) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let d = (a[i][j].to_f64() - b[i][j].to_f64()).abs();
            // NaN must win: `max` would drop it.
            if d.is_nan() || d > worst {
                worst = d;
            }
        }
    }
    worst
}

/// A uniformly distributed rotation (a normalised Gaussian quaternion),
/// computed in f64 by nalgebra's quaternion-to-matrix conversion.
pub fn random_rotation(rng: &mut crate::rng::Rng) -> M3<f64> {
    let q = nalgebra::Quaternion::new(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    let m = nalgebra::UnitQuaternion::from_quaternion(q).to_rotation_matrix();
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}
