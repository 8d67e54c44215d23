//! Angle symbols and their integer linear combinations, the arguments of sin and cos.
//!
//! An argument is one angle (`phi`) or a sum or difference at gimbal lock
//! (`phi + psi`, `phi - psi`).

use std::fmt;

/// One of the three angles of a sequence, by order of application:
/// `Angle(0)` is a1 (phi), `Angle(1)` a2 (theta), `Angle(2)` a3 (psi).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Angle(pub u8);

impl Angle {
    /// The first applied angle, a1.
    pub const A1: Angle = Angle(0);
    /// The middle angle, a2.
    pub const A2: Angle = Angle(1);
    /// The last applied angle, a3.
    pub const A3: Angle = Angle(2);

    /// Index into an array of three angle values or names.
    pub fn index(self) -> usize {
        usize::from(self.0)
    }
}

/// An integer linear combination of angles, in canonical form: sorted by
/// angle, no zero coefficients, and the first coefficient positive (the sign
/// is moved out with sin(-x) = -sin x, cos(-x) = cos x).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Arg {
    terms: Vec<(Angle, i32)>,
}

impl Arg {
    /// The argument consisting of one angle.
    pub fn angle(angle: Angle) -> Arg {
        Arg {
            terms: vec![(angle, 1)],
        }
    }

    /// The (angle, coefficient) pairs, sorted by angle.
    pub fn terms(&self) -> &[(Angle, i32)] {
        &self.terms
    }

    /// The zero argument (no angles at all).
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// `Some(angle)` when the argument is one angle with coefficient 1.
    pub fn single(&self) -> Option<Angle> {
        match self.terms.as_slice() {
            [(a, 1)] => Some(*a),
            _ => None,
        }
    }

    /// Whether `angle` occurs in the argument.
    pub fn mentions(&self, angle: Angle) -> bool {
        self.terms.iter().any(|(a, _)| *a == angle)
    }

    /// `self + sign * other`, canonicalised; the flag is true when the
    /// result had to be negated to make its first coefficient positive.
    pub fn combine(&self, other: &Arg, sign: i32) -> (Arg, bool) {
        let mut terms = self.terms.clone();
        for &(a, k) in &other.terms {
            match terms.iter_mut().find(|(b, _)| *b == a) {
                Some((_, c)) => *c += sign * k,
                None => terms.push((a, sign * k)),
            }
        }
        terms.retain(|(_, c)| *c != 0);
        terms.sort();
        let negated = terms.first().is_some_and(|(_, c)| *c < 0);
        if negated {
            for (_, c) in &mut terms {
                *c = -*c;
            }
        }
        (Arg { terms }, negated)
    }

    /// Writes the argument with the given angle names, e.g. `phi - psi`.
    pub fn write_with(
        &self,
        f: &mut dyn fmt::Write,
        names: &[&str; 3],
        plus: &str,
        minus: &str,
    ) -> fmt::Result {
        for (i, &(a, k)) in self.terms.iter().enumerate() {
            if i > 0 {
                f.write_str(if k < 0 { minus } else { plus })?;
            } else if k < 0 {
                f.write_str("-")?;
            }
            if k.abs() != 1 {
                write!(f, "{}*", k.abs())?;
            }
            f.write_str(names[a.index()])?;
        }
        if self.terms.is_empty() {
            f.write_str("0")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combine_is_canonical() {
        let a1 = Arg::angle(Angle::A1);
        let a3 = Arg::angle(Angle::A3);
        let (sum, neg) = a3.combine(&a1, 1);
        assert!(!neg);
        assert_eq!(sum.terms(), &[(Angle::A1, 1), (Angle::A3, 1)]);
        // psi - phi is written -(phi - psi).
        let (diff, neg) = a3.combine(&a1, -1);
        assert!(neg);
        assert_eq!(diff.terms(), &[(Angle::A1, 1), (Angle::A3, -1)]);
        let (zero, _) = a1.combine(&a1, -1);
        assert!(zero.is_zero());
    }

    #[test]
    fn write_with_names() {
        let (d, _) = Arg::angle(Angle::A1).combine(&Arg::angle(Angle::A3), -1);
        let mut s = String::new();
        d.write_with(&mut s, &["phi", "theta", "psi"], " + ", " - ")
            .unwrap();
        assert_eq!(s, "phi - psi");
    }
}
