//! The direct quaternion route (`rotseq::interop::quaternion`): for all 48
//! forms it recovers the angles of quaternions built from elementary
//! rotations (nalgebra's `from_axis_angle`, in the order the conventions'
//! table gives each form), agrees with the matrix route (quaternion ->
//! matrix -> generated decomposition) in angles and lock state, decides
//! lock on the true distance, and refuses what the matrix route refuses.

use glam::DQuat;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use rotseq::interop::quaternion::{self, QuaternionInput};
use rotseq::interop::quaternion_rows;
use rotseq::{
    Decomposition, Form, Lock, Real, RotationError, Sequence, SequenceKind, VectorIntrinsic, Zxy,
    check,
};
use rotseq_tests::plain::angle_diff;
use rotseq_tests::{Rng, all_forms, axis_indices, free_angles, singular_middles};
use std::f64::consts::PI;

/// The quaternion of `a` in `form`, from elementary rotations: V_e(a) is
/// the rotation by a about e, R_e(a) = V_e(-a); frame intrinsic
/// T = R3 R2 R1, frame extrinsic R1 R2 R3, vector intrinsic V1 V2 V3,
/// vector extrinsic V3 V2 V1 (docs/CONVENTIONS.md, "The four forms").
fn built(k: SequenceKind, form: Form, a: [f64; 3]) -> UnitQuaternion<f64> {
    let sign = if form.is_vector() { 1.0 } else { -1.0 };
    let e: Vec<UnitQuaternion<f64>> = axis_indices(k)
        .iter()
        .zip(a)
        .map(|(&i, x)| {
            let mut v = Vector3::zeros();
            v[i] = 1.0;
            UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_unchecked(v), sign * x)
        })
        .collect();
    match form {
        Form::VectorIntrinsic | Form::FrameExtrinsic => e[0] * e[1] * e[2],
        Form::VectorExtrinsic | Form::FrameIntrinsic => e[2] * e[1] * e[0],
    }
}

fn wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let c = q.as_ref().coords;
    [c[3], c[0], c[1], c[2]]
}

fn direct<T: Real>(k: SequenceKind, f: Form, q: [T; 4]) -> Decomposition<T> {
    quaternion::decompose_kind_unchecked(k, f, &q)
}

fn matrix<T: Real>(k: SequenceKind, f: Form, q: [T; 4]) -> Decomposition<T> {
    k.decompose_unchecked(f, &quaternion_rows(q[0], q[1], q[2], q[3]))
}

/// Away from lock the direct route gives back the angles the quaternion
/// was built from, for q, -q and a multiple of q, in all 48 forms: the
/// form -> (conjugate, reverse) mapping and the parity signs are right.
#[test]
fn recovers_the_built_angles_in_all_48_forms() {
    let mut rng = Rng(1);
    for (k, f) in all_forms() {
        for _ in 0..300 {
            let a = free_angles(k, &mut rng);
            let q = wxyz(&built(k, f, a));
            for scale in [1.0, -1.0, 3.5, -1e-3] {
                let d = direct(k, f, q.map(|x| x * scale));
                assert_eq!(d.lock, Lock::Free, "{k:?} {f:?}");
                assert_eq!(d.is_euler(), k.is_euler());
                for (i, (got, want)) in d.angles.to_array().iter().zip(a).enumerate() {
                    assert!(
                        angle_diff(*got, want).abs() < 1e-13,
                        "{k:?} {f:?} scale {scale}: a{} {got} vs {want}",
                        i + 1
                    );
                }
                // a2's range, and h = |cos a2| or sin a2.
                let h = if k.is_euler() { a[1].sin() } else { a[1].cos() };
                assert!((d.singularity_distance - h).abs() < 1e-14);
            }
        }
    }
}

