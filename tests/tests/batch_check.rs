//! The checked batch: `batch::check_rotations` (its accepting test on the
//! batch lanes) must give, for every slice, the answer of `check_rotation`
//! on each matrix in turn (the first refused index and the same error),
//! checked here against the independent ordered checks of
//! `rotseq_tests::ordered_check` (f64) and against `check_rotation` itself
//! (f32), at every lane level this CPU has, for every kind of bad matrix in
//! every lane position and every slice length 0..40, and at a few thousand
//! matrices across the 4096 blocks. `decompose_batch_checked` writes what
//! `decompose_batch` writes when everything passes. Accuracy only: no
//! timing here.

use rotseq::batch::{
    self, BatchReal, BatchSequence, CheckedBatchError, LengthMismatch, Refused, SimdLevel,
};
use rotseq::{Angles, Form, FrameIntrinsic, RotationError, SequenceKind, Zxy};
use rotseq::{VectorIntrinsic, check_rotation};
use rotseq_tests::{Rng, all_forms, ordered_check, simd_levels};

type M3 = [[f64; 3]; 3];
type M3f = [[f32; 3]; 3];

/// 2^-44 and 1/16, the ends of the cross-product certificate's range.
const LO: f64 = 1.0 / 17_592_186_044_416.0;
const HI: f64 = 0.0625;

/// Tolerances inside the certificate's range, outside it (the generic lane
/// test), and the odd ones (every lane test fails, the ordered checks
/// answer).
const TOLERANCES: [f64; 14] = [
    1e-6,
    1e-12,
    LO,
    0.01,
    HI,
    0.1,
    0.5,
    1.0,
    2.0,
    1e-15,
    0.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
];

/// The few used where every position of every length is run.
const SOME: [f64; 5] = [1e-6, 0.01, HI, 0.5, 2.0];

fn rotation(rng: &mut Rng) -> M3 {
    let k = SequenceKind::ALL[(rng.next_u64() % 12) as usize];
    let a = [
        rng.range(-3.2, 3.2),
        rng.range(-3.2, 3.2),
        rng.range(-3.2, 3.2),
    ];
    k.compose_rows(Form::VectorIntrinsic, Angles::new(a[0], a[1], a[2]))
}

/// A rotation, or (one in four) a rotation off by between an eighth of
/// `tol` and half of it: accepted by the ordered checks, not always by the
/// certificate (the second, generic lane test then answers).
fn good(rng: &mut Rng, tol: f64) -> M3 {
    let mut m = rotation(rng);
    if rng.unit() < 0.25 && tol.is_finite() && tol > 0.0 && tol <= 2.0 {
        let row = (rng.next_u64() % 3) as usize;
        let s = (1.0 + rng.range(0.13, 0.5) * tol.min(0.5)).sqrt();
        m[row] = m[row].map(|x| x * s);
    }
    m
}

/// Every kind of matrix the check must refuse (or, near the tolerance,
/// decide exactly), built from the rotation `r` for the tolerance `tol`.
fn bad_kinds(r: &M3, tol: f64) -> Vec<M3> {
    let mut v = Vec::new();
    for bad in [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..9 {
            let mut m = *r;
            m[i / 3][i % 3] = bad;
            v.push(m);
        }
    }
    // Reflections.
    for row in 0..3 {
        let mut m = *r;
        m[row] = m[row].map(|x| -x);
        v.push(m);
    }
    v.push(r.map(|row| row.map(|x| -x)));
    // Huge and subnormal entries, and whole matrices of them.
    for (i, b) in [1e154, 1e200, f64::MAX, 5e-324, -1e-310]
        .into_iter()
        .enumerate()
    {
        let mut m = *r;
        m[(2 * i) % 3][(i + 1) % 3] = b;
        v.push(m);
    }
    for s in [1e200, 1e-310, 0.0] {
        v.push(r.map(|row| row.map(|x| x * s)));
    }
    // Deviations just past the tolerance, and up to 8 times it: what a
    // certificate loosened by up to 8 would accept.
    let t = if tol.is_finite() && tol > 0.0 {
        tol.min(0.5)
    } else {
        1e-6
    };
    for f in [1.01, 1.5, 3.0, 7.0] {
        for row in 0..3 {
            let mut m = *r;
            let s = (1.0 + f * t).sqrt();
            m[row] = m[row].map(|x| x * s);
            v.push(m);
        }
        let mut shear = *r;
        for j in 0..3 {
            shear[2][j] += f * t * r[0][j];
        }
        v.push(shear);
    }
    v
}

