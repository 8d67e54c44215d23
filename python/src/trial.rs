//! Bindings of the trial pipeline: a whole trial file read into arrays, one joint's angles through `rotseq_mocap::pipeline::run`, and the presets.
//!
//! The Python classes `Trial` and `JointAngles` (rotseq/_trial.py) hold
//! NumPy arrays; these functions convert between those arrays and
//! rotseq-mocap's `Trial` and `JointResult` and do nothing else, so every
//! number (segment frames, T_c, signs, missing and refused rows,
//! continuity, velocity) is the pipeline's, the one `rotseq joint-angles`
//! runs.

use nalgebra::Vector3;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray3, PyUntypedArrayMethods};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;
use rotseq_mocap::markers::{self, FileKind, MarkerError, Trial};
use rotseq_mocap::model;
use rotseq_mocap::pipeline::{JointError, run};
use rotseq_mocap::presets::Preset;
use rotseq_mocap::request::{ArgNames, Convention, JointRequest, Proximal, parse_segment};
use rotseq_mocap::trial::Side;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};

/// How the Python keywords are spelled in the pipeline's messages.
const PY_NAMES: ArgNames = ArgNames {
    proximal: "proximal",
    proximal_axes: "proximal_axes",
    distal: "distal",
    distal_axes: "distal_axes",
    strict: "strict=True",
    velocity: "velocity=True",
    rate: "read_trial(..., rate=HZ)",
};

/// The longest header line read to find a CSV's or a TRC's labels (the
/// readers' own limit).
const HEADER_BYTES: u64 = markers::MAX_LINE_BYTES;

