//! The two quaternion routes measured on the same quaternions: the direct
//! route (`rotseq::interop::quaternion`, angles from the components) and
//! the matrix route (quaternion -> rotation matrix -> the generated
//! decomposition), with decomposing the matrix alone and glam's
//! `DQuat::to_euler` beside them; time per quaternion and accuracy.
//!
//! Run: `cargo run --release -p rotseq-benches --example quaternion_route`
//!
//! Timing: every round runs each body once over the same 4096 quaternions
//! (interleaved, so machine load hits all of them alike) and the minimum
//! over the rounds is printed, with each body's ratio to the matrix route.
//! Instruction counts (load-independent): build, then
//! `valgrind --tool=callgrind target/release/examples/quaternion_route count <body>`
//! with `<body>` one of `direct`, `matrix`, `direct_checked`, `matrix_checked`,
//! `direct32`, `matrix32`, `none`
//! (`none` builds the inputs only; subtract it and divide by 4096).
//!
//! Accuracy: on uniform random quaternions and on quaternions 1e-13 to
//! 1e-7 rad from gimbal lock (plus exact lock) in all 48 forms, the
//! rotation angle between the input and the quaternion rebuilt from the
//! angles (in eps of the precision; f32 measured against f64 arithmetic),
//! and the agreement of the two routes' angles and lock states.

use rotseq::batch::BatchSequence;
use rotseq::interop::quaternion;
use rotseq::{
    Angles, Decomposition, Form, Lock, Real, Sequence, SequenceKind, VectorIntrinsic, Zxy,
};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 4096;

/// SplitMix64 in [0, 1).
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.unit().max(1e-300), self.unit());
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
    }
}

/// A uniformly random unit quaternion, [w, x, y, z].
fn uniform(rng: &mut Rng) -> [f64; 4] {
    let q = [rng.normal(), rng.normal(), rng.normal(), rng.normal()];
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    q.map(|x| x / n)
}

/// Quaternion product (w, x, y, z).
fn qmul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// The vector rotation by `a` about `axis`: (cos a/2, sin a/2 e).
fn elementary(axis: usize, a: f64) -> [f64; 4] {
    let (s, c) = (a / 2.0).sin_cos();
    let mut q = [c, 0.0, 0.0, 0.0];
    q[axis + 1] = s;
    q
}

/// The quaternion of `angles` in `form` built from elementary quaternions
/// (the conventions' table: R_e(a) = V_e(-a); frame forms T = R3 R2 R1 or
/// R1 R2 R3, vector forms A = V1 V2 V3 or V3 V2 V1), not from rotseq.
fn compose_q(kind: SequenceKind, form: Form, a: [f64; 3]) -> [f64; 4] {
    let ax = kind.axes().map(|x| x as usize);
    let sign = if form.is_vector() { 1.0 } else { -1.0 };
    let e: [[f64; 4]; 3] = std::array::from_fn(|i| elementary(ax[i], sign * a[i]));
    let intrinsic_vector_order = form == Form::VectorIntrinsic || form == Form::FrameExtrinsic;
    if intrinsic_vector_order {
        qmul(qmul(e[0], e[1]), e[2])
    } else {
        qmul(qmul(e[2], e[1]), e[0])
    }
}

/// Rotation angle between two quaternions (either sign).
fn angle_between(a: [f64; 4], b: [f64; 4]) -> f64 {
    let na = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    let nb = b.iter().map(|x| x * x).sum::<f64>().sqrt();
    let (a, b) = (a.map(|x| x / na), b.map(|x| x / nb));
    // 2 atan2(|a - b|, |a + b|) with the sign of b chosen nearer a: exact
    // for small angles, where 2 acos(|a . b|) loses half the digits.
    let dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
    let b = if dot < 0.0 { b.map(|x| -x) } else { b };
    let d = (0..4).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
    let s = (0..4).map(|i| (a[i] + b[i]).powi(2)).sum::<f64>().sqrt();
    2.0 * d.atan2(s)
}

fn matrix_route<T: Real>(kind: SequenceKind, form: Form, q: [T; 4]) -> Decomposition<T> {
    let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
    kind.decompose_unchecked(form, &m)
}

/// Every output of a decomposition in one number, so that no part of
/// either route is dead code.
#[inline(always)]
fn use_all<T: Real>(d: &Decomposition<T>) -> f64 {
    let a = d.angles;
    let lock = if d.lock.is_locked() { 1.0 } else { 0.0 };
    (a.a1 + a2_plus(a.a2, a.a3) + d.singularity_distance).to_f64() + lock
}

