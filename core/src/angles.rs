//! Angles in, decompositions out: the three angles in order of application
//! and the gimbal-lock state as data.

/// Three angles in radians, named by order of application: `a1` about the
/// sequence's first axis, `a2` about the second, `a3` about the third.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Angles<T> {
    /// First applied angle (phi), radians.
    pub a1: T,
    /// Middle angle (theta), radians.
    pub a2: T,
    /// Last applied angle (psi), radians.
    pub a3: T,
}

impl<T: crate::Real> Angles<T> {
    /// From radians.
    pub const fn new(a1: T, a2: T, a3: T) -> Angles<T> {
        Angles { a1, a2, a3 }
    }

    /// From degrees (converted once; all arithmetic is in radians).
    pub fn from_degrees(a1: T, a2: T, a3: T) -> Angles<T> {
        let k = T::PI / T::from_f64(180.0);
        Angles::new(a1 * k, a2 * k, a3 * k)
    }

    /// The angles in degrees, as an array `[a1, a2, a3]`.
    pub fn to_degrees(self) -> [T; 3] {
        let k = T::from_f64(180.0) / T::PI;
        [self.a1 * k, self.a2 * k, self.a3 * k]
    }

    /// `[a1, a2, a3]` in radians.
    pub fn to_array(self) -> [T; 3] {
        [self.a1, self.a2, self.a3]
    }
}

impl<T> From<[T; 3]> for Angles<T> {
    fn from([a1, a2, a3]: [T; 3]) -> Self {
        Angles { a1, a2, a3 }
    }
}

/// Which singular middle angle a locked decomposition sits at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LockAt {
    /// a2 = pi/2 (Cardan).
    HalfPi,
    /// a2 = -pi/2 (Cardan).
    MinusHalfPi,
    /// a2 = 0 (Euler).
    Zero,
    /// a2 = pi (Euler).
    Pi,
}

impl LockAt {
    /// `pi/2`, `-pi/2`, `0`, `pi`: as in the text formula format.
    pub const fn text(self) -> &'static str {
        match self {
            LockAt::HalfPi => "pi/2",
            LockAt::MinusHalfPi => "-pi/2",
            LockAt::Zero => "0",
            LockAt::Pi => "pi",
        }
    }
}

/// The one combination of the outer angles a singular matrix determines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Combination {
    /// a1 + a3.
    Sum,
    /// a1 - a3.
    Difference,
}

/// Gimbal-lock state of a decomposition.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Lock<T> {
    /// Not locked: all three angles are determined by the matrix.
    Free,
    /// Locked: the matrix determines only `combination` of a1 and a3; by
    /// policy a3 = 0 and a1 = `value` (a continuous decomposition,
    /// [`crate::continuity`], keeps the previous a3 instead and gives a1
    /// the value of the combination with it).
    Locked {
        /// The singular middle angle.
        at: LockAt,
        /// a1 + a3 or a1 - a3.
        combination: Combination,
        /// The value of that combination, radians, in (-pi, pi] (equal to
        /// a1 in the canonical decomposition).
        value: T,
    },
}

impl<T> Lock<T> {
    /// Whether locked.
    pub fn is_locked(&self) -> bool {
        matches!(self, Lock::Locked { .. })
    }

    /// `none`, or the case as `pi/2:sum`, `0:difference` and so on: the
    /// LOCK column of the command-line tool.
    pub fn label(&self) -> String {
        match self {
            Lock::Free => "none".into(),
            Lock::Locked {
                at, combination, ..
            } => format!(
                "{}:{}",
                at.text(),
                match combination {
                    Combination::Sum => "sum",
                    Combination::Difference => "difference",
                }
            ),
        }
    }
}

/// The result of a decomposition.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Decomposition<T> {
    /// The angles: a2 in [-pi/2, pi/2] (Cardan) or [0, pi] (Euler), a1 and
    /// a3 in (-pi, pi].
    pub angles: Angles<T>,
    /// Whether the matrix is at gimbal lock, and what it determines there.
    pub lock: Lock<T>,
    /// Distance to the singularity: |cos a2| (Cardan) or sin a2 (Euler),
    /// read from the matrix entries of the a3 pair. 0 at lock, 1 farthest
    /// from it; the outer angles' sensitivity to noise in the matrix grows
    /// like 1 / distance.
    pub singularity_distance: T,
    /// Whether the sequence is a proper Euler one (a2 in [0, pi]) rather
    /// than Cardan: which of the two formulas [`Decomposition::alternative`]
    /// applies. Set by every decomposition function.
    #[cfg_attr(feature = "serde", serde(default))]
    pub(crate) euler: bool,
}

impl<T> Decomposition<T> {
    /// Whether this came from a proper Euler sequence (a2 in [0, pi], lock
    /// at 0 and pi) rather than a Cardan one (a2 in [-pi/2, pi/2], lock at
    /// +-pi/2).
    pub fn is_euler(&self) -> bool {
        self.euler
    }
}
