//! rotseq-mocap against Vicon's Plug-in Gait on the c3d.org sample `gait-pig-nz.c3d` (tests/data).
//!
//! The sample holds Plug-in Gait's bone markers (an origin and a point on
//! each axis per segment) and Vicon's own joint angles (`RHipAngles` and so
//! on, stored as points). The segment frames, T_c = R_dist^T R_prox
//! (eq. 1.15) and the presets' signs must reproduce them to 1e-3 degrees:
//! once from the markers as read here with `c3dio` directly, once through
//! the crate's own reader ([`rotseq_mocap::markers::load`]) and
//! [`rotseq_mocap::trial::trial_angles`].

use nalgebra::{Rotation3, Vector3};
use rotseq_mocap::joint::trial_joint_angles;
use rotseq_mocap::markers;
use rotseq_mocap::trial::{Segment, trial_angles};
use rotseq_mocap::{Construction, Preset, segment_frame};

#[path = "common/vicon.rs"]
mod vicon;
use vicon::{JOINTS, Sample, TOLERANCE_DEG, bone, deviation, sample};

/// The frames of a segment from its four bone markers, per frame.
fn segment(s: &Sample, prefix: &str) -> Vec<Option<Rotation3<f64>>> {
    let markers = bone(prefix).map(|l| s.point(&l));
    (0..s.c3d.points.rows())
        .map(|r| {
            let m: Option<Vec<Vector3<f64>>> = markers.iter().map(|m| m[r]).collect();
            m.map(|m| segment_frame(Construction::AxisPoints, &m).expect("a segment frame"))
        })
        .collect()
}

#[test]
fn library_matches_vicon_plug_in_gait_hips_and_knees() {
    let s = Sample::load();
    let frames = s.c3d.points.rows();
    assert_eq!(frames, 301, "frames 300-600");
    for (preset, prox, dist, vicon) in JOINTS {
        let p = Preset::find(preset).unwrap();
        let angles = trial_joint_angles(p.kind, &segment(&s, prox), &segment(&s, dist)).unwrap();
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
    let (rp, rd) = (segment(&s, prox), segment(&s, dist));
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
