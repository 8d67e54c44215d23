//! One pass of one benchmark body over the benchmark's matrices, for
//! instruction counts where `perf stat` has no counters (virtual machines):
//! `valgrind --tool=callgrind target/release/examples/profile scalar`
//! (also `floor`, `glam`, `batch`), then divide by the 4096 matrices.

use rotseq::batch::BatchSequence;
use rotseq::{Sequence, VectorIntrinsic, Zxy};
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
        _ => eprintln!("usage: profile floor|scalar|glam|batch"),
    }
    println!("{acc}");
}
