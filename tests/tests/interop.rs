//! The convention map (docs/CONVENTIONS.md "Other libraries' conventions",
//! the crate root page): every row that names a Rust crate, checked by
//! calling that crate; the helpers `rotseq::scipy` and `interop::glam`;
//! nalgebra, glam and mint types as input and output, scalar and batch.

use glam::{DMat3, DQuat, EulerRot, Mat3, Quat};
use nalgebra::{Matrix3, Quaternion, Rotation3, Unit, UnitQuaternion, Vector3};
use rotseq::batch::{self, BatchSequence};
use rotseq::interop;
use rotseq::{
    Angles, Form, FrameIntrinsic, RotationError, Sequence, SequenceKind, VectorExtrinsic,
    VectorIntrinsic, Xyz, Zxy,
};
use rotseq_tests::plain::{M3, angle_diff, max_diff};
use rotseq_tests::{Rng, all_forms, axis_indices, free_angles};
use std::f64::consts::PI;

const ALL_ROT: [EulerRot; 24] = {
    use EulerRot::*;
    [
        ZYX, ZXY, YXZ, YZX, XYZ, XZY, ZYZ, ZXZ, YXY, YZY, XYX, XZX, ZYXEx, ZXYEx, YXZEx, YZXEx,
        XYZEx, XZYEx, ZYZEx, ZXZEx, YXYEx, YZYEx, XYXEx, XZXEx,
    ]
};

fn rows_of_dmat3(m: &DMat3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m.col(j)[i]))
}

fn rows_of(m: &Matrix3<f64>) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

fn assert_angles(got: [f64; 3], want: [f64; 3], tol: f64, what: &str) {
    for i in 0..3 {
        assert!(
            angle_diff(got[i], want[i]) < tol,
            "{what}: a{} {} vs {}",
            i + 1,
            got[i],
            want[i]
        );
    }
}

/// Map row "glam": `Mat3::from_euler(EulerRot::ZXY, a1, a2, a3)` is our
/// vector intrinsic matrix, `ZXYEx` our vector extrinsic; `to_euler` gives
/// our decomposition's angles.
#[test]
fn glam_euler_rot_is_the_vector_form_of_the_map() {
    let mut rng = Rng(12);
    for rot in ALL_ROT {
        let (kind, form) = interop::glam(rot);
        assert!(form.is_vector());
        assert_eq!(interop::to_glam(kind, form), Some(rot));
        assert_eq!(interop::to_glam(kind, form.transposed()), None);
        let name = format!("{rot:?}");
        assert_eq!(&name[..3], kind.name(), "{rot:?}");
        assert_eq!(name.ends_with("Ex"), form.is_extrinsic(), "{rot:?}");
        for _ in 0..50 {
            let a = free_angles(kind, &mut rng);
            let theirs = rows_of_dmat3(&DMat3::from_euler(rot, a[0], a[1], a[2]));
            let ours = kind.compose_rows(form, Angles::from(a));
            assert!(max_diff(&theirs, &ours) < 1e-15, "{rot:?} compose");
            // glam's quaternion, decomposed by us, gives the angles back.
            let q = DQuat::from_euler(rot, a[0], a[1], a[2]);
            let d = kind.decompose(form, &q).unwrap();
            assert_angles(d.angles.to_array(), a, 1e-13, &format!("{rot:?} quat"));
            // glam's own decomposition of our matrix agrees with ours.
            let m: DMat3 = kind.compose_as(form, Angles::from(a));
            let (g1, g2, g3) = m.to_euler(rot);
            let d = kind.decompose(form, &m).unwrap();
            // glam's to_euler of XYX, YZY and ZXZ (intrinsic or not) is
            // the other branch, a2 in [-pi, 0]: (a1 + pi, -a2, a3 + pi) is
            // ours then (the map says so).
            let other = matches!(
                kind,
                SequenceKind::Xyx | SequenceKind::Yzy | SequenceKind::Zxz
            );
            if kind.is_euler() {
                assert_eq!(g2 < 0.0, other, "{rot:?}: glam's a2 = {g2}");
            }
            let g = if other {
                [g1 + PI, -g2, g3 + PI]
            } else {
                [g1, g2, g3]
            };
            assert_angles(d.angles.to_array(), g, 1e-12, &format!("{rot:?} to_euler"));
        }
    }
}

