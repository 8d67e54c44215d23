//! Batch decomposition: many matrices per call, into a buffer the caller
//! provides, on SIMD lanes where the CPU has them.
//!
//! The per-sequence code is the same derivation as the scalar path: the
//! macro emits, next to each scalar `decompose_*`, a lane-generic twin
//! (`BatchSequence`) with the same entries, signs and residual formulas,
//! written against [`Lanes`] instead of [`Real`] (its steps in
//! `batch/decompose.rs`, the lane twin of `decompose.rs`). Only the three
//! atan2 calls differ: the lanes run the branch-free polynomial kernel (see
//! [`atan2`] for its bound) with FMA at the lanes' precision, the scalar
//! path its scalar twin [`Real::atan2_poly`] (no FMA; f32 evaluated in
//! f64).
//!
//! - Which code runs is decided once per call, at run time: AVX-512 F + DQ
//!   (`is_x86_feature_detected!`, cached by std) runs 8 f64 or 16 f32
//!   matrices per step, else AVX2 + FMA 4 f64 or 8 f32; any other CPU runs
//!   the scalar generated functions in a loop. No `-C target-cpu` is
//!   needed; [`simd_level`] says which path a machine takes. The
//!   environment variable `ROTSEQ_SIMD=avx512|avx2|scalar` caps it lower
//!   (read once; see [`simd_level`]), so that one machine can run and test
//!   every path; [`levels`] lists the levels a process can run.
//! - Gimbal lock is decided exactly as in the scalar path: the same
//!   distance h = sqrt(es^2 + ec^2), computed with the same operations, at
//!   or below [`Real::LOCK_THRESHOLD`] sets a3 = 0 and reports the lock as
//!   data in each [`Decomposition`]. Lock detection therefore agrees bit for
//!   bit with [`Sequence::decompose_unchecked`]; the angles agree to the
//!   atan2 kernel's few ulp.
//! - Input is not checked (as [`Sequence::decompose_unchecked`]): finite
//!   input gives finite angles. For untrusted matrices,
//!   [`BatchSequence::decompose_batch_checked`] (and
//!   [`SequenceKind::decompose_batch_checked`]) checks every matrix as
//!   [`check_rotation`](crate::check_rotation) does and names the first
//!   refused one; [`check_rotations`] is the check alone. Its accepting
//!   test runs on the same lanes, branch-free over blocks of 4096, and in
//!   the checked decomposition inside the decomposition's own lane loop,
//!   on the same transposed entries.
//! - Mismatched slice lengths are an error ([`LengthMismatch`]), never a
//!   panic, and nothing is written then.
//! - Compose too: [`BatchSequence::compose_batch`] (and
//!   [`SequenceKind::compose_batch`]) takes a slice of `[a1, a2, a3]` and
//!   writes the matrices, with the generated lane compose (the same
//!   entries as the scalar one) and a lane sin/cos kernel
//!   (`batch/compose.rs`, within 1 ulp of libm in f64): 5.3-6.3x glam's
//!   `from_euler` per f64 matrix on AVX-512, measured interleaved with
//!   `cargo run --release -p rotseq-benches --example compose_ratio`.
//!
//! ```
//! use rotseq::batch::{self, BatchSequence};
//! use rotseq::{Angles, FrameIntrinsic, Sequence, Zxy};
//!
//! let ms: Vec<[[f64; 3]; 3]> = (0..10)
//!     .map(|i| Zxy::compose_rows(FrameIntrinsic, Angles::new(0.1 * i as f64, 0.2, -0.3)))
//!     .collect();
//! let mut out = batch::buffer(ms.len());
//! Zxy::decompose_batch(FrameIntrinsic, &ms, &mut out)?;
//! assert!((out[7].angles.a1 - 0.7).abs() < 1e-14);
//!
//! // Chosen at run time: one dispatch for the whole slice.
//! let kind: rotseq::SequenceKind = "zxy".parse().unwrap();
//! kind.decompose_batch(rotseq::Form::FrameIntrinsic, &ms, &mut out)?;
//! # Ok::<(), batch::LengthMismatch>(())
//! ```

pub(crate) mod atan;
mod checked;
mod compose;
pub(crate) mod decompose;
mod inputs;
pub(crate) mod lanes;
#[cfg(target_arch = "x86_64")]
mod x86;

use crate::{
    Decomposition, Form, FormSpec, FrameExtrinsic, FrameIntrinsic, Real, Sequence, SequenceKind,
    VectorExtrinsic, VectorIntrinsic,
};
use core::fmt;
use core::sync::atomic::{AtomicUsize, Ordering};
use decompose::LaneDecomposition;
use lanes::Lanes;

pub use checked::{CheckedBatchError, Refused, check_rotations};
#[doc(hidden)]
pub use checked::{check_rotations_at, decompose_batch_checked_at};
pub use inputs::BatchInput;
#[doc(hidden)]
pub use inputs::{BlockFn, Layout};

/// Input and output slices of different lengths.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// Length of the input slice (matrices, or `y` for [`atan2`]).
    pub input: usize,
    /// Length of the output (or the other input) slice.
    pub output: usize,
}

impl fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "batch slices differ in length: {} in, {} out; give one output per input",
            self.input, self.output
        )
    }
}

impl std::error::Error for LengthMismatch {}

/// An output buffer for `len` decompositions, filled with the
/// decomposition of the identity (angles 0, not locked, distance 1): what
/// the batch functions then overwrite. Allocate it once and reuse it.
pub fn buffer<T: BatchReal>(len: usize) -> Vec<Decomposition<T>> {
    let identity = Decomposition {
        angles: crate::Angles::new(T::ZERO, T::ZERO, T::ZERO),
        lock: crate::Lock::Free,
        singularity_distance: T::ONE,
        euler: false,
    };
    vec![identity; len]
}

/// Which code the batch functions run: the widest lanes the CPU has
/// ([`detected_simd_level`]), unless the environment variable
/// `ROTSEQ_SIMD` caps it lower ([`simd_level`]).
///
/// Lane levels agree with each other bit for bit (the same operations on
/// more lanes); the scalar loop locks the same matrices, with the same
/// distances, and its angles differ from the lanes' by at most a few ulp
/// (docs/CONVENTIONS.md, "The algorithm, and the accuracy guarantee").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SimdLevel {
    /// AVX-512 F + DQ lanes: 8 f64 or 16 f32 per step, the polynomial atan2.
    Avx512,
    /// AVX2 + FMA lanes: 4 f64 or 8 f32 per step, the polynomial atan2.
    Avx2Fma,
    /// The scalar generated functions in a loop, with the scalar
    /// polynomial atan2 ([`Real::atan2_poly`]).
    Scalar,
}

impl SimdLevel {
    /// Every level, widest first.
    pub const ALL: [SimdLevel; 3] = [SimdLevel::Avx512, SimdLevel::Avx2Fma, SimdLevel::Scalar];

