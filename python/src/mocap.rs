//! Bindings of the mocap crate: segment frames from marker arrays, and every point of a C3D file.

use crate::arrays::{Flat, batch_shape, fresh_slice, py_tuple, readonly, zeros};
use nalgebra::Vector3;
use numpy::PyUntypedArrayMethods;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;
use rotseq_mocap::markers::{self, MarkerError};
use rotseq_mocap::{Construction, SegmentError, segment_frame};
use std::path::PathBuf;

/// A refused frame of [`frames`]: its index and why.
struct Refusal {
    index: usize,
    error: SegmentError,
}

/// The segment frame of each row of four marker arrays (n rows of x, y, z
/// each), row-major 3x3 into `out`: a row where any coordinate of any of
/// the four markers is NaN (a missing marker) is a matrix of NaN; the
/// first row the geometry refuses is the error.
fn frames(markers: [&[[f64; 3]]; 4], out: &mut [[[f64; 3]; 3]]) -> Result<(), Refusal> {
    for (index, o) in out.iter_mut().enumerate() {
        let row = markers.map(|m| Vector3::from(m[index]));
        if row.iter().any(|v| v.iter().any(|x| x.is_nan())) {
            *o = [[f64::NAN; 3]; 3];
            continue;
        }
        let r = segment_frame(Construction::AxisPoints, &row)
            .map_err(|error| Refusal { index, error })?;
        *o = core::array::from_fn(|i| core::array::from_fn(|j| r[(i, j)]));
    }
    Ok(())
}

/// segment_frames(origin, x, y, z)
/// --
///
/// Segment rotations (N, 3, 3), axes as columns in lab coordinates, from
/// four float64 marker arrays (N, 3): the origin and a point on each
/// positive axis (rotseq_mocap::segment_frame, AxisPoints). A frame with a
/// NaN coordinate in any marker is a NaN matrix.
#[pyfunction]
pub fn segment_frames<'py>(
    py: Python<'py>,
    origin: &Bound<'py, PyAny>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    z: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let names = ["origin", "x", "y", "z"];
    let arrays = [origin, x, y, z]
        .iter()
        .map(|a| readonly::<f64>(a))
        .collect::<PyResult<Vec<_>>>()?;
    for (a, name) in arrays.iter().zip(names) {
        let batch = batch_shape(a.shape(), &[3], name)?;
        if batch.len() != 1 {
            return Err(PyValueError::new_err(format!(
                "{name}: expected shape (N, 3), one marker position per frame, got {}",
                py_tuple(a.shape())
            )));
        }
    }
    let n = arrays[0].shape()[0];
    for (a, name) in arrays.iter().zip(names).skip(1) {
        if a.shape()[0] != n {
            return Err(PyValueError::new_err(format!(
                "origin and {name} differ in length: {} and {} frames; give one position per frame for each marker",
                n,
                a.shape()[0]
            )));
        }
    }
    let out = zeros::<f64>(py, &[n, 3, 3]);
    // SAFETY: `out` was just made; nothing else refers to it.
    let slice = unsafe { fresh_slice(&out)? };
    let owned: Vec<Vec<f64>> = arrays
        .iter()
        .map(|a| match Flat::of(a) {
            Flat::Contiguous(s) => s.to_vec(),
            Flat::Strided(v) => v.iter().copied().collect(),
        })
        .collect();
    let result = py.detach(|| {
        let m: [&[[f64; 3]]; 4] =
            core::array::from_fn(|k| crate::arrays::Item::cast(owned[k].as_slice()));
        frames(m, crate::arrays::Item::cast_mut(slice))
    });
    result.map_err(|r| {
        PyValueError::new_err(format!(
            "segment_frames: frame {}: {} (markers: 0 origin, 1 x, 2 y, 3 z)",
            r.index, r.error
        ))
    })?;
    Ok(out.into_any())
}

type C3dContents<'py> = (Vec<String>, Bound<'py, PyAny>, f64, i64);

/// read_c3d(path)
/// --
///
/// Every point of a C3D file through rotseq-mocap's bounded reader (the
/// one the CLI uses): (labels, points (frames, markers, 3) float64 with
/// NaN where a point is missing, frame rate in Hz, first frame number;
/// 1 for a file of no frames, the C3D default).
#[pyfunction]
pub fn read_c3d<'py>(py: Python<'py>, path: PathBuf) -> PyResult<C3dContents<'py>> {
    let all = py
        .detach(|| markers::read_all(&path))
        .map_err(|e| match &e {
            MarkerError::Io { error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
                PyFileNotFoundError::new_err(e.to_string())
            }
            MarkerError::Io { .. } => PyOSError::new_err(e.to_string()),
            _ => PyValueError::new_err(e.to_string()),
        })?;
    let t = all.trial;
    let (frames, count) = (t.frames.len(), t.labels.len());
    let out = zeros::<f64>(py, &[frames, count, 3]);
    // SAFETY: `out` was just made; nothing else refers to it.
    let slice = unsafe { fresh_slice(&out)? };
    for (m, track) in t.points.iter().enumerate() {
        for (f, p) in track.iter().enumerate() {
            let at = 3 * (f * count + m);
            let xyz = p.map_or([f64::NAN; 3], |p| [p.x, p.y, p.z]);
            slice[at..at + 3].copy_from_slice(&xyz);
        }
    }
    let first_frame = t.frames.first().copied().unwrap_or(1);
    Ok((t.labels, out.into_any(), all.rate, first_frame))
}
