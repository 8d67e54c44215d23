//! AVX2 + FMA lanes (4 x f64, 8 x f32), AVX-512 lanes (8 x f64, 16 x f32)
//! and the slice loops that run the generated lane decompositions on them.
//! Everything here is reached only after `is_x86_feature_detected!` said
//! yes (see `super::simd_level`).
//!
//! The lane methods are `#[inline(always)]` without a target feature of
//! their own: they are always inlined into the `#[target_feature(enable =
//! "avx2,fma")]` or `"avx512f,avx512dq"` loops below, where the intrinsics
//! then inline as single instructions. That is what lets one binary carry
//! these paths and the portable one without `-C target-cpu`.

use super::atan::{self, AtanConsts};
use super::checked::{self, Certified, Generic, StepTest};
use super::decompose::LaneDecomposition;
use super::lanes::{Lanes, sealed::Sealed};
use super::{LaneForm, identity};
use crate::angles::lock_word;
use crate::decompose::{finish_lane, is_locked, locked_at};
use crate::{BatchSequence, Decomposition, Lock};
use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic every lane type shares: `+ - * /` lane by lane and
/// negation as a sign-bit flip (what scalar negation does, also for 0 and
/// NaN, unlike 0 - x). Both the AVX2 and the AVX-512 types use it.
macro_rules! lane_arith {
    ($name:ident, $add:ident, $sub:ident, $mul:ident, $div:ident, $xor:ident, $set1:ident) => {
        impl Sealed for $name {}

        impl Add for $name {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                // SAFETY: the type exists only where its instruction set
                // was detected.
                unsafe { $name($add(self.0, o.0)) }
            }
        }
        impl Sub for $name {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($sub(self.0, o.0)) }
            }
        }
        impl Mul for $name {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($mul(self.0, o.0)) }
            }
        }
        impl Div for $name {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($div(self.0, o.0)) }
            }
        }
        impl Neg for $name {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($xor(self.0, $set1(-0.0))) }
            }
        }
    };
}

macro_rules! lanes {
    (
        $name:ident, $vec:ty, $t:ty, $n:literal, $k:expr,
        add $add:ident, sub $sub:ident, mul $mul:ident, div $div:ident,
        sqrt $sqrt:ident, max $max:ident, min $min:ident, fma $fma:ident,
        cmp $cmp:ident, blend $blend:ident, and $and:ident, andnot $andnot:ident,
        or $or:ident, xor $xor:ident, set1 $set1:ident, movemask $movemask:ident
    ) => {
        /// AVX2 lanes. Constructing one is sound only where AVX2 and FMA
        /// were detected; this module is the only place that does.
        #[derive(Clone, Copy)]
        pub struct $name($vec);

        lane_arith!($name, $add, $sub, $mul, $div, $xor, $set1);

        impl Lanes for $name {
            type Scalar = $t;
            type Mask = $vec;
            // SAFETY (both): a SIMD vector is plain bits, as the array.
            const ZERO: Self = $name(unsafe { core::mem::transmute::<[$t; $n], $vec>([0.0; $n]) });
            const ONE: Self = $name(unsafe { core::mem::transmute::<[$t; $n], $vec>([1.0; $n]) });
            #[inline(always)]
            fn splat(x: $t) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($set1(x)) }
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($sqrt(self.0)) }
            }
            #[inline(always)]
            fn abs(self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($andnot($set1(-0.0), self.0)) }
            }
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($max(self.0, o.0)) }
            }
            #[inline(always)]
            fn min(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($min(self.0, o.0)) }
            }
            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                // SAFETY: FMA was detected with AVX2.
                unsafe { $name($fma(self.0, a.0, b.0)) }
            }
            #[inline(always)]
            fn gt(self, o: Self) -> $vec {
                // SAFETY: as for `add`.
                unsafe { $cmp::<_CMP_GT_OQ>(self.0, o.0) }
            }
            #[inline(always)]
            fn le(self, o: Self) -> $vec {
                // SAFETY: as for `add`.
                unsafe { $cmp::<_CMP_LE_OQ>(self.0, o.0) }
            }
            #[inline(always)]
            fn sign_mask(self) -> $vec {
                // blendv reads only the sign bit: the value is its own mask.
                self.0
            }
            #[inline(always)]
            fn mask_xor(a: $vec, b: $vec) -> $vec {
                // SAFETY: as for `add`.
                unsafe { $xor(a, b) }
            }
            #[inline(always)]
            fn mask_and(a: $vec, b: $vec) -> $vec {
                // SAFETY: as for `add`.
                unsafe { $and(a, b) }
            }
            #[inline(always)]
            fn mask_andnot(a: $vec, b: $vec) -> $vec {
                // andnot(x, y) is !x & y.
                // SAFETY: as for `add`.
                unsafe { $andnot(b, a) }
            }
            #[inline(always)]
            fn all(m: $vec) -> bool {
                // SAFETY: as for `add`.
                unsafe { $movemask(m) == (1 << $n) - 1 }
            }
            #[inline(always)]
            fn select(m: $vec, a: Self, b: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($blend(b.0, a.0, m)) }
            }
            #[inline(always)]
            fn with_sign_of(self, y: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($or(self.0, $and(y.0, $set1(-0.0)))) }
            }
            #[inline(always)]
            fn atan2_poly(self, x: Self) -> Self {
                const K: &AtanConsts<$t> = &$k;
                atan::atan2_poly(self, x, K)
            }
        }

        impl $name {
            #[inline(always)]
            pub(super) fn load(v: &[$t; $n]) -> Self {
                // SAFETY: `v` holds exactly one vector; AVX2 as for `add`.
                unsafe { $name(core::mem::transmute::<[$t; $n], $vec>(*v)) }
            }
            #[inline(always)]
            pub(super) fn store(self) -> [$t; $n] {
                // SAFETY: a SIMD vector is plain bits, as the array.
                unsafe { core::mem::transmute::<$vec, [$t; $n]>(self.0) }
            }
        }
    };
}

lanes!(
    F64x4, __m256d, f64, 4, atan::F64,
    add _mm256_add_pd, sub _mm256_sub_pd, mul _mm256_mul_pd, div _mm256_div_pd,
    sqrt _mm256_sqrt_pd, max _mm256_max_pd, min _mm256_min_pd, fma _mm256_fmadd_pd,
    cmp _mm256_cmp_pd, blend _mm256_blendv_pd, and _mm256_and_pd, andnot _mm256_andnot_pd,
    or _mm256_or_pd, xor _mm256_xor_pd, set1 _mm256_set1_pd, movemask _mm256_movemask_pd
);
lanes!(
    F32x8, __m256, f32, 8, atan::F32,
    add _mm256_add_ps, sub _mm256_sub_ps, mul _mm256_mul_ps, div _mm256_div_ps,
    sqrt _mm256_sqrt_ps, max _mm256_max_ps, min _mm256_min_ps, fma _mm256_fmadd_ps,
    cmp _mm256_cmp_ps, blend _mm256_blendv_ps, and _mm256_and_ps, andnot _mm256_andnot_ps,
    or _mm256_or_ps, xor _mm256_xor_ps, set1 _mm256_set1_ps, movemask _mm256_movemask_ps
);

