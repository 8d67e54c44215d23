//! Bindings of the mocap crate: segment frames from marker arrays (four or three markers, strict or lenient), and every point of a C3D file.

use crate::arrays::{Flat, batch_shape, fresh_slice, py_tuple, readonly, zeros};
use nalgebra::Vector3;
use numpy::PyUntypedArrayMethods;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;
use rotseq_mocap::markers::{self, MarkerError};
use rotseq_mocap::request::{ArgNames, parse_segment};
use rotseq_mocap::trial::Side;
use rotseq_mocap::{Construction, SegmentError, segment_frame};
use std::path::PathBuf;

/// A refused frame of [`frames`]: its index and why.
struct Refusal {
    index: usize,
    error: SegmentError,
}

/// The segment frame of each row of the marker arrays (n rows of x, y, z
/// each; four for `AxisPoints`, three for `ThreePoints`), row-major 3x3
/// into `out`: a row where any coordinate of any marker is NaN (a missing
/// marker) is a matrix of NaN; a row the geometry refuses is a matrix of
/// NaN and a [`Refusal`], or with `strict` the error.
fn frames(
    construction: Construction,
    markers: &[&[[f64; 3]]],
    out: &mut [[[f64; 3]; 3]],
    strict: bool,
) -> Result<Vec<Refusal>, Refusal> {
    let mut refused = Vec::new();
    let mut row = Vec::with_capacity(markers.len());
    for (index, o) in out.iter_mut().enumerate() {
        row.clear();
        row.extend(markers.iter().map(|m| Vector3::from(m[index])));
        *o = [[f64::NAN; 3]; 3];
        if row.iter().any(|v| v.iter().any(|x| x.is_nan())) {
            continue;
        }
        match segment_frame(construction, &row) {
            Ok(r) => *o = core::array::from_fn(|i| core::array::from_fn(|j| r[(i, j)])),
            Err(error) if strict => return Err(Refusal { index, error }),
            Err(error) => refused.push(Refusal { index, error }),
        }
    }
    Ok(refused)
}

/// How segment_frames' keywords are spelled in a parse error.
const SEGMENT_NAMES: ArgNames = ArgNames {
    distal: "markers",
    distal_axes: "axes",
    ..ArgNames::RUST
};

/// What [`segment_frames`] returns: the rotations, and the refused frames
/// (index, reason) when not strict.
type SegmentFrames<'py> = (Bound<'py, PyAny>, Vec<(usize, String)>);

/// segment_frames(markers, axes, strict)
/// --
///
/// Segment rotations (N, 3, 3), axes as columns in lab coordinates, from
/// float64 marker arrays (N, 3) (rotseq_mocap::segment_frame): four (the
/// origin and a point on each positive axis) without `axes`, three (O, A,
/// P) with `axes` `"AXIS,PLANE"` as the CLI's --proximal-axes. A frame
/// with a NaN coordinate in any marker is a NaN matrix; a frame the
/// geometry refuses is an error when `strict`, else a NaN matrix listed in
/// the second element (index, reason).
#[pyfunction]
#[pyo3(signature = (markers, axes, strict))]
pub fn segment_frames<'py>(
    py: Python<'py>,
    markers: Vec<Bound<'py, PyAny>>,
    axes: Option<&str>,
    strict: bool,
) -> PyResult<SegmentFrames<'py>> {
    let names: &[&str] = if markers.len() == 3 {
        &["origin", "a", "p"]
    } else {
        &["origin", "x", "y", "z"]
    };
    // The CLI's parser decides the construction and words the errors.
    let placeholder = ["O", "A", "P", "Q"][..markers.len().min(4)].join(",");
    let construction = parse_segment(Side::Distal, &placeholder, axes)
        .map_err(|e| match (markers.len(), axes) {
            (4, Some(_)) => PyValueError::new_err(
                "axes is for three markers (origin, a, p); four markers (origin, x, y, z) need none",
            ),
            (3, None) => PyValueError::new_err(
                "three markers (origin, a, p): say which axis a lies on and which plane p lies in with axes=\"AXIS,PLANE\", e.g. \"z,x\"",
            ),
            (3 | 4, _) => PyValueError::new_err(e.message(&SEGMENT_NAMES)),
            (n, _) => PyValueError::new_err(format!(
                "segment_frames takes four markers (origin, x, y, z) or three (origin, a, p with axes=); got {n}"
            )),
        })?
        .construction;
    let arrays = markers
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
        let m: Vec<&[[f64; 3]]> = owned
            .iter()
            .map(|o| crate::arrays::Item::cast(o.as_slice()))
            .collect();
        frames(
            construction,
            &m,
            crate::arrays::Item::cast_mut(slice),
            strict,
        )
    });
    let markers_named = names
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{i} {n}"))
        .collect::<Vec<_>>()
        .join(", ");
    let refused = result.map_err(|r| {
        PyValueError::new_err(format!(
            "segment_frames: frame {}: {} (markers: {markers_named}; strict=False gives NaN for such frames)",
            r.index, r.error
        ))
    })?;
    let refused = refused
        .into_iter()
        .map(|r| (r.index, r.error.to_string()))
        .collect();
    Ok((out.into_any(), refused))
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
