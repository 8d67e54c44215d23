//! A tumbling rigid body: its body rates integrated into XYZ angles with the generated E_m^-1, against integrating the orientation directly.
//!
//! The body is torque-free with principal inertia (1, 2, 3), spun mostly
//! about its intermediate axis, so it tumbles (the tennis-racket flip).
//! Euler's equations give the body rates w_m(t). Two integrations of the
//! same w_m, both classic RK4 with the same step:
//!
//! - the angles: d(angles)/dt = E_m^-1(angles) w_m, with
//!   `Xyz::angle_rates_from_moving` (frame, intrinsic);
//! - the orientation: the unit quaternion of Q = T^T, dq/dt = q (0, w_m) / 2,
//!   renormalised after each step.
//!
//! 256 bodies (initial theta and psi on a 16 x 16 grid) tumble for 40 s; for each
//! pass near gimbal lock (a local minimum of |cos theta|) the example
//! reports the angle between the two orientations before and after the
//! pass. Run with
//! `cargo run --release -p rotseq --example tumbling`; docs/RATES.md shows
//! and discusses the output.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use rotseq::{Angles, FrameIntrinsic, RatesError, Sequence, Xyz};

/// Principal moments of inertia.
const INERTIA: [f64; 3] = [1.0, 2.0, 3.0];

/// Euler's equations for a torque-free body: I dw/dt = (I w) x w.
fn euler(w: Vector3<f64>) -> Vector3<f64> {
    let [a, b, c] = INERTIA;
    Vector3::new(
        (b - c) * w.y * w.z / a,
        (c - a) * w.z * w.x / b,
        (a - b) * w.x * w.y / c,
    )
}

/// The orientation Q = T^T of the moving frame from the angles.
fn orientation(a: Angles<f64>) -> UnitQuaternion<f64> {
    let t: Matrix3<f64> = Xyz::compose(FrameIntrinsic, a);
    UnitQuaternion::from_matrix(&t.transpose())
}

fn add(a: Angles<f64>, k: f64, d: Angles<f64>) -> Angles<f64> {
    Angles::new(a.a1 + k * d.a1, a.a2 + k * d.a2, a.a3 + k * d.a3)
}

/// The angle rates; at lock (an error) the step cannot be taken.
fn rates(a: Angles<f64>, w: Vector3<f64>) -> Result<(Angles<f64>, f64), RatesError> {
    let r = Xyz::angle_rates_from_moving(FrameIntrinsic, a, [w.x, w.y, w.z])?;
    Ok((r.rates, r.singularity_distance))
}

fn qdot(q: &Quaternion<f64>, w: Vector3<f64>) -> Quaternion<f64> {
    q * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5
}

/// One body for `steps` steps of `dt`: the passes near lock, each as
/// (time, closest |cos theta|, disagreement before, disagreement after),
/// or the lock error when a stage lands exactly on the singularity.
fn tumble(
    start: Angles<f64>,
    dt: f64,
    steps: usize,
) -> Result<Vec<(f64, f64, f64, f64)>, RatesError> {
    let mut w = Vector3::new(0.02, 1.0, 0.03);
    let mut angles = start;
    let mut q = orientation(angles).into_inner();
    let mut passes = Vec::new();
    // (distance, error) at the last two steps, and the error when the
    // distance last had a local maximum (before the current pass).
    let (mut d_prev, mut d_prev2) = (f64::INFINITY, f64::INFINITY);
    let mut err_at_max = 0.0;
    let mut open: Option<(f64, f64, f64)> = None;
    for step in 0..=steps {
        let t = step as f64 * dt;
        let err = orientation(angles).angle_to(&UnitQuaternion::from_quaternion(q));
        let d = angles.a2.cos().abs();
        if d_prev < d_prev2 && d_prev <= d {
            open = Some((t - dt, d_prev, err_at_max));
        }
        if d_prev > d_prev2 && d_prev >= d {
            if let Some((tp, dmin, before)) = open.take() {
                passes.push((tp, dmin, before, err));
            }
            err_at_max = err;
        }
        (d_prev2, d_prev) = (d_prev, d);
        if step == steps {
            break;
        }
        // RK4 for w, the angles and q together, sharing the stages of w.
        let w1 = w;
        let w2 = w + euler(w1) * (dt / 2.0);
        let w3 = w + euler(w2) * (dt / 2.0);
        let w4 = w + euler(w3) * dt;
        let (k1, _) = rates(angles, w1)?;
        let (k2, _) = rates(add(angles, dt / 2.0, k1), w2)?;
        let (k3, _) = rates(add(angles, dt / 2.0, k2), w3)?;
        let (k4, _) = rates(add(angles, dt, k3), w4)?;
        let sum = |f: fn(&Angles<f64>) -> f64| f(&k1) + 2.0 * f(&k2) + 2.0 * f(&k3) + f(&k4);
        angles = Angles::new(
            angles.a1 + dt / 6.0 * sum(|k| k.a1),
            angles.a2 + dt / 6.0 * sum(|k| k.a2),
            angles.a3 + dt / 6.0 * sum(|k| k.a3),
        );
        let q1 = qdot(&q, w1);
        let q2 = qdot(&(q + q1 * (dt / 2.0)), w2);
        let q3 = qdot(&(q + q2 * (dt / 2.0)), w3);
        let q4 = qdot(&(q + q3 * dt), w4);
        q = (q + (q1 + q2 * 2.0 + q3 * 2.0 + q4) * (dt / 6.0)).normalize();
        let dw = euler(w1) + euler(w2) * 2.0 + euler(w3) * 2.0 + euler(w4);
        w += dw * (dt / 6.0);
    }
    Ok(passes)
}

fn main() {
    let dt = 1e-3;
    let steps = 40_000;
    let mut all = Vec::new();
    for i in 0..16 {
        for j in 0..16 {
            let start = Angles::new(
                0.2,
                -1.5 + 3.0 * f64::from(i) / 16.0,
                -3.0 + 6.0 * f64::from(j) / 16.0,
            );
            match tumble(start, dt, steps) {
                Ok(passes) => all.extend(passes.into_iter().map(|p| (start, p))),
                Err(e) => println!("start {start:?}: stopped: {e}"),
            }
        }
    }
    all.sort_by(|x, y| x.1.1.total_cmp(&y.1.1));
    println!(
        "{} passes near lock in 256 bodies x 40 s (RK4, dt = {dt}); the 16 closest, then every 200th:",
        all.len()
    );
    println!("theta(0)  psi(0)      t  closest |cos theta|  disagreement before  after (rad)");
    for (n, (a, (t, d, before, after))) in all.iter().enumerate() {
        if n < 16 || n % 200 == 0 {
            println!(
                "{:8.4} {:7.4} {t:6.2}  {d:19.3e}  {before:19.3e}  {after:.3e}",
                a.a2, a.a3
            );
        }
    }
}
