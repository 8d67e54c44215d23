//! The library rows of the bad-input catalogue (docs/BAD_INPUT.md): for
//! each kind of bad matrix, what the checked path and the unchecked path
//! do. Each test is named in the catalogue.

use rotseq::{
    Angles, Form, Lock, Real, RotationError, SequenceKind, check::orthonormality_deviation,
};

type M = [[f64; 3]; 3];

fn rot() -> M {
    SequenceKind::Zxy.compose_rows(Form::FrameIntrinsic, Angles::new(0.3, -0.4, 1.1))
}

fn scale(m: &M, k: f64) -> M {
    m.map(|r| r.map(|x| k * x))
}

/// Every one of the 48 forms.
fn forms() -> impl Iterator<Item = (SequenceKind, Form)> {
    SequenceKind::ALL
        .into_iter()
        .flat_map(|k| Form::ALL.into_iter().map(move |f| (k, f)))
}

fn finite(a: Angles<f64>) -> bool {
    a.to_array().iter().all(|x| x.is_finite())
}

#[test]
fn nan_and_infinities_are_refused_at_the_first_entry() {
    for bad in [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (row, col) in (0..3).flat_map(|i| (0..3).map(move |j| (i, j))) {
            let mut m = rot();
            m[row][col] = bad;
            m[2][2] = if (row, col) == (2, 2) { bad } else { f64::NAN };
            let first = if (row, col) < (2, 2) {
                (row, col)
            } else {
                (2, 2)
            };
            for (k, f) in forms() {
                let e = k.decompose(f, &m).unwrap_err();
                assert_eq!(
                    e,
                    RotationError::NonFinite {
                        row: first.0,
                        col: first.1
                    }
                );
                assert!(
                    e.to_string()
                        .contains(&format!("t{}{}", first.0 + 1, first.1 + 1))
                );
                // Unchecked: no panic. An entry the formulas do not read is
                // ignored, so the angles may even be finite.
                let _ = k.decompose_unchecked(f, &m);
            }
        }
        // Every entry non-finite: the unchecked angles are not all finite.
        let m = [[bad; 3]; 3];
        for (k, f) in forms() {
            let u = k.decompose_unchecked(f, &m);
            assert!(!finite(u.angles), "{k} {f}: {u:?}");
        }
    }
}

#[test]
fn subnormal_entries_are_accepted_and_finite() {
    // A rotation whose vanishing entries are subnormal: a rotation to far
    // below the tolerance, decomposed like the exact one.
    let tiny = f64::MIN_POSITIVE / 1024.0;
    let m = [[1.0, tiny, -tiny], [-tiny, 1.0, tiny], [tiny, -tiny, 1.0]];
    for (k, f) in forms() {
        let d = k.decompose(f, &m).unwrap();
        assert!(finite(d.angles));
        let back = k.compose_rows(f, d.angles);
        assert!(max_abs_diff(&back, &m) <= 4.0 * f64::EPSILON, "{k} {f}");
    }
    // All entries subnormal: far from orthonormal, refused; unchecked finite.
    let m = [[tiny; 3]; 3];
    for (k, f) in forms() {
        assert!(matches!(
            k.decompose(f, &m),
            Err(RotationError::NotOrthonormal { .. })
        ));
        assert!(finite(k.decompose_unchecked(f, &m).angles));
    }
}

#[test]
fn huge_values_are_refused_and_unchecked_stays_finite() {
    let big = [f64::MAX, -f64::MAX, 1e300, -1e300, 1e154];
    for &b in &big {
        for m in [
            [[b; 3]; 3],
            [[b, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, b]],
            [[b, -b, b], [b, b, -b], [-b, b, b]],
            scale(&rot(), b),
        ] {
            for (k, f) in forms() {
                match k.decompose(f, &m) {
                    Err(RotationError::NotOrthonormal { deviation, .. }) => {
                        assert!(deviation > 1e-6 || deviation.is_nan(), "{deviation}")
                    }
                    Err(RotationError::Reflection { .. }) => {}
                    other => panic!("{k} {f} {m:?}: {other:?}"),
                }
                let u = k.decompose_unchecked(f, &m);
                assert!(finite(u.angles), "{k} {f} {m:?}: {u:?}");
            }
        }
    }
}

#[test]
fn zero_matrix_is_refused_and_unchecked_reports_lock() {
    let z = [[0.0; 3]; 3];
    for (k, f) in forms() {
        let e = k.decompose(f, &z).unwrap_err();
        assert_eq!(
            e,
            RotationError::NotOrthonormal {
                deviation: 1.0,
                tolerance: 1e-6
            }
        );
        let u = k.decompose_unchecked(f, &z);
        assert!(finite(u.angles));
        assert!(u.lock.is_locked());
        assert_eq!(u.singularity_distance, 0.0);
    }
}

