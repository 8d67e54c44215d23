//! The batch path: the vectorised atan2 kernel against libm, and batch
//! decomposition against the scalar path and by recomposition, for all 12
//! sequences x 4 forms on random, near-lock-with-noise and exact-lock
//! input. Accuracy only: no timing here.

use rotseq::batch::{self, BatchSequence, LengthMismatch, SimdLevel};
use rotseq::{Form, FrameIntrinsic, Lock, Real, SequenceKind};
use rotseq_tests::plain::{M3, angle_diff, max_diff};
use rotseq_tests::{
    Rng, all_forms, compose, near_lock_with_noise, simd_levels, singular_middles, ulps32, ulps64,
};
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

/// Dense and adversarial (y, x) pairs: a fine sweep of the angle at many
/// radii, random pairs over wide exponent ranges, and the edges (signed
/// zeros, subnormals, |y| = |x| and one ulp off it, x = -0 and tiny
/// negative x, ratios at the quadrant constants' roundings).
fn pairs64() -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    let n = 200_000;
    for r in [1.0, 1e-300, 3e-310, 1e300, 0.7] {
        for i in 0..n {
            let t = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            v.push((r * t.sin(), r * t.cos()));
        }
    }
    let mut rng = Rng(11);
    for _ in 0..200_000 {
        let y = rng.range(-1.0, 1.0) * 2f64.powf(rng.range(-60.0, 60.0));
        let x = rng.range(-1.0, 1.0) * 2f64.powf(rng.range(-60.0, 60.0));
        v.push((y, x));
        v.push((rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)));
    }
    let edge = [
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e-300,
        1.0,
        -1.0,
        1.0 + EPS,
        1.0 - EPS / 2.0,
        -1.0 - EPS,
        f64::MAX,
        -f64::MAX,
        0.5,
        2.0,
        1e-17,
        -1e-17,
    ];
    for &y in &edge {
        for &x in &edge {
            v.push((y, x));
        }
    }
    // Near |y| = |x|, where the reduction swaps.
    for i in 0..20_000 {
        let x = 1.0 + i as f64 * 1e-5;
        for k in -3i64..=3 {
            let y = f64::from_bits((x.to_bits() as i64 + k) as u64);
            v.extend([(y, x), (-y, x), (y, -x), (-y, -x)]);
        }
    }
    v
}

#[test]
fn atan2_f64_is_within_2_ulp_of_libm() {
    let (y, x): (Vec<f64>, Vec<f64>) = pairs64().into_iter().unzip();
    let mut out = vec![0.0; y.len()];
    batch::atan2(&y, &x, &mut out).unwrap();
    let mut worst = (0, 0.0, 0.0);
    for i in 0..y.len() {
        let want = y[i].atan2(x[i]);
        let u = ulps64(out[i], want);
        assert!(
            u <= 2,
            "atan2({:e}, {:e}) = {:e}, libm {:e}: {u} ulp",
            y[i],
            x[i],
            out[i],
            want
        );
        if u > worst.0 {
            worst = (u, y[i], x[i]);
        }
    }
    eprintln!(
        "atan2 f64 ({:?}): worst {} ulp at ({:e}, {:e}) over {} pairs",
        batch::simd_level(),
        worst.0,
        worst.1,
        worst.2,
        y.len()
    );
}

/// The f64 pairs rounded to f32 (finite ones), with signed zeros, the
/// smallest normal and subnormal values and +-1 against each other.
fn pairs32() -> Vec<(f32, f32)> {
    let mut pairs: Vec<(f32, f32)> = pairs64()
        .into_iter()
        .map(|(y, x)| (y as f32, x as f32))
        .filter(|(y, x)| y.is_finite() && x.is_finite())
        .collect();
    for &y in &[0.0f32, -0.0, f32::MIN_POSITIVE, 1e-45, -1e-45, 1.0, -1.0] {
        for &x in &[0.0f32, -0.0, f32::MIN_POSITIVE, 1e-45, -1e-45, 1.0, -1.0] {
            pairs.push((y, x));
        }
    }
    pairs
}

#[test]
fn atan2_f32_is_within_2_ulp_of_libm() {
    let pairs = pairs32();
    let (y, x): (Vec<f32>, Vec<f32>) = pairs.into_iter().unzip();
    let mut out = vec![0.0; y.len()];
    batch::atan2(&y, &x, &mut out).unwrap();
    let mut worst = 0;
    for i in 0..y.len() {
        let want = y[i].atan2(x[i]);
        let u = ulps32(out[i], want);
        assert!(
            u <= 2,
            "atan2f({:e}, {:e}) = {:e}, libm {:e}: {u} ulp",
            y[i],
            x[i],
            out[i],
            want
        );
        worst = worst.max(u);
    }
    eprintln!("atan2 f32: worst {worst} ulp over {} pairs", y.len());
}

/// [`pairs64`] plus pairs at the scalar kernel's reduction boundary,
/// |y| / |x| or |x| / |y| within a few ulp of tan(1/2) (where it switches
/// to atan(q) = pi/4 + atan((num - den) / (num + den))), in all quadrants,
/// and pairs near f64::MAX (where num + den overflows unless scaled).
fn scalar_pairs64() -> Vec<(f64, f64)> {
    let mut v = pairs64();
    // tan(1/2), from its series to well below an ulp (independent of the
    // kernel's constant).
    let c = 0.5f64.sin() / 0.5f64.cos();
    for i in 0..5_000 {
        let den = 1.0 + i as f64 * 3.7e-4;
        for k in -4i64..=4 {
            let num = f64::from_bits(((c * den).to_bits() as i64 + k) as u64);
            v.extend([(num, den), (den, num), (-num, den), (num, -den)]);
            v.extend([(-den, num), (den, -num), (-num, -den), (-den, -num)]);
        }
    }
    // Both near f64::MAX, where num + den would overflow unscaled.
    for i in 0..2_000 {
        let (a, b) = (
            f64::MAX * (0.3 + 0.7 * i as f64 / 2_000.0),
            f64::MAX / (1.0 + i as f64),
        );
        v.extend([(a, f64::MAX), (f64::MAX, -a), (-a, b), (b, a)]);
    }
    v
}

/// The scalar kernel the decomposition uses ([`Real::atan2_poly`]) on the
/// same dense and adversarial pairs: within 2 ulp of libm, every pair.
#[test]
fn scalar_atan2_f64_is_within_2_ulp_of_libm() {
    let mut worst = (0, 0.0, 0.0);
    let mut total = 0u64;
    let pairs = scalar_pairs64();
    for &(y, x) in &pairs {
        let (got, want) = (y.atan2_poly(x), y.atan2(x));
        let u = ulps64(got, want);
        assert!(
            u <= 2,
            "atan2_poly({y:e}, {x:e}) = {got:e}, libm {want:e}: {u} ulp"
        );
        total += u;
        if u > worst.0 {
            worst = (u, y, x);
        }
    }
    eprintln!(
        "scalar atan2 f64: worst {} ulp at ({:e}, {:e}), mean {:.4} ulp over {} pairs",
        worst.0,
        worst.1,
        worst.2,
        total as f64 / pairs.len() as f64,
        pairs.len()
    );
}

