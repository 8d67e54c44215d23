//! One pass of one benchmark body over the benchmark's matrices, for
//! instruction counts where `perf stat` has no counters (virtual machines):
//! `valgrind --tool=callgrind target/release/examples/profile scalar`
//! (also `floor`, `glam`, `batch`, `batch_checked`, `check_rotations`,
//! `angles`, `checked`, `scalar32`, `glam32`; `scalar`, `checked`,
//! `scalar32`, `glam` and `glam32` take a sequence as a second argument,
//! ZXY by default), then divide by the 4096 matrices (after subtracting
//! `none`, the set-up alone).
//!
//! `ratios` times, interleaved in one process and as the minimum of many
//! rounds (robust to load from other processes on a shared machine),
//! rotseq's scalar decomposition against glam's `DMat3::to_euler` (f64),
//! `Mat3::to_euler` (f32) and the libm floor, and the checked against the
//! unchecked path,
//! on all 12 sequences: a quick check of the ratios, not the benchmark.
//! For compose: `compose`, `compose_glam`, `compose_batch` and
//! `compose_none` (the cost of building the angles, to subtract).
//!
//! `checked_batch [4096|1000000]` times, interleaved, the unchecked batch,
//! the checked batch (`decompose_batch_checked`), the scalar checked loop
//! (the `checked` body: `Sequence::decompose` per matrix) and the check
//! alone (`batch::check_rotations`), per sequence, in cache (4096
//! matrices) and out of cache (1,000,000), both sizes by default; then, in
//! the same rounds, the unchecked and the checked batch on the same
//! rotations rounded to f32 (whose lanes run the cross-product certificate
//! at f32's default tolerance, as f64's do at its own).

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

/// glam's `to_euler` on its f64 and f32 matrices, so that one timing body
/// serves both; inlined, so the loop is glam's call as before.
trait ToEuler {
    type Scalar: rotseq::Real;
    fn to_euler(&self, order: glam::EulerRot) -> (Self::Scalar, Self::Scalar, Self::Scalar);
}

impl ToEuler for glam::DMat3 {
    type Scalar = f64;
    #[inline(always)]
    fn to_euler(&self, order: glam::EulerRot) -> (f64, f64, f64) {
        glam::DMat3::to_euler(self, order)
    }
}

impl ToEuler for glam::Mat3 {
    type Scalar = f32;
    #[inline(always)]
    fn to_euler(&self, order: glam::EulerRot) -> (f32, f32, f32) {
        glam::Mat3::to_euler(self, order)
    }
}

/// glam's decomposition of every matrix, summed: the `glam` (DMat3) and
/// `glam32` (Mat3) bodies.
#[inline(never)]
fn glam_euler<S: Sequence, M: ToEuler>(g: &[M]) -> M::Scalar {
    let order = glam_order(S::KIND);
    let mut acc = <M::Scalar as rotseq::Real>::ZERO;
    for m in black_box(g) {
        let (x, y, z) = m.to_euler(order);
        acc = acc + (x + y + z);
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
        "glam" => glam_euler::<S, _>(&i.g),
        "glam32" => f64::from(glam_euler::<S, _>(&i.g32)),
        _ => unreachable!("checked by the caller"),
    }
}

/// The interleaved ratios of one sequence: each body timed once a round,
/// in turn, and the minimum of each over the rounds kept.
fn ratios<S: Sequence>(i: &Inputs, rounds: usize, best: &mut [f64; 6]) -> f64 {
    let mut acc = 0.0;
    for _ in 0..rounds {
        let mut time = |k: usize, f: &dyn Fn() -> f64| {
            let t = Instant::now();
            acc += f();
            best[k] = best[k].min(t.elapsed().as_secs_f64());
        };
        time(0, &|| scalar::<S, f64>(&i.ms));
        time(1, &|| glam_euler::<S, _>(&i.g));
        time(2, &|| f64::from(scalar::<S, f32>(&i.ms32)));
        time(3, &|| f64::from(glam_euler::<S, _>(&i.g32)));
        time(4, &|| checked::<S>(&i.ms));
        time(5, &|| floor(&i.ms));
    }
    acc
}