/// A reader's error as the Python exception of its kind.
fn marker_error(e: MarkerError) -> PyErr {
    match &e {
        MarkerError::Io { error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        MarkerError::Io { .. } => PyOSError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// The first `count` lines of `path`, each at most [`HEADER_BYTES`] long
/// (fewer lines if the file has fewer).
fn header_lines(path: &Path, count: usize) -> Result<Vec<String>, MarkerError> {
    let io_err = |error| MarkerError::Io {
        path: path.to_path_buf(),
        error,
    };
    let mut r = BufReader::new(File::open(path).map_err(io_err)?);
    let mut lines = Vec::new();
    for _ in 0..count {
        let mut buf = Vec::new();
        let n = (&mut r)
            .take(HEADER_BYTES)
            .read_until(b'\n', &mut buf)
            .map_err(io_err)?;
        if n == 0 {
            break;
        }
        let s = String::from_utf8_lossy(&buf);
        lines.push(s.trim_end_matches(['\n', '\r']).to_string());
    }
    Ok(lines)
}

/// A CSV's header line: its first line that is neither blank nor a `#`
/// comment (the lines the CSV reader skips), each line read at most
/// [`HEADER_BYTES`] long; empty if there is none.
fn csv_header(path: &Path) -> Result<String, MarkerError> {
    let io_err = |error| MarkerError::Io {
        path: path.to_path_buf(),
        error,
    };
    let mut r = BufReader::new(File::open(path).map_err(io_err)?);
    let mut buf = Vec::new();
    loop {
        buf.clear();
        let n = (&mut r)
            .take(HEADER_BYTES)
            .read_until(b'\n', &mut buf)
            .map_err(io_err)?;
        if n == 0 {
            return Ok(String::new());
        }
        let line = String::from_utf8_lossy(&buf);
        let line = line.trim_end_matches(['\n', '\r']);
        if !line.starts_with('#') && !line.trim().is_empty() {
            return Ok(line.to_string());
        }
        if buf.last() != Some(&b'\n') && n as u64 == HEADER_BYTES {
            // A line longer than the limit: the reader refuses the file.
            return Ok(String::new());
        }
    }
}

/// A CSV header's marker labels: each `LABEL` with `LABEL_x`, `LABEL_y` and
/// `LABEL_z` columns (axis letter in either case, label compared ignoring
/// ASCII case, as the CSV reader matches them), in order of first column.
/// Only the names: the reader itself then reads them and refuses what it
/// refuses (duplicates, bad cells).
fn csv_labels(header: &str) -> Vec<String> {
    let header = header.strip_prefix('\u{feff}').unwrap_or(header);
    let mut labels: Vec<(String, [bool; 3])> = Vec::new();
    for cell in header.split(',') {
        let cell = cell.trim().trim_matches('"');
        let Some(n) = cell.len().checked_sub(2) else {
            continue;
        };
        let (Some(l), Some(a)) = (cell.get(..n), cell.get(n..)) else {
            continue;
        };
        let axis = match a {
            "_x" | "_X" => 0,
            "_y" | "_Y" => 1,
            "_z" | "_Z" => 2,
            _ => continue,
        };
        let l = l.trim();
        match labels.iter_mut().find(|(k, _)| k.eq_ignore_ascii_case(l)) {
            Some((_, seen)) => seen[axis] = true,
            None => {
                let mut seen = [false; 3];
                seen[axis] = true;
                labels.push((l.to_string(), seen));
            }
        }
    }
    labels
        .into_iter()
        .filter(|(_, seen)| seen.iter().all(|s| *s))
        .map(|(l, _)| l)
        .collect()
}

/// A TRC header's labels (the non-empty cells of line 4 after `Frame#` and
/// `Time`) and its `DataRate` (line 3's first cell), as the TRC reader
/// reads them.
fn trc_labels(lines: &[String]) -> (Vec<String>, Option<f64>) {
    let rate = lines
        .get(2)
        .and_then(|l| l.split('\t').next())
        .and_then(|c| c.trim().parse::<f64>().ok())
        .filter(|r| r.is_finite() && *r > 0.0);
    let labels = lines
        .get(3)
        .map(|l| {
            l.split('\t')
                .skip(2)
                .map(str::trim)
                .filter(|c| !c.is_empty())
                .map(String::from)
                .collect()
        })
        .unwrap_or_default();
    (labels, rate)
}

/// Every marker of a C3D, CSV or TRC file and its rate: the C3D through
/// `read_all`, a CSV or TRC through `load` with every label of its header.
fn read_whole(path: &Path, rate: Option<f64>) -> Result<(Trial, Option<f64>), MarkerError> {
    let mut prefix = Vec::new();
    File::open(path)
        .and_then(|f| f.take(512).read_to_end(&mut prefix))
        .map_err(|error| MarkerError::Io {
            path: path.to_path_buf(),
            error,
        })?;
    match markers::detect(path, &prefix)? {
        FileKind::C3d => {
            let all = markers::read_all(path)?;
            Ok((all.trial, (all.rate > 0.0).then_some(all.rate)))
        }
        FileKind::Csv => {
            let header = csv_header(path)?;
            let labels = csv_labels(&header);
            Ok((markers::load(path, &labels, rate)?, rate))
        }
        FileKind::Trc => {
            let (labels, header_rate) = trc_labels(&header_lines(path, 4)?);
            Ok((markers::load(path, &labels, rate)?, header_rate))
        }
    }
}

/// The contents of [`read_trial`]: labels, points (frames, markers, 3),
/// frame numbers, times (NaN where unknown), rate.
type TrialArrays<'py> = (
    Vec<String>,
    Bound<'py, PyAny>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray1<f64>>,
    Option<f64>,
);

/// read_trial(path, rate)
/// --
///
/// Every marker of a C3D, CSV or TRC file through rotseq-mocap's bounded
/// readers (the CLI's): (labels, points (frames, markers, 3) float64 with
/// NaN where missing, frame numbers int64, times float64 (NaN where
/// unknown), rate in Hz or None).
#[pyfunction]
#[pyo3(signature = (path, rate = None))]
pub fn read_trial<'py>(
    py: Python<'py>,
    path: PathBuf,
    rate: Option<f64>,
) -> PyResult<TrialArrays<'py>> {
    if let Some(r) = rate
        && !(r.is_finite() && r > 0.0)
    {
        return Err(PyValueError::new_err(format!(
            "rate={r}: the rate must be finite and positive (Hz)"
        )));
    }
    let (t, rate) = py
        .detach(|| read_whole(&path, rate))
        .map_err(marker_error)?;
    let (frames, count) = (t.frames.len(), t.labels.len());
    let mut points = vec![f64::NAN; frames * count * 3];
    for (m, track) in t.points.iter().enumerate() {
        for (f, p) in track.iter().enumerate() {
            if let Some(p) = p {
                let at = 3 * (f * count + m);
                points[at..at + 3].copy_from_slice(&[p.x, p.y, p.z]);
            }
        }
    }
    let points = PyArray1::from_vec(py, points).reshape([frames, count, 3])?;
    let times: Vec<f64> = t.times.iter().map(|t| t.unwrap_or(f64::NAN)).collect();
    Ok((
        t.labels,
        points.into_any(),
        PyArray1::from_vec(py, t.frames),
        PyArray1::from_vec(py, times),
        rate,
    ))
}