/// On uniform random quaternions both routes give the same rotation: a2
/// to a few eps, each outer angle to a few eps over h (its conditioning),
/// and both free of lock.
#[test]
fn agrees_with_the_matrix_route_f64_and_f32() {
    let mut rng = Rng(2);
    for (k, f) in all_forms() {
        for _ in 0..500 {
            let a = [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)];
            let q = wxyz(&built(k, f, a));
            let (dd, dm) = (direct(k, f, q), matrix(k, f, q));
            let h = dd.singularity_distance;
            assert!((h - dm.singularity_distance).abs() < 8.0 * f64::EPSILON);
            assert!((dd.angles.a2 - dm.angles.a2).abs() < 8.0 * f64::EPSILON);
            assert!(h * angle_diff(dd.angles.a1, dm.angles.a1).abs() < 8.0 * f64::EPSILON);
            assert!(h * angle_diff(dd.angles.a3, dm.angles.a3).abs() < 8.0 * f64::EPSILON);
            let q32 = q.map(|x| x as f32);
            let (dd, dm) = (direct(k, f, q32), matrix(k, f, q32));
            let e = f64::from(f32::EPSILON);
            let h = f64::from(dd.singularity_distance);
            assert!(f64::from((dd.angles.a2 - dm.angles.a2).abs()) < 8.0 * e);
            let d1 = angle_diff(f64::from(dd.angles.a1), f64::from(dm.angles.a1));
            let d3 = angle_diff(f64::from(dd.angles.a3), f64::from(dm.angles.a3));
            assert!(h * d1.abs() < 8.0 * e, "{k:?} {f:?} f32 a1");
            assert!(h * d3.abs() < 8.0 * e, "{k:?} {f:?} f32 a3");
        }
    }
}

/// At lock (the middle angle built exactly at a singular value) the
/// direct route reports the same singular value and combination as the
/// matrix route, a3 = 0, and a1 = the built angles' a1 + a3 or a1 - a3.
/// Where only the matrix route is free, its distance is within its own
/// rounding (a few eps) of the threshold while the direct route's is
/// below it.
#[test]
fn lock_is_reported_as_the_matrix_route_reports_it() {
    let mut rng = Rng(3);
    let eps = f64::EPSILON;
    let mut both = 0;
    for (k, f) in all_forms() {
        for (i, mid) in singular_middles(k).into_iter().enumerate() {
            for _ in 0..200 {
                let a = [rng.range(-PI, PI), mid, rng.range(-PI, PI)];
                let q = wxyz(&built(k, f, a));
                let (dd, dm) = (direct(k, f, q), matrix(k, f, q));
                let Lock::Locked {
                    at,
                    combination,
                    value,
                } = dd.lock
                else {
                    panic!(
                        "{k:?} {f:?} at {mid}: free, h = {}",
                        dd.singularity_distance
                    );
                };
                assert_eq!(dd.angles.a3, 0.0);
                assert_eq!(value, dd.angles.a1);
                let want = match combination {
                    rotseq::Combination::Sum => a[0] + a[2],
                    rotseq::Combination::Difference => a[0] - a[2],
                };
                assert!(angle_diff(value, want).abs() < 1e-14, "{k:?} {f:?}");
                assert!(value > -PI && value <= PI);
                match dm.lock {
                    Lock::Locked {
                        at: at_m,
                        combination: c_m,
                        value: v_m,
                    } => {
                        both += 1;
                        assert_eq!((at, combination), (at_m, c_m), "{k:?} {f:?} #{i}");
                        assert!(angle_diff(value, v_m).abs() < 8.0 * eps);
                    }
                    Lock::Free => {
                        assert!(dd.singularity_distance <= 2.0 * eps);
                        assert!(dm.singularity_distance <= 6.0 * eps, "{k:?} {f:?}");
                    }
                }
            }
        }
    }
    // Most exact-lock inputs are locked on both routes.
    assert!(both > 48 * 2 * 200 * 9 / 10, "{both}");
}

