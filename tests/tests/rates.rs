//! The generated rate functions for all 12 sequences x 4 forms: angular velocity against the log map of the plain matrices, the inverse round trip, alpha against a difference of w, and the inverse near gimbal lock.

use rotseq::{Angles, Form, FrameIntrinsic, RatesError, Sequence, SequenceKind, Xyz};
use rotseq_tests::plain::{self, M3};
use rotseq_tests::{Rng, all_forms, axis_indices, singular_middles};
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

/// The moving frame's orientation Q (CONVENTIONS.md, "Rates and angular
/// velocity"): T^T for frame forms, A for vector forms, from the plain
/// product of elementary matrices (not the generated code).
fn orientation(k: SequenceKind, f: Form, a: [f64; 3]) -> M3 {
    let m = plain::compose(axis_indices(k), f, a);
    match f {
        Form::FrameIntrinsic | Form::FrameExtrinsic => plain::transpose(&m),
        Form::VectorIntrinsic | Form::VectorExtrinsic => m,
    }
}

/// The rotation vector of a small rotation (the log map) from its skew
/// part, (R - R^T)/2 = sin(angle) [n]x. nalgebra's `scaled_axis` takes the
/// angle from acos((trace - 1)/2), which near the identity loses half the
/// digits (an error of 2.5e-7 in w at h = 1e-5); the skew part does not.
fn log(m: &M3) -> [f64; 3] {
    let v = [
        (m[2][1] - m[1][2]) / 2.0,
        (m[0][2] - m[2][0]) / 2.0,
        (m[1][0] - m[0][1]) / 2.0,
    ];
    let s = norm(v);
    assert!(s < 0.5, "a small rotation");
    let k = if s == 0.0 { 1.0 } else { s.asin() / s };
    v.map(|x| x * k)
}

