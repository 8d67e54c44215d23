//! A downstream crate of rotseq: it defines its own named sequences with
//! `rotseq::sequence!`, exactly as a user's crate would, and holds helpers
//! shared by the integration tests (an independent, plain implementation of
//! the elementary rotations and their products).

rotseq::sequence! {
    /// Thoracohumeral (and glenohumeral) angles as the ISB recommends
    /// (Wu et al., J Biomech 2005, section 2.4.7): a rotation about Y (plane
    /// of elevation), then about the rotated X (elevation), then about the
    /// twice-rotated Y (axial rotation).
    ///
    /// Gimbal lock sits at elevation = 0, the arm hanging at rest.
    pub struct Thoracohumeral = YXY(plane_of_elevation, elevation, axial_rotation);
}

rotseq::sequence! {
    /// Hip angles in the ISB Z-X-Y sequence, with default angle names.
    pub struct Hip = ZXY;
}

pub mod plain {
    //! Rotation matrices the plain way: the elementary matrices typed in
    //! from docs/CONVENTIONS.md and multiplied numerically. Independent of the
    //! symbolic engine; the tests compare the generated code with this.

    /// Row-major 3x3.
    pub type M3 = [[f64; 3]; 3];

    /// The frame rotation about axis `axis` (0 = x, 1 = y, 2 = z), typed in
    /// from docs/CONVENTIONS.md (eqs. 1.6-1.8).
    pub fn frame(axis: usize, a: f64) -> M3 {
        let (s, c) = a.sin_cos();
        match axis {
            0 => [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]],
            1 => [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]],
            2 => [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]],
            _ => panic!("axis index {axis}"),
        }
    }

    /// The vector rotation V = R^T.
    pub fn vector(axis: usize, a: f64) -> M3 {
        transpose(&frame(axis, a))
    }

    /// Transpose.
    pub fn transpose(m: &M3) -> M3 {
        std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
    }

    /// Product.
    pub fn mul(a: &M3, b: &M3) -> M3 {
        std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
    }

    /// The matrix of a sequence (axis indices in order of application) in
    /// a form, following the table of docs/CONVENTIONS.md.
    pub fn compose(axes: [usize; 3], form: rotseq::Form, a: [f64; 3]) -> M3 {
        use rotseq::Form::*;
        let r = |i: usize| frame(axes[i], a[i]);
        let v = |i: usize| vector(axes[i], a[i]);
        match form {
            FrameIntrinsic => mul(&mul(&r(2), &r(1)), &r(0)),
            FrameExtrinsic => mul(&mul(&r(0), &r(1)), &r(2)),
            VectorIntrinsic => mul(&mul(&v(0), &v(1)), &v(2)),
            VectorExtrinsic => mul(&mul(&v(2), &v(1)), &v(0)),
        }
    }

    /// Largest absolute entry difference.
    pub fn max_diff(a: &M3, b: &M3) -> f64 {
        let mut m = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                m = m.max((a[i][j] - b[i][j]).abs());
            }
        }
        m
    }

    /// The difference of two angles wrapped into (-pi, pi].
    pub fn angle_diff(a: f64, b: f64) -> f64 {
        use std::f64::consts::PI;
        let d = (a - b).rem_euclid(2.0 * PI);
        if d > PI { d - 2.0 * PI } else { d }
    }
}

/// All 48 (sequence, form) pairs, in listing order.
pub fn all_forms() -> impl Iterator<Item = (rotseq::SequenceKind, rotseq::Form)> {
    rotseq::SequenceKind::ALL
        .into_iter()
        .flat_map(|k| rotseq::Form::ALL.into_iter().map(move |f| (k, f)))
}

/// The generated compose, by run-time sequence and form.
pub fn compose(k: rotseq::SequenceKind, f: rotseq::Form, a: [f64; 3]) -> plain::M3 {
    k.compose_rows(f, rotseq::Angles::from(a))
}

/// The two singular values of the middle angle, in the order the lock
/// combinations are listed: Cardan (pi/2, -pi/2), Euler (0, pi).
pub fn singular_middles(k: rotseq::SequenceKind) -> [f64; 2] {
    use std::f64::consts::{FRAC_PI_2, PI};
    if k.is_euler() {
        [0.0, PI]
    } else {
        [FRAC_PI_2, -FRAC_PI_2]
    }
}

