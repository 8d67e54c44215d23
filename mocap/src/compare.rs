//! Choosing a sequence for a movement: all 12 sequences on one trial's joint rotations, ranked by how close each comes to gimbal lock.
//!
//! For every sequence, in one form, over the frames present:
//!
//! - the smallest distance to gimbal lock: degrees of the middle angle
//!   from its singular value (Cardan 90 - |a2|, Euler min(a2, 180 - a2),
//!   canonical a2);
//! - the share of frames within 10 and within 20 degrees of lock, where
//!   noise in the matrix is amplified by 1 / sin(distance) (6 and 3 times)
//!   in the outer angles;
//! - each angle's range (max - min, degrees) of the continuous angles
//!   ([`rotseq::continuity`]), so a wrap past +-180 does not count as a
//!   range of 360.
//!
//! Ranked best first: the largest smallest distance to lock, then the
//! fewer frames within 20 and within 10 degrees, then the order of
//! [`SequenceKind::ALL`].

use rotseq::continuity::make_continuous_frames;
use rotseq::{Form, SequenceKind};
use std::fmt::Write as _;

/// One sequence's line of the comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SequenceReport {
    /// The sequence.
    pub kind: SequenceKind,
    /// Smallest distance of the middle angle to its lock value over the
    /// trial, degrees.
    pub min_lock_distance: f64,
    /// Share of the present frames within 10 degrees of lock, 0 to 1.
    pub within_10: f64,
    /// Share of the present frames within 20 degrees of lock, 0 to 1.
    pub within_20: f64,
    /// Range (max - min) of a1, a2, a3 of the continuous angles, degrees.
    pub ranges: [f64; 3],
    /// Frames at (numerical) gimbal lock.
    pub locked: usize,
}

/// Why no comparison could be made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareError {
    /// No frame has a rotation.
    NoFrames,
}

impl std::fmt::Display for CompareError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("no frame of the trial has both segments: nothing to compare")
    }
}

impl std::error::Error for CompareError {}

/// Degrees of the middle angle `a2` (radians, canonical) from its lock.
pub fn lock_distance(kind: SequenceKind, a2: f64) -> f64 {
    let d = a2.to_degrees();
    if kind.is_euler() {
        d.min(180.0 - d)
    } else {
        90.0 - d.abs()
    }
}

/// The report of every sequence on `rotations` (the joint's rotation per
/// frame in `form`, e.g. T_c = R_dist^T R_prox in frame intrinsic, `None`
/// for a missing frame), ranked best first. The matrices are decomposed
/// unchecked: pass rotations (segment frames always are).
///
/// # Errors
/// [`CompareError::NoFrames`] when no frame is present.
///
/// ```
/// use rotseq::{Angles, Form, SequenceKind};
/// use rotseq_mocap::compare::compare_sequences;
///
/// // A flexion about z to 60 degrees: Z-X-Y keeps its middle angle at 0.
/// let frames: Vec<_> = (0..=60)
///     .map(|d| Some(SequenceKind::Zxy.compose_rows(Form::FrameIntrinsic, Angles::from_degrees(d as f64, 0.0, 0.0))))
///     .collect();
/// let ranked = compare_sequences(Form::FrameIntrinsic, &frames).unwrap();
/// assert_eq!(ranked.len(), 12);
/// assert_eq!(ranked[0].min_lock_distance, 90.0);
/// assert!(ranked[11].kind.is_euler());
/// ```
pub fn compare_sequences(
    form: Form,
    rotations: &[Option<[[f64; 3]; 3]>],
) -> Result<Vec<SequenceReport>, CompareError> {
    let present = rotations.iter().flatten().count();
    if present == 0 {
        return Err(CompareError::NoFrames);
    }
    let mut reports: Vec<SequenceReport> = SequenceKind::ALL
        .into_iter()
        .map(|kind| {
            let mut frames: Vec<_> = rotations
                .iter()
                .map(|m| m.map(|m| kind.decompose_unchecked(form, &m)))
                .collect();
            let distances: Vec<f64> = frames
                .iter()
                .flatten()
                .map(|d| lock_distance(kind, d.angles.a2))
                .collect();
            let locked = frames
                .iter()
                .flatten()
                .filter(|d| d.lock.is_locked())
                .count();
            make_continuous_frames(&mut frames);
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for d in frames.iter().flatten() {
                let a = d.angles.to_degrees();
                for i in 0..3 {
                    lo[i] = lo[i].min(a[i]);
                    hi[i] = hi[i].max(a[i]);
                }
            }
            let share = |limit: f64| {
                distances.iter().filter(|&&d| d <= limit).count() as f64 / present as f64
            };
            SequenceReport {
                kind,
                min_lock_distance: distances.iter().copied().fold(f64::INFINITY, f64::min),
                within_10: share(10.0),
                within_20: share(20.0),
                ranges: [0, 1, 2].map(|i| hi[i] - lo[i]),
                locked,
            }
        })
        .collect();
    // A stable sort keeps SequenceKind::ALL's order on full ties.
    reports.sort_by(|a, b| {
        b.min_lock_distance
            .total_cmp(&a.min_lock_distance)
            .then(a.within_20.total_cmp(&b.within_20))
            .then(a.within_10.total_cmp(&b.within_10))
    });
    Ok(reports)
}