macro_rules! lanes512 {
    (
        $name:ident, $vec:ty, $mask:ty, $t:ty, $n:literal, $k:expr,
        add $add:ident, sub $sub:ident, mul $mul:ident, div $div:ident,
        sqrt $sqrt:ident, max $max:ident, min $min:ident, fma $fma:ident,
        cmp $cmp:ident, blend $blend:ident, and $and:ident, abs $abs:ident,
        or $or:ident, xor $xor:ident, set1 $set1:ident, signs $signs:ident, cast $cast:ident
    ) => {
        /// AVX-512 lanes. Constructing one is sound only where AVX-512 F
        /// and DQ were detected; this module is the only place that does.
        #[derive(Clone, Copy)]
        pub struct $name($vec);

        lane_arith!($name, $add, $sub, $mul, $div, $xor, $set1);

        impl Lanes for $name {
            type Scalar = $t;
            // A k-register mask: one bit per lane.
            type Mask = $mask;
            // SAFETY (both): a SIMD vector is plain bits, as the array.
            const ZERO: Self = $name(unsafe { core::mem::transmute::<[$t; $n], $vec>([0.0; $n]) });
            const ONE: Self = $name(unsafe { core::mem::transmute::<[$t; $n], $vec>([1.0; $n]) });
            #[inline(always)]
            fn splat(x: $t) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($set1(x)) }
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($sqrt(self.0)) }
            }
            #[inline(always)]
            fn abs(self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($abs(self.0)) }
            }
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($max(self.0, o.0)) }
            }
            #[inline(always)]
            fn min(self, o: Self) -> Self {
                // SAFETY: as for `add`.
                unsafe { $name($min(self.0, o.0)) }
            }
            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                // SAFETY: FMA is part of AVX-512 F.
                unsafe { $name($fma(self.0, a.0, b.0)) }
            }
            #[inline(always)]
            fn gt(self, o: Self) -> $mask {
                // SAFETY: as for `add`.
                unsafe { $cmp::<_CMP_GT_OQ>(self.0, o.0) }
            }
            #[inline(always)]
            fn le(self, o: Self) -> $mask {
                // SAFETY: as for `add`.
                unsafe { $cmp::<_CMP_LE_OQ>(self.0, o.0) }
            }
            #[inline(always)]
            fn sign_mask(self) -> $mask {
                // SAFETY: AVX-512 DQ was detected.
                unsafe { $signs($cast(self.0)) }
            }
            #[inline(always)]
            fn mask_xor(a: $mask, b: $mask) -> $mask {
                a ^ b
            }
            #[inline(always)]
            fn mask_and(a: $mask, b: $mask) -> $mask {
                a & b
            }
            #[inline(always)]
            fn mask_andnot(a: $mask, b: $mask) -> $mask {
                a & !b
            }
            #[inline(always)]
            fn all(m: $mask) -> bool {
                m == <$mask>::MAX
            }
            #[inline(always)]
            fn select(m: $mask, a: Self, b: Self) -> Self {
                // mask_blend takes its second vector where the bit is set.
                // SAFETY: as for `add`.
                unsafe { $name($blend(m, b.0, a.0)) }
            }
            #[inline(always)]
            fn with_sign_of(self, y: Self) -> Self {
                // SAFETY: AVX-512 DQ (the float and/or) was detected.
                unsafe { $name($or(self.0, $and(y.0, $set1(-0.0)))) }
            }
            #[inline(always)]
            fn atan2_poly(self, x: Self) -> Self {
                const K: &AtanConsts<$t> = &$k;
                atan::atan2_poly(self, x, K)
            }
        }

        impl $name {
            #[inline(always)]
            pub(super) fn load(v: &[$t; $n]) -> Self {
                // SAFETY: `v` holds exactly one vector.
                unsafe { $name(core::mem::transmute::<[$t; $n], $vec>(*v)) }
            }
            #[inline(always)]
            pub(super) fn store(self) -> [$t; $n] {
                // SAFETY: a SIMD vector is plain bits, as the array.
                unsafe { core::mem::transmute::<$vec, [$t; $n]>(self.0) }
            }
        }
    };
}

lanes512!(
    F64x8, __m512d, __mmask8, f64, 8, atan::F64,
    add _mm512_add_pd, sub _mm512_sub_pd, mul _mm512_mul_pd, div _mm512_div_pd,
    sqrt _mm512_sqrt_pd, max _mm512_max_pd, min _mm512_min_pd, fma _mm512_fmadd_pd,
    cmp _mm512_cmp_pd_mask, blend _mm512_mask_blend_pd, and _mm512_and_pd, abs _mm512_abs_pd,
    or _mm512_or_pd, xor _mm512_xor_pd, set1 _mm512_set1_pd, signs _mm512_movepi64_mask,
    cast _mm512_castpd_si512
);
lanes512!(
    F32x16, __m512, __mmask16, f32, 16, atan::F32,
    add _mm512_add_ps, sub _mm512_sub_ps, mul _mm512_mul_ps, div _mm512_div_ps,
    sqrt _mm512_sqrt_ps, max _mm512_max_ps, min _mm512_min_ps, fma _mm512_fmadd_ps,
    cmp _mm512_cmp_ps_mask, blend _mm512_mask_blend_ps, and _mm512_and_ps, abs _mm512_abs_ps,
    or _mm512_or_ps, xor _mm512_xor_ps, set1 _mm512_set1_ps, signs _mm512_movepi32_mask,
    cast _mm512_castps_si512
);

// Reading a block of matrices as one vector per entry. Element e of
// matrix k is element 9k + e of the block read flat; gathering lane by
// lane costs one shuffle per element (about half the loop's shuffles), so
// instead each vector is built from 128-bit pieces of consecutive entries
// (inserts from memory run on the blend ports) and one in-lane transpose
// step puts each entry in its own vector. Entries a form never reads are
// dead code after inlining, pieces included.

/// Two f64 at `p + i` (`_mm_loadu_pd`, which inlines only into a caller
/// with the lanes' features; so do the helpers below, all always inlined).
///
/// # Safety
/// `p + i` and `p + i + 1` are readable; the lanes' features are present.
#[inline(always)]
unsafe fn piece64(p: *const f64, i: usize) -> __m128d {
    // SAFETY: as the caller promised.
    unsafe { _mm_loadu_pd(p.add(i)) }
}

/// Four f32 at `p + i`.
///
/// # Safety
/// `p + i .. p + i + 4` are readable; the lanes' features are present.
#[inline(always)]
unsafe fn piece32(p: *const f32, i: usize) -> __m128 {
    // SAFETY: as the caller promised.
    unsafe { _mm_loadu_ps(p.add(i)) }
}

/// The entry vectors, row-major, from the pairs starting at entries 0, 2,
/// 4, 6 and 7 (a macro, not a closure: a closure would not inline into the
/// lanes' target features).
macro_rules! entries_by_pair {
    ($p:expr, $w:ident) => {{
        let p = $p;
        [
            [$w(p[0][0]), $w(p[0][1]), $w(p[1][0])],
            [$w(p[1][1]), $w(p[2][0]), $w(p[2][1])],
            [$w(p[3][0]), $w(p[3][1]), $w(p[4][1])],
        ]
    }};
}

/// The entry vectors, row-major, from the quads starting at entries 0, 4
/// and 5.
macro_rules! entries_by_quad {
    ($q:expr, $w:ident) => {{
        let q = $q;
        [
            [$w(q[0][0]), $w(q[0][1]), $w(q[0][2])],
            [$w(q[0][3]), $w(q[1][0]), $w(q[1][1])],
            [$w(q[1][2]), $w(q[1][3]), $w(q[2][3])],
        ]
    }};
}

impl F64x4 {
    /// The vectors of entries s and s + 1 of 4 matrices: `[m0, m2]` and
    /// `[m1, m3]` pieces, unpacked low and high.
    #[inline(always)]
    fn pair(p: *const f64, s: usize) -> [__m256d; 2] {
        // SAFETY: the block holds 36 f64 and 9k + s + 1 < 36 for k < 4,
        // s <= 7; AVX2 as for `add`.
        unsafe {
            let a = _mm256_insertf128_pd::<1>(
                _mm256_castpd128_pd256(piece64(p, s)),
                piece64(p, 18 + s),
            );
            let b = _mm256_insertf128_pd::<1>(
                _mm256_castpd128_pd256(piece64(p, 9 + s)),
                piece64(p, 27 + s),
            );
            [_mm256_unpacklo_pd(a, b), _mm256_unpackhi_pd(a, b)]
        }
    }

    /// Entry vectors of a block of 4 matrices.
    #[inline(always)]
    fn block(ms: &[[[f64; 3]; 3]; 4]) -> [[Self; 3]; 3] {
        let p = ms.as_ptr().cast::<f64>();
        let pairs = [
            Self::pair(p, 0),
            Self::pair(p, 2),
            Self::pair(p, 4),
            Self::pair(p, 6),
            Self::pair(p, 7),
        ];
        entries_by_pair!(pairs, F64x4)
    }
}