fn norm(v: [f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn diff(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

/// Random angles with the middle angle at least `margin` from lock.
fn angles(k: SequenceKind, rng: &mut Rng, margin: f64) -> [f64; 3] {
    let a2 = if k.is_euler() {
        rng.range(margin, PI - margin)
    } else {
        rng.range(-PI / 2.0 + margin, PI / 2.0 - margin)
    };
    [rng.range(-PI, PI), a2, rng.range(-PI, PI)]
}

fn triple(rng: &mut Rng, scale: f64) -> [f64; 3] {
    [
        rng.range(-scale, scale),
        rng.range(-scale, scale),
        rng.range(-scale, scale),
    ]
}

/// Along a(t) = a + r t, Q(t+h) Q(t-h)^T = exp(2h [w_f]x) and
/// Q(t-h)^T Q(t+h) = exp(2h [w_m]x) to O(h^2): the angular velocity from
/// the matrices alone.
#[test]
fn angular_velocity_is_the_log_map_of_the_matrices_for_all_48_forms() {
    let mut rng = Rng(1);
    let h = 1e-5;
    let mut worst = 0.0f64;
    for (k, f) in all_forms() {
        for _ in 0..100 {
            let a = angles(k, &mut rng, 0.0);
            let r = triple(&mut rng, 2.0);
            let at = |t: f64| orientation(k, f, std::array::from_fn(|i| a[i] + r[i] * t));
            let (qp, qm) = (at(h), at(-h));
            let wf = log(&plain::mul(&qp, &plain::transpose(&qm))).map(|x| x / (2.0 * h));
            let wm = log(&plain::mul(&plain::transpose(&qm), &qp)).map(|x| x / (2.0 * h));
            let got = k.angular_velocity(f, Angles::from(a), Angles::from(r));
            let e = diff(got.moving, wm).max(diff(got.fixed, wf));
            worst = worst.max(e);
            assert!(e < 1e-8, "{k} {f} {a:?} {r:?}: {got:?} vs {wm:?} {wf:?}");
            // |w| is the same in both frames: Q maps one to the other.
            assert!((norm(got.moving) - norm(got.fixed)).abs() < 1e-13);
        }
    }
    println!("angular velocity vs log map (h = 1e-5): worst |dw| = {worst:.2e}");
}

/// rates -> w -> rates through both inverses, away from lock; the
/// distance is |cos a2| (Cardan) or |sin a2| (Euler).
#[test]
fn inverse_round_trip_for_all_48_forms() {
    let mut rng = Rng(2);
    let mut worst = 0.0f64;
    for (k, f) in all_forms() {
        for _ in 0..200 {
            let a = angles(k, &mut rng, 0.1);
            let r = triple(&mut rng, 3.0);
            let w = k.angular_velocity(f, Angles::from(a), Angles::from(r));
            for omega in [w.moving, w.fixed] {
                let back = if omega == w.moving {
                    k.angle_rates_from_moving(f, Angles::from(a), omega)
                } else {
                    k.angle_rates_from_fixed(f, Angles::from(a), omega)
                }
                .unwrap();
                let want_distance = if k.is_euler() { a[1].sin() } else { a[1].cos() }.abs();
                assert!((back.singularity_distance - want_distance).abs() <= EPS);
                let e = diff(back.rates.to_array(), r) / norm(r).max(1.0);
                worst = worst.max(e * back.singularity_distance / EPS);
                // Error bound: a few eps per unit of 1 / distance.
                assert!(
                    e <= 32.0 * EPS / back.singularity_distance,
                    "{k} {f}: {e:e}"
                );
            }
        }
    }
    println!("round trip, distance >= sin 0.1: worst relative error * distance / eps = {worst:.1}");
}

/// alpha against a central difference of the generated w along
/// a(t) = a + r t + acc t^2 / 2 (so da/dt = r + acc t).
#[test]
fn angular_acceleration_is_the_derivative_of_w_for_all_48_forms() {
    let mut rng = Rng(3);
    let h = 1e-5;
    for (k, f) in all_forms() {
        for _ in 0..100 {
            let a = angles(k, &mut rng, 0.0);
            let r = triple(&mut rng, 2.0);
            let acc = triple(&mut rng, 4.0);
            let w_at = |t: f64| {
                let ang: [f64; 3] = std::array::from_fn(|i| a[i] + r[i] * t + 0.5 * acc[i] * t * t);
                let rate: [f64; 3] = std::array::from_fn(|i| r[i] + acc[i] * t);
                k.angular_velocity(f, Angles::from(ang), Angles::from(rate))
            };
            let (p, m) = (w_at(h), w_at(-h));
            let fd = |x: [f64; 3], y: [f64; 3]| -> [f64; 3] {
                std::array::from_fn(|i| (x[i] - y[i]) / (2.0 * h))
            };
            let got =
                k.angular_acceleration(f, Angles::from(a), Angles::from(r), Angles::from(acc));
            assert!(diff(got.moving, fd(p.moving, m.moving)) < 1e-7, "{k} {f}");
            assert!(diff(got.fixed, fd(p.fixed, m.fixed)) < 1e-7, "{k} {f}");
        }
    }
}

/// Near lock the inverse still returns finite rates with the distance, and
/// their error grows like eps / distance; exactly at lock it is an error.
/// The rates are O(1); w = E rates is rounded, and E^-1 amplifies that
/// rounding by up to 1 / distance along the direction E loses.
#[test]
fn near_lock_the_error_grows_like_eps_over_distance() {
    let mut rng = Rng(4);
    println!("distance  worst |rates error| * distance / eps  (all 48 forms, both frames)");
    for p in 1..=15 {
        let delta = 10f64.powi(-p);
        let mut worst = 0.0f64;
        for (k, f) in all_forms() {
            for _ in 0..20 {
                let lock = singular_middles(k)[usize::from(rng.unit() < 0.5)];
                // Stay inside the decomposition range: step away from lock
                // towards its interior.
                let inward = if k.is_euler() {
                    if lock == 0.0 { 1.0 } else { -1.0 }
                } else if lock > 0.0 {
                    -1.0
                } else {
                    1.0
                };
                let a2 = lock + inward * delta.asin();
                let a = [rng.range(-PI, PI), a2, rng.range(-PI, PI)];
                let r = triple(&mut rng, 1.0);
                let w = k.angular_velocity(f, Angles::from(a), Angles::from(r));
                for (omega, moving) in [(w.moving, true), (w.fixed, false)] {
                    let got = if moving {
                        k.angle_rates_from_moving(f, Angles::from(a), omega)
                    } else {
                        k.angle_rates_from_fixed(f, Angles::from(a), omega)
                    }
                    .unwrap_or_else(|e| panic!("{k} {f} at distance {delta:e}: {e}"));
                    assert!(got.rates.to_array().iter().all(|x| x.is_finite()));
                    let d = got.singularity_distance;
                    assert!(
                        (d - delta).abs() <= 4.0 * EPS + 1e-9 * delta,
                        "{k} {f} {d:e}"
                    );
                    let e = diff(got.rates.to_array(), r);
                    worst = worst.max(e * d / EPS);
                }
            }
        }
        println!("1e-{p:<2}     {worst:.1}");
        assert!(worst <= 16.0, "at distance 1e-{p}: {worst}");
    }
}

/// The same measurement in f32, down to the distances f32 can resolve.
#[test]
fn near_lock_f32_error_grows_like_eps_over_distance() {
    let mut rng = Rng(6);
    let eps = f64::from(f32::EPSILON);
    println!("f32: distance  worst |rates error| * distance / eps_f32");
    for p in 1..=6 {
        let delta = 10f64.powi(-p);
        let mut worst = 0.0f64;
        for (k, f) in all_forms() {
            for _ in 0..20 {
                let lock = singular_middles(k)[0];
                let inward = if k.is_euler() || lock < 0.0 {
                    1.0
                } else {
                    -1.0
                };
                let a = [
                    rng.range(-PI, PI),
                    lock + inward * delta.asin(),
                    rng.range(-PI, PI),
                ];
                let a32 = Angles::new(a[0] as f32, a[1] as f32, a[2] as f32);
                let r = triple(&mut rng, 1.0);
                let r32 = Angles::new(r[0] as f32, r[1] as f32, r[2] as f32);
                let w = k.angular_velocity(f, a32, r32);
                let got = k.angle_rates_from_moving(f, a32, w.moving).unwrap();
                let d = f64::from(got.singularity_distance);
                let e = diff(
                    got.rates.to_array().map(f64::from),
                    r32.to_array().map(f64::from),
                );
                worst = worst.max(e * d / eps);
            }
        }
        println!("     1e-{p}      {worst:.1}");
        assert!(worst <= 16.0, "f32 at distance 1e-{p}: {worst}");
    }
}

#[test]
fn at_lock_and_for_bad_input_the_inverse_is_an_error() {
    // Euler at a2 = 0: sin(0) is exactly 0.
    let at_lock = SequenceKind::Zxz.angle_rates_from_moving(
        Form::FrameIntrinsic,
        Angles::new(0.3, 0.0, -0.2),
        [0.1, 0.2, 0.3],
    );
    assert_eq!(
        at_lock,
        Err(RatesError::Singular {
            singularity_distance: 0.0
        })
    );
    // Cardan at a2 = pi/2 in f64: cos(FRAC_PI_2) = 6.1e-17, not 0, so the
    // rates come back finite (and huge) with that distance.
    let near = Xyz::angle_rates_from_moving(
        FrameIntrinsic,
        Angles::new(0.3, std::f64::consts::FRAC_PI_2, -0.2),
        [0.1, 0.2, 0.3],
    )
    .unwrap();
    assert!(near.singularity_distance < 1e-16);
    assert!(near.rates.to_array().iter().all(|x| x.is_finite()));
    for bad in [f64::NAN, f64::INFINITY] {
        for (k, f) in all_forms() {
            let e = k.angle_rates_from_fixed(f, Angles::new(0.1, 0.5, bad), [0.0, 1.0, 0.0]);
            assert_eq!(e, Err(RatesError::NonFinite), "{k} {f}");
            let e = k.angle_rates_from_moving(f, Angles::new(0.1, 0.5, 0.2), [bad, 1.0, 0.0]);
            assert_eq!(e, Err(RatesError::NonFinite), "{k} {f}");
        }
    }
    assert!(!RatesError::NonFinite.to_string().contains('\n'));
}

/// The f32 functions are the same formulas: they agree with f64 to f32
/// precision away from lock.
#[test]
fn f32_agrees_with_f64_for_all_48_forms() {
    let mut rng = Rng(5);
    for (k, f) in all_forms() {
        for _ in 0..50 {
            let a = angles(k, &mut rng, 0.2);
            let r = triple(&mut rng, 1.0);
            let acc = triple(&mut rng, 1.0);
            let to32 = |v: [f64; 3]| Angles::new(v[0] as f32, v[1] as f32, v[2] as f32);
            let w64 = k.angular_velocity(f, Angles::from(a), Angles::from(r));
            let w32 = k.angular_velocity(f, to32(a), to32(r));
            let al64 =
                k.angular_acceleration(f, Angles::from(a), Angles::from(r), Angles::from(acc));
            let al32 = k.angular_acceleration(f, to32(a), to32(r), to32(acc));
            let up = |v: [f32; 3]| v.map(f64::from);
            assert!(diff(up(w32.moving), w64.moving) < 1e-5);
            assert!(diff(up(w32.fixed), w64.fixed) < 1e-5);
            assert!(diff(up(al32.moving), al64.moving) < 1e-5);
            let back = k.angle_rates_from_moving(f, to32(a), w32.moving).unwrap();
            assert!(diff(up(back.rates.to_array()), r) < 1e-4, "{k} {f}");
        }
    }
}

/// The trait's generic methods and the run-time dispatch are the same
/// generated functions.
#[test]
fn trait_and_kind_agree() {
    let a = Angles::new(0.2, -0.7, 1.4);
    let r = Angles::new(-0.5, 0.25, 2.0);
    assert_eq!(
        Xyz::angular_velocity(FrameIntrinsic, a, r),
        SequenceKind::Xyz.angular_velocity(Form::FrameIntrinsic, a, r)
    );
    assert_eq!(
        Xyz::angular_velocity_frame_intrinsic(a, r),
        Xyz::angular_velocity(Form::FrameIntrinsic, a, r)
    );
}
