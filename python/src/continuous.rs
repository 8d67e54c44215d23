//! `decompose(..., continuous=True)` without missing frames: the checked
//! batch decomposition block by block, then the continuity pass and the
//! scatter into the outputs while the block is in cache. The pass gives
//! exactly what `rotseq::continuity::Continuous` gives frame by frame
//! (the tests compare the bits with the general trial path); it only
//! skips the full comparison of `Decomposition::nearest_to` where its
//! answer is known (see [`nearest`]), and shifts angles with
//! constants a stream keeps while its number of turns stays the same.

use crate::pipeline::{BLOCK, Float, Matrix, Outputs, PARALLEL_MIN, Refused};
use rayon::prelude::*;
use rotseq::batch::{self, CheckedBatchError, check_rotations};
use rotseq::{Angles, Decomposition, Form, Real, SequenceKind};

/// pi as two f64, as `rotseq::continuity` shifts angles by half turns.
const PI_HI: f64 = core::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_2e-16;
/// 1 / (2 pi).
const INV_TURN: f64 = 1.0 / (2.0 * PI_HI);

/// A shift by `h` half turns with its constants: `rotseq::continuity`'s
/// private `add_half_turns(a, h)` computes `h pi` as the product
/// `p = h PI_HI` with its exact error `p_err` (a fused multiply-add, a
/// library call on CPUs built without FMA) and `h PI_LO`; they depend on
/// `h` only, so a stream computes them when its number of turns changes,
/// not at every frame. [`HalfTurns::add`] is then `add_half_turns`
/// operation for operation, with its bits (the trial-path comparison in
/// the tests holds it to that).
#[derive(Clone, Copy, Debug)]
struct HalfTurns {
    h: f64,
    p: f64,
    p_err: f64,
    lo: f64,
}

impl HalfTurns {
    fn new(h: f64) -> HalfTurns {
        let p = h * PI_HI;
        HalfTurns {
            h,
            p,
            p_err: h.mul_add(PI_HI, -p),
            lo: h * PI_LO,
        }
    }

    /// `a + h pi`, rounded once (Knuth's two-sum of a + p, then the
    /// errors).
    #[inline]
    fn add<T: Real>(&self, a: T) -> T {
        if self.h == 0.0 {
            return a;
        }
        let a = a.to_f64();
        let s = a + self.p;
        let bp = s - a;
        let s_err = (a - (s - bp)) + (self.p - bp);
        T::from_f64(s + (s_err + self.p_err + self.lo))
    }
}

/// The four shifts the other solution set needs: -2, -1, 1, 2 half turns.
#[derive(Clone, Copy, Debug)]
struct Fixed {
    minus_two: HalfTurns,
    minus_one: HalfTurns,
    one: HalfTurns,
    two: HalfTurns,
}

impl Fixed {
    fn new() -> Fixed {
        Fixed {
            minus_two: HalfTurns::new(-2.0),
            minus_one: HalfTurns::new(-1.0),
            one: HalfTurns::new(1.0),
            two: HalfTurns::new(2.0),
        }
    }

    /// `a` moved into (-pi, pi] by one turn: the private `wrap`.
    #[inline]
    fn wrap<T: Real>(&self, a: T) -> T {
        let r = if a > T::PI {
            self.minus_two.add(a)
        } else if a <= -T::PI {
            self.two.add(a)
        } else {
            return a;
        };
        if r > T::PI || r <= -T::PI { T::PI } else { r }
    }

    /// `a + pi` wrapped: the private `opposite`.
    #[inline]
    fn opposite<T: Real>(&self, a: T) -> T {
        let shift = if a > T::ZERO {
            &self.minus_one
        } else {
            &self.one
        };
        self.wrap(shift.add(a))
    }

    /// `d.alternative().angles`, the same operations.
    #[inline]
    fn alternative<T: Real>(&self, d: &Decomposition<T>) -> Angles<T> {
        let Angles { a1, a2, a3 } = d.angles;
        let a2 = if d.is_euler() {
            -a2
        } else {
            self.wrap(self.one.add(-a2))
        };
        Angles::new(self.opposite(a1), a2, self.opposite(a3))
    }
}