impl F64x8 {
    /// `[m(k), m(k + 2), m(k + 4), m(k + 6)]` pieces of entries s, s + 1.
    #[inline(always)]
    fn half(p: *const f64, k: usize, s: usize) -> __m512d {
        // SAFETY: the block holds 72 f64 and 9(k + 6) + s + 1 < 72 for
        // k < 2, s <= 7; AVX-512 F + DQ as for `add`.
        unsafe {
            let v = _mm512_castpd128_pd512(piece64(p, 9 * k + s));
            let v = _mm512_insertf64x2::<1>(v, piece64(p, 9 * (k + 2) + s));
            let v = _mm512_insertf64x2::<2>(v, piece64(p, 9 * (k + 4) + s));
            _mm512_insertf64x2::<3>(v, piece64(p, 9 * (k + 6) + s))
        }
    }

    /// The vectors of entries s and s + 1 of 8 matrices.
    #[inline(always)]
    fn pair(p: *const f64, s: usize) -> [__m512d; 2] {
        let (a, b) = (Self::half(p, 0, s), Self::half(p, 1, s));
        // SAFETY: as for `add`.
        unsafe { [_mm512_unpacklo_pd(a, b), _mm512_unpackhi_pd(a, b)] }
    }

    /// Entry vectors of a block of 8 matrices.
    #[inline(always)]
    fn block(ms: &[[[f64; 3]; 3]; 8]) -> [[Self; 3]; 3] {
        let p = ms.as_ptr().cast::<f64>();
        let pairs = [
            Self::pair(p, 0),
            Self::pair(p, 2),
            Self::pair(p, 4),
            Self::pair(p, 6),
            Self::pair(p, 7),
        ];
        entries_by_pair!(pairs, F64x8)
    }
}

impl F32x8 {
    /// `[m(i), m(i + 4)]` pieces of entries s..s + 4.
    #[inline(always)]
    fn piece2(p: *const f32, i: usize, s: usize) -> __m256 {
        // SAFETY: the block holds 72 f32 and 9(i + 4) + s + 3 < 72 for
        // i < 4, s <= 5; AVX2 as for `add`.
        unsafe {
            _mm256_insertf128_ps::<1>(
                _mm256_castps128_ps256(piece32(p, 9 * i + s)),
                piece32(p, 9 * (i + 4) + s),
            )
        }
    }

    /// The vectors of entries s..s + 4 of 8 matrices: `[m(i), m(i + 4)]`
    /// pieces for i < 4, then a 4 x 4 transpose in each 128-bit lane.
    #[inline(always)]
    fn quad(p: *const f32, s: usize) -> [__m256; 4] {
        // SAFETY: as for `add`.
        unsafe {
            let (v0, v1) = (Self::piece2(p, 0, s), Self::piece2(p, 1, s));
            let (v2, v3) = (Self::piece2(p, 2, s), Self::piece2(p, 3, s));
            let (t0, t1) = (_mm256_unpacklo_ps(v0, v1), _mm256_unpackhi_ps(v0, v1));
            let (t2, t3) = (_mm256_unpacklo_ps(v2, v3), _mm256_unpackhi_ps(v2, v3));
            let (t0, t1, t2, t3) = (
                _mm256_castps_pd(t0),
                _mm256_castps_pd(t1),
                _mm256_castps_pd(t2),
                _mm256_castps_pd(t3),
            );
            [
                _mm256_castpd_ps(_mm256_unpacklo_pd(t0, t2)),
                _mm256_castpd_ps(_mm256_unpackhi_pd(t0, t2)),
                _mm256_castpd_ps(_mm256_unpacklo_pd(t1, t3)),
                _mm256_castpd_ps(_mm256_unpackhi_pd(t1, t3)),
            ]
        }
    }

    /// Entry vectors of a block of 8 matrices.
    #[inline(always)]
    fn block(ms: &[[[f32; 3]; 3]; 8]) -> [[Self; 3]; 3] {
        let p = ms.as_ptr().cast::<f32>();
        let quads = [Self::quad(p, 0), Self::quad(p, 4), Self::quad(p, 5)];
        entries_by_quad!(quads, F32x8)
    }
}

impl F32x16 {
    /// `[m(i), m(i + 4), m(i + 8), m(i + 12)]` pieces of entries s..s + 4.
    #[inline(always)]
    fn piece4(p: *const f32, i: usize, s: usize) -> __m512 {
        // SAFETY: the block holds 144 f32 and 9(i + 12) + s + 3 < 144 for
        // i < 4, s <= 5; AVX-512 F + DQ as for `add`.
        unsafe {
            let v = _mm512_castps128_ps512(piece32(p, 9 * i + s));
            let v = _mm512_insertf32x4::<1>(v, piece32(p, 9 * (i + 4) + s));
            let v = _mm512_insertf32x4::<2>(v, piece32(p, 9 * (i + 8) + s));
            _mm512_insertf32x4::<3>(v, piece32(p, 9 * (i + 12) + s))
        }
    }

    /// The vectors of entries s..s + 4 of 16 matrices: a 4 x 4 transpose in
    /// each 128-bit lane of the pieces.
    #[inline(always)]
    fn quad(p: *const f32, s: usize) -> [__m512; 4] {
        let (v0, v1) = (Self::piece4(p, 0, s), Self::piece4(p, 1, s));
        let (v2, v3) = (Self::piece4(p, 2, s), Self::piece4(p, 3, s));
        // SAFETY: as for `add`.
        unsafe {
            let (t0, t1) = (_mm512_unpacklo_ps(v0, v1), _mm512_unpackhi_ps(v0, v1));
            let (t2, t3) = (_mm512_unpacklo_ps(v2, v3), _mm512_unpackhi_ps(v2, v3));
            let (t0, t1, t2, t3) = (
                _mm512_castps_pd(t0),
                _mm512_castps_pd(t1),
                _mm512_castps_pd(t2),
                _mm512_castps_pd(t3),
            );
            [
                _mm512_castpd_ps(_mm512_unpacklo_pd(t0, t2)),
                _mm512_castpd_ps(_mm512_unpackhi_pd(t0, t2)),
                _mm512_castpd_ps(_mm512_unpacklo_pd(t1, t3)),
                _mm512_castpd_ps(_mm512_unpackhi_pd(t1, t3)),
            ]
        }
    }

    /// Entry vectors of a block of 16 matrices.
    #[inline(always)]
    fn block(ms: &[[[f32; 3]; 3]; 16]) -> [[Self; 3]; 3] {
        let p = ms.as_ptr().cast::<f32>();
        let quads = [Self::quad(p, 0), Self::quad(p, 4), Self::quad(p, 5)];
        entries_by_quad!(quads, F32x16)
    }
}

/// One `Decomposition` per lane of a [`LaneDecomposition`] into `out`
/// (its first `out.len()` lanes), each built by the scalar lock policy
/// ([`finish_lane`]) after the lanes are stored back to scalars: the
/// writer of a tail block (and how every block was written before the
/// record layout was defined).
macro_rules! write_lanes {
    ($d:expr, $out:expr) => {{
        let d = $d;
        let (a1, a2, a3) = (d.a1.store(), d.a2.store(), d.a3.store());
        let (h, mid) = (d.h.store(), d.mid.store());
        for (k, o) in $out.iter_mut().enumerate() {
            *o = finish_lane(a1[k], a2[k], a3[k], h[k], mid[k], d.sine_like, d.combos);
        }
    }};
}

/// The three lock words (the first word of a record's [`Lock`]) of a
/// block, from the values the scalar policy builds: free, locked at the
/// first singular value (`mid` > 0) and locked at the second, for this
/// sequence's `sine_like` and `combos` (constants after inlining).
#[inline(always)]
fn lock_words<T: crate::Real>(d_sine_like: bool, combos: [crate::Combination; 2]) -> [u64; 3] {
    [
        lock_word(&Lock::<T>::Free),
        lock_word(&locked_at(d_sine_like, true, combos, T::ZERO)),
        lock_word(&locked_at(d_sine_like, false, combos, T::ZERO)),
    ]
}

// Writing whole `Decomposition` records from lanes. With the layout
// `Decomposition` defines (`repr(C)`, asserted in `angles.rs`) a record
// is 7 words (f64: 8 bytes, f32: 4): a1, a2, a3, the lock word (tag, at,
// combination, padding as 0), the lock value (a1; for `Free` those bytes
// belong to no field but are written all the same), h, and the Euler
// word (the flag, padding as 0). The lanes are transposed in registers
// into two 4-word pieces per record, [a1, a2, a3, lock word] at word 0
// and [lock word, a1, h, Euler word] at word 3 (the two overlap in the
// lock word, written twice with the same bits), and each piece is one
// store at any alignment: 2 stores per record instead of about 4 scalar
// ones after the lanes were stored back and reloaded. (Putting a block's
// 8 records together as 7 whole 64-byte lines, aligned, streamed when far
// out of cache, was measured slower: it needs 7 more permutes per block.)
// A lane's lock word is selected from the block's three words with the
// scalar policy's comparisons: h > threshold (false for NaN) and mid > 0.

