//! Pass: sin^2(x) + cos^2(x) = 1.
//!
//! Finds two terms with the same coefficient whose monomials are
//! `rest * sin^2(x)` and `rest * cos^2(x)` and replaces them by
//! `coef * rest`; repeats until no pair is left.

use super::collect;
use crate::symbolic::poly::Poly;
use crate::symbolic::term::{Factor, Term};

/// Runs the pass on a polynomial (collected first).
pub fn run(p: &Poly) -> Poly {
    let mut p = collect::run(p);
    while let Some(next) = step(&p) {
        p = collect::run(&next);
    }
    p
}

fn step(p: &Poly) -> Option<Poly> {
    for (i, t) in p.terms.iter().enumerate() {
        for (f, power) in t.mono.powers() {
            let Factor::Sin(arg) = f else { continue };
            if power < 2 {
                continue;
            }
            let rest = t.mono.without(f, 2)?;
            let partner = rest.times(&Factor::Cos(arg.clone()), 2);
            let found = p
                .terms
                .iter()
                .position(|u| u.coef == t.coef && u.mono == partner);
            if let Some(j) = found {
                return Some(super::replace_pair(p, i, j, Term::new(t.coef, rest)));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::{Angle, Env};

    #[test]
    fn folds_nested_identities() {
        // c2^2 c1^2 + c2^2 s1^2 + s2^2 = 1, as in a row of R R^T.
        let c1 = Poly::cos(Angle::A1);
        let s1 = Poly::sin(Angle::A1);
        let c2 = Poly::cos(Angle::A2);
        let s2 = Poly::sin(Angle::A2);
        let p = c2
            .mul(&c2)
            .mul(&c1.mul(&c1))
            .add(&c2.mul(&c2).mul(&s1.mul(&s1)))
            .add(&s2.mul(&s2));
        assert_eq!(run(&p), Poly::constant(1));
    }

    #[test]
    fn leaves_unpaired_terms() {
        let s1 = Poly::sin(Angle::A1);
        let c1 = Poly::cos(Angle::A1);
        // 2 s^2 + c^2 = 1 + s^2: coefficients differ, so only part folds.
        let p = s1.mul(&s1).scale(2).add(&c1.mul(&c1));
        let r = run(&p);
        assert_eq!(r, collect::run(&p));
        let env = Env::angles([0.7, 0.0, 0.0]);
        assert!((r.eval(&env) - p.eval(&env)).abs() < 1e-15);
        // s^2 + c^2 with a common factor t12.
        let t = Poly::entry(0, 1);
        let q = t.mul(&s1.mul(&s1)).add(&t.mul(&c1.mul(&c1)));
        assert_eq!(run(&q), t);
    }

    #[test]
    fn folds_with_rate_symbols_in_the_cofactor() {
        // c2 s1^2 dphi + c2 c1^2 dphi = c2 dphi, as in a product T dT^T:
        // the rate symbol is part of the common rest like any factor.
        use crate::symbolic::term::Symbol;
        let s1 = Poly::sin(Angle::A1);
        let c1 = Poly::cos(Angle::A1);
        let k = Poly::cos(Angle::A2).mul(&Poly::sym(Symbol::Rate(Angle::A1)));
        let p = k.mul(&s1.mul(&s1)).add(&k.mul(&c1.mul(&c1)));
        assert_eq!(run(&p), collect::run(&k));
    }
}