    /// The level's name as `ROTSEQ_SIMD` spells it: `avx512`, `avx2` or
    /// `scalar`.
    pub const fn env_name(self) -> &'static str {
        match self {
            SimdLevel::Avx512 => "avx512",
            SimdLevel::Avx2Fma => "avx2",
            SimdLevel::Scalar => "scalar",
        }
    }

    /// Whether this process can run `self`: the CPU has it and
    /// `ROTSEQ_SIMD` does not cap the batch path below it (the scalar loop
    /// is always available). The same test as `levels().contains(&self)`.
    pub fn available(self) -> bool {
        self.rank() <= simd_level().rank()
    }

    /// 0 for the scalar loop, higher for wider lanes.
    const fn rank(self) -> u8 {
        match self {
            SimdLevel::Scalar => 0,
            SimdLevel::Avx2Fma => 1,
            SimdLevel::Avx512 => 2,
        }
    }

    /// The narrower of two levels.
    const fn min(self, other: SimdLevel) -> SimdLevel {
        if self.rank() <= other.rank() {
            self
        } else {
            other
        }
    }
}

/// The path the batch functions take in this process: the widest the CPU
/// has ([`detected_simd_level`]), capped by the environment variable
/// `ROTSEQ_SIMD` if it is set.
///
/// `ROTSEQ_SIMD` is read once per process, at the first batch call (later
/// changes are not seen). Its values, ASCII case ignored: `avx512`,
/// `avx2` (or `avx2-fma`) and `scalar`; the batch path then runs
/// min(detected, requested), so a machine with AVX-512 can run and test
/// the AVX2 and scalar paths too. A request above what the CPU has runs the
/// highest level available and says so once on stderr (one line naming
/// both levels). Any other value is ignored with a one-line warning on
/// stderr naming the accepted values: a typo in an environment variable
/// must not stop a program that works without it, so it neither panics
/// nor errors. Empty or unset: no cap.
///
/// ```
/// use rotseq::batch::{self, SimdLevel};
///
/// let level = batch::simd_level();
/// assert!(level.available());
/// assert_eq!(batch::levels()[0], level);
/// assert!(batch::levels().contains(&SimdLevel::Scalar));
/// ```
pub fn simd_level() -> SimdLevel {
    static LEVEL: std::sync::OnceLock<SimdLevel> = std::sync::OnceLock::new();
    *LEVEL.get_or_init(|| {
        let requested = std::env::var_os(SIMD_ENV);
        let (level, note) = capped(
            detected_simd_level(),
            requested.as_ref().map(|v| v.to_string_lossy()).as_deref(),
        );
        if let Some(note) = note {
            eprintln!("{note}");
        }
        level
    })
}

/// The environment variable that caps the batch path's level.
const SIMD_ENV: &str = "ROTSEQ_SIMD";

/// The level run for a CPU with `detected` when `ROTSEQ_SIMD` is
/// `requested`, and the one line to say on stderr about it, if any.
fn capped(detected: SimdLevel, requested: Option<&str>) -> (SimdLevel, Option<String>) {
    let Some(value) = requested.map(str::trim).filter(|v| !v.is_empty()) else {
        return (detected, None);
    };
    let want = match value.to_ascii_lowercase().as_str() {
        "avx512" => SimdLevel::Avx512,
        "avx2" | "avx2-fma" => SimdLevel::Avx2Fma,
        "scalar" => SimdLevel::Scalar,
        _ => {
            let note = format!(
                "rotseq: ignoring {SIMD_ENV}={value:?}: expected avx512, avx2 or scalar; \
                 the batch path runs {}",
                detected.env_name()
            );
            return (detected, Some(note));
        }
    };
    let level = want.min(detected);
    let note = (level != want).then(|| {
        format!(
            "rotseq: {SIMD_ENV}={value} asks for {} but this CPU has at most {}: \
             the batch path runs {}",
            want.env_name(),
            detected.env_name(),
            level.env_name()
        )
    });
    (level, note)
}

/// The widest level this CPU has, whatever `ROTSEQ_SIMD` says: AVX-512 F +
/// DQ, else AVX2 + FMA, else the scalar loop (`is_x86_feature_detected!`,
/// cached by std).
pub fn detected_simd_level() -> SimdLevel {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512dq") {
            return SimdLevel::Avx512;
        }
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            return SimdLevel::Avx2Fma;
        }
    }
    SimdLevel::Scalar
}

/// The levels this process can run, widest first ([`simd_level`] and every
/// level below it, down to [`SimdLevel::Scalar`]): what a test that
/// compares levels iterates over.
pub fn levels() -> &'static [SimdLevel] {
    let all = &SimdLevel::ALL;
    match simd_level() {
        SimdLevel::Avx512 => all,
        SimdLevel::Avx2Fma => &all[1..],
        SimdLevel::Scalar => &all[2..],
    }
}

/// Refuses a level this process cannot run: the hidden `*_at` functions
/// run exactly the level they are given, never another one in its place,
/// so that a test comparing levels compares the code it names. A panic, as
/// these are test knobs; callers iterate over [`levels`].
#[inline]
fn assert_available(level: SimdLevel) {
    #[cold]
    #[inline(never)]
    fn unavailable(level: SimdLevel) -> ! {
        panic!(
            "rotseq: SimdLevel::{level:?} is not available in this process (CPU: {}, \
             {SIMD_ENV} cap applied: {}); run only the levels of rotseq::batch::levels()",
            detected_simd_level().env_name(),
            simd_level().env_name()
        )
    }
    if !level.available() {
        unavailable(level);
    }
}

pub(crate) const fn identity<T: Real>() -> [[T; 3]; 3] {
    [
        [T::ONE, T::ZERO, T::ZERO],
        [T::ZERO, T::ONE, T::ZERO],
        [T::ZERO, T::ZERO, T::ONE],
    ]
}

/// A form marker that also selects the generated lane function (hidden:
/// implemented for the four markers of [`crate::form`]).
#[doc(hidden)]
pub trait LaneForm: FormSpec + Default {
    /// `S`'s generated lane decomposition for this form.
    fn lanes<S: BatchSequence, L: Lanes>(m: &[[L; 3]; 3]) -> LaneDecomposition<L>;
    /// `S`'s generated lane compose for this form.
    fn compose_lanes<S: BatchSequence, L: Lanes>(s: [L; 3], c: [L; 3]) -> [[L; 3]; 3];
}

