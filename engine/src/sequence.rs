//! The checked model of a rotation sequence, its four matrix forms, and the elementary rotations.
//!
//! A [`Sequence`] is three axes with no two neighbours equal; its
//! [`Form`]s are the four products of docs/CONVENTIONS.md, each of three
//! [`Elementary`] rotations (eqs. 1.6-1.8 of the reference notes (docs/CONVENTIONS.md)).

use crate::symbolic::{Angle, Mat3, Poly};
use std::fmt;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// All three, in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// Zero-based index (x = 0).
    pub fn index(self) -> usize {
        self as usize
    }

    /// Upper-case letter.
    pub fn letter(self) -> char {
        ['X', 'Y', 'Z'][self.index()]
    }

    /// Parses one letter, any case.
    pub fn from_letter(c: char) -> Option<Axis> {
        match c.to_ascii_uppercase() {
            'X' => Some(Axis::X),
            'Y' => Some(Axis::Y),
            'Z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// The family of a sequence: Cardan (three different axes) or proper Euler
/// (first axis repeated). It decides the range of the middle angle and
/// where the sequence locks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Family {
    /// Cardan (Tait-Bryan): three different axes.
    Cardan,
    /// Proper Euler: the first axis is repeated last.
    Euler,
}

/// A valid sequence of three axes, in order of application.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Sequence {
    axes: [Axis; 3],
}

/// Why a string is not a sequence; the message states the rule and the
/// accepted form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SequenceError {
    /// Not exactly three letters.
    Length(usize),
    /// A character that is not x, y or z (zero-based position).
    Letter(usize, char),
    /// Two neighbouring axes are equal (zero-based position of the second).
    Repeated(usize, Axis),
}

/// The rule for the axes and the accepted form, quoted in every error
/// message about a sequence: by [`SequenceError`], by the `sequence!`
/// macro's parser, and (the same words, checked by a test in the `tests`
/// crate) by `rotseq::ParseSequenceError`.
pub const AXIS_RULE: &str =
    "expected three axes like `ZXY` or `YXY`; neighbouring axes must differ";

impl fmt::Display for SequenceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SequenceError::Length(n) => write!(f, "a sequence has 3 axes, found {n}: {AXIS_RULE}"),
            SequenceError::Letter(_, c) => {
                write!(f, "unknown axis `{c}`, axes are X, Y and Z: {AXIS_RULE}")
            }
            SequenceError::Repeated(_, a) => write!(
                f,
                "axis {} follows itself, which is one rotation, not two: {AXIS_RULE}",
                a.letter()
            ),
        }
    }
}

impl std::error::Error for SequenceError {}

impl Sequence {
    /// The six Cardan sequences then the six Euler sequences, each group in
    /// alphabetical order: the order of every listing in the project.
    pub fn all() -> Vec<Sequence> {
        let mut cardan = Vec::new();
        let mut euler = Vec::new();
        for a in Axis::ALL {
            for b in Axis::ALL {
                for c in Axis::ALL {
                    if let Ok(s) = Sequence::new([a, b, c]) {
                        match s.family() {
                            Family::Cardan => cardan.push(s),
                            Family::Euler => euler.push(s),
                        }
                    }
                }
            }
        }
        cardan.extend(euler);
        cardan
    }

    /// Checks the neighbour rule.
    pub fn new(axes: [Axis; 3]) -> Result<Sequence, SequenceError> {
        for i in 1..3 {
            if axes[i] == axes[i - 1] {
                return Err(SequenceError::Repeated(i, axes[i]));
            }
        }
        Ok(Sequence { axes })
    }

    /// Parses three axis letters, any case (`XYZ`, `yxy`).
    pub fn parse(s: &str) -> Result<Sequence, SequenceError> {
        let chars: Vec<char> = s.chars().collect();
        for (i, &c) in chars.iter().enumerate() {
            if Axis::from_letter(c).is_none() {
                return Err(SequenceError::Letter(i, c));
            }
        }
        if chars.len() != 3 {
            return Err(SequenceError::Length(chars.len()));
        }
        let axes = std::array::from_fn(|i| Axis::from_letter(chars[i]).expect("checked above"));
        Sequence::new(axes)
    }

    /// The axes in order of application.
    pub fn axes(self) -> [Axis; 3] {
        self.axes
    }

    /// Cardan or Euler.
    pub fn family(self) -> Family {
        if self.axes[0] == self.axes[2] {
            Family::Euler
        } else {
            Family::Cardan
        }
    }

    /// `XYZ`.
    pub fn name(self) -> String {
        self.axes.iter().map(|a| a.letter()).collect()
    }

    /// `Xyz`: the name of the type generated for it.
    pub fn type_name(self) -> String {
        let n = self.name();
        let mut s = n[..1].to_string();
        s.push_str(&n[1..].to_lowercase());
        s
    }
}

impl fmt::Display for Sequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

/// Frame (passive, rotation of coordinates) or vector (active) rotations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Rotating {
    /// Frame rotations R (eqs. 1.6-1.8).
    Frame,
    /// Vector rotations V = R^T.
    Vector,
}

