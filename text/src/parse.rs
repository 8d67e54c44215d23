//! The line format of `rotseq compose` and `rotseq decompose`: numbers
//! separated by commas and/or whitespace, blank and `#` comment lines
//! skipped.
//!
//! Rules, in full:
//!
//! - A separator is a comma, a run of ASCII whitespace, or a comma with
//!   whitespace on either side; `1,0,0 0 1 0, 0,0,1` is nine fields.
//! - One trailing comma (optionally followed by whitespace) is tolerated,
//!   as spreadsheets write it; a leading comma or two commas with only
//!   whitespace between them make an empty field, which is an error.
//! - Fields are read as Rust's `f64` parser (`str::parse`) reads them
//!   (`1`, `-0.5`, `.5`, `1e-3`, `+2`), to the same values; `nan`, `inf`,
//!   `infinity` and values that overflow to infinity are refused as
//!   non-finite.
//! - A trailing `\r` (Windows line ending) is whitespace like any other.
//! - A line that is blank after trimming, or whose first non-whitespace
//!   character is `#`, is skipped. Comments after the numbers are not
//!   supported (`#` there is a non-numeric field).

use crate::decimal::{self, SEPARATOR};
use std::fmt;

/// How many characters of an offending field an error message quotes.
pub const QUOTE_CHARS: usize = 40;

/// Why one input line could not be read as numbers.
#[derive(Clone, Debug, PartialEq)]
pub enum LineError {
    /// The line is not valid UTF-8.
    InvalidUtf8 {
        /// 1-based byte offset of the first invalid byte.
        byte: usize,
    },
    /// The line is longer than the reader accepts.
    TooLong {
        /// The limit, in bytes (without the line ending).
        limit: usize,
    },
    /// A field is empty: a leading comma, or two commas in a row.
    EmptyField {
        /// 1-based number of the empty field.
        field: usize,
    },
    /// A field is not a number.
    NotANumber {
        /// 1-based field number.
        field: usize,
        /// The field, truncated to [`QUOTE_CHARS`] characters.
        text: String,
    },
    /// A field is NaN or infinite (or overflows to infinity).
    NonFinite {
        /// 1-based field number.
        field: usize,
        /// The field, truncated to [`QUOTE_CHARS`] characters.
        text: String,
        /// What it parses to: `NaN`, `inf` or `-inf`.
        value: f64,
    },
    /// The line has the wrong number of fields.
    WrongCount {
        /// Fields found.
        found: usize,
        /// Fields expected.
        expected: usize,
    },
}

impl fmt::Display for LineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LineError::InvalidUtf8 { byte } => {
                write!(
                    f,
                    "line is not valid UTF-8 (first invalid byte is byte {byte})"
                )
            }
            LineError::TooLong { limit } => write!(f, "line is longer than {limit} bytes"),
            LineError::EmptyField { field } => write!(
                f,
                "field {field} is empty (a leading comma or two commas in a row)"
            ),
            LineError::NotANumber { field, text } => {
                write!(f, "field {field} is not a number: `{text}`")
            }
            LineError::NonFinite { field, text, value } => write!(
                f,
                "field {field} is not finite: `{text}` parses as {value}; NaN and infinite values are not accepted"
            ),
            LineError::WrongCount { found, expected } => write!(
                f,
                "found {found} field{}, expected {expected}",
                if *found == 1 { "" } else { "s" }
            ),
        }
    }
}

impl std::error::Error for LineError {}

/// Whether a line carries no data: blank after trimming (including a
/// `\r`), or a comment whose first non-whitespace character is `#`.
// Inline across the crate boundary: the stream loop asks it of every line
// the in-place fast path does not read.
#[inline]
pub fn is_skippable(line: &[u8]) -> bool {
    match line.iter().position(|b| !b.is_ascii_whitespace()) {
        None => true,
        Some(i) => line[i] == b'#',
    }
}

