//! The generated compose and decompose for all 12 sequences x 4 forms,
//! against the plain implementation and the conventions.

use rotseq::{Angles, Form, Lock, SequenceKind};
use rotseq_tests::plain::{self, angle_diff, max_diff};
use rotseq_tests::{Rng, all_forms, axis_indices, compose, near_lock_with_noise, singular_middles};
use std::f64::consts::{FRAC_PI_2, PI};

const EPS: f64 = f64::EPSILON;

#[test]
fn compose_equals_the_product_of_elementary_matrices() {
    for (k, f) in all_forms() {
        for i in -12..=12 {
            for j in -12..=12 {
                let a = [
                    f64::from(i) * PI / 12.0,
                    f64::from(j) * PI / 12.0,
                    0.3 - f64::from(i * j) * 0.01,
                ];
                let want = plain::compose(axis_indices(k), f, a);
                let got = compose(k, f, a);
                assert!(max_diff(&want, &got) <= 4.0 * EPS, "{k} {f} {a:?}");
            }
        }
    }
}

#[test]
fn frame_is_vector_transposed_and_extrinsic_is_reversed_intrinsic() {
    let a = [0.7, -0.4, 2.1];
    for k in SequenceKind::ALL {
        let [x, y, z] = k.axes();
        let rev: SequenceKind = format!("{:?}{:?}{:?}", z, y, x).parse().unwrap();
        let fi = compose(k, Form::FrameIntrinsic, a);
        let fe = compose(k, Form::FrameExtrinsic, a);
        let vi = compose(k, Form::VectorIntrinsic, a);
        let ve = compose(k, Form::VectorExtrinsic, a);
        assert!(max_diff(&fi, &plain::transpose(&vi)) == 0.0, "{k}");
        assert!(max_diff(&fe, &plain::transpose(&ve)) == 0.0, "{k}");
        let r = [a[2], a[1], a[0]];
        assert!(
            max_diff(&fe, &compose(rev, Form::FrameIntrinsic, r)) <= 2.0 * EPS,
            "{k}"
        );
        assert!(
            max_diff(&ve, &compose(rev, Form::VectorIntrinsic, r)) <= 2.0 * EPS,
            "{k}"
        );
    }
}