macro_rules! lane_form {
    ($marker:ident, $f:ident, $compose:ident) => {
        impl LaneForm for $marker {
            #[inline(always)]
            fn lanes<S: BatchSequence, L: Lanes>(m: &[[L; 3]; 3]) -> LaneDecomposition<L> {
                S::$f(m)
            }
            #[inline(always)]
            fn compose_lanes<S: BatchSequence, L: Lanes>(s: [L; 3], c: [L; 3]) -> [[L; 3]; 3] {
                S::$compose(s, c)
            }
        }
    };
}
lane_form!(
    FrameIntrinsic,
    decompose_lanes_frame_intrinsic,
    compose_lanes_frame_intrinsic
);
lane_form!(
    FrameExtrinsic,
    decompose_lanes_frame_extrinsic,
    compose_lanes_frame_extrinsic
);
lane_form!(
    VectorIntrinsic,
    decompose_lanes_vector_intrinsic,
    compose_lanes_vector_intrinsic
);
lane_form!(
    VectorExtrinsic,
    decompose_lanes_vector_extrinsic,
    compose_lanes_vector_extrinsic
);

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// `f32` or `f64` in the batch functions.
pub trait BatchReal: Real + Send + Sync + sealed::Sealed {
    /// The slice loop behind [`BatchSequence::decompose_batch`] at this
    /// precision: the widest lanes detected, else the scalar functions.
    #[doc(hidden)]
    fn decompose_slice<S: BatchSequence, F: LaneForm>(
        input: &[[[Self; 3]; 3]],
        out: &mut [Decomposition<Self>],
    );
    /// The slice loop behind [`BatchSequence::decompose_batch_angles`]
    /// (lengths already checked).
    #[doc(hidden)]
    fn angles_slice<S: BatchSequence, F: LaneForm>(
        input: &[[[Self; 3]; 3]],
        angles: &mut [[Self; 3]],
        locked: &mut [bool],
    );
    /// [`BatchReal::decompose_slice`] on the lanes of `level` (what the
    /// tests use to run every level of [`levels`], not only the widest).
    /// Panics if the lengths differ, or if `level` is not available
    /// ([`SimdLevel::available`]): no other level runs in its place.
    #[doc(hidden)]
    fn decompose_slice_at<S: BatchSequence, F: LaneForm>(
        level: SimdLevel,
        input: &[[[Self; 3]; 3]],
        out: &mut [Decomposition<Self>],
    );
    /// [`BatchReal::decompose_slice_at`] for one block of a larger slice:
    /// `far` (the whole slice is far larger than the caches) turns on the
    /// lanes' prefetch ahead, which the block alone would not.
    #[doc(hidden)]
    fn decompose_block_at<S: BatchSequence, F: LaneForm>(
        level: SimdLevel,
        input: &[[[Self; 3]; 3]],
        out: &mut [Decomposition<Self>],
        far: bool,
    );
    /// [`BatchReal::angles_slice`] on the lanes of `level`, as
    /// [`BatchReal::decompose_slice_at`].
    #[doc(hidden)]
    fn angles_slice_at<S: BatchSequence, F: LaneForm>(
        level: SimdLevel,
        input: &[[[Self; 3]; 3]],
        angles: &mut [[Self; 3]],
        locked: &mut [bool],
    );
    /// The slice loop behind the public [`atan2`] at this precision (lengths
    /// already checked): the polynomial kernel on AVX2 lanes where
    /// detected, else the scalar kernel [`Real::atan2_poly`]; not
    /// range-mapped.
    #[doc(hidden)]
    fn atan2_slice(y: &[Self], x: &[Self], out: &mut [Self]);
    /// The slice loop behind [`BatchSequence::compose_batch`] on the lanes
    /// of `level`. Panics if the lengths differ or `level` is not
    /// available, as [`BatchReal::decompose_slice_at`].
    #[doc(hidden)]
    fn compose_slice_at<S: BatchSequence, F: LaneForm>(
        level: SimdLevel,
        angles: &[[Self; 3]],
        out: &mut [[[Self; 3]; 3]],
    );
    /// The accepting test of [`check_rotations`] over `ms` on the lanes of
    /// `level` (panics if `level` is not available):
    /// true only if [`check_rotation`](crate::check_rotation) accepts every
    /// matrix; false may still be all accepted (then the caller checks one
    /// by one).
    #[doc(hidden)]
    fn accepted_slice_at(level: SimdLevel, ms: &[[[Self; 3]; 3]], tolerance: Self) -> bool;
    /// The generic accepting test alone (`accepted_generic`'s operations)
    /// over `ms` on the lanes of `level`, as
    /// [`BatchReal::accepted_slice_at`]: the second test of a block the
    /// checked decomposition's fused test did not accept whole.
    #[doc(hidden)]
    fn generic_slice_at(level: SimdLevel, ms: &[[[Self; 3]; 3]], tolerance: Self) -> bool;
    /// [`BatchReal::decompose_block_at`] with the first accepting test of
    /// [`BatchReal::accepted_slice_at`] fused into its lane loop (the same
    /// entry vectors for both; without lanes, the scalar test in the
    /// scalar loop): writes what the unchecked loop writes, and returns
    /// true only if [`check_rotation`](crate::check_rotation) accepts every
    /// matrix. Panics if the lengths differ.
    #[doc(hidden)]
    fn decompose_block_checked_at<S: BatchSequence, F: LaneForm>(
        level: SimdLevel,
        input: &[[[Self; 3]; 3]],
        out: &mut [Decomposition<Self>],
        far: bool,
        tolerance: Self,
    ) -> bool;
}

fn scalar_angles<S: Sequence, F: LaneForm, T: Real>(
    input: &[[[T; 3]; 3]],
    angles: &mut [[T; 3]],
    locked: &mut [bool],
) {
    for ((m, a), l) in input.iter().zip(angles).zip(locked) {
        let d = F::default().decompose::<S, T>(m);
        *a = d.angles.to_array();
        *l = d.lock.is_locked();
    }
}

fn scalar_slice<S: Sequence, F: LaneForm, T: Real>(
    input: &[[[T; 3]; 3]],
    out: &mut [Decomposition<T>],
) {
    for (m, o) in input.iter().zip(out) {
        *o = F::default().decompose::<S, T>(m);
    }
}

