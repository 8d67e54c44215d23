//! Batch compose: the lane sin/cos kernel and the slice loops that feed the
//! generated lane compose functions (`BatchSequence::compose_lanes_*`).
//!
//! The lane kernel is the scalar one's method (`sincos.rs`) with FMA at the
//! lanes' precision: k = round(x 2/pi); r = x - k pi/2 with pi/2 as three
//! floats, the first product exact under FMA (x - k P1 is representable)
//! and the second kept exactly as a product error and a two-sum, so r is a
//! double-float pair even next to multiples of pi/2; then the polynomials of
//! `scripts/fit_sincos.py` ("f64" and "f32 lanes") and the quadrant as
//! exact float arithmetic on k (the `Lanes` trait has no integer
//! operations). Angles outside [-SIN_COS_BOUND, SIN_COS_BOUND], NaN and
//! infinities are never given to it: the loop sends a block holding one to
//! the scalar compose (libm there, so NaN in, NaN out, as the scalar path).

use super::lanes::Lanes;
use super::{BatchSequence, LaneForm};
use crate::{Angles, Real, SIN_COS_BOUND};

/// The constants of one precision, as f64 (rounded to the lanes by
/// `Lanes::from_f64`; each is exact in its precision).
struct SinCosConsts {
    /// pi/2 = p1 + p2 + p3, each the rounded remainder of the previous.
    p: [f64; 3],
    /// 1.5 * 2^(mantissa bits): the round-to-integer shift.
    shift: f64,
    /// sin r = r + r^3 S(r^2).
    s: &'static [f64],
    /// cos r = 1 - r^2/2 + r^4 C(r^2).
    c: &'static [f64],
}

/// f64 lanes: pi/2 in three parts for the FMA reduction; the shift and the
/// polynomials are the scalar kernel's own (`sincos.rs`, one fit).
const F64: SinCosConsts = SinCosConsts {
    p: [
        core::f64::consts::FRAC_PI_2,
        6.123233995736766e-17,
        -1.4973849048591698e-33,
    ],
    shift: crate::sincos::SHIFT,
    s: &crate::sincos::S64,
    c: &crate::sincos::C64,
};

const F32: SinCosConsts = SinCosConsts {
    p: [
        1.5707963705062866,
        -4.371138828673793e-08,
        -1.7151245100058819e-15,
    ],
    shift: 12582912.0,
    s: &[
        -0.166666641831398,
        0.008332724682986736,
        -0.00019582831009756774,
    ],
    c: &[
        0.0416666641831398,
        -0.0013888279208913445,
        2.4542870960431173e-05,
    ],
};

/// `c[0] + c[1] z + ...` by Horner with FMA (the chains of the three
/// angles' sines and cosines run side by side, so their length is hidden).
#[inline(always)]
fn poly<L: Lanes>(c: &[f64], z: L) -> L {
    let mut p = L::from_f64(c[c.len() - 1]);
    for &ci in c[..c.len() - 1].iter().rev() {
        p = p.mul_add(z, L::from_f64(ci));
    }
    p
}

/// (sin x, cos x) on lanes, |x| <= [`SIN_COS_BOUND`] in every lane (NaN in,
/// NaN out; no other check).
#[inline(always)]
pub(crate) fn sin_cos_lanes<L: Lanes>(x: L) -> (L, L) {
    let k = if core::mem::size_of::<L::Scalar>() == 8 {
        &F64
    } else {
        &F32
    };
    let shift = L::from_f64(k.shift);
    let n = x.mul_add(L::from_f64(core::f64::consts::FRAC_2_PI), shift) - shift;
    // (No `array::map` on lanes here or below: it is not always inlined,
    // and a lane value crossing a call outside the `#[target_feature]`
    // loop costs a spill and a slow call per step.)
    let (p1, p2, p3) = (
        L::from_f64(k.p[0]),
        L::from_f64(k.p[1]),
        L::from_f64(k.p[2]),
    );
    // x - n p1 is representable (n p1 is within a quarter turn of x and on
    // x's grid), so the FMA gives it exactly.
    let t = (-n).mul_add(p1, x);
    // n p2 as a product and its exact error, t - n p2 as a two-sum.
    let m = n * p2;
    let me = n.mul_add(p2, -m);
    let hi = t - m;
    let bb = hi - t;
    let e = (t - (hi - bb)) + (-m - bb);
    let lo = (e - me) - n * p3;
    let r = hi + lo;
    let rl = lo - (r - hi);
    let z = r * r;
    let half = L::from_f64(0.5);
    let s = (r * z).mul_add(poly(k.s, z), rl * half.mul_add(-z, L::ONE)) + r;
    let hz = half * z;
    let w = L::ONE - hz;
    let c = w + (((L::ONE - w) - hz) + (z * z).mul_add(poly(k.c, z), -(r * rl)));
    // x = +-0: keep the sine's sign, as libm and the scalar kernel.
    let s = L::select(x.abs().gt(L::ZERO), s, x);
    // The quadrant from n, exactly: m4 = n - 4 round(n / 4) in {-2..2};
    // cos(n pi/2) = 1 - |m4|, sin(n pi/2) = m4 where |m4| <= 1, else 0.
    let q = L::from_f64(0.25).mul_add(n, shift) - shift;
    let m4 = L::from_f64(-4.0).mul_add(q, n);
    let a = L::ONE - m4.abs();
    let b = L::select(m4.abs().gt(L::from_f64(1.5)), L::ZERO, m4);
    // sin(r + n pi/2) = sin r a + cos r b; one of a, b is 0, the other
    // +-1, so both are exact. A zero sine keeps its sign where b = 0
    // (-0 * 1 + 0 * 0 would be +0).
    let sin = L::select(b.abs().gt(L::ZERO), c * b, s * a);
    let cos = L::select(b.abs().gt(L::ZERO), -(s * b), c * a);
    (sin, cos)
}

