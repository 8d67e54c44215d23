//! The batch lanes' accepting tests are not too strict: a certificate that
//! is sound but stricter than proven (its limit halved, a term counted
//! twice) passes every agreement test, since a block it does not accept is
//! answered matrix by matrix, and only costs speed. So here matrices are
//! built whose certificate values are known (computed in this file in
//! double-double arithmetic from the f64 entries, not by the code under
//! test) to sit just inside the limit, and every lane level must accept
//! them; and the same constructions just past the contract's limit (the
//! tolerance itself) must be refused.
//!
//! The lanes' certificate (`certificate` in `core/src/batch/checked.rs`,
//! six values in two lanes of three squares against (t/8)^2, for f64 with
//! t in [2^-44, 1/16] and for f32 with t in [2^-15, 1/16]) is reached alone
//! through the fused test of the checked decomposition,
//! `BatchReal::decompose_block_checked_at` (true only if the first test
//! accepts every matrix): `accepted_slice_at` follows a refusal of the
//! certificate with the generic test, which accepts these matrices anyway,
//! so it would not notice a too strict certificate. At the scalar level the
//! fused test is `check_rotation`'s own accepting test (for f64 its SSE2
//! certificate; for f32 the generic test, which accepts these too). The
//! f32 constructions are rounded to f32 and their values computed from
//! the f32 entries (exact in f64: their products are) in double-double.
//! The generic test (the second lane test, and the only one outside the
//! certificate's range) is held to its own limit: a deviation of 0.9 t
//! accepted. Accuracy only: no timing here.

use rotseq::batch::{self, BatchReal, SimdLevel};
use rotseq::{Angles, Form, RotationError, SequenceKind, VectorIntrinsic, Zxy, check_rotation};
use rotseq_tests::{Rng, simd_levels};

type M3 = [[f64; 3]; 3];
type M3f = [[f32; 3]; 3];

/// 2^-44, the low end of the certificate's range (1/16 the high end).
const LO: f64 = 1.0 / 17_592_186_044_416.0;

/// Tolerances in the certificate's range, from near its low end (where
/// t/8 is 128 ulps of 1, so the lanes' few roundings are within 3% of it)
/// to its high end.
const CERT_TOLERANCES: [f64; 6] = [0.0625, 1e-3, 1e-6, 1e-9, 1e-12, 4.0 * LO];

/// The names of the six certificate values, in the order of [`values`].
const NAMES: [&str; 6] = ["d0-1", "d1-1", "o01", "e6-c0", "e7-c1", "e8-c2"];

/// Which values each lane sums the squares of: lane A d0 - 1, e6 - c0,
/// e8 - c2; lane B d1 - 1, e7 - c1, o01 (the certificate's doc comment).
const LANES: [[usize; 3]; 2] = [[0, 3, 5], [1, 2, 4]];

/// `a + b` exactly, as the rounded sum and its error (Knuth's two-sum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `c + sum of a b` in double-double: each product split exactly with a
/// fused multiply-add, each sum with [`two_sum`]; the low parts (a few
/// ulps of 1 at most here) summed in f64. Error about 2^-100 absolute,
/// then the one rounding of the result to f64: the exact value to within
/// an ulp of itself plus 1e-30.
fn exact(c: f64, products: &[(f64, f64)]) -> f64 {
    let (mut hi, mut lo) = (c, 0.0);
    for &(a, b) in products {
        let p = a * b;
        let e = a.mul_add(b, -p);
        let (s, err) = two_sum(hi, p);
        hi = s;
        lo += err + e;
    }
    hi + lo
}

/// The certificate's six values of `m`, exactly (as [`exact`]): with
/// c = r0 x r1 = (e1 e5 - e2 e4, e2 e3 - e0 e5, e0 e4 - e1 e3),
/// d0 - 1, d1 - 1, o01 = r0 . r1, e6 - c0, e7 - c1, e8 - c2.
fn values(m: &M3) -> [f64; 6] {
    let [[e0, e1, e2], [e3, e4, e5], [e6, e7, e8]] = *m;
    [
        exact(-1.0, &[(e0, e0), (e1, e1), (e2, e2)]),
        exact(-1.0, &[(e3, e3), (e4, e4), (e5, e5)]),
        exact(0.0, &[(e0, e3), (e1, e4), (e2, e5)]),
        exact(e6, &[(-e1, e5), (e2, e4)]),
        exact(e7, &[(-e2, e3), (e0, e5)]),
        exact(e8, &[(-e0, e4), (e1, e3)]),
    ]
}