/// The request the keywords describe, with the errors worded for Python.
fn request(
    preset: Option<&str>,
    sequence: Option<&str>,
    proximal: &str,
    proximal_axes: Option<&str>,
    distal: &str,
    distal_axes: Option<&str>,
) -> PyResult<JointRequest> {
    let convention = match (preset, sequence) {
        (Some(_), Some(_)) => {
            return Err(PyValueError::new_err(
                "give preset or sequence, not both: a preset fixes the sequence",
            ));
        }
        _ => Convention::parse(preset, sequence).map_err(|e| match e {
            rotseq_mocap::request::ConventionError::Neither => {
                PyValueError::new_err("give a preset (rotseq.presets()) or a sequence")
            }
            e => PyValueError::new_err(e.to_string()),
        })?,
    };
    let spec = |e: rotseq_mocap::request::SpecError| PyValueError::new_err(e.message(&PY_NAMES));
    let proximal = Proximal::parse(proximal, proximal_axes).map_err(spec)?;
    let distal = parse_segment(Side::Distal, distal, distal_axes).map_err(spec)?;
    Ok(JointRequest::new(convention, proximal, distal))
}

/// request_markers(proximal, proximal_axes, distal, distal_axes)
/// --
///
/// The markers a joint needs read (proximal, then distal), after the
/// strings are parsed as the CLI parses them.
#[pyfunction]
#[pyo3(signature = (proximal, proximal_axes, distal, distal_axes))]
pub fn request_markers(
    proximal: &str,
    proximal_axes: Option<&str>,
    distal: &str,
    distal_axes: Option<&str>,
) -> PyResult<Vec<String>> {
    // The sequence does not matter here; any valid one lets the sides parse.
    Ok(request(
        None,
        Some("XYZ"),
        proximal,
        proximal_axes,
        distal,
        distal_axes,
    )?
    .markers())
}

/// A refused row: its index, its segment (`proximal`/`distal`), why.
type RefusedRow = (usize, String, String);

/// What [`run_joint`] returns: names, sequence, angles (n, 3), locked,
/// missing, lock labels, velocity (n, 6) or None, refused rows, summary
/// lines.
type JointArrays<'py> = (
    Vec<String>,
    &'static str,
    Bound<'py, PyAny>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
    Vec<String>,
    Option<Bound<'py, PyAny>>,
    Vec<RefusedRow>,
    Vec<String>,
);

/// The rotseq-mocap trial the arrays of a Python `Trial` hold (`labels[m]`
/// names `points[:, m]`; a point with a NaN coordinate is missing, a NaN
/// time unknown), after checking their shapes agree.
fn trial_from_arrays(
    labels: Vec<String>,
    points: &PyReadonlyArray3<'_, f64>,
    frames: &PyReadonlyArray1<'_, i64>,
    times: &PyReadonlyArray1<'_, f64>,
) -> PyResult<Trial> {
    let shape = points.shape();
    let (n, k) = (shape[0], shape[1]);
    if shape[2] != 3 || k != labels.len() || frames.len() != n || times.len() != n {
        return Err(PyValueError::new_err(format!(
            "a trial of {n} frames and {} labels needs points ({n}, {}, 3), {n} frames and {n} times; got points {:?}, {} frames, {} times",
            labels.len(),
            labels.len(),
            shape,
            frames.len(),
            times.len()
        )));
    }
    let p = points.as_array();
    Ok(Trial {
        labels,
        frames: frames.as_array().to_vec(),
        times: times
            .as_array()
            .iter()
            .map(|t| (!t.is_nan()).then_some(*t))
            .collect(),
        points: (0..k)
            .map(|m| {
                (0..n)
                    .map(|f| {
                        let v = Vector3::new(p[[f, m, 0]], p[[f, m, 1]], p[[f, m, 2]]);
                        (!v.iter().any(|x| x.is_nan())).then_some(v)
                    })
                    .collect()
            })
            .collect(),
    })
}

