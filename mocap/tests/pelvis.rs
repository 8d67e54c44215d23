//! Pelvis angles relative to the walking direction against Vicon's Plug-in Gait `RPelvisAngles` and `LPelvisAngles` on the c3d.org sample `gait-pig-nz.c3d`.
//!
//! The sample holds the pelvis bone markers (PELO, PELA, PELL, PELP) and
//! Vicon's own pelvis angles, stored as points. The progression frame from
//! the pelvis origin's net displacement, T_c = R_pelvis^T R_progression in
//! Y-X-Z frame intrinsic and the presets' signs must reproduce them in
//! every frame to 1e-3 degrees.

use nalgebra::Vector3;
use rotseq_mocap::frames::{Reference, Up, progression_frame, trial_angles_in};
use rotseq_mocap::markers;
use rotseq_mocap::trial::Segment;
use rotseq_mocap::{Construction, Preset};
use std::path::PathBuf;

/// The tolerance of the validation, degrees (as for the hips and knees).
const TOLERANCE_DEG: f64 = 1e-3;

fn sample() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d")
}

fn pelvis() -> Segment {
    Segment {
        markers: ["PELO", "PELA", "PELL", "PELP"].map(String::from).to_vec(),
        construction: Construction::AxisPoints,
    }
}

#[test]
fn pelvis_angles_match_vicon_in_all_301_frames() {
    let pelvis = pelvis();
    let mut wanted = pelvis.markers.clone();
    wanted.extend(["RPelvisAngles", "LPelvisAngles"].map(String::from));
    let trial = markers::load(&sample(), &wanted, None).unwrap();
    assert_eq!(trial.frames.len(), 301);

    // The subject walks along -X of the lab: x = -X, y = -Y, z = +Z.
    let r = progression_frame(trial.marker("PELO").unwrap(), Up::default()).unwrap();
    assert_eq!(r.matrix().column(0), Vector3::new(-1.0, 0.0, 0.0));
    assert_eq!(r.matrix().column(1), Vector3::new(0.0, -1.0, 0.0));

    for (preset, vicon) in [
        ("pig-right-pelvis", "RPelvisAngles"),
        ("pig-left-pelvis", "LPelvisAngles"),
    ] {
        let p = Preset::find(preset).unwrap();
        let angles = trial_angles_in(
            &trial,
            p.kind,
            Reference::Progression,
            Up::default(),
            &pelvis,
        )
        .unwrap();
        let v = trial.marker(vicon).unwrap();
        let mut worst = [0.0f64; 3];
        let mut compared = 0;
        for (a, v) in angles.iter().zip(v) {
            let (a, v) = (a.expect("every frame is valid"), v.expect("Vicon's angle"));
            let ours = p.apply_signs(a.angles.to_degrees());
            compared += 1;
            for k in 0..3 {
                worst[k] = worst[k].max((ours[k] - v[k]).abs());
            }
            assert!(!a.lock.is_locked());
        }
        eprintln!("{vicon}: max deviation {worst:?} degrees over {compared} frames");
        assert_eq!(compared, 301);
        assert!(
            worst.iter().all(|&w| w <= TOLERANCE_DEG),
            "{vicon}: {worst:?} degrees"
        );
    }
}

#[test]
fn the_lab_frame_is_not_the_walking_direction_here() {
    // Relative to the lab axes the pelvis is turned 180 degrees about the
    // vertical (walking along -X): the rotation angle misses Vicon's by
    // about 180, so the match above needs the progression frame.
    let pelvis = pelvis();
    let mut wanted = pelvis.markers.clone();
    wanted.push("RPelvisAngles".into());
    let trial = markers::load(&sample(), &wanted, None).unwrap();
    let p = Preset::find("pig-right-pelvis").unwrap();
    let lab = trial_angles_in(&trial, p.kind, Reference::Lab, Up::default(), &pelvis).unwrap();
    let v = trial.marker("RPelvisAngles").unwrap()[0].unwrap();
    let ours = p.apply_signs(lab[0].unwrap().angles.to_degrees());
    let miss = (0..3).map(|k| (ours[k] - v[k]).abs()).fold(0.0, f64::max);
    assert!(miss > 90.0, "{ours:?} vs {v:?}");
}