/// f32's scalar kernel runs in f64 and rounds once: within 1 ulp of the
/// correctly rounded value (f64 libm rounded to f32, itself within
/// 2^-53 relative of exact before that rounding), and not worse than
/// glibc's `atan2f` anywhere by more than one ulp.
#[test]
fn scalar_atan2_f32_is_within_1_ulp_of_the_rounded_f64() {
    let mut pairs = pairs32();
    // The reduction's boundary in f32 (see [`scalar_pairs64`]).
    let c = (0.5f64.sin() / 0.5f64.cos()) as f32;
    for i in 0..5_000 {
        let den = 1.0 + i as f32 * 3.7e-4;
        for k in -4i32..=4 {
            let num = f32::from_bits(((c * den).to_bits() as i32 + k) as u32);
            pairs.extend([(num, den), (-den, num), (num, -den), (-den, -num)]);
        }
    }
    let (mut off, mut off_libm) = (0usize, 0usize);
    for &(y, x) in &pairs {
        let got = y.atan2_poly(x);
        let want = f64::from(y).atan2(f64::from(x)) as f32;
        let u = ulps32(got, want);
        assert!(
            u <= 1,
            "atan2_poly({y:e}, {x:e}) = {got:e}, rounded f64 {want:e}: {u} ulp"
        );
        off += usize::from(u > 0);
        let libm = ulps32(y.atan2(x), want);
        assert!(u <= libm.max(1), "({y:e}, {x:e}): {u} ulp, atan2f {libm}");
        off_libm += usize::from(libm > 0);
    }
    eprintln!(
        "scalar atan2 f32: {off} of {} pairs 1 ulp off the rounded f64 value (atan2f: {off_libm})",
        pairs.len()
    );
}

/// The pair kernel ([`Real::atan2_poly_pair`], a3 and a1 of a
/// decomposition) equals two scalar calls bit for bit, NaN included, in
/// both lanes and both precisions, on the dense, adversarial and
/// non-finite pairs.
#[test]
fn scalar_atan2_pair_equals_two_calls() {
    let mut pairs = scalar_pairs64();
    let odd = [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 0.0, -0.0, 1.0];
    for &y in &odd {
        for &x in &odd {
            pairs.push((y, x));
        }
    }
    let same64 = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    let same32 = |a: f32, b: f32| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    // Each pair with its neighbour in the list, so every kind of pair
    // meets every other in the other lane (NaN beside finite included).
    for w in pairs.windows(2) {
        let ((y0, x0), (y1, x1)) = (w[0], w[1]);
        let [a, b] = f64::atan2_poly_pair([y0, y1], [x0, x1]);
        assert!(
            same64(a, y0.atan2_poly(x0)),
            "({y0:e}, {x0:e}): lane 0 {a:e}"
        );
        assert!(
            same64(b, y1.atan2_poly(x1)),
            "({y1:e}, {x1:e}): lane 1 {b:e}"
        );
        let (y0, x0, y1, x1) = (y0 as f32, x0 as f32, y1 as f32, x1 as f32);
        let [a, b] = f32::atan2_poly_pair([y0, y1], [x0, x1]);
        assert!(
            same32(a, y0.atan2_poly(x0)),
            "f32 ({y0:e}, {x0:e}): lane 0 {a:e}"
        );
        assert!(
            same32(b, y1.atan2_poly(x1)),
            "f32 ({y1:e}, {x1:e}): lane 1 {b:e}"
        );
    }
}

/// Non-finite arguments give what libm gives: NaN for NaN, and the axis
/// angles and odd multiples of pi/4 for infinities.
#[test]
fn scalar_atan2_non_finite_follows_libm() {
    let vals = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        0.0,
        -0.0,
        1.0,
        -2.5,
        f64::MAX,
    ];
    for &y in &vals {
        for &x in &vals {
            let (got, want) = (y.atan2_poly(x), y.atan2(x));
            if want.is_nan() {
                assert!(got.is_nan(), "({y}, {x}): {got}");
            } else {
                assert!(ulps64(got, want) <= 1, "({y}, {x}): {got}, libm {want}");
            }
            let (y, x) = (y as f32, x as f32);
            let (got, want) = (y.atan2_poly(x), y.atan2(x));
            if want.is_nan() {
                assert!(got.is_nan(), "f32 ({y}, {x}): {got}");
            } else {
                assert!(ulps32(got, want) <= 1, "f32 ({y}, {x}): {got}, libm {want}");
            }
        }
    }
}

/// Random, near-lock-with-noise (M = A (A^T T) in floating point, T within
/// 1e-13..1e-7 rad of lock) and exact-lock matrices for one sequence.
fn inputs(k: SequenceKind, f: Form, rng: &mut Rng) -> Vec<M3> {
    let singular = singular_middles(k);
    let mut v = Vec::new();
    for _ in 0..203 {
        let a = [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)];
        v.push(compose(k, f, a));
    }
    for _ in 0..201 {
        v.push(near_lock_with_noise(k, f, rng));
    }
    for i in 0..50 {
        let a2 = singular[i % 2];
        v.push(compose(k, f, [rng.range(-PI, PI), a2, rng.range(-PI, PI)]));
    }
    v
}

#[test]
fn batch_rebuilds_and_matches_the_scalar_path_for_all_48() {
    let mut rng = Rng(3);
    let (mut worst_rebuild, mut worst_vs_scalar) = (0.0f64, 0.0f64);
    let mut locked = 0;
    for (k, f) in all_forms() {
        let ms = inputs(k, f, &mut rng);
        let mut out = batch::buffer(ms.len());
        k.decompose_batch(f, &ms, &mut out).unwrap();
        for (m, d) in ms.iter().zip(&out) {
            let s = k.decompose_unchecked(f, m);
            // The lock policy is the scalar one, bit for bit.
            assert_eq!(s.singularity_distance, d.singularity_distance, "{k} {f}");
            assert_eq!(s.lock.is_locked(), d.lock.is_locked(), "{k} {f}");
            if let (
                Lock::Locked {
                    at, combination, ..
                },
                Lock::Locked {
                    at: at2,
                    combination: c2,
                    value,
                },
            ) = (s.lock, d.lock)
            {
                locked += 1;
                assert_eq!((at, combination), (at2, c2), "{k} {f}");
                assert_eq!(d.angles.a3, 0.0);
                assert_eq!(value, d.angles.a1);
            }
            for (a, b) in s.angles.to_array().into_iter().zip(d.angles.to_array()) {
                assert!(b > -PI && b <= PI, "{k} {f}: {b} out of range");
                worst_vs_scalar = worst_vs_scalar.max(angle_diff(a, b).abs() / EPS);
            }
            let back = compose(k, f, d.angles.to_array());
            // The documented bound: 4 eps beyond the input's own deviation
            // from orthonormality.
            let dev = rotseq::check::orthonormality_deviation(m) / EPS;
            let err = max_diff(m, &back) / EPS;
            worst_rebuild = worst_rebuild.max(err - dev);
            assert!(
                err <= 4.0 + dev,
                "{k} {f}: rebuilt to {err} eps (input {dev}): {m:?} {d:?}"
            );
        }
    }
    assert!(locked > 0);
    // The angles differ from the scalar ones only by the atan2 kernel; far
    // from lock that is a few eps of the angle (up to pi).
    assert!(worst_vs_scalar <= 64.0, "{worst_vs_scalar} eps from scalar");
    eprintln!(
        "batch ({:?}): worst recomposition beyond the input deviation {worst_rebuild:.2} eps; worst angle vs scalar {worst_vs_scalar:.2} eps",
        batch::simd_level()
    );
}

