//! Joint angular velocity against the analytic w of synthetic trials, in all 12 sequences x 4 forms, at two step sizes.
//!
//! The relative rotation R_rel = R_prox^T R_dist of each trial is built from
//! an angle trajectory a(t) in one form, as a product of three elementary
//! vector rotations A(t) B(t) C(t) (intrinsic forms: V1 V2 V3; extrinsic:
//! V3 V2 V1; a frame form's T is the transpose of that product, checked
//! against the library's compose). Its analytic angular velocity in
//! proximal coordinates is w_p = a' e_A + A (b' e_B) + A B (c' e_C) (the
//! product rule, no finite difference), and w_d = R_rel^T w_p.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use rotseq::{Angles, Form, SequenceKind};
use rotseq_mocap::velocity::joint_angular_velocity;

fn axis(a: rotseq::Axis) -> Unit<Vector3<f64>> {
    match a {
        rotseq::Axis::X => Vector3::x_axis(),
        rotseq::Axis::Y => Vector3::y_axis(),
        rotseq::Axis::Z => Vector3::z_axis(),
    }
}

/// Angles and their rates at time t: slow, different sines.
fn angles(t: f64) -> ([f64; 3], [f64; 3]) {
    let a = [
        0.4 + 1.3 * (1.1 * t).sin(),
        0.3 + 0.6 * (0.7 * t + 0.2).sin(),
        -0.5 + 2.0 * (0.9 * t).cos(),
    ];
    let r = [
        1.3 * 1.1 * (1.1 * t).cos(),
        0.6 * 0.7 * (0.7 * t + 0.2).cos(),
        -2.0 * 0.9 * (0.9 * t).sin(),
    ];
    (a, r)
}

/// R_rel and the analytic w_p of the trial at time t.
fn relative(k: SequenceKind, f: Form, t: f64) -> (Matrix3<f64>, Vector3<f64>) {
    let (a, r) = angles(t);
    let axes = k.axes();
    // The factors in the order of the product, with their angle index.
    let order = if matches!(f, Form::FrameIntrinsic | Form::VectorIntrinsic) {
        [0, 1, 2]
    } else {
        [2, 1, 0]
    };
    let mut m = Matrix3::identity();
    let mut w = Vector3::zeros();
    for i in order {
        w += r[i] * (m * axis(axes[i]).into_inner());
        m *= Rotation3::from_axis_angle(&axis(axes[i]), a[i]).matrix();
    }
    // The same rotation through the library's compose.
    let c = k.compose(f, Angles::from(a));
    let lib = if matches!(f, Form::FrameIntrinsic | Form::FrameExtrinsic) {
        c.transpose()
    } else {
        c
    };
    assert!((lib - m).abs().max() < 1e-14, "{k} {f}");
    (m, w)
}

/// The largest error of the central difference (rad/s), distal and
/// proximal, over a trial of `n` steps of `h` seconds.
fn worst_error(k: SequenceKind, f: Form, h: f64, n: usize) -> f64 {
    let times: Vec<f64> = (0..n).map(|i| i as f64 * h).collect();
    // The proximal segment moves too: about a tilted axis at 0.8 rad/s.
    let tilt = Unit::new_normalize(Vector3::new(1.0, 2.0, -0.5));
    let prox: Vec<_> = times
        .iter()
        .map(|&t| Some(Rotation3::from_axis_angle(&tilt, 0.8 * t)))
        .collect();
    let dist: Vec<_> = times
        .iter()
        .zip(&prox)
        .map(|(&t, p)| Some(p.unwrap() * Rotation3::from_matrix_unchecked(relative(k, f, t).0)))
        .collect();
    let w = joint_angular_velocity(&prox, &dist, &times).unwrap();
    let mut worst = 0.0f64;
    for (i, w) in w.iter().enumerate() {
        let Some(w) = w else {
            assert!(i == 0 || i + 1 == n);
            continue;
        };
        let (m, w_p) = relative(k, f, times[i]);
        let w_d = m.transpose() * w_p;
        worst = worst
            .max((w.proximal - w_p).norm())
            .max((w.distal - w_d).norm());
    }
    worst
}