/// Whether every angle of the block is in the lane kernel's range (false
/// for NaN and infinities).
#[inline(always)]
fn in_range<T: Real>(angles: &[[T; 3]]) -> bool {
    let b = T::from_f64(SIN_COS_BOUND);
    // A fold without early exit: the block is contiguous, so this is a few
    // vector compares rather than a branch per angle.
    angles
        .iter()
        .flatten()
        .fold(true, |ok, a| ok & (a.abs() <= b))
}

/// The scalar compose of one block (the fallback for angles the lane kernel
/// does not take, and the loop where there are no lanes).
#[inline]
pub(crate) fn scalar_compose<S: BatchSequence, F: LaneForm, T: Real>(
    angles: &[[T; 3]],
    out: &mut [[[T; 3]; 3]],
) {
    for (a, o) in angles.iter().zip(out) {
        *o = F::default().compose::<S, T>(Angles::from(*a));
    }
}

/// The slice loop on the lanes `$name` (n per step), as `#[target_feature]`
/// functions; blocks with an angle out of range go to the scalar compose,
/// the tail is padded with zeros.
#[cfg(target_arch = "x86_64")]
macro_rules! compose_runs {
    ($feat:literal, $fn:ident, $name:ident, $t:ty, $n:literal) => {
        /// # Safety
        /// The lanes' features must be available; the slices have equal
        /// lengths.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $fn<S: BatchSequence, F: LaneForm>(
            angles: &[[$t; 3]],
            out: &mut [[[$t; 3]; 3]],
        ) {
            use super::x86::$name;
            #[inline(always)]
            fn block<S: BatchSequence, F: LaneForm>(a: &[[$t; 3]; $n], out: &mut [[[$t; 3]; 3]]) {
                if !in_range(a) {
                    return scalar_compose::<S, F, $t>(a, out);
                }
                let mut s = [$name::ZERO; 3];
                let mut c = [$name::ZERO; 3];
                for i in 0..3 {
                    let x = $name::load(&core::array::from_fn(|k| a[k][i]));
                    (s[i], c[i]) = sin_cos_lanes(x);
                }
                let m = F::compose_lanes::<S, $name>(s, c);
                let mut v = [[[0.0; $n]; 3]; 3];
                for r in 0..3 {
                    for j in 0..3 {
                        v[r][j] = m[r][j].store();
                    }
                }
                for (k, o) in out.iter_mut().enumerate() {
                    for r in 0..3 {
                        for j in 0..3 {
                            o[r][j] = v[r][j][k];
                        }
                    }
                }
            }
            let mut blocks = angles.chunks_exact($n);
            let mut outs = out.chunks_exact_mut($n);
            for (a, o) in (&mut blocks).zip(&mut outs) {
                block::<S, F>(a.try_into().expect("chunks_exact"), o);
            }
            let rest = blocks.remainder();
            if !rest.is_empty() {
                let mut pad = [[0.0; 3]; $n];
                pad[..rest.len()].copy_from_slice(rest);
                block::<S, F>(&pad, outs.into_remainder());
            }
        }
    };
}

