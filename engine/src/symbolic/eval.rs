//! Numeric evaluation of every symbolic type, so tests compare symbolic and numeric results directly.
//!
//! Kept apart from the types (as nalgebra keeps conversions in their own
//! files): the types and the passes that rewrite them need no numbers, and
//! this module only imports them, never the other way round.

use super::angle::Arg;
use super::matrix::Mat3;
use super::poly::Poly;
use super::term::{Factor, Monomial, Symbol, Term, VelocityFrame};

/// Numeric values for evaluation: the three angles (radians), the nine
/// matrix entries t11..t33 (row-major, zero-based) and the rate symbols.
#[derive(Clone, Copy, Debug, Default)]
pub struct Env {
    /// a1, a2, a3.
    pub angles: [f64; 3],
    /// t_ij at `entries[i-1][j-1]`.
    pub entries: [[f64; 3]; 3],
    /// da1/dt, da2/dt, da3/dt.
    pub rates: [f64; 3],
    /// The second derivatives of a1, a2, a3.
    pub accels: [f64; 3],
    /// The angular velocity in moving coordinates.
    pub omega_moving: [f64; 3],
    /// The angular velocity in fixed coordinates.
    pub omega_fixed: [f64; 3],
}

impl Env {
    /// Angles only; everything else zero.
    pub fn angles(angles: [f64; 3]) -> Env {
        Env {
            angles,
            ..Env::default()
        }
    }
}

impl Symbol {
    /// Numeric value.
    pub fn eval(&self, env: &Env) -> f64 {
        match *self {
            Symbol::Rate(a) => env.rates[a.index()],
            Symbol::Accel(a) => env.accels[a.index()],
            Symbol::Omega(VelocityFrame::Moving, i) => env.omega_moving[usize::from(i)],
            Symbol::Omega(VelocityFrame::Fixed, i) => env.omega_fixed[usize::from(i)],
        }
    }
}

impl Arg {
    /// Numeric value at the given angles (radians).
    pub fn eval(&self, angles: &[f64; 3]) -> f64 {
        self.terms()
            .iter()
            .map(|&(a, k)| f64::from(k) * angles[a.index()])
            .sum()
    }
}

impl Factor {
    /// Numeric value.
    pub fn eval(&self, env: &Env) -> f64 {
        match self {
            Factor::Sin(a) => a.eval(&env.angles).sin(),
            Factor::Cos(a) => a.eval(&env.angles).cos(),
            Factor::Entry(r, c) => env.entries[usize::from(*r)][usize::from(*c)],
            Factor::Sym(s) => s.eval(env),
        }
    }
}

impl Monomial {
    /// Numeric value.
    pub fn eval(&self, env: &Env) -> f64 {
        self.powers()
            .map(|(f, p)| f.eval(env).powi(p as i32))
            .product()
    }
}

impl Term {
    /// Numeric value.
    pub fn eval(&self, env: &Env) -> f64 {
        self.coef as f64 * self.mono.eval(env)
    }
}

impl Poly {
    /// Numeric value.
    pub fn eval(&self, env: &Env) -> f64 {
        self.terms.iter().map(|t| t.eval(env)).sum()
    }
}

impl Mat3 {
    /// Numeric value.
    pub fn eval(&self, env: &Env) -> [[f64; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| self.rows[i][j].eval(env)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Angle;

    #[test]
    fn arg_is_the_linear_combination() {
        let (d, _) = Arg::angle(Angle::A1).combine(&Arg::angle(Angle::A3), -1);
        assert_eq!(d.eval(&[0.5, 9.0, 0.25]), 0.25);
    }

    #[test]
    fn monomial_is_the_product_of_powers() {
        let s = Factor::sin(Angle::A1);
        let m = Monomial::of(s.clone()).mul(&Monomial::of(s));
        let env = Env::angles([0.3, 0.0, 0.0]);
        assert!((m.eval(&env) - 0.3f64.sin().powi(2)).abs() < 1e-15);
    }

    #[test]
    fn entries_read_the_matrix() {
        let mut env = Env::angles([0.0; 3]);
        env.entries[1][2] = 0.75;
        let p = Poly::entry(1, 2).scale(-2).add(&Poly::constant(1));
        assert_eq!(p.eval(&env), -0.5);
    }
}
