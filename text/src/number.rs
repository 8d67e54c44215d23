//! Numbers out: every `f64` `rotseq compose` and `decompose` write, in the
//! shortest decimal form that parses back to the same value, in the
//! notation of Rust's `{}` (`Display`): plain digits, never an exponent
//! (`1e-7` is written `0.0000001`), no trailing `.0` (`1.0` is `1`), and
//! `-0` written as `0`.
//!
//! Why not `write!(out, "{v}")`: that spent 990 instructions a value (a
//! third of `rotseq decompose`'s time); zmij's digits cost 220. zmij writes
//! them in its own notation (`1.0`, `1e-7`, `1.5e+300`), so this module
//! moves the decimal point to where `{}` puts it. The digits are the same
//! as `{}`'s (both are the shortest that round-trip and, of those, the
//! nearest to the exact value) except on an exact tie between two nearest
//! candidates, where the two round differently: those values, and any
//! value of magnitude at least 2^26 (where a tie or an interval boundary
//! could be a short decimal), are written with `{}` itself. The test
//! `same_as_display_on_millions` compares the two on random and adversarial
//! values.

use std::io::Write as _;

/// From this magnitude (2^26) on, a value is left to `{}`: below it, the
/// half-way points between neighbouring `f64`s have at least 28 binary
/// fraction digits, so their exact decimal expansion is at least 20 digits
/// long and never one of the (at most 17-digit) candidates.
const DISPLAY_FROM: f64 = (1u64 << 26) as f64;

/// Appends `v` as `{}` would write `v + 0.0` (so `-0` is `0`).
// Inlined into the record loop: the call's saved registers cost compose
// 54 instructions a line (callgrind).
#[inline]
pub fn write_shortest(out: &mut Vec<u8>, v: f64) {
    // Adding +0.0 turns -0.0 into +0.0 and leaves every other value, NaN
    // aside, as it is.
    let v = v + 0.0;
    // The usual value (an angle, a sine): zmij's plain notation is `{}`'s
    // unless it is an integer (`.0`) or a tie is possible.
    let mut buffer = zmij::Buffer::new();
    if let Some(text) = plain_text(&mut buffer, v) {
        let start = out.len();
        out.resize(start + MAX_TEXT, 0);
        let room: &mut [u8; MAX_TEXT] = (&mut out[start..])
            .try_into()
            .expect("MAX_TEXT bytes were added");
        copy_short(room, text);
        out.truncate(start + text.len());
        return;
    }
    write_other(out, v);
}

/// The most bytes a line's end (`,LABEL\n` or `\n`) may take to be
/// copied with one fixed-size move by [`write_line`]; longer ends (never
/// the usual `,none\n`) are appended as a slice.
pub const SHORT_END: usize = 16;

/// The end of an output line after its last value, padded to
/// [`SHORT_END`] bytes so that it is copied with one fixed-size move
/// rather than a `memcpy` call of a variable length.
#[derive(Clone, Copy, Debug)]
pub struct LineEnd {
    bytes: [u8; SHORT_END],
    len: usize,
}

impl LineEnd {
    /// The end `text` (`,none\n`, `\n`); if longer than [`SHORT_END`],
    /// `None` (then [`write_line_long`]).
    pub fn new(text: &[u8]) -> Option<LineEnd> {
        let mut bytes = [0u8; SHORT_END];
        bytes.get_mut(..text.len())?.copy_from_slice(text);
        Some(LineEnd {
            bytes,
            len: text.len(),
        })
    }
}

/// Room for one value written by the fast path, and the `,` after it.
const ROOM: usize = MAX_TEXT + 1;

