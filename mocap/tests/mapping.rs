//! The reported components of a mapped preset (an offset of 180 degrees) near the seam of (-180, 180]: wrapped without `continuous`, one unbroken series with it that starts where the wrapped one does.

use nalgebra::{Rotation3, Vector3};
use rotseq_mocap::Trial;
use rotseq_mocap::pipeline::run;
use rotseq_mocap::request::{Convention, JointRequest, Proximal, parse_segment};
use rotseq_mocap::trial::Side;

/// Proximal P* on the lab axes, distal D* turned by each angle (degrees)
/// about the lab y axis: the Y-X-Z decomposition's a1.
fn trial(angles: &[f64]) -> Trial {
    let labels: Vec<String> = ["P", "D"]
        .iter()
        .flat_map(|p| ["O", "X", "Y", "Z"].map(|s| format!("{p}{s}")))
        .collect();
    let mut points = vec![Vec::new(); 8];
    for a in angles {
        let r = Rotation3::from_axis_angle(&Vector3::y_axis(), a.to_radians());
        for (m, v) in [Vector3::zeros(), Vector3::x(), Vector3::y(), Vector3::z()]
            .iter()
            .enumerate()
        {
            points[m].push(Some(*v));
            points[m + 4].push(Some(r * v));
        }
    }
    Trial {
        labels,
        frames: (1..=angles.len() as i64).collect(),
        times: (0..angles.len()).map(|k| Some(k as f64 * 0.01)).collect(),
        points,
    }
}

fn thorax_x(angles: &[f64], continuous: bool) -> Vec<f64> {
    let mut req = JointRequest::new(
        Convention::parse(Some("pig-right-thorax"), None).unwrap(),
        Proximal::parse("PO,PX,PY,PZ", None).unwrap(),
        parse_segment(Side::Distal, "DO,DX,DY,DZ", None).unwrap(),
    );
    req.degrees = true;
    req.continuous = continuous;
    let r = run(&trial(angles), &req).unwrap();
    (0..r.len()).map(|i| r.angles(i).unwrap()[0]).collect()
}

fn close(a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() < 1e-9, "{a:?} != {b:?}");
    }
}

#[test]
fn offsets_wrap_and_continuity_keeps_the_first_frame() {
    // Thorax x = a1 + 180: a1 from -10 to 10 degrees crosses x = 180.
    let a1 = [-10.0, -5.0, 5.0, 10.0];
    close(&thorax_x(&a1, false), &[170.0, 175.0, -175.0, -170.0]);
    close(&thorax_x(&a1, true), &[170.0, 175.0, 185.0, 190.0]);
    // Starting beyond the seam: the continuous series starts at the
    // wrapped value and runs on below -180.
    let a1 = [10.0, 5.0, -5.0];
    close(&thorax_x(&a1, false), &[-170.0, -175.0, 175.0]);
    close(&thorax_x(&a1, true), &[-170.0, -175.0, -185.0]);
}
