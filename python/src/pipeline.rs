//! The work on plain slices, run with the GIL released: checked
//! decomposition in blocks on rotseq's SIMD batch path, composition, and
//! the joint rotations T_c = R_dist^T R_prox; split over rayon's threads
//! for large batches. Nothing here touches Python.

use rayon::prelude::*;
use rotseq::batch::{self, BatchReal, CheckedBatchError, check_rotations};
use rotseq::{Decomposition, Form, SequenceKind, check_rotation};

/// A matrix the check refused: its position in the batch and why (rotseq's
/// own type, from its checked batch).
pub use rotseq::batch::Refused;

/// A row-major 3x3 matrix, as rotseq takes it.
pub type Matrix<T> = [[T; 3]; 3];

/// Matrices per block: rotseq's `batch::PAR_BLOCK` (about 30 us of work,
/// 288 KiB of f64 input: the check, the batch decomposition and the
/// scatter into the outputs run on a block while it is in L2).
pub const BLOCK: usize = 4096;

/// Batches at least this long are split over rayon's thread pool; shorter
/// ones run on the calling thread. 16 blocks (about 0.5 ms of work per
/// thread) keeps rayon's start-up and stealing small next to the work even
/// when the cores are shared. Measured on the 2-core CI machine while
/// other builds kept both cores busy (BENCHMARKS.md, "Python"): threads
/// gave no measurable gain there and cost 50% at 16384 matrices, hence
/// the margin; on idle cores the blocks are independent and scale.
pub const PARALLEL_MIN: usize = 16 * BLOCK;

/// The float types of the package: f64 and f32.
pub trait Float: BatchReal + numpy::Element {
    /// 180 / pi.
    const DEG_PER_RAD: Self;
    /// pi / 180.
    const RAD_PER_DEG: Self;
}

impl Float for f64 {
    const DEG_PER_RAD: f64 = 180.0 / core::f64::consts::PI;
    const RAD_PER_DEG: f64 = core::f64::consts::PI / 180.0;
}

impl Float for f32 {
    const DEG_PER_RAD: f32 = 180.0 / core::f32::consts::PI;
    const RAD_PER_DEG: f32 = core::f32::consts::PI / 180.0;
}

/// How a decomposition runs. Only `Auto` is reachable from the public
/// Python API; the others exist so the benchmark can measure the choices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// Check and batch-decompose block by block; threads from
    /// [`PARALLEL_MIN`] matrices on.
    Auto,
    /// As `Auto`, on the calling thread only.
    Serial,
    /// `SequenceKind::decompose` (the scalar checked path) per matrix, on
    /// the calling thread.
    PerElement,
    /// The batch path without the check, on the calling thread.
    Unchecked,
}

impl Strategy {
    pub fn parse(s: &str) -> Option<Strategy> {
        match s {
            "auto" => Some(Strategy::Auto),
            "serial" => Some(Strategy::Serial),
            "per-element" => Some(Strategy::PerElement),
            "unchecked" => Some(Strategy::Unchecked),
            _ => None,
        }
    }
}

/// The output buffers of a decomposition of n matrices: 3n angles, n lock
/// flags, n distances, C order.
pub struct Outputs<'a, T> {
    pub angles: &'a mut [T],
    pub locked: &'a mut [bool],
    pub distance: &'a mut [T],
}

/// One block of a decomposition: its number, input matrices and the
/// matching parts of the three outputs.
type Block<'a, T> = (
    usize,
    (
        ((&'a [Matrix<T>], &'a mut [T]), &'a mut [bool]),
        &'a mut [T],
    ),
);

/// Copies decompositions into the output buffers, angles times `scale`.
fn scatter<T: Float>(
    decs: &[Decomposition<T>],
    scale: T,
    angles: &mut [T],
    locked: &mut [bool],
    distance: &mut [T],
) {
    for (((d, a), l), s) in decs
        .iter()
        .zip(angles.chunks_exact_mut(3))
        .zip(locked.iter_mut())
        .zip(distance.iter_mut())
    {
        a[0] = d.angles.a1 * scale;
        a[1] = d.angles.a2 * scale;
        a[2] = d.angles.a3 * scale;
        *l = d.lock.is_locked();
        *s = d.singularity_distance;
    }
}