/// run_joint(labels, points, frames, times, preset, sequence, proximal, proximal_axes, distal, distal_axes, degrees, continuous, velocity, strict)
/// --
///
/// One joint over a trial given as arrays (`labels[m]` names
/// `points[:, m]`; NaN a missing point or an unknown time), through
/// rotseq_mocap::pipeline::run: (angle names, sequence, angles (n, 3) NaN where
/// missing, locked (n,), missing (n,), lock labels, velocity (n, 6) or
/// None, refused rows (row, segment, reason), summary lines).
#[pyfunction]
#[pyo3(signature = (labels, points, frames, times, preset, sequence, proximal, proximal_axes, distal, distal_axes, degrees, continuous, velocity, strict))]
#[allow(clippy::too_many_arguments)]
pub fn run_joint<'py>(
    py: Python<'py>,
    labels: Vec<String>,
    points: PyReadonlyArray3<'py, f64>,
    frames: PyReadonlyArray1<'py, i64>,
    times: PyReadonlyArray1<'py, f64>,
    preset: Option<&str>,
    sequence: Option<&str>,
    proximal: &str,
    proximal_axes: Option<&str>,
    distal: &str,
    distal_axes: Option<&str>,
    degrees: bool,
    continuous: bool,
    velocity: bool,
    strict: bool,
) -> PyResult<JointArrays<'py>> {
    let mut req = request(
        preset,
        sequence,
        proximal,
        proximal_axes,
        distal,
        distal_axes,
    )?;
    req.degrees = degrees;
    req.continuous = continuous;
    req.velocity = velocity;
    req.strict = strict;
    let trial = trial_from_arrays(labels, &points, &frames, &times)?;
    let result = py
        .detach(|| run(&trial, &req))
        .map_err(|e: JointError| PyValueError::new_err(e.message(&PY_NAMES)))?;
    let rows = result.len();
    let mut angles = Vec::with_capacity(rows * 3);
    for r in 0..rows {
        // + 0.0: no -0, as the CSV writes it.
        angles.extend(
            result
                .angles(r)
                .map_or([f64::NAN; 3], |a| a.map(|x| x + 0.0)),
        );
    }
    let angles = PyArray1::from_vec(py, angles).reshape([rows, 3])?;
    let locked: Vec<bool> = (0..rows).map(|r| result.is_locked(r)).collect();
    let missing: Vec<bool> = result.decompositions.iter().map(Option::is_none).collect();
    let locks: Vec<String> = (0..rows).map(|r| result.lock_label(r)).collect();
    let w = if result.velocity.is_some() {
        let mut w = Vec::with_capacity(rows * 6);
        for r in 0..rows {
            w.extend(
                result
                    .velocity(r)
                    .map_or([f64::NAN; 6], |v| v.map(|x| x + 0.0)),
            );
        }
        Some(PyArray1::from_vec(py, w).reshape([rows, 6])?.into_any())
    } else {
        None
    };
    let refused = result
        .refused
        .iter()
        .map(|r| (r.row, r.side.to_string(), r.error.to_string()))
        .collect();
    Ok((
        result.convention.names.to_vec(),
        result.convention.kind.name(),
        angles.into_any(),
        PyArray1::from_vec(py, locked),
        PyArray1::from_vec(py, missing),
        locks,
        w,
        refused,
        result.summary(),
    ))
}