/// `a` shifted by whole turns towards `previous`, if that brings it
/// within `quarter` (pi/4) of it; `None` otherwise. `shift` holds the
/// stream's last shift of this angle, replaced when the turns change.
/// Where the result is within pi/4, the number of turns is the one the
/// private `near` computes as `((previous - a) / (2 pi)).round()`: the
/// quotient is then within 1/8 of that whole number, so the cheaper
/// product and truncation here find the same one (they may differ only
/// near half a turn, where the result is pi from `previous` and refused).
#[inline]
fn near_within<T: Real>(a: T, previous: T, quarter: T, shift: &mut HalfTurns) -> Option<T> {
    let q = (previous.to_f64() - a.to_f64()) * INV_TURN;
    // Truncation of q +- 1/2 (saturating; NaN is 0, then refused below).
    let h = 2.0 * ((q + 0.5f64.copysign(q)) as i64 as f64);
    // A cheap look first (within rounding of the exact shift, so a
    // margin of 1e-6 never refuses a shift that passes below): most
    // refused frames then cost no new constants.
    let rough = a.to_f64() + h * PI_HI - previous.to_f64();
    // (NaN: refused too, by the comparison being false.)
    if rough
        .abs()
        .partial_cmp(&(core::f64::consts::FRAC_PI_4 + 1e-6))
        != Some(core::cmp::Ordering::Less)
    {
        return None;
    }
    if h != shift.h {
        *shift = HalfTurns::new(h);
    }
    let shifted = shift.add(a);
    ((shifted - previous).abs() < quarter).then_some(shifted)
}

/// Whether every angle of `a` is within `quarter` of `previous` (all
/// three compared, no early exit: no branch on each).
#[inline]
fn within<T: Real>(a: &Angles<T>, previous: &Angles<T>, quarter: T) -> bool {
    ((a.a1 - previous.a1).abs() < quarter)
        & ((a.a2 - previous.a2).abs() < quarter)
        & ((a.a3 - previous.a3).abs() < quarter)
}

/// Every angle of `a` within `quarter` of `previous` after whole turns.
#[inline]
fn all_within<T: Real>(
    a: &Angles<T>,
    previous: &Angles<T>,
    quarter: T,
    shifts: &mut [HalfTurns; 3],
) -> Option<Angles<T>> {
    let [s1, s2, s3] = shifts;
    Some(Angles::new(
        near_within(a.a1, previous.a1, quarter, s1)?,
        near_within(a.a2, previous.a2, quarter, s2)?,
        near_within(a.a3, previous.a3, quarter, s3)?,
    ))
}

/// One stream of the pass: its last output, and the shifts of its own
/// and its other solution set (and which of them it took last).
#[derive(Clone, Copy, Debug)]
struct Stream<T> {
    previous: Option<Angles<T>>,
    own: [HalfTurns; 3],
    other: [HalfTurns; 3],
    took_other: bool,
}

/// The angles `d.nearest_to(previous)` gives, without its full
/// comparison where one candidate is within pi/4 of `previous` in every
/// angle. `nearest_to` shifts both solution sets by whole turns towards
/// `previous` and takes the nearer; the two sets differ by pi in a1 and
/// a3 (modulo 2 pi), so when one is within pi/4 in every angle (squared
/// distance below 3 (pi/4)^2 = 1.85), the other's a1 and a3 are more than
/// 3 pi/4 away whatever turns shift them (squared distance above
/// 2 (3 pi/4)^2 = 11.1): rounding cannot close that gap, and the near one
/// is `nearest_to`'s answer. A locked frame, or one with no such
/// candidate (NaN included), takes `nearest_to` itself. The set the
/// stream took last is tried first.
#[inline]
fn nearest<T: Float>(
    st: &mut Stream<T>,
    fixed: &Fixed,
    quarter: T,
    d: &Decomposition<T>,
    previous: &Angles<T>,
) -> Angles<T> {
    if !d.lock.is_locked() {
        // First the set and the turns of the previous frame: a candidate
        // that does not depend on `previous`, which only checks it, so
        // the frames do not wait on each other. Within pi/4 it is the
        // answer, with the turns `near` would find (as in `near_within`).
        let (set, shifts) = if st.took_other {
            (fixed.alternative(d), &st.other)
        } else {
            (d.angles, &st.own)
        };
        let guess = Angles::new(
            shifts[0].add(set.a1),
            shifts[1].add(set.a2),
            shifts[2].add(set.a3),
        );
        if within(&guess, previous, quarter) {
            return guess;
        }
        if !st.took_other
            && let Some(a) = all_within(&d.angles, previous, quarter, &mut st.own)
        {
            return a;
        }
        if let Some(a) = all_within(&fixed.alternative(d), previous, quarter, &mut st.other) {
            st.took_other = true;
            return a;
        }
        if st.took_other
            && let Some(a) = all_within(&d.angles, previous, quarter, &mut st.own)
        {
            st.took_other = false;
            return a;
        }
    }
    d.nearest_to(previous).angles
}

