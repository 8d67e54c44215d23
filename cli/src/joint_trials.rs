//! The trial options of `rotseq joint-angles`: `--proximal lab|progression`, `--continuous`, `--velocity` and `--compare-sequences`.
//!
//! Kept apart from `joint_angles.rs`, which parses the segments and writes
//! the CSV and the plot; this module turns those options into calls of
//! `rotseq_mocap` (frames, continuity, velocity, compare).

use nalgebra::Rotation3;
use rotseq::Form;
use rotseq_mocap::compare::{SequenceReport, compare_sequences};
use rotseq_mocap::frames::{Reference, Up, reference_and_segment};
use rotseq_mocap::joint::joint_rotation;
use rotseq_mocap::markers::Trial;
use rotseq_mocap::trial::Segment;
pub use rotseq_mocap::velocity::JointVelocity;
use rotseq_mocap::velocity::joint_angular_velocity;

/// `--proximal`: a segment of markers, or a reference frame by name.
#[derive(Clone, Debug)]
pub enum Proximal {
    /// Markers O,X,Y,Z or O,A,P.
    Segment(Segment),
    /// `lab` or `progression`.
    Reference(Reference),
}

impl Proximal {
    /// The reference frame named by `--proximal`, if it names one.
    pub fn reference(name: &str) -> Option<Reference> {
        match name.trim() {
            "lab" => Some(Reference::Lab),
            "progression" => Some(Reference::Progression),
            _ => None,
        }
    }

    /// The markers the proximal side needs read.
    pub fn markers(&self) -> &[String] {
        match self {
            Proximal::Segment(s) => &s.markers,
            Proximal::Reference(_) => &[],
        }
    }

    /// Its name in a plot title.
    pub fn name(&self) -> Option<&'static str> {
        match self {
            Proximal::Segment(_) => None,
            Proximal::Reference(Reference::Lab) => Some("the lab axes"),
            Proximal::Reference(Reference::Progression) => Some("the walking direction"),
        }
    }
}

/// The proximal and distal segment frames of every row (the proximal one
/// repeated when it is a reference frame); rows the geometry refuses are
/// `None`, like rows with a missing marker (the angles report them).
#[allow(clippy::type_complexity)]
pub fn segment_frames(
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
) -> Result<(Vec<Option<Rotation3<f64>>>, Vec<Option<Rotation3<f64>>>), String> {
    match proximal {
        Proximal::Reference(r) => {
            reference_and_segment(trial, *r, Up::default(), distal, &mut Vec::new())
                .map_err(|e| e.to_string())
        }
        Proximal::Segment(p) => {
            // The proximal segment's frames, as the distal segment of a
            // reference: the lab reference leaves them as they are.
            let (_, p) =
                reference_and_segment(trial, Reference::Lab, Up::default(), p, &mut Vec::new())
                    .map_err(|e| e.to_string().replace("distal segment", "proximal segment"))?;
            let (_, d) = reference_and_segment(
                trial,
                Reference::Lab,
                Up::default(),
                distal,
                &mut Vec::new(),
            )
            .map_err(|e| e.to_string())?;
            Ok((p, d))
        }
    }
}

/// The times of the rows, seconds: the trial's own, or the error that
/// says to give `--rate`.
pub fn times(trial: &Trial) -> Result<Vec<f64>, String> {
    trial
        .times
        .iter()
        .map(|t| t.ok_or(()))
        .collect::<Result<Vec<f64>, ()>>()
        .map_err(|()| {
            "--velocity needs the time of every frame: give --rate HZ for a CSV without a `time` column".into()
        })
}

/// `--velocity`: the joint angular velocity of every row.
pub fn velocity(
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
) -> Result<Vec<Option<JointVelocity>>, String> {
    let (p, d) = segment_frames(trial, proximal, distal)?;
    joint_angular_velocity(&p, &d, &times(trial)?).map_err(|e| e.to_string())
}

/// The names of the `--velocity` columns, after the lock column.
pub const VELOCITY_COLUMNS: [&str; 6] = [
    "w_distal_x",
    "w_distal_y",
    "w_distal_z",
    "w_proximal_x",
    "w_proximal_y",
    "w_proximal_z",
];

/// One row's `--velocity` cells (with their leading commas), in degrees
/// or radians per second; empty where there is no central difference.
pub fn velocity_cells(w: &Option<JointVelocity>, degrees: bool) -> String {
    match w {
        None => ",".repeat(VELOCITY_COLUMNS.len()),
        Some(w) => {
            let k = if degrees {
                180.0 / std::f64::consts::PI
            } else {
                1.0
            };
            let v = [w.distal, w.proximal];
            v.iter()
                .flat_map(|v| v.iter().map(move |x| format!(",{}", x * k + 0.0)))
                .collect()
        }
    }
}

/// `--compare-sequences`: the 12 sequences on the trial's joint rotations
/// (T_c = R_dist^T R_prox, frame intrinsic), ranked.
pub fn compare(
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
) -> Result<Vec<SequenceReport>, String> {
    let (p, d) = segment_frames(trial, proximal, distal)?;
    let rotations: Vec<Option<[[f64; 3]; 3]>> = p
        .iter()
        .zip(&d)
        .map(|(p, d)| match (p, d) {
            (Some(p), Some(d)) => {
                let t = joint_rotation(p.matrix(), d.matrix());
                Some([0, 1, 2].map(|i| [0, 1, 2].map(|j| t[(i, j)])))
            }
            _ => None,
        })
        .collect();
    compare_sequences(Form::FrameIntrinsic, &rotations).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn names_and_cells() {
        assert_eq!(Proximal::reference("lab"), Some(Reference::Lab));
        assert_eq!(
            Proximal::reference(" progression"),
            Some(Reference::Progression)
        );
        assert_eq!(Proximal::reference("PELO,PELA,PELL,PELP"), None);
        assert_eq!(velocity_cells(&None, true), ",,,,,,");
        let w = JointVelocity {
            distal: Vector3::new(1.0, -0.0, 0.5),
            proximal: Vector3::new(0.0, 1.0, 0.0),
        };
        assert_eq!(velocity_cells(&Some(w), false), ",1,0,0.5,0,1,0");
    }
}