/// Map row "nalgebra": `Rotation3::from_euler_angles(roll, pitch, yaw)` and
/// `euler_angles()` are XYZ vector extrinsic.
#[test]
fn nalgebra_euler_angles_is_xyz_vector_extrinsic() {
    let mut rng = Rng(13);
    for _ in 0..500 {
        let a = free_angles(SequenceKind::Xyz, &mut rng);
        let r = Rotation3::from_euler_angles(a[0], a[1], a[2]);
        let ours = Xyz::compose(VectorExtrinsic, Angles::from(a));
        assert!((r.matrix() - ours).abs().max() < 1e-15);
        let (roll, pitch, yaw) = r.euler_angles();
        let d = Xyz::decompose(VectorExtrinsic, &r).unwrap();
        assert_angles(
            d.angles.to_array(),
            [roll, pitch, yaw],
            1e-12,
            "euler_angles",
        );
    }
}

/// Map row "nalgebra": `euler_angles_ordered(axes, false)` is vector
/// intrinsic, `true` vector extrinsic (nalgebra 0.34 and 0.35 assert that
/// the first axis is perpendicular to the third, so Cardan sequences only).
#[test]
fn nalgebra_euler_angles_ordered_is_the_vector_form() {
    let unit = |i: usize| Unit::new_unchecked(Vector3::from_fn(|r, _| f64::from(r == i)));
    let mut rng = Rng(14);
    for k in SequenceKind::ALL.into_iter().filter(|k| !k.is_euler()) {
        let axes = axis_indices(k).map(unit);
        for (extrinsic, form) in [
            (false, Form::VectorIntrinsic),
            (true, Form::VectorExtrinsic),
        ] {
            for _ in 0..100 {
                let a = free_angles(k, &mut rng);
                let m = k.compose(form, Angles::from(a));
                let r = Rotation3::from_matrix_unchecked(m);
                let (theirs, observable) = r.euler_angles_ordered(axes, extrinsic);
                assert!(observable);
                let d = k.decompose(form, &r).unwrap();
                assert_angles(d.angles.to_array(), theirs, 1e-12, &format!("{k} {form}"));
                assert_angles(theirs, a, 1e-12, &format!("{k} {form} round trip"));
            }
        }
    }
}

/// The examples: a nalgebra user decomposing in the vector forms
/// gets nalgebra's angles; the default (frame) form gives the transpose's.
#[test]
fn a_nalgebra_user_gets_the_angles_of_the_map() {
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), 0.4);
    let d = Xyz::decompose(VectorIntrinsic, &rx).unwrap();
    assert!((d.angles.a1 - 0.4f64).abs() < 1e-15);
    let d = Xyz::decompose(FrameIntrinsic, &rx).unwrap();
    assert!((d.angles.a1 + 0.4f64).abs() < 1e-15);
    let a = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), -0.2)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), 1.1);
    let d = Zxy::decompose(VectorIntrinsic, &a).unwrap();
    assert_angles(d.angles.to_array(), [0.3, -0.2, 1.1], 1e-15, "ZXY");
    // The same rotation as a quaternion.
    let q = UnitQuaternion::from_rotation_matrix(&a);
    let d = Zxy::decompose(VectorIntrinsic, &q).unwrap();
    assert_angles(
        d.angles.to_array(),
        [0.3, -0.2, 1.1],
        1e-15,
        "ZXY quaternion",
    );
}

