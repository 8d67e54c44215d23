//! The downstream crate's own sequences (defined in `src/lib.rs` with
//! `rotseq::sequence!`) behave like the built-in ones and carry their names.

use rotseq::{Angles, FrameIntrinsic, Lock, Sequence, SequenceKind, Yxy, Zxy};
use rotseq_tests::{Hip, Thoracohumeral, ThoracohumeralAngles};

#[test]
fn named_sequence_uses_the_same_generated_code() {
    let a = Angles::new(0.4, 1.1, -0.7);
    assert_eq!(
        Thoracohumeral::compose_rows(FrameIntrinsic, a),
        Yxy::compose_rows(FrameIntrinsic, a)
    );
    assert_eq!(
        Hip::compose_rows(FrameIntrinsic, a),
        Zxy::compose_rows(FrameIntrinsic, a)
    );
    assert_eq!(Thoracohumeral::KIND, SequenceKind::Yxy);
    assert_eq!(Thoracohumeral::NAME, "YXY");
}

#[test]
fn named_angles_round_trip() {
    let m = Thoracohumeral::compose(FrameIntrinsic, Angles::new(0.25, 1.5, -0.5));
    let d = Thoracohumeral::decompose(FrameIntrinsic, &m).unwrap();
    let named = ThoracohumeralAngles::from(d.angles);
    assert!((named.plane_of_elevation - 0.25f64).abs() < 1e-14);
    assert!((named.elevation - 1.5f64).abs() < 1e-14);
    assert!((named.axial_rotation + 0.5f64).abs() < 1e-14);
    let back: Angles<f64> = named.into();
    assert_eq!(back, d.angles);
}

#[test]
fn formulas_use_the_angle_names() {
    assert_eq!(
        Thoracohumeral::ANGLE_NAMES,
        ["plane_of_elevation", "elevation", "axial_rotation"]
    );
    let text = Thoracohumeral::formula_text(rotseq::Form::FrameIntrinsic);
    assert!(text.contains("cos(elevation)"), "{text}");
    assert!(text.contains("lock elevation = 0: plane_of_elevation + axial_rotation = atan2("));
    assert!(!text.contains("theta"));
    // Same structure as the built-in, only the names differ.
    let builtin = Yxy::formula_text(rotseq::Form::FrameIntrinsic)
        .replace("theta", "elevation")
        .replace("phi", "plane_of_elevation")
        .replace("psi", "axial_rotation");
    assert_eq!(text, builtin);
    assert_eq!(Hip::ANGLE_NAMES, ["phi", "theta", "psi"]);
}

/// The ISB shoulder sequence locks with the arm hanging at rest
/// (elevation 0): the lock state says so.
#[test]
fn arm_at_rest_is_gimbal_lock() {
    let m = Thoracohumeral::compose(FrameIntrinsic, Angles::new(0.3, 0.0, 0.2));
    let d = Thoracohumeral::decompose(FrameIntrinsic, &m).unwrap();
    match d.lock {
        Lock::Locked {
            at,
            combination,
            value,
        } => {
            assert_eq!(at, rotseq::LockAt::Zero);
            assert_eq!(combination, rotseq::Combination::Sum);
            assert!((value - 0.5f64).abs() < 1e-15);
        }
        Lock::Free => panic!("expected lock at rest: {d:?}"),
    }
}
