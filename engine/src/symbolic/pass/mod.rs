//! Simplification passes over polynomials, each a small rewrite with its own tests.
//!
//! They are chained here; every pass returns a collected (canonical)
//! polynomial. The passes sit above the types they rewrite
//! ([`super::poly`], [`super::term`]), which never import them.

pub mod angle_sum;
pub mod collect;
pub mod pythagorean;

use super::poly::Poly;
use super::term::Term;

/// Collect like terms, then apply sin^2 + cos^2 = 1 until nothing changes.
pub fn simplify(p: &Poly) -> Poly {
    pythagorean::run(&collect::run(p))
}

/// [`simplify`], then fold angle sums and differences: the form wanted for a
/// reduced matrix at gimbal lock.
pub fn simplify_with_angle_sums(p: &Poly) -> Poly {
    angle_sum::run(&simplify(p))
}

/// `p` with terms `i` and `j` replaced by `new`: the shape of every
/// pairwise rewrite.
fn replace_pair(p: &Poly, i: usize, j: usize, new: Term) -> Poly {
    let mut terms: Vec<Term> = p
        .terms
        .iter()
        .enumerate()
        .filter(|(k, _)| *k != i && *k != j)
        .map(|(_, u)| u.clone())
        .collect();
    terms.push(new);
    Poly::from_terms(terms)
}
