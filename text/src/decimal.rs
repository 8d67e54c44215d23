//! Numbers in: a decimal parser specialised for the fields `rotseq compose`
//! and `rotseq decompose` read (up to 19 significant digits, a decimal
//! exponent within +-64 once the point is moved), giving exactly what
//! `str::parse::<f64>` gives, and declining (`None`) everything else so
//! that the caller falls back to fast-float2.
//!
//! Why our own: fast-float2 spent ~220 instructions a value (~280 with the
//! loop around it), most of the parsing time of a 9-field line, on
//! generality these fields do not need; the whole field now takes ~135
//! (callgrind, `scripts/bench_cli.py --callgrind`). Three steps, each exact:
//!
//! - digits: the usual field, `[-]D.` and 16 or more digits (what `{}`
//!   writes for a sine, a cosine or an angle in radians), has its 16
//!   checked and combined with SSE2 on x86-64; otherwise 8 bytes a load,
//!   the count of leading digits from a bit test (no loop over bytes), their
//!   value from three multiplies. At most 19 significant digits, so the
//!   significand `w` is exact in a `u64`;
//! - Clinger's fast path: `w <= 2^53` and `|q| <= 22` (value `w * 10^q`):
//!   `w` and `10^|q|` are exact `f64`s, so one multiply or divide,
//!   correctly rounded, is the correctly rounded value;
//! - otherwise Eisel-Lemire: `w` times a 128-bit truncation of `5^q` from
//!   a table (q in -64..=64); when the truncation leaves the rounding
//!   undecided (all low bits set) it declines.
//!
//! The tests compare it with `str::parse` on millions of adversarial
//! strings and recompute the table with exact big-integer arithmetic.

/// The smallest decimal exponent [`POW5`] covers.
const MIN_Q: i32 = -64;
/// The largest decimal exponent [`POW5`] covers.
const MAX_Q: i32 = 64;

/// Whether a byte ends a field: the comma and ASCII whitespace (as
/// `u8::is_ascii_whitespace`), the separators of [`crate::parse`].
pub const SEPARATOR: [bool; 256] = {
    let mut table = [false; 256];
    let mut b = 0;
    while b < 256 {
        table[b] = b == b',' as usize || (b as u8).is_ascii_whitespace();
        b += 1;
    }
    table
};

/// The powers of ten an `f64` holds exactly: 10^0..=10^22.
static EXACT_POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// `10^n` for the digit counts of one or two chunks and of a fraction,
/// 0..=18.
static POW10_U64: [u64; 19] = {
    let mut table = [1u64; 19];
    let mut n = 1;
    while n < 19 {
        table[n] = table[n - 1] * 10;
        n += 1;
    }
    table
};

/// Reads the number at the start of `bytes`, which must end at a
/// separator or at the end of `bytes`: the value and the bytes it used.
/// `None` when the field is not one this parser decides (more than 19
/// significant digits, an exponent far out, `inf`, `nan`, no digits, an
/// invalid or unusual spelling such as `007`, the rare undecided
/// rounding): the caller then reads it by the general rules. `Some` only
/// with the value `str::parse::<f64>` gives for those bytes.
// Inlined into the caller's field loop: a call, with its saved registers
// and reloaded constants, cost a quarter of the parse.
#[inline(always)]
pub fn parse_field(bytes: &[u8]) -> Option<(f64, usize)> {
    let negative = bytes.first() == Some(&b'-');
    let at = usize::from(negative || bytes.first() == Some(&b'+'));
    if let Some(v) = one_digit_point(bytes, at) {
        return Some((signed(v.0, negative), v.1));
    }
    general(bytes, at, negative)
}

/// The usual field of the usual line: [`parse_field`] without its
/// general rules, so `None` for any field that is not `D.` and 1 to 18
/// digits (after an optional sign) and for the rare undecided rounding
/// (the caller then reads the line by [`parse_field`]). `Some` only with
/// `parse_field`'s value and length.
#[inline(always)]
pub fn usual_field(bytes: &[u8]) -> Option<(f64, usize)> {
    let negative = bytes.first() == Some(&b'-');
    let at = usize::from(negative || bytes.first() == Some(&b'+'));
    let (v, used) = one_digit_point(bytes, at)?;
    Some((signed(v, negative), used))
}

/// `-magnitude` if `negative`, else `magnitude` (`+0` or more): the sign
/// bit set without a branch, which the random signs of a rotation's
/// entries mispredict half the time.
#[inline(always)]
fn signed(magnitude: f64, negative: bool) -> f64 {
    f64::from_bits(magnitude.to_bits() | (u64::from(negative) << 63))
}

/// The usual field with room after it: `D.`, 16 to 18 digits, from 20
/// bytes (one bounds check), the 17th and 18th digit tested directly
/// rather than in a loop (about 20 instructions a field less, callgrind).
/// `None` when the field is not of that shape (then the 18-byte path of
/// [`one_digit_point`]); `Some(None)` when it is but is left to the
/// general rules; else the magnitude and where the field ends.
#[inline(always)]
fn twenty_bytes(bytes: &[u8], at: usize) -> Option<Option<(f64, usize)>> {
    let twenty = bytes.get(at..at + 20)?;
    let d = twenty[0].wrapping_sub(b'0');
    if d > 9 || twenty[1] != b'.' {
        return None;
    }
    let lo = u64::from_le_bytes(twenty[2..10].try_into().expect("8 bytes")) ^ ZEROS;
    let hi = u64::from_le_bytes(twenty[10..18].try_into().expect("8 bytes")) ^ ZEROS;
    let sixteen = sixteen_digits(lo, hi)?;
    let (e0, e1) = (twenty[18].wrapping_sub(b'0'), twenty[19].wrapping_sub(b'0'));
    let (fraction, n, after) = if e0 > 9 {
        (sixteen, 16, Some(twenty[18]))
    } else if e1 > 9 {
        (sixteen * 10 + u64::from(e0), 17, Some(twenty[19]))
    } else {
        (
            sixteen * 100 + u64::from(e0) * 10 + u64::from(e1),
            18,
            bytes.get(at + 20).copied(),
        )
    };
    // A 19th digit or anything else glued on: the general rules.
    if after.is_some_and(|b| !SEPARATOR[usize::from(b)]) {
        return Some(None);
    }
    // At most 19 digits: exact in a `u64`.
    let w = u64::from(d) * POW10_U64[n] + fraction;
    let magnitude = if w <= 1 << 53 {
        // n <= 18 <= 22: both operands exact, one correctly rounded
        // division (0 gives +0, signed by the caller).
        w as f64 / EXACT_POW10[n]
    } else {
        match eisel_lemire_fraction(w, n) {
            Some(m) => m,
            None => return Some(None),
        }
    };
    Some(Some((magnitude, at + 2 + n)))
}

