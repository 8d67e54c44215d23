//! One pass of one benchmark body over the benchmark's matrices, for
//! instruction counts where `perf stat` has no counters (virtual machines):
//! `valgrind --tool=callgrind target/release/examples/profile scalar`
//! (also `floor`, `glam`, `batch`, `angles`, `checked`, `scalar_yxz`,
//! `checked_yxz`, `scalar32`, `glam32`), then divide by the 4096 matrices.

use rotseq::batch::BatchSequence;
use rotseq::{Sequence, VectorIntrinsic, Yxz, Zxy};
use std::hint::black_box;

fn main() {
    let ms = rotseq_benches::rotations(4096, 7);
    let which = std::env::args().nth(1).unwrap_or_default();
    let mut acc = 0.0;
    match which.as_str() {
        "floor" => {
            for m in black_box(&ms) {
                let h = (m[2][0] * m[2][0] + m[2][2] * m[2][2]).sqrt();
                acc += m[2][1].atan2(h) + m[2][0].atan2(m[2][2]) + m[1][0].atan2(m[0][0]);
            }
        }
        "scalar" => {
            for m in black_box(&ms) {
                let d = Zxy::decompose_rows_unchecked(VectorIntrinsic, m);
                acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
            }
        }
        "checked" => {
            for m in black_box(&ms) {
                if let Ok(d) = Zxy::decompose(VectorIntrinsic, m) {
                    acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
                }
            }
        }
        "scalar_yxz" => {
            for m in black_box(&ms) {
                let d = Yxz::decompose_rows_unchecked(VectorIntrinsic, m);
                acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
            }
        }
        "checked_yxz" => {
            for m in black_box(&ms) {
                if let Ok(d) = Yxz::decompose(VectorIntrinsic, m) {
                    acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
                }
            }
        }
        "scalar32" => {
            let ms: Vec<[[f32; 3]; 3]> =
                ms.iter().map(|m| m.map(|r| r.map(|x| x as f32))).collect();
            let mut a = 0.0f32;
            for m in black_box(&ms) {
                let d = Zxy::decompose_rows_unchecked(VectorIntrinsic, m);
                a += d.angles.a1 + d.angles.a2 + d.angles.a3;
            }
            acc = f64::from(a);
        }
        "glam32" => {
            let g: Vec<glam::Mat3> = ms
                .iter()
                .map(|m| rotseq_benches::to_glam(m).as_mat3())
                .collect();
            let mut a = 0.0f32;
            for m in black_box(&g) {
                let (x, y, z) = m.to_euler(glam::EulerRot::ZXY);
                a += x + y + z;
            }
            acc = f64::from(a);
        }
        "angles" => {
            let (mut a, mut l) = (vec![[0.0; 3]; ms.len()], vec![false; ms.len()]);
            Zxy::decompose_batch_angles(VectorIntrinsic, black_box(&ms), &mut a, &mut l)
                .expect("equal lengths");
            acc = a[17][0];
        }
        "glam" => {
            let g: Vec<glam::DMat3> = ms.iter().map(rotseq_benches::to_glam).collect();
            for m in black_box(&g) {
                let (x, y, z) = m.to_euler(glam::EulerRot::ZXY);
                acc += x + y + z;
            }
        }
        "batch" => {
            let mut out = rotseq::batch::buffer(ms.len());
            Zxy::decompose_batch(VectorIntrinsic, black_box(&ms), &mut out).expect("equal lengths");
            acc = out[17].angles.a1;
        }
        "batch32" => {
            let ms = to_f32(&ms);
            let mut out = rotseq::batch::buffer(ms.len());
            Zxy::decompose_batch(VectorIntrinsic, black_box(&ms), &mut out).expect("equal lengths");
            acc = f64::from(out[17].angles.a1);
        }
        "angles32" => {
            let ms = to_f32(&ms);
            let (mut a, mut l) = (vec![[0.0f32; 3]; ms.len()], vec![false; ms.len()]);
            Zxy::decompose_batch_angles(VectorIntrinsic, black_box(&ms), &mut a, &mut l)
                .expect("equal lengths");
            acc = f64::from(a[17][0]);
        }
        "interleave_batch" => interleave_batch(&ms),
        "big_batch" => big_batch(),
        "none" => {}
        "interleave" => {
            // Unchecked vs checked on every sequence, interleaved, the
            // minimum of 300 rounds each: robust to load from other
            // processes on a shared machine (a quick check, not the bench).
            macro_rules! pair {
                ($s:ident) => {{
                    let (mut best_u, mut best_c) = (f64::INFINITY, f64::INFINITY);
                    for _ in 0..300 {
                        let t = std::time::Instant::now();
                        for m in black_box(&ms) {
                            let d = rotseq::$s::decompose_rows_unchecked(VectorIntrinsic, m);
                            acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
                        }
                        best_u = best_u.min(t.elapsed().as_secs_f64());
                        let t = std::time::Instant::now();
                        for m in black_box(&ms) {
                            if let Ok(d) = rotseq::$s::decompose(VectorIntrinsic, m) {
                                acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
                            }
                        }
                        best_c = best_c.min(t.elapsed().as_secs_f64());
                    }
                    let n = ms.len() as f64;
                    println!(
                        "{}: unchecked {:.2} ns, checked {:.2} ns, ratio {:.3}",
                        stringify!($s),
                        best_u / n * 1e9,
                        best_c / n * 1e9,
                        best_c / best_u
                    );
                }};
            }
            pair!(Xyz);
            pair!(Xzy);
            pair!(Yxz);
            pair!(Yzx);
            pair!(Zxy);
            pair!(Zyx);
            pair!(Xyx);
            pair!(Xzx);
            pair!(Yxy);
            pair!(Yzy);
            pair!(Zxz);
            pair!(Zyz);
        }
        _ => eprintln!(
            "usage: profile floor|scalar|checked|scalar_yxz|checked_yxz|scalar32|glam|glam32|batch|angles|batch32|angles32|interleave|interleave_batch|big_batch|none"
        ),
    }
    println!("{acc}");
}