/// The two lane sums of squares of `v`, in units of `(t/8)^2`.
fn lane_sums(v: &[f64; 6], t: f64) -> [f64; 2] {
    let unit = t / 8.0;
    LANES.map(|lane| lane.iter().map(|&k| (v[k] / unit).powi(2)).sum())
}

/// The contract's deviation: the largest entry of |M M^T - I|, exactly
/// (as [`exact`]).
fn deviation(m: &M3) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let want = if i == j { -1.0 } else { 0.0 };
            let products: Vec<(f64, f64)> = (0..3).map(|k| (m[i][k], m[j][k])).collect();
            worst = worst.max(exact(want, &products).abs());
        }
    }
    worst
}

/// The 24 signed permutation matrices with determinant +1 (exact
/// rotations: every certificate value exactly 0), then 24 composed ones
/// (values of a few ulps), of every sequence.
fn bases() -> Vec<M3> {
    let mut v = Vec::new();
    for perm in [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ] {
        for signs in 0..8 {
            let mut m = [[0.0; 3]; 3];
            for (i, &j) in perm.iter().enumerate() {
                m[i][j] = if (signs >> i) & 1 == 1 { -1.0 } else { 1.0 };
            }
            // det = sign of the permutation times the product of signs.
            let odd = [[0, 2, 1], [1, 0, 2], [2, 1, 0]].contains(&perm);
            let negatives = (signs as u32).count_ones();
            if (odd as u32 + negatives).is_multiple_of(2) {
                v.push(m);
            }
        }
    }
    assert_eq!(v.len(), 24);
    let mut rng = Rng(41);
    for i in 0..24 {
        let a = [
            rng.range(-3.1, 3.1),
            rng.range(-1.5, 1.5),
            rng.range(-3.1, 3.1),
        ];
        v.push(
            SequenceKind::ALL[i % 12]
                .compose_rows(Form::VectorIntrinsic, Angles::new(a[0], a[1], a[2])),
        );
    }
    v
}

/// `base` moved so that each certificate value k is about `sizes[k]`
/// (and the others stay where they were, to second order): rows 0 and 2
/// scaled by sqrt(1 + sizes[0]) (d0 - 1; row 2 with them keeps r2 = c),
/// rows 1 and 2 by sqrt(1 + sizes[1]) (d1 - 1), row 1 sheared by
/// sizes[2] r0 (o01; the cross product is unchanged), then sizes[3..6]
/// added to e6, e7, e8 (the residuals; c depends on rows 0 and 1 only).
fn certificate_move(base: &M3, sizes: [f64; 6]) -> M3 {
    let mut m = *base;
    let s0 = (1.0 + sizes[0]).sqrt();
    let s1 = (1.0 + sizes[1]).sqrt();
    m[0] = m[0].map(|x| x * s0);
    m[1] = m[1].map(|x| x * s1);
    m[2] = m[2].map(|x| x * (s0 * s1));
    m[1] = std::array::from_fn(|j| m[1][j] + sizes[2] * m[0][j]);
    for (x, s) in m[2].iter_mut().zip(&sizes[3..]) {
        *x += s;
    }
    m
}

/// `base` moved so that entry `k` of M M^T - I (0..3 the diagonal, 3..6
/// o01, o02, o12) is about `size`, the others unchanged to second order:
/// a row scaled by sqrt(1 + size), or row j sheared by size r_i (which
/// leaves the determinant as it was).
fn generic_move(base: &M3, k: usize, size: f64) -> M3 {
    let mut m = *base;
    if k < 3 {
        let s = (1.0 + size).sqrt();
        m[k] = m[k].map(|x| x * s);
    } else {
        let (i, j) = [(0, 1), (0, 2), (1, 2)][k - 3];
        m[j] = std::array::from_fn(|c| m[j][c] + size * m[i][c]);
    }
    m
}

