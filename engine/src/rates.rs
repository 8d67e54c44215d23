//! Angular velocity, angle rates and angular acceleration of one sequence in one form, derived from its matrix.
//!
//! The definitions are those of CONVENTIONS.md, "Rates and angular
//! velocity": frame forms Q = T^T, `[w_m]x = T dT^T`, `[w_f]x = dT^T T`; vector
//! forms Q = A, `[w_f]x = dA A^T`, `[w_m]x = A^T dA`; `[w]x` is the skew matrix
//! with w = (S32, S13, S21). The engine differentiates the symbolic matrix,
//! multiplies, checks the product is skew, reads w, and reads off E_m and
//! E_f as the coefficients of the angle rates. It then finds det E and
//! checks that it is the lock factor (+-cos a2 for Cardan, +-sin a2 for
//! Euler), and builds the inverse from the cofactors with that factor kept
//! as the one divisor. Nothing is tabulated per sequence.

use crate::sequence::{Form, Rotating};
use crate::symbolic::diff::time_derivative;
use crate::symbolic::pass;
use crate::symbolic::term::Term;
use crate::symbolic::{Angle, Factor, Mat3, Poly, Symbol, VelocityFrame};

/// The three rate symbols da1, da2, da3.
pub const RATES: [Symbol; 3] = [
    Symbol::Rate(Angle::A1),
    Symbol::Rate(Angle::A2),
    Symbol::Rate(Angle::A3),
];

/// The three acceleration symbols dda1, dda2, dda3.
pub const ACCELS: [Symbol; 3] = [
    Symbol::Accel(Angle::A1),
    Symbol::Accel(Angle::A2),
    Symbol::Accel(Angle::A3),
];

/// The angle rates from an angular velocity: rate_i = whole_i + over_i /
/// lock factor, each a polynomial in the angles and the components
/// `Omega(frame, j)`. The split keeps the singular factor explicit: every
/// term of the cofactor that the lock factor divides is divided out into
/// `whole`; the rest stays over it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Inverse {
    /// The frame of the angular velocity it takes.
    pub frame: VelocityFrame,
    /// The part of each rate with no divisor.
    pub whole: [Poly; 3],
    /// The part of each rate divided by the lock factor.
    pub over: [Poly; 3],
}

/// Everything derived about rates for one sequence in one form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rates {
    /// w_m = E_m (da1, da2, da3): polynomials in the angles.
    pub e_moving: Mat3,
    /// w_f = E_f (da1, da2, da3).
    pub e_fixed: Mat3,
    /// d/dt E_m, in the angles and their rates.
    pub de_moving: Mat3,
    /// The singular factor: cos(a2) (Cardan) or sin(a2) (Euler).
    pub lock_factor: Factor,
    /// det E_m = sign * lock factor.
    pub det_moving_sign: i64,
    /// det E_f = sign * lock factor.
    pub det_fixed_sign: i64,
    /// w_m as polynomials in the angles and rates.
    pub omega_moving: [Poly; 3],
    /// w_f likewise.
    pub omega_fixed: [Poly; 3],
    /// The angle rates from w_m.
    pub from_moving: Inverse,
    /// The angle rates from w_f.
    pub from_fixed: Inverse,
    /// alpha_m = E_m (dda) + dE_m (da), in the angles, rates and accelerations.
    pub alpha_moving: [Poly; 3],
    /// alpha_f = d/dt w_f likewise.
    pub alpha_fixed: [Poly; 3],
}

/// d/dt of every entry, simplified.
fn mat_derivative(m: &Mat3) -> Result<Mat3, String> {
    let mut rows: [[Poly; 3]; 3] = Default::default();
    for (i, row) in rows.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            let d = time_derivative(&m.rows[i][j])
                .map_err(|e| format!("entry {}{} has no derivative: {:?}", i + 1, j + 1, e.0))?;
            *cell = pass::simplify(&d);
        }
    }
    Ok(Mat3 { rows })
}