/// A near-lock matrix with rounding noise in every entry, as
/// M = A (A^T T) computed in floating point: T a rotation whose middle
/// angle is within 1e-13..1e-7 rad of a singular value (either side), A a
/// random rotation. M is off orthonormal by a few eps, as measured input
/// near lock is; the tests that use it hold the decomposition to that.
pub fn near_lock_with_noise(k: rotseq::SequenceKind, f: rotseq::Form, rng: &mut Rng) -> plain::M3 {
    use std::f64::consts::PI;
    let off = 10f64.powf(rng.range(-13.0, -7.0)) * if rng.unit() < 0.5 { 1.0 } else { -1.0 };
    let a2 = singular_middles(k)[usize::from(rng.unit() < 0.5)] + off;
    let t = compose(k, f, [rng.range(-PI, PI), a2, rng.range(-PI, PI)]);
    let a = plain::compose(
        [2, 1, 0],
        rotseq::Form::VectorIntrinsic,
        [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)],
    );
    plain::mul(&a, &plain::mul(&plain::transpose(&a), &t))
}

/// A small deterministic generator (SplitMix64), so the tests need no
/// random-number crate and every run sees the same inputs.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// Random angles at least 0.05 rad from gimbal lock (a2 in the free part
/// of its range: Cardan [-pi/2, pi/2], Euler [0, pi]; a1, a3 in [-pi, pi)),
/// where every library's angles are determined by the matrix and must agree.
pub fn free_angles(k: rotseq::SequenceKind, rng: &mut Rng) -> [f64; 3] {
    use std::f64::consts::PI;
    let a2 = if k.is_euler() {
        rng.range(0.05, PI - 0.05)
    } else {
        rng.range(-PI / 2.0 + 0.05, PI / 2.0 - 0.05)
    };
    [rng.range(-PI, PI), a2, rng.range(-PI, PI)]
}

/// Axis indices of a built-in sequence.
pub fn axis_indices(k: rotseq::SequenceKind) -> [usize; 3] {
    k.axes().map(|a| a as usize)
}

/// Distance in units in the last place (0.0 and -0.0 are 0 apart), in
/// double and single precision: rotseq's own, which its unit tests and the
/// fuzz targets use too.
pub use rotseq::ulps::{ulps32, ulps64};

/// The batch path's SIMD levels this test process can run
/// (`rotseq::batch::levels()`: the CPU's, capped by `ROTSEQ_SIMD`), widest
/// first; the first call on each thread (each test runs on its own) names
/// on stderr every level it leaves out, so a test never passes silently
/// over a level it did not run.
pub fn simd_levels() -> &'static [rotseq::batch::SimdLevel] {
    use rotseq::batch::{self, SimdLevel};
    thread_local!(static TOLD: core::cell::Cell<bool> = const { core::cell::Cell::new(false) });
    let levels = batch::levels();
    if !TOLD.with(|t| t.replace(true)) {
        for l in SimdLevel::ALL.iter().filter(|l| !levels.contains(l)) {
            eprintln!(
                "skipped {l:?}: not available (CPU {:?}, batch path {:?})",
                batch::detected_simd_level(),
                batch::simd_level()
            );
        }
    }
    levels
}

/// `check_rotation`'s contract written out plainly, as the checks were
/// before any fast path (the reference of the `properties` and
/// `check_fast` tests): the first non-finite entry (row by row), then the
/// sign of the determinant, then the largest entry of |M M^T - I| against
/// the tolerance.
pub fn ordered_check(m: &[[f64; 3]; 3], tolerance: f64) -> Result<(), rotseq::RotationError> {
    for (row, r) in m.iter().enumerate() {
        for (col, x) in r.iter().enumerate() {
            if !x.is_finite() {
                return Err(rotseq::RotationError::NonFinite { row, col });
            }
        }
    }
    let d = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if d < 0.0 {
        return Err(rotseq::RotationError::Reflection { determinant: d });
    }
    let mut dev = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let dot = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
            let e = (dot - if i == j { 1.0 } else { 0.0 }).abs();
            if e > dev {
                dev = e;
            }
        }
    }
    if dev <= tolerance {
        Ok(())
    } else {
        Err(rotseq::RotationError::NotOrthonormal {
            deviation: dev,
            tolerance,
        })
    }
}