impl F64x4 {
    /// The 4 lanes' decompositions into `out`: whole records from vectors
    /// when `out` is a full block, else one by one (a tail); as
    /// [`F64x8::write`], with a 4 x 4 transpose per piece.
    #[inline(always)]
    fn write(d: &LaneDecomposition<Self>, out: &mut [Decomposition<f64>]) {
        if out.len() != 4 {
            write_lanes!(d, out);
            return;
        }
        let [free_w, first_w, second_w] = lock_words::<f64>(d.sine_like, d.combos);
        let euler_w = u64::from(!d.sine_like);
        let free = d.h.gt(Self::splat(<f64 as crate::Real>::LOCK_THRESHOLD));
        let first = d.mid.gt(Self::ZERO);
        let dst = out.as_mut_ptr().cast::<f64>();
        // Piece r of the result is record r's (a macro, not a closure, as
        // in `F64x8::write`).
        macro_rules! transpose {
            ($v0:expr, $v1:expr, $v2:expr, $v3:expr) => {{
                let (u0, u1) = (_mm256_unpacklo_pd($v0, $v1), _mm256_unpackhi_pd($v0, $v1));
                let (w0, w1) = (_mm256_unpacklo_pd($v2, $v3), _mm256_unpackhi_pd($v2, $v3));
                [
                    _mm256_permute2f128_pd::<0x20>(u0, w0),
                    _mm256_permute2f128_pd::<0x20>(u1, w1),
                    _mm256_permute2f128_pd::<0x31>(u0, w0),
                    _mm256_permute2f128_pd::<0x31>(u1, w1),
                ]
            }};
        }
        // SAFETY: AVX2 was detected (this type exists); `dst` is 4
        // records, 28 words, and every store below is within record r's
        // words 7r..7r + 7. The words written form valid values, as in
        // `F64x8::write`.
        unsafe {
            let (second_v, first_v) = (
                _mm256_castsi256_pd(_mm256_set1_epi64x(second_w as i64)),
                _mm256_castsi256_pd(_mm256_set1_epi64x(first_w as i64)),
            );
            let free_v = _mm256_castsi256_pd(_mm256_set1_epi64x(free_w as i64));
            // blendv takes its second vector where the mask is set.
            let locked = _mm256_blendv_pd(second_v, first_v, first);
            let t = _mm256_blendv_pd(locked, free_v, free);
            let e = _mm256_castsi256_pd(_mm256_set1_epi64x(euler_w as i64));
            let (a1, a2, a3, h) = (d.a1.0, d.a2.0, d.a3.0, d.h.0);
            let x = transpose!(a1, a2, a3, t);
            let y = transpose!(t, a1, h, e);
            for r in 0..4 {
                _mm256_storeu_pd(dst.add(7 * r), x[r]);
                _mm256_storeu_pd(dst.add(7 * r + 3), y[r]);
            }
        }
    }
}

impl F32x8 {
    /// The 8 lanes' decompositions into `out`: whole records from vectors
    /// when `out` is a full block, else one by one (a tail); as
    /// [`F32x16::write`] on two 128-bit lanes.
    #[inline(always)]
    fn write(d: &LaneDecomposition<Self>, out: &mut [Decomposition<f32>]) {
        if out.len() != 8 {
            write_lanes!(d, out);
            return;
        }
        let [free_w, first_w, second_w] = lock_words::<f32>(d.sine_like, d.combos);
        let [free_w, first_w, second_w] = [free_w as i32, first_w as i32, second_w as i32];
        let euler_w = i32::from(!d.sine_like);
        let free = d.h.gt(Self::splat(<f32 as crate::Real>::LOCK_THRESHOLD));
        let first = d.mid.gt(Self::ZERO);
        let dst = out.as_mut_ptr().cast::<f32>();
        // A 4 x 4 transpose in each 128-bit lane: piece j of lane c is
        // record 4c + j.
        macro_rules! transpose {
            ($v0:expr, $v1:expr, $v2:expr, $v3:expr) => {{
                let (t0, t1) = (_mm256_unpacklo_ps($v0, $v1), _mm256_unpackhi_ps($v0, $v1));
                let (t2, t3) = (_mm256_unpacklo_ps($v2, $v3), _mm256_unpackhi_ps($v2, $v3));
                let (t0, t1) = (_mm256_castps_pd(t0), _mm256_castps_pd(t1));
                let (t2, t3) = (_mm256_castps_pd(t2), _mm256_castps_pd(t3));
                [
                    _mm256_castpd_ps(_mm256_unpacklo_pd(t0, t2)),
                    _mm256_castpd_ps(_mm256_unpackhi_pd(t0, t2)),
                    _mm256_castpd_ps(_mm256_unpacklo_pd(t1, t3)),
                    _mm256_castpd_ps(_mm256_unpackhi_pd(t1, t3)),
                ]
            }};
        }
        // SAFETY: as for `F64x4::write`, with 8 records of 7 f32 words.
        unsafe {
            let (second_v, first_v) = (
                _mm256_castsi256_ps(_mm256_set1_epi32(second_w)),
                _mm256_castsi256_ps(_mm256_set1_epi32(first_w)),
            );
            let free_v = _mm256_castsi256_ps(_mm256_set1_epi32(free_w));
            let locked = _mm256_blendv_ps(second_v, first_v, first);
            let t = _mm256_blendv_ps(locked, free_v, free);
            let e = _mm256_castsi256_ps(_mm256_set1_epi32(euler_w));
            let (a1, a2, a3, h) = (d.a1.0, d.a2.0, d.a3.0, d.h.0);
            let x = transpose!(a1, a2, a3, t);
            let y = transpose!(t, a1, h, e);
            for j in 0..4 {
                let (r0, r1) = (j, 4 + j);
                _mm_storeu_ps(dst.add(7 * r0), _mm256_castps256_ps128(x[j]));
                _mm_storeu_ps(dst.add(7 * r0 + 3), _mm256_castps256_ps128(y[j]));
                _mm_storeu_ps(dst.add(7 * r1), _mm256_extractf128_ps::<1>(x[j]));
                _mm_storeu_ps(dst.add(7 * r1 + 3), _mm256_extractf128_ps::<1>(y[j]));
            }
        }
    }
}