/// The reference: the first matrix the ordered checks refuse, as text (a
/// NaN determinant is not == itself).
fn want64(ms: &[M3], tol: f64) -> String {
    for (index, m) in ms.iter().enumerate() {
        if let Err(error) = ordered_check(m, tol) {
            return format!("{:?}", Err::<(), _>(Refused { index, error }));
        }
    }
    format!("{:?}", Ok::<(), Refused>(()))
}

/// `check_rotation` on each matrix in turn, as text.
fn per_matrix<T: BatchReal>(ms: &[[[T; 3]; 3]], tol: T) -> String {
    for (index, m) in ms.iter().enumerate() {
        if let Err(error) = check_rotation(m, tol) {
            return format!("{:?}", Err::<(), _>(Refused { index, error }));
        }
    }
    format!("{:?}", Ok::<(), Refused>(()))
}

/// The batch check at every level (and the public one) against the
/// per-matrix answer `want`.
fn agree<T: BatchReal>(ms: &[[[T; 3]; 3]], tol: T, want: &str) {
    for &level in simd_levels() {
        let got = format!("{:?}", batch::check_rotations_at(level, ms, tol));
        assert_eq!(
            got,
            want,
            "{level:?}, {} matrices, tolerance {:e}",
            ms.len(),
            tol.to_f64()
        );
    }
    assert_eq!(format!("{:?}", batch::check_rotations(ms, tol)), want);
}

fn agree64(ms: &[M3], tol: f64) {
    let want = want64(ms, tol);
    assert_eq!(per_matrix(ms, tol), want, "check_rotation itself");
    agree(ms, tol, &want);
}

fn to32(m: &M3) -> M3f {
    m.map(|r| r.map(|x| x as f32))
}

fn agree32(ms: &[M3f], tol: f32) {
    agree(ms, tol, &per_matrix(ms, tol));
}

/// f32 tolerances: the default, wide ones, and the odd ones.
const TOLERANCES32: [f32; 8] = [1e-4, 1e-3, 0.01, 0.5, 2.0, 0.0, f32::NAN, f32::INFINITY];

#[test]
fn every_bad_kind_in_every_position_of_every_length_up_to_40() {
    let mut rng = Rng(31);
    for n in 0..=40usize {
        for &tol in &SOME {
            let base: Vec<M3> = (0..n).map(|_| good(&mut rng, tol)).collect();
            agree64(&base, tol);
            agree32(&base.iter().map(to32).collect::<Vec<_>>(), tol as f32);
            for p in 0..n {
                let kinds = bad_kinds(&base[p], tol);
                // Every kind at every position for the longest slices;
                // for the others a rotating share of the kinds, so that
                // each kind meets every lane position at many lengths.
                let every = if n >= 33 { 1 } else { 7 };
                for (k, bad) in kinds.iter().enumerate() {
                    if (k + p + n) % every != 0 {
                        continue;
                    }
                    let mut ms = base.clone();
                    ms[p] = *bad;
                    // And a second bad matrix later: the first one counts.
                    if p + 3 < n {
                        ms[p + 3] = kinds[(k + 11) % kinds.len()];
                    }
                    agree64(&ms, tol);
                    let ms32: Vec<M3f> = ms.iter().map(to32).collect();
                    agree32(&ms32, tol as f32);
                }
            }
        }
    }
}

#[test]
fn every_tolerance_on_every_bad_kind() {
    let mut rng = Rng(32);
    for tol in TOLERANCES {
        for n in [1usize, 8, 9, 16, 17, 24] {
            let base: Vec<M3> = (0..n).map(|_| good(&mut rng, tol)).collect();
            agree64(&base, tol);
            for p in [0, n / 2, n - 1] {
                for bad in bad_kinds(&base[p], tol) {
                    let mut ms = base.clone();
                    ms[p] = bad;
                    agree64(&ms, tol);
                }
            }
        }
    }
    for tol in TOLERANCES32 {
        for n in [1usize, 16, 17, 33] {
            let base: Vec<M3> = (0..n).map(|_| good(&mut rng, f64::from(tol))).collect();
            for p in [0, n / 2, n - 1] {
                for bad in bad_kinds(&base[p], f64::from(tol)) {
                    let mut ms: Vec<M3f> = base.iter().map(to32).collect();
                    ms[p] = to32(&bad);
                    agree32(&ms, tol);
                }
            }
            // Huge and subnormal in f32's own range.
            for b in [1e20f32, f32::MAX, 1e-40, -1e-45] {
                let mut ms: Vec<M3f> = base.iter().map(to32).collect();
                ms[n / 2][1][2] = b;
                agree32(&ms, tol);
                ms[n / 2] = ms[n / 2].map(|r| r.map(|x| x * b));
                agree32(&ms, tol);
            }
        }
    }
}