/// Appends `values` ([`write_shortest`] each), `,`-separated, then `end`.
///
/// Why not `write_shortest` in a loop: the room of the whole line is made
/// once (one capacity check and fixed-size stores) rather than once per
/// value and per separator; measured in the commit that added it.
#[inline(always)]
pub fn write_line<const N: usize>(out: &mut Vec<u8>, values: &[f64; N], end: &LineEnd) {
    let start = out.len();
    let full = N * ROOM + SHORT_END;
    out.resize(start + full, 0);
    let mut at = start;
    for &v in values {
        // Adding +0.0 turns -0.0 into +0.0 and leaves every other value,
        // NaN aside, as it is.
        let v = v + 0.0;
        let mut buffer = zmij::Buffer::new();
        match plain_text(&mut buffer, v) {
            Some(text) => {
                let room: &mut [u8; MAX_TEXT] = (&mut out[at..at + MAX_TEXT])
                    .try_into()
                    .expect("the room of the line was made above");
                copy_short(room, text);
                at += text.len();
            }
            None => {
                // Rare (zero, integers, ties, tiny or huge values): written
                // as a slice, then the room of the rest made again.
                out.truncate(at);
                write_other(out, v);
                at = out.len();
                out.resize(at + full, 0);
            }
        }
        out[at] = b',';
        at += 1;
    }
    // The last `,` is where the end goes.
    at -= 1;
    out[at..at + SHORT_END].copy_from_slice(&end.bytes);
    out.truncate(at + end.len);
}

/// [`write_line`] with an end longer than [`SHORT_END`] (a long lock
/// label): the values, then `end` appended.
pub fn write_line_long<const N: usize>(out: &mut Vec<u8>, values: &[f64; N], end: &[u8]) {
    for (i, &v) in values.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        write_shortest(out, v);
    }
    out.extend_from_slice(end);
}

/// zmij's text of `v` (`v + 0.0` already) when it is `{}`'s: the usual
/// value, in zmij's plain range, no integer (`.0`) and no tie possible.
#[inline(always)]
fn plain_text(buffer: &mut zmij::Buffer, v: f64) -> Option<&[u8]> {
    let magnitude = v.abs();
    if (PLAIN_FROM..DISPLAY_FROM).contains(&magnitude) && beyond_27_fraction_bits(v) {
        let text = buffer.format_finite(v).as_bytes();
        if !text.ends_with(b".0") {
            return Some(text);
        }
    }
    None
}

/// Whether `v` (normal, `PLAIN_FROM <= |v| < DISPLAY_FROM`) has more than
/// 27 binary fraction digits, so that no tie is possible and it is no
/// integer ([`exact_digits`] is `None` and the text has no `.0`): one mask
/// test where [`exact_digits`] counts trailing zeros. With `k = 1048 -
/// biased exponent`, the bits of weight below 2^-27 are the lowest `k` of
/// the significand (0 <= k <= 42 in that range).
#[inline(always)]
fn beyond_27_fraction_bits(v: f64) -> bool {
    let bits = v.to_bits();
    // Saturating: out of the range (never, by the caller's test) it says
    // false, which only sends `v` to the general path.
    let k = 1048u32.saturating_sub(((bits >> 52) & 0x7ff) as u32);
    bits & ((1u64 << k) - 1) != 0
}

/// From this magnitude (10^-5) up to [`DISPLAY_FROM`], zmij writes plain
/// notation (its fixed range of decimal exponents, -5..=15), as `{}` does.
const PLAIN_FROM: f64 = 1e-5;

/// The most bytes zmij writes for an `f64` (its buffer's size).
const MAX_TEXT: usize = 24;

/// Copies `text` (at most [`MAX_TEXT`] bytes) to the start of `dst` with
/// fixed-size copies: two
/// overlapping 16- or 8-byte moves rather than a `memcpy` call, which cost
/// about 28 instructions a value (callgrind).
#[inline(always)]
fn copy_short(dst: &mut [u8; MAX_TEXT], text: &[u8]) {
    let len = text.len();
    if len >= 16 {
        dst[..16].copy_from_slice(&text[..16]);
        dst[len - 16..len].copy_from_slice(&text[len - 16..]);
    } else if len >= 8 {
        dst[..8].copy_from_slice(&text[..8]);
        dst[len - 8..len].copy_from_slice(&text[len - 8..]);
    } else {
        dst[..len].copy_from_slice(text);
    }
}

