//! Factors, monomials and terms: the building blocks of a polynomial.
//!
//! A factor is sin or cos of an argument, or a matrix entry t_ij; a
//! monomial is a product of powers of factors; a term is an integer times a
//! monomial.

use super::angle::{Angle, Arg};
use std::cmp::Ordering;
use std::collections::BTreeMap;

/// A factor of a monomial.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Factor {
    /// sin of an argument.
    Sin(Arg),
    /// cos of an argument.
    Cos(Arg),
    /// The matrix entry t_{row+1, col+1} (zero-based indices), the unknown
    /// of the inverse formulas.
    Entry(u8, u8),
    /// A time-dependent symbol of the rate formulas: an angle rate, an
    /// angle acceleration or an angular-velocity component.
    Sym(Symbol),
}

/// Which frame an angular-velocity component is expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum VelocityFrame {
    /// Moving (distal, body) coordinates.
    Moving,
    /// Fixed (proximal, space) coordinates.
    Fixed,
}

/// The symbols of the rate formulas, beside sin and cos of the angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Symbol {
    /// d(angle)/dt.
    Rate(Angle),
    /// d^2(angle)/dt^2.
    Accel(Angle),
    /// Component 0, 1 or 2 (x, y, z) of the angular velocity in a frame:
    /// the unknown of the inverse rate formulas.
    Omega(VelocityFrame, u8),
}

impl Factor {
    /// sin of one angle.
    pub fn sin(a: Angle) -> Factor {
        Factor::Sin(Arg::angle(a))
    }

    /// cos of one angle.
    pub fn cos(a: Angle) -> Factor {
        Factor::Cos(Arg::angle(a))
    }

    /// The argument of a trigonometric factor.
    pub fn arg(&self) -> Option<&Arg> {
        match self {
            Factor::Sin(a) | Factor::Cos(a) => Some(a),
            Factor::Entry(..) | Factor::Sym(..) => None,
        }
    }

    // Order used everywhere output is produced: trigonometric factors by
    // argument (so phi, theta, psi read in order of application, as in
    // eq. 1.9), sin before cos, then the rate symbols (so a rate formula
    // reads `sin(psi)*cos(theta)*dphi`), and matrix entries last.
    fn key(&self) -> (u8, Option<&Arg>, u8, (u8, u8), Option<Symbol>) {
        match self {
            Factor::Sin(a) => (0, Some(a), 0, (0, 0), None),
            Factor::Cos(a) => (0, Some(a), 1, (0, 0), None),
            Factor::Sym(s) => (1, None, 0, (0, 0), Some(*s)),
            Factor::Entry(r, c) => (2, None, 0, (*r, *c), None),
        }
    }
}

impl Ord for Factor {
    fn cmp(&self, other: &Self) -> Ordering {
        self.key().cmp(&other.key())
    }
}

impl PartialOrd for Factor {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// A product of powers of factors; the empty monomial is 1.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Monomial {
    powers: BTreeMap<Factor, u32>,
}

impl Monomial {
    /// The monomial 1.
    pub fn one() -> Monomial {
        Monomial::default()
    }

    /// A single factor to the first power.
    pub fn of(factor: Factor) -> Monomial {
        Monomial::one().times(&factor, 1)
    }

    /// The factors with their powers, in output order.
    pub fn powers(&self) -> impl Iterator<Item = (&Factor, u32)> {
        self.powers.iter().map(|(f, p)| (f, *p))
    }

    /// The power of `factor` (0 when absent).
    pub fn power(&self, factor: &Factor) -> u32 {
        self.powers.get(factor).copied().unwrap_or(0)
    }

    /// Total degree.
    pub fn degree(&self) -> u32 {
        self.powers.values().sum()
    }

    /// `self * factor^power`.
    pub fn times(&self, factor: &Factor, power: u32) -> Monomial {
        let mut m = self.clone();
        if power > 0 {
            *m.powers.entry(factor.clone()).or_insert(0) += power;
        }
        m
    }

    /// `self / factor^power`, or `None` when the power is not there.
    pub fn without(&self, factor: &Factor, power: u32) -> Option<Monomial> {
        let have = self.power(factor);
        if have < power {
            return None;
        }
        let mut m = self.clone();
        if have == power {
            m.powers.remove(factor);
        } else {
            m.powers.insert(factor.clone(), have - power);
        }
        Some(m)
    }

    /// Product of two monomials.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let mut m = self.clone();
        for (f, p) in &other.powers {
            *m.powers.entry(f.clone()).or_insert(0) += p;
        }
        m
    }

    /// Whether any factor mentions `angle`.
    pub fn mentions(&self, angle: Angle) -> bool {
        self.powers
            .keys()
            .any(|f| f.arg().is_some_and(|a| a.mentions(angle)))
    }
}

/// An integer coefficient times a monomial.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Term {
    /// The integer coefficient.
    pub coef: i64,
    /// The product of factors it multiplies.
    pub mono: Monomial,
}

impl Term {
    /// `coef * mono`.
    pub fn new(coef: i64, mono: Monomial) -> Term {
        Term { coef, mono }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factor_order_follows_application() {
        let mut v = vec![
            Factor::Entry(0, 1),
            Factor::cos(Angle::A3),
            Factor::sin(Angle::A2),
            Factor::cos(Angle::A1),
            Factor::sin(Angle::A1),
        ];
        v.sort();
        assert_eq!(
            v,
            vec![
                Factor::sin(Angle::A1),
                Factor::cos(Angle::A1),
                Factor::sin(Angle::A2),
                Factor::cos(Angle::A3),
                Factor::Entry(0, 1),
            ]
        );
    }

    #[test]
    fn monomial_arithmetic() {
        let s = Factor::sin(Angle::A1);
        let m = Monomial::of(s.clone()).mul(&Monomial::of(s.clone()));
        assert_eq!(m.power(&s), 2);
        assert_eq!(m.degree(), 2);
        assert_eq!(m.without(&s, 2), Some(Monomial::one()));
        assert_eq!(m.without(&s, 3), None);
    }
}
