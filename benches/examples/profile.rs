//! One pass of one benchmark body over the benchmark's matrices, for
//! instruction counts where `perf stat` has no counters (virtual machines):
//! `valgrind --tool=callgrind target/release/examples/profile scalar`
//! (also `floor`, `glam`, `batch`, `angles`, `checked`, `scalar32`,
//! `glam32`; `scalar`, `checked`, `scalar32`, `glam` and `glam32` take a
//! sequence as a second argument, ZXY by default), then divide by the 4096
//! matrices (after subtracting `none`, the set-up alone).
//!
//! `ratios` times, interleaved in one process and as the minimum of many
//! rounds (robust to load from other processes on a shared machine),
//! rotseq's scalar decomposition against glam's `DMat3::to_euler` (f64),
//! `Mat3::to_euler` (f32) and the libm floor, and the checked against the
//! unchecked path,
//! on all 12 sequences: a quick check of the ratios, not the benchmark.

use rotseq::batch::BatchSequence;
use rotseq::{Sequence, VectorIntrinsic, Zxy};
use rotseq_benches::{M3, glam_order};
use std::hint::black_box;
use std::time::Instant;

#[inline(never)]
fn scalar<S: Sequence, T: rotseq::Real>(ms: &[[[T; 3]; 3]]) -> T {
    let mut acc = T::ZERO;
    for m in black_box(ms) {
        let d = S::decompose_rows_unchecked(VectorIntrinsic, m);
        acc = acc + d.angles.a1 + d.angles.a2 + d.angles.a3;
    }
    acc
}

#[inline(never)]
fn checked<S: Sequence>(ms: &[M3]) -> f64 {
    let mut acc = 0.0;
    for m in black_box(ms) {
        if let Ok(d) = S::decompose(VectorIntrinsic, m) {
            acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
        }
    }
    acc
}

#[inline(never)]
fn glam64<S: Sequence>(g: &[glam::DMat3]) -> f64 {
    let order = glam_order(S::KIND);
    let mut acc = 0.0;
    for m in black_box(g) {
        let (x, y, z) = m.to_euler(order);
        acc += x + y + z;
    }
    acc
}

#[inline(never)]
fn glam32<S: Sequence>(g: &[glam::Mat3]) -> f32 {
    let order = glam_order(S::KIND);
    let mut acc = 0.0;
    for m in black_box(g) {
        let (x, y, z) = m.to_euler(order);
        acc += x + y + z;
    }
    acc
}

/// The libm floor: 3 atan2 and 1 sqrt per matrix (ZXY's vector-intrinsic
/// entries), what a decomposition on libm's atan2 cannot go below.
#[inline(never)]
fn floor(ms: &[M3]) -> f64 {
    let mut acc = 0.0;
    for m in black_box(ms) {
        let h = (m[2][0] * m[2][0] + m[2][2] * m[2][2]).sqrt();
        acc += m[2][1].atan2(h) + m[2][0].atan2(m[2][2]) + m[1][0].atan2(m[0][0]);
    }
    acc
}

/// The inputs of every mode: the benchmark's 4096 rotations in each layout.
struct Inputs {
    ms: Vec<M3>,
    ms32: Vec<[[f32; 3]; 3]>,
    g: Vec<glam::DMat3>,
    g32: Vec<glam::Mat3>,
}

/// One pass of `mode` on sequence `S`, for callgrind.
fn once<S: Sequence>(mode: &str, i: &Inputs) -> f64 {
    match mode {
        "scalar" => scalar::<S, f64>(&i.ms),
        "checked" => checked::<S>(&i.ms),
        "scalar32" => f64::from(scalar::<S, f32>(&i.ms32)),
        "glam" => glam64::<S>(&i.g),
        "glam32" => f64::from(glam32::<S>(&i.g32)),
        _ => unreachable!("checked by the caller"),
    }
}