/// Decomposes every matrix of `input` in `form`, angles in degrees when
/// `degrees`. With a `tolerance`, every matrix is first checked as
/// `SequenceKind::decompose` checks it (finite, no reflection, M M^T = I
/// to within the tolerance); the first refused one (lowest index) is the
/// error, and the outputs are then unspecified.
///
/// Checked by rotseq's checked batch (`decompose_batch_checked`: per block
/// the batch decomposition, then `batch::check_rotations` on the block while
/// it is still in cache).
pub fn decompose<T: Float>(
    input: &[Matrix<T>],
    kind: SequenceKind,
    form: Form,
    tolerance: Option<T>,
    degrees: bool,
    strategy: Strategy,
    out: Outputs<'_, T>,
) -> Result<(), Refused> {
    let n = input.len();
    debug_assert_eq!(out.angles.len(), 3 * n);
    debug_assert_eq!(out.locked.len(), n);
    debug_assert_eq!(out.distance.len(), n);
    let scale = if degrees { T::DEG_PER_RAD } else { T::ONE };

    if strategy == Strategy::PerElement {
        let mut decs = Vec::with_capacity(n);
        for (index, m) in input.iter().enumerate() {
            let d = match tolerance {
                Some(tol) => kind
                    .decompose_with_tolerance(form, m, tol)
                    .map_err(|error| Refused { index, error })?,
                None => kind.decompose_rows_unchecked(form, m),
            };
            decs.push(d);
        }
        scatter(&decs, scale, out.angles, out.locked, out.distance);
        return Ok(());
    }
    let tolerance = if strategy == Strategy::Unchecked {
        None
    } else {
        tolerance
    };

    let block = |buf: &mut Vec<Decomposition<T>>,
                 (i, (((ms, a), l), s)): Block<'_, T>|
     -> Result<(), Refused> {
        let decs = &mut buf[..ms.len()];
        match tolerance {
            // rotseq checks each block right after decomposing it (the
            // order measured faster: BENCHMARKS.md, "Python"); a refused
            // block's outputs are discarded. The lengths are equal by
            // construction: a length mismatch cannot occur.
            Some(tol) => {
                if let Err(CheckedBatchError::Refused(r)) =
                    kind.decompose_batch_checked(form, ms, decs, tol)
                {
                    return Err(Refused {
                        index: i * BLOCK + r.index,
                        error: r.error,
                    });
                }
            }
            // The lengths are equal by construction: the error cannot occur.
            None => {
                let _ = kind.decompose_batch(form, ms, decs);
            }
        }
        scatter(decs, scale, a, l, s);
        Ok(())
    };

    let result = if strategy == Strategy::Auto && n >= PARALLEL_MIN {
        input
            .par_chunks(BLOCK)
            .zip(out.angles.par_chunks_mut(3 * BLOCK))
            .zip(out.locked.par_chunks_mut(BLOCK))
            .zip(out.distance.par_chunks_mut(BLOCK))
            .enumerate()
            .try_for_each_init(|| batch::buffer(BLOCK), block)
    } else {
        let mut buf = batch::buffer(BLOCK.min(n));
        input
            .chunks(BLOCK)
            .zip(out.angles.chunks_mut(3 * BLOCK))
            .zip(out.locked.chunks_mut(BLOCK))
            .zip(out.distance.chunks_mut(BLOCK))
            .enumerate()
            .try_for_each(|item| block(&mut buf, item))
    };
    match (result, tolerance) {
        // Threads may stop at any refused block: report the first one.
        (Err(_), Some(tol)) => check_rotations(input, tol),
        (r, _) => r,
    }
}

/// How [`decompose_trial`] treats a batch: which rows are missing, and
/// whether the angles are made continuous.
pub struct TrialOptions<'a> {
    /// `missing[i]`: matrix i is a missing frame (NaN angles, not locked,
    /// NaN distance; not checked, and skipped by the continuity).
    pub missing: Option<&'a [bool]>,
    /// `Some(inner)`: continuity along the first axis of a batch whose
    /// trailing axes hold `inner` matrices (C order: matrix `i * inner + j`
    /// is frame i of stream j); each stream is made continuous on its own.
    pub continuous: Option<usize>,
}

