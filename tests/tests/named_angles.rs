//! The named-angles struct `sequence!` generates (`ThoracohumeralAngles`
//! in this crate, which has no serde dependency of its own): conversions,
//! degrees, Display, compose/decompose, and serde through rotseq's feature.

use nalgebra::{Matrix3, UnitQuaternion};
use rotseq::{Angles, FrameIntrinsic, Sequence, VectorIntrinsic};
use rotseq_tests::{Thoracohumeral, ThoracohumeralAngles};

#[test]
fn conversions_both_ways() {
    let n = ThoracohumeralAngles::new(0.2, 1.2, -0.4);
    assert_eq!(n.plane_of_elevation, 0.2);
    assert_eq!(n.elevation, 1.2);
    assert_eq!(n.axial_rotation, -0.4);
    let a: Angles<f64> = n.into();
    assert_eq!(a.to_array(), [0.2, 1.2, -0.4]);
    assert_eq!(ThoracohumeralAngles::from(a), n);
    let arr: [f64; 3] = n.into();
    assert_eq!(arr, [0.2, 1.2, -0.4]);
    assert_eq!(ThoracohumeralAngles::from(arr), n);
}

#[test]
fn degrees() {
    let n = ThoracohumeralAngles::from_degrees(90.0f64, 45.0, -30.0);
    assert!((n.plane_of_elevation - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((n.elevation - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    let d = n.to_degrees();
    for (got, want) in d.iter().zip([90.0, 45.0, -30.0]) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
}

#[test]
fn display_names_each_angle_and_passes_the_precision() {
    let n = ThoracohumeralAngles::new(0.2f64, 1.2, -0.4);
    assert_eq!(
        format!("{n}"),
        "plane_of_elevation 0.2, elevation 1.2, axial_rotation -0.4 (rad)"
    );
    assert_eq!(
        format!("{n:.3}"),
        "plane_of_elevation 0.200, elevation 1.200, axial_rotation -0.400 (rad)"
    );
}

#[test]
fn compose_and_decompose_by_name() {
    let n = ThoracohumeralAngles::new(0.2f64, 1.2, -0.4);
    let m: Matrix3<f64> = n.compose(FrameIntrinsic);
    assert_eq!(m, Thoracohumeral::compose(FrameIntrinsic, Angles::from(n)));
    let back = ThoracohumeralAngles::decompose(FrameIntrinsic, &m).unwrap();
    for (g, w) in <[f64; 3]>::from(back).iter().zip([0.2, 1.2, -0.4]) {
        assert!((g - w).abs() < 1e-14);
    }
    let q: UnitQuaternion<f64> = n.compose(VectorIntrinsic);
    let back = ThoracohumeralAngles::decompose(VectorIntrinsic, &q).unwrap();
    assert!((back.elevation - 1.2).abs() < 1e-14);
    assert!(ThoracohumeralAngles::<f64>::decompose(FrameIntrinsic, &(-m)).is_err());
}

#[test]
fn serde_under_rotseqs_feature_with_the_field_names() {
    let n = ThoracohumeralAngles::new(0.25f64, 1.5, -0.5);
    let json = serde_json::to_string(&n).unwrap();
    assert_eq!(
        json,
        r#"{"plane_of_elevation":0.25,"elevation":1.5,"axial_rotation":-0.5}"#
    );
    let back: ThoracohumeralAngles<f64> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, n);
    let e = serde_json::from_str::<ThoracohumeralAngles<f64>>(r#"{"elevation":1.5}"#);
    assert!(e.unwrap_err().to_string().contains("plane_of_elevation"));
}