#[cfg(target_arch = "x86_64")]
compose_runs!("avx2,fma", compose_f64, F64x4, f64, 4);
#[cfg(target_arch = "x86_64")]
compose_runs!("avx2,fma", compose_f32, F32x8, f32, 8);
#[cfg(target_arch = "x86_64")]
compose_runs!("avx512f,avx512dq", compose_f64_512, F64x8, f64, 8);
#[cfg(target_arch = "x86_64")]
compose_runs!("avx512f,avx512dq", compose_f32_512, F32x16, f32, 16);

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    //! The lane kernel against libm, on every lane type this CPU has.
    use super::*;
    use crate::batch::SimdLevel;
    use crate::batch::x86::{F32x8, F32x16, F64x4, F64x8};
    use crate::ulps::{ulps32, ulps64};

    /// Arguments: a grid over 8 turns, the doubles around every k pi/2
    /// below the bound, the nearest one (29 pi/2, 2^-60.5 away), zeros,
    /// subnormals and the bound.
    fn args() -> Vec<f64> {
        let mut v: Vec<f64> = (0..=200_000)
            .map(|i| (f64::from(i) / 100_000.0 - 1.0) * 8.0 * core::f64::consts::PI)
            .collect();
        let kmax = (SIN_COS_BOUND / core::f64::consts::FRAC_PI_2) as i64;
        for k in -kmax..=kmax {
            let x = k as f64 * core::f64::consts::FRAC_PI_2;
            // (Stepping the bits of 0 down wraps to NaN: skipped.)
            for i in -2..=2i64 {
                v.push(f64::from_bits((x.to_bits() as i64 + i) as u64));
            }
        }
        v.retain(|x| !x.is_nan());
        v.extend([45.553093477052, 0.0, -0.0, 5e-324, -1e-310, 1e-200, 1e-9]);
        v.extend([SIN_COS_BOUND, -SIN_COS_BOUND, 1.0, -1.0]);
        v
    }

    /// Runs `f` over `xs` in chunks of `N`, returning (sin, cos) per x.
    fn run<T: Copy + Default, const N: usize>(
        xs: &[T],
        f: impl Fn([T; N]) -> ([T; N], [T; N]),
    ) -> Vec<(T, T)> {
        xs.chunks(N)
            .flat_map(|ch| {
                let mut a = [T::default(); N];
                a[..ch.len()].copy_from_slice(ch);
                let (s, c) = f(a);
                (0..ch.len()).map(move |k| (s[k], c[k]))
            })
            .collect()
    }

    fn check64(got: &[(f64, f64)], xs: &[f64], what: &str) {
        let mut worst = (0, 0.0);
        for (&(s, c), &x) in got.iter().zip(xs) {
            let d = ulps64(s, x.sin()).max(ulps64(c, x.cos()));
            if d > worst.0 {
                worst = (d, x);
            }
            if x == 0.0 {
                assert_eq!(s.to_bits(), x.to_bits(), "{what}: sign of sin({x})");
            }
        }
        assert!(worst.0 <= 1, "{what}: {} ulp at {:e}", worst.0, worst.1);
    }

    fn check32(got: &[(f32, f32)], xs: &[f32], what: &str) {
        let mut worst = (0, 0.0);
        for (&(s, c), &x) in got.iter().zip(xs) {
            let (rs, rc) = (f64::from(x).sin() as f32, f64::from(x).cos() as f32);
            let d = ulps32(s, rs).max(ulps32(c, rc));
            if d > worst.0 {
                worst = (d, x);
            }
        }
        assert!(worst.0 <= 2, "{what}: {} ulp at {:e}", worst.0, worst.1);
    }

    /// (sin, cos) per argument, f64 and f32.
    type Both = (Vec<(f64, f64)>, Vec<(f32, f32)>);

    #[target_feature(enable = "avx2,fma")]
    fn avx2(xs: &[f64], ys: &[f32]) -> Both {
        let d = run::<f64, 4>(xs, |a| {
            let (s, c) = sin_cos_lanes(F64x4::load(&a));
            (s.store(), c.store())
        });
        let f = run::<f32, 8>(ys, |a| {
            let (s, c) = sin_cos_lanes(F32x8::load(&a));
            (s.store(), c.store())
        });
        (d, f)
    }

    #[target_feature(enable = "avx512f,avx512dq")]
    fn avx512(xs: &[f64], ys: &[f32]) -> Both {
        let d = run::<f64, 8>(xs, |a| {
            let (s, c) = sin_cos_lanes(F64x8::load(&a));
            (s.store(), c.store())
        });
        let f = run::<f32, 16>(ys, |a| {
            let (s, c) = sin_cos_lanes(F32x16::load(&a));
            (s.store(), c.store())
        });
        (d, f)
    }

    #[test]
    fn lane_kernel_within_one_ulp_of_libm() {
        let xs = args();
        let ys: Vec<f32> = xs.iter().map(|&x| x as f32).collect();
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: AVX2 + FMA detected.
            let (d, f) = unsafe { avx2(&xs, &ys) };
            check64(&d, &xs, "AVX2 f64");
            check32(&f, &ys, "AVX2 f32");
        } else {
            eprintln!("no AVX2 + FMA: that lane kernel is not tested on this CPU");
        }
        // The CPU's own level: this tests the kernel, not the batch path.
        if crate::batch::detected_simd_level() == SimdLevel::Avx512 {
            // SAFETY: AVX-512 F + DQ detected.
            let (d, f) = unsafe { avx512(&xs, &ys) };
            check64(&d, &xs, "AVX-512 f64");
            check32(&f, &ys, "AVX-512 f32");
        }
    }
}
