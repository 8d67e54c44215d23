//! Shared inputs of the benchmarks: the same random rotations for every
//! library, built once outside the timed loops, and the mapping of
//! rotseq's conventions onto glam's and nalgebra's.
//!
//! Conventions: glam's `EulerRot::XYZ` is Rx(a) Ry(b) Rz(c) of vector
//! (active) rotations, and nalgebra's `euler_angles_ordered(axes, false)`
//! the same intrinsic product: both are rotseq's vector intrinsic form
//! A = V1 V2 V3. The benchmarks therefore compare `Form::VectorIntrinsic`
//! with them, on the very same matrices (glam's column-major copy of each).

use rotseq::{Angles, Form, SequenceKind};

/// A row-major rotation, rotseq's input.
pub type M3 = [[f64; 3]; 3];

/// SplitMix64: small, deterministic, no dependency.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniformly random rotation (a unit quaternion from four normals,
    /// by Box-Muller), row-major.
    pub fn rotation(&mut self) -> M3 {
        let mut g = || {
            let (u, v) = (self.unit().max(1e-300), self.unit());
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        let q = nalgebra::Quaternion::new(g(), g(), g(), g());
        let m = nalgebra::UnitQuaternion::from_quaternion(q).to_rotation_matrix();
        std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
    }
}

/// `n` random rotations (seeded, so every run and library sees the same).
pub fn rotations(n: usize, seed: u64) -> Vec<M3> {
    let mut rng = Rng(seed);
    (0..n).map(|_| rng.rotation()).collect()
}

/// `n` random angle triples in (-pi, pi), for compose.
pub fn angles(n: usize, seed: u64) -> Vec<Angles<f64>> {
    let mut rng = Rng(seed);
    let pi = std::f64::consts::PI;
    (0..n)
        .map(|_| {
            Angles::new(
                pi * (2.0 * rng.unit() - 1.0),
                pi * (2.0 * rng.unit() - 1.0),
                pi * (2.0 * rng.unit() - 1.0),
            )
        })
        .collect()
}

/// The same matrix as glam's column-major `DMat3`.
pub fn to_glam(m: &M3) -> glam::DMat3 {
    glam::DMat3::from_cols_array_2d(&[
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ])
}

/// The same matrix as nalgebra's `Rotation3` (no re-orthonormalisation).
pub fn to_nalgebra(m: &M3) -> nalgebra::Rotation3<f64> {
    nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_fn(|i, j| m[i][j]))
}

/// glam's intrinsic order with the axes of `kind` (rotseq's vector
/// intrinsic form).
pub fn glam_order(kind: SequenceKind) -> glam::EulerRot {
    use glam::EulerRot as E;
    match kind {
        SequenceKind::Xyz => E::XYZ,
        SequenceKind::Xzy => E::XZY,
        SequenceKind::Yxz => E::YXZ,
        SequenceKind::Yzx => E::YZX,
        SequenceKind::Zxy => E::ZXY,
        SequenceKind::Zyx => E::ZYX,
        SequenceKind::Xyx => E::XYX,
        SequenceKind::Xzx => E::XZX,
        SequenceKind::Yxy => E::YXY,
        SequenceKind::Yzy => E::YZY,
        SequenceKind::Zxz => E::ZXZ,
        SequenceKind::Zyz => E::ZYZ,
    }
}

/// nalgebra's axes for `kind`.
pub fn nalgebra_axes(kind: SequenceKind) -> [nalgebra::Unit<nalgebra::Vector3<f64>>; 3] {
    kind.axes().map(|a| match a {
        rotseq::Axis::X => nalgebra::Vector3::x_axis(),
        rotseq::Axis::Y => nalgebra::Vector3::y_axis(),
        rotseq::Axis::Z => nalgebra::Vector3::z_axis(),
    })
}

/// Checks, outside any timing, that glam's and nalgebra's angles, put
/// into rotseq's vector-intrinsic compose, rebuild the benchmark's
/// matrices: the comparison is between the same rotations. (The angles
/// themselves may differ: glam returns the proper-Euler middle angle in
/// [-pi, 0] where rotseq's is in [0, pi], the other of the two solutions.)
/// Returns a description of the first disagreement.
pub fn check_mapping(ms: &[M3]) -> Result<(), String> {
    let gap = |kind: SequenceKind, m: &M3, a: [f64; 3]| {
        let back = kind.compose_rows(Form::VectorIntrinsic, Angles::from(a));
        (0..9)
            .map(|i| (back[i / 3][i % 3] - m[i / 3][i % 3]).abs())
            .fold(0.0, f64::max)
    };
    for kind in SequenceKind::ALL {
        for m in ms.iter().take(64) {
            let (a, b, c) = to_glam(m).to_euler(glam_order(kind));
            if gap(kind, m, [a, b, c]) > 1e-9 {
                return Err(format!(
                    "glam {kind}: {:?} does not rebuild {m:?}",
                    [a, b, c]
                ));
            }
            if !kind.is_euler() {
                let (n, _locked) = to_nalgebra(m).euler_angles_ordered(nalgebra_axes(kind), false);
                if gap(kind, m, n) > 1e-9 {
                    return Err(format!("nalgebra {kind}: {n:?} does not rebuild {m:?}"));
                }
            }
        }
    }
    Ok(())
}
