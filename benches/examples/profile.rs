//! One pass of one benchmark body over the benchmark's matrices, for
//! instruction counts where `perf stat` has no counters (virtual machines):
//! `valgrind --tool=callgrind target/release/examples/profile scalar`
//! (also `floor`, `glam`, `batch`, `angles`, `checked`, `scalar_yxz`,
//! `checked_yxz`, `scalar32`, `glam32`; for compose `compose`,
//! `compose_glam`, `compose_batch` and `compose_none`, the cost of building
//! the angles, to subtract), then divide by the 4096 matrices.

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
        "compose" | "compose_glam" | "compose_batch" | "compose_none" => {
            // Compose: the scalar generated function, glam's from_euler,
            // the batch path, or only building the angles (subtract it).
            let a = rotseq_benches::angles(ms.len(), 8);
            let arr: Vec<[f64; 3]> = a.iter().map(|x| x.to_array()).collect();
            match which.as_str() {
                "compose" => {
                    for x in black_box(&a) {
                        let m = Zxy::compose_rows(VectorIntrinsic, *x);
                        acc += m[0][0] + m[1][1] + m[2][2] + m[0][1];
                    }
                }
                "compose_glam" => {
                    for x in black_box(&a) {
                        let m = glam::DMat3::from_euler(glam::EulerRot::ZXY, x.a1, x.a2, x.a3);
                        acc += m.x_axis.x + m.y_axis.y + m.z_axis.z + m.y_axis.x;
                    }
                }
                "compose_batch" => {
                    let mut out = vec![[[0.0; 3]; 3]; arr.len()];
                    Zxy::compose_batch(VectorIntrinsic, black_box(&arr), &mut out)
                        .expect("equal lengths");
                    acc = out[17][0][0];
                }
                _ => acc = arr[17][0],
            }
        }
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
            "usage: profile floor|scalar|checked|scalar_yxz|checked_yxz|scalar32|glam|glam32|batch|angles|compose|compose_glam|compose_batch|compose_none|interleave|none"
        ),
    }
    println!("{acc}");
}