fn to_f32(ms: &[[[f64; 3]; 3]]) -> Vec<[[f32; 3]; 3]> {
    ms.iter().map(|m| m.map(|r| r.map(|x| x as f32))).collect()
}

/// The minimum over `rounds` of each closure's time, the closures run in
/// turn within every round (so load from other processes hits all alike);
/// seconds.
fn interleaved<const N: usize>(rounds: usize, mut fs: [&mut dyn FnMut(); N]) -> [f64; N] {
    let mut best = [f64::INFINITY; N];
    for _ in 0..rounds {
        for (f, b) in fs.iter_mut().zip(&mut best) {
            let t = std::time::Instant::now();
            f();
            *b = b.min(t.elapsed().as_secs_f64());
        }
    }
    best
}

/// Batch (both layouts, f64 and f32) against glam's `to_euler` (f64
/// `DMat3`, f32 `Mat3`) on the same matrices, per sequence, in ns per
/// matrix and as glam's time over the batch's.
fn interleave_batch(ms: &[[[f64; 3]; 3]]) {
    let ms32 = to_f32(ms);
    let g64: Vec<glam::DMat3> = ms.iter().map(rotseq_benches::to_glam).collect();
    let g32: Vec<glam::Mat3> = g64.iter().map(|m| m.as_mat3()).collect();
    let n = ms.len();
    let mut out = rotseq::batch::buffer::<f64>(n);
    let mut out32 = rotseq::batch::buffer::<f32>(n);
    let (mut a64, mut a32) = (vec![[0.0; 3]; n], vec![[0.0f32; 3]; n]);
    let (mut l64, mut l32) = (vec![false; n], vec![false; n]);
    println!("batch path: {:?}", rotseq::batch::simd_level());
    println!(
        "seq  | f64 batch  angles  glam   glam/batch glam/angles | f32 batch  angles  glam   glam/batch glam/angles"
    );
    for kind in rotseq::SequenceKind::ALL {
        let order = rotseq_benches::glam_order(kind);
        let form = rotseq::Form::VectorIntrinsic;
        let (mut sink, mut sink32) = (0.0f64, 0.0f32);
        let t = interleaved(
            300,
            [
                &mut || {
                    kind.decompose_batch(form, black_box(ms), &mut out)
                        .expect("lengths")
                },
                &mut || {
                    kind.decompose_batch_angles(form, black_box(ms), &mut a64, &mut l64)
                        .expect("lengths")
                },
                &mut || {
                    for m in black_box(&g64) {
                        let (x, y, z) = m.to_euler(order);
                        sink += x + y + z;
                    }
                },
                &mut || {
                    kind.decompose_batch(form, black_box(&ms32), &mut out32)
                        .expect("lengths")
                },
                &mut || {
                    kind.decompose_batch_angles(form, black_box(&ms32), &mut a32, &mut l32)
                        .expect("lengths")
                },
                &mut || {
                    for m in black_box(&g32) {
                        let (x, y, z) = m.to_euler(order);
                        sink32 += x + y + z;
                    }
                },
            ],
        );
        black_box((sink, sink32));
        let ns = t.map(|s| s / n as f64 * 1e9);
        println!(
            "{kind} | {:8.2} {:7.2} {:6.2} {:9.1}x {:9.1}x | {:8.2} {:7.2} {:6.2} {:9.1}x {:9.1}x",
            ns[0],
            ns[1],
            ns[2],
            t[2] / t[0],
            t[2] / t[1],
            ns[3],
            ns[4],
            ns[5],
            t[5] / t[3],
            t[5] / t[4]
        );
    }
}