/// The usual field, `D.` and 1 to 18 more digits then a separator (what
/// `{}` writes for a sine, a cosine or an angle in radians), from 18 bytes
/// read as two words: the magnitude and where the field ends. `None` for
/// anything else, left to [`general`].
#[inline(always)]
fn one_digit_point(bytes: &[u8], at: usize) -> Option<(f64, usize)> {
    if let Some(decided) = twenty_bytes(bytes, at) {
        return decided;
    }
    let eighteen = bytes.get(at..at + 18)?;
    let d = eighteen[0].wrapping_sub(b'0');
    if d > 9 || eighteen[1] != b'.' {
        return None;
    }
    let lo = u64::from_le_bytes(eighteen[2..10].try_into().expect("8 bytes")) ^ ZEROS;
    let hi = u64::from_le_bytes(eighteen[10..18].try_into().expect("8 bytes")) ^ ZEROS;
    let n_lo = stops(lo);
    let (fraction, mut n) = if let Some(sixteen) = sixteen_digits(lo, hi) {
        (sixteen, 16)
    } else if n_lo < 8 {
        (eight_digits(leading(lo, n_lo)), n_lo)
    } else {
        let n_hi = stops(hi);
        (
            eight_digits(lo) * POW10_U64[n_hi] + eight_digits(leading(hi, n_hi)),
            8 + n_hi,
        )
    };
    // `D.` alone, or `D.` and more than 16 digits (up to 18, one by one).
    let mut fraction = fraction;
    if n == 0 {
        return None;
    }
    let mut end = at + 2 + n;
    if n == 16 {
        while let Some(&b) = bytes.get(end) {
            let digit = b.wrapping_sub(b'0');
            if digit > 9 {
                break;
            }
            if n == 18 {
                return None;
            }
            fraction = fraction * 10 + u64::from(digit);
            n += 1;
            end += 1;
        }
    }
    if bytes.get(end).is_some_and(|&b| !SEPARATOR[usize::from(b)]) {
        return None;
    }
    // At most 19 digits: exact in a `u64`.
    let w = u64::from(d) * POW10_U64[n] + fraction;
    let q = -(n as i32);
    let magnitude = if w == 0 {
        0.0
    } else if w <= 1 << 53 {
        // n <= 18 <= 22: both operands exact, one correctly rounded division.
        w as f64 / EXACT_POW10[n]
    } else {
        eisel_lemire(w, q)?
    };
    Some((magnitude, end))
}

/// [`parse_field`] for any other field, from `at` (past the sign).
#[inline(always)]
fn general(bytes: &[u8], mut at: usize, negative: bool) -> Option<(f64, usize)> {
    // The integer part, usually one digit (`0.`, `-2.`).
    let mut w;
    let int_digits;
    match (bytes.get(at), bytes.get(at + 1)) {
        (Some(&d @ b'0'..=b'9'), Some(b'.')) => {
            w = u64::from(d - b'0');
            int_digits = 1;
            at += 1;
        }
        _ => {
            let (value, n) = chunk(bytes, at);
            let mut n = n;
            w = value;
            let mut total = n;
            at += n;
            while n == 8 {
                let (value, more) = chunk(bytes, at);
                n = more;
                w = w.wrapping_mul(POW10_U64[n]).wrapping_add(value);
                total += n;
                at += n;
                if total > 19 {
                    return None;
                }
            }
            // `007`: leading zeros would count as significant below.
            if total > 1 && bytes[at - total] == b'0' {
                return None;
            }
            int_digits = total;
        }
    }
    let mut significant = if w == 0 { 0 } else { int_digits };
    let mut q = 0i32;
    let mut frac_digits = 0;
    if bytes.get(at) == Some(&b'.') {
        at += 1;
        if w == 0 {
            // `0.000123`: zeros before the first significant digit, 8 at
            // a time (the count of low zero bytes once `0` is XORed away).
            loop {
                let zeros = (load(bytes, at) ^ ZEROS).trailing_zeros() as usize / 8;
                at += zeros;
                frac_digits += zeros;
                if zeros < 8 {
                    break;
                }
            }
        }
        let run = match bytes.get(at..at + 16) {
            // The usual fraction (16 or 17 digits): both halves' digit
            // counts from two bit tests, the digits from two conversions.
            Some(sixteen) => {
                let (first, second) = sixteen.split_at(8);
                let lo = u64::from_le_bytes(first.try_into().expect("8 bytes")) ^ ZEROS;
                let hi = u64::from_le_bytes(second.try_into().expect("8 bytes")) ^ ZEROS;
                let n_lo = stops(lo);
                if n_lo < 8 {
                    w = w
                        .wrapping_mul(POW10_U64[n_lo])
                        .wrapping_add(eight_digits(leading(lo, n_lo)));
                    n_lo
                } else {
                    let n_hi = stops(hi);
                    w = w
                        .wrapping_mul(POW10_U64[8 + n_hi])
                        .wrapping_add(eight_digits(lo) * POW10_U64[n_hi])
                        .wrapping_add(eight_digits(leading(hi, n_hi)));
                    8 + n_hi
                }
            }
            None => 0,
        };
        at += run;
        frac_digits += run;
        significant += run;
        // Near the end of the line, or more than 16 digits: 8 at a time.
        if run == 0 || run == 16 {
            loop {
                let (value, n) = chunk(bytes, at);
                w = w.wrapping_mul(POW10_U64[n]).wrapping_add(value);
                at += n;
                frac_digits += n;
                significant += n;
                if n < 8 || significant > 19 {
                    break;
                }
            }
        }
        q = -(frac_digits as i32);
    }
    // 19 digits are below 10^19 < 2^64: `w` is exact.
    if int_digits + frac_digits == 0 || significant > 19 {
        return None;
    }
    if let Some(&(b'e' | b'E')) = bytes.get(at) {
        at += 1;
        let exp_negative = bytes.get(at) == Some(&b'-');
        at += usize::from(exp_negative || bytes.get(at) == Some(&b'+'));
        let exp_start = at;
        let mut e = 0i32;
        while let Some(&b) = bytes.get(at) {
            let d = b.wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            e = e * 10 + i32::from(d);
            at += 1;
            // More than 4 digits are left to the general rules (and keep
            // `e` from overflowing).
            if at - exp_start > 4 {
                return None;
            }
        }
        // No digits (`1e`, `1e+`) is invalid.
        if at == exp_start {
            return None;
        }
        q += if exp_negative { -e } else { e };
    }
    if bytes.get(at).is_some_and(|&b| !SEPARATOR[usize::from(b)]) {
        return None;
    }
    let magnitude = if w == 0 {
        0.0
    } else if w <= 1 << 53 && (-22..=22).contains(&q) {
        // Both operands exact: one correctly rounded operation.
        let x = w as f64;
        if q < 0 {
            x / EXACT_POW10[q.unsigned_abs() as usize]
        } else {
            x * EXACT_POW10[q as usize]
        }
    } else {
        eisel_lemire(w, q)?
    };
    Some((if negative { -magnitude } else { magnitude }, at))
}

