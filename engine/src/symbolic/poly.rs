//! Polynomials: sums of terms, with raw (uncollected) arithmetic.
//!
//! Arithmetic keeps the raw expansion; the passes in [`super::pass`], which
//! sit above this module, bring a polynomial to canonical form.

use super::angle::Angle;
use super::term::{Factor, Monomial, Symbol, Term};

/// A sum of terms. Not necessarily canonical: run
/// [`pass::simplify`](super::pass::simplify) or another pass to collect it.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Poly {
    /// The terms, in the order the last operation left them.
    pub terms: Vec<Term>,
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly::default()
    }

    /// An integer constant.
    pub fn constant(c: i64) -> Poly {
        Poly::from_terms(vec![Term::new(c, Monomial::one())])
    }

    /// A single factor.
    pub fn factor(f: Factor) -> Poly {
        Poly::from_terms(vec![Term::new(1, Monomial::of(f))])
    }

    /// sin of one angle.
    pub fn sin(a: Angle) -> Poly {
        Poly::factor(Factor::sin(a))
    }

    /// cos of one angle.
    pub fn cos(a: Angle) -> Poly {
        Poly::factor(Factor::cos(a))
    }

    /// The matrix entry t_{r+1, c+1}.
    pub fn entry(r: usize, c: usize) -> Poly {
        Poly::factor(Factor::Entry(r as u8, c as u8))
    }

    /// A rate symbol.
    pub fn sym(s: Symbol) -> Poly {
        Poly::factor(Factor::Sym(s))
    }

    /// From raw terms, zero coefficients dropped.
    pub fn from_terms(terms: Vec<Term>) -> Poly {
        Poly {
            terms: terms.into_iter().filter(|t| t.coef != 0).collect(),
        }
    }

    /// Whether there are no terms (after collection this means zero).
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Sum (raw concatenation).
    pub fn add(&self, other: &Poly) -> Poly {
        let mut terms = self.terms.clone();
        terms.extend(other.terms.iter().cloned());
        Poly { terms }
    }

    /// Negation.
    pub fn neg(&self) -> Poly {
        self.scale(-1)
    }

    /// Difference.
    pub fn sub(&self, other: &Poly) -> Poly {
        self.add(&other.neg())
    }

    /// Multiplication by an integer.
    pub fn scale(&self, k: i64) -> Poly {
        Poly::from_terms(
            self.terms
                .iter()
                .map(|t| Term::new(t.coef * k, t.mono.clone()))
                .collect(),
        )
    }

    /// Product, fully expanded (every term times every term).
    pub fn mul(&self, other: &Poly) -> Poly {
        let mut terms = Vec::with_capacity(self.terms.len() * other.terms.len());
        for a in &self.terms {
            for b in &other.terms {
                terms.push(Term::new(a.coef * b.coef, a.mono.mul(&b.mono)));
            }
        }
        Poly::from_terms(terms)
    }

    /// Replaces sin(angle) and cos(angle) (the angle alone as argument) by
    /// the integers `sin` and `cos`, as at a singular middle angle.
    pub fn substitute(&self, angle: Angle, sin: i64, cos: i64) -> Poly {
        let s = Factor::sin(angle);
        let c = Factor::cos(angle);
        let terms = self
            .terms
            .iter()
            .map(|t| {
                let ps = t.mono.power(&s);
                let pc = t.mono.power(&c);
                let mono = t.mono.without(&s, ps).and_then(|m| m.without(&c, pc));
                let coef = t.coef * sin.pow(ps) * cos.pow(pc);
                Term::new(coef, mono.expect("powers were read from the monomial"))
            })
            .collect();
        Poly::from_terms(terms)
    }

    /// Whether any term mentions `angle`.
    pub fn mentions(&self, angle: Angle) -> bool {
        self.terms.iter().any(|t| t.mono.mentions(angle))
    }

    /// `Some((coef, factor))` when the polynomial is exactly `coef * factor`.
    pub fn as_single_factor(&self) -> Option<(i64, &Factor)> {
        match self.terms.as_slice() {
            [t] => {
                let mut it = t.mono.powers();
                match (it.next(), it.next()) {
                    (Some((f, 1)), None) => Some((t.coef, f)),
                    _ => None,
                }
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Env;

    #[test]
    fn product_expands_and_evaluates() {
        let p = Poly::sin(Angle::A1).add(&Poly::cos(Angle::A2));
        let q = p.mul(&p);
        assert_eq!(q.terms.len(), 4);
        let env = Env::angles([0.4, -1.1, 0.0]);
        let want = (0.4f64.sin() + (-1.1f64).cos()).powi(2);
        assert!((q.eval(&env) - want).abs() < 1e-14);
    }

    #[test]
    fn substitute_middle_angle() {
        // s1 s2 c3 + c1 s3 at a2 = pi/2 is s1 c3 + c1 s3.
        let p = Poly::sin(Angle::A1)
            .mul(&Poly::sin(Angle::A2))
            .mul(&Poly::cos(Angle::A3))
            .add(&Poly::cos(Angle::A1).mul(&Poly::sin(Angle::A3)));
        let r = p.substitute(Angle::A2, 1, 0);
        assert!(!r.mentions(Angle::A2));
        let env = Env::angles([0.3, 0.0, 0.9]);
        assert!((r.eval(&env) - 1.2f64.sin()).abs() < 1e-15);
        // At a2 = 0 the first term vanishes.
        assert_eq!(p.substitute(Angle::A2, 0, 1).terms.len(), 1);
    }
}