#[test]
fn reflection_is_refused_with_its_determinant() {
    let r = rot();
    let mirror = [r[0], r[1], r[2].map(|x| -x)];
    for m in [mirror, scale(&r, -1.0)] {
        for (k, f) in forms() {
            match k.decompose(f, &m) {
                Err(RotationError::Reflection { determinant }) => {
                    assert!((determinant + 1.0).abs() < 1e-12)
                }
                other => panic!("{other:?}"),
            }
            assert!(
                k.decompose(f, &m)
                    .unwrap_err()
                    .to_string()
                    .contains("reflection")
            );
            // Unchecked: finite angles of some rotation, which cannot be m.
            let u = k.decompose_unchecked(f, &m);
            assert!(finite(u.angles));
            assert!(max_abs_diff(&k.compose_rows(f, u.angles), &m) > 0.1);
        }
    }
}

#[test]
fn scaled_rotation_is_refused_and_unchecked_gives_the_rotations_angles() {
    let r = rot();
    let m = scale(&r, 2.0); // det = 8
    for (k, f) in forms() {
        match k.decompose(f, &m) {
            Err(RotationError::NotOrthonormal {
                deviation,
                tolerance,
            }) => {
                assert!((deviation - 3.0).abs() < 1e-12);
                assert_eq!(tolerance, 1e-6);
            }
            other => panic!("{other:?}"),
        }
        // Every formula is a ratio (atan2 of entries and of sqrt of
        // squares of entries), so a positive scale drops out exactly
        // unless it moves the lock decision.
        let u = k.decompose_unchecked(f, &m);
        let want = k.decompose(f, &r).unwrap();
        for (a, b) in u.angles.to_array().iter().zip(want.angles.to_array()) {
            assert!((a - b).abs() <= 4.0 * f64::EPSILON, "{k} {f}");
        }
    }
}

#[test]
fn sheared_matrix_is_refused() {
    let mut m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    m[0][1] = 0.01; // det = 1, but not orthonormal
    for (k, f) in forms() {
        let e = k.decompose(f, &m).unwrap_err();
        assert!(matches!(e, RotationError::NotOrthonormal { .. }), "{e}");
        assert!(e.to_string().contains("nearest_rotation"), "{e}");
        assert!(finite(k.decompose_unchecked(f, &m).angles));
    }
}

/// A rotation off by `delta` in every row norm: max |M M^T - I| is
/// `delta` to first order (rounding of a few eps on top).
fn off_by(delta: f64) -> M {
    scale(&rot(), (1.0 + delta).sqrt())
}

#[test]
fn near_orthonormal_acceptance_follows_the_tolerance() {
    assert_eq!(<f64 as Real>::DEFAULT_TOLERANCE, 1e-6);
    for (delta, accepted) in [
        (1e-12, true),
        (1e-9, true),
        (0.9e-6, true),
        (1.1e-6, false),
        (1e-5, false),
    ] {
        let m = off_by(delta);
        let dev = orthonormality_deviation(&m);
        assert!(
            (dev - delta).abs() <= 1e-3 * delta + 8.0 * f64::EPSILON,
            "{delta}: {dev}"
        );
        for (k, f) in forms() {
            let r = k.decompose(f, &m);
            assert_eq!(r.is_ok(), accepted, "{delta} {k} {f}: {r:?}");
            if let Ok(d) = r {
                // The angles are those of the nearest rotation to O(delta).
                let back = k.compose_rows(f, d.angles);
                assert!(
                    max_abs_diff(&back, &rot()) <= delta + 8.0 * f64::EPSILON,
                    "{delta}"
                );
            }
        }
        // A stricter tolerance refuses what the default accepts.
        let strict =
            SequenceKind::Xyz.decompose_with_tolerance(Form::FrameIntrinsic, &m, delta / 2.0);
        assert!(strict.is_err());
    }
    // f32: the default tolerance is 1e-4.
    let m32 = off_by(5e-5).map(|r| r.map(|x| x as f32));
    assert!(
        SequenceKind::Xyz
            .decompose(Form::FrameIntrinsic, &m32)
            .is_ok()
    );
    let m32 = off_by(5e-4).map(|r| r.map(|x| x as f32));
    assert!(
        SequenceKind::Xyz
            .decompose(Form::FrameIntrinsic, &m32)
            .is_err()
    );
}

#[test]
fn unchecked_is_finite_on_extreme_finite_values() {
    // Every 9-tuple over these values is too many; a fixed-seed sample of
    // them, in every form, plus the constant matrices.
    let vals = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        f64::MAX,
        -f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e-160,
        1e160,
    ];
    let mut s = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..4000 {
        let m: M = core::array::from_fn(|_| {
            core::array::from_fn(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                vals[(s % vals.len() as u64) as usize]
            })
        });
        for (k, f) in forms() {
            let u = k.decompose_unchecked(f, &m);
            assert!(finite(u.angles), "{k} {f} {m:?}: {u:?}");
            assert!(u.singularity_distance >= 0.0);
            if let Ok(d) = k.decompose(f, &m) {
                assert_eq!(d, u);
            }
            if let Lock::Locked { value, .. } = u.lock {
                assert_eq!(value, u.angles.a1);
                assert_eq!(u.angles.a3, 0.0);
            }
        }
    }
}

fn max_abs_diff(a: &M, b: &M) -> f64 {
    (0..9)
        .map(|i| (a[i / 3][i % 3] - b[i / 3][i % 3]).abs())
        .fold(0.0, f64::max)
}
