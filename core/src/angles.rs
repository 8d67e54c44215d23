//! Angles in, decompositions out: the three angles in order of application
//! and the gimbal-lock state as data.

/// Three angles in radians, named by order of application: `a1` about the
/// sequence's first axis, `a2` about the second, `a3` about the third.
///
/// `repr(C)` (a1, a2, a3 in that order, no padding), as for the other
/// types of a [`Decomposition`]: the batch lanes write whole records
/// with vector stores (see [`Decomposition`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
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
///
/// `repr(u8)`: one byte of a [`Lock`], written as `LockAt as u8`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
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
///
/// `repr(u8)`: one byte of a [`Lock`], written as `Combination as u8`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
pub enum Combination {
    /// a1 + a3.
    Sum,
    /// a1 - a3.
    Difference,
}

/// Gimbal-lock state of a decomposition.
///
/// `repr(u8)` (the reference's primitive representation: a `repr(C)` union
/// of one `repr(C)` struct per variant, each led by the `u8` tag): a tag
/// byte, then `at` and `combination` one byte each, then `value` at its
/// alignment; 16 bytes for `f64`, 8 for `f32`. Nothing else is promised
/// beyond those offsets, which the crate checks at compile time.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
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
///
/// `repr(C)`: the angles, the [`Lock`], the distance and the Euler flag in
/// that order; 56 bytes for `f64` (7 words: a1, a2, a3, the lock's tag
/// word, its value, the distance, the flag's word), 28 for `f32`. The
/// batch lanes (AVX-512 and AVX2) rely on that to write each record with
/// two vector stores, padding bytes included (see `batch/x86.rs`); the
/// layout is checked at compile time.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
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

/// [`Lock::Locked`] as `repr(u8)` lays it out (the reference's primitive
/// representation), spelled out so that `offset_of!` can name its fields
/// (stable Rust has no `offset_of!` for enum variants); that it matches
/// [`Lock`] is asserted below.
#[repr(C)]
#[allow(dead_code)]
struct LockedRepr<T> {
    tag: u8,
    at: LockAt,
    combination: Combination,
    value: T,
}

/// Byte offsets within a [`Lock`] of the locked case's `at`,
/// `combination` and `value`.
pub(crate) const LOCK_AT: usize = core::mem::offset_of!(LockedRepr<f64>, at);
pub(crate) const LOCK_COMBINATION: usize = core::mem::offset_of!(LockedRepr<f64>, combination);

/// The byte at `offset` of `v`.
///
/// # Safety
/// That byte of `v` is initialized (not padding).
const unsafe fn byte_at<V>(v: &V, offset: usize) -> u8 {
    // SAFETY: in bounds and initialized, as the caller promised.
    unsafe { *(v as *const V).cast::<u8>().add(offset) }
}

/// The first word (`u64` for `f64`; the low 4 bytes for `f32`) of `lock`
/// as the batch lanes write it: the tag, `at` and `combination` bytes
/// read from `lock` itself, every other byte 0 (padding, or for
/// [`Lock::Free`] bytes no field covers).
pub(crate) const fn lock_word<T>(lock: &Lock<T>) -> u64 {
    // SAFETY: byte 0 is the tag in every variant; `at` and `combination`
    // are initialized in the locked case (offsets asserted below). In
    // const evaluation a read of padding would fail to compile.
    unsafe {
        let tag = byte_at(lock, 0) as u64;
        match lock {
            Lock::Free => tag,
            Lock::Locked { .. } => {
                tag | (byte_at(lock, LOCK_AT) as u64) << (8 * LOCK_AT)
                    | (byte_at(lock, LOCK_COMBINATION) as u64) << (8 * LOCK_COMBINATION)
            }
        }
    }
}

// The layout the batch writes (`batch/x86.rs`): every word of a record.
macro_rules! assert_layout {
    ($t:ty, $size:literal) => {
        const _: () = {
            use core::mem::{align_of, offset_of, size_of};
            let w = size_of::<$t>();
            assert!(size_of::<Decomposition<$t>>() == $size);
            assert!(size_of::<Decomposition<$t>>() == 7 * w);
            assert!(align_of::<Decomposition<$t>>() == w);
            assert!(size_of::<Angles<$t>>() == 3 * w);
            assert!(offset_of!(Decomposition<$t>, angles) == 0);
            assert!(offset_of!(Angles<$t>, a1) == 0);
            assert!(offset_of!(Angles<$t>, a2) == w);
            assert!(offset_of!(Angles<$t>, a3) == 2 * w);
            assert!(offset_of!(Decomposition<$t>, lock) == 3 * w);
            assert!(size_of::<Lock<$t>>() == size_of::<LockedRepr<$t>>());
            assert!(align_of::<Lock<$t>>() == align_of::<LockedRepr<$t>>());
            assert!(size_of::<Lock<$t>>() == 2 * w);
            assert!(offset_of!(LockedRepr<$t>, tag) == 0);
            assert!(offset_of!(LockedRepr<$t>, at) == LOCK_AT);
            assert!(offset_of!(LockedRepr<$t>, combination) == LOCK_COMBINATION);
            assert!(LOCK_AT < w);
            assert!(LOCK_COMBINATION < w);
            assert!(offset_of!(LockedRepr<$t>, value) == w);
            assert!(offset_of!(Decomposition<$t>, singularity_distance) == 5 * w);
            assert!(offset_of!(Decomposition<$t>, euler) == 6 * w);
            // The words read back from real values: each case's `at` and
            // `combination` where the word puts them.
            let ats = [
                LockAt::HalfPi,
                LockAt::MinusHalfPi,
                LockAt::Zero,
                LockAt::Pi,
            ];
            let combinations = [Combination::Sum, Combination::Difference];
            let free = lock_word(&Lock::<$t>::Free);
            let mut i = 0;
            while i < 8 {
                let (at, combination) = (ats[i / 2], combinations[i % 2]);
                let locked = lock_word(&Lock::<$t>::Locked {
                    at,
                    combination,
                    value: 0.0,
                });
                assert!(locked != free);
                assert!((locked >> (8 * LOCK_AT)) & 0xff == at as u64);
                assert!((locked >> (8 * LOCK_COMBINATION)) & 0xff == combination as u64);
                assert!((locked as u128) >> (8 * w) == 0);
                i += 1;
            }
        };
    };
}
assert_layout!(f64, 56);
assert_layout!(f32, 28);
