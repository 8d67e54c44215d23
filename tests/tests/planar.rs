//! The planar case of the notes (eqs. 1.1-1.4, appendix A.1-A.5) and its
//! exercises.

use nalgebra::{Matrix2, Vector2};
use rotseq::planar::{LocalFrame, frame_rotation, vector_rotation};

const ANGLES: [f64; 7] = [-3.0, -1.2, -0.3, 0.0, 0.5, 1.4, 2.9];

#[test]
fn exercise_1_det_is_one() {
    for t in ANGLES {
        assert!((vector_rotation(t).determinant() - 1.0).abs() < 1e-15);
        assert!((frame_rotation(t).determinant() - 1.0).abs() < 1e-15);
    }
}

#[test]
fn exercise_2_inverse_two_ways() {
    for t in ANGLES {
        let r = vector_rotation(t);
        // First way: the 2x2 inverse formula [d -b; -c a] / det.
        let det = r[(0, 0)] * r[(1, 1)] - r[(0, 1)] * r[(1, 0)];
        let first = Matrix2::new(r[(1, 1)], -r[(0, 1)], -r[(1, 0)], r[(0, 0)]) / det;
        // Second way: rotate back by -theta.
        let second = vector_rotation(-t);
        assert!((first - second).abs().max() < 1e-15);
    }
}

#[test]
fn vector_rotation_moves_unit_vectors_counter_clockwise() {
    // Eq. 1.1 as the corrected first formula reads:
    // v2x = v1x cos - v1y sin, v2y = v1x sin + v1y cos.
    let t = 0.4f64;
    let v = Vector2::new(2.0, -1.0);
    let w = vector_rotation(t) * v;
    assert!((w.x - (v.x * t.cos() - v.y * t.sin())).abs() < 1e-15);
    assert!((w.y - (v.x * t.sin() + v.y * t.cos())).abs() < 1e-15);
    // R_c(theta) = R_v(-theta), the notes' slip corrected.
    assert!((frame_rotation(t) - vector_rotation(-t)).abs().max() < 1e-16);
    assert!(
        (frame_rotation(t) - vector_rotation(t).transpose())
            .abs()
            .max()
            == 0.0
    );
}

#[test]
fn planar_rotations_commute_but_3d_ones_do_not() {
    let (a, b) = (30f64.to_radians(), 60f64.to_radians());
    let ab = vector_rotation(a) * vector_rotation(b);
    let ba = vector_rotation(b) * vector_rotation(a);
    assert!((ab - ba).abs().max() < 1e-15);
    assert!((ab - vector_rotation(90f64.to_radians())).abs().max() < 1e-15);
    // In 3D, Rx(a) Ry(b) differs from Ry(b) Rx(a).
    use rotseq::{Angles, FrameExtrinsic, Sequence, Xyz, Yxz};
    let xy = Xyz::compose(FrameExtrinsic, Angles::new(a, b, 0.0));
    let yx = Yxz::compose(FrameExtrinsic, Angles::new(b, a, 0.0));
    assert!((xy - yx).abs().max() > 0.1);
}

#[test]
fn winter_local_to_global_and_back() {
    let frame = LocalFrame {
        origin: Vector2::new(1.5, -0.25),
        angle: 0.7,
    };
    let local = Vector2::new(0.3, 2.0);
    let global = frame.to_global(local);
    // Eq. A.1 component by component, plus the offset (A.5).
    let (s, c) = 0.7f64.sin_cos();
    assert!((global.x - (1.5 + 0.3 * c - 2.0 * s)).abs() < 1e-15);
    assert!((global.y - (-0.25 + 0.3 * s + 2.0 * c)).abs() < 1e-15);
    let back = frame.to_local(global);
    assert!((back - local).abs().max() < 1e-15);
}