/// `s` in at most [`QUOTE_CHARS`] characters, with `...` when cut.
fn quote(s: &str) -> String {
    match s.char_indices().nth(QUOTE_CHARS) {
        None => s.to_string(),
        Some((i, _)) => format!("{}...", &s[..i]),
    }
}

/// Parses one field (1-based number `field`) into a finite `f64`.
fn parse_field(word: &str, field: usize) -> Result<f64, LineError> {
    match word.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(value) => Err(LineError::NonFinite {
            field,
            text: quote(word),
            value,
        }),
        Err(_) => Err(LineError::NotANumber {
            field,
            text: quote(word),
        }),
    }
}

/// Parses exactly `N` finite numbers from one line (its line ending may
/// still be attached), following the rules of this module. Does not skip
/// blank or comment lines: check [`is_skippable`] first.
///
/// Fields are checked in order: the first bad field among the first `N`
/// is reported; fields past the `N`th are only counted.
///
/// A valid line is read in one pass (`fast_numbers`); any line that pass
/// does not accept is read again by the rules in full
/// (`checked_numbers`), which finds the error. The test
/// `fast_path_agrees_with_the_rules` compares the two on random lines.
pub fn parse_numbers<const N: usize>(line: &[u8]) -> Result<[f64; N], LineError> {
    match fast_numbers::<N>(line) {
        Some(values) => Ok(values),
        None => checked_numbers::<N>(line),
    }
}

/// The common case in one pass over the bytes: exactly `N` fields, each a
/// finite number, separated by whitespace with at most one comma, no comma
/// before the first and at most one after the last. `None` for anything
/// else, valid or not (then [`checked_numbers`] decides).
///
/// Every byte it accepts is ASCII (separators, and what [`decimal`] or
/// fast-float2 reads as a number), so a line it accepts is valid UTF-8;
/// both read the same grammar as `str::parse::<f64>` to the same values
/// (measured in `fast_path_agrees_with_the_rules` and in the tests of
/// [`decimal`]).
fn fast_numbers<const N: usize>(line: &[u8]) -> Option<[f64; N]> {
    let (values, end) = fast_fields::<N, false>(line)?;
    (end == line.len()).then_some(values)
}

/// The first line of `buffer` (lines, the last perhaps cut off) read as
/// `fast_numbers` reads a line: its `N` numbers and its length with the
/// `\n`. `None` when `fast_numbers` would not accept it, when its `\n`
/// is not in `buffer`, or when it is longer than `max` bytes without the
/// `\n`: then it is read as a line ([`parse_numbers`]).
///
/// Why: reading a line in place, without first finding its end with
/// `memchr` and lending it out, saves about 120 instructions a line of
/// `rotseq decompose` (callgrind). `fast_path_agrees_with_the_rules` (its
/// `check_fast_line`) compares it with [`parse_numbers`] on random lines.
pub fn fast_line<const N: usize>(buffer: &[u8], max: usize) -> Option<([f64; N], usize)> {
    if let Some((values, end)) = usual_line::<N>(buffer)
        && end <= max
    {
        return Some((values, end + 1));
    }
    fields_line::<N>(buffer, max)
}

/// [`fast_line`] by [`fast_fields`], for any line [`usual_line`] does not
/// read. Not inlined, so that its registers and constants (for the
/// other spellings) are not held across the loop of the usual line.
#[inline(never)]
fn fields_line<const N: usize>(buffer: &[u8], max: usize) -> Option<([f64; N], usize)> {
    let (values, end) = fast_fields::<N, true>(buffer)?;
    (buffer.get(end) == Some(&b'\n') && end <= max).then_some((values, end + 1))
}

