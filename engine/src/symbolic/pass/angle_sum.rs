//! Pass: fold sums of products back into sin and cos of angle sums and differences.
//!
//! The angle-sum identities, read right to left:
//!
//! - sin a cos b + cos a sin b = sin(a + b), sin a cos b - cos a sin b = sin(a - b)
//! - cos a cos b - sin a sin b = cos(a + b), cos a cos b + sin a sin b = cos(a - b)
//!
//! each with a common cofactor. This is what turns the reduced matrix at
//! gimbal lock into entries of phi + psi or phi - psi (the matrix after
//! eq. 1.9 of the reference notes (docs/CONVENTIONS.md)).

use super::collect;
use crate::symbolic::angle::Arg;
use crate::symbolic::poly::Poly;
use crate::symbolic::term::{Factor, Monomial, Term};

/// Runs the pass on a polynomial (collected first), until no pair is left.
pub fn run(p: &Poly) -> Poly {
    let mut p = collect::run(p);
    while let Some(next) = step(&p) {
        p = collect::run(&next);
    }
    p
}

/// A trigonometric term of `sign` times sin or cos of `arg`, canonicalised.
fn trig(coef: i64, rest: &Monomial, sine: bool, arg: Arg, negated: bool) -> Term {
    if arg.is_zero() {
        // sin 0 = 0, cos 0 = 1.
        return Term::new(if sine { 0 } else { coef }, rest.clone());
    }
    let (coef, f) = if sine {
        (if negated { -coef } else { coef }, Factor::Sin(arg))
    } else {
        (coef, Factor::Cos(arg))
    };
    Term::new(coef, rest.times(&f, 1))
}

fn step(p: &Poly) -> Option<Poly> {
    for (i, t) in p.terms.iter().enumerate() {
        let factors: Vec<&Factor> = t.mono.powers().map(|(f, _)| f).collect();
        for f in &factors {
            for g in &factors {
                let (Some(a), Some(b)) = (f.arg(), g.arg()) else {
                    continue;
                };
                if a == b {
                    continue;
                }
                let rest = t.mono.without(f, 1)?.without(g, 1)?;
                // Which identity, and the partner monomial it needs.
                let (sine, partner) = match (f, g) {
                    (Factor::Sin(_), Factor::Cos(_)) => (
                        true,
                        rest.times(&Factor::Cos(a.clone()), 1)
                            .times(&Factor::Sin(b.clone()), 1),
                    ),
                    // a < b so each cos-cos pair is tried once.
                    (Factor::Cos(_), Factor::Cos(_)) if a < b => (
                        false,
                        rest.times(&Factor::Sin(a.clone()), 1)
                            .times(&Factor::Sin(b.clone()), 1),
                    ),
                    _ => continue,
                };
                let Some(j) = p
                    .terms
                    .iter()
                    .position(|u| u.mono == partner && u.coef.abs() == t.coef.abs())
                else {
                    continue;
                };
                let same = p.terms[j].coef == t.coef;
                // sin: equal signs give a + b; cos: opposite signs give a + b.
                let sign = if sine == same { 1 } else { -1 };
                let (arg, negated) = a.combine(b, sign);
                let new = trig(t.coef, &rest, sine, arg, negated);
                return Some(super::replace_pair(p, i, j, new));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::{Angle, Env};

    fn s(a: Angle) -> Poly {
        Poly::sin(a)
    }
    fn c(a: Angle) -> Poly {
        Poly::cos(a)
    }
    const A: Angle = Angle::A1;
    const B: Angle = Angle::A3;

    fn sum_arg(sign: i32) -> Arg {
        Arg::angle(A).combine(&Arg::angle(B), sign).0
    }

    #[test]
    fn sine_of_sum_and_difference() {
        let p = s(A).mul(&c(B)).add(&c(A).mul(&s(B)));
        assert_eq!(run(&p), Poly::factor(Factor::Sin(sum_arg(1))));
        let q = s(A).mul(&c(B)).sub(&c(A).mul(&s(B)));
        assert_eq!(run(&q), Poly::factor(Factor::Sin(sum_arg(-1))));
        // cos a sin b - sin a cos b = -sin(a - b): the sign moves out.
        let r = c(A).mul(&s(B)).sub(&s(A).mul(&c(B)));
        assert_eq!(run(&r), Poly::factor(Factor::Sin(sum_arg(-1))).neg());
    }

    #[test]
    fn cosine_of_sum_and_difference() {
        let p = c(A).mul(&c(B)).sub(&s(A).mul(&s(B)));
        assert_eq!(run(&p), Poly::factor(Factor::Cos(sum_arg(1))));
        let q = c(A).mul(&c(B)).add(&s(A).mul(&s(B))).neg();
        assert_eq!(run(&q), Poly::factor(Factor::Cos(sum_arg(-1))).neg());
    }

    #[test]
    fn keeps_cofactor_and_value() {
        let t = Poly::entry(1, 2);
        let p = t.mul(&s(A).mul(&c(B)).add(&c(A).mul(&s(B)))).scale(-2);
        let r = run(&p);
        assert_eq!(r.terms.len(), 1);
        assert_eq!(r.terms[0].coef, -2);
        let mut env = Env::angles([0.3, 0.0, -1.4]);
        env.entries[1][2] = 0.7;
        assert!((r.eval(&env) - p.eval(&env)).abs() < 1e-15);
    }

    #[test]
    fn leaves_mismatched_pairs() {
        // 2 sin a cos b + cos a sin b is not an angle sum.
        let p = s(A).mul(&c(B)).scale(2).add(&c(A).mul(&s(B)));
        assert_eq!(run(&p), collect::run(&p));
        // sin a cos a is left alone (same argument).
        let q = s(A).mul(&c(A));
        assert_eq!(run(&q), collect::run(&q));
    }
}