/// `Continuous::next` on each of `inner` interleaved streams (C order:
/// decomposition `i * inner + j` is frame i of stream j), and the scatter.
struct Pass<T> {
    streams: Vec<Stream<T>>,
    fixed: Fixed,
    quarter: T,
    scale: T,
}

impl<T: Float> Pass<T> {
    fn new(inner: usize, degrees: bool) -> Pass<T> {
        let zero = HalfTurns::new(0.0);
        let stream = Stream {
            previous: None,
            own: [zero; 3],
            other: [zero; 3],
            took_other: false,
        };
        Pass {
            streams: vec![stream; inner],
            fixed: Fixed::new(),
            quarter: T::from_f64(core::f64::consts::FRAC_PI_4),
            scale: if degrees { T::DEG_PER_RAD } else { T::ONE },
        }
    }

    /// Decompositions `first..first + decs.len()` of the batch, made
    /// continuous and written to the matching parts of the outputs.
    fn run(&mut self, first: usize, decs: &[Decomposition<T>], out: &mut Outputs<'_, T>) {
        let inner = self.streams.len();
        let end = first + decs.len();
        let angles = out.angles[3 * first..3 * end].chunks_exact_mut(3);
        let rest = out.locked[first..end]
            .iter_mut()
            .zip(&mut out.distance[first..end]);
        let mut j = first % inner;
        let (fixed, quarter) = (&self.fixed, self.quarter);
        for ((d, a), (l, s)) in decs.iter().zip(angles).zip(rest) {
            let st = &mut self.streams[j];
            let angles = match st.previous {
                None => d.angles,
                Some(prev) => nearest(st, fixed, quarter, d, &prev),
            };
            st.previous = Some(angles);
            a[0] = angles.a1 * self.scale;
            a[1] = angles.a2 * self.scale;
            a[2] = angles.a3 * self.scale;
            *l = d.lock.is_locked();
            *s = d.singularity_distance;
            j += 1;
            if j == inner {
                j = 0;
            }
        }
    }
}

/// The checked decomposition of one block, the index of a refused matrix
/// offset by the block's start.
fn checked_block<T: Float>(
    kind: SequenceKind,
    form: Form,
    tolerance: T,
    start: usize,
    ms: &[Matrix<T>],
    decs: &mut [Decomposition<T>],
) -> Result<(), Refused> {
    match kind.decompose_batch_checked(form, ms, decs, tolerance) {
        Err(CheckedBatchError::Refused(r)) => Err(Refused {
            index: start + r.index,
            error: r.error,
        }),
        // The lengths are equal by construction.
        _ => Ok(()),
    }
}

/// Checked decomposition of `input` made continuous along the first axis
/// of a batch whose trailing axes hold `inner` matrices; angles in
/// degrees when `degrees`. The first refused matrix (lowest index) is the
/// error; the outputs are then unspecified.
pub fn decompose<T: Float>(
    input: &[Matrix<T>],
    kind: SequenceKind,
    form: Form,
    tolerance: T,
    degrees: bool,
    inner: usize,
    mut out: Outputs<'_, T>,
) -> Result<(), Refused> {
    let n = input.len();
    if n == 0 || inner == 0 {
        return Ok(());
    }
    let mut pass = Pass::new(inner, degrees);
    if n < PARALLEL_MIN {
        // Block by block on this thread: each block's decompositions are
        // made continuous while they are in cache.
        let mut buf = batch::buffer(BLOCK.min(n));
        for (i, ms) in input.chunks(BLOCK).enumerate() {
            let decs = &mut buf[..ms.len()];
            if let Err(e) = checked_block(kind, form, tolerance, i * BLOCK, ms, decs) {
                // The first refused matrix, as the plain call reports it.
                check_rotations(input, tolerance)?;
                return Err(e);
            }
            pass.run(i * BLOCK, decs, &mut out);
        }
        return Ok(());
    }
    // Large batches: the decomposition on rayon's threads (as the plain
    // call), then the sequential pass.
    let mut decs = batch::buffer(n);
    let checked = input
        .par_chunks(BLOCK)
        .zip(decs.par_chunks_mut(BLOCK))
        .enumerate()
        .try_for_each(|(i, (ms, ds))| checked_block(kind, form, tolerance, i * BLOCK, ms, ds));
    if checked.is_err() {
        // Threads may stop at any refused block: report the first one.
        check_rotations(input, tolerance)?;
        checked?;
    }
    pass.run(0, &decs, &mut out);
    Ok(())
}