#[test]
fn batch_f32_rebuilds_within_f32_eps() {
    let mut rng = Rng(5);
    let mut worst = 0.0f64;
    for (k, f) in all_forms() {
        let ms: Vec<[[f32; 3]; 3]> = inputs(k, f, &mut rng)
            .iter()
            .map(|m| m.map(|r| r.map(|x| x as f32)))
            .collect();
        let mut out = batch::buffer(ms.len());
        k.decompose_batch(f, &ms, &mut out).unwrap();
        for (m, d) in ms.iter().zip(&out) {
            let s = k.decompose_unchecked(f, m);
            assert_eq!(s.lock.is_locked(), d.lock.is_locked(), "{k} {f}");
            let back = k.compose_rows(f, d.angles);
            let e = (0..9)
                .map(|i| (m[i / 3][i % 3] - back[i / 3][i % 3]).abs())
                .fold(0.0f32, f32::max);
            let e = f64::from(e / f32::EPSILON);
            worst = worst.max(e);
            // The f32 rounding of the input is itself a few f32 eps off a
            // rotation; the scalar f32 path meets the same bound.
            assert!(e <= 12.0, "{k} {f}: {e} f32 eps");
        }
    }
    eprintln!("batch f32: worst recomposition {worst:.2} f32 eps");
}

#[test]
fn every_tail_length_and_the_type_path_agree() {
    let mut rng = Rng(9);
    let ms: Vec<M3> = (0..21)
        .map(|_| {
            compose(
                SequenceKind::Zxy,
                Form::FrameIntrinsic,
                [rng.range(-PI, PI), rng.range(-1.5, 1.5), rng.range(-PI, PI)],
            )
        })
        .collect();
    for n in 0..=ms.len() {
        let mut by_type = batch::buffer(n);
        let mut by_kind = batch::buffer(n);
        rotseq::Zxy::decompose_batch(FrameIntrinsic, &ms[..n], &mut by_type).unwrap();
        SequenceKind::Zxy
            .decompose_batch(Form::FrameIntrinsic, &ms[..n], &mut by_kind)
            .unwrap();
        assert_eq!(by_type, by_kind);
        // A downstream sequence! type has the batch path too.
        let mut hip = batch::buffer(n);
        rotseq_tests::Hip::decompose_batch(FrameIntrinsic, &ms[..n], &mut hip).unwrap();
        assert_eq!(by_type, hip);
        for (m, d) in ms[..n].iter().zip(&by_type) {
            let back = compose(SequenceKind::Zxy, Form::FrameIntrinsic, d.angles.to_array());
            assert!(max_diff(m, &back) <= 8.0 * EPS);
        }
    }
}

#[test]
fn mismatched_lengths_are_an_error_and_write_nothing() {
    let ms = [[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]; 3];
    let mut out = batch::buffer::<f64>(2);
    let e = SequenceKind::Xyz
        .decompose_batch(Form::FrameIntrinsic, &ms, &mut out)
        .unwrap_err();
    assert_eq!(
        e,
        LengthMismatch {
            input: 3,
            output: 2
        }
    );
    assert!(e.to_string().contains("3 in, 2 out"));
    assert_eq!(out, batch::buffer(2));
    let mut o = [0.0; 2];
    assert!(batch::atan2(&[1.0, 2.0], &[1.0], &mut o).is_err());
    assert!(batch::atan2(&[1.0], &[1.0], &mut o).is_err());
}