/// w = (S32, S13, S21) of a matrix the passes must show is skew.
fn unskew(s: &Mat3, what: &str) -> Result<[Poly; 3], String> {
    for i in 0..3 {
        if !s.rows[i][i].is_zero() {
            return Err(format!("{what}: diagonal entry {} is not zero", i + 1));
        }
        for j in 0..i {
            if !pass::simplify(&s.rows[i][j].add(&s.rows[j][i])).is_zero() {
                return Err(format!(
                    "{what}: entries {}{} and {}{} are not opposite",
                    i + 1,
                    j + 1,
                    j + 1,
                    i + 1
                ));
            }
        }
    }
    Ok([
        s.rows[2][1].clone(),
        s.rows[0][2].clone(),
        s.rows[1][0].clone(),
    ])
}

/// The coefficients of `syms` in `p`, which must be linear and homogeneous in them.
fn coefficients(p: &Poly, syms: [Symbol; 3], what: &str) -> Result<[Poly; 3], String> {
    let mut out: [Poly; 3] = Default::default();
    for t in &p.terms {
        let found: Vec<usize> = (0..3)
            .filter(|&k| t.mono.power(&Factor::Sym(syms[k])) > 0)
            .collect();
        let [k] = found.as_slice() else {
            return Err(format!("{what}: not linear in the rates"));
        };
        let f = Factor::Sym(syms[*k]);
        let rest = t
            .mono
            .without(&f, 1)
            .filter(|r| r.power(&f) == 0)
            .ok_or_else(|| format!("{what}: not linear in the rates"))?;
        out[*k] = out[*k].add(&Poly::from_terms(vec![Term::new(t.coef, rest)]));
    }
    Ok(out.map(|p| pass::simplify(&p)))
}

/// `m v` for a vector of polynomials, simplified.
fn mat_vec(m: &Mat3, v: &[Poly; 3]) -> [Poly; 3] {
    std::array::from_fn(|i| {
        let mut acc = Poly::zero();
        for (j, x) in v.iter().enumerate() {
            acc = acc.add(&m.rows[i][j].mul(x));
        }
        pass::simplify(&acc)
    })
}

fn syms(s: [Symbol; 3]) -> [Poly; 3] {
    s.map(Poly::sym)
}

/// The determinant, expanded and simplified.
pub fn determinant(m: &Mat3) -> Poly {
    let r = &m.rows;
    let minor = |a: &Poly, b: &Poly, c: &Poly, d: &Poly| a.mul(d).sub(&b.mul(c));
    let p = r[0][0]
        .mul(&minor(&r[1][1], &r[1][2], &r[2][1], &r[2][2]))
        .sub(&r[0][1].mul(&minor(&r[1][0], &r[1][2], &r[2][0], &r[2][2])))
        .add(&r[0][2].mul(&minor(&r[1][0], &r[1][1], &r[2][0], &r[2][1])));
    pass::simplify(&p)
}

/// The cofactor C_ij, simplified.
fn cofactor(m: &Mat3, i: usize, j: usize) -> Poly {
    let rs: Vec<usize> = (0..3).filter(|&k| k != i).collect();
    let cs: Vec<usize> = (0..3).filter(|&k| k != j).collect();
    let e = |a: usize, b: usize| &m.rows[rs[a]][cs[b]];
    let p = e(0, 0).mul(e(1, 1)).sub(&e(0, 1).mul(e(1, 0)));
    pass::simplify(&if (i + j).is_multiple_of(2) {
        p
    } else {
        p.neg()
    })
}