/// One of the four matrix forms of a sequence (docs/CONVENTIONS.md); the same
/// four, in the same order, as `rotseq::Form`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Form {
    /// T = R3(a3) R2(a2) R1(a1): the default; eq. 1.9 for XYZ.
    FrameIntrinsic,
    /// T = R1(a1) R2(a2) R3(a3): about the fixed axes.
    FrameExtrinsic,
    /// A = V1(a1) V2(a2) V3(a3): SciPy `from_euler("XYZ", ...)`.
    VectorIntrinsic,
    /// A = V3(a3) V2(a2) V1(a1): SciPy `from_euler("xyz", ...)`.
    VectorExtrinsic,
}

/// One elementary rotation in a product.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Elementary {
    /// Its axis.
    pub axis: Axis,
    /// Its angle.
    pub angle: Angle,
    /// Frame (R) or vector (V).
    pub rotating: Rotating,
}

impl Elementary {
    /// The symbolic matrix.
    pub fn matrix(self) -> Mat3 {
        let r = frame_rotation(self.axis, self.angle);
        match self.rotating {
            Rotating::Frame => r,
            Rotating::Vector => r.transpose(),
        }
    }
}

impl Form {
    /// All four, in the order of every listing.
    pub const ALL: [Form; 4] = [
        Form::FrameIntrinsic,
        Form::FrameExtrinsic,
        Form::VectorIntrinsic,
        Form::VectorExtrinsic,
    ];

    /// Frame or vector.
    pub fn rotating(self) -> Rotating {
        match self {
            Form::FrameIntrinsic | Form::FrameExtrinsic => Rotating::Frame,
            Form::VectorIntrinsic | Form::VectorExtrinsic => Rotating::Vector,
        }
    }

    /// `frame, intrinsic` and so on.
    pub fn label(self) -> &'static str {
        match self {
            Form::FrameIntrinsic => "frame, intrinsic",
            Form::FrameExtrinsic => "frame, extrinsic",
            Form::VectorIntrinsic => "vector, intrinsic",
            Form::VectorExtrinsic => "vector, extrinsic",
        }
    }

    /// `frame_intrinsic` and so on: used in generated names.
    pub fn snake(self) -> &'static str {
        match self {
            Form::FrameIntrinsic => "frame_intrinsic",
            Form::FrameExtrinsic => "frame_extrinsic",
            Form::VectorIntrinsic => "vector_intrinsic",
            Form::VectorExtrinsic => "vector_extrinsic",
        }
    }

    /// The elementary rotations of `seq` in this form, left to right as the
    /// matrix product is written.
    pub fn factors(self, seq: Sequence) -> [Elementary; 3] {
        let rotating = self.rotating();
        let e = |i: u8| Elementary {
            axis: seq.axes[usize::from(i)],
            angle: Angle(i),
            rotating,
        };
        // Frame intrinsic and vector extrinsic apply the last rotation on
        // the left; the other two on the right (docs/CONVENTIONS.md table).
        match self {
            Form::FrameIntrinsic | Form::VectorExtrinsic => [e(2), e(1), e(0)],
            Form::FrameExtrinsic | Form::VectorIntrinsic => [e(0), e(1), e(2)],
        }
    }

    /// The symbolic matrix of `seq` in this form, simplified.
    pub fn matrix(self, seq: Sequence) -> Mat3 {
        let [a, b, c] = self.factors(seq);
        a.matrix().mul(&b.matrix()).mul(&c.matrix())
    }
}

/// The elementary frame rotation about `axis` (eqs. 1.6-1.8): the 2x2 block
/// `[c s; -s c]` on the other two axes in cyclic order, 1 on the axis.
pub fn frame_rotation(axis: Axis, angle: Angle) -> Mat3 {
    let i = axis.index();
    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
    Mat3::from_fn(|r, c| {
        if r == i && c == i {
            Poly::constant(1)
        } else if (r == j && c == j) || (r == k && c == k) {
            Poly::cos(angle)
        } else if r == j && c == k {
            Poly::sin(angle)
        } else if r == k && c == j {
            Poly::sin(angle).neg()
        } else {
            Poly::zero()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Env;

    #[test]
    fn twelve_sequences_in_order() {
        let names: Vec<String> = Sequence::all().iter().map(|s| s.name()).collect();
        assert_eq!(
            names.join(" "),
            "XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ"
        );
    }

    #[test]
    fn parse_rules() {
        assert_eq!(Sequence::parse("yxy").unwrap().name(), "YXY");
        assert_eq!(
            Sequence::parse("XXY"),
            Err(SequenceError::Repeated(1, Axis::X))
        );
        assert_eq!(Sequence::parse("XY"), Err(SequenceError::Length(2)));
        assert_eq!(Sequence::parse("XYZX"), Err(SequenceError::Length(4)));
        assert_eq!(Sequence::parse("XYW"), Err(SequenceError::Letter(2, 'W')));
        assert!(
            Sequence::parse("XYW")
                .unwrap_err()
                .to_string()
                .contains(AXIS_RULE)
        );
    }

    /// The elementary matrices typed in from docs/CONVENTIONS.md, independently
    /// of the cyclic construction above.
    #[test]
    fn elementary_matrices_match_conventions() {
        let a = 0.37f64;
        let (s, c) = a.sin_cos();
        let want = [
            [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]],
            [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]],
            [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]],
        ];
        let env = Env::angles([a, 0.0, 0.0]);
        for (axis, want) in Axis::ALL.into_iter().zip(want) {
            assert_eq!(frame_rotation(axis, Angle::A1).eval(&env), want);
        }
    }
}