/// Out of cache (4,000,000 matrices: 288 MB in): the angles layout and the
/// `Decomposition` layout against their read+write floors (read 72 bytes,
/// write 24 or 48), ZXY vector intrinsic, interleaved, the minimum of 40
/// rounds.
fn big_batch() {
    const BIG: usize = 4_000_000;
    let ms = rotseq_benches::rotations(BIG, 43);
    let mut out = rotseq::batch::buffer::<f64>(BIG);
    let (mut angles, mut locked) = (vec![[0.0; 3]; BIG], vec![false; BIG]);
    let (mut out24, mut out48) = (vec![[0.0f64; 3]; BIG], vec![[0.0f64; 6]; BIG]);
    let t = interleaved(
        40,
        [
            &mut || {
                Zxy::decompose_batch_angles(
                    VectorIntrinsic,
                    black_box(&ms),
                    &mut angles,
                    &mut locked,
                )
                .expect("lengths")
            },
            &mut || {
                for (m, o) in black_box(&ms).iter().zip(&mut out24) {
                    *o = [
                        m[0][0] + m[0][1] + m[0][2],
                        m[1][0] + m[1][1] + m[1][2],
                        m[2][0] + m[2][1] + m[2][2],
                    ];
                }
            },
            &mut || {
                Zxy::decompose_batch(VectorIntrinsic, black_box(&ms), &mut out).expect("lengths")
            },
            &mut || {
                for (m, o) in black_box(&ms).iter().zip(&mut out48) {
                    let r = [m[0][0] + m[0][1], m[0][2] + m[1][0], m[1][1] + m[1][2]];
                    *o = [r[0], r[1], r[2], m[2][0], m[2][1], m[2][2]];
                }
            },
        ],
    );
    black_box((&out24, &out48));
    let ns = t.map(|s| s / BIG as f64 * 1e9);
    println!(
        "angles {:.2} ns, floor read 72 + write 24 {:.2} ns, ratio {:.3}",
        ns[0],
        ns[1],
        t[0] / t[1]
    );
    println!(
        "Decomposition {:.2} ns, floor read 72 + write 48 {:.2} ns, ratio {:.3}",
        ns[2],
        ns[3],
        t[2] / t[3]
    );
}