#[inline(always)]
fn a2_plus<T: Real>(a2: T, a3: T) -> T {
    a2 + a3
}

fn timing() {
    let mut rng = Rng(7);
    let qs: Vec<[f64; 4]> = (0..N).map(|_| uniform(&mut rng)).collect();
    let qs32: Vec<[f32; 4]> = qs.iter().map(|q| q.map(|x| x as f32)).collect();
    let rows: Vec<[[f64; 3]; 3]> = qs
        .iter()
        .map(|q| rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]))
        .collect();
    let gq: Vec<glam::DQuat> = qs
        .iter()
        .map(|q| glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0]))
        .collect();
    let uq: Vec<nalgebra::UnitQuaternion<f64>> = qs
        .iter()
        .map(|q| {
            nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
                q[0], q[1], q[2], q[3],
            ))
        })
        .collect();
    let out = std::cell::RefCell::new(rotseq::batch::buffer(N));
    type Body<'a> = (&'a str, Box<dyn Fn() -> f64 + 'a>);
    let bodies: Vec<Body> = vec![
        (
            "f64 matrix route: quaternion_rows + decompose_rows_unchecked",
            Box::new(|| {
                black_box(&qs)
                    .iter()
                    .map(|q| {
                        let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
                        use_all(&Zxy::decompose_rows_unchecked(VectorIntrinsic, &m))
                    })
                    .sum()
            }),
        ),
        (
            "f64 direct route: quaternion::decompose_unchecked",
            Box::new(|| {
                black_box(&qs)
                    .iter()
                    .map(|q| {
                        use_all(&quaternion::decompose_unchecked::<Zxy, _, _, _>(
                            VectorIntrinsic,
                            q,
                        ))
                    })
                    .sum()
            }),
        ),
        (
            "f64 matrix alone: decompose_rows_unchecked",
            Box::new(|| {
                black_box(&rows)
                    .iter()
                    .map(|m| use_all(&Zxy::decompose_rows_unchecked(VectorIntrinsic, m)))
                    .sum()
            }),
        ),
        (
            "f64 matrix route, checked: quaternion_rows + Zxy::decompose",
            Box::new(|| {
                black_box(&qs)
                    .iter()
                    .map(|q| {
                        let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
                        Zxy::decompose(VectorIntrinsic, &m).map_or(0.0, |d| use_all(&d))
                    })
                    .sum()
            }),
        ),
        (
            "f64 direct route, checked: quaternion::decompose",
            Box::new(|| {
                black_box(&qs)
                    .iter()
                    .map(|q| {
                        quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, q)
                            .map_or(0.0, |d| use_all(&d))
                    })
                    .sum()
            }),
        ),
        (
            "f64 Zxy::decompose(&UnitQuaternion) (the trait's route)",
            Box::new(|| {
                black_box(&uq)
                    .iter()
                    .map(|q| Zxy::decompose(VectorIntrinsic, q).map_or(0.0, |d| use_all(&d)))
                    .sum()
            }),
        ),
        (
            "f64 glam DQuat::to_euler(EulerRot::ZXY)",
            Box::new(|| {
                black_box(&gq)
                    .iter()
                    .map(|q| {
                        let (a, b, c) = q.to_euler(glam::EulerRot::ZXY);
                        a + b + c
                    })
                    .sum()
            }),
        ),
        (
            "f64 batch, matrix route: decompose_batch_of(&[UnitQuaternion])",
            Box::new(|| {
                let mut out = out.borrow_mut();
                Zxy::decompose_batch_of(VectorIntrinsic, black_box(&uq), &mut out).unwrap();
                out.iter().map(use_all).sum()
            }),
        ),
        (
            "f32 matrix route",
            Box::new(|| {
                black_box(&qs32)
                    .iter()
                    .map(|q| {
                        let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
                        use_all(&Zxy::decompose_rows_unchecked(VectorIntrinsic, &m))
                    })
                    .sum()
            }),
        ),
        (
            "f32 direct route",
            Box::new(|| {
                black_box(&qs32)
                    .iter()
                    .map(|q| {
                        use_all(&quaternion::decompose_unchecked::<Zxy, _, _, _>(
                            VectorIntrinsic,
                            q,
                        ))
                    })
                    .sum()
            }),
        ),
    ];
    let rounds = 300;
    let mut best = vec![f64::INFINITY; bodies.len()];
    let mut sink = 0.0;
    for _ in 0..rounds {
        for (i, (_, f)) in bodies.iter().enumerate() {
            let t = Instant::now();
            sink += f();
            best[i] = best[i].min(t.elapsed().as_secs_f64());
        }
    }
    black_box(sink);
    println!(
        "ZXY vector intrinsic, {N} uniform random quaternions, min of {rounds} interleaved rounds, per quaternion:"
    );
    for (i, (name, _)) in bodies.iter().enumerate() {
        let base = if i < 8 { best[0] } else { best[8] };
        println!(
            "  {name:<70} {:>6.2} ns  ({:.3}x the matrix route)",
            best[i] * 1e9 / N as f64,
            best[i] / base
        );
    }
}