/// Prints one sequence's line of `ratios` from the minima `best`.
fn print_ratios<S: Sequence>(i: &Inputs, best: &[f64; 6]) {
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
            // 200 rounds a sequence in 5 passes over the sequences, not
            // in one stretch, so that a slow state of the host (about
            // 1.4x, at times longer than one sequence's stretch) does not
            // set a whole row's minima.
            let mut best = [[f64::INFINITY; 6]; 12];
            for _pass in 0..5 {
                let mut k = 0;
                macro_rules! one {
                    ($s:ident) => {
                        if seq == "ALL" || seq == rotseq::$s::NAME {
                            acc += ratios::<rotseq::$s>(&inputs, 40, &mut best[k]);
                        }
                        k += 1;
                    };
                }
                each_sequence!(one);
                let _ = k;
            }
            let mut k = 0;
            macro_rules! show {
                ($s:ident) => {
                    if seq == "ALL" || seq == rotseq::$s::NAME {
                        print_ratios::<rotseq::$s>(&inputs, &best[k]);
                    }
                    k += 1;
                };
            }
            each_sequence!(show);
            let _ = k;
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
        "batch_checked" => {
            let mut out = rotseq::batch::buffer(ms.len());
            Zxy::decompose_batch_checked(VectorIntrinsic, black_box(ms), &mut out, 1e-6)
                .expect("rotations pass");
            acc = out[17].angles.a1;
        }
        "check_rotations" => {
            rotseq::batch::check_rotations(black_box(ms), 1e-6).expect("rotations pass");
        }
        "batch32" => {
            let ms = to_f32(ms);
            let mut out = rotseq::batch::buffer(ms.len());
            Zxy::decompose_batch(VectorIntrinsic, black_box(&ms), &mut out).expect("equal lengths");
            acc = f64::from(out[17].angles.a1);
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
        "angles32" => {
            let ms = to_f32(ms);
            let (mut a, mut l) = (vec![[0.0f32; 3]; ms.len()], vec![false; ms.len()]);
            Zxy::decompose_batch_angles(VectorIntrinsic, black_box(&ms), &mut a, &mut l)
                .expect("equal lengths");
            acc = f64::from(a[17][0]);
        }
        "interleave_batch" => interleave_batch(ms),
        "checked_batch" => {
            let sizes = match seq.as_deref() {
                Some(n) => vec![n.parse().expect("a number of matrices")],
                None => vec![4096, 1_000_000],
            };
            for n in sizes {
                checked_batch(n);
            }
        }
        "big_batch" => big_batch(),
        "stream_sizes" => stream_sizes(),
        "none" => {}
        _ => eprintln!(
            "usage: profile floor|scalar|checked|scalar32|glam|glam32 [SEQ]|batch|batch_checked|check_rotations|angles|batch32|angles32|ratios [SEQ|all]|interleave_batch|checked_batch [N]|big_batch|stream_sizes|compose|compose_glam|compose_batch|compose_none|none"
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
    // The rounds of each sequence in 6 passes over all 12, not in one
    // stretch: the host's slow state (about 1.4x) can last longer than one
    // sequence's stretch (about 0.25 s), and then took a whole row (YZY's
    // batch and glam alike 1.4x slower in one run); spread over the run,
    // each minimum has some rounds in the fast state.
    let mut best = [[f64::INFINITY; 6]; 12];
    for _pass in 0..6 {
        for (kind, best) in rotseq::SequenceKind::ALL.into_iter().zip(&mut best) {
            let order = rotseq_benches::glam_order(kind);
            let form = rotseq::Form::VectorIntrinsic;
            let (mut sink, mut sink32) = (0.0f64, 0.0f32);
            let t = interleaved(
                50,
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
            for (b, t) in best.iter_mut().zip(t) {
                *b = b.min(t);
            }
        }
    }
    for (kind, t) in rotseq::SequenceKind::ALL.into_iter().zip(best) {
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
/// write 24 or 56, the size of `Decomposition<f64>`), ZXY vector
/// intrinsic, interleaved, the minimum of 40 rounds; the angles layout
/// also on the AVX2 lanes forced (the level-forcing hidden
/// `angles_slice_at`), streamed and with normal stores.
fn big_batch() {
    use rotseq::batch::{BatchReal, SimdLevel};
    const BIG: usize = 4_000_000;
    let ms = rotseq_benches::rotations(BIG, 43);
    let mut out = rotseq::batch::buffer::<f64>(BIG);
    let (mut angles, mut locked) = (vec![[0.0; 3]; BIG], vec![false; BIG]);
    let (mut angles2, mut locked2) = (vec![[0.0; 3]; BIG], vec![false; BIG]);
    let (mut angles3, mut locked3) = (vec![[0.0; 3]; BIG], vec![false; BIG]);
    let (mut angles4, mut locked4) = (vec![[0.0; 3]; BIG], vec![false; BIG]);
    // The AVX2 lanes where this CPU (and ROTSEQ_SIMD) allows them, else the
    // batch path's own level: the forcing functions refuse a level that is
    // not available.
    let forced = if SimdLevel::Avx2Fma.available() {
        SimdLevel::Avx2Fma
    } else {
        rotseq::batch::simd_level()
    };
    let avx2 = |ms: &[[[f64; 3]; 3]], a: &mut [[f64; 3]], l: &mut [bool]| {
        <f64 as BatchReal>::angles_slice_at::<Zxy, VectorIntrinsic>(forced, ms, a, l);
    };
    let (mut out24, mut out56) = (vec![[0.0f64; 3]; BIG], vec![[0.0f64; 7]; BIG]);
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
                // The angles layout with normal stores (streaming off).
                rotseq::batch::set_stream_min_bytes(usize::MAX);
                Zxy::decompose_batch_angles(
                    VectorIntrinsic,
                    black_box(&ms),
                    &mut angles2,
                    &mut locked2,
                )
                .expect("lengths");
                rotseq::batch::set_stream_min_bytes(1 << 20);
            },
            &mut || {
                for (m, o) in black_box(&ms).iter().zip(&mut out56) {
                    let r = [m[0][0] + m[0][1], m[0][2] + m[1][0], m[1][1] + m[1][2]];
                    *o = [r[0], r[1], r[2], m[2][0], m[2][1], m[2][2], r[0]];
                }
            },
            // The AVX2 lanes, streamed (past the default threshold).
            &mut || avx2(black_box(&ms), &mut angles3, &mut locked3),
            &mut || {
                // The AVX2 lanes with normal stores (streaming off).
                rotseq::batch::set_stream_min_bytes(usize::MAX);
                avx2(black_box(&ms), &mut angles4, &mut locked4);
                rotseq::batch::set_stream_min_bytes(1 << 20);
            },
        ],
    );
    black_box((&out24, &out56));
    let ns = t.map(|s| s / BIG as f64 * 1e9);
    println!(
        "angles {:.2} ns, floor read 72 + write 24 {:.2} ns, ratio {:.3}",
        ns[0],
        ns[1],
        t[0] / t[1]
    );
    println!(
        "Decomposition {:.2} ns, floor read 72 + write 56 {:.2} ns, ratio {:.3}",
        ns[2],
        ns[4],
        t[2] / t[4]
    );
    println!(
        "angles, normal stores (streaming off) {:.2} ns, ratio to the floor {:.3}, streamed/normal {:.3}",
        ns[3],
        t[3] / t[1],
        t[0] / t[3]
    );
    println!(
        "AVX2 angles (forced; widest here {:?}): streamed {:.2} ns, ratio to the floor {:.3}; normal stores {:.2} ns, ratio {:.3}; streamed/normal {:.3}",
        rotseq::batch::simd_level(),
        ns[5],
        t[5] / t[1],
        ns[6],
        t[6] / t[1],
        t[5] / t[6]
    );
    assert_eq!(
        (&angles, &locked),
        (&angles2, &locked2),
        "streamed and normal differ"
    );
    assert_eq!(
        (&angles3, &locked3),
        (&angles4, &locked4),
        "AVX2 streamed and normal differ"
    );
    assert_eq!(
        (&angles, &locked),
        (&angles3, &locked3),
        "AVX2 and the widest level differ"
    );
}

/// The angles layout (ZXY vector intrinsic, f64) with and without
/// streaming stores, at sizes around the streaming threshold (1 MiB of
/// angles, 43,691 matrices), interleaved with its read+write floor (normal
/// stores): ns per matrix, minimum of the rounds.
fn stream_sizes() {
    use rotseq::batch::set_stream_min_bytes;
    for n in [
        4096usize, 16_384, 32_768, 65_536, 131_072, 524_288, 2_000_000,
    ] {
        let ms = rotseq_benches::rotations(n, 43);
        let (mut a1, mut l1) = (vec![[0.0; 3]; n], vec![false; n]);
        let (mut a2, mut l2) = (vec![[0.0; 3]; n], vec![false; n]);
        let mut out24 = vec![[0.0f64; 3]; n];
        let rounds = (200_000_000 / (n * 100)).clamp(20, 2000);
        let t = interleaved(
            rounds,
            [
                &mut || {
                    set_stream_min_bytes(0);
                    Zxy::decompose_batch_angles(VectorIntrinsic, black_box(&ms), &mut a1, &mut l1)
                        .expect("lengths");
                },
                &mut || {
                    set_stream_min_bytes(usize::MAX);
                    Zxy::decompose_batch_angles(VectorIntrinsic, black_box(&ms), &mut a2, &mut l2)
                        .expect("lengths");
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
            ],
        );
        set_stream_min_bytes(1 << 20);
        assert_eq!((&a1, &l1), (&a2, &l2), "streamed and normal differ");
        black_box(&out24);
        let ns = t.map(|s| s / n as f64 * 1e9);
        println!(
            "{n:>9} matrices: streamed {:.2} ns, normal {:.2} ns, streamed/normal {:.3}, floor {:.2} ns, streamed/floor {:.3}, normal/floor {:.3}",
            ns[0],
            ns[1],
            t[0] / t[1],
            ns[2],
            t[0] / t[2],
            t[1] / t[2]
        );
    }
}

/// The checked batch against the unchecked batch and the scalar checked
/// loop, per sequence (vector intrinsic, f64, the default tolerance 1e-6),
/// on `n` rotations, and the f32 checked batch against the f32 unchecked
/// batch (the same rotations rounded, f32's default tolerance 1e-4) as the
/// last columns: ns per matrix, minima over interleaved rounds (at least
/// 200).
fn checked_batch(n: usize) {
    let ms = rotseq_benches::rotations(n, 43);
    let rounds = (400_000_000 / (n * 20)).clamp(200, 2000);
    println!(
        "checked batch, {n} matrices, {rounds} rounds, path {:?}",
        rotseq::batch::simd_level()
    );
    println!(
        "seq | unchecked  checked  scalar checked  check alone | checked/unchecked  scalar/checked | f32 unchecked  f32 checked  f32 checked/unchecked"
    );
    macro_rules! one {
        ($s:ident) => {
            checked_batch_one::<rotseq::$s>(&ms, rounds);
        };
    }
    each_sequence!(one);
}

fn checked_batch_one<S: BatchSequence>(ms: &[M3], rounds: usize) {
    use rotseq::Real;
    let tol = f64::DEFAULT_TOLERANCE;
    let tol32 = f32::DEFAULT_TOLERANCE;
    let n = ms.len();
    let ms32 = to_f32(ms);
    let mut out = rotseq::batch::buffer::<f64>(n);
    let mut out2 = rotseq::batch::buffer::<f64>(n);
    let mut out32 = rotseq::batch::buffer::<f32>(n);
    let mut out32c = rotseq::batch::buffer::<f32>(n);
    let mut sink = 0.0;
    let t = interleaved(
        rounds,
        [
            &mut || S::decompose_batch(VectorIntrinsic, black_box(ms), &mut out).expect("lengths"),
            &mut || {
                S::decompose_batch_checked(VectorIntrinsic, black_box(ms), &mut out2, tol)
                    .expect("rotations pass")
            },
            // The `checked` body of `ratios` itself (angles summed, not
            // stored): a second caller of `decompose` here made LLVM keep
            // it out of line in `checked` (callgrind, ZXY: 341
            // instructions a matrix instead of 310).
            &mut || sink += checked::<S>(ms),
            &mut || rotseq::batch::check_rotations(black_box(ms), tol).expect("rotations pass"),
            // f32: the certificate (1e-4 is in f32's range, 2^-15 to
            // 1/16) fused into the decomposition, as for f64.
            &mut || {
                S::decompose_batch(VectorIntrinsic, black_box(&ms32), &mut out32).expect("lengths")
            },
            &mut || {
                S::decompose_batch_checked(VectorIntrinsic, black_box(&ms32), &mut out32c, tol32)
                    .expect("f32 rotations pass")
            },
        ],
    );
    assert_eq!(out, out2, "checked and unchecked batch differ");
    assert_eq!(out32, out32c, "f32 checked and unchecked batch differ");
    black_box(sink);
    let ns = t.map(|s| s / n as f64 * 1e9);
    println!(
        "{} | {:9.2} {:8.2} {:15.2} {:12.2} | {:17.3} {:15.2} | {:13.2} {:12.2} {:21.3}",
        S::NAME,
        ns[0],
        ns[1],
        ns[2],
        ns[3],
        t[1] / t[0],
        t[2] / t[1],
        ns[4],
        ns[5],
        t[5] / t[4]
    );
}
