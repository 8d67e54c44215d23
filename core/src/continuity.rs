//! Continuous angles over a sequence of frames: the other solution set, the candidate nearest the previous frame, and the stream and slice forms.
//!
//! Every rotation has two angle sets, each up to 2 pi shifts of every
//! angle. The canonical decomposition picks the one in the ranges of the
//! conventions (Cardan a2 in [-pi/2, pi/2], Euler a2 in [0, pi], a1 and a3
//! in (-pi, pi]); over a trial that makes a1 jump from pi to -pi, and a
//! Cardan middle angle going past pi/2 (or an Euler one past 0 or pi) flip
//! a1 and a3 by pi. The continuous decomposition starts canonical and then
//! takes, frame by frame, the candidate nearest the previous frame's
//! angles ([`Decomposition::nearest_to`]). At gimbal lock the matrix fixes
//! only a1 + a3 or a1 - a3: a3 keeps the previous frame's value and a1
//! takes the determined combination with it, the lock still reported in
//! [`Decomposition::lock`].
//!
//! Only 2 pi shifts and the exchange of solution sets are applied, so the
//! angles rebuild the input as well as the canonical ones do: within
//! 4 eps plus the input's deviation from orthonormality, for angles of a
//! few turns (`tests/tests/continuity.rs` measures it).
//!
//! ```
//! use rotseq::continuity::Continuous;
//! use rotseq::{Angles, FrameIntrinsic, Sequence, Zxy};
//!
//! // a1 goes from 179 to 181 degrees: canonically 179, then -179.
//! let mut stream = Continuous::new();
//! for deg in [179.0f64, 181.0] {
//!     let m = Zxy::compose(FrameIntrinsic, Angles::from_degrees(deg, 10.0, 20.0));
//!     let canonical = Zxy::decompose(FrameIntrinsic, &m).unwrap();
//!     let d = stream.next(canonical);
//!     assert!((d.angles.to_degrees()[0] - deg).abs() < 1e-9);
//! }
//! ```

use crate::batch::{BatchReal, LengthMismatch};
use crate::{Angles, Combination, Decomposition, FormSpec, Lock, Real, SequenceKind};

/// pi as the sum of two f64 (the second the rounding error of the first),
/// so that shifting an angle by whole half turns rounds once, at the end,
/// instead of adding f64 pi's own 1.2e-16 error at every shift.
const PI_HI: f64 = core::f64::consts::PI;
/// pi - PI_HI.
const PI_LO: f64 = 1.224_646_799_147_353_2e-16;

/// `a + half_turns * pi`, rounded once (error-free sums and products in
/// f64, then one rounding to `T`).
#[inline]
fn add_half_turns<T: Real>(a: T, half_turns: f64) -> T {
    if half_turns == 0.0 {
        return a;
    }
    let a = a.to_f64();
    let p = half_turns * PI_HI;
    let p_err = half_turns.mul_add(PI_HI, -p);
    let s = a + p;
    // Knuth's two-sum: the exact rounding error of a + p.
    let bp = s - a;
    let s_err = (a - (s - bp)) + (p - bp);
    T::from_f64(s + (s_err + p_err + half_turns * PI_LO))
}

/// `a` moved into (-pi, pi] by one turn, for `a` within a turn of it.
/// The bounds are the f64 (or f32) pi, which is below pi: a shift that
/// rounds past it (from -PI) is held at it, the value the canonical
/// decomposition gives there too.
#[inline]
fn wrap<T: Real>(a: T) -> T {
    let r = if a > T::PI {
        add_half_turns(a, -2.0)
    } else if a <= -T::PI {
        add_half_turns(a, 2.0)
    } else {
        return a;
    };
    if r > T::PI || r <= -T::PI { T::PI } else { r }
}

/// `a + pi` wrapped into (-pi, pi]: `a - pi` for positive `a`.
#[inline]
fn opposite<T: Real>(a: T) -> T {
    wrap(add_half_turns(a, if a > T::ZERO { -1.0 } else { 1.0 }))
}

/// `a` plus the whole number of turns that brings it nearest `previous`.
#[inline]
fn near<T: Real>(a: T, previous: T) -> T {
    let turns = ((previous.to_f64() - a.to_f64()) / (2.0 * PI_HI)).round();
    if turns == 0.0 || !turns.is_finite() {
        a
    } else {
        add_half_turns(a, 2.0 * turns)
    }
}

/// Squared distance between two angle triples.
#[inline]
fn distance<T: Real>(a: &Angles<T>, b: &Angles<T>) -> T {
    let d = [a.a1 - b.a1, a.a2 - b.a2, a.a3 - b.a3];
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}