/// `rotseq::scipy`: upper case intrinsic, lower case extrinsic, both vector
/// forms; mixed case and bad strings refused with the reason.
#[test]
fn scipy_strings_map_to_sequence_and_form() {
    for k in SequenceKind::ALL {
        let up = k.name();
        let low = up.to_ascii_lowercase();
        assert_eq!(rotseq::scipy(up).unwrap(), (k, Form::VectorIntrinsic));
        assert_eq!(rotseq::scipy(&low).unwrap(), (k, Form::VectorExtrinsic));
        assert_eq!(
            interop::to_scipy(k, Form::VectorIntrinsic).as_deref(),
            Some(up)
        );
        assert_eq!(interop::to_scipy(k, Form::VectorExtrinsic), Some(low));
        assert_eq!(interop::to_scipy(k, Form::FrameIntrinsic), None);
    }
    assert_eq!(
        rotseq::scipy(" z-x-y ").unwrap(),
        (SequenceKind::Zxy, Form::VectorExtrinsic)
    );
    let e = rotseq::scipy("zXy").unwrap_err().to_string();
    assert!(e.contains("mixes upper case"), "{e}");
    let e = rotseq::scipy("zxx").unwrap_err().to_string();
    assert!(e.contains("follows itself"), "{e}");
}

/// The glam feature's types in and out; f32 and f64.
#[test]
fn glam_types_in_and_out() {
    let mut rng = Rng(15);
    for (k, f) in all_forms() {
        for _ in 0..20 {
            let a = free_angles(k, &mut rng);
            let want = k.compose_rows(f, Angles::from(a));
            let m: DMat3 = k.compose_as(f, Angles::from(a));
            assert!(max_diff(&rows_of_dmat3(&m), &want) < 1e-15);
            assert_angles(
                k.decompose(f, &m).unwrap().angles.to_array(),
                a,
                1e-13,
                "DMat3",
            );
            let q: DQuat = k.compose_as(f, Angles::from(a));
            assert!(max_diff(&rows_of_dmat3(&DMat3::from_quat(q)), &want) < 1e-14);
            assert_angles(
                k.decompose(f, &q).unwrap().angles.to_array(),
                a,
                1e-13,
                "DQuat",
            );
            let a32 = Angles::new(a[0] as f32, a[1] as f32, a[2] as f32);
            let m32: Mat3 = k.compose_as(f, a32);
            let q32: Quat = k.compose_as(f, a32);
            for got in [
                k.decompose(f, &m32).unwrap().angles,
                k.decompose(f, &q32).unwrap().angles,
            ] {
                let got = got.to_array().map(f64::from);
                assert_angles(got, a, 2e-5, "f32");
            }
        }
    }
}

/// nalgebra quaternions: q and -q give the same angles, a quaternion off
/// the unit sphere is normalised, the zero quaternion is refused.
#[test]
fn quaternions_in_and_out() {
    let mut rng = Rng(16);
    for (k, f) in all_forms() {
        for _ in 0..20 {
            let a = free_angles(k, &mut rng);
            let q: UnitQuaternion<f64> = k.compose_as(f, Angles::from(a));
            let r: Rotation3<f64> = k.compose_as(f, Angles::from(a));
            assert!((q.to_rotation_matrix().matrix() - r.matrix()).abs().max() < 1e-15);
            let neg = Quaternion::from(-q.into_inner().coords);
            let scaled = q.into_inner() * 3.0;
            for input in [q.into_inner(), neg, scaled] {
                let d = k.decompose(f, &input).unwrap();
                assert_angles(d.angles.to_array(), a, 1e-13, "quaternion");
            }
        }
    }
    let zero = Quaternion::new(0.0f64, 0.0, 0.0, 0.0);
    assert!(matches!(
        Zxy::decompose(FrameIntrinsic, &zero),
        Err(RotationError::NonFinite { .. })
    ));
    let d = Zxy::decompose_unchecked(FrameIntrinsic, &zero);
    assert!(d.angles.to_array().iter().any(|a| a.is_nan()));
}