macro_rules! batch_real {
    (
        $t:ty, $decompose:ident, $angles:ident, $angles_stream:ident, $atan2_slice:ident,
        $decompose512:ident, $angles512:ident, $angles512_stream:ident, $atan2_slice512:ident,
        $compose:ident, $compose512:ident, $accepted:ident, $accepted512:ident,
        $generic:ident, $generic512:ident, $checked:ident, $checked512:ident
    ) => {
        impl BatchReal for $t {
            #[inline]
            fn accepted_slice_at(level: SimdLevel, ms: &[[[$t; 3]; 3]], tolerance: $t) -> bool {
                assert_available(level);
                #[cfg(target_arch = "x86_64")]
                match level {
                    // SAFETY (both): the lanes' features were detected
                    // (`assert_available`: the cap only lowers the
                    // detected level).
                    SimdLevel::Avx512 => return unsafe { x86::$accepted512(ms, tolerance) },
                    SimdLevel::Avx2Fma => return unsafe { x86::$accepted(ms, tolerance) },
                    SimdLevel::Scalar => {}
                }
                checked::accepted_scalar(ms, tolerance)
            }

            #[inline]
            fn compose_slice_at<S: BatchSequence, F: LaneForm>(
                level: SimdLevel,
                angles: &[[$t; 3]],
                out: &mut [[[$t; 3]; 3]],
            ) {
                assert_eq!(angles.len(), out.len());
                assert_available(level);
                #[cfg(target_arch = "x86_64")]
                match level {
                    // SAFETY (both): as in `decompose_slice_at`.
                    SimdLevel::Avx512 => {
                        return unsafe { compose::$compose512::<S, F>(angles, out) };
                    }
                    SimdLevel::Avx2Fma => {
                        return unsafe { compose::$compose::<S, F>(angles, out) };
                    }
                    SimdLevel::Scalar => {}
                }
                compose::scalar_compose::<S, F, $t>(angles, out);
            }

            #[inline]
            fn decompose_slice<S: BatchSequence, F: LaneForm>(
                input: &[[[$t; 3]; 3]],
                out: &mut [Decomposition<$t>],
            ) {
                Self::decompose_slice_at::<S, F>(simd_level(), input, out);
            }

            #[inline]
            fn angles_slice<S: BatchSequence, F: LaneForm>(
                input: &[[[$t; 3]; 3]],
                angles: &mut [[$t; 3]],
                locked: &mut [bool],
            ) {
                Self::angles_slice_at::<S, F>(simd_level(), input, angles, locked);
            }

            #[inline]
            fn decompose_slice_at<S: BatchSequence, F: LaneForm>(
                level: SimdLevel,
                input: &[[[$t; 3]; 3]],
                out: &mut [Decomposition<$t>],
            ) {
                Self::decompose_block_at::<S, F>(level, input, out, far(input));
            }

            #[inline]
            fn decompose_block_at<S: BatchSequence, F: LaneForm>(
                level: SimdLevel,
                input: &[[[$t; 3]; 3]],
                out: &mut [Decomposition<$t>],
                far: bool,
            ) {
                assert_eq!(input.len(), out.len());
                assert_available(level);
                #[cfg(target_arch = "x86_64")]
                match level {
                    // SAFETY (both): the lanes' features were detected
                    // (`assert_available`: the cap only lowers the
                    // detected level); the lengths are equal.
                    SimdLevel::Avx512 => {
                        let test = checked::Unchecked;
                        unsafe { x86::$decompose512::<S, F, _>(input, out, far, test) };
                        return;
                    }
                    SimdLevel::Avx2Fma => {
                        let test = checked::Unchecked;
                        unsafe { x86::$decompose::<S, F, _>(input, out, far, test) };
                        return;
                    }
                    SimdLevel::Scalar => {}
                }
                let _ = far;
                scalar_slice::<S, F, $t>(input, out);
            }

            #[inline]
            fn decompose_block_checked_at<S: BatchSequence, F: LaneForm>(
                level: SimdLevel,
                input: &[[[$t; 3]; 3]],
                out: &mut [Decomposition<$t>],
                far: bool,
                tolerance: $t,
            ) -> bool {
                assert_eq!(input.len(), out.len());
                assert_available(level);
                #[cfg(target_arch = "x86_64")]
                match level {
                    // SAFETY (both): as in `decompose_block_at`.
                    SimdLevel::Avx512 => {
                        return unsafe { x86::$checked512::<S, F>(input, out, far, tolerance) };
                    }
                    SimdLevel::Avx2Fma => {
                        return unsafe { x86::$checked::<S, F>(input, out, far, tolerance) };
                    }
                    SimdLevel::Scalar => {}
                }
                let _ = far;
                checked::scalar_checked::<S, F, $t>(input, out, tolerance)
            }

            #[inline]
            fn generic_slice_at(level: SimdLevel, ms: &[[[$t; 3]; 3]], tolerance: $t) -> bool {
                assert_available(level);
                #[cfg(target_arch = "x86_64")]
                match level {
                    // SAFETY (both): as in `accepted_slice_at`.
                    SimdLevel::Avx512 => return unsafe { x86::$generic512(ms, tolerance) },
                    SimdLevel::Avx2Fma => return unsafe { x86::$generic(ms, tolerance) },
                    SimdLevel::Scalar => {}
                }
                checked::generic_scalar(ms, tolerance)
            }

            #[inline]
            fn angles_slice_at<S: BatchSequence, F: LaneForm>(
                level: SimdLevel,
                input: &[[[$t; 3]; 3]],
                angles: &mut [[$t; 3]],
                locked: &mut [bool],
            ) {
                assert!(input.len() == angles.len() && input.len() == locked.len());
                assert_available(level);
                #[cfg(target_arch = "x86_64")]
                match level {
                    // SAFETY (both): as in `decompose_slice_at`.
                    SimdLevel::Avx512 => {
                        if streams(core::mem::size_of_val(angles)) {
                            return unsafe {
                                x86::$angles512_stream::<S, F>(input, angles, locked)
                            };
                        }
                        return unsafe { x86::$angles512::<S, F>(input, angles, locked) };
                    }
                    SimdLevel::Avx2Fma => {
                        if streams(core::mem::size_of_val(angles)) {
                            return unsafe { x86::$angles_stream::<S, F>(input, angles, locked) };
                        }
                        return unsafe { x86::$angles::<S, F>(input, angles, locked) };
                    }
                    SimdLevel::Scalar => {}
                }
                scalar_angles::<S, F, $t>(input, angles, locked);
            }

            #[inline]
            fn atan2_slice(y: &[$t], x: &[$t], out: &mut [$t]) {
                #[cfg(target_arch = "x86_64")]
                match simd_level() {
                    // SAFETY (both): as above.
                    SimdLevel::Avx512 => return unsafe { x86::$atan2_slice512(y, x, out) },
                    SimdLevel::Avx2Fma => return unsafe { x86::$atan2_slice(y, x, out) },
                    SimdLevel::Scalar => {}
                }
                for ((y, x), o) in y.iter().zip(x).zip(out) {
                    *o = y.atan2_poly(*x);
                }
            }
        }
    };
}
batch_real!(
    f64,
    decompose_f64,
    angles_f64,
    angles_f64_stream,
    atan2_slice_f64,
    decompose_f64_512,
    angles_f64_512,
    angles_f64_512_stream,
    atan2_slice_f64_512,
    compose_f64,
    compose_f64_512,
    accepted_f64,
    accepted_f64_512,
    generic_f64,
    generic_f64_512,
    checked_f64,
    checked_f64_512
);
batch_real!(
    f32,
    decompose_f32,
    angles_f32,
    angles_f32_stream,
    atan2_slice_f32,
    decompose_f32_512,
    angles_f32_512,
    angles_f32_512_stream,
    atan2_slice_f32_512,
    compose_f32,
    compose_f32_512,
    accepted_f32,
    accepted_f32_512,
    generic_f32,
    generic_f32_512,
    checked_f32,
    checked_f32_512
);