/// The lock decision follows the true distance to the singularity: f32
/// quaternions built around the threshold (0.5 to 4 times 2 eps), their
/// true distance read in f64 (the f64 matrix route on the same f32
/// components, exact to f32's precision). The direct route is locked
/// exactly when that distance is at most `LOCK_THRESHOLD`, except within
/// 1e-4 relative of it; the matrix route in f32, whose distance carries
/// the entries' absolute rounding, misses by up to an eps.
#[test]
fn lock_decision_follows_the_true_distance() {
    let mut rng = Rng(4);
    let t = f64::from(f32::LOCK_THRESHOLD);
    let (mut locked, mut free, mut matrix_wrong) = (0, 0, 0);
    for (k, f) in all_forms() {
        for _ in 0..400 {
            let d = t * rng.range(0.5, 4.0);
            let mid = singular_middles(k)[usize::from(rng.unit() < 0.5)];
            let off = if k.is_euler() {
                if mid == 0.0 { d } else { -d }
            } else if mid > 0.0 {
                -d
            } else {
                d
            };
            let a = [rng.range(-PI, PI), mid + off, rng.range(-PI, PI)];
            let q32 = wxyz(&built(k, f, a)).map(|x| x as f32);
            let truth = matrix(k, f, q32.map(f64::from)).singularity_distance;
            if (truth - t).abs() < 1e-4 * t {
                continue;
            }
            let dd = direct(k, f, q32);
            assert_eq!(
                dd.lock.is_locked(),
                truth <= t,
                "{k:?} {f:?}: true distance {truth:e}, direct {:e}",
                dd.singularity_distance
            );
            if dd.lock.is_locked() {
                locked += 1;
            } else {
                free += 1;
            }
            if matrix(k, f, q32).lock.is_locked() != (truth <= t) {
                matrix_wrong += 1;
            }
        }
    }
    assert!(locked > 1000 && free > 1000, "{locked} {free}");
    // The test discriminates: the matrix route gets many of these wrong.
    assert!(matrix_wrong > 100, "{matrix_wrong}");
}

/// A finite quaternion's matrix is orthonormal to within 16 eps whatever
/// its norm (the bound `quaternion::decompose_with_tolerance` relies on to
/// accept without forming the matrix), with a positive determinant.
#[test]
fn quaternion_matrix_deviation_is_small() {
    let mut rng = Rng(5);
    for _ in 0..20000 {
        let q: [f64; 4] = std::array::from_fn(|_| rng.range(-1.0, 1.0));
        let s64 = 10f64.powf(rng.range(-150.0, 150.0));
        let m = quaternion_rows(q[0] * s64, q[1] * s64, q[2] * s64, q[3] * s64);
        assert!(check::orthonormality_deviation(&m) <= 16.0 * f64::EPSILON);
        assert!(rotseq::check_rotation(&m, 16.0 * f64::EPSILON).is_ok());
        let s32 = 10f32.powf(rng.range(-15.0, 15.0) as f32);
        let q32 = q.map(|x| x as f32 * s32);
        let m = quaternion_rows(q32[0], q32[1], q32[2], q32[3]);
        assert!(check::orthonormality_deviation(&m) <= 16.0 * f32::EPSILON);
        assert!(rotseq::check_rotation(&m, 16.0 * f32::EPSILON).is_ok());
    }
}

/// The checked direct route refuses what the matrix route refuses, with
/// the same error, and accepts what it accepts; a finite quaternion whose
/// squared norm under- or overflows is decomposed as the same quaternion
/// scaled to unit size (the matrix route refused or misread those).
#[test]
fn checked_route_refuses_as_the_matrix_route() {
    let refused: [[f64; 4]; 4] = [
        [0.0, 0.0, 0.0, 0.0],
        [f64::NAN, 0.0, 0.0, 1.0],
        [1.0, f64::INFINITY, 0.0, 0.0],
        [1.0, 0.0, f64::NEG_INFINITY, 0.0],
    ];
    let accepted: [[f64; 4]; 3] = [
        [0.3, -0.1, 0.7, 0.2],
        [1e150, 0.5e150, 0.0, -1e150],
        [1e-150, 0.0, 1e-150, 0.0],
    ];
    for tol in [1e-6, 1e-15, 0.0] {
        for q in refused {
            let want = Zxy::decompose_with_tolerance(
                VectorIntrinsic,
                &quaternion_rows(q[0], q[1], q[2], q[3]),
                tol,
            )
            .unwrap_err();
            let got =
                quaternion::decompose_with_tolerance::<Zxy, _, _, _>(VectorIntrinsic, &q, tol);
            assert_eq!(got, Err(want), "{q:?} tol {tol}");
        }
        for q in accepted {
            let want = Zxy::decompose_with_tolerance(
                VectorIntrinsic,
                &quaternion_rows(q[0], q[1], q[2], q[3]),
                tol,
            );
            let got =
                quaternion::decompose_with_tolerance::<Zxy, _, _, _>(VectorIntrinsic, &q, tol);
            match (&want, &got) {
                (Err(a), Err(b)) => assert_eq!(a, b, "{q:?} tol {tol}"),
                (Ok(a), Ok(b)) => {
                    assert!((a.angles.a2 - b.angles.a2).abs() < 1e-15, "{q:?}");
                }
                _ => panic!("{q:?} tol {tol}: matrix {want:?}, direct {got:?}"),
            }
        }
    }
    // Norms that under- or overflow: the unit quaternion's angles. For
    // (1, 1, 0, 0) / sqrt 2, a quarter turn about x: ZXY vector intrinsic
    // (0, pi/2, 0), at lock (a2 = pi/2), so a1 = a1 + a3 = 0.
    for s in [1e200, 1e-170, -1e-300] {
        let q = [s, s, 0.0, 0.0];
        let d = quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, &q).unwrap();
        assert!((d.angles.a2 - PI / 2.0).abs() < 1e-15, "{s}: {d:?}");
        assert!(
            d.angles.a1.abs() < 1e-15 && d.angles.a3 == 0.0,
            "{s}: {d:?}"
        );
        assert!(d.lock.is_locked());
    }
    let zero = quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, &[0.0f32; 4]);
    assert!(matches!(zero, Err(RotationError::NonFinite { .. })));
    // Unchecked, the zero quaternion and a NaN component give NaN, not
    // plausible angles; no input panics.
    for q in refused {
        let d = quaternion::decompose_unchecked::<Zxy, _, _, _>(VectorIntrinsic, &q);
        if q[0] == 0.0 || q[0].is_nan() {
            assert!(
                d.angles.a2.is_nan() && d.singularity_distance.is_nan(),
                "{q:?}"
            );
        }
    }
}