/// The 8 bytes from `at`, the first in the lowest byte; past the end of
/// `bytes` filled with zero bytes (not digits).
#[inline(always)]
fn load(bytes: &[u8], at: usize) -> u64 {
    match bytes.get(at..at + 8) {
        Some(chunk) => u64::from_le_bytes(chunk.try_into().expect("8 bytes")),
        // Byte by byte: a `memcpy` call cost more.
        None => bytes
            .get(at..)
            .unwrap_or(&[])
            .iter()
            .rev()
            .fold(0, |v, &b| (v << 8) | u64::from(b)),
    }
}

/// `0` in every byte: XORed away, digit bytes hold 0..=9.
const ZEROS: u64 = 0x3030_3030_3030_3030;

/// How many of the 8 bytes of `x` (already XORed with [`ZEROS`]) from the
/// lowest up are digits, from one bit test: bit 7 of `x + 0x76 | x` is set
/// in every byte that is not 0..=9. A carry out of a non-digit byte only
/// reaches the bytes after it, so the lowest set bit is still the first
/// non-digit.
#[inline(always)]
fn stops(x: u64) -> usize {
    let stops = (x.wrapping_add(0x7676_7676_7676_7676) | x) & 0x8080_8080_8080_8080;
    stops.trailing_zeros() as usize / 8
}

/// The first `n` digit bytes of `x` moved to the top, zero bytes (digit
/// 0) below them: the same value, in the layout [`eight_digits`] reads.
#[inline(always)]
fn leading(x: u64, n: usize) -> u64 {
    if n == 0 { 0 } else { x << (64 - 8 * n) }
}

/// The ASCII digits at `at`, up to 8: their value and how many there are,
/// from one load (no loop over bytes).
#[inline(always)]
fn chunk(bytes: &[u8], at: usize) -> (u64, usize) {
    let x = load(bytes, at) ^ ZEROS;
    let n = stops(x);
    (eight_digits(leading(x, n)), n)
}

