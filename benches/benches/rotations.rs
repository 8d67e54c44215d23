//! rotseq against glam, nalgebra and the floors, on identical inputs in
//! one run. `cargo bench -p rotseq-benches` (a few minutes); then
//! `python3 benches/report.py` prints the BENCHMARKS.md table from
//! criterion's medians. Groups:
//!
//! - `decompose/<SEQ>`: rotseq scalar (type path, unchecked and checked),
//!   rotseq batch (type path and run-time `SequenceKind`, `Decomposition`
//!   and angles-only layouts), glam `to_euler`, nalgebra
//!   `euler_angles_ordered` (Cardan only: it panics on proper Euler) on
//!   the same N matrices, plus for ZYX nalgebra's `euler_angles`.
//! - `floor`: 3 libm atan2 + 1 sqrt per matrix; reading the 72 bytes (nine
//!   independent accumulators, so the floor is the load rate, not the
//!   latency of one chain of additions); reading them and writing 24 bytes
//!   (the angles layout) or 56 (a `Decomposition<f64>`); the hand-monomorphised
//!   f64 ZXY decomposition (is generic `Real` free?).
//! - `big`: 4,000,000 matrices (288 MB, out of cache): batch in both
//!   layouts, glam, and the read and read+write floors.
//! - `compose/<SEQ>`: rotseq scalar and batch (`compose_batch`, angles
//!   slice in, matrices out) vs glam `from_euler`, nalgebra
//!   `from_euler_angles` (its one sequence). Interleaved ratios, robust to
//!   a loaded machine: `cargo run --release -p rotseq-benches --example
//!   compose_ratio`.
//! - `f32`: the batch path (both layouts) and the scalar path on f32, and
//!   glam's f32 `Mat3::to_euler`.
//! - `rayon`: 1M matrices, batch on 1 thread vs 2.

use criterion::{BenchmarkId, Criterion, Throughput, black_box, criterion_group, criterion_main};
use rotseq::batch::BatchSequence;
use rotseq::{Angles, Decomposition, Form, Sequence, SequenceKind, VectorIntrinsic};
use rotseq_benches::{
    M3, angles, check_mapping, glam_order, nalgebra_axes, rotations, to_glam, to_nalgebra,
};
use std::time::Duration;

/// Matrices per iteration: 4096 x 72 bytes = 288 KiB, in L2 (so the
/// batch path measures arithmetic, and the memory floor says what reading
/// costs from there).
const N: usize = 4096;

fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(900))
        .without_plots()
}

fn decompose_one<S: BatchSequence>(c: &mut Criterion, ms: &[M3]) {
    let kind = S::KIND;
    let glam_ms: Vec<glam::DMat3> = ms.iter().map(to_glam).collect();
    let na_ms: Vec<nalgebra::Rotation3<f64>> = ms.iter().map(to_nalgebra).collect();
    let mut out: Vec<Decomposition<f64>> = rotseq::batch::buffer(ms.len());
    let (mut angles, mut locked) = (vec![[0.0; 3]; ms.len()], vec![false; ms.len()]);
    let mut g = c.benchmark_group(format!("decompose/{}", S::NAME));
    g.throughput(Throughput::Elements(ms.len() as u64));
    g.bench_function("rotseq_scalar", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for m in black_box(ms) {
                let d = S::decompose_rows_unchecked(VectorIntrinsic, m);
                acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
            }
            acc
        })
    });
    g.bench_function("rotseq_checked", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for m in black_box(ms) {
                if let Ok(d) = S::decompose(VectorIntrinsic, m) {
                    acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
                }
            }
            acc
        })
    });
    g.bench_function("rotseq_batch", |b| {
        b.iter(|| S::decompose_batch(VectorIntrinsic, black_box(ms), &mut out))
    });
    g.bench_function("rotseq_batch_angles", |b| {
        b.iter(|| {
            S::decompose_batch_angles(VectorIntrinsic, black_box(ms), &mut angles, &mut locked)
        })
    });
    g.bench_function("rotseq_batch_kind", |b| {
        b.iter(|| black_box(kind).decompose_batch(Form::VectorIntrinsic, black_box(ms), &mut out))
    });
    // The floors again in every group: the machine is shared, so each
    // row's ratios come from measurements seconds apart.
    g.bench_function("floor_atan2x3_sqrt", |b| {
        b.iter(|| atan2_floor(black_box(ms)))
    });
    g.bench_function("floor_read_72_bytes", |b| {
        b.iter(|| read_floor(black_box(ms)))
    });
    g.bench_function("floor_read_write_24", |b| {
        b.iter(|| read_write_floor(black_box(ms), &mut angles))
    });
    let order = glam_order(kind);
    g.bench_function("glam", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for m in black_box(&glam_ms) {
                let (x, y, z) = m.to_euler(order);
                acc += x + y + z;
            }
            acc
        })
    });
    if !kind.is_euler() {
        let axes = nalgebra_axes(kind);
        g.bench_function("nalgebra_ordered", |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for r in black_box(&na_ms) {
                    let (a, _) = r.euler_angles_ordered(axes, false);
                    acc += a[0] + a[1] + a[2];
                }
                acc
            })
        });
    }
    if kind == SequenceKind::Zyx {
        // euler_angles: R = Rz(yaw) Ry(pitch) Rx(roll), rotseq's ZYX vector
        // intrinsic, returned as (roll, pitch, yaw).
        g.bench_function("nalgebra_euler_angles", |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for r in black_box(&na_ms) {
                    let (x, y, z) = r.euler_angles();
                    acc += x + y + z;
                }
                acc
            })
        });
    }
    g.finish();
}