impl F64x8 {
    /// The 8 lanes' decompositions into `out`: whole records from vectors
    /// when `out` is a full block, else one by one (a tail).
    #[inline(always)]
    fn write(d: &LaneDecomposition<Self>, out: &mut [Decomposition<f64>]) {
        if out.len() != 8 {
            write_lanes!(d, out);
            return;
        }
        let [free_w, first_w, second_w] = lock_words::<f64>(d.sine_like, d.combos);
        let euler_w = u64::from(!d.sine_like);
        let free = d.h.gt(Self::splat(<f64 as crate::Real>::LOCK_THRESHOLD));
        let first = d.mid.gt(Self::ZERO);
        let dst = out.as_mut_ptr().cast::<f64>();
        // No closures here: a closure does not inherit the caller's target
        // features, so intrinsics in it would be calls, not instructions.
        macro_rules! idx {
            ($($i:literal),*) => {
                _mm512_loadu_si512([$($i as i64),*].as_ptr().cast())
            };
        }
        // SAFETY: AVX-512 F was detected (this type exists); `dst` is 8
        // records, 56 words, and every store below is within record r's
        // words 7r..7r + 7. The words written form valid values: the lock
        // word of a real `Lock`, a `bool` of 0 or 1, floats.
        unsafe {
            let locked = _mm512_mask_blend_epi64(
                first,
                _mm512_set1_epi64(second_w as i64),
                _mm512_set1_epi64(first_w as i64),
            );
            let t = _mm512_mask_blend_epi64(free, locked, _mm512_set1_epi64(free_w as i64));
            let t = _mm512_castsi512_pd(t);
            let e = _mm512_castsi512_pd(_mm512_set1_epi64(euler_w as i64));
            let (a1, a2, a3, h) = (d.a1.0, d.a2.0, d.a3.0, d.h.0);
            // [a1, a2, a3, t]: pairs of even and odd lanes, then 128-bit
            // halves put together. In a two-source permute index i < 8 is
            // lane i of the first source, 8 + i lane i of the second.
            let (u0, u1) = (_mm512_unpacklo_pd(a1, a2), _mm512_unpackhi_pd(a1, a2));
            let (v0, v1) = (_mm512_unpacklo_pd(a3, t), _mm512_unpackhi_pd(a3, t));
            let lo = idx!(0, 1, 8, 9, 2, 3, 10, 11);
            let hi = idx!(4, 5, 12, 13, 6, 7, 14, 15);
            // [t, a1, h, e]: (t, a1) pairs, h from its lane, e blended in.
            let (p0, p1) = (_mm512_unpacklo_pd(t, a1), _mm512_unpackhi_pd(t, a1));
            // Records (r, r + 2) in the low and high halves, for r = 0, 4,
            // 1, 5.
            let x = [
                _mm512_permutex2var_pd(u0, lo, v0),
                _mm512_permutex2var_pd(u0, hi, v0),
                _mm512_permutex2var_pd(u1, lo, v1),
                _mm512_permutex2var_pd(u1, hi, v1),
            ];
            let y = [
                _mm512_permutex2var_pd(p0, idx!(0, 1, 8, 0, 2, 3, 10, 0), h),
                _mm512_permutex2var_pd(p0, idx!(4, 5, 12, 0, 6, 7, 14, 0), h),
                _mm512_permutex2var_pd(p1, idx!(0, 1, 9, 0, 2, 3, 11, 0), h),
                _mm512_permutex2var_pd(p1, idx!(4, 5, 13, 0, 6, 7, 15, 0), h),
            ];
            // Two 32-byte stores a record, the second at word 3: the two
            // overlap in t, written twice with the same bits.
            for (i, r) in [0, 4, 1, 5].into_iter().enumerate() {
                let (x, y) = (x[i], _mm512_mask_blend_pd(0x88, y[i], e));
                let (p, q) = (dst.add(7 * r), dst.add(7 * (r + 2)));
                _mm256_storeu_pd(p, _mm512_castpd512_pd256(x));
                _mm256_storeu_pd(p.add(3), _mm512_castpd512_pd256(y));
                _mm256_storeu_pd(q, _mm512_extractf64x4_pd::<1>(x));
                _mm256_storeu_pd(q.add(3), _mm512_extractf64x4_pd::<1>(y));
            }
        }
    }
}

impl F32x16 {
    /// The 16 lanes' decompositions into `out`: whole records from vectors
    /// when `out` is a full block, else one by one (a tail).
    #[inline(always)]
    fn write(d: &LaneDecomposition<Self>, out: &mut [Decomposition<f32>]) {
        if out.len() != 16 {
            write_lanes!(d, out);
            return;
        }
        // The f32 lock word is 4 bytes (asserted: nothing above them).
        let [free_w, first_w, second_w] = lock_words::<f32>(d.sine_like, d.combos);
        let [free_w, first_w, second_w] = [free_w as i32, first_w as i32, second_w as i32];
        let euler_w = i32::from(!d.sine_like);
        let free = d.h.gt(Self::splat(<f32 as crate::Real>::LOCK_THRESHOLD));
        let first = d.mid.gt(Self::ZERO);
        let dst = out.as_mut_ptr().cast::<f32>();
        // A 4 x 4 transpose in each 128-bit lane: piece j of 128-bit lane
        // c is then record 4c + j (a macro, as in `F64x8::write`).
        macro_rules! transpose {
            ($v0:expr, $v1:expr, $v2:expr, $v3:expr) => {{
                let (t0, t1) = (_mm512_unpacklo_ps($v0, $v1), _mm512_unpackhi_ps($v0, $v1));
                let (t2, t3) = (_mm512_unpacklo_ps($v2, $v3), _mm512_unpackhi_ps($v2, $v3));
                let (t0, t1) = (_mm512_castps_pd(t0), _mm512_castps_pd(t1));
                let (t2, t3) = (_mm512_castps_pd(t2), _mm512_castps_pd(t3));
                [
                    _mm512_castpd_ps(_mm512_unpacklo_pd(t0, t2)),
                    _mm512_castpd_ps(_mm512_unpackhi_pd(t0, t2)),
                    _mm512_castpd_ps(_mm512_unpacklo_pd(t1, t3)),
                    _mm512_castpd_ps(_mm512_unpackhi_pd(t1, t3)),
                ]
            }};
        }
        // SAFETY: as for `F64x8::write`, with 16 records of 7 f32 words.
        unsafe {
            let locked = _mm512_mask_blend_epi32(
                first,
                _mm512_set1_epi32(second_w),
                _mm512_set1_epi32(first_w),
            );
            let t = _mm512_mask_blend_epi32(free, locked, _mm512_set1_epi32(free_w));
            let t = _mm512_castsi512_ps(t);
            let e = _mm512_castsi512_ps(_mm512_set1_epi32(euler_w));
            let (a1, a2, a3, h) = (d.a1.0, d.a2.0, d.a3.0, d.h.0);
            let x = transpose!(a1, a2, a3, t);
            let y = transpose!(t, a1, h, e);
            for j in 0..4 {
                let (x, y) = (x[j], y[j]);
                let (r0, r1, r2, r3) = (j, 4 + j, 8 + j, 12 + j);
                _mm_storeu_ps(dst.add(7 * r0), _mm512_castps512_ps128(x));
                _mm_storeu_ps(dst.add(7 * r0 + 3), _mm512_castps512_ps128(y));
                _mm_storeu_ps(dst.add(7 * r1), _mm512_extractf32x4_ps::<1>(x));
                _mm_storeu_ps(dst.add(7 * r1 + 3), _mm512_extractf32x4_ps::<1>(y));
                _mm_storeu_ps(dst.add(7 * r2), _mm512_extractf32x4_ps::<2>(x));
                _mm_storeu_ps(dst.add(7 * r2 + 3), _mm512_extractf32x4_ps::<2>(y));
                _mm_storeu_ps(dst.add(7 * r3), _mm512_extractf32x4_ps::<3>(x));
                _mm_storeu_ps(dst.add(7 * r3 + 3), _mm512_extractf32x4_ps::<3>(y));
            }
        }
    }
}

/// How many blocks ahead the loops for batches far larger than the caches
/// prefetch their input: 4 (2.3 KB) measured best on the streaming angles
/// loop (`profile big_batch`: angles over its floor 1.02-1.06; 2 blocks
/// 1.12-1.18, 8 blocks 1.12-1.14, 16 blocks 1.24-1.27, none 1.13-1.46).
const PREFETCH: usize = 4;

/// Prefetches the block [`PREFETCH`] blocks after `ms` (a hint: past the
/// end of the input it is dropped, never a fault).
#[inline(always)]
fn prefetch_ahead<B>(ms: &B) {
    let ahead = (ms as *const B).wrapping_add(PREFETCH).cast::<i8>();
    for line in 0..core::mem::size_of::<B>() / 64 {
        // SAFETY: SSE is part of x86_64; a prefetch reads nothing.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(ahead.wrapping_add(64 * line)) };
    }
}

/// Prefetches the output lines [`PREFETCH_OUT`] blocks after `o` (a
/// hint: past the end it is dropped, never a fault), so that the lines a
/// block's record stores write are in L1 by then. On the AVX-512 f64
/// loop only, where it was measured (`profile interleave_batch`, two
/// runs each): ZXY 7.05-7.07 -> 6.85-6.87 ns, the other sequences within
/// +-0.07; 2 or 8 blocks ahead the same, the current block's lines (0
/// ahead) no gain; f32 no change.
#[inline(always)]
fn prefetch_out_ahead<D>(o: &[D]) {
    let bytes = core::mem::size_of_val(o);
    let ahead = o.as_ptr().cast::<i8>().wrapping_add(PREFETCH_OUT * bytes);
    for line in 0..bytes.div_ceil(64) {
        // SAFETY: SSE is part of x86_64; a prefetch reads nothing.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(ahead.wrapping_add(64 * line)) };
    }
}

/// How many blocks ahead [`prefetch_out_ahead`] reaches.
const PREFETCH_OUT: usize = 4;

