//! 3x3 matrices of polynomials, with a simplifying product and transpose.

use super::pass;
use super::poly::Poly;

/// A 3x3 matrix of polynomials, row-major: `rows[i][j]` is t_{i+1, j+1}.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Mat3 {
    /// The entries, row-major.
    pub rows: [[Poly; 3]; 3],
}

impl Mat3 {
    /// Builds a matrix from a function of (row, column).
    pub fn from_fn(f: impl Fn(usize, usize) -> Poly) -> Mat3 {
        Mat3 {
            rows: std::array::from_fn(|i| std::array::from_fn(|j| f(i, j))),
        }
    }

    /// The identity.
    pub fn identity() -> Mat3 {
        Mat3::from_fn(|i, j| Poly::constant(i64::from(i == j)))
    }

    /// The generic matrix whose entries are the symbols t11..t33.
    pub fn entries() -> Mat3 {
        Mat3::from_fn(Poly::entry)
    }

    /// Matrix product, each entry simplified (collected, sin^2 + cos^2 = 1).
    pub fn mul(&self, other: &Mat3) -> Mat3 {
        Mat3::from_fn(|i, j| {
            let mut acc = Poly::zero();
            for k in 0..3 {
                acc = acc.add(&self.rows[i][k].mul(&other.rows[k][j]));
            }
            pass::simplify(&acc)
        })
    }

    /// Transpose.
    pub fn transpose(&self) -> Mat3 {
        Mat3::from_fn(|i, j| self.rows[j][i].clone())
    }

    /// Applies a polynomial rewrite to every entry.
    pub fn map(&self, f: impl Fn(&Poly) -> Poly) -> Mat3 {
        Mat3::from_fn(|i, j| f(&self.rows[i][j]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::{Angle, Env};

    #[test]
    fn product_matches_numeric_product() {
        let a = Mat3::from_fn(|i, j| {
            if (i + j) % 2 == 0 {
                Poly::sin(Angle::A1)
            } else {
                Poly::cos(Angle::A3).scale(i as i64 - 1)
            }
        });
        let b = a.transpose();
        let env = Env::angles([0.2, 0.0, 1.3]);
        let (na, nb, nab) = (a.eval(&env), b.eval(&env), a.mul(&b).eval(&env));
        for i in 0..3 {
            for j in 0..3 {
                let want: f64 = (0..3).map(|k| na[i][k] * nb[k][j]).sum();
                assert!((nab[i][j] - want).abs() < 1e-14);
            }
        }
        assert_eq!(Mat3::identity().mul(&a), a.map(pass::simplify));
    }
}
