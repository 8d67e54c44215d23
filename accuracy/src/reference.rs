//! The high-precision reference: rotation matrices computed with
//! astro-float at 128 bits and rounded once to the measured precision.
//!
//! Why astro-float: it is pure Rust (builds with rustc alone, where `rug`
//! needs GMP and m4), it has sine and cosine at any precision with a
//! chosen rounding mode, and because the precision is a parameter the
//! reference can be checked against itself: the test
//! `reference_is_stable_in_precision` rounds the same matrices from 128
//! and 256 bits and requires identical results. 128 bits leave 75 bits of
//! margin over f64. A double-double type would have about 106 bits, also
//! enough, but a fixed precision gives no such self-check of its sine and
//! cosine, which are the part of the reference that matters.

use crate::matrices::{self, Ring};
use crate::{Case, M3, Prec};
use astro_float::{BigFloat, Consts, RoundingMode};

/// Working precision of the reference, in bits.
pub const BITS: usize = 128;
const RM: RoundingMode = RoundingMode::ToEven;

/// A high-precision float and the precision its operations round to.
#[derive(Clone, Debug)]
pub struct Big(pub BigFloat, pub usize);

impl Ring for Big {
    // 0 and 1 are exact at any precision; sums and products take the
    // larger precision of their operands.
    fn zero() -> Self {
        Big(BigFloat::from_f64(0.0, BITS), 0)
    }
    fn one() -> Self {
        Big(BigFloat::from_f64(1.0, BITS), 0)
    }
    fn add(&self, b: &Self) -> Self {
        let p = self.1.max(b.1).max(BITS);
        Big(self.0.add(&b.0, p, RM), p)
    }
    fn mul(&self, b: &Self) -> Self {
        let p = self.1.max(b.1).max(BITS);
        Big(self.0.mul(&b.0, p, RM), p)
    }
    fn neg(&self) -> Self {
        Big(self.0.neg(), self.1)
    }
}

/// Reusable constants cache of astro-float (pi and friends).
pub struct Reference {
    cc: Consts,
}

impl Default for Reference {
    fn default() -> Self {
        Reference::new()
    }
}

impl Reference {
    /// A fresh cache.
    pub fn new() -> Reference {
        Reference {
            cc: Consts::new().expect("astro-float constants cache"),
        }
    }

    /// The exact rotation of `angles` (given exactly as `T` values) in
    /// `case`'s form, each entry correctly rounded to `T`.
    pub fn compose<T: Prec>(&mut self, case: Case, angles: [T; 3]) -> M3<T> {
        self.compose_at(case, angles, BITS)
    }

    /// [`Reference::compose`] at `bits` of precision (at least [`BITS`]).
    pub fn compose_at<T: Prec>(&mut self, case: Case, angles: [T; 3], bits: usize) -> M3<T> {
        let sc = angles.map(|a| {
            let x = BigFloat::from_f64(a.to_f64(), bits);
            (
                Big(x.sin(bits, RM, &mut self.cc), bits),
                Big(x.cos(bits, RM, &mut self.cc), bits),
            )
        });
        let m = matrices::compose_sc(case.kind, case.form, sc);
        matrices::map(&m, |b| round::<T>(&b.0))
    }
}

/// `x` rounded to `T`. astro-float prints its full 128-bit value in
/// decimal (about 39 digits) and Rust's float parser rounds that decimal
/// correctly; the decimal cut can only matter within 1e-38 relative of a
/// rounding boundary.
fn round<T: Prec>(x: &BigFloat) -> T {
    if x.is_zero() {
        return T::ZERO;
    }
    T::parse_decimal(&x.to_string())
}
