//! The checked entry points refuse what is not a rotation, with a typed
//! error; projection repairs measured matrices (joint angles per eq. 1.15 are
//! rotseq-mocap's, tested in mocap/tests/joint.rs).

use nalgebra::{Matrix3, Rotation3, Vector3};
use rotseq::{
    Angles, FrameIntrinsic, Real, RotationError, Sequence, VectorIntrinsic, Xyz, Zxy,
    nearest_rotation,
};

fn rot() -> [[f64; 3]; 3] {
    Xyz::compose_rows(FrameIntrinsic, Angles::new(0.3, 0.4, 0.5))
}

#[test]
fn non_finite_entries_are_named() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut m = rot();
        m[1][2] = bad;
        let e = Xyz::decompose(FrameIntrinsic, &m).unwrap_err();
        assert_eq!(e, RotationError::NonFinite { row: 1, col: 2 });
        assert!(e.to_string().contains("t23"));
    }
}

#[test]
fn reflections_scaled_sheared_and_zero_are_refused() {
    let r = rot();
    let reflect = [r[0], r[1], r[2].map(|x| -x)];
    assert!(matches!(
        Xyz::decompose(FrameIntrinsic, &reflect),
        Err(RotationError::Reflection { determinant }) if (determinant + 1.0).abs() < 1e-12
    ));
    let scaled = r.map(|row| row.map(|x| 2.0 * x));
    assert!(matches!(
        Xyz::decompose(FrameIntrinsic, &scaled),
        Err(RotationError::NotOrthonormal { .. })
    ));
    let mut sheared = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    sheared[0][1] = 0.01;
    assert!(matches!(
        Xyz::decompose(FrameIntrinsic, &sheared),
        Err(RotationError::NotOrthonormal { .. })
    ));
    let zero = [[0.0; 3]; 3];
    assert!(Xyz::decompose(FrameIntrinsic, &zero).is_err());
}

#[test]
fn tolerance_is_settable_and_documented_default() {
    let mut m = rot();
    m[0][0] += 1e-5;
    assert!(Xyz::decompose(FrameIntrinsic, &m).is_err());
    assert!(Xyz::decompose_with_tolerance(FrameIntrinsic, &m, 1e-4).is_ok());
    m[0][0] -= 1e-5 - 1e-9;
    assert!(Xyz::decompose(FrameIntrinsic, &m).is_ok());
    assert_eq!(<f64 as Real>::DEFAULT_TOLERANCE, 1e-6);
}

#[test]
fn unchecked_path_is_finite_for_finite_garbage() {
    let garbage = [[1e300, -3.0, 0.0], [7.0, 0.0, -1e-300], [2.0, 1e150, 5.0]];
    let d = Xyz::decompose_unchecked(FrameIntrinsic, &garbage);
    assert!(d.angles.to_array().iter().all(|x| x.is_finite()));
    let zero = [[0.0; 3]; 3];
    let d = Zxy::decompose_unchecked(VectorIntrinsic, &zero);
    assert!(d.angles.to_array().iter().all(|x| x.is_finite()));
}

#[test]
fn nalgebra_inputs() {
    let m = Xyz::compose(FrameIntrinsic, Angles::new(0.3, 0.4, 0.5));
    let r = Rotation3::from_matrix_unchecked(m);
    let a = Xyz::decompose(FrameIntrinsic, &m).unwrap();
    let b = Xyz::decompose(FrameIntrinsic, &r).unwrap();
    assert_eq!(a, b);
    assert!((a.angles.a2 - 0.4).abs() < 1e-15);
}

#[test]
fn nearest_rotation_repairs_a_measured_matrix() {
    let r = Matrix3::from_fn(|i, j| rot()[i][j]);
    let noise = Matrix3::new(1e-4, -2e-4, 0.5e-4, 0.0, 1e-4, -1e-4, 3e-4, 0.0, -1e-4);
    let measured = r + noise;
    assert!(Xyz::decompose(FrameIntrinsic, &measured).is_err());
    let fixed = nearest_rotation(&measured).unwrap();
    let d = Xyz::decompose(FrameIntrinsic, &fixed).unwrap();
    assert!((fixed.matrix() - r).abs().max() < 1e-3);
    assert!((d.angles.a1 - 0.3).abs() < 1e-3);
    assert!((fixed.matrix().determinant() - 1.0).abs() < 1e-12);
    // A reflection is projected onto a rotation, not onto itself.
    let refl = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
    assert!((nearest_rotation(&refl).unwrap().matrix().determinant() - 1.0).abs() < 1e-12);
    assert!(nearest_rotation(&Matrix3::zeros()).is_err());
}