/// One pass of one body, for callgrind.
fn count(which: &str) {
    let mut rng = Rng(7);
    let qs: Vec<[f64; 4]> = (0..N).map(|_| uniform(&mut rng)).collect();
    let qs32: Vec<[f32; 4]> = qs.iter().map(|q| q.map(|x| x as f32)).collect();
    let mut acc = 0.0;
    match which {
        "direct" => {
            for q in black_box(&qs) {
                acc += use_all(&quaternion::decompose_unchecked::<Zxy, _, _, _>(
                    VectorIntrinsic,
                    q,
                ));
            }
        }
        "matrix" => {
            for q in black_box(&qs) {
                let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
                acc += use_all(&Zxy::decompose_rows_unchecked(VectorIntrinsic, &m));
            }
        }
        "direct_checked" => {
            for q in black_box(&qs) {
                if let Ok(d) = quaternion::decompose::<Zxy, _, _, _>(VectorIntrinsic, q) {
                    acc += use_all(&d);
                }
            }
        }
        "matrix_checked" => {
            for q in black_box(&qs) {
                let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
                if let Ok(d) = Zxy::decompose(VectorIntrinsic, &m) {
                    acc += use_all(&d);
                }
            }
        }
        "direct32" => {
            for q in black_box(&qs32) {
                acc += use_all(&quaternion::decompose_unchecked::<Zxy, _, _, _>(
                    VectorIntrinsic,
                    q,
                ));
            }
        }
        "matrix32" => {
            for q in black_box(&qs32) {
                let m = rotseq::interop::quaternion_rows(q[0], q[1], q[2], q[3]);
                acc += use_all(&Zxy::decompose_rows_unchecked(VectorIntrinsic, &m));
            }
        }
        "none" => {}
        other => panic!("unknown body {other:?}: direct, matrix, direct32, matrix32, none"),
    }
    println!("{}", black_box(acc));
}

/// Worst figures of one route over one input class.
#[derive(Default)]
struct Worst {
    /// Rotation angle between input and rebuilt quaternion, eps.
    rebuild: f64,
    /// Largest entry of |compose(angles) - matrix of q|, eps.
    entries: f64,
    /// Largest difference of the well-conditioned quantities between the
    /// routes (a2, the outer angles times h, and at lock or near it the
    /// combination), eps.
    agree: f64,
    lock_mismatch: usize,
    /// Range of the direct route's h where the lock states differ, eps.
    band: (f64, f64),
    n: usize,
}

/// Distance of the middle angle from lock: the class's built distances.
fn near_lock_angles(kind: SequenceKind, rng: &mut Rng, d: f64) -> [f64; 3] {
    let first = rng.unit() < 0.5;
    let a2 = match (kind.is_euler(), first) {
        (true, true) => d,
        (true, false) => PI - d,
        (false, true) => PI / 2.0 - d,
        (false, false) => -PI / 2.0 + d,
    };
    [rng.range(-PI, PI), a2, rng.range(-PI, PI)]
}

fn wrap(x: f64) -> f64 {
    let mut y = x;
    while y > PI {
        y -= 2.0 * PI;
    }
    while y <= -PI {
        y += 2.0 * PI;
    }
    y
}