/// Every angle of `a` shifted by whole turns to lie nearest `previous`.
#[inline]
fn unwrapped<T: Real>(a: &Angles<T>, previous: &Angles<T>) -> Angles<T> {
    Angles::new(
        near(a.a1, previous.a1),
        near(a.a2, previous.a2),
        near(a.a3, previous.a3),
    )
}

impl<T: Real> Decomposition<T> {
    /// The other solution set: Cardan (a1 + pi, pi - a2, a3 + pi), Euler
    /// (a1 + pi, -a2, a3 + pi), each angle then wrapped into (-pi, pi]. So
    /// a Cardan a2 lands in [pi/2, pi] or (-pi, -pi/2] (outside the
    /// canonical range, except at lock) and an Euler a2 in [-pi, 0]. Both
    /// sets give the same matrix. The lock state and the distance to the
    /// singularity are the same too: at lock the alternative moves a1 and
    /// a3 by pi each, which leaves a1 + a3 and a1 - a3 unchanged modulo
    /// 2 pi.
    ///
    /// ```
    /// use rotseq::{Angles, FrameIntrinsic, Sequence, Xyz, Zxz};
    ///
    /// let m = Xyz::compose(FrameIntrinsic, Angles::new(0.1, 0.2, 0.3));
    /// let alt = Xyz::decompose(FrameIntrinsic, &m).unwrap().alternative();
    /// assert!((Xyz::compose(FrameIntrinsic, alt.angles) - m).abs().max() < 1e-15);
    /// assert!((alt.angles.a2 - (std::f64::consts::PI - 0.2)).abs() < 1e-15);
    ///
    /// let m = Zxz::compose(FrameIntrinsic, Angles::new(0.1, 0.2, 0.3));
    /// let alt = Zxz::decompose(FrameIntrinsic, &m).unwrap().alternative();
    /// assert!((alt.angles.a2 + 0.2f64).abs() < 1e-15);
    /// ```
    pub fn alternative(&self) -> Decomposition<T> {
        let Angles { a1, a2, a3 } = self.angles;
        let a2 = if self.euler {
            -a2
        } else {
            wrap(add_half_turns(-a2, 1.0))
        };
        Decomposition {
            angles: Angles::new(opposite(a1), a2, opposite(a3)),
            ..*self
        }
    }

    /// The angles of this rotation nearest `previous`: of the two solution
    /// sets ([`Decomposition::alternative`]) with every angle shifted by
    /// whole turns towards `previous`, the one at the smaller Euclidean
    /// distance (the canonical one on a tie). At gimbal lock, where only
    /// the combination in [`Lock::Locked`] is determined, a3 is
    /// `previous.a3` and a1 the combination's value with it, shifted
    /// towards `previous.a1`; a2 is the singular value shifted towards
    /// `previous.a2`. The lock state and the distance to the singularity
    /// are kept.
    ///
    /// `self` should be a decomposition in the canonical ranges (as every
    /// decomposition function returns); the result is outside them when
    /// that is nearer.
    ///
    /// ```
    /// use rotseq::{Angles, FrameIntrinsic, Sequence, Xyz};
    ///
    /// // The middle angle goes past pi/2: canonically a2 comes back as
    /// // pi - 1.6 with a1 and a3 moved by pi; nearest 1.55 it is 1.6.
    /// let m = Xyz::compose(FrameIntrinsic, Angles::new(0.3, 1.6, -0.2));
    /// let d = Xyz::decompose(FrameIntrinsic, &m).unwrap();
    /// assert!(d.angles.a2 < 1.55);
    /// let c = d.nearest_to(&Angles::new(0.3, 1.55, -0.2));
    /// assert!((c.angles.a1 - 0.3f64).abs() < 1e-14);
    /// assert!((c.angles.a2 - 1.6f64).abs() < 1e-14);
    /// assert!((c.angles.a3 + 0.2f64).abs() < 1e-14);
    /// ```
    pub fn nearest_to(&self, previous: &Angles<T>) -> Decomposition<T> {
        if let Lock::Locked {
            combination, value, ..
        } = self.lock
        {
            let a3 = previous.a3;
            let a1 = match combination {
                Combination::Sum => value - a3,
                Combination::Difference => value + a3,
            };
            return Decomposition {
                angles: Angles::new(near(a1, previous.a1), near(self.angles.a2, previous.a2), a3),
                ..*self
            };
        }
        let own = unwrapped(&self.angles, previous);
        let other = unwrapped(&self.alternative().angles, previous);
        let angles = if distance(&other, previous) < distance(&own, previous) {
            other
        } else {
            own
        };
        Decomposition { angles, ..*self }
    }
}