/// The generated ZXY vector-intrinsic decomposition with T = f64 written
/// out by hand (benchmark only): the competitor that shows the generic
/// `Real` code costs nothing after monomorphisation.
#[inline(never)]
fn zxy_vector_intrinsic_f64(m: &M3) -> [f64; 3] {
    let (mid, es, ec) = (m[2][1], -m[2][0], m[2][2]);
    let h = (es * es + ec * ec).sqrt();
    let a2 = mid.atan2(h);
    let (a3, s3, c3) = if h > 2.0 * f64::EPSILON {
        let a = es.atan2(ec);
        (
            if a <= -std::f64::consts::PI {
                std::f64::consts::PI
            } else {
                a
            },
            es / h,
            ec / h,
        )
    } else {
        (0.0, 0.0, 1.0)
    };
    let y = s3 * m[1][2] + c3 * m[1][0];
    let x = s3 * m[0][2] + c3 * m[0][0];
    let a1 = y.atan2(x);
    let a1 = if a1 <= -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        a1
    };
    [a1, a2, a3]
}

/// The scalar floor: 3 libm atan2 and 1 sqrt per matrix, on ZXY's
/// vector-intrinsic entries.
fn atan2_floor(ms: &[M3]) -> f64 {
    let mut acc = 0.0;
    for m in ms {
        let h = (m[2][0] * m[2][0] + m[2][2] * m[2][2]).sqrt();
        acc += m[2][1].atan2(h) + m[2][0].atan2(m[2][2]) + m[1][0].atan2(m[0][0]);
    }
    acc
}

/// The memory floor: read the 72 bytes of every matrix, into nine
/// independent accumulators (one would measure the latency of a chain of
/// dependent additions, 1.69 ns a matrix here, not the loads).
fn read_floor(ms: &[M3]) -> f64 {
    let mut acc = [0.0; 9];
    for m in ms {
        for i in 0..9 {
            acc[i] += m[i / 3][i % 3];
        }
    }
    acc.iter().sum()
}

/// Read+write floor of the angles layout: read the 72 bytes, write 24
/// (three sums of a row each, so every entry is read and no chain crosses
/// matrices).
fn read_write_floor(ms: &[M3], out: &mut [[f64; 3]]) {
    for (m, o) in ms.iter().zip(out) {
        *o = [
            m[0][0] + m[0][1] + m[0][2],
            m[1][0] + m[1][1] + m[1][2],
            m[2][0] + m[2][1] + m[2][2],
        ];
    }
}

/// Read+write floor of the `Decomposition` layout: read 72 bytes, write 56
/// (`size_of::<Decomposition<f64>>()`: three angles, the lock's value and
/// tags, the distance and the Euler flag, padded to 8).
fn read_write_56_floor(ms: &[M3], out: &mut [[f64; 7]]) {
    const _: () = assert!(size_of::<rotseq::Decomposition<f64>>() == 56);
    for (m, o) in ms.iter().zip(out) {
        let r = [m[0][0] + m[0][1], m[0][2] + m[1][0], m[1][1] + m[1][2]];
        *o = [r[0], r[1], r[2], m[2][0], m[2][1], m[2][2], r[0]];
    }
}

