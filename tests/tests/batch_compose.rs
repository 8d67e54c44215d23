//! `compose_batch` (type path and `SequenceKind`) against the scalar
//! compose and against the plain product of the elementary matrices
//! (`rotseq_tests::plain`, libm's sin and cos), on every SIMD level this
//! CPU has, all 12 sequences, 4 forms, f64 and f32; the out-of-range and
//! non-finite angles the lane kernel never sees; slice lengths.

use rotseq::batch::{self, BatchSequence, SimdLevel};
use rotseq::{Angles, Form, FormSpec, Sequence, SequenceKind};
use rotseq_tests::{plain, simd_levels};

/// Deterministic angles: uniform in [-4 pi, 4 pi], then the doubles next
/// to multiples of pi/2 (where the sines and cosines are hardest), zeros of
/// both signs and a few large but in-range angles. 1003 in all, so every
/// lane width leaves a tail.
fn angles() -> Vec<[f64; 3]> {
    let mut state = 7u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * 4.0 * std::f64::consts::PI
    };
    let mut v: Vec<[f64; 3]> = (0..900).map(|_| [next(), next(), next()]).collect();
    for k in -20..20 {
        let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
        let up = f64::from_bits(x.to_bits() + 1);
        v.push([x, up, -x]);
        v.push([up, x, 45.553093477052]);
    }
    v.extend([[0.0, -0.0, 0.0], [-0.0, 0.0, -0.0], [1e4, -3e4, 65536.0]]);
    while v.len() < 1003 {
        v.push([next(), 0.5, next()]);
    }
    v
}

fn max_diff64(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    plain::max_diff(a, b)
}

