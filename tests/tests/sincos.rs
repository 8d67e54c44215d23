//! The polynomial sin/cos compose uses (`rotseq::sin_cos`) against libm,
//! on dense grids and on the arguments where a reduction by pi/2 is
//! hardest: the doubles nearest to multiples of pi/2 (the nearest of all
//! below the bound, 2^-60.5 from 29 pi/2, found by an exhaustive search
//! over k < 2^17 in 60-digit arithmetic), zeros, subnormals, the bound
//! itself and the non-finite values.

use rotseq::{SIN_COS_BOUND, sin_cos};
use rotseq_tests::{Rng, ulps32, ulps64};

/// Worst ulp distance from libm's sin and cos over `xs` (f64), with the
/// argument where it occurs.
fn worst64(xs: impl IntoIterator<Item = f64>) -> (u64, f64) {
    let mut w = (0, 0.0);
    for x in xs {
        let (s, c) = sin_cos(x);
        let d = ulps64(s, x.sin()).max(ulps64(c, x.cos()));
        if d > w.0 {
            w = (d, x);
        }
    }
    w
}

/// The neighbours of `x` up to `n` ulps away on each side (for x = 0 the
/// positive side only: stepping the bits of 0 down wraps to NaN).
fn around(x: f64, n: i64) -> impl Iterator<Item = f64> {
    (-n..=n)
        .map(move |i| f64::from_bits((x.to_bits() as i64 + i) as u64))
        .filter(|x| !x.is_nan())
}

#[test]
fn f64_within_one_ulp_of_libm_on_dense_and_random_sets() {
    // Four turns either way on a fine grid, where angles live.
    let n = 400_000;
    let grid = (0..=n).map(|i| (i as f64 / n as f64 * 2.0 - 1.0) * 8.0 * std::f64::consts::PI);
    let (w, at) = worst64(grid);
    assert!(w <= 1, "grid: {w} ulp at {at:e}");
    // Uniform over the whole range, and over a few magnitudes near zero.
    let mut rng = Rng(1);
    let (w, at) = worst64((0..200_000).map(|_| rng.range(-SIN_COS_BOUND, SIN_COS_BOUND)));
    assert!(w <= 1, "uniform: {w} ulp at {at:e}");
    let (w, at) = worst64((0..200_000).map(|i| {
        let r = 10f64.powi(-(i % 20));
        rng.range(-r, r)
    }));
    assert!(w <= 1, "small: {w} ulp at {at:e}");
}

#[test]
fn f64_within_one_ulp_of_libm_next_to_multiples_of_half_pi() {
    // k pi/2 rounded, and 3 ulps either side, for every k below the bound
    // (41,722 multiples).
    let kmax = (SIN_COS_BOUND / std::f64::consts::FRAC_PI_2) as i64;
    let xs = (-kmax..=kmax).flat_map(|k| around(k as f64 * std::f64::consts::FRAC_PI_2, 3));
    let (w, at) = worst64(xs);
    assert!(w <= 1, "{w} ulp at {at:e}");
    // Either side of the kernel's switch between its two reductions
    // (|x - k P1| = 1e-5).
    let xs = (-kmax..=kmax).step_by(7).flat_map(|k| {
        let x0 = k as f64 * std::f64::consts::FRAC_PI_2;
        [0.99e-5, 1e-5, 1.01e-5, -0.99e-5, -1e-5, -1.01e-5].map(|d| x0 + d)
    });
    let (w, at) = worst64(xs);
    assert!(w <= 1, "{w} ulp at {at:e}");
    // The nearest double to 29 pi/2 (2^-60.5 from it) and the next nearest
    // ones below the bound from the same search (k = 14479, 29327, 58285
    // is above the bound and goes to libm).
    for x in [45.553093477052, 22743.560015663308, 46066.74387591393] {
        let (w, at) = worst64(around(x, 8));
        assert!(w <= 1, "{w} ulp at {at:e}");
        let (s, _) = sin_cos(x);
        // The sine there is tiny: a wrong reduction would give it no
        // correct digits at all, so the ulp test above is what matters;
        // this pins that it really is a near-multiple.
        assert!(s.abs() < 1e-15 || (1.0 - s.abs()) < 1e-15, "{x}: {s}");
    }
}

