//! The plain-text format, a contract other tools parse (SymPy syntax).
//!
//! 1. nine lines `tIJ = EXPR`, row-major;
//! 2. three lines for the angles, in the order they are evaluated;
//! 3. two lines `lock theta = VALUE: phi +- psi = EXPR`.
//!
//! Nothing else may come before these fourteen lines.
//!
//! This is the machine format: the angles are spelled in ASCII (`phi`,
//! `theta`, `psi` for the standard names) because they are Python names
//! here. Renderings for a reader ([`super::pretty`], [`super::markdown`])
//! write the same lines in the display notation (`θ = atan2(...)`, `sφ`).

use super::{Names, Notation, arg_text, axis_letter, poly_with, symbol_text};
use crate::derive::{Derivation, LockAt};
use crate::rates::Inverse;
use crate::symbolic::{Factor, Poly, Symbol};

/// An expression in SymPy/Python syntax: `-sin(phi)*cos(theta)**2 + t12`.
pub fn poly(p: &Poly, names: &Names) -> String {
    let refs = names.text_refs();
    poly_with(p, "*", |f, k| {
        let base = match f {
            Factor::Sin(a) => format!("sin({})", arg_text(a, &refs)),
            Factor::Cos(a) => format!("cos({})", arg_text(a, &refs)),
            Factor::Entry(r, c) => format!("t{}{}", r + 1, c + 1),
            Factor::Sym(s) => symbol_text(*s, names),
        };
        if k == 1 { base } else { format!("{base}**{k}") }
    })
}

/// The machine spelling: ASCII names, SymPy syntax.
struct Machine<'a>(&'a Names);

impl Notation for Machine<'_> {
    fn names(&self) -> [&str; 3] {
        self.0.text_refs()
    }
    fn poly(&self, p: &Poly) -> String {
        poly(p, self.0)
    }
    fn symbol(&self, s: Symbol) -> String {
        symbol_text(s, self.0)
    }
    fn alpha(&self, i: u8) -> String {
        format!("alpha_moving_{}", axis_letter(i))
    }
    fn value(&self, v: LockAt) -> String {
        v.text().to_string()
    }
}

/// The three angle lines, in evaluation order (a2, a3, a1).
pub fn inverse_lines(d: &Derivation, names: &Names) -> [String; 3] {
    super::inverse_lines(d, &Machine(names))
}

/// The two lock lines.
pub fn lock_lines(d: &Derivation, names: &Names) -> [String; 2] {
    super::lock_lines(d, &Machine(names))
}

/// The whole text format: 14 lines, each ending in a newline.
pub fn derivation(d: &Derivation, names: &Names) -> String {
    let mut out = String::new();
    for i in 0..3 {
        for j in 0..3 {
            out.push_str(&format!(
                "t{}{} = {}\n",
                i + 1,
                j + 1,
                poly(&d.matrix.rows[i][j], names)
            ));
        }
    }
    for l in inverse_lines(d, names) {
        out.push_str(&l);
        out.push('\n');
    }
    for l in lock_lines(d, names) {
        out.push_str(&l);
        out.push('\n');
    }
    out
}

/// One angle rate from an inverse: `WHOLE + (OVER)/cos(theta)`, the
/// singular factor written once as the divisor.
pub fn inverse_rate(inv: &Inverse, i: usize, lock: &Factor, names: &Names) -> String {
    super::inverse_rate(inv, i, lock, &Machine(names))
}

/// The `--rates` text format (SymPy syntax), each line ending in a newline:
/// `omega_moving_x|y|z`, `omega_fixed_x|y|z` in the angles and rates; the
/// three angle rates `dphi`, `dtheta`, `dpsi` from `omega_moving_*`;
/// `alpha_moving_x|y|z` in the angles, rates and accelerations; and
/// `singular when EXPR = 0`.
pub fn rates(d: &Derivation, names: &Names) -> String {
    super::rate_lines(d, &Machine(names))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sequence::{Form, Sequence};
    use crate::symbolic::{Angle, pass};

    #[test]
    fn poly_syntax() {
        let n = Names::standard();
        let p = pass::simplify(
            &Poly::sin(Angle::A1)
                .mul(&Poly::cos(Angle::A2))
                .mul(&Poly::cos(Angle::A2))
                .scale(-2)
                .add(&Poly::entry(0, 1)),
        );
        assert_eq!(poly(&p, &n), "-2*sin(phi)*cos(theta)**2 + t12");
        assert_eq!(poly(&Poly::zero(), &n), "0");
        assert_eq!(poly(&Poly::constant(-1), &n), "-1");
    }

    #[test]
    fn xyz_frame_intrinsic_shape() {
        let d = Derivation::new(Sequence::parse("XYZ").unwrap(), Form::FrameIntrinsic).unwrap();
        let s = derivation(&d, &Names::standard());
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines.len(), 14);
        assert_eq!(lines[0], "t11 = cos(theta)*cos(psi)");
        assert_eq!(lines[6], "t31 = sin(theta)");
        assert_eq!(lines[9], "theta = atan2(t31, hypot(t21, t11))");
        assert_eq!(lines[10], "psi = atan2(-t21, t11)");
        assert_eq!(lines[12], "lock theta = pi/2: phi + psi = atan2(t12, t22)");
    }

    #[test]
    fn xyz_rates_shape() {
        let d = Derivation::new(Sequence::parse("XYZ").unwrap(), Form::FrameIntrinsic).unwrap();
        let s = rates(&d, &Names::standard());
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines.len(), 13);
        let heads: Vec<&str> = lines
            .iter()
            .map(|l| l.split(" = ").next().unwrap())
            .collect();
        assert_eq!(
            heads.join(" "),
            "omega_moving_x omega_moving_y omega_moving_z omega_fixed_x omega_fixed_y omega_fixed_z \
             dphi dtheta dpsi alpha_moving_x alpha_moving_y alpha_moving_z singular when cos(theta)"
        );
        assert_eq!(lines[12], "singular when cos(theta) = 0");
    }
}