#[test]
fn a_few_thousand_matrices_across_the_blocks() {
    let mut rng = Rng(33);
    for &n in &[4095usize, 4096, 4097, 8200] {
        for tol in [1e-6, 0.5] {
            let base: Vec<M3> = (0..n).map(|_| good(&mut rng, tol)).collect();
            agree64(&base, tol);
            let base32: Vec<M3f> = base.iter().map(to32).collect();
            agree32(&base32, tol as f32);
            for p in [0, 13, 4094, 4095, 4096, 4097, n - 1] {
                if p >= n {
                    continue;
                }
                let kinds = bad_kinds(&base[p], tol);
                for k in [0, 13, 36, 40, 47, kinds.len() - 2] {
                    let mut ms = base.clone();
                    ms[p] = kinds[k];
                    agree64(&ms, tol);
                    let mut ms32 = base32.clone();
                    ms32[p] = to32(&kinds[k]);
                    agree32(&ms32, tol as f32);
                }
            }
        }
    }
}

/// Matrices near rotations with deviations of the order of the tolerance,
/// many of them refused: every verdict, in order (after each refusal the
/// check restarts past it), is the ordered checks'.
#[test]
fn near_rotations_every_verdict() {
    let mut rng = Rng(34);
    for tol in [0.01, 0.03, HI, 0.1, 0.3, 0.5, 1.0, 2.0, 1e-6, 1e-3] {
        let ms: Vec<M3> = (0..600)
            .map(|_| {
                let r = rotation(&mut rng);
                let size = tol * rng.range(0.0, 1.0) * if rng.unit() < 0.7 { 0.3 } else { 1.5 };
                r.map(|row| row.map(|x| x + rng.range(-size, size)))
            })
            .collect();
        let (mut refused, mut start) = (0, 0);
        while start <= ms.len() {
            let rest = &ms[start..];
            agree64(rest, tol);
            match batch::check_rotations(rest, tol) {
                Ok(()) => break,
                Err(r) => {
                    refused += 1;
                    start += r.index + 1;
                }
            }
        }
        assert!(refused > 10 && refused < 590, "{tol}: {refused}");
        let ms32: Vec<M3f> = ms.iter().map(to32).collect();
        let mut start = 0;
        while start <= ms32.len() {
            let rest = &ms32[start..];
            agree32(rest, tol as f32);
            match batch::check_rotations(rest, tol as f32) {
                Ok(()) => break,
                Err(r) => start += r.index + 1,
            }
        }
    }
}

/// The lane tests accept what they should (else every test above would
/// only exercise the per-matrix path): rotations by the certificate and
/// the generic test, measured-like noise up to the tolerance by the
/// generic second pass.
#[test]
fn the_lanes_accept_rotations() {
    let mut rng = Rng(35);
    for n in [1usize, 7, 8, 9, 100, 4096] {
        let ms: Vec<M3> = (0..n).map(|_| rotation(&mut rng)).collect();
        let noisy: Vec<M3> = ms
            .iter()
            .map(|m| {
                let mut m = *m;
                m[2] = m[2].map(|x| x * (1.0 + 0.6e-6f64).sqrt());
                m
            })
            .collect();
        let ms32: Vec<M3f> = ms.iter().map(to32).collect();
        for &level in simd_levels() {
            for tol in [1e-6, 1e-12, LO, HI, 0.5, 2.0, 1e-15, f64::INFINITY] {
                assert!(
                    f64::accepted_slice_at(level, &ms, tol),
                    "{level:?} {n} {tol:e}"
                );
            }
            assert!(f64::accepted_slice_at(level, &noisy, 1e-6), "{level:?}");
            assert!(!f64::accepted_slice_at(level, &noisy, 0.5e-6), "{level:?}");
            for tol in [1e-4f32, 1e-3, 0.5] {
                assert!(f32::accepted_slice_at(level, &ms32, tol), "{level:?}");
            }
        }
    }
}