#[test]
fn central_differences_match_the_analytic_w_in_all_48_forms_to_second_order() {
    let mut worst = [0.0f64; 2];
    let mut worst_ratio = f64::INFINITY;
    for k in SequenceKind::ALL {
        for f in Form::ALL {
            // Four seconds at 100 Hz, then at 200 Hz.
            let e1 = worst_error(k, f, 0.01, 401);
            let e2 = worst_error(k, f, 0.005, 801);
            worst[0] = worst[0].max(e1);
            worst[1] = worst[1].max(e2);
            // Second order: halving the step divides the error by about 4.
            let ratio = e1 / e2;
            worst_ratio = worst_ratio.min(ratio);
            assert!(
                (3.5..4.5).contains(&ratio),
                "{k} {f}: {e1} -> {e2}, ratio {ratio}"
            );
            assert!(e1 < 1e-3, "{k} {f}: {e1} rad/s at 100 Hz");
        }
    }
    eprintln!(
        "angular velocity: worst error {:.3e} rad/s at h = 0.01 s, {:.3e} at h = 0.005 s; smallest error ratio {worst_ratio:.3}",
        worst[0], worst[1]
    );
}

/// A trial's angles through both pi wraps of a1 and a3 and away from lock:
/// the Euler middle angle stays in [0.5, 1.3], the Cardan one in
/// [-0.3, 0.9].
fn trial_angles(k: SequenceKind, t: f64) -> Angles<f64> {
    let a2 = if k.is_euler() {
        0.9 + 0.4 * (0.7 * t + 0.2).sin()
    } else {
        0.3 + 0.6 * (0.7 * t + 0.2).sin()
    };
    Angles::new(
        2.5 + 1.3 * (1.1 * t).sin(),
        a2,
        -2.8 + 2.0 * (0.9 * t).cos(),
    )
}

#[test]
fn matrix_velocity_agrees_with_the_rate_formulas_on_finite_difference_rates() {
    // The two routes a user has to a joint's angular velocity over a trial:
    // central differences of the matrices (this crate's velocity, no rate
    // formula involved), and the engine's rate formulas w = E (da1, da2,
    // da3) applied to central differences of the decomposed, continuous
    // angles. Both are second order in the step, so they agree to O(h^2).
    let (h, n) = (0.01, 401);
    let times: Vec<f64> = (0..n).map(|i| i as f64 * h).collect();
    let tilt = Unit::new_normalize(Vector3::new(1.0, 2.0, -0.5));
    let mut worst = 0.0f64;
    for k in SequenceKind::ALL {
        for f in Form::ALL {
            // The distal segment's orientation relative to the proximal one
            // (Q): T^T in the frame forms, A in the vector forms.
            let rel: Vec<Matrix3<f64>> = times
                .iter()
                .map(|&t| {
                    let m = k.compose(f, trial_angles(k, t));
                    if matches!(f, Form::FrameIntrinsic | Form::FrameExtrinsic) {
                        m.transpose()
                    } else {
                        m
                    }
                })
                .collect();
            let prox: Vec<_> = times
                .iter()
                .map(|&t| Some(Rotation3::from_axis_angle(&tilt, 0.8 * t)))
                .collect();
            let dist: Vec<_> = prox
                .iter()
                .zip(&rel)
                .map(|(p, r)| Some(p.unwrap() * Rotation3::from_matrix_unchecked(*r)))
                .collect();
            let w = joint_angular_velocity(&prox, &dist, &times).unwrap();
            // The angles as a trial gives them: decomposed, then continuous.
            let mut d: Vec<_> = rel
                .iter()
                .map(|r| {
                    let m = if matches!(f, Form::FrameIntrinsic | Form::FrameExtrinsic) {
                        r.transpose()
                    } else {
                        *r
                    };
                    k.decompose(f, &m).unwrap()
                })
                .collect();
            rotseq::continuity::make_continuous(&mut d);
            for i in 1..n - 1 {
                let a = d[i].angles;
                let (p, q) = (d[i - 1].angles, d[i + 1].angles);
                let rates = Angles::new(
                    (q.a1 - p.a1) / (2.0 * h),
                    (q.a2 - p.a2) / (2.0 * h),
                    (q.a3 - p.a3) / (2.0 * h),
                );
                let e = k.angular_velocity(f, a, rates);
                let w = w[i].expect("interior frame");
                // Moving coordinates are the distal segment's, fixed the
                // proximal one's (docs/CONVENTIONS.md, rates).
                let dm = (Vector3::from(e.moving) - w.distal).norm();
                let df = (Vector3::from(e.fixed) - w.proximal).norm();
                worst = worst.max(dm).max(df);
                assert!(dm < 5e-4 && df < 5e-4, "{k} {f} frame {i}: {dm} {df}");
            }
        }
    }
    eprintln!(
        "matrix velocity vs rate formulas on finite-difference rates: worst {worst:.3e} rad/s at 100 Hz"
    );
}