/// [`write_shortest`] for every other value: zero, integers, magnitudes
/// outside [`PLAIN_FROM`]..[`DISPLAY_FROM`], possible ties, NaN, infinities.
#[inline(never)]
fn write_other(out: &mut Vec<u8>, v: f64) {
    if v.is_nan() || v.abs() >= DISPLAY_FROM {
        // Large, infinite or NaN (never produced from valid input): `{}`.
        let _ = write!(out, "{v}");
        return;
    }
    let mut buffer = zmij::Buffer::new();
    let text = buffer.format_finite(v).as_bytes();
    // An exponent (`e-7`, `e+21`, `e-324`) starts 3 to 5 bytes from the
    // end; looking only there saves a scan of the digits.
    let len = text.len();
    let e_at = |k: usize| len.checked_sub(k).filter(|&i| text[i] == b'e');
    let Some(exp_at) = e_at(4).or_else(|| e_at(3)).or_else(|| e_at(5)) else {
        // Plain notation: the same as `{}` but for `.0` after an integer.
        let plain = text.strip_suffix(b".0").unwrap_or(text);
        if exact_digits(v).is_some_and(|exact| exact > significant_digits(plain)) {
            let _ = write!(out, "{v}");
        } else {
            out.extend_from_slice(plain);
        }
        return;
    };
    // `[-]D[.DDD]e[+-]X`: the digits, then the point moved X places.
    let (mantissa, exponent) = (&text[..exp_at], &text[exp_at + 1..]);
    let (negative, mantissa) = match mantissa.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, mantissa),
    };
    let mut digits = [0u8; 20];
    let mut n = 0;
    for &b in mantissa {
        if b != b'.' {
            digits[n] = b;
            n += 1;
        }
    }
    let digits = &digits[..n];
    if exact_digits(v).is_some_and(|exact| exact > n) {
        let _ = write!(out, "{v}");
        return;
    }
    let (exp_negative, exp_digits) = match exponent.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, exponent),
    };
    let magnitude = exp_digits
        .iter()
        .fold(0i32, |acc, &d| acc * 10 + i32::from(d - b'0'));
    // Digits before the decimal point: one in zmij's mantissa, moved by X.
    let point = 1 + if exp_negative { -magnitude } else { magnitude };
    if negative {
        out.push(b'-');
    }
    if point <= 0 {
        out.extend_from_slice(b"0.");
        out.resize(out.len() + point.unsigned_abs() as usize, b'0');
        out.extend_from_slice(digits);
    } else if point as usize >= n {
        out.extend_from_slice(digits);
        out.resize(out.len() + point as usize - n, b'0');
    } else {
        let (whole, fraction) = digits.split_at(point as usize);
        out.extend_from_slice(whole);
        out.push(b'.');
        out.extend_from_slice(fraction);
    }
}

/// How many significant digits plain notation holds (`0.00123`: 3).
fn significant_digits(plain: &[u8]) -> usize {
    let digits = plain.iter().filter(|b| b.is_ascii_digit()).count();
    let leading = plain
        .iter()
        .take_while(|&&b| b == b'0' || b == b'.' || b == b'-')
        .filter(|&&b| b == b'0')
        .count();
    digits - leading
}

