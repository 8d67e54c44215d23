//! The quaternion route measured: quaternion -> rotation matrix ->
//! generated decomposition (what rotseq ships), against decomposing the
//! matrix directly and against glam's and nalgebra's quaternion-to-Euler
//! calls; time per rotation and accuracy on the same 2^20 rotations.
//!
//! Run: cargo run --release -p rotseq-benches --example quaternion_route

use nalgebra::{Matrix3, UnitQuaternion};
use rotseq::batch::{self, BatchSequence};
use rotseq::{Angles, Sequence, VectorIntrinsic, Zxy};
use std::hint::black_box;
use std::time::Instant;

const N: usize = 1 << 20;

fn time(name: &str, reps: usize, mut f: impl FnMut() -> f64) {
    let mut best = f64::INFINITY;
    let mut sink = 0.0;
    for _ in 0..reps {
        let t = Instant::now();
        sink += f();
        best = best.min(t.elapsed().as_secs_f64());
    }
    black_box(sink);
    println!("{name:<58} {:>6.2} ns", best * 1e9 / N as f64);
}

fn main() {
    // Random angles (a splitmix64 stream), away from nothing: the whole range.
    let mut s = 7u64;
    let mut unit = || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let pi = std::f64::consts::PI;
    let angles: Vec<Angles<f64>> = (0..N)
        .map(|_| {
            Angles::new(
                pi * (2.0 * unit() - 1.0),
                0.5 * pi * (2.0 * unit() - 1.0),
                pi * (2.0 * unit() - 1.0),
            )
        })
        .collect();
    let qs: Vec<UnitQuaternion<f64>> = angles
        .iter()
        .map(|a| Zxy::compose_as(VectorIntrinsic, *a))
        .collect();
    let ms: Vec<Matrix3<f64>> = qs
        .iter()
        .map(|q| *q.to_rotation_matrix().matrix())
        .collect();
    let gq: Vec<glam::DQuat> = qs
        .iter()
        .map(|q| glam::DQuat::from_xyzw(q.i, q.j, q.k, q.w))
        .collect();

    println!("f64, ZXY vector intrinsic, {N} rotations, best of 5, per rotation:");
    time(
        "rotseq: UnitQuaternion -> matrix -> decompose_unchecked",
        5,
        || {
            qs.iter()
                .map(|q| Zxy::decompose_unchecked(VectorIntrinsic, q).angles.a1)
                .sum()
        },
    );
    time(
        "rotseq: Matrix3 decompose_unchecked (no quaternion)",
        5,
        || {
            ms.iter()
                .map(|m| Zxy::decompose_unchecked(VectorIntrinsic, m).angles.a1)
                .sum()
        },
    );
    time("rotseq: UnitQuaternion checked decompose", 5, || {
        qs.iter()
            .map(|q| Zxy::decompose(VectorIntrinsic, q).map_or(0.0, |d| d.angles.a1))
            .sum()
    });
    let mut out = batch::buffer(N);
    time("rotseq: decompose_batch_of(&[UnitQuaternion])", 5, || {
        Zxy::decompose_batch_of(VectorIntrinsic, &qs, &mut out).unwrap();
        out[N / 2].angles.a1
    });
    time(
        "rotseq: decompose_batch_of(&[Matrix3]) (in place)",
        5,
        || {
            Zxy::decompose_batch_of(VectorIntrinsic, &ms, &mut out).unwrap();
            out[N / 2].angles.a1
        },
    );
    time("glam: DQuat::to_euler(EulerRot::ZXY)", 5, || {
        gq.iter().map(|q| q.to_euler(glam::EulerRot::ZXY).0).sum()
    });
    time(
        "nalgebra: UnitQuaternion::euler_angles (XYZ extrinsic)",
        5,
        || qs.iter().map(|q| q.euler_angles().0).sum(),
    );

    // Accuracy: the angles' quaternion against the input quaternion (the
    // angle between them, in eps), and the angles against the truth.
    let eps = f64::EPSILON;
    let (mut worst_q, mut worst_a, mut worst_g) = (0.0f64, 0.0f64, 0.0f64);
    for ((a, q), g) in angles.iter().zip(&qs).zip(&gq) {
        let d = Zxy::decompose(VectorIntrinsic, q).unwrap();
        let back: UnitQuaternion<f64> = Zxy::compose_as(VectorIntrinsic, d.angles);
        worst_q = worst_q.max(back.angle_to(q));
        for (x, y) in d.angles.to_array().iter().zip(a.to_array()) {
            worst_a = worst_a.max((x - y).abs());
        }
        let (g1, g2, g3) = g.to_euler(glam::EulerRot::ZXY);
        let gb: UnitQuaternion<f64> = Zxy::compose_as(VectorIntrinsic, Angles::new(g1, g2, g3));
        worst_g = worst_g.max(gb.angle_to(q));
    }
    println!(
        "accuracy (f64): rotseq's angles rebuild the quaternion to {:.2} eps (rotation angle between them); glam's to {:.2} eps; rotseq's angles within {:.2e} rad of the truth",
        worst_q / eps,
        worst_g / eps,
        worst_a
    );
}