/// Angle output size in bytes from which the angles layout (AVX-512 and
/// AVX2 lanes) writes with streaming stores (which skip reading the
/// output's cache lines before writing them, but leave the output out of
/// cache): 1 MiB, where the 72-byte-per-matrix input (3 MiB) is already
/// past a 2 MiB L2.
const STREAM_MIN_BYTES: usize = 1 << 20;

/// The threshold in use (hidden: tests and benches lower it to run the
/// streaming path on small batches, or raise it to switch it off).
static STREAM_MIN: AtomicUsize = AtomicUsize::new(STREAM_MIN_BYTES);

/// Sets the angle output size in bytes from which the angles layout
/// streams on AVX-512 and AVX2 lanes (hidden, for tests and benches: 1 MiB
/// by default, 0 always, `usize::MAX` never). Results are the same bits
/// either way; only speed differs.
#[doc(hidden)]
pub fn set_stream_min_bytes(bytes: usize) {
    STREAM_MIN.store(bytes, Ordering::Relaxed);
}

#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
fn streams(out_bytes: usize) -> bool {
    out_bytes >= STREAM_MIN.load(Ordering::Relaxed)
}

/// Whether `input` is far out of cache, for the decomposition loops'
/// prefetch: as many matrices as the angles layout streams from (its
/// output is a third of the input).
fn far<T>(input: &[T]) -> bool {
    streams(core::mem::size_of_val(input) / 3)
}

fn check_len(input: usize, output: usize) -> Result<(), LengthMismatch> {
    if input == output {
        Ok(())
    } else {
        Err(LengthMismatch { input, output })
    }
}

/// Decomposes every matrix of `input` (row-major, unchecked) in `form` into
/// `out[i]`, dispatching on the form once for the slice.
fn run<S: BatchSequence, F: FormSpec, T: BatchReal>(
    form: F,
    input: &[[[T; 3]; 3]],
    out: &mut [Decomposition<T>],
) -> Result<(), LengthMismatch> {
    check_len(input.len(), out.len())?;
    run_at::<S, F, T>(simd_level(), form, input, out, far(input));
    Ok(())
}

/// [`run`] on the lanes of `level`, lengths already checked equal; `far`
/// as for [`BatchReal::decompose_block_at`].
#[inline]
fn run_at<S: BatchSequence, F: FormSpec, T: BatchReal>(
    level: SimdLevel,
    form: F,
    input: &[[[T; 3]; 3]],
    out: &mut [Decomposition<T>],
    far: bool,
) {
    // A marker type folds this `match` away; a run-time `Form` pays it once.
    match form.form() {
        Form::FrameIntrinsic => T::decompose_block_at::<S, FrameIntrinsic>(level, input, out, far),
        Form::FrameExtrinsic => T::decompose_block_at::<S, FrameExtrinsic>(level, input, out, far),
        Form::VectorIntrinsic => {
            T::decompose_block_at::<S, VectorIntrinsic>(level, input, out, far);
        }
        Form::VectorExtrinsic => {
            T::decompose_block_at::<S, VectorExtrinsic>(level, input, out, far);
        }
    }
}

/// [`run_at`] with the accepting test fused in
/// ([`BatchReal::decompose_block_checked_at`]): true only if every matrix
/// is accepted.
#[inline]
fn run_checked_at<S: BatchSequence, F: FormSpec, T: BatchReal>(
    level: SimdLevel,
    form: F,
    input: &[[[T; 3]; 3]],
    out: &mut [Decomposition<T>],
    far: bool,
    tolerance: T,
) -> bool {
    match form.form() {
        Form::FrameIntrinsic => {
            T::decompose_block_checked_at::<S, FrameIntrinsic>(level, input, out, far, tolerance)
        }
        Form::FrameExtrinsic => {
            T::decompose_block_checked_at::<S, FrameExtrinsic>(level, input, out, far, tolerance)
        }
        Form::VectorIntrinsic => {
            T::decompose_block_checked_at::<S, VectorIntrinsic>(level, input, out, far, tolerance)
        }
        Form::VectorExtrinsic => {
            T::decompose_block_checked_at::<S, VectorExtrinsic>(level, input, out, far, tolerance)
        }
    }
}

/// A sequence with a generated lane (SIMD) decomposition: every built-in
/// sequence and every type made with [`sequence!`](crate::sequence!). Never
/// implement it by hand.
pub trait BatchSequence: Sequence {
    /// Generated: frame, intrinsic decompose on lanes.
    #[doc(hidden)]
    fn decompose_lanes_frame_intrinsic<L: Lanes>(m: &[[L; 3]; 3]) -> LaneDecomposition<L>;
    /// Generated: frame, extrinsic decompose on lanes.
    #[doc(hidden)]
    fn decompose_lanes_frame_extrinsic<L: Lanes>(m: &[[L; 3]; 3]) -> LaneDecomposition<L>;
    /// Generated: vector, intrinsic decompose on lanes.
    #[doc(hidden)]
    fn decompose_lanes_vector_intrinsic<L: Lanes>(m: &[[L; 3]; 3]) -> LaneDecomposition<L>;
    /// Generated: vector, extrinsic decompose on lanes.
    #[doc(hidden)]
    fn decompose_lanes_vector_extrinsic<L: Lanes>(m: &[[L; 3]; 3]) -> LaneDecomposition<L>;
    /// Generated: frame, intrinsic compose on lanes, from the sines and
    /// cosines of (a1, a2, a3).
    #[doc(hidden)]
    fn compose_lanes_frame_intrinsic<L: Lanes>(s: [L; 3], c: [L; 3]) -> [[L; 3]; 3];
    /// Generated: frame, extrinsic compose on lanes.
    #[doc(hidden)]
    fn compose_lanes_frame_extrinsic<L: Lanes>(s: [L; 3], c: [L; 3]) -> [[L; 3]; 3];
    /// Generated: vector, intrinsic compose on lanes.
    #[doc(hidden)]
    fn compose_lanes_vector_intrinsic<L: Lanes>(s: [L; 3], c: [L; 3]) -> [[L; 3]; 3];
    /// Generated: vector, extrinsic compose on lanes.
    #[doc(hidden)]
    fn compose_lanes_vector_extrinsic<L: Lanes>(s: [L; 3], c: [L; 3]) -> [[L; 3]; 3];