#[test]
fn f64_special_values() {
    // Zeros keep their sign in the sine; cos is exactly 1.
    let (s, c) = sin_cos(0.0f64);
    assert!(s == 0.0 && s.is_sign_positive() && c == 1.0);
    let (s, c) = sin_cos(-0.0f64);
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
    // Subnormals and tiny values: sin x = x, cos x = 1, as libm.
    for x in [5e-324f64, -5e-324, 1e-310, -2.2e-308, 1e-200, -1e-30, 1e-9] {
        let (s, c) = sin_cos(x);
        assert_eq!((s, c), (x.sin(), x.cos()), "{x:e}");
    }
    // Around the bound: the kernel on one side, libm on the other; both
    // within an ulp of libm.
    let (w, at) = worst64(around(SIN_COS_BOUND, 4).chain(around(-SIN_COS_BOUND, 4)));
    assert!(w <= 1, "{w} ulp at {at:e}");
    // Beyond it libm itself: bit for bit.
    for x in [SIN_COS_BOUND * 1.5, 1e6, -1e22, f64::MAX, 91553.86390724055] {
        let (s, c) = sin_cos(x);
        assert_eq!(
            (s.to_bits(), c.to_bits()),
            (x.sin().to_bits(), x.cos().to_bits()),
            "{x:e}"
        );
    }
    // Non-finite angles give NaN, as libm (compose's behaviour before).
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, c) = sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "{x}");
    }
    // Every result is in [-1, 1] (the rounding never overshoots).
    let mut rng = Rng(2);
    for _ in 0..100_000 {
        let (s, c) = sin_cos(rng.range(-100.0, 100.0));
        assert!(s.abs() <= 1.0 && c.abs() <= 1.0);
    }
}

#[test]
fn f32_within_one_ulp_of_the_correctly_rounded_value() {
    // The reference is f64 libm rounded to f32: within half an f32 ulp
    // plus 2^-53 of the exact value, so at most 1 ulp from a result that
    // is itself within about half an ulp; count how often they differ.
    let check = |x: f32| {
        let (s, c) = sin_cos(x);
        let (rs, rc) = (f64::from(x).sin() as f32, f64::from(x).cos() as f32);
        ulps32(s, rs).max(ulps32(c, rc))
    };
    let mut rng = Rng(3);
    let mut off = 0;
    let n = 400_000;
    for i in 0..n {
        let x = if i % 2 == 0 {
            rng.range(-30.0, 30.0) as f32
        } else {
            rng.range(-SIN_COS_BOUND, SIN_COS_BOUND) as f32
        };
        let d = check(x);
        assert!(d <= 1, "{d} ulp at {x:e}");
        off += usize::from(d > 0);
    }
    // Correctly rounded almost always: a half-ulp kernel differs from the
    // rounded reference only near the midpoints between two f32.
    assert!(off < n / 100, "{off} of {n} differ");
    // Near multiples of pi/2 and the special values.
    let kmax = (SIN_COS_BOUND / std::f64::consts::FRAC_PI_2) as i64;
    for k in -kmax..=kmax {
        let x0 = (k as f64 * std::f64::consts::FRAC_PI_2) as f32;
        for i in -2..=2 {
            let x = f32::from_bits((x0.to_bits() as i32 + i) as u32);
            if !x.is_nan() {
                assert!(check(x) <= 1, "{x:e}");
            }
        }
    }
    let (s, c) = sin_cos(-0.0f32);
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
    for x in [1e-45f32, -1e-40, 1e-20] {
        assert_eq!(sin_cos(x), (x.sin(), x.cos()), "{x:e}");
    }
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let (s, c) = sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "{x}");
    }
    assert_eq!(sin_cos(1e9f32), 1e9f32.sin_cos());
}