/// Continuous decomposition of a stream of frames: the first decomposition
/// passes through as it is (canonical), every later one is replaced by its
/// solution nearest the previous output ([`Decomposition::nearest_to`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Continuous<T> {
    previous: Option<Angles<T>>,
}

impl<T: Real> Continuous<T> {
    /// A stream with no previous frame.
    pub fn new() -> Continuous<T> {
        Continuous { previous: None }
    }

    /// The continuous form of `canonical`, the decomposition of the next
    /// frame, which then becomes the previous frame.
    pub fn next(&mut self, canonical: Decomposition<T>) -> Decomposition<T> {
        let d = match &self.previous {
            None => canonical,
            Some(p) => canonical.nearest_to(p),
        };
        self.previous = Some(d.angles);
        d
    }

    /// The last output angles, if any.
    pub fn previous(&self) -> Option<Angles<T>> {
        self.previous
    }

    /// Forgets the previous frame: the next one is canonical again.
    pub fn reset(&mut self) {
        self.previous = None;
    }
}

/// Makes canonical decompositions continuous in place, as [`Continuous`]
/// would one after another: a cheap sequential pass after the batch path.
pub fn make_continuous<T: Real>(decompositions: &mut [Decomposition<T>]) {
    let mut stream = Continuous::new();
    for d in decompositions {
        *d = stream.next(*d);
    }
}

/// [`make_continuous`] over a trial with missing frames (`None`): a gap
/// is skipped, and the frame after it is nearest the last present one.
pub fn make_continuous_frames<T: Real>(frames: &mut [Option<Decomposition<T>>]) {
    let mut stream = Continuous::new();
    for d in frames.iter_mut().flatten() {
        *d = stream.next(*d);
    }
}

/// [`make_continuous_frames`] for a whole trial known in advance, which
/// may start at gimbal lock (the arm hanging at rest in Y-X-Y): the pass
/// starts at the first present frame that is not locked, canonical there,
/// and runs forward from it to the end and backward from it to the start.
/// So the locked frames before it take its a3 (the matrix fixes only
/// a1 + a3 or a1 - a3 there; any a3 rebuilds them) instead of a3 = 0,
/// and the start of the trial is continuous with the rest. A trial with
/// no free frame is made continuous forward from its first frame.
///
/// ```
/// use rotseq::continuity::make_continuous_trial;
/// use rotseq::{Angles, FrameIntrinsic, SequenceKind};
///
/// // Y-X-Y: elevation 0 (lock) in frame 0, then rising; plane of
/// // elevation 40 and axial rotation 20 degrees throughout.
/// let kind = SequenceKind::Yxy;
/// let mut frames: Vec<_> = [0.0, 5.0, 10.0]
///     .map(|e| {
///         let m = kind.compose_rows(FrameIntrinsic, Angles::from_degrees(40.0, e, 20.0));
///         Some(kind.decompose_unchecked(FrameIntrinsic, &m))
///     })
///     .to_vec();
/// assert_eq!(frames[0].unwrap().angles.a3, 0.0); // canonical: a3 = 0
/// make_continuous_trial(&mut frames);
/// let first: [f64; 3] = frames[0].unwrap().angles.to_degrees();
/// assert!((first[0] - 40.0).abs() < 1e-9 && (first[2] - 20.0).abs() < 1e-9);
/// ```
pub fn make_continuous_trial<T: Real>(frames: &mut [Option<Decomposition<T>>]) {
    let start = frames
        .iter()
        .position(|d| d.is_some_and(|d| !d.lock.is_locked()))
        .unwrap_or(0);
    let (before, after) = frames.split_at_mut(start);
    make_continuous_frames(after);
    let mut stream = Continuous::new();
    if let Some(first) = after.iter().flatten().next() {
        // Already the canonical, first output of the forward pass.
        stream.next(*first);
    }
    for d in before.iter_mut().rev().flatten() {
        *d = stream.next(*d);
    }
}