#[test]
fn the_error_types_read_as_one_line() {
    let r = Refused {
        index: 12,
        error: RotationError::NonFinite { row: 1, col: 2 },
    };
    assert_eq!(
        r.to_string(),
        "matrix 12: not a rotation: entry t23 is NaN or infinite"
    );
    let e = CheckedBatchError::from(r);
    assert_eq!(e.to_string(), r.to_string());
    let source = std::error::Error::source(&e).expect("a source");
    assert_eq!(source.to_string(), r.to_string());
    let l = CheckedBatchError::from(LengthMismatch {
        input: 3,
        output: 2,
    });
    assert_eq!(
        l.to_string(),
        "batch slices differ in length: 3 in, 2 out; give one output per input"
    );
    for e in [e, l] {
        assert!(!e.to_string().contains('\n'));
    }
}

/// All 48 (sequence, form) pairs at every level and every length 0..40,
/// and across the blocks: all pass, so the output is `decompose_batch`'s,
/// bit for bit.
#[test]
fn checked_decomposition_writes_what_the_batch_writes() {
    let mut rng = Rng(36);
    let ms: Vec<M3> = (0..8200).map(|_| rotation(&mut rng)).collect();
    let ms32: Vec<M3f> = ms.iter().map(to32).collect();
    for (kind, form) in all_forms() {
        for len in (0..=40).chain([4096, 4097, 8200]) {
            let ms = &ms[..len];
            let mut want = batch::buffer::<f64>(len);
            kind.decompose_batch(form, ms, &mut want).expect("lengths");
            let mut got = batch::buffer::<f64>(len);
            kind.decompose_batch_checked(form, ms, &mut got, 1e-6)
                .expect("rotations pass");
            assert_eq!(got, want, "{kind} {form:?} {len}");
            let ms32 = &ms32[..len];
            let mut want = batch::buffer::<f32>(len);
            kind.decompose_batch(form, ms32, &mut want)
                .expect("lengths");
            let mut got = batch::buffer::<f32>(len);
            kind.decompose_batch_checked(form, ms32, &mut got, 1e-4)
                .expect("rotations pass");
            assert_eq!(got, want, "{kind} {form:?} {len} f32");
        }
    }
    // Each level writes that level's unchecked decomposition.
    for &level in simd_levels() {
        for len in [0usize, 1, 9, 17, 40, 4097] {
            let ms = &ms[..len];
            let mut want = batch::buffer::<f64>(len);
            <f64 as BatchReal>::decompose_slice_at::<Zxy, FrameIntrinsic>(level, ms, &mut want);
            let mut got = batch::buffer::<f64>(len);
            batch::decompose_batch_checked_at::<Zxy, _, f64>(
                level,
                FrameIntrinsic,
                ms,
                &mut got,
                1e-6,
            )
            .expect("rotations pass");
            assert_eq!(got, want, "{level:?} {len}");
        }
    }
    // The type path is the run-time path.
    let mut a = batch::buffer::<f64>(ms.len());
    let mut b = batch::buffer::<f64>(ms.len());
    Zxy::decompose_batch_checked(VectorIntrinsic, &ms, &mut a, 1e-6).expect("pass");
    SequenceKind::Zxy
        .decompose_batch_checked(Form::VectorIntrinsic, &ms, &mut b, 1e-6)
        .expect("pass");
    assert_eq!(a, b);
}