/// Measures both routes on `q` (given in `T`): the rebuilt quaternion in
/// f64 arithmetic from the angles; the rebuilt matrix in `T` (rotseq's
/// compose, as ACCURACY.md does) against the matrix of q in f64 (exact to
/// f32's precision; for f64 its own rounding, about 1 eps, is in the
/// figure, alike for both routes).
fn measure<T: Real>(
    kind: SequenceKind,
    form: Form,
    q: [T; 4],
    direct: &mut Worst,
    matrix: &mut Worst,
) {
    let eps = T::EPSILON.to_f64();
    let qd = q.map(|x| x.to_f64());
    let exact = rotseq::interop::quaternion_rows(qd[0], qd[1], qd[2], qd[3]);
    let dd = quaternion::decompose_kind_unchecked(kind, form, &q);
    let dm = matrix_route(kind, form, q);
    for (w, d) in [(&mut *direct, &dd), (&mut *matrix, &dm)] {
        let a = d.angles.to_array().map(|x| x.to_f64());
        let back = compose_q(kind, form, a);
        w.rebuild = w.rebuild.max(angle_between(back, qd) / eps);
        let m = kind.compose_rows(form, d.angles);
        for i in 0..3 {
            for j in 0..3 {
                w.entries = w.entries.max((m[i][j].to_f64() - exact[i][j]).abs() / eps);
            }
        }
        w.n += 1;
    }
    // Agreement of what the rotation determines: a2 always; each outer
    // angle is determined only to eps / h, so it is compared times h; the
    // sum or difference the lock keeps is compared as it is.
    let (ad, am) = (
        dd.angles.to_array().map(|x| x.to_f64()),
        dm.angles.to_array().map(|x| x.to_f64()),
    );
    let h = dd.singularity_distance.to_f64();
    let mut worst = (ad[1] - am[1]).abs();
    worst = worst.max(h * wrap(ad[0] - am[0]).abs());
    worst = worst.max(h * wrap(ad[2] - am[2]).abs());
    let sum = wrap((ad[0] + ad[2]) - (am[0] + am[2])).abs();
    let dif = wrap((ad[0] - ad[2]) - (am[0] - am[2])).abs();
    worst = worst.max(sum.min(dif));
    direct.agree = direct.agree.max(worst / eps);
    let same_lock = match (dd.lock, dm.lock) {
        (Lock::Free, Lock::Free) => true,
        (
            Lock::Locked {
                at: a,
                combination: c,
                ..
            },
            Lock::Locked {
                at: b,
                combination: e,
                ..
            },
        ) => a == b && c == e,
        _ => false,
    };
    if !same_lock {
        if direct.lock_mismatch == 0 {
            direct.band = (f64::INFINITY, 0.0);
        }
        direct.lock_mismatch += 1;
        direct.band = (direct.band.0.min(h / eps), direct.band.1.max(h / eps));
    }
}

fn accuracy_of<T: Real>() {
    let name = if T::EPSILON.to_f64() < 1e-10 {
        "f64"
    } else {
        "f32"
    };
    let classes: [(&str, Option<(f64, f64)>); 3] = [
        ("uniform", None),
        ("1e-13..1e-7 rad from lock", Some((-13.0, -7.0))),
        ("at lock (built distance 0)", Some((0.0, 0.0))),
    ];
    for (label, near) in classes {
        let (mut direct, mut matrix) = (Worst::default(), Worst::default());
        let mut rng = Rng(11);
        for kind in SequenceKind::ALL {
            for form in Form::ALL {
                for _ in 0..2000 {
                    let q = match near {
                        None => uniform(&mut rng),
                        Some((lo, hi)) => {
                            let d = if hi == 0.0 {
                                0.0
                            } else {
                                10f64.powf(rng.range(lo, hi))
                            };
                            compose_q(kind, form, near_lock_angles(kind, &mut rng, d))
                        }
                    };
                    // Either sign, as inputs come.
                    let q = if rng.unit() < 0.5 { q.map(|x| -x) } else { q };
                    let q: [T; 4] = q.map(T::from_f64);
                    measure(kind, form, q, &mut direct, &mut matrix);
                }
            }
        }
        println!(
            "  {name} {label:<27} quaternion: direct {:.3}, matrix {:.3} eps; entries: direct {:.3}, matrix {:.3} eps; agree {:.3} eps; lock differs in {} of {}{}",
            direct.rebuild,
            matrix.rebuild,
            direct.entries,
            matrix.entries,
            direct.agree,
            direct.lock_mismatch,
            direct.n,
            if direct.lock_mismatch > 0 {
                format!(
                    " (direct h {:.2}..{:.2} eps there)",
                    direct.band.0, direct.band.1
                )
            } else {
                String::new()
            }
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("count") {
        count(args.get(2).map_or("", String::as_str));
        return;
    }
    timing();
    println!(
        "accuracy, all 48 forms x 2000 quaternions per class (worst rotation angle between input and rebuilt quaternion):"
    );
    accuracy_of::<f64>();
    accuracy_of::<f32>();
    let _ = Angles::<f64>::default();
}