#[test]
fn non_finite_input_does_not_panic() {
    let ms = [
        [[f64::NAN; 3]; 3],
        [[f64::INFINITY, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ];
    let mut out = batch::buffer(2);
    SequenceKind::Zyz
        .decompose_batch(Form::VectorExtrinsic, &ms, &mut out)
        .unwrap();
    // NaN takes the locked path, as in the scalar code.
    assert!(out[0].lock.is_locked());
    eprintln!("simd level: {:?}", batch::simd_level());
    assert!(matches!(
        batch::simd_level(),
        SimdLevel::Avx512 | SimdLevel::Avx2Fma | SimdLevel::Scalar
    ));
}

/// The unchecked promise holds on the batch path too: finite input, however
/// large, gives finite angles (the kernel's atan2 must not turn an
/// overflowed inf / inf into NaN), as the scalar path does.
#[test]
fn huge_finite_input_gives_finite_angles() {
    let ms = [
        [
            [1e300, -1e300, 1e300],
            [1e300, 1e300, -1e300],
            [-1e300, 1e300, 1e300],
        ],
        [
            [f64::MAX, f64::MAX, 0.0],
            [0.0, -f64::MAX, f64::MAX],
            [f64::MAX, 0.0, f64::MAX],
        ],
        [[1e-300, 0.0, 5e-324], [0.0, 0.0, 0.0], [2.0, -3.0, 1e200]],
    ];
    // Entries of 1e150 keep the pair's sqrt finite while entries near
    // f64::MAX make the residual's sums overflow to inf / inf: every mix of
    // the two over the nine entries, in whole SIMD blocks (not only the
    // scalar tail).
    let vals = [1e150, -1e150, f64::MAX, -f64::MAX];
    let mut ms: Vec<M3> = ms.to_vec();
    for n in 0u32..1024 {
        let h = n.wrapping_mul(2_654_435_761);
        ms.push(std::array::from_fn(|r| {
            std::array::from_fn(|c| vals[((h >> (2 * (3 * r + c))) & 3) as usize])
        }));
    }
    for (k, f) in all_forms() {
        let mut out = batch::buffer(ms.len());
        k.decompose_batch(f, &ms, &mut out).unwrap();
        for (m, d) in ms.iter().zip(&out) {
            let s = k.decompose_unchecked(f, m);
            assert!(
                s.angles.to_array().iter().all(|x| x.is_finite()),
                "{k} {f} scalar {s:?}"
            );
            assert!(
                d.angles.to_array().iter().all(|x| x.is_finite()),
                "{k} {f} batch {d:?}"
            );
        }
    }
}

/// Every level this process can run (AVX-512, AVX2, the scalar loop, as
/// `batch::levels()` lists them), run on purpose rather than only the
/// widest: the lane widths agree bit for bit (the same operations on more
/// lanes), the scalar loop locks the same matrices with the same distances
/// and angles a few eps away, the angles-only layout gives exactly the
/// angles and lock decisions of the `Decomposition` layout at each level,
/// and the public functions run the widest level. All tail lengths of a
/// 16-lane block are covered (33 matrices and prefixes).
fn levels_agree<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    ms: &[[[T; 3]; 3]],
) {
    let levels = simd_levels();
    let run = |level: SimdLevel, ms: &[[[T; 3]; 3]]| {
        let mut out = batch::buffer::<T>(ms.len());
        T::decompose_slice_at::<S, F>(level, ms, &mut out);
        let mut angles = vec![[T::ZERO; 3]; ms.len()];
        let mut locked = vec![false; ms.len()];
        T::angles_slice_at::<S, F>(level, ms, &mut angles, &mut locked);
        for (i, d) in out.iter().enumerate() {
            assert_eq!(d.angles.to_array(), angles[i], "{} {level:?} #{i}", S::NAME);
            assert_eq!(d.lock.is_locked(), locked[i], "{} {level:?} #{i}", S::NAME);
        }
        (out, angles, locked)
    };
    for len in [ms.len(), 0, 1, 3, 7, 8, 9, 15, 16, 17] {
        let ms = &ms[..len.min(ms.len())];
        let runs: Vec<_> = levels.iter().map(|&l| run(l, ms)).collect();
        // `levels` is widest first: the public path's level.
        let widest = 0;
        assert_eq!(levels[widest], batch::simd_level());
        // The public entry points: the widest level, both layouts.
        let mut out = batch::buffer::<T>(ms.len());
        S::decompose_batch(F::default(), ms, &mut out).unwrap();
        assert_eq!(out, runs[widest].0, "{}", S::NAME);
        let mut angles = vec![[T::ZERO; 3]; ms.len()];
        let mut locked = vec![false; ms.len()];
        S::KIND
            .decompose_batch_angles(F::default(), ms, &mut angles, &mut locked)
            .unwrap();
        assert_eq!((&angles, &locked), (&runs[widest].1, &runs[widest].2));
        let scalar = levels.len() - 1;
        assert_eq!(levels[scalar], SimdLevel::Scalar);
        for lane in 0..scalar {
            // Lane widths: bit for bit (records, as bits).
            let bits =
                |r: &[rotseq::Decomposition<T>]| r.iter().map(record_bits).collect::<Vec<_>>();
            assert_eq!(
                bits(&runs[lane].0),
                bits(&runs[0].0),
                "{} {:?} vs {:?}",
                S::NAME,
                levels[lane],
                levels[0]
            );
        }
        // Lanes vs the scalar loop: the same lock decisions and distances,
        // angles within a few eps (the kernels differ only in FMA use and,
        // for f32, precision).
        for (a, b) in runs.iter().flat_map(|r| r.0.iter().zip(&runs[scalar].0)) {
            assert_eq!(a.lock.is_locked(), b.lock.is_locked(), "{}", S::NAME);
            assert_eq!(a.singularity_distance, b.singularity_distance);
            for (x, y) in a.angles.to_array().into_iter().zip(b.angles.to_array()) {
                let d = (x.to_f64() - y.to_f64()).abs();
                let d = d.min((d - 2.0 * PI).abs());
                assert!(d <= 64.0 * T::EPSILON.to_f64(), "{}: {x} vs {y}", S::NAME);
            }
        }
    }
}

fn levels_for_all_forms<T: batch::BatchReal>(cast: fn(f64) -> T) {
    use rotseq::{FrameExtrinsic, VectorExtrinsic, VectorIntrinsic};
    let mut rng = Rng(17);
    macro_rules! each {
        ($($s:ident),*) => {$(
            let k = <rotseq::$s as rotseq::Sequence>::KIND;
            for (f, form) in Form::ALL.iter().enumerate() {
                let ms: Vec<[[T; 3]; 3]> = inputs(k, *form, &mut rng)
                    .iter()
                    .take(33)
                    .chain(inputs(k, *form, &mut rng).iter().skip(404).take(10))
                    .map(|m| m.map(|r| r.map(cast)))
                    .collect();
                match f {
                    0 => levels_agree::<rotseq::$s, FrameIntrinsic, T>(&ms),
                    1 => levels_agree::<rotseq::$s, FrameExtrinsic, T>(&ms),
                    2 => levels_agree::<rotseq::$s, VectorIntrinsic, T>(&ms),
                    _ => levels_agree::<rotseq::$s, VectorExtrinsic, T>(&ms),
                }
            }
        )*};
    }
    each!(Xyz, Xzy, Yxz, Yzx, Zxy, Zyx, Xyx, Xzx, Yxy, Yzy, Zxz, Zyz);
}

#[test]
fn every_simd_level_and_both_layouts_agree_f64() {
    eprintln!("widest level here: {:?}", batch::simd_level());
    levels_for_all_forms::<f64>(|x| x);
}

#[test]
fn every_simd_level_and_both_layouts_agree_f32() {
    levels_for_all_forms::<f32>(|x| x as f32);
}

#[test]
fn angles_layout_length_mismatch_is_an_error_and_writes_nothing() {
    let ms = [[[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]; 5];
    let mut angles = vec![[7.0f64; 3]; 5];
    let mut locked = vec![true; 4];
    let e = SequenceKind::Zxy
        .decompose_batch_angles(FrameIntrinsic, &ms, &mut angles, &mut locked)
        .unwrap_err();
    assert_eq!(
        e,
        LengthMismatch {
            input: 5,
            output: 4
        }
    );
    assert!(angles.iter().all(|a| *a == [7.0; 3]) && locked.iter().all(|l| *l));
    let mut short = vec![[7.0f64; 3]; 6];
    let mut locked = vec![true; 5];
    let e = rotseq::Zxy::decompose_batch_angles(FrameIntrinsic, &ms, &mut short, &mut locked)
        .unwrap_err();
    assert_eq!(
        e,
        LengthMismatch {
            input: 5,
            output: 6
        }
    );
    assert!(short.iter().all(|a| *a == [7.0; 3]) && locked.iter().all(|l| *l));
}

/// Positive multiples of rotations (h > 1, where the lanes scale the a3
/// pair by 1/h) mixed into blocks of rotations, and a stretch of
/// rotations only (blocks where the lanes skip that division), at every
/// level and in both layouts: the rotation's own angles, and distances and
/// lock decisions bit for bit those of the scalar path.
fn multiples_in_mixed_blocks<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    cast: fn(f64) -> T,
) {
    let mut rng = Rng(23);
    let (mut ms, mut want) = (Vec::new(), Vec::new());
    for i in 0..48 {
        // a2 in (0.4, 1.1): h = |cos a2| or sin a2 is at least 0.38, so a
        // scale of 3 or more puts h above 1 in every sequence.
        let a = [
            rng.range(-3.0, 3.0),
            rng.range(0.4, 1.1),
            rng.range(-3.0, 3.0),
        ];
        let m = S::compose_rows(F::default(), rotseq::Angles::new(a[0], a[1], a[2]));
        let scaled = i % 3 == 0 && !(16..32).contains(&i);
        let s = if scaled {
            3.0 + f64::from(i) / 16.0
        } else {
            1.0
        };
        ms.push(m.map(|r| r.map(|x| cast(x * s))));
        want.push((a, scaled));
    }
    let scalar: Vec<_> = ms
        .iter()
        .map(|m| S::decompose_rows_unchecked(F::default(), m))
        .collect();
    for (d, (_, scaled)) in scalar.iter().zip(&want) {
        assert_eq!(d.singularity_distance > T::ONE, *scaled, "{}", S::NAME);
    }
    let tol = 64.0 * T::EPSILON.to_f64();
    for &level in simd_levels() {
        let mut out = batch::buffer::<T>(ms.len());
        T::decompose_slice_at::<S, F>(level, &ms, &mut out);
        let mut angles = vec![[T::ZERO; 3]; ms.len()];
        let mut locked = vec![true; ms.len()];
        T::angles_slice_at::<S, F>(level, &ms, &mut angles, &mut locked);
        for (i, d) in out.iter().enumerate() {
            let what = format!("{} {level:?} #{i}", S::NAME);
            assert_eq!(
                d.singularity_distance, scalar[i].singularity_distance,
                "{what}"
            );
            assert!(!d.lock.is_locked() && !locked[i], "{what}");
            assert_eq!(d.angles.to_array(), angles[i], "{what}");
            for (got, w) in angles[i].iter().zip(want[i].0) {
                assert!((got.to_f64() - w).abs() <= tol, "{what}: {got} vs {w}");
            }
        }
    }
}

#[test]
fn multiples_of_rotations_in_mixed_blocks_f64_and_f32() {
    use rotseq::{FrameExtrinsic, VectorExtrinsic, VectorIntrinsic};
    multiples_in_mixed_blocks::<rotseq::Zxy, VectorIntrinsic, f64>(|x| x);
    multiples_in_mixed_blocks::<rotseq::Yxz, FrameExtrinsic, f64>(|x| x);
    multiples_in_mixed_blocks::<rotseq::Zyz, FrameIntrinsic, f64>(|x| x);
    multiples_in_mixed_blocks::<rotseq::Xyx, VectorExtrinsic, f64>(|x| x);
    multiples_in_mixed_blocks::<rotseq::Zxy, VectorIntrinsic, f32>(|x| x as f32);
    multiples_in_mixed_blocks::<rotseq::Yzy, FrameExtrinsic, f32>(|x| x as f32);
}

/// `n` matrices of `inputs` (free, near lock with noise, exactly locked,
/// mixed within blocks) in `T`.
fn many<T: batch::BatchReal>(
    k: SequenceKind,
    f: Form,
    n: usize,
    cast: fn(f64) -> T,
) -> Vec<[[T; 3]; 3]> {
    let mut rng = Rng(29);
    let mut v = Vec::with_capacity(n);
    while v.len() < n {
        v.extend(
            inputs(k, f, &mut rng)
                .iter()
                .map(|m| m.map(|r| r.map(cast))),
        );
    }
    v.truncate(n);
    v
}

/// The streaming threshold is one setting for the whole test process: the
/// tests that set it hold this lock, so that none switches streaming on or
/// off under another (the other tests pass either way: streamed and normal
/// stores give the same bits).
static STREAM_THRESHOLD: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn hold_stream_threshold() -> std::sync::MutexGuard<'static, ()> {
    STREAM_THRESHOLD
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The bits of angle triples (f32 widened to f64, which is exact), so that
/// comparisons are bit for bit: `==` would let 0.0 and -0.0 pass.
fn angle_bits<T: Real>(a: &[[T; 3]]) -> Vec<[u64; 3]> {
    a.iter().map(|a| a.map(|x| x.to_f64().to_bits())).collect()
}

/// Asserts that two angle slices are the same bits, naming the first
/// triple that differs (not the whole slices).
fn assert_same_bits<T: Real>(got: &[[T; 3]], want: &[[T; 3]], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    let (g, w) = (angle_bits(got), angle_bits(want));
    if let Some(i) = (0..g.len()).find(|&i| g[i] != w[i]) {
        panic!("{what} #{i}: {:?} vs {:?}", got[i], want[i]);
    }
}

/// The angles and lock flags of the normal (non-streaming) angles loop of
/// `level` on `ms`; leaves streaming off (hold the threshold lock).
fn normal_angles<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    level: SimdLevel,
    ms: &[[[T; 3]; 3]],
) -> (Vec<[T; 3]>, Vec<bool>) {
    batch::set_stream_min_bytes(usize::MAX);
    let mut angles = vec![[T::ZERO; 3]; ms.len()];
    let mut locked = vec![false; ms.len()];
    T::angles_slice_at::<S, F>(level, ms, &mut angles, &mut locked);
    (angles, locked)
}