/// The usual line (`{}`'s text of a sine or cosine, `D.` and up to 18
/// fraction digits, one separator (`,`, a space) between fields, `\n`
/// right after the last): its `N` values and where its `\n` is; `None`
/// for any other line, which [`fast_fields`] then reads. Where it reads a
/// line, `fast_fields` reads the same (one separator other than `\n`
/// before a non-separator is its usual separator too, its usual field
/// [`decimal::usual_field`]), so the values are the same.
///
/// Why: without the branches and constants of the other spellings the
/// loop keeps its state in registers; measured in the commit that added
/// it (callgrind).
#[inline(always)]
fn usual_line<const N: usize>(buffer: &[u8]) -> Option<([f64; N], usize)> {
    let mut values = [0.0; N];
    let mut at = 0;
    for (k, value) in values.iter_mut().enumerate() {
        let (v, used) = decimal::usual_field(buffer.get(at..)?)?;
        *value = v;
        at += used;
        if k + 1 < N {
            // One separator (a comma, or a space as in compose's usual
            // input), then the next field's first byte.
            if !IN_LINE[usize::from(*buffer.get(at)?)]
                || SEPARATOR[usize::from(*buffer.get(at + 1)?)]
            {
                return None;
            }
            at += 1;
        } else if buffer.get(at) != Some(&b'\n') {
            return None;
        }
    }
    Some((values, at))
}

/// The separators within a line: [`SEPARATOR`] without `\n`.
const IN_LINE: [bool; 256] = {
    let mut table = SEPARATOR;
    table[b'\n' as usize] = false;
    table
};

/// [`fast_numbers`]'s pass: the `N` values and where the separators after
/// the last field end (at most one comma among them). With `LINE`, `\n`
/// is not skipped as a separator, so the pass stops at the end of the
/// first line; without it, at the end of `line`.
#[inline(always)]
fn fast_fields<const N: usize, const LINE: bool>(line: &[u8]) -> Option<([f64; N], usize)> {
    let mut values = [0.0; N];
    let mut at = 0;
    for (k, value) in values.iter_mut().enumerate() {
        let (next, commas) = skip_separators::<LINE>(line, at);
        // No comma before the first field, at most one between two.
        if commas > usize::from(k > 0) || next == line.len() {
            return None;
        }
        // Our parser for the usual field (it checks the separator after
        // it), fast-float2 for any other.
        if let Some((v, used)) = decimal::parse_field(&line[next..]) {
            at = next + used;
            *value = v;
            continue;
        }
        let (v, used) = fast_float2::parse_partial::<f64, _>(&line[next..]).ok()?;
        at = next + used;
        // The field must end at a separator: `1.5x` is not `1.5`.
        if line.get(at).is_some_and(|&b| !SEPARATOR[usize::from(b)]) || !v.is_finite() {
            return None;
        }
        *value = v;
    }
    let (end, commas) = skip_separators::<LINE>(line, at);
    (commas <= 1).then_some((values, end))
}

/// The index of the first byte at or after `at` that is not a separator
/// (with `LINE`, that is not a separator or is `\n`), and how many commas
/// were passed.
#[inline(always)]
fn skip_separators<const LINE: bool>(line: &[u8], mut at: usize) -> (usize, usize) {
    let separator = if LINE { &IN_LINE } else { &SEPARATOR };
    // The usual separator, one comma, without the loop.
    if line.get(at) == Some(&b',')
        && line
            .get(at + 1)
            .is_some_and(|&b| !SEPARATOR[usize::from(b)])
    {
        return (at + 1, 1);
    }
    let mut commas = 0;
    while let Some(&b) = line.get(at) {
        if !separator[usize::from(b)] {
            break;
        }
        commas += usize::from(b == b',');
        at += 1;
    }
    (at, commas)
}

