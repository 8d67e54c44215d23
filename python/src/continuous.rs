//! `decompose(..., continuous=True)` without missing frames: the checked
//! batch decomposition block by block, then the continuity pass and the
//! scatter into the outputs while the block is in cache. The pass gives
//! exactly what `rotseq::continuity::Continuous` gives frame by frame
//! (the tests compare the bits with the general trial path); it only
//! skips the full comparison of `Decomposition::nearest_to` where its
//! answer is known (see [`nearest`]). That skip is what
//! makes the continuous call cost about as much as the plain one instead
//! of several times it.

use crate::pipeline::{BLOCK, Float, Matrix, Outputs, PARALLEL_MIN, Refused};
use rayon::prelude::*;
use rotseq::batch::{self, CheckedBatchError, check_rotations};
use rotseq::{Angles, Decomposition, Form, Real, SequenceKind};

/// pi as two f64, as `rotseq::continuity` shifts angles by half turns.
const PI_HI: f64 = core::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_2e-16;

/// `a + half_turns * pi` rounded once: `rotseq::continuity`'s private
/// `add_half_turns`, operation for operation, so the shifted angles have
/// its bits (the trial-path comparison in the tests holds it to that).
#[inline]
fn add_half_turns<T: Real>(a: T, half_turns: f64) -> T {
    if half_turns == 0.0 {
        return a;
    }
    let a = a.to_f64();
    let p = half_turns * PI_HI;
    let p_err = half_turns.mul_add(PI_HI, -p);
    let s = a + p;
    let bp = s - a;
    let s_err = (a - (s - bp)) + (p - bp);
    T::from_f64(s + (s_err + p_err + half_turns * PI_LO))
}

/// 1 / (2 pi).
const INV_TURN: f64 = 1.0 / (2.0 * PI_HI);

/// `a` shifted by whole turns towards `previous`, if that brings it
/// within `quarter` (pi/4) of it; `None` otherwise. Where it does, the
/// number of turns is the one `rotseq::continuity`'s private `near`
/// computes as `((previous - a) / (2 pi)).round()`: the quotient is then
/// within 1/8 of that whole number, so the cheaper product and truncation
/// here find the same one (they may differ only near half a turn, where
/// the result is pi from `previous` and refused). The shift itself is
/// `near`'s, `add_half_turns(a, 2 turns)`, so the bits are the same.
#[inline]
fn near_within<T: Real>(a: T, previous: T, quarter: T) -> Option<T> {
    let q = (previous.to_f64() - a.to_f64()) * INV_TURN;
    // Truncation of q +- 1/2 (saturating; NaN is 0, then refused below).
    let turns = (q + 0.5f64.copysign(q)) as i64 as f64;
    let shifted = if turns == 0.0 {
        a
    } else {
        add_half_turns(a, 2.0 * turns)
    };
    ((shifted - previous).abs() < quarter).then_some(shifted)
}

/// Every angle of `a` within `quarter` of `previous` after whole turns.
#[inline]
fn all_within<T: Real>(a: &Angles<T>, previous: &Angles<T>, quarter: T) -> Option<Angles<T>> {
    Some(Angles::new(
        near_within(a.a1, previous.a1, quarter)?,
        near_within(a.a2, previous.a2, quarter)?,
        near_within(a.a3, previous.a3, quarter)?,
    ))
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
/// candidate (NaN included), takes `nearest_to` itself.
#[inline]
fn nearest<T: Float>(d: &Decomposition<T>, previous: &Angles<T>, quarter: T) -> Angles<T> {
    if !d.lock.is_locked() {
        if let Some(own) = all_within(&d.angles, previous, quarter) {
            return own;
        }
        if let Some(other) = all_within(&d.alternative().angles, previous, quarter) {
            return other;
        }
    }
    d.nearest_to(previous).angles
}

/// The streams' previous outputs and the scatter into the outputs:
/// `Continuous::next` on each of `inner` interleaved streams (C order:
/// decomposition `i * inner + j` is frame i of stream j).
struct Pass<T> {
    previous: Vec<Option<Angles<T>>>,
    quarter: T,
    scale: T,
}

impl<T: Float> Pass<T> {
    fn new(inner: usize, degrees: bool) -> Pass<T> {
        Pass {
            previous: vec![None; inner],
            quarter: T::from_f64(core::f64::consts::FRAC_PI_4),
            scale: if degrees { T::DEG_PER_RAD } else { T::ONE },
        }
    }

    /// Decompositions `first..first + decs.len()` of the batch, made
    /// continuous and written to the matching parts of the outputs.
    fn run(&mut self, first: usize, decs: &[Decomposition<T>], out: &mut Outputs<'_, T>) {
        let inner = self.previous.len();
        let end = first + decs.len();
        let angles = out.angles[3 * first..3 * end].chunks_exact_mut(3);
        let rest = out.locked[first..end]
            .iter_mut()
            .zip(&mut out.distance[first..end]);
        let mut j = first % inner;
        for ((d, a), (l, s)) in decs.iter().zip(angles).zip(rest) {
            let p = &mut self.previous[j];
            let angles = match p {
                None => d.angles,
                Some(prev) => nearest(d, prev, self.quarter),
            };
            *p = Some(angles);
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