/// The angles layout's streaming stores on AVX-512 and AVX2 lanes (large
/// batches; forced on small ones with the hidden threshold), each lane
/// level this process can run forced and through the public path, with
/// the destination starting at every offset within a 64-byte line and
/// tails of every length: bit for bit the angles and lock flags of the
/// widest level's normal loop (lane levels agree bit for bit) and of the
/// `Decomposition` layout (which prefetches at these sizes), the lock
/// flags those of the scalar path. Without lanes the scalar loop (which
/// never streams) is compared with itself through both entry points.
fn streamed_angles<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    cast: fn(f64) -> T,
) {
    let _hold = hold_stream_threshold();
    let large = (1 << 20) / core::mem::size_of::<[T; 3]>() + 37;
    let ms = many::<T>(S::KIND, F::default().form(), large + 64, cast);
    let widest = batch::simd_level();
    // The levels whose bits are the widest one's: the lane levels, or the
    // scalar loop alone where it is the widest.
    let same_bits: Vec<SimdLevel> = simd_levels()
        .iter()
        .copied()
        .filter(|&l| l != SimdLevel::Scalar || widest == SimdLevel::Scalar)
        .collect();
    // The streamed runs with threshold `stream_min`.
    let check = |ms: &[[[T; 3]; 3]], off: usize, stream_min: usize| {
        let n = ms.len();
        let (want, want_l) = normal_angles::<S, F, T>(widest, ms);
        batch::set_stream_min_bytes(stream_min);
        let what = format!("{} n {n} off {off}", S::NAME);
        // Each lane level forced (None: the public path, the widest).
        for level in same_bits.iter().copied().map(Some).chain([None]) {
            // The destination `off` triples into its buffer: every alignment.
            let mut buf = vec![[T::ONE; 3]; n + off];
            let mut locked = vec![true; n];
            match level {
                Some(level) => {
                    T::angles_slice_at::<S, F>(level, ms, &mut buf[off..], &mut locked);
                }
                None => {
                    S::decompose_batch_angles(F::default(), ms, &mut buf[off..], &mut locked)
                        .unwrap();
                }
            }
            assert!(
                buf[..off].iter().all(|a| *a == [T::ONE; 3]),
                "{what} {level:?}"
            );
            assert_same_bits(&buf[off..], &want, &format!("{what} {level:?}"));
            assert_eq!(locked, want_l, "{what} {level:?}");
        }
        let mut out = batch::buffer::<T>(n);
        S::decompose_batch(F::default(), ms, &mut out).unwrap();
        for (i, (d, m)) in out.iter().zip(ms).enumerate() {
            assert_eq!(d.angles.to_array(), want[i], "{what} #{i}");
            let s = S::decompose_rows_unchecked(F::default(), m);
            assert_eq!(s.lock.is_locked(), want_l[i], "{what} #{i}");
        }
    };
    // Past the default threshold: every level streams by itself.
    for off in [0, 1, 5] {
        check(&ms[..large + off], off, 1 << 20);
    }
    // Streaming forced on small batches: every offset, short and long
    // tails, and batches shorter than the peel.
    for off in 0..16 {
        for n in [0, 1, 3, 15, 16, 17, 40, 203, 1000 + off] {
            check(&ms[..n], off, 0);
        }
    }
    batch::set_stream_min_bytes(1 << 20);
}

#[test]
fn streamed_angles_match_the_lanes_bit_for_bit_f64_and_f32() {
    use rotseq::{VectorIntrinsic, Zxy, Zyz};
    streamed_angles::<Zxy, VectorIntrinsic, f64>(|x| x);
    streamed_angles::<Zyz, FrameIntrinsic, f64>(|x| x);
    streamed_angles::<Zxy, VectorIntrinsic, f32>(|x| x as f32);
    streamed_angles::<Zyz, FrameIntrinsic, f32>(|x| x as f32);
}