/// A refused matrix: the error is `check_rotations`'s, the decompositions
/// before it are written; a length mismatch writes nothing.
#[test]
fn checked_decomposition_refuses_as_the_check() {
    let mut rng = Rng(37);
    let base: Vec<M3> = (0..5000).map(|_| rotation(&mut rng)).collect();
    let mut want = batch::buffer::<f64>(base.len());
    Zxy::decompose_batch(VectorIntrinsic, &base, &mut want).expect("lengths");
    for p in [0usize, 5, 17, 4095, 4096, 4999] {
        for (k, bad) in bad_kinds(&base[p], 1e-6).into_iter().enumerate() {
            if k % 5 != p % 5 {
                continue;
            }
            let mut ms = base.clone();
            ms[p] = bad;
            let refused = batch::check_rotations(&ms, 1e-6).expect_err("refused");
            assert_eq!(refused.index, p);
            for &level in simd_levels() {
                let mut out = batch::buffer::<f64>(ms.len());
                let got = batch::decompose_batch_checked_at::<Zxy, _, f64>(
                    level,
                    VectorIntrinsic,
                    &ms,
                    &mut out,
                    1e-6,
                );
                assert_eq!(
                    format!("{got:?}"),
                    format!("{:?}", Err::<(), _>(CheckedBatchError::Refused(refused)))
                );
                if level == batch::simd_level() {
                    assert_eq!(out[..p], want[..p], "{level:?} {p}");
                }
            }
        }
    }
    let mut out = batch::buffer::<f64>(4);
    let before = out.clone();
    let mut bad = base[..5].to_vec();
    bad[0][0][0] = f64::NAN;
    assert_eq!(
        Zxy::decompose_batch_checked(VectorIntrinsic, &bad, &mut out, 1e-6),
        Err(CheckedBatchError::LengthMismatch(LengthMismatch {
            input: 5,
            output: 4
        }))
    );
    assert_eq!(out, before, "nothing written");
    assert_eq!(
        SequenceKind::Zxy.decompose_batch_checked(Form::FrameIntrinsic, &bad, &mut out, 1e-6),
        Err(CheckedBatchError::LengthMismatch(LengthMismatch {
            input: 5,
            output: 4
        }))
    );
    assert_eq!(out, before, "nothing written");
}

/// The checked decomposition at `level` (ZXY, vector intrinsic) against
/// `check_rotation` on each matrix in turn and the unchecked decomposition
/// at that level: the same answer, and `out` before the refused index (all
/// of it on success) the unchecked loop's bits (compared as `{:?}` text,
/// which tells -0.0 from 0.0).
fn checked_agrees<T: BatchReal>(level: SimdLevel, ms: &[[[T; 3]; 3]], tol: T) {
    let want = per_matrix(ms, tol);
    let mut unchecked = batch::buffer::<T>(ms.len());
    <T as BatchReal>::decompose_slice_at::<Zxy, VectorIntrinsic>(level, ms, &mut unchecked);
    let mut out = batch::buffer::<T>(ms.len());
    let got =
        batch::decompose_batch_checked_at::<Zxy, _, T>(level, VectorIntrinsic, ms, &mut out, tol);
    let (got, written) = match got {
        Ok(()) => (format!("{:?}", Ok::<(), Refused>(())), ms.len()),
        Err(CheckedBatchError::Refused(r)) => (format!("{:?}", Err::<(), _>(r)), r.index),
        Err(e) => panic!("{e}"),
    };
    let what = format!(
        "{level:?}, {} matrices, tolerance {:e}",
        ms.len(),
        tol.to_f64()
    );
    assert_eq!(got, want, "{what}");
    assert_eq!(
        format!("{:?}", &out[..written]),
        format!("{:?}", &unchecked[..written]),
        "{what}"
    );
}

/// Row `row` of `m` scaled so that its squared norm is 1 + f tol: with f
/// between 1/8 and 1 and row 0 or 1 (the certificate's |d0 - 1|, |d1 - 1|)
/// the certificate refuses it, the generic test accepts.
fn stretched(m: &M3, row: usize, f: f64, tol: f64) -> M3 {
    let mut m = *m;
    let s = (1.0 + f * tol).sqrt();
    m[row] = m[row].map(|x| x * s);
    m
}

/// A refused matrix in every position of the last, partial lane step of a
/// block (and of the last block), for every lane width (4, 8, 16): the
/// fused test's tail step counts, at every level, f64 and f32.
#[test]
fn checked_decomposition_refuses_in_the_last_partial_lane_step() {
    let mut rng = Rng(38);
    let base: Vec<M3> = (0..4096 + 40).map(|_| rotation(&mut rng)).collect();
    for len in (1..=23).chain([4096 + 1, 4096 + 5, 4096 + 9, 4096 + 15, 4096 + 33]) {
        let base = &base[..len];
        // From the start of the last 16-lane step: the last partial 4- and
        // 8-lane steps are in it.
        for p in len - len.min(16)..len {
            // Fewer cases past a whole block (each run is 4096 more).
            let (tols, ks): (&[f64], usize) = if len > 4096 {
                (&[1e-6], 2)
            } else {
                (&[1e-6, 0.5], 3)
            };
            for &tol in tols {
                let kinds = bad_kinds(&base[p], tol);
                for k in [(p + len) % kinds.len(), 36, kinds.len() - 7]
                    .into_iter()
                    .take(ks)
                {
                    let mut ms = base.to_vec();
                    ms[p] = kinds[k];
                    let ms32: Vec<M3f> = ms.iter().map(to32).collect();
                    for &level in simd_levels() {
                        checked_agrees(level, &ms, tol);
                        checked_agrees(level, &ms32, tol as f32);
                    }
                }
            }
        }
    }
    // The last lane step of a full block (4095) with the block after it.
    let mut ms = base.clone();
    ms[4095][2][2] = f64::NAN;
    for &level in simd_levels() {
        checked_agrees(level, &ms, 1e-6);
        checked_agrees(level, &ms.iter().map(to32).collect::<Vec<_>>(), 1e-4);
    }
}