    /// Composes the matrix (row-major) of every `[a1, a2, a3]` of `angles`
    /// (radians) in `form` into the matching element of `out`: the same
    /// generated formulas as [`Sequence::compose_rows`], on SIMD lanes
    /// chosen at run time (see [`simd_level`]) with the lane sin/cos kernel
    /// (FMA, within 1 ulp of libm in f64; see `tests/tests/batch_compose.rs`
    /// for the bounds against the scalar compose). A block of lanes holding
    /// an angle beyond [`SIN_COS_BOUND`](crate::SIN_COS_BOUND), NaN or an
    /// infinity is composed by the scalar path instead, so non-finite
    /// angles give NaN entries exactly as [`Sequence::compose_rows`] does.
    /// No allocation.
    ///
    /// ```
    /// use rotseq::batch::BatchSequence;
    /// use rotseq::{Angles, FrameIntrinsic, Sequence, Zxy};
    ///
    /// let angles: Vec<[f64; 3]> = (0..10).map(|i| [0.1 * i as f64, 0.2, -0.3]).collect();
    /// let mut out = vec![[[0.0; 3]; 3]; angles.len()];
    /// Zxy::compose_batch(FrameIntrinsic, &angles, &mut out)?;
    /// let one = Zxy::compose_rows(FrameIntrinsic, Angles::new(0.7, 0.2, -0.3));
    /// assert!((0..3).all(|i| (0..3).all(|j| (out[7][i][j] - one[i][j]).abs() < 1e-15)));
    /// # Ok::<(), rotseq::batch::LengthMismatch>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != angles.len()` (nothing
    /// written).
    fn compose_batch<F: FormSpec, T: BatchReal>(
        form: F,
        angles: &[[T; 3]],
        out: &mut [[[T; 3]; 3]],
    ) -> Result<(), LengthMismatch> {
        compose_batch_at::<Self, F, T>(simd_level(), form, angles, out)
    }

    /// Decomposes every matrix of `input` (row-major `[[T; 3]; 3]`, not
    /// checked, as [`Sequence::decompose_unchecked`]) in `form` into the
    /// matching element of `out`. No allocation; the lock state of each
    /// matrix is in its [`Decomposition`].
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    fn decompose_batch<F: FormSpec, T: BatchReal>(
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        run::<Self, F, T>(form, input, out)
    }

    /// [`BatchSequence::decompose_batch`] with every matrix checked as
    /// [`Sequence::decompose_with_tolerance`] checks it
    /// ([`check_rotation`](crate::check_rotation) with `tolerance`: finite
    /// entries, no reflection, M M^T = I to within `tolerance`), the
    /// first refused matrix (lowest index) the error. Per block of 4096
    /// matrices, one pass: the unchecked batch decomposition's lane loop
    /// with the accepting test of [`check_rotations`] fused into it (each
    /// step of lanes loads and transposes its matrices once for both, and
    /// ANDs the test's mask, without a branch); only a block the test did
    /// not accept whole is then checked again, while it is still in cache
    /// (the generic lane test, then matrix by matrix with
    /// [`check_rotation`](crate::check_rotation), whose answer is
    /// returned). When every matrix passes, `out` is exactly what
    /// [`BatchSequence::decompose_batch`] writes. No allocation.
    ///
    /// ```
    /// use rotseq::batch::{self, BatchSequence, CheckedBatchError};
    /// use rotseq::{Angles, FrameIntrinsic, RotationError, Sequence, Zxy};
    ///
    /// let mut ms: Vec<[[f64; 3]; 3]> = (0..10)
    ///     .map(|i| Zxy::compose_rows(FrameIntrinsic, Angles::new(0.1 * i as f64, 0.2, -0.3)))
    ///     .collect();
    /// let mut out = batch::buffer(ms.len());
    /// Zxy::decompose_batch_checked(FrameIntrinsic, &ms, &mut out, 1e-6)?;
    /// assert!((out[7].angles.a1 - 0.7).abs() < 1e-14);
    ///
    /// ms[3] = ms[3].map(|r| r.map(|x| 2.0 * x));
    /// match Zxy::decompose_batch_checked(FrameIntrinsic, &ms, &mut out, 1e-6) {
    ///     Err(CheckedBatchError::Refused(r)) => {
    ///         assert_eq!(r.index, 3);
    ///         assert!(matches!(r.error, RotationError::NotOrthonormal { .. }));
    ///     }
    ///     other => panic!("{other:?}"),
    /// }
    /// # Ok::<(), CheckedBatchError>(())
    /// ```
    ///
    /// # Errors
    /// [`CheckedBatchError::LengthMismatch`] when `out.len() !=
    /// input.len()` (checked first: nothing written);
    /// [`CheckedBatchError::Refused`] with the first refused matrix, its
    /// index and [`check_rotation`](crate::check_rotation)'s error for it.
    /// `out[..index]` then holds the decompositions of those (accepted)
    /// matrices; the rest of `out` is unspecified (partly the
    /// decompositions of the refused matrix's block, partly untouched).
    fn decompose_batch_checked<F: FormSpec, T: BatchReal>(
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
        tolerance: T,
    ) -> Result<(), CheckedBatchError> {
        decompose_batch_checked_at::<Self, F, T>(simd_level(), form, input, out, tolerance)
    }

