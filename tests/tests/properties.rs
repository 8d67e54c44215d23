//! Properties (proptest): for random angles in all 48 forms, compose then
//! decompose recovers the angles; for arbitrary finite matrices, the
//! checked path returns Ok or a typed error and the unchecked path returns
//! finite angles. Nothing panics. The scalar atan2 kernel stays within its
//! bound of libm on arbitrary arguments, and the inlined rotation check
//! answers exactly as the ordered checks it replaced.

use proptest::prelude::*;
use rotseq::{Angles, Form, Lock, Real, SequenceKind, check_rotation};
use rotseq_tests::plain::{angle_diff, max_diff};
use rotseq_tests::{ordered_check, ulps32, ulps64};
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

/// Any float, with the special values and the edges over-weighted.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        -1.5..1.5f64,
        Just(0.0),
        Just(-0.0),
        Just(1.0),
        Just(-1.0),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(f64::NAN),
        Just(5e-324),
        Just(f64::MAX),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20000))]

    #[test]
    fn scalar_atan2_f64_within_2_ulp_of_libm(y in wild(), x in wild()) {
        let (got, want) = (y.atan2_poly(x), y.atan2(x));
        if want.is_nan() {
            prop_assert!(got.is_nan());
        } else {
            prop_assert!(ulps64(got, want) <= 2, "({:e}, {:e}): {:e} vs libm {:e}", y, x, got, want);
        }
    }

    #[test]
    fn scalar_atan2_pair_equals_two_calls(y0 in wild(), x0 in wild(), y1 in wild(), x1 in wild()) {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        let [a, b] = f64::atan2_poly_pair([y0, y1], [x0, x1]);
        prop_assert!(same(a, y0.atan2_poly(x0)) && same(b, y1.atan2_poly(x1)), "{:e} {:e}", a, b);
        let (y0, x0, y1, x1) = (y0 as f32, x0 as f32, y1 as f32, x1 as f32);
        let same = |a: f32, b: f32| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        let [a, b] = f32::atan2_poly_pair([y0, y1], [x0, x1]);
        prop_assert!(same(a, y0.atan2_poly(x0)) && same(b, y1.atan2_poly(x1)), "{:e} {:e}", a, b);
    }

    #[test]
    fn scalar_atan2_f32_within_1_ulp_of_rounded_f64(y in wild(), x in wild()) {
        let (y, x) = (y as f32, x as f32);
        let got = y.atan2_poly(x);
        let want = f64::from(y).atan2(f64::from(x)) as f32;
        if want.is_nan() {
            prop_assert!(got.is_nan());
        } else {
            prop_assert!(ulps32(got, want) <= 1, "({:e}, {:e}): {:e} vs {:e}", y, x, got, want);
        }
    }

    #[test]
    fn check_answers_as_the_ordered_checks(
        v in proptest::array::uniform9(wild()),
        near in proptest::array::uniform9(-1e-6..1e-6f64),
        k in kind(), f in form(), a in proptest::array::uniform3(-PI..PI),
        which in 0usize..3,
        tolerance in prop_oneof![Just(1e-6), Just(f64::INFINITY), Just(f64::NAN), Just(0.0), 0.0..2.0f64],
    ) {
        // Arbitrary matrices, and rotations moved a little in every entry
        // (so both answers occur), and the same with one wild entry.
        let r = k.compose_rows(f, Angles::new(a[0], a[1], a[2]));
        let mut m: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| match which {
            0 => v[3 * i + j],
            _ => r[i][j] + near[3 * i + j],
        }));
        if which == 2 {
            m[1][2] = v[0];
        }
        // As text: a NaN tolerance or determinant is not == itself.
        let (got, want) = (check_rotation(&m, tolerance), ordered_check(&m, tolerance));
        prop_assert_eq!(format!("{got:?}"), format!("{want:?}"), "{:?}", m);
    }
}
