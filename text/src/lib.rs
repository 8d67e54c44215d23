//! Fast `f64` text for line-oriented numeric streams: the number codec of
//! `rotseq compose` and `rotseq decompose`, which read and write millions
//! of lines of numbers a second.
//!
//! - [`decimal`]: numbers in. A decimal parser for the usual field (up to
//!   19 significant digits, a moderate exponent) that gives bit for bit
//!   what `str::parse::<f64>` gives and declines everything else.
//! - [`number`]: numbers out. Every `f64` in the shortest decimal text that
//!   parses back to it, in the notation of Rust's `{}` (`Display`).
//! - [`parse`]: the line format: fields separated by commas and/or
//!   whitespace, blank and `#` comment lines skipped, and why a line is
//!   refused ([`parse::LineError`]).
//!
//! The crate knows nothing of rotations: the `rotseq` command line wires it
//! to the rotation library.
//!
//! ```
//! use rotseq_text::{number, parse};
//!
//! let values = parse::parse_numbers::<3>(b"0.5, -1e-3 2\n").unwrap();
//! assert_eq!(values, [0.5, -0.001, 2.0]);
//!
//! // Written back as `{}` writes them, `,`-separated, then the line end.
//! let end = number::LineEnd::new(b"\n").unwrap();
//! let mut out = Vec::new();
//! number::write_line(&mut out, &values, &end);
//! assert_eq!(out, b"0.5,-0.001,2\n");
//! ```
#![deny(missing_docs)]

pub mod decimal;
pub mod number;
pub mod parse;
#[cfg(test)]
mod test_rng;