/// The ranking as a Markdown table, best first.
pub fn markdown(reports: &[SequenceReport]) -> String {
    let mut s = String::from(
        "| rank | sequence | type | closest to lock (deg) | frames within 10 deg | within 20 deg | locked | a1 range (deg) | a2 range (deg) | a3 range (deg) |\n\
         |---:|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for (i, r) in reports.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.1} | {:.1}% | {:.1}% | {} | {:.1} | {:.1} | {:.1} |",
            i + 1,
            r.kind,
            if r.kind.is_euler() { "Euler" } else { "Cardan" },
            r.min_lock_distance + 0.0,
            100.0 * r.within_10,
            100.0 * r.within_20,
            r.locked,
            r.ranges[0] + 0.0,
            r.ranges[1] + 0.0,
            r.ranges[2] + 0.0,
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotseq::Angles;

    #[test]
    fn distances_shares_and_ranges() {
        assert!((lock_distance(SequenceKind::Xyz, -80f64.to_radians()) - 10.0).abs() < 1e-12);
        assert!((lock_distance(SequenceKind::Zxz, 170f64.to_radians()) - 10.0).abs() < 1e-12);
        // Y-X-Y through the arm at rest: elevation from 30 down to 5 and
        // back; the plane of elevation crosses 180.
        let frames: Vec<_> = (0..=50)
            .map(|i| {
                let e = 5.0 + (i as f64 - 25.0).abs();
                Some(SequenceKind::Yxy.compose_rows(
                    Form::FrameIntrinsic,
                    Angles::from_degrees(170.0 + i as f64 * 0.4, e, 0.0),
                ))
            })
            .collect();
        let r = compare_sequences(Form::FrameIntrinsic, &frames).unwrap();
        let yxy = r.iter().find(|r| r.kind == SequenceKind::Yxy).unwrap();
        assert!((yxy.min_lock_distance - 5.0).abs() < 1e-9);
        assert!((yxy.within_10 - 11.0 / 51.0).abs() < 1e-12);
        assert!((yxy.ranges[0] - 20.0).abs() < 1e-9, "{:?}", yxy.ranges);
        assert!((yxy.ranges[1] - 25.0).abs() < 1e-9);
        assert!(r[0].min_lock_distance >= r[11].min_lock_distance);
        assert_eq!(
            compare_sequences(Form::FrameIntrinsic, &[None]),
            Err(CompareError::NoFrames)
        );
        let table = markdown(&r);
        assert_eq!(table.lines().count(), 14);
        assert!(table.contains("| YXY | Euler | 5.0 | 21.6% |"), "{table}");
    }
}