/// Streaming forced (threshold 0) at every level this process can run
/// (the scalar loop, which never streams, included) for every
/// length 0..=64 at every output offset within a 64-byte line (0..8
/// triples for f64, 0..16 for f32), so that the peel, the streamed
/// groups of three lines and the tail take every split: the angles bit
/// for bit those of the same level's normal loop, the lock flags those of
/// the scalar path and the angles within `levels_agree`'s bound of its,
/// every flag written, and the triples and flags around the output
/// untouched.
fn streamed_every_offset<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    cast: fn(f64) -> T,
) {
    let _hold = hold_stream_threshold();
    // Every 7th of `inputs`' 454: random, near lock and locked matrices.
    let all: Vec<_> = many::<T>(S::KIND, F::default().form(), 454, cast)
        .into_iter()
        .step_by(7)
        .take(64)
        .collect();
    let scalar: Vec<_> = all
        .iter()
        .map(|m| S::decompose_rows_unchecked(F::default(), m))
        .collect();
    assert!(scalar.iter().any(|d| d.lock.is_locked()), "{}", S::NAME);
    // No angle is 7: a triple left as it was shows.
    let unwritten = [cast(7.0); 3];
    let line = 64 / core::mem::size_of::<T>();
    for &level in simd_levels() {
        for n in 0..=64 {
            let ms = &all[..n];
            let (want, want_l) = normal_angles::<S, F, T>(level, ms);
            for (i, (a, l)) in want.iter().zip(&want_l).enumerate() {
                let what = format!("{} {level:?} n {n} #{i}", S::NAME);
                assert_eq!(*l, scalar[i].lock.is_locked(), "{what}");
                for (x, y) in a.iter().zip(scalar[i].angles.to_array()) {
                    let d = (x.to_f64() - y.to_f64()).abs();
                    let d = d.min((d - 2.0 * PI).abs());
                    assert!(d <= 64.0 * T::EPSILON.to_f64(), "{what}: {x} vs {y}");
                }
            }
            batch::set_stream_min_bytes(0);
            for off in 0..line {
                let what = format!("{} {level:?} n {n} off {off}", S::NAME);
                let mut buf = vec![unwritten; off + n + 8];
                // The flags start as the opposite of the answer, their
                // neighbours as true.
                let mut flags = vec![true; off + n + 8];
                for (f, w) in flags[off..].iter_mut().zip(&want_l) {
                    *f = !w;
                }
                T::angles_slice_at::<S, F>(
                    level,
                    ms,
                    &mut buf[off..off + n],
                    &mut flags[off..off + n],
                );
                assert_same_bits(&buf[off..off + n], &want, &what);
                assert_eq!(flags[off..off + n], want_l[..], "{what}");
                let mut around = buf[..off].iter().chain(&buf[off + n..]);
                assert!(around.all(|a| *a == unwritten), "{what}");
                let mut flags_around = flags[..off].iter().chain(&flags[off + n..]);
                assert!(flags_around.all(|f| *f), "{what}");
            }
        }
    }
    batch::set_stream_min_bytes(1 << 20);
}

#[test]
fn streamed_angles_at_every_length_and_offset_f64_and_f32() {
    use rotseq::{FrameExtrinsic, VectorIntrinsic, Xyx, Zxy, Zyz};
    streamed_every_offset::<Zxy, VectorIntrinsic, f64>(|x| x);
    streamed_every_offset::<Zyz, FrameIntrinsic, f64>(|x| x);
    streamed_every_offset::<Xyx, FrameExtrinsic, f64>(|x| x);
    streamed_every_offset::<Zxy, VectorIntrinsic, f32>(|x| x as f32);
    streamed_every_offset::<Zyz, FrameIntrinsic, f32>(|x| x as f32);
}

/// Every field of a decomposition as bits (angles, the lock case with its
/// value, distance, Euler flag), so that records compare bit for bit
/// (`==` on floats would let 0.0 and -0.0 pass, and fail on NaN).
fn record_bits<T: Real>(
    d: &rotseq::Decomposition<T>,
) -> (
    [u64; 5],
    Option<(rotseq::LockAt, rotseq::Combination, u64)>,
    bool,
) {
    let b = |x: T| x.to_f64().to_bits();
    let lock = match d.lock {
        Lock::Free => None,
        Lock::Locked {
            at,
            combination,
            value,
        } => Some((at, combination, b(value))),
    };
    (
        [
            b(d.angles.a1),
            b(d.angles.a2),
            b(d.angles.a3),
            b(d.singularity_distance),
            u64::from(d.lock.is_locked()),
        ],
        lock,
        d.is_euler(),
    )
}

/// The `Decomposition` records the lanes write whole from vectors (the
/// lock word chosen per lane), at every level this process can run, for
/// every length 0..40 and the output starting 0..7 records into its buffer
/// (every alignment mod 64 bytes): bit for bit, field by field, the records
/// of the per-record path at the same level (each matrix alone, a tail
/// block, which builds its record through the scalar lock policy: a
/// matrix's record does not depend on its position or the slice's length),
/// of the other lane width and of the public entry point (the widest
/// level); the lock case, distance and Euler flag exactly those of the
/// scalar `decompose_rows_unchecked`, its angles within a few eps; the
/// records around the output untouched. Returns how many locked records
/// had each of the two singular values.
fn records_agree<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    ms: &[[[T; 3]; 3]],
) -> [usize; 2] {
    // A sentinel no decomposition of these inputs writes: NaN angles.
    let nan = T::from_f64(f64::NAN);
    let sentinel = S::decompose_rows_unchecked(F::default(), &[[nan; 3]; 3]);
    let mut at_counts = [0; 2];
    let levels = simd_levels();
    for n in 0..=40.min(ms.len()) {
        for off in 0..8 {
            let ms = &ms[ms.len() - n - off % 3..][..n];
            let what = format!("{} n {n} off {off}", S::NAME);
            let mut public = vec![sentinel; n + off + 9];
            S::decompose_batch(F::default(), ms, &mut public[off..off + n]).unwrap();
            // Each level's slice, widest first.
            let runs: Vec<_> = levels
                .iter()
                .map(|&level| {
                    let mut buf = vec![sentinel; n + off + 9];
                    T::decompose_slice_at::<S, F>(level, ms, &mut buf[off..off + n]);
                    buf
                })
                .collect();
            for b in runs.iter().chain([&public]) {
                for (i, d) in b.iter().enumerate() {
                    if !(off..off + n).contains(&i) {
                        assert_eq!(record_bits(d), record_bits(&sentinel), "{what} #{i}");
                    }
                }
            }
            for (&level, buf) in levels.iter().zip(&runs) {
                let what = format!("{what} {level:?}");
                for (i, m) in ms.iter().enumerate() {
                    // One matrix: the per-record path, at the same level.
                    let mut one = batch::buffer::<T>(1);
                    T::decompose_slice_at::<S, F>(level, &[*m], &mut one);
                    let got = record_bits(&buf[off + i]);
                    assert_eq!(got, record_bits(&one[0]), "{what} #{i} alone");
                    if level != SimdLevel::Scalar {
                        // Lane widths: the widest one's bits.
                        assert_eq!(got, record_bits(&runs[0][off + i]), "{what} #{i} lanes");
                    }
                    if level == levels[0] {
                        assert_eq!(got, record_bits(&public[off + i]), "{what} #{i} public");
                    }
                }
                for (i, (d, m)) in buf[off..off + n].iter().zip(ms).enumerate() {
                    let s = S::decompose_rows_unchecked(F::default(), m);
                    let (g, w) = (record_bits(d), record_bits(&s));
                    assert_eq!(
                        (g.1.map(|l| (l.0, l.1)), g.2),
                        (w.1.map(|l| (l.0, l.1)), w.2),
                        "{what} #{i}"
                    );
                    assert_eq!(g.0[3], w.0[3], "{what} #{i}: distance");
                    if let Lock::Locked { at, value, .. } = d.lock {
                        assert_eq!(value.to_f64().to_bits(), g.0[0], "{what} #{i}: value is a1");
                        assert_eq!(g.0[2], 0, "{what} #{i}: a3 = +0 at lock");
                        if level == levels[0] {
                            let first = matches!(at, rotseq::LockAt::HalfPi | rotseq::LockAt::Zero);
                            at_counts[usize::from(!first)] += 1;
                        }
                    }
                    for (x, y) in d.angles.to_array().into_iter().zip(s.angles.to_array()) {
                        let e = (x.to_f64() - y.to_f64()).abs();
                        let e = e.min((e - 2.0 * PI).abs());
                        assert!(e <= 64.0 * T::EPSILON.to_f64(), "{what} #{i}: {x} vs {y}");
                    }
                }
            }
        }
    }
    at_counts
}

