//! Pass: collect like terms.
//!
//! Adds the coefficients of equal monomials, drops zeros, and orders terms
//! canonically (higher degree first, then by the factor order), so equal
//! polynomials compare equal and print alike.

use crate::symbolic::poly::Poly;
use crate::symbolic::term::{Monomial, Term};
use std::collections::BTreeMap;

/// Runs the pass.
pub fn run(p: &Poly) -> Poly {
    let mut sums: BTreeMap<Monomial, i64> = BTreeMap::new();
    for t in &p.terms {
        *sums.entry(t.mono.clone()).or_insert(0) += t.coef;
    }
    let mut terms: Vec<Term> = sums
        .into_iter()
        .filter(|(_, c)| *c != 0)
        .map(|(m, c)| Term::new(c, m))
        .collect();
    terms.sort_by(|a, b| {
        b.mono
            .degree()
            .cmp(&a.mono.degree())
            .then_with(|| a.mono.cmp(&b.mono))
    });
    Poly { terms }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Angle;

    #[test]
    fn merges_and_cancels() {
        let s = Poly::sin(Angle::A1);
        let c = Poly::cos(Angle::A3);
        let p = s.add(&c).add(&s).sub(&c);
        let r = run(&p);
        assert_eq!(r.terms.len(), 1);
        assert_eq!(r.terms[0].coef, 2);
        assert!(run(&s.sub(&s)).is_zero());
    }

    #[test]
    fn order_is_canonical() {
        let a = Poly::cos(Angle::A1).mul(&Poly::sin(Angle::A3));
        let b = Poly::sin(Angle::A1)
            .mul(&Poly::sin(Angle::A2))
            .mul(&Poly::cos(Angle::A3));
        // Degree 3 before degree 2, whatever the input order.
        assert_eq!(run(&a.add(&b)), run(&b.add(&a)));
        assert_eq!(run(&a.add(&b)).terms[0].mono.degree(), 3);
    }
}