/// The length of the exact decimal expansion of `v` (finite, below
/// [`DISPLAY_FROM`]) when a tie is possible, else `None`.
///
/// `v` lies exactly half-way between two `n`-digit decimals (where zmij
/// and `{}` may round to different ones) only if its exact expansion has
/// n + 1 <= 18 digits. An integer below 2^26 is written exactly by both;
/// j binary fraction digits give an expansion at least as long as 5^j, and
/// 5^28 already has 20 digits; so only 1 <= j <= 27 is looked at. The
/// caller leaves `v` to `{}` when the expansion is longer than its digits.
// Inlined: called for every value, and a call costs as much as its body.
#[inline(always)]
fn exact_digits(v: f64) -> Option<usize> {
    let bits = v.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    // v = significand * 2^exponent exactly.
    let (significand, exponent) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), biased - 1075)
    };
    if significand == 0 {
        return None;
    }
    let zeros = significand.trailing_zeros();
    let fraction_digits = -(exponent + zeros as i32);
    if !(1..=27).contains(&fraction_digits) {
        return None;
    }
    // The exact decimal digits: odd * 5^j (< 2^53 * 5^27 < 2^116).
    let exact = u128::from(significand >> zeros) * 5u128.pow(fraction_digits as u32);
    Some(exact.ilog10() as usize + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn display(v: f64) -> String {
        format!("{}", v + 0.0)
    }

    fn ours(v: f64) -> String {
        let mut out = Vec::new();
        write_shortest(&mut out, v);
        String::from_utf8(out).unwrap()
    }

    use crate::test_rng::Rng;

    #[test]
    fn examples_in_display_notation() {
        // Expected strings written out by hand from the rules above.
        for (v, s) in [
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (-2.0, "-2"),
            (0.1, "0.1"),
            (1e-7, "0.0000001"),
            (-1.5e-10, "-0.00000000015"),
            (6.123233995736766e-17, "0.00000000000000006123233995736766"),
            (123456.75, "123456.75"),
            (1e15, "1000000000000000"),
            (1e21, "1000000000000000000000"),
            (5e-324, &format!("0.{}5", "0".repeat(323))),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
        ] {
            assert_eq!(ours(v), s, "{v:e}");
        }
    }

    #[test]
    fn ties_are_rounded_as_display_rounds_them() {
        // 1658206780088562.25 is half-way between ...562.2 and ...562.3,
        // the two nearest 17-digit candidates: `{}` writes .3 where zmij
        // and ryu write .2 (found by the comparison below).
        // (Exact: the spacing of f64 there is 0.25.)
        let v = 1_658_206_780_088_562.0 + 0.25;
        assert_eq!(ours(v), "1658206780088562.3");
        assert_eq!(ours(-v), "-1658206780088562.3");
        // Below 2^26: 0.5 + 2^-27 = 0.500000007450580596923828125 has 27
        // exact digits, more than its 17 shortest ones, so it is left to
        // `{}` (no tie here).
        let w = 0.5 + (-27f64).exp2();
        assert_eq!(exact_digits(w), Some(27));
        assert_eq!(ours(w), display(w));
        assert_eq!(exact_digits(0.5), Some(1));
        assert_eq!(exact_digits(22.5), Some(3));
        assert_eq!(exact_digits(0.1), None);
        assert_eq!(exact_digits(3.0), None);
    }

    /// The mask test of the fast path says exactly what `exact_digits`
    /// and the integer test say, across the range it is used in: random
    /// values at every exponent there, values with 20-30 fraction bits,
    /// integers, and both ends of the range.
    #[test]
    fn mask_test_matches_exact_digits() {
        let mut rng = Rng(0x0123_4567_89AB_CDEF);
        let check = |v: f64| {
            if !(PLAIN_FROM..DISPLAY_FROM).contains(&v.abs()) {
                return;
            }
            let expected = exact_digits(v).is_none() && v.fract() != 0.0;
            assert_eq!(beyond_27_fraction_bits(v), expected, "{v:e}");
        };
        for _ in 0..200_000 {
            let e = rng.below(44) as i32 - 17;
            let unit = 1.0 + (rng.next() >> 12) as f64 / (1u64 << 52) as f64;
            let v = unit * 2f64.powi(e);
            check(v);
            check(-v);
            let bits = 20 + rng.below(11) as i32;
            check((v * 2f64.powi(bits)).trunc() / 2f64.powi(bits));
            check(v.trunc());
        }
        for v in [
            PLAIN_FROM,
            DISPLAY_FROM,
            1.0,
            0.5,
            2f64.powi(-27),
            3.0 + 2f64.powi(-27),
        ] {
            for d in -3i64..=3 {
                check(f64::from_bits(v.to_bits().wrapping_add_signed(d)));
            }
        }
    }

    /// Every class of value where notation or rounding could differ:
    /// random bit patterns (all magnitudes, subnormals), random values in
    /// [-1, 1) and in degrees, powers of ten and their neighbours, the 1e15
    /// to 1e17 range where 17 digits meet the integers, integers, halves
    /// and quarters, the smallest and largest normals and subnormals.
    #[test]
    fn same_as_display_on_millions() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let mut checked = 0u64;
        let mut check = |v: f64| {
            assert_eq!(ours(v), display(v), "{v:e} (bits {:#x})", v.to_bits());
            checked += 1;
        };
        // A million random rounds in release; a fifth in debug, which is
        // ten times slower (`cargo test --workspace` still runs them).
        let rounds = if cfg!(debug_assertions) {
            200_000
        } else {
            1_000_000
        };
        for _ in 0..rounds {
            let v = f64::from_bits(rng.next());
            check(v);
            let unit = (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
            check(2.0 * unit - 1.0);
            check(360.0 * unit - 180.0);
        }
        for e in -325..=308 {
            let p = 10f64.powi(e);
            for v in [p, format!("1e{e}").parse().unwrap()] {
                let bits = v.to_bits();
                for d in 0..8 {
                    check(f64::from_bits(bits.wrapping_add(d)));
                    check(-f64::from_bits(bits.wrapping_sub(d)));
                }
            }
        }
        for i in 0..100_000u64 {
            let x = i as f64;
            for v in [
                x,
                x + 0.5,
                x / 4.0,
                x / 1024.0,
                1e15 + x / 4.0,
                1e16 + 2.0 * x,
                1e17 - 16.0 * x,
                (1u64 << 53) as f64 - x,
                DISPLAY_FROM - x / 8.0,
                f64::from_bits(i),
                f64::from_bits(0x0010_0000_0000_0000 + i - 50_000),
                f64::from_bits(0x7fef_ffff_ffff_ffff - i),
            ] {
                check(v);
                check(-v);
            }
        }
        assert!(checked > 3 * rounds + 2_000_000, "{checked}");
    }

    /// The line `write_line` writes: each value as `{}` writes it,
    /// `,`-separated, then the end.
    fn expected_line(values: &[f64], end: &str) -> String {
        let texts: Vec<String> = values.iter().map(|&v| display(v)).collect();
        texts.join(",") + end
    }

    #[test]
    fn write_line_is_display_joined() {
        let mut rng = Rng(0x2545_F491_4F6C_DD1D);
        let short = LineEnd::new(b",none\n").unwrap();
        let newline = LineEnd::new(b"\n").unwrap();
        // Longer than SHORT_END: the slice path.
        let long = ",a2=+90:difference,0123456789\n";
        assert!(LineEnd::new(long.as_bytes()).is_none());
        // Every value is drawn from the usual (fast) kind and the others
        // (zero, integers, ties, tiny, huge, NaN, infinities), so that the
        // fast and the general path alternate within a line, after
        // output already gathered.
        let specials = [
            0.0,
            -0.0,
            1.0,
            -3.0,
            0.5,
            0.125,
            1e-7,
            -6.123233995736766e-17,
            1e21,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
            0.3,
        ];
        let draw = |rng: &mut Rng| {
            let r = rng.next();
            match r % 4 {
                0 => specials[(r >> 8) as usize % specials.len()],
                1 => f64::from_bits(rng.next()),
                _ => 6.3 * ((rng.next() >> 11) as f64 / (1u64 << 53) as f64) - 3.15,
            }
        };
        for round in 0..100_000 {
            let mut out = b"previous line\n".to_vec();
            let mut expected = String::from("previous line\n");
            let three = [draw(&mut rng), draw(&mut rng), draw(&mut rng)];
            let nine: [f64; 9] = std::array::from_fn(|_| draw(&mut rng));
            match round % 3 {
                0 => {
                    write_line(&mut out, &three, &short);
                    expected += &expected_line(&three, ",none\n");
                }
                1 => {
                    write_line(&mut out, &nine, &newline);
                    expected += &expected_line(&nine, "\n");
                }
                _ => {
                    write_line_long(&mut out, &three, long.as_bytes());
                    expected += &expected_line(&three, long);
                }
            }
            assert_eq!(
                String::from_utf8(out).unwrap(),
                expected,
                "{three:?} {nine:?}"
            );
        }
    }
}
