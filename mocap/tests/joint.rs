//! Joint angles per eq. 1.15 of the reference notes (docs/CONVENTIONS.md): T_c = R_dist^T R_prox, its vector counterpart, and the SciPy route.

use nalgebra::Rotation3;
use rotseq::{Angles, FrameIntrinsic, Sequence, VectorIntrinsic, Zxy};
use rotseq_mocap::joint::{joint_angles, joint_rotation, vector_joint_rotation};

#[test]
fn joint_angles_follow_eq_1_15() {
    // Proximal and distal segment axes as columns, in lab coordinates.
    let r_prox = Rotation3::from_euler_angles(0.2, -0.1, 0.8).into_inner();
    let joint = Angles::new(0.35, -0.2, 0.6);
    // T_c = R_dist^T R_prox, so R_dist = R_prox T_c^T.
    let t_c = Zxy::compose(FrameIntrinsic, joint);
    let r_dist = r_prox * t_c.transpose();
    assert!((joint_rotation(&r_prox, &r_dist) - t_c).abs().max() < 1e-15);
    let d = joint_angles::<Zxy, f64>(&r_prox, &r_dist).unwrap();
    assert!((d.angles.a1 - 0.35).abs() < 1e-14);
    assert!((d.angles.a2 + 0.2).abs() < 1e-14);
    assert!((d.angles.a3 - 0.6).abs() < 1e-14);
    // T_v carries the proximal axes onto the distal ones.
    let t_v = vector_joint_rotation(&r_prox, &r_dist);
    assert!((t_v * r_prox - r_dist).abs().max() < 1e-15);
    // The SciPy route: decompose R_prox^T R_dist in the vector/intrinsic form.
    let alt = Zxy::decompose(VectorIntrinsic, &(r_prox.transpose() * r_dist)).unwrap();
    assert!((alt.angles.a1 - d.angles.a1).abs() < 1e-14);
}
