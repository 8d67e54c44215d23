//! Interleaved timing of compose: rotseq's scalar compose and batch
//! compose against glam's `DMat3::from_euler` and nalgebra's
//! `Rotation3::from_euler_angles` (its one sequence, the same work for
//! every sequence), on the same 4096 angle triples, f64. Each round times
//! every contender once, in turn, so load from other processes hits all of
//! them alike; the ratio is of the minima over the rounds.
//!
//! `cargo run --release -p rotseq-benches --example compose_ratio [ROUNDS]`

use rotseq::VectorIntrinsic;
use rotseq::batch::BatchSequence;
use rotseq_benches::{angles, glam_order};
use std::hint::black_box;
use std::time::Instant;

/// Nanoseconds per triple of one pass of `f`.
fn time(n: usize, f: &mut dyn FnMut() -> f64) -> f64 {
    let t = Instant::now();
    black_box(f());
    t.elapsed().as_nanos() as f64 / n as f64
}

fn one<S: BatchSequence>(rounds: usize) {
    let a = angles(4096, 8);
    let arr: Vec<[f64; 3]> = a.iter().map(|x| x.to_array()).collect();
    let order = glam_order(S::KIND);
    let mut out = vec![[[0.0; 3]; 3]; a.len()];
    let mut rotseq = || {
        let mut acc = 0.0;
        for x in black_box(&a) {
            let m = S::compose_rows(VectorIntrinsic, *x);
            acc += m[0][0] + m[1][1] + m[2][2] + m[0][1];
        }
        acc
    };
    let mut glam = || {
        let mut acc = 0.0;
        for x in black_box(&a) {
            let m = glam::DMat3::from_euler(order, x.a1, x.a2, x.a3);
            acc += m.x_axis.x + m.y_axis.y + m.z_axis.z + m.y_axis.x;
        }
        acc
    };
    let mut nalgebra = || {
        let mut acc = 0.0;
        for x in black_box(&a) {
            let m = nalgebra::Rotation3::from_euler_angles(x.a3, x.a2, x.a1);
            let m = m.matrix();
            acc += m[(0, 0)] + m[(1, 1)] + m[(2, 2)] + m[(0, 1)];
        }
        acc
    };
    let mut batch = || {
        S::compose_batch(VectorIntrinsic, black_box(&arr), &mut out).expect("lengths");
        out[7][0][0]
    };
    let mut best = [f64::INFINITY; 4];
    for _ in 0..rounds {
        let fs: [&mut dyn FnMut() -> f64; 4] = [&mut rotseq, &mut glam, &mut nalgebra, &mut batch];
        for (b, f) in best.iter_mut().zip(fs) {
            *b = b.min(time(a.len(), f));
        }
    }
    let [r, g, n, b] = best;
    println!(
        "| {} | {r:.2} | {g:.2} | {n:.2} | {b:.2} | {:.2}x | {:.2}x | {:.2}x |",
        S::NAME,
        g / r,
        n / r,
        g / b
    );
}

fn main() {
    let rounds = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    println!(
        "ns per triple, min over {rounds} interleaved rounds; batch on {:?}",
        rotseq::batch::simd_level()
    );
    println!(
        "| sequence | rotseq scalar | glam | nalgebra | rotseq batch | glam / scalar | nalgebra / scalar | glam / batch |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    one::<rotseq::Xyz>(rounds);
    one::<rotseq::Xzy>(rounds);
    one::<rotseq::Yxz>(rounds);
    one::<rotseq::Yzx>(rounds);
    one::<rotseq::Zxy>(rounds);
    one::<rotseq::Zyx>(rounds);
    one::<rotseq::Xyx>(rounds);
    one::<rotseq::Xzx>(rounds);
    one::<rotseq::Yxy>(rounds);
    one::<rotseq::Yzy>(rounds);
    one::<rotseq::Zxz>(rounds);
    one::<rotseq::Zyz>(rounds);
}