    /// [`BatchSequence::decompose_batch`] over a slice of any
    /// [`BatchInput`]: nalgebra's `Matrix3`, `Rotation3` and
    /// `UnitQuaternion`, glam's and mint's types under their features, or
    /// row-major arrays. Column-major matrices are read in place; the
    /// others are converted in blocks on the stack. Not checked, as
    /// [`Sequence::decompose_unchecked`].
    ///
    /// ```
    /// use nalgebra::{Matrix3, UnitQuaternion};
    /// use rotseq::batch::{self, BatchSequence};
    /// use rotseq::{Angles, FrameIntrinsic, Sequence, VectorIntrinsic, Zxy};
    ///
    /// let ms: Vec<Matrix3<f64>> = (0..10)
    ///     .map(|i| Zxy::compose(FrameIntrinsic, Angles::new(0.1 * i as f64, 0.2, -0.3)))
    ///     .collect();
    /// let mut out = batch::buffer(ms.len());
    /// Zxy::decompose_batch_of(FrameIntrinsic, &ms, &mut out)?;
    /// assert!((out[7].angles.a1 - 0.7).abs() < 1e-14);
    ///
    /// // Quaternions (vector rotations, as IMUs give them).
    /// let qs: Vec<UnitQuaternion<f64>> = (0..10)
    ///     .map(|i| Zxy::compose_as(VectorIntrinsic, Angles::new(0.1 * i as f64, 0.2, -0.3)))
    ///     .collect();
    /// Zxy::decompose_batch_of(VectorIntrinsic, &qs, &mut out)?;
    /// assert!((out[7].angles.a1 - 0.7).abs() < 1e-14);
    /// # Ok::<(), batch::LengthMismatch>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    fn decompose_batch_of<F: FormSpec, T: BatchReal, M: BatchInput<T>>(
        form: F,
        input: &[M],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        inputs::run_of::<Self, F, T, M>(form, input, out)
    }

    /// [`BatchSequence::decompose_batch_of`] split over the rayon thread
    /// pool in blocks of [`PAR_BLOCK`] elements.
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    #[cfg(feature = "rayon")]
    fn par_decompose_batch_of<F: FormSpec + Send + Sync, T: BatchReal, M: BatchInput<T> + Sync>(
        form: F,
        input: &[M],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        inputs::par_run_of::<Self, F, T, M>(form, input, out)
    }

    /// [`BatchSequence::decompose_batch`] with angles only: `angles[i]` =
    /// `[a1, a2, a3]` of `input[i]` and `locked[i]` whether it is at gimbal
    /// lock (then a3 = 0, a1 holds the combination and a2 is at the singular
    /// value; the full [`Lock`](crate::Lock) is what `decompose_batch`
    /// reports). The same angles and lock decision as `decompose_batch`,
    /// bit for bit, without building a 56-byte (f64) [`Decomposition`] per
    /// matrix: 25 bytes written per f64 matrix instead of 56.
    ///
    /// From 1 MiB of angles (43,691 f64 or 87,382 f32 matrices) on AVX-512
    /// and on AVX2 + FMA the angles are written with streaming stores,
    /// which do not read the output's cache lines first (for batches this
    /// large the input has already pushed them out of L2) and leave the
    /// output in memory, not in cache; the values are the same bits.
    ///
    /// ```
    /// use rotseq::batch::BatchSequence;
    /// use rotseq::{Angles, FrameIntrinsic, Sequence, Zxy};
    ///
    /// let ms: Vec<[[f64; 3]; 3]> = (0..10)
    ///     .map(|i| Zxy::compose_rows(FrameIntrinsic, Angles::new(0.1 * i as f64, 0.2, -0.3)))
    ///     .collect();
    /// let (mut angles, mut locked) = (vec![[0.0; 3]; ms.len()], vec![false; ms.len()]);
    /// Zxy::decompose_batch_angles(FrameIntrinsic, &ms, &mut angles, &mut locked)?;
    /// assert!((angles[7][0] - 0.7).abs() < 1e-14 && !locked[7]);
    /// # Ok::<(), rotseq::batch::LengthMismatch>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthMismatch`] when `angles` or `locked` is not as long as
    /// `input` (nothing written).
    fn decompose_batch_angles<F: FormSpec, T: BatchReal>(
        form: F,
        input: &[[[T; 3]; 3]],
        angles: &mut [[T; 3]],
        locked: &mut [bool],
    ) -> Result<(), LengthMismatch> {
        check_len(input.len(), angles.len())?;
        check_len(input.len(), locked.len())?;
        match form.form() {
            Form::FrameIntrinsic => T::angles_slice::<Self, FrameIntrinsic>(input, angles, locked),
            Form::FrameExtrinsic => T::angles_slice::<Self, FrameExtrinsic>(input, angles, locked),
            Form::VectorIntrinsic => {
                T::angles_slice::<Self, VectorIntrinsic>(input, angles, locked);
            }
            Form::VectorExtrinsic => {
                T::angles_slice::<Self, VectorExtrinsic>(input, angles, locked);
            }
        }
        Ok(())
    }

    /// [`BatchSequence::decompose_batch`] split over the rayon thread pool
    /// in blocks of [`PAR_BLOCK`] matrices.
    ///
    /// # Errors
    /// [`LengthMismatch`] as for [`BatchSequence::decompose_batch`].
    #[cfg(feature = "rayon")]
    fn par_decompose_batch<F: FormSpec + Send + Sync, T: BatchReal>(
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        use rayon::prelude::*;
        check_len(input.len(), out.len())?;
        input
            .par_chunks(PAR_BLOCK)
            .zip(out.par_chunks_mut(PAR_BLOCK))
            .for_each(|(i, o)| {
                // Lengths are equal block by block.
                let _ = run::<Self, F, T>(form, i, o);
            });
        Ok(())
    }
}

/// [`BatchSequence::compose_batch`] on the lanes of `level` (hidden: what
/// the tests use to run every level of [`levels`]).
///
/// # Panics
/// If `level` is not available ([`SimdLevel::available`]), even for empty
/// slices: no other level runs in its place.
///
/// # Errors
/// [`LengthMismatch`] as for [`BatchSequence::compose_batch`].
#[doc(hidden)]
pub fn compose_batch_at<S: BatchSequence, F: FormSpec, T: BatchReal>(
    level: SimdLevel,
    form: F,
    angles: &[[T; 3]],
    out: &mut [[[T; 3]; 3]],
) -> Result<(), LengthMismatch> {
    assert_available(level);
    check_len(angles.len(), out.len())?;
    match form.form() {
        Form::FrameIntrinsic => T::compose_slice_at::<S, FrameIntrinsic>(level, angles, out),
        Form::FrameExtrinsic => T::compose_slice_at::<S, FrameExtrinsic>(level, angles, out),
        Form::VectorIntrinsic => T::compose_slice_at::<S, VectorIntrinsic>(level, angles, out),
        Form::VectorExtrinsic => T::compose_slice_at::<S, VectorExtrinsic>(level, angles, out),
    }
    Ok(())
}

/// Matrices per rayon task: large enough that scheduling is noise (about
/// 30 us of work), small enough to balance two to dozens of cores.
#[cfg(feature = "rayon")]
pub const PAR_BLOCK: usize = 4096;

/// Calls [`KindVisitor::visit`] with the type of a [`SequenceKind`]
/// (hidden: the generated dispatch behind the run-time batch methods).
#[doc(hidden)]
pub trait KindVisitor {
    /// What the visit returns.
    type Output;
    /// Runs with `S`.
    fn visit<S: BatchSequence>(self) -> Self::Output;
}

struct Batch<'a, F, T: Real> {
    form: F,
    input: &'a [[[T; 3]; 3]],
    out: &'a mut [Decomposition<T>],
    parallel: bool,
}

impl<F: FormSpec + Send + Sync, T: BatchReal> KindVisitor for Batch<'_, F, T> {
    type Output = Result<(), LengthMismatch>;
    #[inline]
    fn visit<S: BatchSequence>(self) -> Self::Output {
        #[cfg(feature = "rayon")]
        if self.parallel {
            return S::par_decompose_batch(self.form, self.input, self.out);
        }
        let _ = self.parallel;
        S::decompose_batch(self.form, self.input, self.out)
    }
}

struct BatchChecked<'a, F, T: Real> {
    form: F,
    input: &'a [[[T; 3]; 3]],
    out: &'a mut [Decomposition<T>],
    tolerance: T,
}

impl<F: FormSpec, T: BatchReal> KindVisitor for BatchChecked<'_, F, T> {
    type Output = Result<(), CheckedBatchError>;
    #[inline]
    fn visit<S: BatchSequence>(self) -> Self::Output {
        S::decompose_batch_checked(self.form, self.input, self.out, self.tolerance)
    }
}