/// Blocks where the fused certificate refuses some matrix but the generic
/// test accepts every one (a row off by between an eighth of the tolerance
/// and the tolerance, as measured rotations are): accepted at every level,
/// `out` the unchecked loop's; with a refused matrix later in the block or
/// in a later block, that one's index and error.
#[test]
fn checked_decomposition_where_the_certificate_fails_and_the_generic_test_accepts() {
    let mut rng = Rng(39);
    for tol in [1e-6, 1e-12, 4.0 * LO, 0.01, HI] {
        for len in [1usize, 3, 8, 9, 17, 33, 4096, 4096 + 9, 8200] {
            let base: Vec<M3> = (0..len).map(|_| rotation(&mut rng)).collect();
            // Noisy matrices: only the last one (the last, partial lane
            // step where there is one), or one in 7 and the last.
            for every in [usize::MAX, 7] {
                let mut ms = base.clone();
                for p in (0..len).filter(|p| p % every == 3 || *p == len - 1) {
                    let f = rng.range(0.2, 0.8);
                    ms[p] = stretched(&base[p], p % 2, f, tol);
                    // The certificate (check_rotation's own first test;
                    // the lanes compute its six values with FMA, a few
                    // ulps apart, far from these deviations) refuses it,
                    // check_rotation accepts it.
                    assert!(!<f64 as rotseq::Real>::rotation_accepted(&ms[p], tol));
                    assert_eq!(check_rotation(&ms[p], tol), Ok(()), "{tol:e} {f}");
                }
                for &level in simd_levels() {
                    checked_agrees(level, &ms, tol);
                }
                // A refused matrix after the noisy ones: in the same block,
                // and in the next block.
                for q in [len - 1, len.min(4096 + 5)] {
                    if q >= len {
                        continue;
                    }
                    let mut bad = ms.clone();
                    bad[q] = stretched(&bad[q], 1, 1.5, tol);
                    for &level in simd_levels() {
                        checked_agrees(level, &bad, tol);
                    }
                }
            }
        }
    }
}

/// The noisy (certificate-refused, generic-accepted) input through all 48
/// (sequence, form) pairs, f64 and f32: `out` is `decompose_batch`'s.
#[test]
fn checked_decomposition_of_noisy_rotations_writes_what_the_batch_writes() {
    let mut rng = Rng(40);
    let tol = 1e-6;
    let ms: Vec<M3> = (0..4096 + 21)
        .map(|i| {
            let r = rotation(&mut rng);
            if i % 5 == 0 {
                stretched(&r, i % 2, rng.range(0.2, 0.8), tol)
            } else {
                r
            }
        })
        .collect();
    let ms32: Vec<M3f> = ms.iter().map(to32).collect();
    for (kind, form) in all_forms() {
        let mut want = batch::buffer::<f64>(ms.len());
        kind.decompose_batch(form, &ms, &mut want).expect("lengths");
        let mut got = batch::buffer::<f64>(ms.len());
        kind.decompose_batch_checked(form, &ms, &mut got, tol)
            .expect("noise within the tolerance");
        assert_eq!(format!("{got:?}"), format!("{want:?}"), "{kind} {form:?}");
        let mut want = batch::buffer::<f32>(ms.len());
        kind.decompose_batch(form, &ms32, &mut want)
            .expect("lengths");
        let mut got = batch::buffer::<f32>(ms.len());
        kind.decompose_batch_checked(form, &ms32, &mut got, 1e-4)
            .expect("rotations pass");
        assert_eq!(
            format!("{got:?}"),
            format!("{want:?}"),
            "{kind} {form:?} f32"
        );
    }
}