/// [`decompose`] for trials: missing frames and continuity along the first
/// axis (`rotseq::continuity::make_continuous_frames` on each stream: the
/// first present frame canonical, every later one the solution nearest the
/// previous present frame, a gap skipped). The check (with a `tolerance`)
/// covers the present frames; the first refused one is the error.
pub fn decompose_trial<T: Float>(
    input: &[Matrix<T>],
    kind: SequenceKind,
    form: Form,
    tolerance: Option<T>,
    degrees: bool,
    options: TrialOptions<'_>,
    out: Outputs<'_, T>,
) -> Result<(), Refused> {
    let n = input.len();
    let present = |i: usize| options.missing.is_none_or(|m| !m[i]);
    if let Some(tol) = tolerance {
        match options.missing {
            None => check_rotations(input, tol)?,
            Some(_) => {
                for (index, m) in input.iter().enumerate().filter(|(i, _)| present(*i)) {
                    check_rotation(m, tol).map_err(|error| Refused { index, error })?;
                }
            }
        }
    }
    let mut decs = batch::buffer(n);
    // The lengths are equal by construction: the error cannot occur.
    let _ = kind.decompose_batch(form, input, &mut decs);
    let mut frames: Vec<Option<Decomposition<T>>> = decs
        .into_iter()
        .enumerate()
        .map(|(i, d)| present(i).then_some(d))
        .collect();
    if let Some(inner) = options.continuous.filter(|&k| k > 0) {
        let mut stream = Vec::with_capacity(n / inner);
        for j in 0..inner {
            stream.clear();
            stream.extend(frames.iter().skip(j).step_by(inner).copied());
            rotseq::continuity::make_continuous_frames(&mut stream);
            for (f, d) in frames.iter_mut().skip(j).step_by(inner).zip(&stream) {
                *f = *d;
            }
        }
    }
    let scale = if degrees { T::DEG_PER_RAD } else { T::ONE };
    let nan = T::from_f64(f64::NAN);
    for (((f, a), l), s) in frames
        .iter()
        .zip(out.angles.chunks_exact_mut(3))
        .zip(out.locked.iter_mut())
        .zip(out.distance.iter_mut())
    {
        match f {
            Some(d) => {
                a[0] = d.angles.a1 * scale;
                a[1] = d.angles.a2 * scale;
                a[2] = d.angles.a3 * scale;
                *l = d.lock.is_locked();
                *s = d.singularity_distance;
            }
            None => {
                a.fill(nan);
                *l = false;
                *s = nan;
            }
        }
    }
    Ok(())
}

/// Composes every angle triple of `angles` (radians, or degrees when
/// `degrees`) in `form` into `out`, by rotseq's SIMD batch compose
/// (`SequenceKind::compose_batch`: vector sin/cos on the widest lanes the
/// CPU has, the scalar compose for blocks holding a non-finite or huge
/// angle), a block of [`BLOCK`] triples at a time; degrees are scaled into
/// a per-block buffer first, so the input array is never copied whole.
pub fn compose<T: Float>(
    angles: &[[T; 3]],
    kind: SequenceKind,
    form: Form,
    degrees: bool,
    out: &mut [Matrix<T>],
) {
    debug_assert_eq!(angles.len(), out.len());
    let block = |(a, o): (&[[T; 3]], &mut [Matrix<T>])| {
        // Lengths are equal block by block, so compose_batch cannot refuse.
        let _ = if degrees {
            let scaled: Vec<[T; 3]> = a.iter().map(|t| t.map(|x| x * T::RAD_PER_DEG)).collect();
            kind.compose_batch(form, &scaled, o)
        } else {
            kind.compose_batch(form, a, o)
        };
    };
    if angles.len() >= PARALLEL_MIN {
        angles
            .par_chunks(BLOCK)
            .zip(out.par_chunks_mut(BLOCK))
            .for_each(block);
    } else {
        for pair in angles.chunks(BLOCK).zip(out.chunks_mut(BLOCK)) {
            block(pair);
        }
    }
}

/// The joint rotations of [`joint_rotations`], and which frames are
/// missing (`None`: none is).
pub type Joint<T> = (Vec<Matrix<T>>, Option<Vec<bool>>);