/// The value of 16 digit bytes (`lo` then `hi`, XORed with [`ZEROS`],
/// the first in the lowest byte) if all are digits: with SSE2 (part of
/// every x86-64), one compare for all 16 and three multiply-adds of
/// neighbouring lanes (pairs, then groups of 4, then of 8) where the
/// words take 2 x 16 instructions; `None` elsewhere (then the words).
#[inline(always)]
fn sixteen_digits(lo: u64, hi: u64) -> Option<u64> {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    // SAFETY: the intrinsics only need SSE2, which this code is compiled
    // for (the cfg above; every x86-64 has it); none touches memory.
    unsafe {
        use std::arch::x86_64::*;
        // Lane 0 is the first byte of `lo`.
        let x = _mm_set_epi64x(hi as i64, lo as i64);
        let digits = _mm_cmpeq_epi8(_mm_min_epu8(x, _mm_set1_epi8(9)), x);
        if _mm_movemask_epi8(digits) != 0xFFFF {
            return None;
        }
        let zero = _mm_setzero_si128();
        let tens = _mm_set1_epi32(0x0001_000A); // (10, 1) in each i16 pair
        let first = _mm_madd_epi16(_mm_unpacklo_epi8(x, zero), tens);
        let second = _mm_madd_epi16(_mm_unpackhi_epi8(x, zero), tens);
        // Eight 2-digit numbers, then four of 4 digits, then two of 8.
        let pairs = _mm_packs_epi32(first, second);
        let fours = _mm_madd_epi16(pairs, _mm_set1_epi32(0x0001_0064));
        let fours = _mm_packs_epi32(fours, fours);
        let eights = _mm_madd_epi16(fours, _mm_set1_epi32(0x0001_2710));
        let both = _mm_cvtsi128_si64(eights) as u64;
        Some((both & 0xFFFF_FFFF) * 100_000_000 + (both >> 32))
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    {
        let _ = (lo, hi);
        None
    }
}

/// The value of 8 digit bytes (each 0..=9), the first in the lowest byte.
#[inline(always)]
fn eight_digits(v: u64) -> u64 {
    // Bytes 0, 2, 4, 6 now hold the two-digit pairs (the odd bytes are
    // left over and masked away below).
    let v = v.wrapping_mul(10).wrapping_add(v >> 8);
    const PAIRS: u64 = 0x0000_00FF_0000_00FF;
    // Pairs 0 and 2 (bytes 0, 4) times 10^6 and 10^2, pairs 1 and 3
    // (bytes 2, 6) times 10^4 and 1, each sum landing in the high half.
    let a = (v & PAIRS).wrapping_mul(100 + (1_000_000 << 32));
    let b = ((v >> 16) & PAIRS).wrapping_mul(1 + (10_000 << 32));
    (a.wrapping_add(b)) >> 32
}

/// `w * 10^q` correctly rounded (`w` nonzero), for `q` within [`POW5`],
/// by Eisel-Lemire; `None` when the truncated product cannot decide the
/// rounding, or the value would be subnormal or infinite.
#[inline]
fn eisel_lemire(w: u64, q: i32) -> Option<f64> {
    if !(MIN_Q..=MAX_Q).contains(&q) {
        return None;
    }
    let (hi, lo, lz) = truncated_product(w, q)?;
    let upper = (hi >> 63) as u32;
    let mut mantissa = hi >> (upper + 9);
    // The binary exponent, biased: floor(q log2 10) + 63 (the
    // normalisation of the table) + the product's top bit - lz + 1023.
    let power2 = ((217_706 * q) >> 16) + 63 + upper as i32 - lz as i32 + 1023;
    if power2 <= 0 {
        return None;
    }
    // An exact half-way case (possible only for small |q|): round to even
    // rather than up.
    if lo <= 1 && (-4..=23).contains(&q) && mantissa & 3 == 1 && mantissa << (upper + 9) == hi {
        mantissa &= !1;
    }
    mantissa += mantissa & 1;
    mantissa >>= 1;
    let mut power2 = power2 as u64;
    if mantissa >= 2 << 52 {
        mantissa = 1 << 52;
        power2 += 1;
    }
    if power2 >= 0x7ff {
        return None;
    }
    Some(f64::from_bits((mantissa & !(1 << 52)) | (power2 << 52)))
}

/// Eisel-Lemire's product of the normalised `w` (shifted left by the
/// returned leading-zero count) with the 128-bit 5^q of [`POW5`]: the
/// high and low 64 bits of its top half, or `None` when the truncation of
/// 5^q could hide a carry into the bits kept. `q` in [`MIN_Q`]..=[`MAX_Q`].
#[inline(always)]
fn truncated_product(w: u64, q: i32) -> Option<(u64, u64, u32)> {
    let (hi5, lo5) = POW5[(q - MIN_Q) as usize];
    // Normalised: the top bit set.
    let lz = w.leading_zeros();
    let w = w << lz;
    let first = u128::from(w) * u128::from(hi5);
    let (mut hi, mut lo) = ((first >> 64) as u64, first as u64);
    // 54 result bits plus the rounding bit need the top 64 + 9 bits
    // exact; when the 9 bits below are all ones, a carry from the low
    // half of the power could still change them: add it.
    const MASK: u64 = u64::MAX >> 55;
    if hi & MASK == MASK {
        let second = u128::from(w) * u128::from(lo5);
        let (sum, carry) = lo.overflowing_add((second >> 64) as u64);
        lo = sum;
        hi += u64::from(carry);
    }
    if lo == u64::MAX {
        return None;
    }
    Some((hi, lo, lz))
}

/// [`eisel_lemire`] for `w * 10^-n` with `2^53 < w < 10^19` and `n` in
/// 16..=18 (the usual field): the value lies in (0.009, 10), so it is
/// normal and finite, and no exact half-way case exists for q <= -16 (the
/// general function's `-4..=23`); those checks go. `None` when the
/// truncated product cannot decide the rounding.
#[inline(always)]
fn eisel_lemire_fraction(w: u64, n: usize) -> Option<f64> {
    debug_assert!((16..=18).contains(&n) && w > 1 << 53);
    let q = -(n as i32);
    let (hi, _, lz) = truncated_product(w, q)?;
    let upper = (hi >> 63) as u32;
    let mut mantissa = hi >> (upper + 9);
    let mut power2 = (((217_706 * q) >> 16) + 63 + upper as i32 - lz as i32 + 1023) as u64;
    mantissa += mantissa & 1;
    mantissa >>= 1;
    if mantissa >= 2 << 52 {
        mantissa = 1 << 52;
        power2 += 1;
    }
    Some(f64::from_bits((mantissa & !(1 << 52)) | (power2 << 52)))
}

/// 5^q for q in [`MIN_Q`]..=[`MAX_Q`], normalised to 128 bits (the top bit
/// set) as (high, low) halves: truncated for q >= 0; for q < 0 the quotient
/// 2^b / 5^-q plus one, truncated to 128 bits, as Eisel-Lemire needs.
/// Generated with exact integers; `pow5_table_is_exact` recomputes it.
static POW5: [(u64, u64); (MAX_Q - MIN_Q + 1) as usize] = [
    (0xa87fea27a539e9a5, 0x3f2398d747b36224), // 5^-64
    (0xd29fe4b18e88640e, 0x8eec7f0d19a03aad), // 5^-63
    (0x83a3eeeef9153e89, 0x1953cf68300424ac), // 5^-62
    (0xa48ceaaab75a8e2b, 0x5fa8c3423c052dd7), // 5^-61
    (0xcdb02555653131b6, 0x3792f412cb06794d), // 5^-60
    (0x808e17555f3ebf11, 0xe2bbd88bbee40bd0), // 5^-59
    (0xa0b19d2ab70e6ed6, 0x5b6aceaeae9d0ec4), // 5^-58
    (0xc8de047564d20a8b, 0xf245825a5a445275), // 5^-57
    (0xfb158592be068d2e, 0xeed6e2f0f0d56712), // 5^-56
    (0x9ced737bb6c4183d, 0x55464dd69685606b), // 5^-55
    (0xc428d05aa4751e4c, 0xaa97e14c3c26b886), // 5^-54
    (0xf53304714d9265df, 0xd53dd99f4b3066a8), // 5^-53
    (0x993fe2c6d07b7fab, 0xe546a8038efe4029), // 5^-52
    (0xbf8fdb78849a5f96, 0xde98520472bdd033), // 5^-51
    (0xef73d256a5c0f77c, 0x963e66858f6d4440), // 5^-50
    (0x95a8637627989aad, 0xdde7001379a44aa8), // 5^-49
    (0xbb127c53b17ec159, 0x5560c018580d5d52), // 5^-48
    (0xe9d71b689dde71af, 0xaab8f01e6e10b4a6), // 5^-47
    (0x9226712162ab070d, 0xcab3961304ca70e8), // 5^-46
    (0xb6b00d69bb55c8d1, 0x3d607b97c5fd0d22), // 5^-45
    (0xe45c10c42a2b3b05, 0x8cb89a7db77c506a), // 5^-44
    (0x8eb98a7a9a5b04e3, 0x77f3608e92adb242), // 5^-43
    (0xb267ed1940f1c61c, 0x55f038b237591ed3), // 5^-42
    (0xdf01e85f912e37a3, 0x6b6c46dec52f6688), // 5^-41
    (0x8b61313bbabce2c6, 0x2323ac4b3b3da015), // 5^-40
    (0xae397d8aa96c1b77, 0xabec975e0a0d081a), // 5^-39
    (0xd9c7dced53c72255, 0x96e7bd358c904a21), // 5^-38
    (0x881cea14545c7575, 0x7e50d64177da2e54), // 5^-37
    (0xaa242499697392d2, 0xdde50bd1d5d0b9e9), // 5^-36
    (0xd4ad2dbfc3d07787, 0x955e4ec64b44e864), // 5^-35
    (0x84ec3c97da624ab4, 0xbd5af13bef0b113e), // 5^-34
    (0xa6274bbdd0fadd61, 0xecb1ad8aeacdd58e), // 5^-33
    (0xcfb11ead453994ba, 0x67de18eda5814af2), // 5^-32
    (0x81ceb32c4b43fcf4, 0x80eacf948770ced7), // 5^-31
    (0xa2425ff75e14fc31, 0xa1258379a94d028d), // 5^-30
    (0xcad2f7f5359a3b3e, 0x096ee45813a04330), // 5^-29
    (0xfd87b5f28300ca0d, 0x8bca9d6e188853fc), // 5^-28
    (0x9e74d1b791e07e48, 0x775ea264cf55347e), // 5^-27
    (0xc612062576589dda, 0x95364afe032a819e), // 5^-26
    (0xf79687aed3eec551, 0x3a83ddbd83f52205), // 5^-25
    (0x9abe14cd44753b52, 0xc4926a9672793543), // 5^-24
    (0xc16d9a0095928a27, 0x75b7053c0f178294), // 5^-23
    (0xf1c90080baf72cb1, 0x5324c68b12dd6339), // 5^-22
    (0x971da05074da7bee, 0xd3f6fc16ebca5e04), // 5^-21
    (0xbce5086492111aea, 0x88f4bb1ca6bcf585), // 5^-20
    (0xec1e4a7db69561a5, 0x2b31e9e3d06c32e6), // 5^-19
    (0x9392ee8e921d5d07, 0x3aff322e62439fd0), // 5^-18
    (0xb877aa3236a4b449, 0x09befeb9fad487c3), // 5^-17
    (0xe69594bec44de15b, 0x4c2ebe687989a9b4), // 5^-16
    (0x901d7cf73ab0acd9, 0x0f9d37014bf60a11), // 5^-15
    (0xb424dc35095cd80f, 0x538484c19ef38c95), // 5^-14
    (0xe12e13424bb40e13, 0x2865a5f206b06fba), // 5^-13
    (0x8cbccc096f5088cb, 0xf93f87b7442e45d4), // 5^-12
    (0xafebff0bcb24aafe, 0xf78f69a51539d749), // 5^-11
    (0xdbe6fecebdedd5be, 0xb573440e5a884d1c), // 5^-10
    (0x89705f4136b4a597, 0x31680a88f8953031), // 5^-9
    (0xabcc77118461cefc, 0xfdc20d2b36ba7c3e), // 5^-8
    (0xd6bf94d5e57a42bc, 0x3d32907604691b4d), // 5^-7
    (0x8637bd05af6c69b5, 0xa63f9a49c2c1b110), // 5^-6
    (0xa7c5ac471b478423, 0x0fcf80dc33721d54), // 5^-5
    (0xd1b71758e219652b, 0xd3c36113404ea4a9), // 5^-4
    (0x83126e978d4fdf3b, 0x645a1cac083126ea), // 5^-3
    (0xa3d70a3d70a3d70a, 0x3d70a3d70a3d70a4), // 5^-2
    (0xcccccccccccccccc, 0xcccccccccccccccd), // 5^-1
    (0x8000000000000000, 0x0000000000000000), // 5^0
    (0xa000000000000000, 0x0000000000000000), // 5^1
    (0xc800000000000000, 0x0000000000000000), // 5^2
    (0xfa00000000000000, 0x0000000000000000), // 5^3
    (0x9c40000000000000, 0x0000000000000000), // 5^4
    (0xc350000000000000, 0x0000000000000000), // 5^5
    (0xf424000000000000, 0x0000000000000000), // 5^6
    (0x9896800000000000, 0x0000000000000000), // 5^7
    (0xbebc200000000000, 0x0000000000000000), // 5^8
    (0xee6b280000000000, 0x0000000000000000), // 5^9
    (0x9502f90000000000, 0x0000000000000000), // 5^10
    (0xba43b74000000000, 0x0000000000000000), // 5^11
    (0xe8d4a51000000000, 0x0000000000000000), // 5^12
    (0x9184e72a00000000, 0x0000000000000000), // 5^13
    (0xb5e620f480000000, 0x0000000000000000), // 5^14
    (0xe35fa931a0000000, 0x0000000000000000), // 5^15
    (0x8e1bc9bf04000000, 0x0000000000000000), // 5^16
    (0xb1a2bc2ec5000000, 0x0000000000000000), // 5^17
    (0xde0b6b3a76400000, 0x0000000000000000), // 5^18
    (0x8ac7230489e80000, 0x0000000000000000), // 5^19
    (0xad78ebc5ac620000, 0x0000000000000000), // 5^20
    (0xd8d726b7177a8000, 0x0000000000000000), // 5^21
    (0x878678326eac9000, 0x0000000000000000), // 5^22
    (0xa968163f0a57b400, 0x0000000000000000), // 5^23
    (0xd3c21bcecceda100, 0x0000000000000000), // 5^24
    (0x84595161401484a0, 0x0000000000000000), // 5^25
    (0xa56fa5b99019a5c8, 0x0000000000000000), // 5^26
    (0xcecb8f27f4200f3a, 0x0000000000000000), // 5^27
    (0x813f3978f8940984, 0x4000000000000000), // 5^28
    (0xa18f07d736b90be5, 0x5000000000000000), // 5^29
    (0xc9f2c9cd04674ede, 0xa400000000000000), // 5^30
    (0xfc6f7c4045812296, 0x4d00000000000000), // 5^31
    (0x9dc5ada82b70b59d, 0xf020000000000000), // 5^32
    (0xc5371912364ce305, 0x6c28000000000000), // 5^33
    (0xf684df56c3e01bc6, 0xc732000000000000), // 5^34
    (0x9a130b963a6c115c, 0x3c7f400000000000), // 5^35
    (0xc097ce7bc90715b3, 0x4b9f100000000000), // 5^36
    (0xf0bdc21abb48db20, 0x1e86d40000000000), // 5^37
    (0x96769950b50d88f4, 0x1314448000000000), // 5^38
    (0xbc143fa4e250eb31, 0x17d955a000000000), // 5^39
    (0xeb194f8e1ae525fd, 0x5dcfab0800000000), // 5^40
    (0x92efd1b8d0cf37be, 0x5aa1cae500000000), // 5^41
    (0xb7abc627050305ad, 0xf14a3d9e40000000), // 5^42
    (0xe596b7b0c643c719, 0x6d9ccd05d0000000), // 5^43
    (0x8f7e32ce7bea5c6f, 0xe4820023a2000000), // 5^44
    (0xb35dbf821ae4f38b, 0xdda2802c8a800000), // 5^45
    (0xe0352f62a19e306e, 0xd50b2037ad200000), // 5^46
    (0x8c213d9da502de45, 0x4526f422cc340000), // 5^47
    (0xaf298d050e4395d6, 0x9670b12b7f410000), // 5^48
    (0xdaf3f04651d47b4c, 0x3c0cdd765f114000), // 5^49
    (0x88d8762bf324cd0f, 0xa5880a69fb6ac800), // 5^50
    (0xab0e93b6efee0053, 0x8eea0d047a457a00), // 5^51
    (0xd5d238a4abe98068, 0x72a4904598d6d880), // 5^52
    (0x85a36366eb71f041, 0x47a6da2b7f864750), // 5^53
    (0xa70c3c40a64e6c51, 0x999090b65f67d924), // 5^54
    (0xd0cf4b50cfe20765, 0xfff4b4e3f741cf6d), // 5^55
    (0x82818f1281ed449f, 0xbff8f10e7a8921a4), // 5^56
    (0xa321f2d7226895c7, 0xaff72d52192b6a0d), // 5^57
    (0xcbea6f8ceb02bb39, 0x9bf4f8a69f764490), // 5^58
    (0xfee50b7025c36a08, 0x02f236d04753d5b4), // 5^59
    (0x9f4f2726179a2245, 0x01d762422c946590), // 5^60
    (0xc722f0ef9d80aad6, 0x424d3ad2b7b97ef5), // 5^61
    (0xf8ebad2b84e0d58b, 0xd2e0898765a7deb2), // 5^62
    (0x9b934c3b330c8577, 0x63cc55f49f88eb2f), // 5^63
    (0xc2781f49ffcfa6d5, 0x3cbf6b71c76b25fb), // 5^64
];

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_rng::Rng;

    /// Millions in release; fewer in debug, where the same sweep would
    /// take minutes (`cargo test --workspace` still runs it).
    const SCALE: usize = if cfg!(debug_assertions) { 1 } else { 20 };

    /// `parse_field` on `text` (a field, then perhaps a terminator): when
    /// it decides, the field must end where it says, at a separator or the
    /// end, and hold `str::parse`'s value bit for bit. Returns whether it
    /// decided.
    fn check(text: &str) -> bool {
        let Some((v, used)) = parse_field(text.as_bytes()) else {
            return false;
        };
        let field = &text[..used];
        let rest = &text.as_bytes()[used..];
        assert!(
            rest.first().is_none_or(|&b| SEPARATOR[usize::from(b)]),
            "{text:?}: ends at {used}"
        );
        let expected: f64 = field
            .parse()
            .unwrap_or_else(|e| panic!("{text:?}: decided {v:e}, str::parse says {e}"));
        assert_eq!(
            v.to_bits(),
            expected.to_bits(),
            "{text:?}: {v:e} != {expected:e}"
        );
        true
    }

    #[test]
    fn examples() {
        for (text, value, used) in [
            ("0.5", 0.5, 3),
            ("-0.5,", -0.5, 4),
            ("+2 ", 2.0, 2),
            (".25", 0.25, 3),
            ("5.", 5.0, 2),
            ("-0", -0.0, 2),
            ("0e999", 0.0, 5),
            ("1e-3\n", 1e-3, 4),
            ("1E5", 1e5, 3),
            ("0.000001234", 1.234e-6, 11),
            ("0.7005725319569264,", 0.7005725319569264, 18),
            ("-0.04316416658951081\n", -0.04316416658951081, 20),
            (
                "0.00000000000000006123233995736766",
                6.123233995736766e-17,
                34,
            ),
        ] {
            let (v, n) = parse_field(text.as_bytes()).unwrap_or_else(|| panic!("{text:?}"));
            assert_eq!((v.to_bits(), n), (f64::to_bits(value), used), "{text:?}");
        }
        // Left to the general rules: not numbers, not finite, too many
        // digits, exponents far out, no separator after the field.
        for text in [
            "",
            "-",
            "+",
            ".",
            "e5",
            "1e",
            "1e+",
            "-.e1",
            "inf",
            "-inf",
            "infinity",
            "Infinity",
            "nan",
            "NaN",
            "+nan",
            "1e999",
            "1e-999",
            "12345678901234567890",
            "1.5x",
            "1,5x",
            "0x10",
            "1_0",
            "007",
            "1e12345",
        ] {
            let decided = parse_field(text.as_bytes());
            if let Some((v, used)) = decided {
                // "1,5x": the field is "1", which is fine.
                assert_eq!(&text[..used], "1", "{text:?} decided as {v}");
            }
        }
    }

    /// Strings built from every part the grammar has, in and out of the
    /// range this parser decides: signs, 0-22 integer digits with leading
    /// zeros, `.` with 0-25 fraction digits, runs of zeros after the point,
    /// `e`/`E` exponents with signs and 1-5 digits, and a terminator that
    /// is a separator, the end, or not (`x`, `.`, `e`).
    #[test]
    fn agrees_with_str_parse_on_built_strings() {
        let mut rng = Rng(0x1234_5678_9ABC_DEF1);
        let mut decided = 0;
        let total = 150_000 * SCALE;
        for _ in 0..total {
            let mut s = String::new();
            s.push_str(["", "", "-", "+"][rng.below(4) as usize]);
            match rng.below(6) {
                0 => {}
                1 => s.push('0'),
                2 => {
                    let zeros = rng.below(4);
                    s.push_str(&"0".repeat(zeros as usize));
                    let n = 1 + rng.below(22);
                    rng.digits(&mut s, n);
                }
                _ => {
                    let n = 1 + rng.below(3);
                    rng.digits(&mut s, n);
                }
            }
            if rng.below(8) != 0 {
                s.push('.');
                if rng.below(4) == 0 {
                    let zeros = rng.below(20);
                    s.push_str(&"0".repeat(zeros as usize));
                }
                let n = match rng.below(4) {
                    0 => rng.below(26),
                    _ => 14 + rng.below(6),
                };
                rng.digits(&mut s, n);
            }
            if rng.below(4) == 0 {
                s.push(if rng.below(2) == 0 { 'e' } else { 'E' });
                s.push_str(["", "-", "+"][rng.below(3) as usize]);
                let n = rng.below(6);
                rng.digits(&mut s, n);
            }
            s.push_str(
                ["", ",", " ", "\n", "\r\n", "\t", "x", ".", "e", "-"][rng.below(10) as usize],
            );
            decided += usize::from(check(&s));
        }
        // Not vacuous: many strings are decided here (about 30%: the rest
        // are invalid, or out of this parser's range), many are not.
        assert!(
            decided > total / 5 && decided < total / 2,
            "{decided} of {total}"
        );
    }

    /// Random doubles written as `{}`, `{:e}`, `{:E}`, `{:?}` and rounded to
    /// 1-19 significant digits, at every magnitude; the values `compose`
    /// writes (sines and cosines, in [-1, 1]) in particular.
    #[test]
    fn agrees_with_str_parse_on_written_doubles() {
        let mut rng = Rng(0x0DDB_1A5E_5BAD_5EED);
        let mut decided = 0;
        let rounds = 60_000 * SCALE;
        for _ in 0..rounds {
            let unit = (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
            let any = f64::from_bits(rng.next());
            let scaled = (2.0 * unit - 1.0) * 10f64.powi(rng.below(80) as i32 - 40);
            for v in [2.0 * unit - 1.0, unit * 1e-17, scaled, any] {
                let digits = rng.below(19) as usize;
                for text in [
                    format!("{v}"),
                    format!("{v:e}"),
                    format!("{v:E},"),
                    format!("{v:?} "),
                    format!("{v:.digits$e}"),
                    format!("{v:.digits$}"),
                ] {
                    decided += usize::from(check(&text));
                }
            }
        }
        assert!(decided > rounds * 12, "{decided}");
    }

    /// Exact half-way points between neighbouring doubles (where rounding
    /// to even decides) and the decimals one unit in the last place either
    /// side, in up to 19 digits: N = 2^54 + odd, a double's significand
    /// doubled plus one, at N * 2^k for k in -6..=9.
    #[test]
    fn agrees_with_str_parse_at_half_way_points() {
        let mut rng = Rng(0xFEED_FACE_CAFE_BEEF);
        let mut decided = 0;
        let mut total = 0;
        for _ in 0..20_000 * SCALE {
            let n = (1u128 << 54) + 2 * u128::from(rng.below(1 << 53)) + 1;
            for k in -6i32..=9 {
                // N * 2^k in decimal: N << k, or N * 5^t / 10^t.
                let (digits, point) = if k >= 0 {
                    ((n << k).to_string(), 0)
                } else {
                    let t = k.unsigned_abs();
                    ((n * 5u128.pow(t)).to_string(), t as usize)
                };
                for delta in [-1i128, 0, 1] {
                    let d = (digits.parse::<i128>().unwrap() + delta).to_string();
                    let text = if point == 0 {
                        d
                    } else {
                        let (int, frac) = d.split_at(d.len() - point);
                        format!("{int}.{frac}")
                    };
                    total += 1;
                    decided += usize::from(check(&text));
                    check(&format!("-{text},"));
                }
            }
        }
        assert!(decided > total / 2, "{decided} of {total}");
    }

    /// The 20-byte path of `one_digit_point` (`D.`, 16 to 18 digits, a
    /// separator, room after it) and its specialised Eisel-Lemire: random
    /// digits, doubles written to 16-18 places (many just off a half-way
    /// point), all-nines and all-zeros runs, every terminator (separators,
    /// a 19th digit, `e`, `x`, `.`) and the end of the line right after it.
    #[test]
    fn agrees_with_str_parse_on_the_twenty_byte_path() {
        let mut rng = Rng(0x5EED_0F20_2020_2020);
        let mut decided = 0;
        let rounds = 50_000 * SCALE;
        for _ in 0..rounds {
            let n = 14 + rng.below(7);
            let unit = (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
            let places = 16 + rng.below(3) as usize;
            let mut bodies = vec![format!("{:.places$}", 10.0 * unit)];
            let mut s = String::new();
            rng.digits(&mut s, 1);
            s.push('.');
            rng.digits(&mut s, n);
            bodies.push(s);
            let d = rng.below(10);
            bodies.push(format!("{d}.{}", "9".repeat(n as usize)));
            bodies.push(format!("{d}.{}", "0".repeat(n as usize)));
            for body in bodies {
                let sign = ["", "-", "+"][rng.below(3) as usize];
                let end = ["", ",", " ", "\n", "\r\n", "\t", "x", ".", "e", "e-2", "7"]
                    [rng.below(11) as usize];
                let tail = ["", " 1 2", ",0.5,0.25\n"][rng.below(3) as usize];
                decided += usize::from(check(&format!("{sign}{body}{end}{tail}")));
            }
        }
        assert!(decided > rounds * 2, "{decided} of {}", rounds * 4);
    }

    /// A little unsigned big integer (base 2^32, least significant first):
    /// enough to multiply, shift and compare, to check [`POW5`] exactly.
    #[derive(Clone, PartialEq, Eq)]
    struct Big(Vec<u32>);

    impl Big {
        fn from_u128(v: u128) -> Big {
            Big((0..4).map(|i| (v >> (32 * i)) as u32).collect()).trim()
        }
        fn trim(mut self) -> Big {
            while self.0.last() == Some(&0) {
                self.0.pop();
            }
            self
        }
        fn mul(&self, other: &Big) -> Big {
            let mut out = vec![0u32; self.0.len() + other.0.len() + 1];
            for (i, &a) in self.0.iter().enumerate() {
                let mut carry = 0u64;
                for (j, &b) in other.0.iter().enumerate() {
                    let t = u64::from(a) * u64::from(b) + u64::from(out[i + j]) + carry;
                    out[i + j] = t as u32;
                    carry = t >> 32;
                }
                out[i + other.0.len()] = carry as u32;
            }
            Big(out).trim()
        }
        fn shl(&self, bits: u32) -> Big {
            let mut v = self.clone();
            for _ in 0..bits {
                v = v.mul(&Big::from_u128(2));
            }
            v
        }
        fn pow5(n: u32) -> Big {
            (0..n).fold(Big::from_u128(1), |acc, _| acc.mul(&Big::from_u128(5)))
        }
        fn bits(&self) -> u32 {
            match self.0.last() {
                None => 0,
                Some(&top) => 32 * (self.0.len() as u32 - 1) + (32 - top.leading_zeros()),
            }
        }
        fn less(&self, other: &Big) -> bool {
            (self.0.len(), self.0.iter().rev().collect::<Vec<_>>())
                < (other.0.len(), other.0.iter().rev().collect::<Vec<_>>())
        }
    }

    /// Every entry recomputed exactly: for q >= 0, `c` is 5^q scaled by a
    /// power of two to 128 bits and truncated: c * 2^s <= 5^q * 2^r <
    /// (c + 1) * 2^s. For q < 0, with p = 5^-q of z bits: c is
    /// floor(2^b / p) + 1 shifted right by k (b = z + 127, k = 0 for
    /// q >= -27; b = 2z + 128, k = z + 1 below), which holds exactly when
    /// (c 2^k - 1) p <= 2^b < ((c + 1) 2^k - 1) p.
    #[test]
    fn pow5_table_is_exact() {
        let one = Big::from_u128(1);
        for (i, &(hi, lo)) in POW5.iter().enumerate() {
            let q = MIN_Q + i as i32;
            let c = (u128::from(hi) << 64) | u128::from(lo);
            assert!(c >> 127 == 1, "5^{q}: top bit not set");
            let big_c = Big::from_u128(c);
            let c1 = Big::from_u128(c + 1);
            if q >= 0 {
                let p = Big::pow5(q as u32);
                let bits = p.bits() as i32;
                // 5^q has `bits` bits; c keeps its top 128.
                let (left, mid, right) = if bits <= 128 {
                    let s = (128 - bits) as u32;
                    (big_c.clone(), p.shl(s), c1.clone())
                } else {
                    let s = (bits - 128) as u32;
                    (big_c.shl(s), p.clone(), c1.shl(s))
                };
                assert!(!mid.less(&left) && mid.less(&right), "5^{q}");
            } else {
                let p = Big::pow5(q.unsigned_abs());
                let z = p.bits();
                let (b, k) = if q >= -27 {
                    (z + 127, 0)
                } else {
                    (2 * z + 128, z + 1)
                };
                let two_b = one.shl(b);
                // (c 2^k - 1) p and ((c + 1) 2^k - 1) p, by subtracting p.
                let low = big_c.shl(k).mul(&p);
                let high = c1.shl(k).mul(&p);
                // low - p <= 2^b  <=>  low <= 2^b + p, likewise for high.
                let two_b_p = add(&two_b, &p);
                assert!(!two_b_p.less(&low), "5^{q}: entry too large");
                assert!(two_b_p.less(&high), "5^{q}: entry too small");
            }
        }
    }

    fn add(a: &Big, b: &Big) -> Big {
        let n = a.0.len().max(b.0.len()) + 1;
        let mut out = vec![0u32; n];
        let mut carry = 0u64;
        for (i, slot) in out.iter_mut().enumerate() {
            let t =
                u64::from(*a.0.get(i).unwrap_or(&0)) + u64::from(*b.0.get(i).unwrap_or(&0)) + carry;
            *slot = t as u32;
            carry = t >> 32;
        }
        Big(out).trim()
    }

    #[test]
    fn eight_digits_and_stops() {
        let word = |s: &[u8; 8]| u64::from_le_bytes(*s) ^ ZEROS;
        assert_eq!(eight_digits(word(b"12345678")), 12_345_678);
        assert_eq!(eight_digits(word(b"00000009")), 9);
        assert_eq!(stops(word(b"12345678")), 8);
        assert_eq!(stops(word(b"123,5678")), 3);
        assert_eq!(stops(word(b"/2345678")), 0);
        assert_eq!(stops(word(b"1234567:")), 7);
        assert_eq!(stops(word(b"12\xff45678")), 2);
        assert_eq!(eight_digits(leading(word(b"123,5678"), 3)), 123);
        assert_eq!(leading(word(b",2345678"), 0), 0);
        let sixteen = |s: &[u8; 16]| {
            let (a, b) = s.split_at(8);
            sixteen_digits(word(a.try_into().unwrap()), word(b.try_into().unwrap()))
        };
        if cfg!(all(target_arch = "x86_64", target_feature = "sse2")) {
            assert_eq!(sixteen(b"1234567890123456"), Some(1_234_567_890_123_456));
            assert_eq!(sixteen(b"9999999999999999"), Some(9_999_999_999_999_999));
            assert_eq!(sixteen(b"0000000000000001"), Some(1));
        }
        assert_eq!(sixteen(b"123456789012345,"), None);
        assert_eq!(sixteen(b":234567890123456"), None);
        assert_eq!(sixteen(b"12345678/0123456"), None);
    }
}
