//! The Plug-in Gait reference of the c3d.org sample `gait-pig-nz.c3d`, read
//! with `c3dio` directly (independently of rotseq-mocap's reader): Vicon's
//! own joint angles and the bone markers, shared by mocap/tests/plug_in_gait.rs
//! and cli/tests/joint_angles.rs (included with `#[path]`).

#![allow(dead_code)] // each including test uses a different part

use c3dio::C3d;
use nalgebra::Vector3;
use std::path::PathBuf;

/// The tolerance of the validation, degrees.
pub const TOLERANCE_DEG: f64 = 1e-3;

/// The sample trial.
pub fn sample() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d")
}

/// The four joints: preset, proximal and distal bone-marker prefixes, and
/// Vicon's output.
pub const JOINTS: [(&str, &str, &str, &str); 4] = [
    ("pig-right-hip", "PEL", "RFE", "RHipAngles"),
    ("pig-left-hip", "PEL", "LFE", "LHipAngles"),
    ("pig-right-knee", "RFE", "RTI", "RKneeAngles"),
    ("pig-left-knee", "LFE", "LTI", "LKneeAngles"),
];

/// The four bone markers of a segment in O,X,Y,Z order: Plug-in Gait's
/// x = A - O (anterior), y = L - O (lateral), z = P - O (proximal).
pub fn bone(prefix: &str) -> [String; 4] {
    ["O", "A", "L", "P"].map(|s| format!("{prefix}{s}"))
}

pub struct Sample {
    /// The file as c3dio reads it.
    pub c3d: C3d,
}

/// The sample as c3dio reads it.
impl Sample {
    pub fn load() -> Sample {
        let c3d = C3d::load_path(sample()).expect("tests/data/c3d-org-sample03/gait-pig-nz.c3d");
        Sample { c3d }
    }

    pub fn column(&self, label: &str) -> usize {
        self.c3d
            .points
            .labels
            .iter()
            .position(|l| l.trim() == label)
            .unwrap_or_else(|| panic!("no {label}"))
    }

    /// The point in every frame, `None` where its residual word is -1.
    pub fn point(&self, label: &str) -> Vec<Option<Vector3<f64>>> {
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
}

/// The largest deviation, per angle, over the frames both sides have.
pub fn deviation(ours: &[Option<[f64; 3]>], vicon: &[Option<Vector3<f64>>]) -> ([f64; 3], usize) {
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