macro_rules! runs {
    (
        $feat:literal, $decompose:ident, $angles:ident, $atan2_slice:ident,
        $name:ident, $t:ty, $n:literal, prefetch_out $prefetch_out:literal
    ) => {
        /// The slice loop on these lanes: transposes each block of matrices
        /// into one vector per entry (entries the formulas never read are
        /// dead code after inlining), runs the generated lane function and
        /// writes one `Decomposition` per matrix (`write`: whole records
        /// from vectors; the tail, padded with identity matrices, one by
        /// one through the scalar lock policy).
        ///
        /// With `far` (a batch far larger than the caches) each block also
        /// prefetches the input [`PREFETCH`] blocks ahead; with
        /// `prefetch_out` (AVX-512 f64), always the output
        /// [`PREFETCH_OUT`] blocks ahead.
        ///
        /// `test` is folded over the same entry vectors, one step per
        /// block, and returned (the checked batch's accepting test, fused:
        /// the entries are loaded and transposed once for both; the
        /// padded tail's identity matrices pass every test with a
        /// tolerance >= 0). With [`checked::Unchecked`] it compiles out, so
        /// `decompose_batch` runs the loop it always ran.
        ///
        /// # Safety
        /// The lanes' features must be available; `input` and `out` have
        /// equal lengths.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $decompose<S: BatchSequence, F: LaneForm, C: StepTest<$name>>(
            input: &[[[$t; 3]; 3]],
            out: &mut [Decomposition<$t>],
            far: bool,
            test: C,
        ) -> C {
            #[inline(always)]
            fn block<S: BatchSequence, F: LaneForm, C: StepTest<$name>>(
                ms: &[[[$t; 3]; 3]; $n],
                out: &mut [Decomposition<$t>],
                test: C,
            ) -> C {
                let m = $name::block(ms);
                let test = test.step(&m);
                let d: LaneDecomposition<$name> = F::lanes::<S, $name>(&m);
                $name::write(&d, out);
                test
            }
            let mut test = test;
            let mut blocks = input.chunks_exact($n);
            let mut outs = out.chunks_exact_mut($n);
            for (ms, o) in (&mut blocks).zip(&mut outs) {
                let ms: &[[[$t; 3]; 3]; $n] = ms.try_into().expect("chunks_exact");
                if far {
                    prefetch_ahead(ms);
                }
                if $prefetch_out {
                    prefetch_out_ahead(o);
                }
                test = block::<S, F, C>(ms, o, test);
            }
            let rest = blocks.remainder();
            if !rest.is_empty() {
                let mut pad = [identity::<$t>(); $n];
                pad[..rest.len()].copy_from_slice(rest);
                test = block::<S, F, C>(&pad, outs.into_remainder(), test);
            }
            test
        }

        /// The angles-only slice loop: the same blocks, the three angle
        /// lanes written as one `[a1, a2, a3]` per matrix and the lock
        /// decision (the same [`is_locked`] on the same h as every other
        /// path) as one bool, with no `Decomposition` built.
        ///
        /// # Safety
        /// The lanes' features must be available; the three slices have
        /// equal lengths.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $angles<S: BatchSequence, F: LaneForm>(
            input: &[[[$t; 3]; 3]],
            angles: &mut [[$t; 3]],
            locked: &mut [bool],
        ) {
            #[inline(always)]
            fn block<S: BatchSequence, F: LaneForm>(
                ms: &[[[$t; 3]; 3]; $n],
                angles: &mut [[$t; 3]],
                locked: &mut [bool],
            ) {
                let m = $name::block(ms);
                let d: LaneDecomposition<$name> = F::lanes::<S, $name>(&m);
                let (a1, a2, a3, h) = (d.a1.store(), d.a2.store(), d.a3.store(), d.h.store());
                for (k, (a, l)) in angles.iter_mut().zip(locked.iter_mut()).enumerate() {
                    *a = [a1[k], a2[k], a3[k]];
                    *l = is_locked(h[k]);
                }
            }
            let mut blocks = input.chunks_exact($n);
            let mut outs = angles.chunks_exact_mut($n);
            let mut locks = locked.chunks_exact_mut($n);
            for ((ms, a), l) in (&mut blocks).zip(&mut outs).zip(&mut locks) {
                let ms: &[[[$t; 3]; 3]; $n] = ms.try_into().expect("chunks_exact");
                block::<S, F>(ms, a, l);
            }
            let rest = blocks.remainder();
            if !rest.is_empty() {
                let mut pad = [identity::<$t>(); $n];
                pad[..rest.len()].copy_from_slice(rest);
                block::<S, F>(&pad, outs.into_remainder(), locks.into_remainder());
            }
        }

        /// The kernel over slices on these lanes (what the public
        /// `batch::atan2` runs here), the tail padded with (0, 1); not
        /// range-mapped, so -pi stays -pi as in libm.
        ///
        /// # Safety
        /// The lanes' features must be available; the slices have equal
        /// lengths.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $atan2_slice(y: &[$t], x: &[$t], out: &mut [$t]) {
            let mut ys = y.chunks_exact($n);
            let mut xs = x.chunks_exact($n);
            let mut os = out.chunks_exact_mut($n);
            for ((y, x), o) in (&mut ys).zip(&mut xs).zip(&mut os) {
                let yv = $name::load(y.try_into().expect("chunks_exact"));
                let xv = $name::load(x.try_into().expect("chunks_exact"));
                o.copy_from_slice(&yv.atan2_poly(xv).store());
            }
            let (yr, xr) = (ys.remainder(), xs.remainder());
            if !yr.is_empty() {
                let (mut yp, mut xp) = ([0.0; $n], [1.0; $n]);
                yp[..yr.len()].copy_from_slice(yr);
                xp[..xr.len()].copy_from_slice(xr);
                let r = $name::load(&yp).atan2_poly($name::load(&xp)).store();
                let o = os.into_remainder();
                let len = o.len();
                o.copy_from_slice(&r[..len]);
            }
        }
    };
}

runs!(
    "avx2,fma",
    decompose_f64,
    angles_f64,
    atan2_slice_f64,
    F64x4,
    f64,
    4,
    prefetch_out false
);
runs!(
    "avx2,fma",
    decompose_f32,
    angles_f32,
    atan2_slice_f32,
    F32x8,
    f32,
    8,
    prefetch_out false
);
runs!(
    "avx512f,avx512dq",
    decompose_f64_512,
    angles_f64_512,
    atan2_slice_f64_512,
    F64x8,
    f64,
    8,
    prefetch_out true
);
runs!(
    "avx512f,avx512dq",
    decompose_f32_512,
    angles_f32_512,
    atan2_slice_f32_512,
    F32x16,
    f32,
    16,
    prefetch_out false
);

// Streaming (non-temporal) stores for the angles layout, on AVX-512 and on
// AVX2, for batches far larger than the caches: a normal store first
// reads the output's cache line for ownership (24 bytes more read per f64
// matrix, on top of the 72 read and 24 written); a streaming store writes
// whole lines without reading them. Whole lines need the angle vectors
// interleaved into `[a1, a2, a3]` order in registers and a 64-byte
// aligned destination: 64 / size_of::<T>() matrices (8 f64 or 16 f32;
// one AVX-512 block, two AVX2 blocks) are exactly three lines, so once
// the first streamed group is aligned all are. The interleave and the
// stores are each lane type's `stream3`; the loop around them is one
// macro, `streams!`.

/// The permute tables that interleave three vectors of `N` lanes (a1, a2,
/// a3) into the three vectors of `[a1, a2, a3]` per lane: for output
/// vector j, first a1 and a2 into place (`[2j]`, a3's slots don't care),
/// then a3 over that (`[2j + 1]`). In a two-source permute, index i < N
/// takes lane i of the first source, N + i lane i of the second.
const fn interleave3<const N: usize>() -> [[u32; N]; 6] {
    let mut t = [[0u32; N]; 6];
    let mut j = 0;
    while j < 3 {
        let mut i = 0;
        while i < N {
            let p = N * j + i;
            let (m, c) = ((p / 3) as u32, p % 3);
            let n = N as u32;
            t[2 * j][i] = match c {
                0 => m,
                1 => n + m,
                _ => 0,
            };
            t[2 * j + 1][i] = if c == 2 { n + m } else { i as u32 };
            i += 1;
        }
        j += 1;
    }
    t
}

