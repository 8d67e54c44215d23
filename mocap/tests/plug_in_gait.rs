//! rotseq-mocap against Vicon's Plug-in Gait on the c3d.org sample `gait-pig-nz.c3d` (tests/data).
//!
//! The sample holds Plug-in Gait's bone markers (an origin and a point on
//! each axis per segment) and Vicon's own joint angles (`RHipAngles` and so
//! on, stored as points). The segment frames, T_c = R_dist^T R_prox
//! (eq. 1.15) and the presets' signs must reproduce them to 1e-3 degrees:
//! once from the markers as read here with `c3dio` directly, once through
//! the crate's own reader ([`rotseq_mocap::markers::load`]) and
//! [`rotseq_mocap::trial::trial_angles`].

use c3dio::C3d;
use nalgebra::{Rotation3, Vector3};
use rotseq_mocap::joint::trial_joint_angles;
use rotseq_mocap::markers;
use rotseq_mocap::trial::{Segment, trial_angles};
use rotseq_mocap::{Construction, Preset, segment_frame};
use std::path::PathBuf;

/// The tolerance of the validation, degrees.
const TOLERANCE_DEG: f64 = 1e-3;

fn sample() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d")
}

/// The four joints: preset, proximal and distal bone-marker prefixes, and
/// Vicon's output.
const JOINTS: [(&str, &str, &str, &str); 4] = [
    ("pig-right-hip", "PEL", "RFE", "RHipAngles"),
    ("pig-left-hip", "PEL", "LFE", "LHipAngles"),
    ("pig-right-knee", "RFE", "RTI", "RKneeAngles"),
    ("pig-left-knee", "LFE", "LTI", "LKneeAngles"),
];

/// The four bone markers of a segment in O,X,Y,Z order: Plug-in Gait's
/// x = A - O (anterior), y = L - O (lateral), z = P - O (proximal).
fn bone(prefix: &str) -> [String; 4] {
    ["O", "A", "L", "P"].map(|s| format!("{prefix}{s}"))
}

struct Sample {
    c3d: C3d,
}

impl Sample {
    fn load() -> Sample {
        let c3d = C3d::load_path(sample()).expect("tests/data/c3d-org-sample03/gait-pig-nz.c3d");
        Sample { c3d }
    }

    fn column(&self, label: &str) -> usize {
        self.c3d
            .points
            .labels
            .iter()
            .position(|l| l.trim() == label)
            .unwrap_or_else(|| panic!("no {label}"))
    }

    /// The point in every frame, `None` where its residual word is -1.
    fn point(&self, label: &str) -> Vec<Option<Vector3<f64>>> {
        let c = self.column(label);
        let p = &self.c3d.points;
        (0..p.rows())
            .map(|r| {
                let m = &p[(r, c)];
                let missing = m.residual < 0.0 && m.cameras.iter().all(|&b| b);
                (!missing).then(|| Vector3::from(m.point.map(f64::from)))
            })
            .collect()
    }

    fn segment(&self, prefix: &str) -> Vec<Option<Rotation3<f64>>> {
        let markers = bone(prefix).map(|l| self.point(&l));
        (0..self.c3d.points.rows())
            .map(|r| {
                let m: Option<Vec<Vector3<f64>>> = markers.iter().map(|m| m[r]).collect();
                m.map(|m| segment_frame(Construction::AxisPoints, &m).expect("a segment frame"))
            })
            .collect()
    }
}

/// The largest deviation, per angle, over the frames both sides have.
fn deviation(ours: &[Option<[f64; 3]>], vicon: &[Option<Vector3<f64>>]) -> ([f64; 3], usize) {
    let mut worst = [0.0f64; 3];
    let mut compared = 0;
    for (a, v) in ours.iter().zip(vicon) {
        if let (Some(a), Some(v)) = (a, v) {
            compared += 1;
            for k in 0..3 {
                worst[k] = worst[k].max((a[k] - v[k]).abs());
            }
        }
    }
    (worst, compared)
}

#[test]
fn library_matches_vicon_plug_in_gait_hips_and_knees() {
    let s = Sample::load();
    let frames = s.c3d.points.rows();
    assert_eq!(frames, 301, "frames 300-600");
    for (preset, prox, dist, vicon) in JOINTS {
        let p = Preset::find(preset).unwrap();
        let angles = trial_joint_angles(p.kind, &s.segment(prox), &s.segment(dist)).unwrap();
        assert_eq!(angles.len(), frames);
        let ours: Vec<Option<[f64; 3]>> = angles
            .iter()
            .map(|d| d.map(|d| p.apply_signs(d.angles.to_degrees())))
            .collect();
        let (worst, compared) = deviation(&ours, &s.point(vicon));
        eprintln!("{vicon}: max deviation {worst:?} degrees over {compared} frames");
        assert_eq!(
            compared, frames,
            "{vicon}: every frame is valid in this file"
        );
        assert!(
            worst.iter().all(|&w| w <= TOLERANCE_DEG),
            "{vicon}: max deviation {worst:?} degrees > {TOLERANCE_DEG}"
        );
        assert!(angles.iter().flatten().all(|d| !d.lock.is_locked()));
    }
}

#[test]
fn only_frame_intrinsic_with_the_stated_signs_reproduces_vicon() {
    // The other three forms of the same sequence miss by degrees: the match
    // above is not a coincidence of small angles.
    use rotseq::Form;
    let s = Sample::load();
    let (preset, prox, dist, vicon) = JOINTS[0];
    let p = Preset::find(preset).unwrap();
    let (rp, rd) = (s.segment(prox), s.segment(dist));
    for form in [
        Form::FrameExtrinsic,
        Form::VectorIntrinsic,
        Form::VectorExtrinsic,
    ] {
        let ours: Vec<Option<[f64; 3]>> = rp
            .iter()
            .zip(&rd)
            .map(|(a, b)| {
                let (a, b) = (a.unwrap(), b.unwrap());
                let t = rotseq_mocap::joint::joint_rotation(a.matrix(), b.matrix());
                let d = p.kind.decompose(form, &t).unwrap();
                Some(p.apply_signs(d.angles.to_degrees()))
            })
            .collect();
        let (worst, _) = deviation(&ours, &s.point(vicon));
        assert!(worst.iter().any(|&w| w > 1.0), "{form:?}: {worst:?}");
    }
}

#[test]
fn the_crates_reader_and_trial_angles_match_vicon() {
    let s = Sample::load();
    for (preset, prox, dist, vicon) in JOINTS {
        let p = Preset::find(preset).unwrap();
        let segment = |prefix| Segment {
            markers: bone(prefix).to_vec(),
            construction: Construction::AxisPoints,
        };
        let (proximal, distal) = (segment(prox), segment(dist));
        let labels: Vec<String> = proximal
            .markers
            .iter()
            .chain(&distal.markers)
            .cloned()
            .collect();
        let trial = markers::load(&sample(), &labels, None).unwrap();
        assert_eq!(trial.frames.first(), Some(&300));
        assert_eq!(trial.times[0], Some(299.0 / 120.0));
        let angles = trial_angles(&trial, p.kind, &proximal, &distal).unwrap();
        let ours: Vec<Option<[f64; 3]>> = angles
            .iter()
            .map(|d| d.map(|d| p.apply_signs(d.angles.to_degrees())))
            .collect();
        let (worst, compared) = deviation(&ours, &s.point(vicon));
        assert_eq!(compared, 301, "{vicon}");
        assert!(
            worst.iter().all(|&w| w <= TOLERANCE_DEG),
            "{vicon}: {worst:?}"
        );
    }
}