struct BatchAngles<'a, F, T: Real> {
    form: F,
    input: &'a [[[T; 3]; 3]],
    angles: &'a mut [[T; 3]],
    locked: &'a mut [bool],
}

impl<F: FormSpec, T: BatchReal> KindVisitor for BatchAngles<'_, F, T> {
    type Output = Result<(), LengthMismatch>;
    #[inline]
    fn visit<S: BatchSequence>(self) -> Self::Output {
        S::decompose_batch_angles(self.form, self.input, self.angles, self.locked)
    }
}

struct ComposeBatch<'a, F, T: Real> {
    form: F,
    angles: &'a [[T; 3]],
    out: &'a mut [[[T; 3]; 3]],
}

impl<F: FormSpec, T: BatchReal> KindVisitor for ComposeBatch<'_, F, T> {
    type Output = Result<(), LengthMismatch>;
    #[inline]
    fn visit<S: BatchSequence>(self) -> Self::Output {
        S::compose_batch(self.form, self.angles, self.out)
    }
}

impl SequenceKind {
    /// [`BatchSequence::compose_batch`] for the sequence chosen at run
    /// time: one dispatch per slice.
    ///
    /// # Errors
    /// [`LengthMismatch`] as for the type path (nothing written).
    pub fn compose_batch<F: FormSpec, T: BatchReal>(
        self,
        form: F,
        angles: &[[T; 3]],
        out: &mut [[[T; 3]; 3]],
    ) -> Result<(), LengthMismatch> {
        self.__visit_batch(ComposeBatch { form, angles, out })
    }

    /// [`BatchSequence::decompose_batch_angles`] for the sequence chosen at
    /// run time.
    ///
    /// # Errors
    /// [`LengthMismatch`] as for the type path (nothing written).
    pub fn decompose_batch_angles<F: FormSpec, T: BatchReal>(
        self,
        form: F,
        input: &[[[T; 3]; 3]],
        angles: &mut [[T; 3]],
        locked: &mut [bool],
    ) -> Result<(), LengthMismatch> {
        self.__visit_batch(BatchAngles {
            form,
            input,
            angles,
            locked,
        })
    }

    /// [`BatchSequence::decompose_batch`] for the sequence chosen at run
    /// time: one dispatch per slice, then the same loop as the type path.
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    pub fn decompose_batch<F: FormSpec + Send + Sync, T: BatchReal>(
        self,
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        self.__visit_batch(Batch {
            form,
            input,
            out,
            parallel: false,
        })
    }

    /// [`BatchSequence::decompose_batch_checked`] for the sequence chosen at
    /// run time: one dispatch per slice, then the same blocks as the type
    /// path.
    ///
    /// # Errors
    /// [`CheckedBatchError`] as for the type path: a length mismatch
    /// (nothing written) or the first refused matrix (`out[..index]`
    /// written, the rest unspecified).
    pub fn decompose_batch_checked<F: FormSpec, T: BatchReal>(
        self,
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
        tolerance: T,
    ) -> Result<(), CheckedBatchError> {
        self.__visit_batch(BatchChecked {
            form,
            input,
            out,
            tolerance,
        })
    }

    /// [`BatchSequence::par_decompose_batch`] for the sequence chosen at run
    /// time.
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    #[cfg(feature = "rayon")]
    pub fn par_decompose_batch<F: FormSpec + Send + Sync, T: BatchReal>(
        self,
        form: F,
        input: &[[[T; 3]; 3]],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        self.__visit_batch(Batch {
            form,
            input,
            out,
            parallel: true,
        })
    }
}

/// Four-quadrant arctangent of `y[i] / x[i]` into `out[i]`, with the
/// kernel the batch decomposition uses: on AVX-512 or AVX2 + FMA a branch-free
/// polynomial (one division, 11 FMA pairs, a two-float quadrant constant),
/// elsewhere its scalar twin [`Real::atan2_poly`] (the same bound).
///
/// Bound (finite arguments): within 2 ulp of libm's `atan2` (`f64`) and
/// `atan2f` (`f32`), zeros of both signs and subnormals included; tested
/// over dense grids and adversarial arguments in `tests/tests/batch.rs`.
/// Results can be -pi where libm's are (y = -0.0, x < 0). Non-finite
/// arguments: (inf, inf) gives NaN, not a multiple of pi/4.
///
/// # Errors
/// [`LengthMismatch`] when the three lengths are not equal (nothing written).
pub fn atan2<T: BatchReal>(y: &[T], x: &[T], out: &mut [T]) -> Result<(), LengthMismatch> {
    check_len(y.len(), x.len())?;
    check_len(y.len(), out.len())?;
    T::atan2_slice(y, x, out);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{SimdLevel, capped};
    use SimdLevel::{Avx2Fma, Avx512, Scalar};

    #[test]
    fn the_cap_runs_the_lower_of_the_cpu_and_the_request() {
        for cpu in SimdLevel::ALL {
            assert_eq!(capped(cpu, None), (cpu, None));
            assert_eq!(capped(cpu, Some("")), (cpu, None));
            assert_eq!(capped(cpu, Some(" ")), (cpu, None));
            assert_eq!(capped(cpu, Some("scalar")), (Scalar, None));
            assert_eq!(capped(cpu, Some("SCALAR")), (Scalar, None));
        }
        assert_eq!(capped(Avx512, Some("avx2")), (Avx2Fma, None));
        assert_eq!(capped(Avx512, Some("avx2-fma")), (Avx2Fma, None));
        assert_eq!(capped(Avx512, Some("avx512")), (Avx512, None));
        assert_eq!(capped(Avx2Fma, Some("avx2")), (Avx2Fma, None));
    }

    #[test]
    fn a_request_above_the_cpu_runs_the_highest_available_and_says_so() {
        let (level, note) = capped(Avx2Fma, Some("avx512"));
        assert_eq!(level, Avx2Fma);
        let note = note.expect("a note");
        assert!(!note.contains('\n'), "{note}");
        assert!(
            note.contains("avx512") && note.contains("runs avx2"),
            "{note}"
        );
        let (level, note) = capped(Scalar, Some("avx2"));
        assert_eq!(level, Scalar);
        assert!(note.expect("a note").contains("runs scalar"));
    }

    #[test]
    fn an_unknown_value_is_ignored_with_a_warning_naming_the_accepted_ones() {
        for cpu in SimdLevel::ALL {
            let (level, note) = capped(cpu, Some("sse4"));
            assert_eq!(level, cpu);
            let note = note.expect("a warning");
            assert!(!note.contains('\n'), "{note}");
            assert!(note.contains("\"sse4\""), "{note}");
            assert!(note.contains("avx512, avx2 or scalar"), "{note}");
        }
    }
}