/// The inverse of `e`, whose determinant is `sign * lock`, applied to the
/// angular velocity of `frame`.
fn inverse(
    e: &Mat3,
    sign: i64,
    lock: &Factor,
    frame: VelocityFrame,
    what: &str,
) -> Result<Inverse, String> {
    // Checked, not assumed: E times the transposed cofactors is det * I.
    let adj = Mat3::from_fn(|i, j| cofactor(e, j, i));
    let prod = e.mul(&adj);
    let det = Poly::factor(lock.clone()).scale(sign);
    for i in 0..3 {
        for j in 0..3 {
            let want = if i == j { det.clone() } else { Poly::zero() };
            if pass::simplify(&prod.rows[i][j].sub(&want)) != Poly::zero() {
                return Err(format!("{what}: E adj(E) is not det(E) I"));
            }
        }
    }
    let omega: [Poly; 3] = std::array::from_fn(|j| Poly::sym(Symbol::Omega(frame, j as u8)));
    let mut whole: [Poly; 3] = Default::default();
    let mut over: [Poly; 3] = Default::default();
    for i in 0..3 {
        for (j, w) in omega.iter().enumerate() {
            // inv_ij = adj_ij / (sign * lock) = sign * adj_ij / lock.
            let n = adj.rows[i][j].scale(sign);
            for t in &n.terms {
                let term = Poly::from_terms(vec![t.clone()]);
                match t.mono.without(lock, 1) {
                    Some(rest) => {
                        let q = Poly::from_terms(vec![Term::new(t.coef, rest)]);
                        whole[i] = whole[i].add(&q.mul(w));
                    }
                    None => over[i] = over[i].add(&term.mul(w)),
                }
            }
        }
    }
    Ok(Inverse {
        frame,
        whole: whole.map(|p| pass::simplify(&p)),
        over: over.map(|p| pass::simplify(&p)),
    })
}

/// `Some(sign)` when `p` is `sign * f` exactly.
fn as_signed(p: &Poly, f: &Factor) -> Option<i64> {
    p.as_single_factor()
        .filter(|(c, g)| c.abs() == 1 && *g == f)
        .map(|(c, _)| c)
}

/// Derives the rates of the form whose symbolic matrix is `matrix`; `lock`
/// is the factor that vanishes at gimbal lock, as the decomposition found
/// it. `what` names the sequence and form in errors.
pub fn derive(matrix: &Mat3, form: Form, lock: Factor, what: &str) -> Result<Rates, String> {
    let dm = mat_derivative(matrix)?;
    let (s_moving, s_fixed) = match form.rotating() {
        // Q = T^T: [w_m]x = T dT^T, [w_f]x = dT^T T.
        Rotating::Frame => (matrix.mul(&dm.transpose()), dm.transpose().mul(matrix)),
        // Q = A: [w_f]x = dA A^T, [w_m]x = A^T dA.
        Rotating::Vector => (matrix.transpose().mul(&dm), dm.mul(&matrix.transpose())),
    };
    let omega_moving = unskew(&s_moving, &format!("{what}: [w_m]x"))?;
    let omega_fixed = unskew(&s_fixed, &format!("{what}: [w_f]x"))?;
    let rows = |w: &[Poly; 3], which: &str| -> Result<Mat3, String> {
        let mut m = Mat3::identity();
        for (i, p) in w.iter().enumerate() {
            m.rows[i] = coefficients(p, RATES, &format!("{what}: {which}_{i}"))?;
        }
        Ok(m)
    };
    let e_moving = rows(&omega_moving, "w_m")?;
    let e_fixed = rows(&omega_fixed, "w_f")?;
    let det_sign = |e: &Mat3, which: &str| {
        let det = determinant(e);
        as_signed(&det, &lock).ok_or_else(|| {
            format!("{what}: det {which} is not +-the lock factor {lock:?}: {det:?}")
        })
    };
    let det_moving_sign = det_sign(&e_moving, "E_m")?;
    let det_fixed_sign = det_sign(&e_fixed, "E_f")?;
    let from_moving = inverse(
        &e_moving,
        det_moving_sign,
        &lock,
        VelocityFrame::Moving,
        what,
    )?;
    let from_fixed = inverse(&e_fixed, det_fixed_sign, &lock, VelocityFrame::Fixed, what)?;
    let de_moving = mat_derivative(&e_moving)?;
    // alpha_m = E_m dda + dE_m da, checked against d/dt w_m.
    let alpha_moving: [Poly; 3] = {
        let a = mat_vec(&e_moving, &syms(ACCELS));
        let b = mat_vec(&de_moving, &syms(RATES));
        std::array::from_fn(|i| pass::simplify(&a[i].add(&b[i])))
    };
    for (i, (a, w)) in alpha_moving.iter().zip(&omega_moving).enumerate() {
        let dw =
            time_derivative(w).map_err(|e| format!("{what}: w_m has no derivative: {:?}", e.0))?;
        if pass::simplify(&dw.sub(a)) != Poly::zero() {
            return Err(format!("{what}: alpha_m_{i} is not d/dt w_m_{i}"));
        }
    }
    let mut alpha_fixed: [Poly; 3] = Default::default();
    for (i, w) in omega_fixed.iter().enumerate() {
        let dw =
            time_derivative(w).map_err(|e| format!("{what}: w_f has no derivative: {:?}", e.0))?;
        alpha_fixed[i] = pass::simplify(&dw);
    }
    Ok(Rates {
        e_moving,
        e_fixed,
        de_moving,
        lock_factor: lock,
        det_moving_sign,
        det_fixed_sign,
        omega_moving,
        omega_fixed,
        from_moving,
        from_fixed,
        alpha_moving,
        alpha_fixed,
    })
}

