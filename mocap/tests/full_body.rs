//! The Plug-in Gait model against Vicon's own 26 angle outputs in the full-body trials of tests/data/pycgm-full-body.
//!
//! Each file holds the bone markers of every segment and Vicon's outputs
//! (`LHipAngles` ... `RHeadAngles`, degrees) as points. Every output of
//! [`rotseq_mocap::model::run`] must be there, and within 1e-3 degrees of
//! Vicon's in every frame Vicon has (compared modulo 360: both are
//! wrapped into (-180, 180], and a value at the seam is the same angle).

use nalgebra::Vector3;
use rotseq_mocap::markers::{Trial, read_all};
use rotseq_mocap::model::{self, PLUG_IN_GAIT};
use std::path::PathBuf;

const TOLERANCE_DEG: f64 = 1e-3;

thread_local! {
    /// The largest |value| of Vicon's outputs seen.
    static SEAM: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

const FILES: [&str; 2] = ["static-trial.c3d", "static-59993.c3d"];

fn read(name: &str) -> Trial {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data/pycgm-full-body")
        .join(name);
    read_all(&path).expect("a full-body trial").trial
}

/// The difference of two angles in degrees, modulo 360, in [0, 180].
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// The worst difference per component over the frames Vicon has, and how
/// many frames those are; panics if ours is missing where Vicon's is not.
fn worst(ours: &[[f64; 3]], vicon: &[Option<Vector3<f64>>], name: &str) -> ([f64; 3], usize) {
    let mut w = [0.0f64; 3];
    let mut n = 0;
    for (r, (a, v)) in ours.iter().zip(vicon).enumerate() {
        let Some(v) = v else { continue };
        n += 1;
        for k in 0..3 {
            assert!(
                a[k].is_finite(),
                "{name}: row {r} empty where Vicon has {v:?}"
            );
            w[k] = w[k].max(angle_diff(a[k], v[k]));
            // Away from the seam the same wrap: the plain difference.
            if v[k].abs() < 179.0 {
                assert!(
                    (a[k] - v[k]).abs() <= TOLERANCE_DEG,
                    "{name}: row {r}: {a:?} {v:?}"
                );
            }
            SEAM.with(|s| s.set(s.get().max(v[k].abs())));
        }
    }
    (w, n)
}

/// Runs the model on `trial` and compares every output `expected` names
/// with Vicon's; returns the worst difference, degrees.
fn check(file: &str, trial: &Trial, expected: &[&str]) -> f64 {
    let r = model::run(trial, true, false);
    assert_eq!(r.names(), expected, "{file}: {:?}", r.summary());
    let mut overall = 0.0f64;
    for name in expected {
        let ours = r.table(name).unwrap();
        let vicon = trial.marker(name).expect("Vicon's output in the file");
        let (w, n) = worst(&ours, vicon, name);
        eprintln!(
            "{file} {name:22} worst {:.1e} {:.1e} {:.1e} over {n} frames",
            w[0], w[1], w[2]
        );
        assert!(
            n * 10 >= trial.frames.len() * 9,
            "{file} {name}: Vicon has {n} frames"
        );
        let m = w.iter().cloned().fold(0.0, f64::max);
        overall = overall.max(m);
        assert!(m <= TOLERANCE_DEG, "{file} {name}: {w:?}");
        // Our values are wrapped into (-180, 180].
        assert!(ours.iter().flatten().all(|a| *a > -180.0 && *a <= 180.0));
    }
    overall
}

#[test]
fn all_26_outputs_match_vicon_in_every_frame_of_the_full_body_trials() {
    let all: Vec<&str> = PLUG_IN_GAIT.iter().map(|o| o.name).collect();
    let mut overall = 0.0f64;
    for file in FILES {
        overall = overall.max(check(file, &read(file), &all));
    }
    eprintln!(
        "overall worst difference {overall:.2e} degrees; largest |Vicon value| {:.3}",
        SEAM.with(|s| s.get())
    );
}

#[test]
fn the_walking_trial_hips_knees_and_pelvis_match_vicon() {
    // gait-pig-nz.c3d walks along -X (the displacement branch of the
    // progression rule) and has the lower-body segments only: their 12
    // outputs are computed, the other 14 left out and named. Its hips,
    // knees and pelvis match Vicon's; its ankle, absolute ankle and foot
    // progression outputs do not match its own foot bone markers (a
    // Vicon 370 era file: the foot progression is off by a constant 6.0
    // degrees about the vertical, as if Vicon's foot carried a static
    // offset its RFO/LFO markers do not), so they are compared on the
    // full-body trials only.
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d");
    let trial = read_all(&path).unwrap().trial;
    let r = model::run(&trial, true, false);
    let lower: Vec<&str> = PLUG_IN_GAIT[..12].iter().map(|o| o.name).collect();
    assert_eq!(r.names(), lower);
    assert_eq!(r.left_out.len(), 14);
    assert!(
        r.left_out[0].why.starts_with("the trial has no HEDO"),
        "{:?}",
        r.left_out[0]
    );
    let mut overall = 0.0f64;
    for name in lower
        .iter()
        .filter(|n| !n.contains("Ankle") && !n.contains("Foot"))
    {
        let (w, n) = worst(&r.table(name).unwrap(), trial.marker(name).unwrap(), name);
        assert_eq!(n, 301, "{name}");
        let m = w.iter().cloned().fold(0.0, f64::max);
        assert!(m <= TOLERANCE_DEG, "{name}: {w:?}");
        overall = overall.max(m);
    }
    eprintln!("gait-pig-nz.c3d hips, knees, pelvis: worst difference {overall:.2e} degrees");
}

#[test]
fn a_wrong_sign_or_a_swapped_component_would_fail() {
    // The comparison discriminates: for every output and component, in
    // one of the two trials at least, the negated value misses Vicon's by
    // more than the tolerance in some frame, and so does the value of the
    // next component. Those it cannot tell are listed and must be 0 in
    // Vicon's outputs: AbsAnkle's y and z (0 by definition) and the
    // elbows' y and z (a pure hinge in these files).
    let mut blind = Vec::new();
    let trials: Vec<Trial> = FILES.iter().map(|f| read(f)).collect();
    let results: Vec<_> = trials.iter().map(|t| model::run(t, true, false)).collect();
    for o in PLUG_IN_GAIT {
        for k in 0..3 {
            let misses = |f: &dyn Fn(&[f64; 3]) -> f64| {
                trials.iter().zip(&results).any(|(t, r)| {
                    r.table(o.name)
                        .unwrap()
                        .iter()
                        .zip(t.marker(o.name).unwrap())
                        .any(|(a, v)| v.is_some_and(|v| angle_diff(f(a), v[k]) > TOLERANCE_DEG))
                })
            };
            if !misses(&|a| -a[k]) {
                for t in &trials {
                    let v = t.marker(o.name).unwrap();
                    assert!(v.iter().flatten().all(|v| v[k].abs() <= TOLERANCE_DEG));
                }
                blind.push(format!("{}_{}", o.name, ["x", "y", "z"][k]));
                continue;
            }
            assert!(
                misses(&|a| a[(k + 1) % 3]),
                "{} {k}: a swap goes unseen",
                o.name
            );
        }
    }
    assert_eq!(
        blind,
        [
            "LAbsAnkleAngle_y",
            "LAbsAnkleAngle_z",
            "RAbsAnkleAngle_y",
            "RAbsAnkleAngle_z",
            "LElbowAngles_y",
            "LElbowAngles_z",
            "RElbowAngles_y",
            "RElbowAngles_z"
        ]
    );
}