fn records_for_all_forms<T: batch::BatchReal>(cast: fn(f64) -> T) {
    use rotseq::{FrameExtrinsic, VectorExtrinsic, VectorIntrinsic};
    let mut rng = Rng(31);
    macro_rules! each {
        ($($s:ident),*) => {$(
            let k = <rotseq::$s as rotseq::Sequence>::KIND;
            for (f, form) in Form::ALL.iter().enumerate() {
                // Free, near-lock and exactly locked (both singular
                // values alternating) matrices mixed within every block.
                let all = inputs(k, *form, &mut rng);
                let ms: Vec<[[T; 3]; 3]> = (0..48)
                    .map(|i| match i % 4 {
                        0 | 1 => all[i * 4],
                        2 => all[203 + i * 4],
                        _ => all[404 + i / 4],
                    })
                    .map(|m| m.map(|r| r.map(cast)))
                    .collect();
                let ats = match f {
                    0 => records_agree::<rotseq::$s, FrameIntrinsic, T>(&ms),
                    1 => records_agree::<rotseq::$s, FrameExtrinsic, T>(&ms),
                    2 => records_agree::<rotseq::$s, VectorIntrinsic, T>(&ms),
                    _ => records_agree::<rotseq::$s, VectorExtrinsic, T>(&ms),
                };
                assert!(ats[0] > 0 && ats[1] > 0, "{k} {form}: locked at {ats:?}");
            }
        )*};
    }
    each!(Xyz, Xzy, Yxz, Yzx, Zxy, Zyx, Xyx, Xzx, Yxy, Yzy, Zxz, Zyz);
}

#[test]
fn lane_records_match_the_per_record_path_bit_for_bit_f64() {
    records_for_all_forms::<f64>(|x| x);
}

#[test]
fn lane_records_match_the_per_record_path_bit_for_bit_f32() {
    records_for_all_forms::<f32>(|x| x as f32);
}

/// `ROTSEQ_SIMD` caps the batch path: `simd_level()` is the lower of the
/// CPU's level and the one the variable names (ignored when unknown), and
/// `levels()` is every level from it down to the scalar loop. What the
/// capped CI runs (`scripts/ci/simd_levels.sh`) rely on to run the level
/// they name.
#[test]
fn simd_level_is_the_cpu_level_capped_by_rotseq_simd() {
    let rank =
        |l: SimdLevel| SimdLevel::ALL.len() - SimdLevel::ALL.iter().position(|&x| x == l).unwrap();
    let cpu = batch::detected_simd_level();
    let var = std::env::var("ROTSEQ_SIMD").unwrap_or_default();
    let cap = match var.trim().to_ascii_lowercase().as_str() {
        "avx512" => SimdLevel::Avx512,
        "avx2" | "avx2-fma" => SimdLevel::Avx2Fma,
        "scalar" => SimdLevel::Scalar,
        _ => cpu,
    };
    let want = if rank(cap) < rank(cpu) { cap } else { cpu };
    eprintln!(
        "CPU {cpu:?}, ROTSEQ_SIMD={var:?}: batch path {:?}",
        batch::simd_level()
    );
    assert_eq!(batch::simd_level(), want);
    let levels: Vec<_> = SimdLevel::ALL
        .into_iter()
        .filter(|&l| rank(l) <= rank(want))
        .collect();
    assert_eq!(batch::levels(), &levels[..]);
    for l in SimdLevel::ALL {
        assert_eq!(l.available(), levels.contains(&l), "{l:?}");
    }
}

/// One hidden `*_at` call, for the refusal test.
type Call<'a> = Box<dyn Fn() + 'a>;