fn floors(c: &mut Criterion, ms: &[M3]) {
    let mut g = c.benchmark_group("floor");
    g.throughput(Throughput::Elements(ms.len() as u64));
    g.bench_function("atan2x3_sqrt", |b| b.iter(|| atan2_floor(black_box(ms))));
    g.bench_function("read_72_bytes", |b| b.iter(|| read_floor(black_box(ms))));
    let mut out24 = vec![[0.0; 3]; ms.len()];
    let mut out56 = vec![[0.0; 7]; ms.len()];
    g.bench_function("read_write_24", |b| {
        b.iter(|| read_write_floor(black_box(ms), &mut out24))
    });
    g.bench_function("read_write_56", |b| {
        b.iter(|| read_write_56_floor(black_box(ms), &mut out56))
    });
    g.bench_function("zxy_hand_f64", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for m in black_box(ms) {
                let a = zxy_vector_intrinsic_f64(m);
                acc += a[0] + a[1] + a[2];
            }
            acc
        })
    });
    g.bench_function("zxy_generated_f64", |b| {
        // The same, through the generated generic code, also behind a
        // call, so the two differ only in how the body was written.
        #[inline(never)]
        fn generated(m: &M3) -> [f64; 3] {
            rotseq::Zxy::decompose_rows_unchecked(VectorIntrinsic, m)
                .angles
                .to_array()
        }
        b.iter(|| {
            let mut acc = 0.0;
            for m in black_box(ms) {
                let a = generated(m);
                acc += a[0] + a[1] + a[2];
            }
            acc
        })
    });
    g.finish();
}

fn compose_one<S: BatchSequence>(c: &mut Criterion, a: &[Angles<f64>]) {
    let kind = S::KIND;
    let arr: Vec<[f64; 3]> = a.iter().map(|x| x.to_array()).collect();
    let mut out = vec![[[0.0; 3]; 3]; a.len()];
    let order = glam_order(kind);
    let mut g = c.benchmark_group(format!("compose/{}", S::NAME));
    g.throughput(Throughput::Elements(a.len() as u64));
    g.bench_function("rotseq", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for x in black_box(a) {
                let m = S::compose_rows(VectorIntrinsic, *x);
                acc += m[0][0] + m[1][1] + m[2][2] + m[0][1];
            }
            acc
        })
    });
    g.bench_function("rotseq_batch", |b| {
        b.iter(|| S::compose_batch(VectorIntrinsic, black_box(&arr), &mut out))
    });
    g.bench_function("glam", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for x in black_box(a) {
                let m = glam::DMat3::from_euler(order, x.a1, x.a2, x.a3);
                acc += m.x_axis.x + m.y_axis.y + m.z_axis.z + m.y_axis.x;
            }
            acc
        })
    });
    if kind == SequenceKind::Zyx {
        g.bench_function("nalgebra_from_euler_angles", |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for x in black_box(a) {
                    // roll about x, pitch y, yaw z: rotseq's ZYX a3, a2, a1.
                    let m = nalgebra::Rotation3::from_euler_angles(x.a3, x.a2, x.a1);
                    let m = m.matrix();
                    acc += m[(0, 0)] + m[(1, 1)] + m[(2, 2)] + m[(0, 1)];
                }
                acc
            })
        });
    }
    g.finish();
}

fn f32_batch(c: &mut Criterion, ms: &[M3]) {
    let ms32: Vec<[[f32; 3]; 3]> = ms.iter().map(|m| m.map(|r| r.map(|x| x as f32))).collect();
    let mut out: Vec<Decomposition<f32>> = rotseq::batch::buffer(ms.len());
    let mut g = c.benchmark_group("f32");
    g.throughput(Throughput::Elements(ms.len() as u64));
    g.bench_function("zxy_batch", |b| {
        b.iter(|| rotseq::Zxy::decompose_batch(VectorIntrinsic, black_box(&ms32), &mut out))
    });
    g.bench_function("zyz_batch", |b| {
        b.iter(|| rotseq::Zyz::decompose_batch(VectorIntrinsic, black_box(&ms32), &mut out))
    });
    let (mut angles, mut locked) = (vec![[0.0f32; 3]; ms.len()], vec![false; ms.len()]);
    g.bench_function("zxy_batch_angles", |b| {
        b.iter(|| {
            rotseq::Zxy::decompose_batch_angles(
                VectorIntrinsic,
                black_box(&ms32),
                &mut angles,
                &mut locked,
            )
        })
    });
    g.bench_function("zxy_scalar", |b| {
        b.iter(|| {
            let mut acc = 0.0f32;
            for m in black_box(&ms32) {
                let d = rotseq::Zxy::decompose_rows_unchecked(VectorIntrinsic, m);
                acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
            }
            acc
        })
    });
    g.bench_function("zyz_scalar", |b| {
        b.iter(|| {
            let mut acc = 0.0f32;
            for m in black_box(&ms32) {
                let d = rotseq::Zyz::decompose_rows_unchecked(VectorIntrinsic, m);
                acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
            }
            acc
        })
    });
    // glam's f32 Mat3 on the same matrices (column-major copies).
    let glam32: Vec<glam::Mat3> = ms.iter().map(|m| to_glam(m).as_mat3()).collect();
    for (name, order) in [
        ("zxy_glam", glam::EulerRot::ZXY),
        ("zyz_glam", glam::EulerRot::ZYZ),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut acc = 0.0f32;
                for m in black_box(&glam32) {
                    let (x, y, z) = m.to_euler(order);
                    acc += x + y + z;
                }
                acc
            })
        });
    }
    g.finish();
}