/// The interleaved ratios of one sequence: each body timed once a round,
/// in turn, and the minimum of each over the rounds kept.
fn ratios<S: Sequence>(i: &Inputs, rounds: usize) -> f64 {
    let mut best = [f64::INFINITY; 6];
    let mut acc = 0.0;
    for _ in 0..rounds {
        let mut time = |k: usize, f: &dyn Fn() -> f64| {
            let t = Instant::now();
            acc += f();
            best[k] = best[k].min(t.elapsed().as_secs_f64());
        };
        time(0, &|| scalar::<S, f64>(&i.ms));
        time(1, &|| glam64::<S>(&i.g));
        time(2, &|| f64::from(scalar::<S, f32>(&i.ms32)));
        time(3, &|| f64::from(glam32::<S>(&i.g32)));
        time(4, &|| checked::<S>(&i.ms));
        time(5, &|| floor(&i.ms));
    }
    let ns = best.map(|b| b / i.ms.len() as f64 * 1e9);
    println!(
        "{}: f64 {:.1} ns, glam {:.1} ns, glam/rotseq {:.2}, libm floor/rotseq {:.2} | f32 {:.1} ns, glam Mat3 {:.1} ns, glam/rotseq {:.2} | checked {:.1} ns, checked/unchecked {:.3}",
        S::NAME,
        ns[0],
        ns[1],
        ns[1] / ns[0],
        ns[5] / ns[0],
        ns[2],
        ns[3],
        ns[3] / ns[2],
        ns[4],
        ns[4] / ns[0],
    );
    acc
}

/// Calls `$one!(Type)` for each of the twelve sequences.
macro_rules! each_sequence {
    ($one:ident) => {
        $one!(Xyz);
        $one!(Xzy);
        $one!(Yxz);
        $one!(Yzx);
        $one!(Zxy);
        $one!(Zyx);
        $one!(Xyx);
        $one!(Xzx);
        $one!(Yxy);
        $one!(Yzy);
        $one!(Zxz);
        $one!(Zyz);
    };
}

fn main() {
    let ms = rotseq_benches::rotations(4096, 7);
    let inputs = Inputs {
        ms32: ms.iter().map(|m| m.map(|r| r.map(|x| x as f32))).collect(),
        g: ms.iter().map(rotseq_benches::to_glam).collect(),
        g32: ms
            .iter()
            .map(|m| rotseq_benches::to_glam(m).as_mat3())
            .collect(),
        ms,
    };
    let ms = &inputs.ms;
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_default();
    let seq = args.next();
    let mut acc = 0.0;
    match which.as_str() {
        "floor" => acc = floor(ms),
        "scalar" | "checked" | "scalar32" | "glam" | "glam32" => {
            let seq = seq.unwrap_or_else(|| "ZXY".into()).to_ascii_uppercase();
            macro_rules! one {
                ($s:ident) => {
                    if seq == rotseq::$s::NAME {
                        acc += once::<rotseq::$s>(&which, &inputs);
                    }
                };
            }
            each_sequence!(one);
        }
        "ratios" => {
            let seq = seq.unwrap_or_else(|| "ALL".into()).to_ascii_uppercase();
            macro_rules! one {
                ($s:ident) => {
                    if seq == "ALL" || seq == rotseq::$s::NAME {
                        acc += ratios::<rotseq::$s>(&inputs, 200);
                    }
                };
            }
            each_sequence!(one);
        }
        "angles" => {
            let (mut a, mut l) = (vec![[0.0; 3]; ms.len()], vec![false; ms.len()]);
            Zxy::decompose_batch_angles(VectorIntrinsic, black_box(ms), &mut a, &mut l)
                .expect("equal lengths");
            acc = a[17][0];
        }
        "batch" => {
            let mut out = rotseq::batch::buffer(ms.len());
            Zxy::decompose_batch(VectorIntrinsic, black_box(ms), &mut out).expect("equal lengths");
            acc = out[17].angles.a1;
        }
        "none" => {}
        _ => eprintln!(
            "usage: profile floor|scalar|checked|scalar32|glam|glam32 [SEQ]|batch|angles|ratios [SEQ|all]|none"
        ),
    }
    println!("{acc}");
}