/// glam's sweep: every angle over -180..180 degrees in 15 degree steps,
/// the singular middle angles included.
#[test]
fn sweep_recovers_angles_or_the_lock_combination() {
    for (k, f) in all_forms() {
        for i in -12..=12 {
            for j in -12..=12 {
                for l in -12..=12 {
                    let deg = |n: i32| f64::from(n) * 15.0;
                    let a = Angles::from_degrees(deg(i), deg(j), deg(l));
                    let m = compose(k, f, a.to_array());
                    let d = k.decompose(f, &m).expect("a rotation");
                    let b = d.angles;
                    // Rebuilds the input.
                    let back = compose(k, f, b.to_array());
                    assert!(max_diff(&m, &back) <= 4.0 * EPS, "{k} {f} {a:?} -> {b:?}");
                    // Ranges.
                    if k.is_euler() {
                        assert!((0.0..=PI).contains(&b.a2));
                    } else {
                        assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&b.a2));
                    }
                    for x in [b.a1, b.a3] {
                        assert!(x > -PI && x <= PI, "{k} {f} {b:?}");
                    }
                    // Angles in range come back as they were.
                    let in_range = if k.is_euler() {
                        a.a2 > 0.0 && a.a2 < PI
                    } else {
                        a.a2.abs() < FRAC_PI_2 - 1e-9
                    };
                    match d.lock {
                        Lock::Free if in_range => {
                            assert!(angle_diff(a.a1, b.a1).abs() < 1e-12, "{k} {f} {a:?} {b:?}");
                            assert!((a.a2 - b.a2).abs() < 1e-12, "{k} {f} {a:?} {b:?}");
                            assert!(angle_diff(a.a3, b.a3).abs() < 1e-12, "{k} {f} {a:?} {b:?}");
                        }
                        Lock::Free => {}
                        Lock::Locked { value, .. } => {
                            assert_eq!(b.a3, 0.0);
                            assert_eq!(value, b.a1);
                            assert!(d.singularity_distance <= 2.0 * EPS);
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn exact_lock_is_reported_with_the_combination() {
    for (k, f) in all_forms() {
        for (n, a2) in singular_middles(k).into_iter().enumerate() {
            let (a1, a3) = (0.9, -0.35);
            let m = compose(k, f, [a1, a2, a3]);
            let d = k.decompose(f, &m).unwrap();
            let Lock::Locked {
                at,
                combination,
                value,
            } = d.lock
            else {
                panic!("{k} {f} at {a2} not locked: {d:?}");
            };
            let want_at = match (k.is_euler(), n) {
                (false, 0) => rotseq::LockAt::HalfPi,
                (false, _) => rotseq::LockAt::MinusHalfPi,
                (true, 0) => rotseq::LockAt::Zero,
                (true, _) => rotseq::LockAt::Pi,
            };
            assert_eq!(at, want_at);
            let want = match combination {
                rotseq::Combination::Sum => a1 + a3,
                rotseq::Combination::Difference => a1 - a3,
            };
            assert!(
                angle_diff(value, want).abs() < 1e-12,
                "{k} {f} {combination:?}"
            );
            let back = compose(k, f, d.angles.to_array());
            assert!(max_diff(&m, &back) <= 4.0 * EPS);
        }
    }
}

/// Near-lock input with rounding noise in every entry, as M = A (A^T T)
/// computed in floating point: A a random rotation, T a rotation within
/// 1e-13..1e-7 rad of lock.
#[test]
fn near_lock_with_noise_rebuilds_within_a_few_eps() {
    let mut rng = Rng(7);
    let mut worst = 0.0f64;
    for (k, f) in all_forms() {
        for _ in 0..300 {
            let m = near_lock_with_noise(k, f, &mut rng);
            let d = k.decompose(f, &m).unwrap();
            let back = compose(k, f, d.angles.to_array());
            // The documented bound: 4 eps beyond the input's own deviation
            // from orthonormality, which M = A (A^T T) has by construction.
            let dev = rotseq::check::orthonormality_deviation(&m) / EPS;
            let err = max_diff(&m, &back) / EPS;
            worst = worst.max(err - dev);
            assert!(
                err <= 4.0 + dev,
                "{k} {f}: {err} eps, input deviation {dev} eps"
            );
        }
    }
    eprintln!(
        "near lock with noise: worst recomposition error beyond the input deviation {worst:.2} eps"
    );
}

#[test]
fn f32_round_trip() {
    for (k, f) in all_forms() {
        let a = Angles::new(0.4f32, if k.is_euler() { 1.2 } else { -0.6 }, -2.5);
        let m = k.compose_rows(f, a);
        let d = k.decompose(f, &m).unwrap();
        assert!((d.angles.a1 - a.a1).abs() < 1e-5, "{k} {f}");
        assert!((d.angles.a2 - a.a2).abs() < 1e-5, "{k} {f}");
        assert!((d.angles.a3 - a.a3).abs() < 1e-5, "{k} {f}");
    }
}

#[test]
fn type_and_enum_selection_agree() {
    use rotseq::{FrameExtrinsic, Sequence, VectorIntrinsic, Xzx, Zyx};
    let a = Angles::new(0.1, 0.2, 0.3);
    let m1 = Zyx::compose_rows(FrameExtrinsic, a);
    let m2 = SequenceKind::Zyx.compose_rows(Form::FrameExtrinsic, a);
    assert_eq!(m1, m2);
    let m3 = Xzx::compose_rows(VectorIntrinsic, a);
    assert_eq!(
        Xzx::decompose_rows_unchecked(VectorIntrinsic, &m3),
        SequenceKind::Xzx.decompose_rows_unchecked(Form::VectorIntrinsic, &m3)
    );
}