impl SequenceKind {
    /// Continuous decomposition of a slice of rotations: the canonical
    /// angles on the batch path ([`SequenceKind::decompose_batch`],
    /// unchecked), then [`make_continuous`].
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    ///
    /// ```
    /// use rotseq::{Angles, FrameIntrinsic, SequenceKind, batch};
    ///
    /// let kind = SequenceKind::Yxy;
    /// let input: Vec<_> = (0..50)
    ///     .map(|k| kind.compose_rows(FrameIntrinsic, Angles::new(3.0 + 0.01 * k as f64, 0.5, 0.0)))
    ///     .collect();
    /// let mut out = batch::buffer(input.len());
    /// kind.decompose_batch_continuous(FrameIntrinsic, &input, &mut out).unwrap();
    /// assert!((out[49].angles.a1 - 3.49).abs() < 1e-12); // past pi, not wrapped
    /// ```
    pub fn decompose_batch_continuous<F: FormSpec + Send + Sync, T: BatchReal>(
        self,
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        self.decompose_batch(form, input, out)?;
        make_continuous(out);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Form, FrameIntrinsic};
    use core::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn wrap_and_near() {
        // PI + 0.5 is itself rounded, so within an ulp.
        assert!((wrap(PI + 0.5) - (0.5 - PI)).abs() < 1e-15);
        // 0.5 - pi, rounded once (the nearest f64, checked with mpmath).
        assert_eq!(opposite(0.5), -2.641_592_653_589_793);
        assert_eq!(opposite(-0.5), 2.641_592_653_589_793);
        assert_eq!(opposite(0.0), PI);
        assert_eq!(wrap(-PI), PI);
        assert_eq!(wrap(PI), PI);
        assert!((near(-3.0, 3.1) - (2.0 * PI - 3.0)).abs() < 1e-15);
        assert!((near(0.1, -12.5) - (0.1 - 4.0 * PI)).abs() < 1e-14);
        assert_eq!(near(0.1, 0.2), 0.1);
    }

    #[test]
    fn alternative_rebuilds_the_matrix_in_every_form() {
        for kind in SequenceKind::ALL {
            for form in Form::ALL {
                for a in [
                    Angles::new(0.3, 0.4, -2.9),
                    Angles::new(-3.0, -0.6, 3.1),
                    Angles::new(1.0, 1.2, 0.0),
                ] {
                    let m = kind.compose_rows(form, a);
                    let d = kind.decompose_unchecked(form, &m);
                    let alt = d.alternative();
                    assert_eq!(d.is_euler(), kind.is_euler());
                    let back = kind.compose_rows(form, alt.angles);
                    for i in 0..3 {
                        for j in 0..3 {
                            assert!((back[i][j] - m[i][j]).abs() < 1e-15, "{kind} {form}");
                        }
                    }
                    let angles = alt.angles.to_array();
                    assert!(angles.iter().all(|x| *x > -PI && *x <= PI));
                    let canonical_range = if kind.is_euler() {
                        (0.0..=PI).contains(&alt.angles.a2)
                    } else {
                        (-FRAC_PI_2..=FRAC_PI_2).contains(&alt.angles.a2)
                    };
                    assert!(!canonical_range, "{kind} {form} {alt:?}");
                    let twice = alt.alternative();
                    assert!(distance(&twice.angles, &d.angles) < 1e-28);
                }
            }
        }
    }

    #[test]
    fn lock_keeps_the_previous_a3() {
        let kind = SequenceKind::Xyz;
        let m = kind.compose_rows(FrameIntrinsic, Angles::new(0.5, FRAC_PI_2, 0.25));
        let d = kind.decompose_unchecked(FrameIntrinsic, &m);
        assert!(d.lock.is_locked());
        let c = d.nearest_to(&Angles::new(0.2, 1.5, 0.3));
        assert_eq!(c.angles.a3, 0.3);
        assert!((c.angles.a1 + c.angles.a3 - 0.75).abs() < 1e-15);
        assert_eq!(c.lock, d.lock);
        let back = kind.compose_rows(FrameIntrinsic, c.angles);
        for i in 0..3 {
            for j in 0..3 {
                assert!((back[i][j] - m[i][j]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn stream_and_gaps() {
        let kind = SequenceKind::Zxy;
        let frames: Vec<_> = [3.0, 3.1, 3.2, 3.3]
            .map(|a1| {
                let m = kind.compose_rows(FrameIntrinsic, Angles::new(a1, 0.2, 0.1));
                Some(kind.decompose_unchecked(FrameIntrinsic, &m))
            })
            .to_vec();
        let mut with_gap = frames.clone();
        with_gap[2] = None;
        make_continuous_frames(&mut with_gap);
        assert!((with_gap[3].unwrap().angles.a1 - 3.3).abs() < 1e-14);
        let mut s = Continuous::new();
        s.next(frames[3].unwrap());
        s.reset();
        assert_eq!(s.previous(), None);
        let d = s.next(frames[3].unwrap());
        assert!((d.angles.a1 - (3.3 - 2.0 * PI)).abs() < 1e-14);
    }
}