/// The construction `build` at the scale where the contract's deviation
/// (exact) is 1.1 `t`: a few secant steps from scale `t`, the deviation
/// being about linear in the scale; checked to within 1%.
fn at_deviation(build: impl Fn(f64) -> M3, t: f64, what: &str) -> M3 {
    let want = 1.1 * t;
    let mut scale = t;
    for _ in 0..4 {
        scale *= want / deviation(&build(scale));
    }
    let m = build(scale);
    let dev = deviation(&m);
    assert!(
        (dev / t - 1.1).abs() < 0.011,
        "construction: {what}: deviation {:.4} t, want 1.1 t",
        dev / t
    );
    m
}

/// A matrix the certificate must accept (of type `M`: f64 or f32 entries),
/// with what it is for messages.
struct Case<M> {
    m: M,
    what: String,
}

/// The constructions for tolerance `t` at the certificate's limit:
/// each value alone at +-0.9 t/8 (its lane sum 0.81 (t/8)^2), and each
/// lane's three values at +-sqrt(0.3) t/8 (the lane sum 0.9 (t/8)^2),
/// lane A, lane B, and both; as unit directions, to be scaled by t/8.
fn directions() -> Vec<(String, [f64; 6])> {
    let mut v = Vec::new();
    for k in 0..6 {
        for sign in [1.0, -1.0] {
            let mut d = [0.0; 6];
            d[k] = 0.9 * sign;
            v.push((format!("{} = {:+} t/8", NAMES[k], d[k]), d));
        }
    }
    let third = 0.3f64.sqrt();
    for (name, lanes) in [
        ("lane A", &[0][..]),
        ("lane B", &[1]),
        ("both lanes", &[0, 1]),
    ] {
        for pattern in 0..4u32 {
            let mut d = [0.0; 6];
            for (n, &k) in lanes.iter().flat_map(|&l| LANES[l].iter()).enumerate() {
                // Signs mixed differently in each pattern.
                let negative = ((pattern >> (n % 2)) ^ (n as u32 / 2)) & 1 == 1;
                d[k] = if negative { -third } else { third };
            }
            v.push((format!("{name} at 0.9 (t/8)^2, signs {pattern}"), d));
        }
    }
    v
}

/// Every certificate construction on every base for `t`, each checked to
/// be where it is meant to be: the target values within 1% of their
/// sizes, the lane sums within 2% of theirs, and below 0.92 (t/8)^2.
/// Below 1e-12 (t/8 a few hundred ulps of 1 or less) only on the exact
/// bases: a composed rotation's few ulps, and the entries' roundings, are
/// then more than that 1%.
fn certificate_cases(t: f64) -> Vec<Case<M3>> {
    let exact_only = if t < 1e-12 { 24 } else { usize::MAX };
    certificate_cases_as(t, exact_only, 0.01, |m| *m, |m| *m)
}

/// [`certificate_cases`] rounded to f32 (`to32`), the values computed from
/// the f32 entries: within 2% of t/8 of their sizes (the entries'
/// rounding, 2^-25 of 1, is 0.24% of t/8 at t = 1e-4, a few of them
/// more: measured within 1%, not 0.5%), the lane sums within 4% of theirs
/// and below 0.92 (t/8)^2. Every base: t/8 >= 2^-18 is 128 ulps of 1 in f32.
fn certificate_cases32(t: f32) -> Vec<Case<M3f>> {
    certificate_cases_as(f64::from(t), usize::MAX, 0.02, to32, to64)
}

