//! NumPy arrays in and out: dtype and shape checks, the input as a slice
//! of matrices (no copy when it is C-contiguous), fresh output arrays, and
//! positions in the batch for error messages.

use crate::pipeline::Float;
use numpy::ndarray::ArrayViewD;
use numpy::{IxDyn, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// The two element types the native functions take.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dtype {
    F64,
    F32,
}

/// The element type of `obj`, a float64 or float32 NumPy array (the
/// Python layer converts everything else before calling in).
pub fn dtype(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Dtype> {
    if obj.cast::<PyArrayDyn<f64>>().is_ok() {
        Ok(Dtype::F64)
    } else if obj.cast::<PyArrayDyn<f32>>().is_ok() {
        Ok(Dtype::F32)
    } else {
        Err(PyTypeError::new_err(format!(
            "{name}: expected a NumPy array of float64 or float32"
        )))
    }
}

/// A read-only borrow of `obj` as an array of `T`.
pub fn readonly<'py, T: Float>(obj: &Bound<'py, PyAny>) -> PyResult<PyReadonlyArrayDyn<'py, T>> {
    let array = obj.cast::<PyArrayDyn<T>>()?;
    if !array.is_aligned() {
        return Err(PyValueError::new_err(
            "the array is not aligned; copy it first (numpy.require(a, requirements=\"A\"))",
        ));
    }
    array
        .try_readonly()
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// `(4, 3)`, `(3,)`, `()`: a shape or index as Python prints a tuple.
pub fn py_tuple(ix: &[usize]) -> String {
    match ix {
        [] => "()".into(),
        [one] => format!("({one},)"),
        _ => {
            let parts: Vec<String> = ix.iter().map(usize::to_string).collect();
            format!("({})", parts.join(", "))
        }
    }
}

/// The leading (batch) dimensions of `shape`, whose trailing dimensions
/// must be `item` (`[3, 3]` for matrices, `[3]` for angle triples).
pub fn batch_shape(shape: &[usize], item: &[usize], name: &str) -> PyResult<Vec<usize>> {
    let k = item.len();
    if shape.len() < k || shape[shape.len() - k..] != *item {
        let want: Vec<String> = item.iter().map(usize::to_string).collect();
        return Err(PyValueError::new_err(format!(
            "{name}: expected shape (..., {}), got shape {}",
            want.join(", "),
            py_tuple(shape)
        )));
    }
    Ok(shape[..shape.len() - k].to_vec())
}

/// ` (3, 1)`: the position of flat (C-order) `index` in `batch_shape`, as
/// a Python tuple after a space; empty for a single matrix.
pub fn position(index: usize, batch_shape: &[usize]) -> String {
    if batch_shape.is_empty() {
        return String::new();
    }
    let mut ix = vec![0; batch_shape.len()];
    let mut rest = index;
    for (k, &len) in batch_shape.iter().enumerate().rev() {
        ix[k] = rest % len.max(1);
        rest /= len.max(1);
    }
    format!(" {}", py_tuple(&ix))
}

/// The input's elements in C order: borrowed when the array is
/// C-contiguous, otherwise a strided view copied when used.
pub enum Flat<'a, T> {
    Contiguous(&'a [T]),
    Strided(ArrayViewD<'a, T>),
}

impl<'a, T: Float> Flat<'a, T> {
    pub fn of(array: &'a PyReadonlyArrayDyn<'_, T>) -> Flat<'a, T> {
        // `as_slice` also accepts Fortran order, which is not C order.
        match array.as_slice() {
            Ok(s) if array.is_c_contiguous() => Flat::Contiguous(s),
            _ => Flat::Strided(array.as_array()),
        }
    }

    /// Runs `f` on the elements grouped as items `I` (`[T; 3]` or
    /// `[[T; 3]; 3]`).
    pub fn with_items<I: Item<T>, R>(self, f: impl FnOnce(&[I]) -> R) -> R {
        match self {
            Flat::Contiguous(s) => f(I::cast(s)),
            Flat::Strided(view) => {
                let owned: Vec<T> = view.iter().copied().collect();
                f(I::cast(&owned))
            }
        }
    }
}

/// An array of `LEN` floats with no padding: a group of trailing
/// dimensions.
pub trait Item<T>: Copy + Sized {
    const LEN: usize;

    /// `s` grouped into items (a trailing partial item is dropped; shapes
    /// are checked before, so there is none).
    fn cast(s: &[T]) -> &[Self] {
        let n = s.len() / Self::LEN;
        // SAFETY: `Self` is `[T; 3]` or `[[T; 3]; 3]`: the layout of LEN
        // consecutive `T` with `T`'s alignment, and `n * LEN <= s.len()`.
        unsafe { core::slice::from_raw_parts(s.as_ptr().cast::<Self>(), n) }
    }

    /// As [`Item::cast`], mutably.
    fn cast_mut(s: &mut [T]) -> &mut [Self] {
        let n = s.len() / Self::LEN;
        // SAFETY: as in `cast`; the borrow of `s` is moved into the result.
        unsafe { core::slice::from_raw_parts_mut(s.as_mut_ptr().cast::<Self>(), n) }
    }
}

impl<T: Float> Item<T> for [T; 3] {
    const LEN: usize = 3;
}

impl<T: Float> Item<T> for [[T; 3]; 3] {
    const LEN: usize = 9;
}

/// A new zero-filled C-order array (NumPy's calloc: pages are zeroed when
/// first written, so this costs nothing the work does not pay anyway).
pub fn zeros<'py, T: numpy::Element>(
    py: Python<'py>,
    shape: &[usize],
) -> Bound<'py, PyArrayDyn<T>> {
    PyArrayDyn::<T>::zeros(py, IxDyn(shape), false)
}

/// The elements of an array made by [`zeros`], writable.
///
/// # Safety
/// No other reference to the array's data may exist while the slice
/// lives: call it once per array, right after [`zeros`], before the array
/// reaches Python.
#[allow(clippy::mut_from_ref)] // as numpy's own `as_slice_mut`
pub unsafe fn fresh_slice<'a, T: numpy::Element>(
    array: &'a Bound<'_, PyArrayDyn<T>>,
) -> PyResult<&'a mut [T]> {
    // SAFETY: the caller holds the only reference (see above).
    unsafe { array.as_slice_mut() }
        .map_err(|e| PyValueError::new_err(format!("internal: output array: {e}")))
}