/// Which input of [`joint_rotations`] was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Segment {
    Proximal,
    Distal,
}

/// T_c = R_dist^T R_prox (CONVENTIONS eq. 1.15) frame by frame, after
/// checking that both segment rotations are rotations to within
/// `tolerance` (T_c itself is not checked again: its deviation from
/// orthonormality is up to the sum of the two inputs', which would refuse
/// inputs that pass).
pub fn joint_rotations<T: Float>(
    proximal: &[Matrix<T>],
    distal: &[Matrix<T>],
    tolerance: T,
) -> Result<Joint<T>, (Segment, Refused)> {
    debug_assert_eq!(proximal.len(), distal.len());
    // A matrix of NaN only is a missing frame (segment_frames gives one
    // where a marker is missing): its joint angles are NaN, it is not
    // checked. A matrix with some NaN entries is still refused.
    let all_nan = |m: &Matrix<T>| m.iter().flatten().all(|x| x.to_f64().is_nan());
    if proximal.iter().chain(distal).any(all_nan) {
        let missing: Vec<bool> = proximal
            .iter()
            .zip(distal)
            .map(|(p, d)| all_nan(p) || all_nan(d))
            .collect();
        for (which, ms) in [(Segment::Proximal, proximal), (Segment::Distal, distal)] {
            for (index, m) in ms.iter().enumerate().filter(|(i, _)| !missing[*i]) {
                check_rotation(m, tolerance).map_err(|error| (which, Refused { index, error }))?;
            }
        }
        let joint = proximal.iter().zip(distal).map(joint_product).collect();
        return Ok((joint, Some(missing)));
    }
    let check = |ms: &[Matrix<T>], which| -> Result<(), (Segment, Refused)> {
        let run = |ms: &[Matrix<T>]| check_rotations(ms, tolerance);
        let r = if ms.len() >= PARALLEL_MIN {
            ms.par_chunks(BLOCK).try_for_each(run)
        } else {
            run(ms)
        };
        r.or_else(|_| run(ms)).map_err(|r| (which, r))
    };
    check(proximal, Segment::Proximal)?;
    check(distal, Segment::Distal)?;
    let joint = if proximal.len() >= PARALLEL_MIN {
        proximal.par_iter().zip(distal).map(joint_product).collect()
    } else {
        proximal.iter().zip(distal).map(joint_product).collect()
    };
    Ok((joint, None))
}

/// R_dist^T R_prox of one frame.
fn joint_product<T: Float>((p, d): (&Matrix<T>, &Matrix<T>)) -> Matrix<T> {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| d[0][i] * p[0][j] + d[1][i] * p[1][j] + d[2][i] * p[2][j])
    })
}

/// The rotation nearest to each matrix (rotseq::nearest_rotation, in f64).
pub fn nearest_rotations<T: Float>(
    input: &[Matrix<T>],
    out: &mut [Matrix<T>],
) -> Result<(), Refused> {
    let one = |index: usize, m: &Matrix<T>, o: &mut Matrix<T>| -> Result<(), Refused> {
        let m64 = nalgebra_matrix(m);
        let r = rotseq::nearest_rotation(&m64).map_err(|error| Refused { index, error })?;
        *o = core::array::from_fn(|i| core::array::from_fn(|j| T::from_f64(r[(i, j)])));
        Ok(())
    };
    let result = if input.len() >= PARALLEL_MIN {
        input
            .par_iter()
            .zip(out.par_iter_mut())
            .enumerate()
            .try_for_each(|(i, (m, o))| one(i, m, o))
    } else {
        input
            .iter()
            .zip(out.iter_mut())
            .enumerate()
            .try_for_each(|(i, (m, o))| one(i, m, o))
    };
    if result.is_err() {
        // Report the first refused matrix, whichever thread stopped first.
        let mut scratch = [[T::ZERO; 3]; 3];
        for (i, m) in input.iter().enumerate() {
            one(i, m, &mut scratch)?;
        }
    }
    result
}

fn nalgebra_matrix<T: Float>(m: &Matrix<T>) -> nalgebra::Matrix3<f64> {
    nalgebra::Matrix3::from_fn(|i, j| m[i][j].to_f64())
}
