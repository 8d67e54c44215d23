//! The C3D reader (`c3dio`) behind [`load`](super::load), and its rule for a missing point.

use super::{MarkerError, Trial, resolve};
use nalgebra::Vector3;
use std::path::Path;

/// Whether a C3D point is missing: its residual word is negative.
///
/// The C3D format marks an invalid point by a negative fourth word (-1 in
/// practice); its low byte is the residual, its high byte the cameras that
/// saw the point. `c3dio` 0.8 reports `residual` as that low byte read as a
/// signed byte: correct for integer files, but in floating-point files it is
/// negative for every valid point whose residual byte is 128 or more (all
/// the physical markers of the c3d.org sample are such points, with their
/// camera masks varying from frame to frame). So in a floating-point file a
/// point is missing when the word `c3dio` decoded is -1 (residual byte 0xFF,
/// all seven camera bits set), the value every writer uses; in an integer
/// file, when the residual is negative.
pub fn c3d_point_missing(p: &c3dio::data::MarkerPoint, float: bool, scale: f32) -> bool {
    if p.residual >= 0.0 || p.residual.is_nan() {
        return false;
    }
    if !float {
        return true;
    }
    let byte = if scale > 0.0 {
        (p.residual / scale).round()
    } else {
        -1.0
    };
    byte == -1.0 && p.cameras.iter().all(|&c| c)
}

/// Reads `wanted` from the C3D file `bytes` (read from `path`).
pub(super) fn load(path: &Path, bytes: &[u8], wanted: &[String]) -> Result<Trial, MarkerError> {
    // c3dio may index out of bounds on a truncated or corrupt file: turn a
    // panic there into an error, without the panic message.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let parsed = std::panic::catch_unwind(|| c3dio::C3d::from_bytes(bytes).map_err(Box::new));
    std::panic::set_hook(hook);
    let c3d = match parsed {
        Ok(Ok(c3d)) => c3d,
        Ok(Err(e)) => {
            return Err(MarkerError::C3d {
                path: path.to_path_buf(),
                error: Some(e),
            });
        }
        Err(_) => {
            return Err(MarkerError::C3d {
                path: path.to_path_buf(),
                error: None,
            });
        }
    };
    let points = &c3d.points;
    // C3D labels are padded with spaces: trim them.
    let labels: Vec<String> = points.labels.iter().map(|l| l.trim().to_string()).collect();
    let columns = resolve(wanted, &labels)?;
    let rows = points.rows();
    if points.cols() < labels.len() {
        return Err(MarkerError::C3dLabels {
            path: path.to_path_buf(),
            labels: labels.len(),
            points: points.cols(),
        });
    }
    let rate = f64::from(points.frame_rate);
    let first = i64::from(points.first_frame);
    let float = matches!(points.format, c3dio::data::DataFormat::Float);
    let scale = points.scale_factor;
    let frames: Vec<i64> = (0..rows as i64).map(|i| first + i).collect();
    let times = frames
        .iter()
        .map(|&f| (rate > 0.0).then(|| (f - 1) as f64 / rate))
        .collect();
    let points = columns
        .iter()
        .map(|&c| {
            (0..rows)
                .map(|r| {
                    let p = &points[(r, c)];
                    let v = Vector3::new(
                        f64::from(p.point[0]),
                        f64::from(p.point[1]),
                        f64::from(p.point[2]),
                    );
                    (!c3d_point_missing(p, float, scale)).then_some(v)
                })
                .collect()
        })
        .collect();
    Ok(Trial {
        labels: wanted.to_vec(),
        frames,
        times,
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn c3d_missing_rule() {
        use c3dio::data::MarkerPoint;
        let mut p = MarkerPoint::new(1.0, 2.0, 3.0);
        assert!(!c3d_point_missing(&p, true, 0.1));
        // Valid float point with residual byte 242 (as c3dio decodes it).
        p.residual = -1.4;
        p.cameras = [true, true, true, true, true, false, true];
        assert!(!c3d_point_missing(&p, true, 0.1));
        // The word -1.
        p.residual = -0.1;
        p.cameras = [true; 7];
        assert!(c3d_point_missing(&p, true, 0.1));
        // Integer files: c3dio's sign is the word's.
        p.residual = -1.4;
        assert!(c3d_point_missing(&p, false, 0.1));
    }
}