/// The constructions on the first `bases` bases, rounded by `round`, each
/// value (exactly, from the entries as `back` reads them) within `off` t/8
/// of its size and each lane sum within 2 `off` (t/8)^2 of its own and
/// below 0.92 (t/8)^2.
fn certificate_cases_as<M>(
    t: f64,
    bases_used: usize,
    off: f64,
    round: impl Fn(&M3) -> M,
    back: impl Fn(&M) -> M3,
) -> Vec<Case<M>> {
    let unit = t / 8.0;
    let mut cases = Vec::new();
    for (b, base) in bases().iter().enumerate().take(bases_used) {
        for (name, d) in directions() {
            let m = round(&certificate_move(base, d.map(|x| x * unit)));
            let what = format!("t {t:e}, base {b}, {name}");
            let v = values(&back(&m));
            for k in 0..6 {
                assert!(
                    (v[k] / unit - d[k]).abs() < off,
                    "construction: {what}: {} = {:.5} t/8, want {:+.5}",
                    NAMES[k],
                    v[k] / unit,
                    d[k]
                );
            }
            let sums = lane_sums(&v, t);
            for (l, lane) in LANES.iter().enumerate() {
                let want: f64 = lane.iter().map(|&k| d[k] * d[k]).sum();
                assert!(
                    (sums[l] - want).abs() < 2.0 * off && sums[l] < 0.92,
                    "construction: {what}: lane sum {l} {:.5} (t/8)^2, want {want:.3}",
                    sums[l]
                );
            }
            cases.push(Case { m, what });
        }
    }
    cases
}

/// The certificate alone at `level` over `ms`: the checked decomposition's
/// fused first test (the lanes' `certificate` in its range; the scalar
/// level's `check_rotation` accepting test).
fn certified_at<T: BatchReal>(level: SimdLevel, ms: &[[[T; 3]; 3]], t: T) -> bool {
    let mut out = batch::buffer::<T>(ms.len());
    T::decompose_block_checked_at::<Zxy, VectorIntrinsic>(level, ms, &mut out, false, t)
}

/// Every level's certificate accepts every matrix just inside its limit,
/// the whole slice at once (every construction in many lane positions)
/// and each matrix alone (in the first lane, the others padding); and so
/// do the lanes' full accepting test, the batch check and `check_rotation`.
#[test]
fn the_certificate_accepts_values_just_inside_its_limit() {
    for t in CERT_TOLERANCES {
        let cases = certificate_cases(t);
        let ms: Vec<M3> = cases.iter().map(|c| c.m).collect();
        for &level in simd_levels() {
            for c in &cases {
                assert!(
                    certified_at(level, &[c.m], t),
                    "{level:?}: the certificate refused {} (values {:?} t/8)",
                    c.what,
                    values(&c.m).map(|x| x / (t / 8.0))
                );
            }
            assert!(certified_at(level, &ms, t), "{level:?} t {t:e}: the slice");
            assert!(f64::accepted_slice_at(level, &ms, t), "{level:?} {t:e}");
            assert_eq!(batch::check_rotations_at(level, &ms, t), Ok(()));
        }
        for c in &cases {
            assert!(
                <f64 as rotseq::Real>::rotation_accepted(&c.m, t),
                "check_rotation's accepting test refused {}",
                c.what
            );
            assert_eq!(check_rotation(&c.m, t), Ok(()), "{}", c.what);
        }
    }
}

/// `check_rotation` refuses `m` as not orthonormal (finite, not a
/// reflection: the deviation is what is past the tolerance).
fn refused_as_not_orthonormal<T: rotseq::Real>(m: &[[T; 3]; 3], t: T, what: &str) {
    let got = check_rotation(m, t);
    assert!(
        matches!(got, Err(RotationError::NotOrthonormal { .. })),
        "{what}: {got:?}"
    );
}

/// The same constructions scaled until the contract's deviation is 1.1 t:
/// `check_rotation` refuses each, and no level's certificate, lane test or
/// batch check accepts one.
#[test]
fn the_same_constructions_past_the_tolerance_are_refused() {
    for t in CERT_TOLERANCES {
        for (b, base) in bases().iter().enumerate() {
            for (name, d) in directions() {
                let what = format!("t {t:e}, base {b}, {name} scaled to 1.1 t");
                let m = at_deviation(|s| certificate_move(base, d.map(|x| x * s)), t, &what);
                refused_as_not_orthonormal(&m, t, &what);
                for &level in simd_levels() {
                    assert!(!certified_at(level, &[m], t), "{level:?} {what}");
                    assert!(!f64::accepted_slice_at(level, &[m], t), "{level:?} {what}");
                    assert_eq!(
                        batch::check_rotations_at(level, &[m], t).map_err(|r| r.error),
                        check_rotation(&m, t),
                        "{level:?} {what}"
                    );
                }
            }
        }
    }
}

