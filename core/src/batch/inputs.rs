//! Batch input in the caller's own types: a slice of nalgebra, glam or mint
//! matrices or quaternions, read without a copy where the memory layout
//! allows and in small copied blocks where it does not.
//!
//! A column-major 3x3 matrix (nalgebra's `Matrix3` and `Rotation3`, glam's
//! `Mat3` and `DMat3`) holds, read as row-major `[[T; 3]; 3]`, its
//! transpose. The transpose of a frame form's matrix is the vector form's of
//! the same sequence and angles ([`Form::transposed`]), so such a slice is
//! decomposed in place, in the transposed form: the angles are those of the
//! matrices as the caller's library means them, and the row/column-major
//! mix-up cannot be written.

use super::{BatchReal, BatchSequence, KindVisitor, LengthMismatch, check_len, run};
use crate::check::RotationInput;
use crate::{Decomposition, Form, FormSpec, SequenceKind};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion};

/// How a block of matrices handed to the batch loop is laid out.
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// `m[i][j]` is t_{i+1,j+1}.
    RowMajor,
    /// `m[j][i]` is t_{i+1,j+1}: the block holds the transposes.
    ColumnMajor,
}

/// What [`BatchInput::for_blocks`] calls on each block: its layout, the
/// block, and the index of its first element.
#[doc(hidden)]
pub type BlockFn<'a, T> = dyn FnMut(Layout, &[[[T; 3]; 3]], usize) + 'a;

/// Matrices copied per block for input types that cannot be read in place
/// (quaternions, mint): 18 KiB of f64 on the stack, enough that the copy
/// loop and the SIMD loop each run long.
const BLOCK: usize = 256;

/// An element type the batch functions accept in a slice: every
/// [`RotationInput`] of `f32` or `f64` that rotseq implements, so
/// `&[Matrix3<f64>]`, `&[UnitQuaternion<f32>]`, `&[glam::DMat3]` and
/// `&[[[f64; 3]; 3]]` all go straight into
/// [`BatchSequence::decompose_batch_of`].
pub trait BatchInput<T: BatchReal>: RotationInput<T> + Sized {
    /// Calls `f(layout, block, offset)` on consecutive blocks that cover
    /// `input`, each as 3x3 arrays in `layout`; `offset` is the index of
    /// the block's first element. The default copies blocks of row-major
    /// rows.
    #[doc(hidden)]
    fn for_blocks(input: &[Self], f: &mut BlockFn<'_, T>) {
        let mut buf = [[[T::ZERO; 3]; 3]; BLOCK];
        for (k, chunk) in input.chunks(BLOCK).enumerate() {
            for (b, m) in buf.iter_mut().zip(chunk) {
                *b = m.to_rows();
            }
            f(Layout::RowMajor, &buf[..chunk.len()], k * BLOCK);
        }
    }
}

macro_rules! in_place {
    ($layout:ident, $t:ty, $($ty:ty),+) => {$(
        impl BatchInput<$t> for $ty {
            #[inline]
            fn for_blocks(input: &[Self], f: &mut BlockFn<'_, $t>) {
                // Pod on both sides: same size, no padding, any bits valid;
                // the cast cannot fail for these types.
                f(Layout::$layout, bytemuck::cast_slice(input), 0);
            }
        }
    )+};
}
in_place!(RowMajor, f64, [[f64; 3]; 3]);
in_place!(RowMajor, f32, [[f32; 3]; 3]);
in_place!(ColumnMajor, f64, Matrix3<f64>, Rotation3<f64>);
in_place!(ColumnMajor, f32, Matrix3<f32>, Rotation3<f32>);
#[cfg(feature = "glam")]
in_place!(ColumnMajor, f64, glam::DMat3);
#[cfg(feature = "glam")]
in_place!(ColumnMajor, f32, glam::Mat3);

macro_rules! copied {
    ($t:ty, $($ty:ty),+) => {$(
        impl BatchInput<$t> for $ty {}
    )+};
}
copied!(f64, UnitQuaternion<f64>, Quaternion<f64>);
copied!(f32, UnitQuaternion<f32>, Quaternion<f32>);
#[cfg(feature = "glam")]
copied!(f64, glam::DQuat);
#[cfg(feature = "glam")]
copied!(f32, glam::Quat);
#[cfg(feature = "mint")]
copied!(
    f64,
    mint::RowMatrix3<f64>,
    mint::ColumnMatrix3<f64>,
    mint::Quaternion<f64>
);
#[cfg(feature = "mint")]
copied!(
    f32,
    mint::RowMatrix3<f32>,
    mint::ColumnMatrix3<f32>,
    mint::Quaternion<f32>
);

/// The loop behind [`BatchSequence::decompose_batch_of`].
pub(crate) fn run_of<S: BatchSequence, F: FormSpec, T: BatchReal, M: BatchInput<T>>(
    form: F,
    input: &[M],
    out: &mut [Decomposition<T>],
) -> Result<(), LengthMismatch> {
    check_len(input.len(), out.len())?;
    let form = form.form();
    M::for_blocks(input, &mut |layout, block, offset| {
        let f = match layout {
            Layout::RowMajor => form,
            Layout::ColumnMajor => form.transposed(),
        };
        // The block lies within `input`, whose length `out` has.
        if let Some(o) = out.get_mut(offset..offset + block.len()) {
            let _ = run::<S, Form, T>(f, block, o);
        }
    });
    Ok(())
}

/// The loop behind [`BatchSequence::par_decompose_batch_of`]: blocks of
/// [`PAR_BLOCK`](super::PAR_BLOCK) elements on rayon's pool, each as
/// [`run_of`].
#[cfg(feature = "rayon")]
pub(crate) fn par_run_of<S, F, T, M>(
    form: F,
    input: &[M],
    out: &mut [Decomposition<T>],
) -> Result<(), LengthMismatch>
where
    S: BatchSequence,
    F: FormSpec + Send + Sync,
    T: BatchReal,
    M: BatchInput<T> + Sync,
{
    use rayon::prelude::*;
    check_len(input.len(), out.len())?;
    input
        .par_chunks(super::PAR_BLOCK)
        .zip(out.par_chunks_mut(super::PAR_BLOCK))
        .for_each(|(i, o)| {
            // Lengths are equal block by block.
            let _ = run_of::<S, F, T, M>(form, i, o);
        });
    Ok(())
}

struct BatchOf<'a, F, T: BatchReal, M> {
    form: F,
    input: &'a [M],
    out: &'a mut [Decomposition<T>],
}

impl<F: FormSpec, T: BatchReal, M: BatchInput<T>> KindVisitor for BatchOf<'_, F, T, M> {
    type Output = Result<(), LengthMismatch>;
    #[inline]
    fn visit<S: BatchSequence>(self) -> Self::Output {
        run_of::<S, F, T, M>(self.form, self.input, self.out)
    }
}

impl SequenceKind {
    /// [`BatchSequence::decompose_batch_of`] for the sequence chosen at run
    /// time.
    ///
    /// # Errors
    /// [`LengthMismatch`] when `out.len() != input.len()` (nothing written).
    pub fn decompose_batch_of<F: FormSpec, T: BatchReal, M: BatchInput<T>>(
        self,
        form: F,
        input: &[M],
        out: &mut [Decomposition<T>],
    ) -> Result<(), LengthMismatch> {
        self.__visit_batch(BatchOf { form, input, out })
    }
}