/// [`interleave3`] for 8 f64 lanes, widened to the 64-bit indices
/// `_mm512_permutex2var_pd` reads.
const IDX_F64: [[u64; 8]; 6] = {
    let t = interleave3::<8>();
    let mut w = [[0u64; 8]; 6];
    let mut j = 0;
    while j < 6 {
        let mut i = 0;
        while i < 8 {
            w[j][i] = t[j][i] as u64;
            i += 1;
        }
        j += 1;
    }
    w
};

/// [`interleave3`] for 16 f32 lanes.
const IDX_F32: [[u32; 16]; 6] = interleave3::<16>();

impl F64x8 {
    /// Streams `[a1, a2, a3]` of the block's 8 lanes (the whole group:
    /// `b` is 0 and nothing is held) to the three 64-byte lines at `dst`:
    /// two two-source permutes per line.
    ///
    /// # Safety
    /// `dst` is 64-byte aligned and 24 f64 are writable there; AVX-512 F.
    #[inline(always)]
    unsafe fn stream3(_b: usize, a: [Self; 3], _held: &mut Self, dst: *mut f64) {
        // SAFETY: as the caller promised; the tables are 64 bytes each.
        unsafe {
            for j in 0..3 {
                let i0 = _mm512_loadu_si512(IDX_F64[2 * j].as_ptr().cast());
                let i1 = _mm512_loadu_si512(IDX_F64[2 * j + 1].as_ptr().cast());
                let t = _mm512_permutex2var_pd(a[0].0, i0, a[1].0);
                _mm512_stream_pd(dst.add(8 * j), _mm512_permutex2var_pd(t, i1, a[2].0));
            }
        }
    }
}

impl F32x16 {
    /// Streams `[a1, a2, a3]` of the block's 16 lanes (the whole group, as
    /// for [`F64x8::stream3`]) to the three 64-byte lines at `dst`: two
    /// two-source permutes per line.
    ///
    /// # Safety
    /// `dst` is 64-byte aligned and 48 f32 are writable there; AVX-512 F.
    #[inline(always)]
    unsafe fn stream3(_b: usize, a: [Self; 3], _held: &mut Self, dst: *mut f32) {
        // SAFETY: as the caller promised; the tables are 64 bytes each.
        unsafe {
            for j in 0..3 {
                let i0 = _mm512_loadu_si512(IDX_F32[2 * j].as_ptr().cast());
                let i1 = _mm512_loadu_si512(IDX_F32[2 * j + 1].as_ptr().cast());
                let t = _mm512_permutex2var_ps(a[0].0, i0, a[1].0);
                _mm512_stream_ps(dst.add(16 * j), _mm512_permutex2var_ps(t, i1, a[2].0));
            }
        }
    }
}

/// The six 32-byte streaming stores of a group of two AVX2 blocks (`v`:
/// block `b`'s three interleaved vectors, `held` the one carried from
/// block 0 to block 1, `w` lanes a vector), so that each 64-byte line is
/// written by two stores in a row: block 0 writes line 0 and holds the
/// first half of line 1; block 1 writes that, its own second half, and
/// line 2. Streaming block 0's half line at once would leave the line
/// part written for a block of work; holding all three vectors spills
/// them (callgrind, ZXY, 65,536 f64 matrices: streamed minus normal loop
/// 5.5 instructions a matrix that way, 1.2 this way; f32 2.8 and 0.6).
/// A macro, as in `F64x8::write`.
macro_rules! stream_pairs {
    ($store:ident, $b:expr, $v:expr, $held:expr, $dst:expr, $w:literal) => {{
        let (v, dst) = ($v, $dst);
        if $b == 0 {
            $store(dst, v[0]);
            $store(dst.add($w), v[1]);
            $held.0 = v[2];
        } else {
            $store(dst.add(2 * $w), $held.0);
            $store(dst.add(3 * $w), v[0]);
            $store(dst.add(4 * $w), v[1]);
            $store(dst.add(5 * $w), v[2]);
        }
    }};
}

impl F64x4 {
    /// Streams `[a1, a2, a3]` of block `b` (0 or 1) of a group's two
    /// blocks of 4 lanes into the group's three 64-byte lines at `dst`
    /// (see [`stream_pairs`]). With x, y, z = a1, a2, a3: the 128-bit
    /// pairs [x0 y0 | x2 y2], [z0 x1 | z2 x3] and [y1 z1 | y3 z3] (an
    /// unpack, a blend, an unpack), then each output vector from two of
    /// them (two 128-bit permutes and a blend): 6 instructions, 4 of them
    /// shuffles.
    ///
    /// # Safety
    /// `dst` is 64-byte aligned and 24 f64 are writable there; AVX2.
    #[inline(always)]
    unsafe fn stream3(b: usize, [x, y, z]: [Self; 3], held: &mut Self, dst: *mut f64) {
        // SAFETY: as the caller promised.
        unsafe {
            let xy = _mm256_unpacklo_pd(x.0, y.0);
            // blend takes its second vector where the bit is set.
            let zx = _mm256_blend_pd::<0b1010>(z.0, x.0);
            let yz = _mm256_unpackhi_pd(y.0, z.0);
            // [x0 y0 z0 x1], [y1 z1 x2 y2], [z2 x3 y3 z3].
            let v = [
                _mm256_permute2f128_pd::<0x20>(xy, zx),
                _mm256_blend_pd::<0b0011>(xy, yz),
                _mm256_permute2f128_pd::<0x31>(zx, yz),
            ];
            stream_pairs!(_mm256_stream_pd, b, v, held, dst, 4);
        }
    }
}

impl F32x8 {
    /// Streams `[a1, a2, a3]` of block `b` (0 or 1) of a group's two
    /// blocks of 8 lanes into the group's three 64-byte lines at `dst`
    /// (see [`stream_pairs`]). With x, y, z = a1, a2, a3, in each 128-bit
    /// lane: x, y and z permuted to
    /// [x0 x3 x2 x1], [y1 y0 y3 y2] and [z2 z1 z0 z3] put every value in
    /// the slot it has in one of [x0 y0 z0 x1], [y1 z1 x2 y2] and [z2 x3
    /// y3 z3], so two blends make each; then the 128-bit halves are put
    /// together (two 128-bit permutes and a blend): 12 instructions, 5 of
    /// them shuffles, the rest blends.
    ///
    /// # Safety
    /// `dst` is 64-byte aligned and 48 f32 are writable there; AVX2.
    #[inline(always)]
    unsafe fn stream3(b: usize, [x, y, z]: [Self; 3], held: &mut Self, dst: *mut f32) {
        // SAFETY: as the caller promised.
        unsafe {
            // Lane i of `permute_ps::<imm>` is lane (imm >> 2i) & 3.
            let px = _mm256_permute_ps::<0x6C>(x.0);
            let py = _mm256_permute_ps::<0xB1>(y.0);
            let pz = _mm256_permute_ps::<0xC6>(z.0);
            // [x0 y0 z0 x1 | x4 y4 z4 x5], [y1 z1 x2 y2 | y5 z5 x6 y6],
            // [z2 x3 y3 z3 | z6 x7 y7 z7].
            let q0 = _mm256_blend_ps::<0x44>(_mm256_blend_ps::<0x22>(px, py), pz);
            let q1 = _mm256_blend_ps::<0x22>(_mm256_blend_ps::<0x99>(px, py), pz);
            let q2 = _mm256_blend_ps::<0x99>(_mm256_blend_ps::<0x44>(px, py), pz);
            let v = [
                _mm256_permute2f128_ps::<0x20>(q0, q1),
                _mm256_blend_ps::<0x0F>(q0, q2),
                _mm256_permute2f128_ps::<0x31>(q1, q2),
            ];
            stream_pairs!(_mm256_stream_ps, b, v, held, dst, 8);
        }
    }
}