fn max_diff32(a: &[[f32; 3]; 3], b: &[[f32; 3]; 3]) -> f32 {
    let mut m = 0.0f32;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

/// Every level against the scalar compose and the plain product, for `S`
/// in all four forms; returns the worst differences in eps (batch vs
/// scalar f64, batch vs plain f64, batch vs scalar f32).
fn check<S: BatchSequence>() -> (f64, f64, f64) {
    let a = angles();
    let a32: Vec<[f32; 3]> = a.iter().map(|x| x.map(|v| v as f32)).collect();
    let axes = S::AXES.map(|x| x as usize);
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for form in Form::ALL {
        for &level in simd_levels() {
            let mut out = vec![[[9.0; 3]; 3]; a.len()];
            batch::compose_batch_at::<S, _, f64>(level, form, &a, &mut out).unwrap();
            for (x, m) in a.iter().zip(&out) {
                let scalar = S::compose_rows(form, Angles::from(*x));
                let d = max_diff64(m, &scalar) / f64::EPSILON;
                assert!(
                    d <= 2.0,
                    "{} {form:?} {level:?} {x:?}: {d} eps from scalar",
                    S::NAME
                );
                let p = max_diff64(m, &plain::compose(axes, form, *x)) / f64::EPSILON;
                assert!(
                    p <= 4.0,
                    "{} {form:?} {level:?} {x:?}: {p} eps from plain",
                    S::NAME
                );
                worst = (worst.0.max(d), worst.1.max(p), worst.2);
            }
            let mut out32 = vec![[[9.0f32; 3]; 3]; a32.len()];
            batch::compose_batch_at::<S, _, f32>(level, form, &a32, &mut out32).unwrap();
            for (x, m) in a32.iter().zip(&out32) {
                let scalar = S::compose_rows(form, Angles::from(*x));
                let d = max_diff32(m, &scalar) / f32::EPSILON;
                assert!(
                    d <= 3.0,
                    "{} {form:?} {level:?} {x:?}: {d} eps (f32)",
                    S::NAME
                );
                worst.2 = worst.2.max(f64::from(d));
            }
        }
    }
    worst
}

#[test]
fn every_level_agrees_with_the_scalar_compose_and_the_plain_product() {
    macro_rules! each {
        ($($s:ident),*) => {
            let mut w = (0.0f64, 0.0f64, 0.0f64);
            $(
                let c = check::<rotseq::$s>();
                w = (w.0.max(c.0), w.1.max(c.1), w.2.max(c.2));
            )*
            eprintln!(
                "worst: f64 {:.3} eps from scalar, {:.3} eps from plain; f32 {:.3} eps from scalar ({:?})",
                w.0, w.1, w.2, batch::simd_level()
            );
        };
    }
    each!(Xyz, Xzy, Yxz, Yzx, Zxy, Zyx, Xyx, Xzx, Yxy, Yzy, Zxz, Zyz);
}

#[test]
fn avx2_and_avx512_lanes_give_the_same_bits() {
    // The same operations lane by lane (FMA included), so the accuracy
    // report's batch column does not depend on which of the two a machine
    // has. Only checked where both are there.
    if !(SimdLevel::Avx512.available() && SimdLevel::Avx2Fma.available()) {
        eprintln!(
            "skipped AVX-512 vs AVX2: not both available (levels {:?})",
            batch::levels()
        );
        return;
    }
    let a = angles();
    let a32: Vec<[f32; 3]> = a.iter().map(|x| x.map(|v| v as f32)).collect();
    for form in Form::ALL {
        // The bits of every entry, f64 then f32.
        let run = |level| {
            let mut out = vec![[[0.0; 3]; 3]; a.len()];
            batch::compose_batch_at::<rotseq::Yzx, _, f64>(level, form, &a, &mut out).unwrap();
            let mut out32 = vec![[[0.0f32; 3]; 3]; a.len()];
            batch::compose_batch_at::<rotseq::Yzx, _, f32>(level, form, &a32, &mut out32).unwrap();
            let d = out.iter().flatten().flatten().map(|v| v.to_bits());
            let f = out32
                .iter()
                .flatten()
                .flatten()
                .map(|v| u64::from(v.to_bits()));
            d.chain(f).collect::<Vec<u64>>()
        };
        assert!(
            run(SimdLevel::Avx2Fma) == run(SimdLevel::Avx512),
            "{form:?}"
        );
    }
}
/// At each level this process can run, an element's matrix does not
/// depend on where it sits in the slice or on the slice's length: every
/// element alone, and every window of the angles starting at each offset
/// within a lane block, give the bits of the whole slice.
#[test]
fn position_and_length_do_not_change_a_matrix_at_any_level() {
    let a = angles();
    let a32: Vec<[f32; 3]> = a.iter().map(|x| x.map(|v| v as f32)).collect();
    // The bits of every entry (f32 widened exactly), so -0.0 is not 0.0.
    fn at<T: batch::BatchReal>(level: SimdLevel, form: Form, a: &[[T; 3]]) -> Vec<[u64; 9]> {
        let mut out = vec![[[T::ZERO; 3]; 3]; a.len()];
        batch::compose_batch_at::<rotseq::Xzx, _, T>(level, form, a, &mut out).unwrap();
        let bits = |m: &[[T; 3]; 3]| std::array::from_fn(|k| m[k / 3][k % 3].to_f64().to_bits());
        out.iter().map(bits).collect()
    }
    for &level in simd_levels() {
        for form in Form::ALL {
            let (whole, whole32) = (at(level, form, &a), at(level, form, &a32));
            for (i, (x, y)) in a.iter().zip(&a32).enumerate().step_by(13) {
                let what = format!("{level:?} {form:?} #{i}");
                assert_eq!(at(level, form, &[*x])[0], whole[i], "{what}");
                assert_eq!(at(level, form, &[*y])[0], whole32[i], "{what}");
            }
            for off in 0..17 {
                for len in [1, 5, 16, 33, 200] {
                    let what = format!("{level:?} {form:?} off {off} len {len}");
                    let part = at(level, form, &a[off..off + len]);
                    assert_eq!(part[..], whole[off..off + len], "{what}");
                    let part = at(level, form, &a32[off..off + len]);
                    assert_eq!(part[..], whole32[off..off + len], "{what}");
                }
            }
        }
    }
}

#[test]
fn run_time_kind_is_the_type_path_bit_for_bit() {
    let a = angles();
    for kind in SequenceKind::ALL {
        for form in Form::ALL {
            let mut by_kind = vec![[[0.0; 3]; 3]; a.len()];
            kind.compose_batch(form, &a, &mut by_kind).unwrap();
            // The same kernel on one element at a time (a tail of one lane
            // block): the same bits as in the full slice.
            for (i, x) in a.iter().enumerate().step_by(97) {
                let mut one = [[[0.0; 3]; 3]];
                kind.compose_batch(form, std::slice::from_ref(x), &mut one)
                    .unwrap();
                assert_eq!(one[0], by_kind[i], "{kind} {form:?} {x:?}");
            }
        }
    }
    let mut typed = vec![[[0.0; 3]; 3]; a.len()];
    let mut by_kind = typed.clone();
    rotseq::Zxy::compose_batch(rotseq::VectorIntrinsic, &a, &mut typed).unwrap();
    SequenceKind::Zxy
        .compose_batch(Form::VectorIntrinsic, &a, &mut by_kind)
        .unwrap();
    assert_eq!(typed, by_kind);
}

#[test]
fn out_of_range_and_non_finite_angles_behave_as_the_scalar_compose() {
    // One bad angle per case, in the middle of a lane block: that block is
    // composed by the scalar path (libm beyond the bound, NaN for NaN and
    // infinities), every other block by the lanes.
    for bad in [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e6,
        -7e5,
        f64::MAX,
    ] {
        let mut a = angles();
        a[5][1] = bad;
        for form in Form::ALL {
            for &level in simd_levels() {
                let mut out = vec![[[0.0; 3]; 3]; a.len()];
                batch::compose_batch_at::<rotseq::Zyz, _, f64>(level, form, &a, &mut out).unwrap();
                let scalar = rotseq::Zyz::compose_rows(form, Angles::from(a[5]));
                let same = (0..3).all(|i| {
                    (0..3).all(|j| {
                        let (x, y) = (out[5][i][j], scalar[i][j]);
                        x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan())
                    })
                });
                assert!(same, "{bad} {form:?} {level:?}: {:?} vs {scalar:?}", out[5]);
                if !bad.is_finite() {
                    assert!(out[5].iter().flatten().any(|v| v.is_nan()), "{bad}: no NaN");
                }
                // The neighbours in other blocks are still right.
                let far = rotseq::Zyz::compose_rows(form, Angles::from(a[40]));
                assert!(max_diff64(&out[40], &far) <= 2.0 * f64::EPSILON);
            }
        }
    }
}

#[test]
fn mismatched_lengths_are_an_error_and_write_nothing() {
    let a = angles();
    let mut out = vec![[[5.0; 3]; 3]; a.len() - 1];
    let e = rotseq::Xyz::compose_batch(rotseq::FrameIntrinsic, &a, &mut out).unwrap_err();
    assert_eq!((e.input, e.output), (a.len(), a.len() - 1));
    assert!(out.iter().flatten().flatten().all(|&v| v == 5.0));
    let e = SequenceKind::Xyz
        .compose_batch(Form::FrameIntrinsic, &a[..2], &mut out)
        .unwrap_err();
    assert_eq!((e.input, e.output), (2, a.len() - 1));
    // Empty slices are fine.
    let none: [[f64; 3]; 0] = [];
    rotseq::Xyz::compose_batch(rotseq::FrameIntrinsic.form(), &none, &mut []).unwrap();
}