/// mint's types in and out.
#[test]
fn mint_types_in_and_out() {
    let a = Angles::new(0.3, -0.2, 1.1);
    let rows = Zxy::compose_rows(VectorIntrinsic, a);
    let rm: mint::RowMatrix3<f64> = Zxy::compose_as(VectorIntrinsic, a);
    let cm: mint::ColumnMatrix3<f64> = Zxy::compose_as(VectorIntrinsic, a);
    let q: mint::Quaternion<f64> = Zxy::compose_as(VectorIntrinsic, a);
    assert_eq!([rm.x.x, rm.x.y, rm.x.z], rows[0]);
    assert_eq!(
        [cm.x.x, cm.x.y, cm.x.z],
        [rows[0][0], rows[1][0], rows[2][0]]
    );
    // glam reads mint's quaternion the same way.
    let g = DQuat::from_xyzw(q.v.x, q.v.y, q.v.z, q.s);
    assert!(max_diff(&rows_of_dmat3(&DMat3::from_quat(g)), &rows) < 1e-15);
    for d in [
        Zxy::decompose(VectorIntrinsic, &rm).unwrap(),
        Zxy::decompose(VectorIntrinsic, &cm).unwrap(),
        Zxy::decompose(VectorIntrinsic, &q).unwrap(),
    ] {
        assert_angles(d.angles.to_array(), [0.3, -0.2, 1.1], 1e-15, "mint");
    }
}

/// Batch over the caller's own types equals the scalar checked path on
/// each element, for all 48 forms; 600 elements so that the copied types
/// cross block boundaries.
#[test]
fn batch_over_user_types_matches_scalar() {
    let mut rng = Rng(17);
    for (k, f) in all_forms() {
        let angles: Vec<[f64; 3]> = (0..600).map(|_| free_angles(k, &mut rng)).collect();
        let ms: Vec<Matrix3<f64>> = angles
            .iter()
            .map(|a| k.compose(f, Angles::from(*a)))
            .collect();
        let rs: Vec<Rotation3<f64>> = ms
            .iter()
            .map(|m| Rotation3::from_matrix_unchecked(*m))
            .collect();
        let gs: Vec<DMat3> = angles
            .iter()
            .map(|a| k.compose_as(f, Angles::from(*a)))
            .collect();
        let qs: Vec<UnitQuaternion<f64>> = angles
            .iter()
            .map(|a| k.compose_as(f, Angles::from(*a)))
            .collect();
        let gq: Vec<DQuat> = angles
            .iter()
            .map(|a| k.compose_as(f, Angles::from(*a)))
            .collect();
        let mm: Vec<mint::ColumnMatrix3<f64>> = angles
            .iter()
            .map(|a| k.compose_as(f, Angles::from(*a)))
            .collect();
        let mut out = batch::buffer(ms.len());
        let check = |out: &[rotseq::Decomposition<f64>], what: &str| {
            for (i, (o, m)) in out.iter().zip(&ms).enumerate() {
                let want = k.decompose(f, m).unwrap();
                assert_angles(
                    o.angles.to_array(),
                    want.angles.to_array(),
                    1e-13,
                    &format!("{k} {f} {what} [{i}]"),
                );
                assert_angles(
                    o.angles.to_array(),
                    angles[i],
                    1e-12,
                    &format!("{k} {f} {what} [{i}] truth"),
                );
            }
        };
        k.decompose_batch_of(f, &ms, &mut out).unwrap();
        check(&out, "Matrix3");
        k.decompose_batch_of(f, &rs, &mut out).unwrap();
        check(&out, "Rotation3");
        k.decompose_batch_of(f, &gs, &mut out).unwrap();
        check(&out, "DMat3");
        k.decompose_batch_of(f, &qs, &mut out).unwrap();
        check(&out, "UnitQuaternion");
        k.decompose_batch_of(f, &gq, &mut out).unwrap();
        check(&out, "DQuat");
        k.decompose_batch_of(f, &mm, &mut out).unwrap();
        check(&out, "mint");
        let rows: Vec<M3> = ms.iter().map(rows_of).collect();
        k.decompose_batch_of(f, &rows, &mut out).unwrap();
        check(&out, "rows");
    }
}