macro_rules! streams {
    (
        $feat:literal, $angles_stream:ident, $angles:ident,
        $name:ident, $t:ty, $n:literal, blocks $blocks:literal
    ) => {
        /// The angles-only slice loop with streaming stores (see above):
        /// the leading matrices up to the first 64-byte boundary of
        /// `angles` and the tail go through the normal loop, the groups of
        /// `blocks` lane blocks (three output lines) in between are
        /// streamed. The same lane code on the same blocks' values, so the
        /// results are bit for bit those of the normal loop (a block's
        /// lanes do not depend on each other).
        ///
        /// # Safety
        /// The lanes' features must be available; the three slices have
        /// equal lengths.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $angles_stream<S: BatchSequence, F: LaneForm>(
            input: &[[[$t; 3]; 3]],
            angles: &mut [[$t; 3]],
            locked: &mut [bool],
        ) {
            // Matrices per three 64-byte lines of angles.
            const GROUP: usize = $n * $blocks;
            const _: () = assert!(GROUP * core::mem::size_of::<[$t; 3]>() == 3 * 64);
            // 3 * size_of::<$t>() * k mod 64 reaches every multiple of
            // align_of::<$t>() for k < GROUP, so some k < GROUP aligns.
            let addr = angles.as_ptr() as usize;
            let peel = (0..GROUP)
                .find(|k| (addr + k * core::mem::size_of::<[$t; 3]>()) % 64 == 0)
                .unwrap_or(0)
                .min(input.len());
            let (head_in, input) = input.split_at(peel);
            let (head_a, angles) = angles.split_at_mut(peel);
            let (head_l, locked) = locked.split_at_mut(peel);
            // SAFETY: the features as promised; equal lengths.
            unsafe { $angles::<S, F>(head_in, head_a, head_l) };
            let mut groups = input.chunks_exact(GROUP);
            let mut outs = angles.chunks_exact_mut(GROUP);
            let mut locks = locked.chunks_exact_mut(GROUP);
            for ((ms, a), l) in (&mut groups).zip(&mut outs).zip(&mut locks) {
                let ms: &[[[$t; 3]; 3]; GROUP] = ms.try_into().expect("chunks_exact");
                prefetch_ahead(ms);
                // The vector carried from block 0 to block 1 (AVX2).
                let mut held = $name::ZERO;
                let dst = a.as_mut_ptr().cast::<$t>();
                let blocks = ms.chunks_exact($n).zip(l.chunks_exact_mut($n));
                for (b, (ms, l)) in blocks.enumerate() {
                    let ms: &[[[$t; 3]; 3]; $n] = ms.try_into().expect("chunks_exact");
                    let m = $name::block(ms);
                    let d: LaneDecomposition<$name> = F::lanes::<S, $name>(&m);
                    // SAFETY: `dst` is GROUP angle triples (three 64-byte
                    // lines), 64-byte aligned after the peel; b < $blocks.
                    unsafe { $name::stream3(b, [d.a1, d.a2, d.a3], &mut held, dst) };
                    for (l, h) in l.iter_mut().zip(d.h.store()) {
                        *l = is_locked(h);
                    }
                }
            }
            // Streaming stores are weakly ordered: fence them before the
            // caller (or another thread) can read the output.
            _mm_sfence();
            // SAFETY: as for the head.
            unsafe {
                $angles::<S, F>(
                    groups.remainder(),
                    outs.into_remainder(),
                    locks.into_remainder(),
                )
            };
        }
    };
}

streams!("avx512f,avx512dq", angles_f64_512_stream, angles_f64_512, F64x8, f64, 8, blocks 1);
streams!("avx512f,avx512dq", angles_f32_512_stream, angles_f32_512, F32x16, f32, 16, blocks 1);
streams!("avx2,fma", angles_f64_stream, angles_f64, F64x4, f64, 4, blocks 2);
streams!("avx2,fma", angles_f32_stream, angles_f32, F32x8, f32, 8, blocks 2);

/// Whether `$test` accepts every matrix of `$input` (blocks of `$n`
/// matrices on lanes `$name`, the tail padded with identity matrices),
/// without a branch: one mask AND per block, one test of the mask at the
/// end. A macro, not a function taking a closure: a closure would not
/// inline into the lanes' target features.
macro_rules! every_block {
    ($input:expr, $name:ident, $t:ty, $n:literal, |$m:ident| $test:expr) => {{
        let input: &[[[$t; 3]; 3]] = $input;
        let mut ok = $name::ZERO.le($name::ZERO);
        let mut blocks = input.chunks_exact($n);
        for ms in &mut blocks {
            let ms: &[[[$t; 3]; 3]; $n] = ms.try_into().expect("chunks_exact");
            let $m = $name::block(ms);
            ok = $name::mask_and(ok, $test);
        }
        let rest = blocks.remainder();
        if !rest.is_empty() {
            let mut pad = [identity::<$t>(); $n];
            pad[..rest.len()].copy_from_slice(rest);
            let $m = $name::block(&pad);
            ok = $name::mask_and(ok, $test);
        }
        $name::all(ok)
    }};
}

/// The accepting functions of the checked batch for element type `$t`
/// on lanes `$name` (`$n` matrices a step), the same structure for f64
/// and f32: the cross-product certificate where the tolerance is in its
/// proven range (`checked::certificate_limit2`), then the generic test,
/// then (in the caller) `check_rotation` per matrix.
macro_rules! accepts {
    (
        $t:ty, $feat:literal, $accepted:ident, $generic:ident, $checked:ident,
        $decompose:ident, $name:ident, $n:literal
    ) => {
        /// The accepting test of `batch::check_rotations` on these lanes:
        /// the cross-product certificate where the tolerance is in its
        /// proven range, then (for a slice it did not accept whole) the
        /// generic test; true only if `check_rotation` accepts every matrix.
        ///
        /// # Safety
        /// The lanes' features must be available.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $accepted(input: &[[[$t; 3]; 3]], tolerance: $t) -> bool {
            if let Some(limit2) = checked::certificate_limit2(tolerance) {
                let b = $name::splat(limit2);
                if every_block!(input, $name, $t, $n, |m| checked::certificate(&m, b)) {
                    return true;
                }
            }
            // SAFETY: the same features.
            unsafe { $generic(input, tolerance) }
        }

        /// The generic lane test alone over `input` (`accepted_generic`'s
        /// operations): the second test of the accepting function above,
        /// and what the checked decomposition runs on a block its fused
        /// test did not accept whole.
        ///
        /// # Safety
        /// The lanes' features must be available.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $generic(input: &[[[$t; 3]; 3]], tolerance: $t) -> bool {
            let t = $name::splat(tolerance);
            every_block!(input, $name, $t, $n, |m| checked::generic(&m, t))
        }

        /// The checked decomposition of one block on these lanes: the
        /// decomposition loop with the first test of the accepting function
        /// above fused into it (the certificate where the tolerance is in
        /// its proven range, else the generic test). `out` is what the
        /// unchecked loop writes; true only if `check_rotation` accepts
        /// every matrix, false when the test did not accept them all.
        ///
        /// # Safety
        /// The lanes' features must be available; `input` and `out` have
        /// equal lengths.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $checked<S: BatchSequence, F: LaneForm>(
            input: &[[[$t; 3]; 3]],
            out: &mut [Decomposition<$t>],
            far: bool,
            tolerance: $t,
        ) -> bool {
            let all = $name::ZERO.le($name::ZERO);
            // SAFETY (both): the same features; equal lengths.
            if let Some(limit2) = checked::certificate_limit2(tolerance) {
                let test = Certified {
                    limit2: $name::splat(limit2),
                    ok: all,
                };
                $name::all(unsafe { $decompose::<S, F, _>(input, out, far, test) }.ok)
            } else {
                let test = Generic {
                    tolerance: $name::splat(tolerance),
                    ok: all,
                };
                $name::all(unsafe { $decompose::<S, F, _>(input, out, far, test) }.ok)
            }
        }
    };
}

accepts!(
    f64,
    "avx2,fma",
    accepted_f64,
    generic_f64,
    checked_f64,
    decompose_f64,
    F64x4,
    4
);
accepts!(
    f64,
    "avx512f,avx512dq",
    accepted_f64_512,
    generic_f64_512,
    checked_f64_512,
    decompose_f64_512,
    F64x8,
    8
);
accepts!(
    f32,
    "avx2,fma",
    accepted_f32,
    generic_f32,
    checked_f32,
    decompose_f32,
    F32x8,
    8
);
accepts!(
    f32,
    "avx512f,avx512dq",
    accepted_f32_512,
    generic_f32_512,
    checked_f32_512,
    decompose_f32_512,
    F32x16,
    16
);