/// [`parse_numbers`] by the rules in full: split at commas, then at
/// whitespace, each field parsed with `str::parse::<f64>`.
fn checked_numbers<const N: usize>(line: &[u8]) -> Result<[f64; N], LineError> {
    let text = std::str::from_utf8(line).map_err(|e| LineError::InvalidUtf8 {
        byte: e.valid_up_to() + 1,
    })?;
    let mut values = [0.0; N];
    let mut count = 0usize;
    let mut segments = text.split(',').peekable();
    while let Some(segment) = segments.next() {
        let last = segments.peek().is_none();
        let mut words = segment.split_ascii_whitespace().peekable();
        if words.peek().is_none() {
            // The last segment: a blank line (no field at all, reported
            // by the count below) or the part after a trailing comma.
            if last {
                break;
            }
            return Err(LineError::EmptyField { field: count + 1 });
        }
        for word in words {
            count += 1;
            if count <= N {
                values[count - 1] = parse_field(word, count)?;
            }
        }
    }
    if count != N {
        return Err(LineError::WrongCount {
            found: count,
            expected: N,
        });
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p3(s: &str) -> Result<[f64; 3], LineError> {
        parse_numbers::<3>(s.as_bytes())
    }

    #[test]
    fn separators_mix() {
        assert_eq!(p3("1 2 3"), Ok([1.0, 2.0, 3.0]));
        assert_eq!(p3("1,2,3"), Ok([1.0, 2.0, 3.0]));
        assert_eq!(p3("  1 ,\t2,   3  "), Ok([1.0, 2.0, 3.0]));
        assert_eq!(p3("1,2 3\n"), Ok([1.0, 2.0, 3.0]));
        assert_eq!(p3("1,2,3\r\n"), Ok([1.0, 2.0, 3.0]));
        assert_eq!(p3("-0.5 .25 1e-3"), Ok([-0.5, 0.25, 1e-3]));
        assert_eq!(p3("+1 -0 5."), Ok([1.0, -0.0, 5.0]));
        let nine = parse_numbers::<9>(b"1,0,0 0 1 0, 0,0,1").unwrap();
        assert_eq!(nine, [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn trailing_comma_tolerated() {
        assert_eq!(p3("1,2,3,"), Ok([1.0, 2.0, 3.0]));
        assert_eq!(p3("1 2 3 , \r\n"), Ok([1.0, 2.0, 3.0]));
    }

    #[test]
    fn empty_fields_refused() {
        assert_eq!(p3(",1,2,3"), Err(LineError::EmptyField { field: 1 }));
        assert_eq!(p3("1,,2,3"), Err(LineError::EmptyField { field: 2 }));
        assert_eq!(p3("1, ,2"), Err(LineError::EmptyField { field: 2 }));
        assert_eq!(p3("1,2,3,,"), Err(LineError::EmptyField { field: 4 }));
        assert_eq!(p3(","), Err(LineError::EmptyField { field: 1 }));
    }

    #[test]
    fn wrong_count() {
        assert_eq!(
            p3("1 2"),
            Err(LineError::WrongCount {
                found: 2,
                expected: 3
            })
        );
        assert_eq!(
            p3("1 2 3 4"),
            Err(LineError::WrongCount {
                found: 4,
                expected: 3
            })
        );
        assert_eq!(
            p3(""),
            Err(LineError::WrongCount {
                found: 0,
                expected: 3
            })
        );
        // Fields past the third are counted, not parsed.
        assert_eq!(
            p3("1 2 3 x"),
            Err(LineError::WrongCount {
                found: 4,
                expected: 3
            })
        );
        let msg = p3("1").unwrap_err().to_string();
        assert_eq!(msg, "found 1 field, expected 3");
        let msg = p3("1 2 3 4").unwrap_err().to_string();
        assert_eq!(msg, "found 4 fields, expected 3");
    }

    #[test]
    fn not_a_number_is_quoted_and_truncated() {
        assert_eq!(
            p3("1 abc 3"),
            Err(LineError::NotANumber {
                field: 2,
                text: "abc".into()
            })
        );
        let long = "x".repeat(100);
        let e = p3(&format!("1 2 {long}")).unwrap_err();
        let msg = e.to_string();
        assert_eq!(
            msg,
            format!("field 3 is not a number: `{}...`", "x".repeat(40))
        );
        // Truncation respects character boundaries.
        let wide = "é".repeat(50);
        let e = p3(&wide).unwrap_err();
        assert_eq!(
            e,
            LineError::NotANumber {
                field: 1,
                text: format!("{}...", "é".repeat(40))
            }
        );
        // A trailing comment is not supported.
        assert!(matches!(
            p3("1 2 3 # note"),
            Err(LineError::WrongCount { found: 5, .. })
        ));
        assert!(matches!(
            p3("1 2 #"),
            Err(LineError::NotANumber { field: 3, .. })
        ));
    }

    #[test]
    fn non_finite_refused() {
        for (s, field) in [
            ("nan 1 2", 1),
            ("1 inf 2", 2),
            ("1 2 -Infinity", 3),
            ("1 NaN 2", 2),
            ("1e999 0 0", 1),
        ] {
            match p3(s) {
                Err(LineError::NonFinite { field: f, .. }) => assert_eq!(f, field, "{s}"),
                other => panic!("{s}: {other:?}"),
            }
        }
        let msg = p3("1 inf 2").unwrap_err().to_string();
        assert!(
            msg.contains("field 2 is not finite: `inf` parses as inf"),
            "{msg}"
        );
    }

    #[test]
    fn invalid_utf8() {
        assert_eq!(
            parse_numbers::<3>(b"1 2 \xff"),
            Err(LineError::InvalidUtf8 { byte: 5 })
        );
    }

    use crate::test_rng::Rng;

    /// The one-pass reading must give what the rules give, value for value
    /// (bit for bit) and error for error, on lines mixing every separator
    /// and field the rules name: numbers in `{}`, `{:e}` and `{:E}` form,
    /// signs, `.5`, `5.`, huge and tiny exponents, 800 digits, `inf`,
    /// `nan`, words, non-ASCII and invalid UTF-8.
    fn agree<const N: usize>(rng: &mut Rng, lines: usize) -> usize {
        let fixed = [
            "0",
            "-0",
            "+0",
            "1",
            "+2",
            "-0.5",
            ".5",
            "5.",
            "-.5e-3",
            "1e-3",
            "1E5",
            "1e",
            "1e+",
            ".",
            "+",
            "-",
            "e5",
            "1.e1",
            "1e999",
            "-1e999",
            "1e-999",
            "inf",
            "-inf",
            "Infinity",
            "infinit",
            "NaN",
            "nan",
            "+nan",
            "1_0",
            "0x10",
            "1.2.3",
            "abc",
            "#",
            "é",
            "\u{a0}",
            "1d5",
            "١",
            "00001",
            "9007199254740993",
            "2.4703282292062328e-324",
        ];
        let long = format!("0.{}", "1".repeat(800));
        let seps = [
            " ", ",", ", ", " ,", " , ", "\t", ",,", ", ,", "  ", "\r", "\x0b",
        ];
        let mut fast = 0;
        let mut lines_in_place = 0;
        for _ in 0..lines {
            let mut line = String::new();
            if rng.next().is_multiple_of(8) {
                line.push_str(rng.pick(&[",", " ", "\t", " ,"]));
            }
            let fields = N - 1 + (rng.next() % 3) as usize;
            for i in 0..fields {
                if i > 0 {
                    line.push_str(if rng.next().is_multiple_of(4) {
                        rng.pick(&seps)
                    } else {
                        ","
                    });
                }
                let v = f64::from_bits(rng.next());
                let unit = (rng.next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                let field = match rng.next() % 16 {
                    0 => format!("{v}"),
                    1 => format!("{v:e}"),
                    2 => format!("{unit:E}"),
                    3 => rng.pick(&fixed).to_string(),
                    4 if rng.next().is_multiple_of(8) => long.clone(),
                    _ => format!("{}", unit * 10f64.powi((rng.next() % 7) as i32 - 3)),
                };
                line.push_str(&field);
            }
            line.push_str(rng.pick(&["", "", "\n", "\r\n", ",", ", \n", ",,", " "]));
            let mut bytes = line.into_bytes();
            if rng.next().is_multiple_of(64) {
                let at = (rng.next() as usize) % (bytes.len() + 1);
                bytes.insert(at, 0xff);
            }
            let expected = checked_numbers::<N>(&bytes);
            let got = parse_numbers::<N>(&bytes);
            // Values bit for bit; errors by their text (NaN != NaN).
            let bits = |r: &Result<[f64; N], LineError>| {
                format!("{:?}", r.clone().map(|v| v.map(f64::to_bits)))
            };
            assert_eq!(
                bits(&got),
                bits(&expected),
                "{:?}",
                String::from_utf8_lossy(&bytes)
            );
            fast += usize::from(fast_numbers::<N>(&bytes).is_some());
            lines_in_place += check_fast_line::<N>(&bytes);
        }
        assert!(lines_in_place * 10 > fast * 9, "{lines_in_place} of {fast}");
        fast
    }

    /// [`fast_line`] on `line` (given a `\n`) followed by another line:
    /// when it decides, it read exactly that line, to [`parse_numbers`]'s
    /// values; it decides whenever [`fast_numbers`] accepts the line; and
    /// it never decides on a line cut off before its `\n` or longer than
    /// the limit. Returns whether it decided.
    fn check_fast_line<const N: usize>(line: &[u8]) -> usize {
        let mut buffer = line.to_vec();
        if !buffer.ends_with(b"\n") {
            buffer.push(b'\n');
        }
        buffer.extend_from_slice(b"1 2 3 4 5 6 7 8 9\n");
        // The first line as the reader cuts it (a `\n` may come early).
        let first = buffer.iter().position(|&b| b == b'\n').expect("a line") + 1;
        let text = String::from_utf8_lossy(&buffer).into_owned();
        let Some((values, used)) = fast_line::<N>(&buffer, usize::MAX) else {
            assert!(fast_numbers::<N>(&buffer[..first]).is_none(), "{text:?}");
            return 0;
        };
        assert_eq!(used, first, "{text:?}");
        let expected = parse_numbers::<N>(&buffer[..first]).map(|v| v.map(f64::to_bits));
        assert_eq!(Ok(values.map(f64::to_bits)), expected, "{text:?}");
        assert!(fast_line::<N>(&buffer[..first - 1], usize::MAX).is_none());
        assert!(fast_line::<N>(&buffer, first - 1).is_some());
        assert!(fast_line::<N>(&buffer, first - 2).is_none());
        1
    }

    #[test]
    fn fast_path_agrees_with_the_rules() {
        let mut rng = Rng(0x2545_F491_4F6C_DD1D);
        let lines = 100_000;
        let fast3 = agree::<3>(&mut rng, lines);
        let fast9 = agree::<9>(&mut rng, lines);
        // Not vacuous: many lines take the fast path, many do not.
        for fast in [fast3, fast9] {
            assert!(fast > lines / 50 && fast < lines / 2, "{fast3} {fast9}");
        }
        // The usual line is read in one pass.
        let row = b"0.7005725319569264,-0.5067632567377198,-0.5023834482624218,\
0.3772865995281008,-0.3345251801911644,0.8635668622837444,\
-0.6056838690967294,-0.7945337660783517,-0.04316416658951081\n";
        assert!(fast_numbers::<9>(row).is_some());
        assert!(fast_numbers::<3>(b"1 2 3\r\n").is_some());
        assert!(fast_numbers::<3>(b"1,2,3,").is_some());
        assert!(fast_numbers::<3>(b",1,2,3").is_none());
        assert!(fast_numbers::<3>(b"1,,2,3").is_none());
    }

    #[test]
    fn skippable_lines() {
        assert!(is_skippable(b""));
        assert!(is_skippable(b"\n"));
        assert!(is_skippable(b"  \t\r\n"));
        assert!(is_skippable(b"# t11 t12 t13"));
        assert!(is_skippable(b"   # comment\r\n"));
        assert!(is_skippable(b"#\xff not utf-8"));
        assert!(!is_skippable(b"1 2 3"));
        assert!(!is_skippable(b" 1 # late comment"));
        assert!(!is_skippable(b","));
    }

    /// `usual_line` against `fields_line` (the loop it stands in for) on
    /// `{}`-written lines, most with one byte changed, inserted or
    /// removed: wherever `usual_line` reads a line, `fields_line` reads
    /// the same values, bit for bit, and the same end; and every value
    /// is `str::parse`'s.
    fn usual_agrees<const N: usize>(rng: &mut Rng, lines: usize) -> usize {
        const BYTES: &[u8] = b",, \t\n\r+-.e0123456789x";
        let mut usual = 0;
        for _ in 0..lines {
            let values: [f64; N] = std::array::from_fn(|_| {
                let r = rng.next();
                let unit = (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
                match r % 8 {
                    0 => unit * 1e-3,
                    1 => (unit * 8.0).round() / 4.0,
                    2 => f64::from_bits(rng.next()),
                    _ => 2.0 * unit - 1.0,
                }
            });
            let texts: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
            let separator = [",", ",", " ", "\t"][(rng.next() % 4) as usize];
            let mut line = (texts.join(separator) + "\n").into_bytes();
            let at = (rng.next() % line.len() as u64) as usize;
            let b = BYTES[(rng.next() % BYTES.len() as u64) as usize];
            match rng.next() % 5 {
                0 => line[at] = b,
                1 => line.insert(at, b),
                2 => {
                    line.remove(at);
                }
                _ => {}
            }
            line.extend_from_slice(b"1,2,3,4,5,6,7,8,9\n");
            let text = String::from_utf8_lossy(&line).into_owned();
            let Some((values, end)) = usual_line::<N>(&line) else {
                continue;
            };
            usual += 1;
            let (expected, used) = fields_line::<N>(&line, usize::MAX).expect(&text);
            assert_eq!(
                values.map(f64::to_bits),
                expected.map(f64::to_bits),
                "{text:?}"
            );
            assert_eq!(end + 1, used, "{text:?}");
            let first = std::str::from_utf8(&line[..end]).expect(&text);
            for (field, v) in first
                .split(|c: char| c == ',' || c.is_ascii_whitespace())
                .zip(values)
            {
                assert_eq!(
                    field.parse::<f64>().map(f64::to_bits),
                    Ok(v.to_bits()),
                    "{text:?}"
                );
            }
        }
        usual
    }

    #[test]
    fn usual_line_agrees_with_the_fields_loop() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let lines = 50_000;
        let usual3 = usual_agrees::<3>(&mut rng, lines);
        let usual9 = usual_agrees::<9>(&mut rng, lines);
        // Not vacuous: many lines are usual, many are not.
        for usual in [usual3, usual9] {
            assert!(
                usual > lines / 50 && usual < lines * 9 / 10,
                "{usual3} {usual9}"
            );
        }
        // A next line follows, as in the reader's buffer (the short
        // field's path reads 18 bytes from its first digit on).
        let usual = |line: &str| usual_line::<3>(format!("{line}1,2,3,4,5,6,7,8,9\n").as_bytes());
        let row = "0.7005725319569264,-0.5067632567377198,-0.5023834482624218\n";
        assert_eq!(usual(row).map(|(_, end)| end), Some(row.len() - 1));
        assert!(usual("0.5,0.25,-0.125\n").is_some());
        assert!(usual("0.5 0.25,-0.125\n").is_some());
        assert!(usual("0.5, 0.25,-0.125\n").is_none());
        assert!(usual("0.5  0.25,-0.125\n").is_none());
        assert!(usual("0.5,0.25,-0.125 \n").is_none());
        assert!(usual("1,0.25,-0.125\n").is_none());
        assert!(usual("0.5,0.25,-0.125,\n").is_none());
        assert!(usual_line::<3>(b"0.5,0.25,-0.125").is_none());
    }
}
