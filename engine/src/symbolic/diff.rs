//! The time derivative of a polynomial whose angles depend on time: d/dt sin(a) = cos(a) da.
//!
//! The angles are functions of time; their rates `da` and accelerations
//! `dda` are the symbols [`Symbol::Rate`] and [`Symbol::Accel`]. The
//! product rule applies term by term. The result is raw (uncollected): run a
//! pass over it.

use super::poly::Poly;
use super::term::{Factor, Monomial, Symbol, Term};

/// Why a polynomial has no time derivative in this engine.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotDifferentiable(pub Factor);

/// The rate of an argument `sum k_i a_i`: `sum k_i da_i`.
fn arg_rate(f: &Factor) -> Poly {
    let arg = f.arg().expect("called on trigonometric factors only");
    let terms = arg
        .terms()
        .iter()
        .map(|&(a, k)| Term::new(i64::from(k), Monomial::of(Factor::Sym(Symbol::Rate(a)))))
        .collect();
    Poly::from_terms(terms)
}

/// d/dt of one factor.
fn factor_derivative(f: &Factor) -> Result<Poly, NotDifferentiable> {
    match f {
        Factor::Sin(a) => Ok(Poly::factor(Factor::Cos(a.clone())).mul(&arg_rate(f))),
        Factor::Cos(a) => Ok(Poly::factor(Factor::Sin(a.clone())).mul(&arg_rate(f)).neg()),
        Factor::Sym(Symbol::Rate(a)) => Ok(Poly::sym(Symbol::Accel(*a))),
        // No third derivatives; the matrix entries and the angular
        // velocity are data, not functions of the angles.
        Factor::Sym(_) | Factor::Entry(..) => Err(NotDifferentiable(f.clone())),
    }
}

/// d/dt of `p` by the product rule: for every factor `f^k` of a term,
/// `k f^(k-1) df` times the rest. Raw: not collected.
pub fn time_derivative(p: &Poly) -> Result<Poly, NotDifferentiable> {
    let mut out = Poly::zero();
    for t in &p.terms {
        for (f, k) in t.mono.powers() {
            let rest = t.mono.without(f, 1).expect("the factor is in the monomial");
            let head = Poly::from_terms(vec![Term::new(t.coef * i64::from(k), rest)]);
            out = out.add(&head.mul(&factor_derivative(f)?));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::{Angle, Arg, Env};

    /// The derivative against a central difference along a path whose
    /// angles move at the given rates and accelerations.
    fn check(p: &Poly) {
        let a0 = [0.3, -0.7, 1.1];
        let rates = [0.5, -1.25, 2.0];
        let accels = [0.0; 3];
        let at = |t: f64| {
            let mut e = Env::angles(std::array::from_fn(|i| a0[i] + rates[i] * t));
            e.rates = rates;
            e.accels = accels;
            e
        };
        let h = 1e-6;
        let fd = (p.eval(&at(h)) - p.eval(&at(-h))) / (2.0 * h);
        let d = time_derivative(p).unwrap();
        assert!((d.eval(&at(0.0)) - fd).abs() < 1e-8, "{d:?}");
    }

    #[test]
    fn chain_and_product_rules() {
        let s1 = Poly::sin(Angle::A1);
        let c2 = Poly::cos(Angle::A2);
        check(&s1);
        check(&c2.mul(&c2).scale(3));
        check(&s1.mul(&c2).mul(&Poly::cos(Angle::A3)).sub(&c2));
        let (sum, _) = Arg::angle(Angle::A1).combine(&Arg::angle(Angle::A3), -1);
        check(&Poly::factor(Factor::Sin(sum)));
    }

    #[test]
    fn rates_become_accelerations() {
        // d/dt (cos a2 da1) = -sin a2 da2 da1 + cos a2 dda1.
        let p = Poly::cos(Angle::A2).mul(&Poly::sym(Symbol::Rate(Angle::A1)));
        let d = time_derivative(&p).unwrap();
        let mut env = Env::angles([0.0, 0.4, 0.0]);
        env.rates = [2.0, 3.0, 0.0];
        env.accels = [5.0, 0.0, 0.0];
        let want = -(0.4f64.sin()) * 3.0 * 2.0 + 0.4f64.cos() * 5.0;
        assert!((d.eval(&env) - want).abs() < 1e-14);
        let dd = time_derivative(&d);
        assert!(matches!(
            dd,
            Err(NotDifferentiable(Factor::Sym(Symbol::Accel(_))))
        ));
        assert!(time_derivative(&Poly::entry(0, 0)).is_err());
        assert!(time_derivative(&Poly::constant(4)).unwrap().is_zero());
    }
}