/// Out of cache: 4,000,000 matrices (288 MB in, 192 MB out as
/// `Decomposition`s, 100 MB as angles + flags).
fn big(c: &mut Criterion) {
    const BIG: usize = 4_000_000;
    let ms = rotations(BIG, 43);
    let glam_ms: Vec<glam::DMat3> = ms.iter().map(to_glam).collect();
    let mut out: Vec<Decomposition<f64>> = rotseq::batch::buffer(BIG);
    let (mut angles, mut locked) = (vec![[0.0; 3]; BIG], vec![false; BIG]);
    let mut out56 = vec![[0.0; 7]; BIG];
    let mut g = c.benchmark_group("big");
    g.sample_size(10);
    g.throughput(Throughput::Elements(BIG as u64));
    g.bench_function("zxy_batch", |b| {
        b.iter(|| rotseq::Zxy::decompose_batch(VectorIntrinsic, black_box(&ms), &mut out))
    });
    g.bench_function("zxy_batch_angles", |b| {
        b.iter(|| {
            rotseq::Zxy::decompose_batch_angles(
                VectorIntrinsic,
                black_box(&ms),
                &mut angles,
                &mut locked,
            )
        })
    });
    g.bench_function("read_72_bytes", |b| b.iter(|| read_floor(black_box(&ms))));
    g.bench_function("read_write_24", |b| {
        b.iter(|| read_write_floor(black_box(&ms), &mut angles))
    });
    g.bench_function("read_write_56", |b| {
        b.iter(|| read_write_56_floor(black_box(&ms), &mut out56))
    });
    g.bench_function("zxy_glam", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for m in black_box(&glam_ms) {
                let (x, y, z) = m.to_euler(glam::EulerRot::ZXY);
                acc += x + y + z;
            }
            acc
        })
    });
    g.finish();
}

fn parallel(c: &mut Criterion) {
    let ms = rotations(1_000_000, 42);
    let mut out: Vec<Decomposition<f64>> = rotseq::batch::buffer(ms.len());
    let mut g = c.benchmark_group("rayon");
    g.sample_size(10);
    g.throughput(Throughput::Elements(ms.len() as u64));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        g.bench_with_input(BenchmarkId::new("zxy_1M", threads), &threads, |b, _| {
            b.iter(|| {
                pool.install(|| {
                    rotseq::Zxy::par_decompose_batch(VectorIntrinsic, black_box(&ms), &mut out)
                })
            })
        });
    }
    g.bench_function("zxy_1M_plain", |b| {
        b.iter(|| rotseq::Zxy::decompose_batch(VectorIntrinsic, black_box(&ms), &mut out))
    });
    g.finish();
}

fn all(c: &mut Criterion) {
    let ms = rotations(N, 7);
    if let Err(e) = check_mapping(&ms) {
        panic!("the libraries do not compute the same rotations: {e}");
    }
    eprintln!("batch path: {:?}", rotseq::batch::simd_level());
    floors(c, &ms);
    macro_rules! each {
        ($f:ident, $arg:expr) => {
            $f::<rotseq::Xyz>(c, $arg);
            $f::<rotseq::Xzy>(c, $arg);
            $f::<rotseq::Yxz>(c, $arg);
            $f::<rotseq::Yzx>(c, $arg);
            $f::<rotseq::Zxy>(c, $arg);
            $f::<rotseq::Zyx>(c, $arg);
            $f::<rotseq::Xyx>(c, $arg);
            $f::<rotseq::Xzx>(c, $arg);
            $f::<rotseq::Yxy>(c, $arg);
            $f::<rotseq::Yzy>(c, $arg);
            $f::<rotseq::Zxz>(c, $arg);
            $f::<rotseq::Zyz>(c, $arg);
        };
    }
    each!(decompose_one, &ms);
    let a = angles(N, 8);
    each!(compose_one, &a);
    f32_batch(c, &ms);
    parallel(c);
    big(c);
}

criterion_group! {
    name = benches;
    config = config();
    targets = all
}
criterion_main!(benches);
