//! Properties (proptest): for random angles in all 48 forms, compose then
//! decompose recovers the angles; for arbitrary finite matrices, the
//! checked path returns Ok or a typed error and the unchecked path returns
//! finite angles. Nothing panics.

use proptest::prelude::*;
use rotseq::{Angles, Form, Lock, SequenceKind};
use rotseq_tests::plain::{angle_diff, max_diff};
use std::f64::consts::{FRAC_PI_2, PI};

fn kind() -> impl Strategy<Value = SequenceKind> {
    (0usize..12).prop_map(|i| SequenceKind::ALL[i])
}

fn form() -> impl Strategy<Value = Form> {
    (0usize..4).prop_map(|i| Form::ALL[i])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn round_trip_within_ranges(k in kind(), f in form(), a1 in -PI..PI, t in 0.0..1.0f64, a3 in -PI..PI) {
        let a2 = if k.is_euler() { t * PI } else { (t - 0.5) * PI };
        let m = k.compose_rows(f, Angles::new(a1, a2, a3));
        let d = k.decompose(f, &m).unwrap();
        let b = d.angles;
        prop_assert!(max_diff(&m, &k.compose_rows(f, b)) <= 4.0 * f64::EPSILON);
        if k.is_euler() {
            prop_assert!((0.0..=PI).contains(&b.a2));
        } else {
            prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&b.a2));
        }
        prop_assert!(b.a1 > -PI && b.a1 <= PI && b.a3 > -PI && b.a3 <= PI);
        if d.lock == Lock::Free && d.singularity_distance > 1e-6 {
            let tol = 1e-14 / d.singularity_distance;
            prop_assert!(angle_diff(b.a1, a1).abs() < tol);
            prop_assert!((b.a2 - a2).abs() < tol);
            prop_assert!(angle_diff(b.a3, a3).abs() < tol);
        }
    }

    #[test]
    fn any_finite_matrix_is_ok_or_a_typed_error(
        k in kind(), f in form(),
        v in proptest::array::uniform9(prop_oneof![
            -1.5..1.5f64,
            any::<f64>().prop_filter("finite", |x| x.is_finite()),
            Just(0.0), Just(1.0), Just(-1.0), Just(f64::MIN_POSITIVE / 4.0),
        ]),
    ) {
        let m = [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]];
        let u = k.decompose_unchecked(f, &m);
        prop_assert!(u.angles.to_array().iter().all(|x| x.is_finite()), "{:?} -> {:?}", m, u);
        prop_assert!(u.singularity_distance >= 0.0);
        match k.decompose(f, &m) {
            Ok(d) => prop_assert_eq!(d, u),
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}
