//! Our bounded C3D reader against `c3dio`, an independent reader, on the
//! c3d.org sample: the same labels, frame numbers, coordinates (bit for
//! bit, f32 widened) and missing points, for all 85 points and 301 frames.

use rotseq_mocap::markers::load;
use std::path::Path;

/// c3dio's view of a missing point in a floating-point file: it decodes
/// the fourth word as an i16 (saturating), so both 0xffff (-1) and 65535.0
/// (saturated to 0x7fff) come out with residual byte 0xff and all seven
/// camera bits set.
fn c3dio_missing(p: &c3dio::data::MarkerPoint, scale: f32) -> bool {
    p.residual < 0.0 && (p.residual / scale).round() == -1.0 && p.cameras.iter().all(|&c| c)
}

#[test]
fn same_points_as_c3dio_on_the_sample() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d");
    let c3d = c3dio::C3d::load(file.to_str().unwrap()).unwrap();
    let points = &c3d.points;
    let labels: Vec<String> = points.labels.iter().map(|l| l.trim().to_string()).collect();
    assert_eq!(labels.len(), 85);
    let trial = load(&file, &labels, None).unwrap();
    assert_eq!(trial.frames.len(), points.rows());
    assert_eq!(trial.frames[0], i64::from(points.first_frame));
    let scale = points.scale_factor.abs();
    let (mut missing, mut valid) = (0, 0);
    for (m, _) in labels.iter().enumerate() {
        for r in 0..points.rows() {
            let p = &points[(r, m)];
            let ours = trial.points[m][r];
            if c3dio_missing(p, scale) {
                assert!(ours.is_none(), "{} frame {r}: {ours:?}", labels[m]);
                missing += 1;
            } else {
                let v = ours.unwrap_or_else(|| panic!("{} frame {r} missing", labels[m]));
                assert_eq!(
                    [v.x, v.y, v.z],
                    p.point.map(f64::from),
                    "{} frame {r}",
                    labels[m]
                );
                valid += 1;
            }
        }
    }
    // Both kinds occur, so the comparison tests both.
    assert!(missing > 0 && valid > 0, "{missing} {valid}");
    let rate = f64::from(points.frame_rate);
    assert_eq!(trial.times[1], Some((trial.frames[1] - 1) as f64 / rate));
}