/// Tolerances in f32's certificate range [2^-15, 1/16] where the f32
/// rounding of the constructions stays within 2% of t/8: the default
/// (1e-4) up to the high end.
const CERT_TOLERANCES32: [f32; 4] = [1e-4, 1e-3, 0.01, 0.0625];

/// f32's lanes run the certificate too: every level's fused test accepts
/// every f32 matrix just inside its limit, alone and the whole slice, and
/// so do the lanes' full accepting test, the batch check and
/// `check_rotation`.
#[test]
fn the_f32_certificate_accepts_values_just_inside_its_limit() {
    for t in CERT_TOLERANCES32 {
        let cases = certificate_cases32(t);
        let ms: Vec<M3f> = cases.iter().map(|c| c.m).collect();
        for &level in simd_levels() {
            for c in &cases {
                assert!(
                    certified_at(level, &[c.m], t),
                    "{level:?} f32: the certificate refused {} (values {:?} t/8)",
                    c.what,
                    values(&to64(&c.m)).map(|x| x / (f64::from(t) / 8.0))
                );
            }
            assert!(
                certified_at(level, &ms, t),
                "{level:?} f32 t {t:e}: the slice"
            );
            assert!(f32::accepted_slice_at(level, &ms, t), "{level:?} f32 {t:e}");
            assert_eq!(batch::check_rotations_at(level, &ms, t), Ok(()));
        }
        for c in &cases {
            assert_eq!(check_rotation(&c.m, t), Ok(()), "f32 {}", c.what);
        }
    }
}

/// The f32 constructions scaled until the contract's deviation is 1.1 t
/// (at least 1.09 t once rounded to f32): `check_rotation` refuses each,
/// and no level's certificate, lane test or batch check accepts one.
#[test]
fn the_same_f32_constructions_past_the_tolerance_are_refused() {
    for t in CERT_TOLERANCES32 {
        let tf = f64::from(t);
        for (b, base) in bases().iter().enumerate() {
            for (name, d) in directions() {
                let what = format!("f32 t {t:e}, base {b}, {name} scaled to 1.1 t");
                let m = to32(&at_deviation(
                    |s| certificate_move(base, d.map(|x| x * s)),
                    tf,
                    &what,
                ));
                assert!(deviation(&to64(&m)) > 1.09 * tf, "{what}");
                refused_as_not_orthonormal(&m, t, &what);
                for &level in simd_levels() {
                    assert!(!certified_at(level, &[m], t), "{level:?} {what}");
                    assert!(!f32::accepted_slice_at(level, &[m], t), "{level:?} {what}");
                    assert_eq!(
                        batch::check_rotations_at(level, &[m], t).map_err(|r| r.error),
                        check_rotation(&m, t),
                        "{level:?} {what}"
                    );
                }
            }
        }
    }
}

/// The generic test's constructions for tolerance `t`: each entry of
/// M M^T - I alone at +-`f` t on every base, checked (exactly, from the
/// entries as `round` leaves them) to be within 1.5% of that.
fn generic_cases<T>(
    t: f64,
    f: f64,
    round: impl Fn(&M3) -> T,
    back: impl Fn(&T) -> M3,
) -> Vec<(T, String)> {
    let mut v = Vec::new();
    for (b, base) in bases().iter().enumerate() {
        for k in 0..6 {
            for sign in [1.0, -1.0] {
                let what = format!(
                    "t {t:e}, base {b}, entry {k} of M M^T - I = {:+} t",
                    sign * f
                );
                let m = round(&generic_move(base, k, sign * f * t));
                let dev = deviation(&back(&m));
                assert!(
                    (dev / t - f).abs() < 0.015 * f,
                    "construction: {what}: {:.4} t",
                    dev / t
                );
                v.push((m, what));
            }
        }
    }
    v
}

fn to32(m: &M3) -> M3f {
    m.map(|r| r.map(|x| x as f32))
}

fn to64(m: &M3f) -> M3 {
    m.map(|r| r.map(f64::from))
}