/// The f32 batch, through the type path, and the length check.
#[test]
fn batch_f32_user_types_and_length_mismatch() {
    let mut rng = Rng(18);
    let angles: Vec<[f64; 3]> = (0..300)
        .map(|_| free_angles(SequenceKind::Zxy, &mut rng))
        .collect();
    let a32 = |a: &[f64; 3]| Angles::new(a[0] as f32, a[1] as f32, a[2] as f32);
    let ms: Vec<Matrix3<f32>> = angles
        .iter()
        .map(|a| Zxy::compose(FrameIntrinsic, a32(a)))
        .collect();
    let qs: Vec<UnitQuaternion<f32>> = angles
        .iter()
        .map(|a| Zxy::compose_as(FrameIntrinsic, a32(a)))
        .collect();
    let gs: Vec<Mat3> = angles
        .iter()
        .map(|a| Zxy::compose_as(FrameIntrinsic, a32(a)))
        .collect();
    let mut out = batch::buffer::<f32>(ms.len());
    for run in 0..3 {
        match run {
            0 => Zxy::decompose_batch_of(FrameIntrinsic, &ms, &mut out),
            1 => Zxy::decompose_batch_of(FrameIntrinsic, &qs, &mut out),
            _ => Zxy::decompose_batch_of(FrameIntrinsic, &gs, &mut out),
        }
        .unwrap();
        for (o, a) in out.iter().zip(&angles) {
            assert_angles(o.angles.to_array().map(f64::from), *a, 2e-5, "f32 batch");
        }
    }
    let mut short = batch::buffer::<f64>(2);
    let three = vec![Matrix3::<f64>::identity(); 3];
    let e = Zxy::decompose_batch_of(FrameIntrinsic, &three, &mut short).unwrap_err();
    assert_eq!((e.input, e.output), (3, 2));
}

/// Why the nalgebra row says "Cardan sequences only": `euler_angles_ordered`
/// of nalgebra 0.34 and 0.35 panics for a proper Euler sequence (it asserts
/// that the first and third axes are perpendicular).
#[test]
fn nalgebra_euler_angles_ordered_refuses_proper_euler() {
    let unit = |i: usize| Unit::new_unchecked(Vector3::from_fn(|r, _| f64::from(r == i)));
    let r = Rotation3::from_matrix_unchecked(rotseq::Zxz::compose(
        VectorIntrinsic,
        Angles::new(0.3, 1.0, -0.5),
    ));
    let axes = axis_indices(SequenceKind::Zxz).map(unit);
    let panicked = std::panic::catch_unwind(|| r.euler_angles_ordered(axes, false)).is_err();
    assert!(panicked);
}

/// The map is written once (core/src/interop/map.md, on the crate root
/// page) and docs/CONVENTIONS.md carries the same text.
#[test]
fn conventions_md_carries_the_map() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let map = std::fs::read_to_string(format!("{root}/core/src/interop/map.md")).unwrap();
    let conv = std::fs::read_to_string(format!("{root}/docs/CONVENTIONS.md")).unwrap();
    let body = map.split_once('\n').unwrap().1;
    assert!(conv.contains("## Other libraries' conventions\n"));
    assert!(
        conv.contains(body),
        "docs/CONVENTIONS.md differs from core/src/interop/map.md"
    );
}

/// The rayon split of the batch over user types: the same results as the
/// serial call, over several blocks of `PAR_BLOCK`.
#[test]
fn par_batch_over_user_types_matches_serial() {
    let mut rng = Rng(19);
    let n = 3 * batch::PAR_BLOCK + 17;
    let qs: Vec<UnitQuaternion<f64>> = (0..n)
        .map(|_| {
            Zxy::compose_as(
                FrameIntrinsic,
                Angles::from(free_angles(SequenceKind::Zxy, &mut rng)),
            )
        })
        .collect();
    let mut serial = batch::buffer(n);
    let mut par = batch::buffer(n);
    Zxy::decompose_batch_of(FrameIntrinsic, &qs, &mut serial).unwrap();
    Zxy::par_decompose_batch_of(FrameIntrinsic, &qs, &mut par).unwrap();
    assert_eq!(serial, par);
    let e = Zxy::par_decompose_batch_of(FrameIntrinsic, &qs[1..], &mut par).unwrap_err();
    assert_eq!((e.input, e.output), (n - 1, n));
}