/// A level this process cannot run is refused by every hidden `*_at`
/// function (a panic naming it), empty slices included: never run as
/// another level while the caller believes it ran.
#[test]
fn a_level_not_available_is_refused_not_replaced() {
    use rotseq::batch::BatchReal;
    use rotseq::{VectorIntrinsic, Zxy};
    use std::panic::{AssertUnwindSafe, catch_unwind};
    let missing: Vec<_> = SimdLevel::ALL
        .into_iter()
        .filter(|l| !batch::levels().contains(l))
        .collect();
    if missing.is_empty() {
        eprintln!(
            "every level is available here: nothing is refused (run with ROTSEQ_SIMD=scalar)"
        );
    }
    let id = [[[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]; 5];
    for level in missing {
        for n in [0, 5] {
            let ms = &id[..n];
            let calls: [(&str, Call); 8] = [
                (
                    "decompose_slice_at",
                    Box::new(|| {
                        let mut out = batch::buffer(n);
                        f64::decompose_slice_at::<Zxy, VectorIntrinsic>(level, ms, &mut out);
                    }),
                ),
                (
                    "angles_slice_at",
                    Box::new(|| {
                        let (mut a, mut l) = (vec![[0.0; 3]; n], vec![false; n]);
                        f64::angles_slice_at::<Zxy, VectorIntrinsic>(level, ms, &mut a, &mut l);
                    }),
                ),
                (
                    "compose_batch_at",
                    Box::new(|| {
                        let mut out = vec![[[0.0; 3]; 3]; n];
                        let _ = batch::compose_batch_at::<Zxy, _, f64>(
                            level,
                            VectorIntrinsic,
                            &vec![[0.0; 3]; n],
                            &mut out,
                        );
                    }),
                ),
                (
                    "check_rotations_at",
                    Box::new(|| {
                        let _ = batch::check_rotations_at(level, ms, 1e-6);
                    }),
                ),
                (
                    "decompose_batch_checked_at",
                    Box::new(|| {
                        let mut out = batch::buffer(n);
                        let _ = batch::decompose_batch_checked_at::<Zxy, _, f64>(
                            level,
                            VectorIntrinsic,
                            ms,
                            &mut out,
                            1e-6,
                        );
                    }),
                ),
                (
                    "accepted_slice_at",
                    Box::new(|| {
                        let _ = f64::accepted_slice_at(level, ms, 1e-6);
                    }),
                ),
                (
                    "generic_slice_at",
                    Box::new(|| {
                        let _ = f64::generic_slice_at(level, ms, 1e-6);
                    }),
                ),
                (
                    "decompose_block_checked_at",
                    Box::new(|| {
                        let mut out = batch::buffer(n);
                        let _ = f64::decompose_block_checked_at::<Zxy, VectorIntrinsic>(
                            level, ms, &mut out, false, 1e-6,
                        );
                    }),
                ),
            ];
            for (name, call) in calls {
                let err = catch_unwind(AssertUnwindSafe(call)).expect_err(name);
                let msg = err.downcast_ref::<String>().cloned().unwrap_or_default();
                assert!(
                    msg.contains(&format!("SimdLevel::{level:?} is not available")),
                    "{name} {level:?} n {n}: {msg:?}"
                );
            }
            eprintln!("{level:?} (n {n}): refused by all 8 functions");
        }
    }
}

/// The largest difference, in ulp of the angle, between the angles of the
/// scalar loop and of each lane level this process runs (the lanes agree
/// with each other bit for bit: `levels_agree`), over all 12 sequences x 4
/// forms on random, near-lock-with-noise and exactly locked matrices, f64
/// and f32: the figure docs/CONVENTIONS.md states. An angle of +-pi on one
/// side and -+pi on the other is the same angle and counted by its
/// distance after a turn.
fn scalar_vs_lanes_ulps<T: batch::BatchReal>(
    seed: u64,
    cast: fn(f64) -> T,
    ulps: fn(T, T) -> u64,
) -> [u64; 3] {
    use rotseq::{FrameExtrinsic, VectorExtrinsic, VectorIntrinsic};
    let mut worst = [0u64; 3];
    let lanes: Vec<SimdLevel> = simd_levels()
        .iter()
        .copied()
        .filter(|&l| l != SimdLevel::Scalar)
        .collect();
    let mut rng = Rng(seed);
    macro_rules! each {
        ($($s:ident),*) => {$(
            for form in Form::ALL {
                let ms: Vec<[[T; 3]; 3]> = inputs(<rotseq::$s as rotseq::Sequence>::KIND, form, &mut rng)
                    .iter()
                    .map(|m| m.map(|r| r.map(cast)))
                    .collect();
                let run = |level| {
                    let mut out = batch::buffer::<T>(ms.len());
                    match form {
                        Form::FrameIntrinsic => T::decompose_slice_at::<rotseq::$s, FrameIntrinsic>(level, &ms, &mut out),
                        Form::FrameExtrinsic => T::decompose_slice_at::<rotseq::$s, FrameExtrinsic>(level, &ms, &mut out),
                        Form::VectorIntrinsic => T::decompose_slice_at::<rotseq::$s, VectorIntrinsic>(level, &ms, &mut out),
                        Form::VectorExtrinsic => T::decompose_slice_at::<rotseq::$s, VectorExtrinsic>(level, &ms, &mut out),
                    }
                    out
                };
                let scalar = run(SimdLevel::Scalar);
                for &level in &lanes {
                    for (i, (a, b)) in run(level).iter().zip(&scalar).enumerate() {
                        // inputs(): 203 random, 201 near lock, 50 locked.
                        let kind = if i < 203 { 0 } else if i < 404 { 1 } else { 2 };
                        assert_eq!(a.lock.is_locked(), b.lock.is_locked());
                        for (x, y) in a.angles.to_array().into_iter().zip(b.angles.to_array()) {
                            let turn = T::from_f64(2.0 * PI);
                            let u = ulps(x, y)
                                .min(ulps(x, y + turn))
                                .min(ulps(x, y - turn));
                            worst[kind] = worst[kind].max(u);
                        }
                    }
                }
            }
        )*};
    }
    each!(Xyz, Xzy, Yxz, Yzx, Zxy, Zyx, Xyx, Xzx, Yxy, Yzy, Zxz, Zyz);
    worst
}

#[test]
fn scalar_and_lane_angles_differ_by_at_most_a_few_ulp() {
    if batch::levels() == [SimdLevel::Scalar] {
        eprintln!("skipped: no lane level available, only the scalar loop (nothing to compare)");
        return;
    }
    // Eight seeds: 174,336 matrices, 523,008 angles per precision. Over
    // 44 seeds the worst was 2 ulp in both precisions (seeds 1 and 3 here
    // reach it in f64).
    let (mut w64, mut w32) = ([0; 3], [0; 3]);
    for seed in 1..=8 {
        let a = scalar_vs_lanes_ulps::<f64>(seed, |x| x, ulps64);
        let b = scalar_vs_lanes_ulps::<f32>(seed, |x| x as f32, |a, b| u64::from(ulps32(a, b)));
        for k in 0..3 {
            w64[k] = w64[k].max(a[k]);
            w32[k] = w32[k].max(b[k]);
        }
    }
    eprintln!(
        "scalar vs lanes {:?}, worst ulp (random, near lock, locked): f64 {w64:?}, f32 {w32:?}",
        batch::levels()
    );
    assert!(
        w64.iter().chain(&w32).all(|&u| u <= 2),
        "f64 {w64:?} f32 {w32:?}"
    );
}

/// At each level this process can run, a matrix's result does not depend
/// on its position in the slice or on the slice's length: every window of
/// `inputs` (free, near-lock and locked matrices) starting at each offset
/// within a 16-lane block, of lengths 1 to 437 (every tail of 4, 8 and 16
/// lanes among them), gives the bits of the whole slice, in both layouts
/// (the streaming stores have their own tests above), all 12 sequences x
/// 4 forms, f64 and f32.
fn windows_agree<S: BatchSequence, F: rotseq::batch::LaneForm, T: batch::BatchReal>(
    ms: &[[[T; 3]; 3]],
) {
    for &level in simd_levels() {
        let decs = |ms: &[[[T; 3]; 3]]| {
            let mut out = batch::buffer::<T>(ms.len());
            T::decompose_slice_at::<S, F>(level, ms, &mut out);
            out.iter().map(record_bits).collect::<Vec<_>>()
        };
        let angles = |ms: &[[[T; 3]; 3]]| {
            let (mut a, mut l) = (vec![[T::ZERO; 3]; ms.len()], vec![false; ms.len()]);
            T::angles_slice_at::<S, F>(level, ms, &mut a, &mut l);
            (angle_bits(&a), l)
        };
        let (whole, (wa, wl)) = (decs(ms), angles(ms));
        for off in 0..17 {
            for len in [1, 2, 7, 16, 31, 100, 437] {
                let what = format!("{} {level:?} off {off} len {len}", S::NAME);
                let part = &ms[off..off + len];
                assert_eq!(decs(part)[..], whole[off..off + len], "{what}");
                let (a, l) = angles(part);
                assert_eq!(
                    (&a[..], &l[..]),
                    (&wa[off..off + len], &wl[off..off + len]),
                    "{what}"
                );
            }
        }
    }
}

fn windows_for_all_forms<T: batch::BatchReal>(cast: fn(f64) -> T) {
    use rotseq::{FrameExtrinsic, VectorExtrinsic, VectorIntrinsic};
    let mut rng = Rng(43);
    macro_rules! each {
        ($($s:ident),*) => {$(
            let k = <rotseq::$s as rotseq::Sequence>::KIND;
            for (f, form) in Form::ALL.iter().enumerate() {
                // Shuffled so that free, near-lock and locked matrices
                // share blocks.
                let all = inputs(k, *form, &mut rng);
                let ms: Vec<[[T; 3]; 3]> = (0..all.len())
                    .map(|i| all[(i * 173) % all.len()])
                    .map(|m| m.map(|r| r.map(cast)))
                    .collect();
                match f {
                    0 => windows_agree::<rotseq::$s, FrameIntrinsic, T>(&ms),
                    1 => windows_agree::<rotseq::$s, FrameExtrinsic, T>(&ms),
                    2 => windows_agree::<rotseq::$s, VectorIntrinsic, T>(&ms),
                    _ => windows_agree::<rotseq::$s, VectorExtrinsic, T>(&ms),
                }
            }
        )*};
    }
    each!(Xyz, Xzy, Yxz, Yzx, Zxy, Zyx, Xyx, Xzx, Yxy, Yzy, Zxz, Zyz);
}

#[test]
fn position_and_length_do_not_change_a_result_at_any_level_f64() {
    windows_for_all_forms::<f64>(|x| x);
}

#[test]
fn position_and_length_do_not_change_a_result_at_any_level_f32() {
    windows_for_all_forms::<f32>(|x| x as f32);
}