impl Rates {
    /// The inverse for the angular velocity of `frame`.
    pub fn inverse(&self, frame: VelocityFrame) -> &Inverse {
        match frame {
            VelocityFrame::Moving => &self.from_moving,
            VelocityFrame::Fixed => &self.from_fixed,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Env;

    #[test]
    fn unskew_refuses_a_matrix_that_is_not_skew() {
        assert!(unskew(&Mat3::identity(), "I").is_err());
        let mut s = Mat3::from_fn(|_, _| Poly::zero());
        s.rows[2][1] = Poly::sin(Angle::A1);
        assert!(unskew(&s, "S").is_err());
        s.rows[1][2] = Poly::sin(Angle::A1).neg();
        assert_eq!(unskew(&s, "S").unwrap()[0], Poly::sin(Angle::A1));
    }

    #[test]
    fn coefficients_need_linear_homogeneous_rates() {
        let r1 = Poly::sym(RATES[0]);
        let p = Poly::cos(Angle::A2).mul(&r1).add(&Poly::sym(RATES[2]));
        let c = coefficients(&p, RATES, "p").unwrap();
        assert_eq!(c[0], Poly::cos(Angle::A2));
        assert!(c[1].is_zero());
        assert_eq!(c[2], Poly::constant(1));
        assert!(coefficients(&r1.mul(&r1), RATES, "sq").is_err());
        assert!(coefficients(&Poly::sin(Angle::A1), RATES, "no rate").is_err());
    }

    #[test]
    fn determinant_and_cofactor_inverse() {
        // E of XYZ frame intrinsic, typed in: det = cos a2.
        let (s2, c2) = (Poly::sin(Angle::A2), Poly::cos(Angle::A2));
        let (s3, c3) = (Poly::sin(Angle::A3), Poly::cos(Angle::A3));
        let e = Mat3 {
            rows: [
                [c2.mul(&c3), s3.clone(), Poly::zero()],
                [c2.mul(&s3).neg(), c3.clone(), Poly::zero()],
                [s2.clone(), Poly::zero(), Poly::constant(1)],
            ],
        };
        assert_eq!(determinant(&e), c2);
        let lock = Factor::cos(Angle::A2);
        let inv = inverse(&e, 1, &lock, VelocityFrame::Moving, "E").unwrap();
        // dtheta has no divisor; dphi is all over cos a2.
        assert!(inv.over[1].is_zero() && inv.whole[0].is_zero());
        let mut env = Env::angles([0.0, 0.4, -1.1]);
        env.omega_moving = [0.3, -0.8, 1.7];
        let rates: [f64; 3] = std::array::from_fn(|i| {
            inv.whole[i].eval(&env) + inv.over[i].eval(&env) / 0.4f64.cos()
        });
        let ne = e.eval(&env);
        for (i, w) in env.omega_moving.iter().enumerate() {
            let back: f64 = (0..3).map(|j| ne[i][j] * rates[j]).sum();
            assert!((back - w).abs() < 1e-14);
        }
        // A wrong determinant sign is caught by the adjugate check.
        assert!(inverse(&e, -1, &lock, VelocityFrame::Moving, "E").is_err());
    }
}