/// The generic lane test at every level against `check_rotation`, for
/// matrices of type `T` (`to` rounds a construction to it, `back` reads it
/// as f64 for the independent deviation): each entry of M M^T - I alone
/// at 0.9 t accepted, alone and in a slice, and by the batch check; the
/// same construction at 1.1 t refused by `check_rotation` and by every
/// level.
fn generic_boundary<T: BatchReal>(t: T, to: fn(&M3) -> [[T; 3]; 3], back: fn(&[[T; 3]; 3]) -> M3) {
    let tf = t.to_f64();
    let cases = generic_cases(tf, 0.9, to, back);
    let ms: Vec<[[T; 3]; 3]> = cases.iter().map(|c| c.0).collect();
    for &level in simd_levels() {
        for (m, what) in &cases {
            assert!(T::generic_slice_at(level, &[*m], t), "{level:?} {what}");
            assert!(T::accepted_slice_at(level, &[*m], t), "{level:?} {what}");
        }
        assert!(T::generic_slice_at(level, &ms, t), "{level:?} {tf:e}");
        assert!(T::accepted_slice_at(level, &ms, t), "{level:?} {tf:e}");
        assert_eq!(batch::check_rotations_at(level, &ms, t), Ok(()));
    }
    for (b, base) in bases().iter().enumerate() {
        for k in 0..6 {
            let what = format!("t {tf:e}, base {b}, entry {k} at 1.1 t");
            let m = to(&at_deviation(|s| generic_move(base, k, s), tf, &what));
            // Rounded to f32: within 0.2% of 1.1 t still.
            assert!(deviation(&back(&m)) > 1.09 * tf, "{what}");
            refused_as_not_orthonormal(&m, t, &what);
            for &level in simd_levels() {
                assert!(!T::generic_slice_at(level, &[m], t), "{level:?} {what}");
                assert!(!T::accepted_slice_at(level, &[m], t), "{level:?} {what}");
            }
        }
    }
}

/// f32's generic lane test (the second test after the certificate, and
/// the only one outside its range [2^-15, 1/16], 1e-5 and 0.1 here).
#[test]
fn f32_lanes_accept_a_deviation_just_inside_the_tolerance() {
    for t in [1e-5f32, 1e-4, 1e-3, 0.01, 0.1] {
        generic_boundary(t, to32, to64);
    }
}

/// f64's generic lane test (the second test after the certificate, and
/// the only one outside its range, 0.1 and 0.5 here).
#[test]
fn f64_generic_lanes_accept_a_deviation_just_inside_the_tolerance() {
    for t in [1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.5] {
        generic_boundary(t, |m| *m, |m| *m);
    }
}

/// The double-double values are the exact ones where those are known by
/// hand, including where plain f64 arithmetic loses them.
#[test]
fn the_exact_values_are_exact() {
    // A signed permutation (r2 = r0 x r1) moved by powers of two: every
    // entry and product exact.
    let t = 1.0 / 1024.0;
    let m = certificate_move(
        &[[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]],
        [0.0, 0.0, 0.0, t, -t / 2.0, t / 4.0],
    );
    assert_eq!(values(&m), [0.0, 0.0, 0.0, t, -t / 2.0, t / 4.0]);
    // Row 0 of diag(1.5, 1, 1): d0 - 1 = 1.25, the largest entry.
    let m = [[1.5, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(values(&m)[0], 1.25);
    assert_eq!(deviation(&m), 1.25);
    // (1 + 2^-30)^2 - 1 = 2^-29 + 2^-60: f64's product rounds the 2^-60
    // away.
    let a = 1.0 + 2f64.powi(-30);
    let m = [[a, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, a]];
    assert_eq!(a * a - 1.0, 2f64.powi(-29));
    assert_eq!(values(&m)[0], 2f64.powi(-29) + 2f64.powi(-60));
    assert_eq!(deviation(&m), 2f64.powi(-29) + 2f64.powi(-60));
    // e6 - e1 e5 with e1 = e5 = 1 + eps and e6 = 1 + 2 eps: -eps^2
    // exactly, 0 in f64.
    let (e, eps) = (1.0 + f64::EPSILON, f64::EPSILON);
    assert_eq!((1.0 + 2.0 * eps) - e * e, 0.0);
    let m = [[0.0, e, 0.0], [0.0, 0.0, e], [1.0 + 2.0 * eps, 0.0, 0.0]];
    assert_eq!(values(&m)[3], -eps * eps);
}