/// A preset's fields, as [`presets`] gives them.
type PresetRow = (
    &'static str,
    &'static str,
    Vec<&'static str>,
    Vec<f64>,
    &'static str,
    &'static str,
    &'static str,
);

/// presets()
/// --
///
/// Every preset of rotseq_mocap's `Preset::ALL`: (name, sequence, angle
/// names, signs, joint, reference, gimbal lock).
#[pyfunction]
pub fn presets() -> Vec<PresetRow> {
    Preset::ALL
        .iter()
        .map(|p| {
            (
                p.name,
                p.kind.name(),
                p.angle_names.to_vec(),
                p.signs.to_vec(),
                p.joint,
                p.reference,
                p.gimbal_lock,
            )
        })
        .collect()
}

/// closest_labels(label, labels)
/// --
///
/// The labels closest to `label`, best first (rotseq_mocap's suggestion).
#[pyfunction]
pub fn closest_labels(label: &str, labels: Vec<String>) -> Vec<String> {
    markers::closest_labels(label, labels.iter().map(String::as_str))
}

/// The outputs of [`model::run`] as (name, x/y/z per frame (frames, 3),
/// NaN where the frame has none), in the model's order.
type ModelArrays<'py> = Vec<(String, Bound<'py, PyAny>)>;

fn model_arrays<'py>(py: Python<'py>, result: &model::ModelResult) -> PyResult<ModelArrays<'py>> {
    let mut outputs = Vec::new();
    for name in result.names() {
        let table = result.table(name).unwrap_or_default();
        let rows = table.len();
        // + 0.0: no -0, as the CSV writes it.
        let flat: Vec<f64> = table.iter().flat_map(|r| r.map(|x| x + 0.0)).collect();
        let a = PyArray1::from_vec(py, flat).reshape([rows, 3])?;
        outputs.push((name.to_string(), a.into_any()));
    }
    Ok(outputs)
}

/// plug_in_gait_file(path, degrees, continuous)
/// --
///
/// Plug-in Gait's angle outputs over a file read as `rotseq joint-angles
/// --model plug-in-gait` reads it (`rotseq_mocap::model::read_trial`):
/// [(name, angles (frames, 3))] for the outputs whose markers it has.
#[pyfunction]
pub fn plug_in_gait_file<'py>(
    py: Python<'py>,
    path: PathBuf,
    degrees: bool,
    continuous: bool,
) -> PyResult<ModelArrays<'py>> {
    let result = py
        .detach(|| model::read_trial(&path, None).map(|t| model::run(&t, degrees, continuous)))
        .map_err(marker_error)?;
    model_arrays(py, &result)
}

/// plug_in_gait_arrays(labels, points, frames, times, degrees, continuous)
/// --
///
/// Plug-in Gait's angle outputs over a trial given as arrays (as
/// `run_joint` takes them): as `plug_in_gait_file` returns them.
#[pyfunction]
pub fn plug_in_gait_arrays<'py>(
    py: Python<'py>,
    labels: Vec<String>,
    points: PyReadonlyArray3<'py, f64>,
    frames: PyReadonlyArray1<'py, i64>,
    times: PyReadonlyArray1<'py, f64>,
    degrees: bool,
    continuous: bool,
) -> PyResult<ModelArrays<'py>> {
    let trial = trial_from_arrays(labels, &points, &frames, &times)?;
    let result = py.detach(|| model::run(&trial, degrees, continuous));
    model_arrays(py, &result)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_labels() {
        assert_eq!(
            csv_labels("frame,time,A_x,A_y,A_z,b_X,B_y,b_z,C_x,C_y"),
            ["A", "b"]
        );
        let lines: Vec<String> = [
            "PathFileType\t4\t(X/Y/Z)\tt.trc",
            "DataRate\tCameraRate",
            "120\t120\t3",
            "Frame#\tTime\tM1\t\t\tM2\t\t",
        ]
        .map(String::from)
        .to_vec();
        assert_eq!(
            trc_labels(&lines),
            (vec!["M1".into(), "M2".into()], Some(120.0))
        );
    }
}