/// nalgebra's, glam's and mint's quaternions are read as `[w, x, y, z]`,
/// the same rotation the matrix route reads.
#[test]
fn library_quaternions_are_read_as_their_rotation() {
    let a = [0.3, -0.2, 1.1];
    let q = built(SequenceKind::Zxy, Form::VectorIntrinsic, a);
    let g = DQuat::from_xyzw(q.i, q.j, q.k, q.w);
    let m: mint::Quaternion<f64> = mint::Quaternion {
        v: mint::Vector3 {
            x: q.i,
            y: q.j,
            z: q.k,
        },
        s: q.w,
    };
    let plain: Quaternion<f64> = q.into_inner();
    for c in [q.wxyz(), plain.wxyz(), g.wxyz(), m.wxyz()] {
        assert_eq!(c, wxyz(&q));
        let d = quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, &c).unwrap();
        for (got, want) in d.angles.to_array().iter().zip(a) {
            assert!((got - want).abs() < 1e-15);
        }
    }
    let g32 = glam::Quat::from_euler(glam::EulerRot::ZXY, 0.3, -0.2, 1.1);
    let d = quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, &g32).unwrap();
    assert!((d.angles.a1 - 0.3).abs() < 1e-6 && (d.angles.a3 - 1.1).abs() < 1e-6);
}

/// `Sequence::decompose` and `SequenceKind::decompose` of a quaternion type
/// take the direct route: bit for bit the `interop::quaternion` result.
#[test]
fn sequence_decompose_of_a_quaternion_takes_the_direct_route() {
    let mut rng = Rng(6);
    for (k, f) in all_forms() {
        for _ in 0..50 {
            let a = [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)];
            let q = built(k, f, a);
            let want = quaternion::decompose_kind_unchecked(k, f, &wxyz(&q));
            assert_eq!(k.decompose(f, &q).unwrap(), want, "{k:?} {f:?}");
            assert_eq!(k.decompose_unchecked(f, &q), want);
            let g = DQuat::from_xyzw(q.i, q.j, q.k, q.w);
            assert_eq!(k.decompose(f, &g).unwrap(), want);
            assert_eq!(k.decompose(f, &q.into_inner()).unwrap(), want);
        }
    }
    let q = built(SequenceKind::Zxy, Form::VectorIntrinsic, [0.3, -0.2, 1.1]);
    let want = quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, &q).unwrap();
    assert_eq!(Zxy::decompose(VectorIntrinsic, &q).unwrap(), want);
    assert_eq!(Zxy::decompose_unchecked(VectorIntrinsic, &q), want);
    // A matrix still takes the generated decomposition.
    let m = quaternion_rows(q.w, q.i, q.j, q.k);
    assert_eq!(
        Zxy::decompose(VectorIntrinsic, &m).unwrap(),
        Zxy::decompose_rows_unchecked(VectorIntrinsic, &m)
    );
}
