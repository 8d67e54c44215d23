//! `rotseq._rotseq`, the native module of the Python package: NumPy
//! arrays of any batch shape in and out, the GIL released while the work
//! runs. The Python layer (`rotseq/__init__.py`) adds defaults, dtype
//! conversion, SciPy's string conventions and the result type.
//!
//! Layout: `arrays` (NumPy in and out), `pipeline` (the work on slices,
//! no Python), this file (one `#[pyfunction]` per entry point), `mocap`
//! (bindings of the mocap crate: `segment_frames`, `read_c3d`).

mod arrays;
mod continuous;
mod mocap;
mod pipeline;
mod trial;

use arrays::{Dtype, Flat, batch_shape, dtype, fresh_slice, position, readonly, zeros};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pipeline::{Float, Matrix, Outputs, Refused, Segment, Strategy, TrialOptions};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rotseq::{Form, FormulaFormat, SequenceKind};

pyo3::create_exception!(
    rotseq,
    RotationError,
    PyValueError,
    "A matrix is not a rotation: a NaN or infinite entry, a reflection, or rows orthonormal only beyond the tolerance. A ValueError; the message names the matrix by its index in the batch."
);

fn parse_sequence(seq: &str) -> PyResult<SequenceKind> {
    seq.parse()
        .map_err(|e: rotseq::ParseSequenceError| PyValueError::new_err(e.to_string()))
}

fn parse_form(form: &str) -> PyResult<Form> {
    form.parse()
        .map_err(|e: rotseq::ParseFormError| PyValueError::new_err(e.to_string()))
}

/// The error for a refused matrix: `matrix (3, 1): not a rotation: ...`.
fn refused(name: &str, r: Refused, batch: &[usize]) -> PyErr {
    let why = r
        .error
        .to_string()
        .replace("rotseq::nearest_rotation", "rotseq.nearest_rotation");
    RotationError::new_err(format!("{name}{}: {why}", position(r.index, batch)))
}

type Decomposed<'py> = (Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>);

/// Decomposes `input` (already converted to matrices) into fresh arrays of
/// batch shape `batch`; `tolerance` None skips the check.
#[allow(clippy::too_many_arguments)]
fn decompose_into<'py, T: Float>(
    py: Python<'py>,
    input: Flat<'_, T>,
    batch: &[usize],
    kind: SequenceKind,
    form: Form,
    tolerance: Option<T>,
    degrees: bool,
    strategy: Strategy,
    trial: Option<TrialOptions<'_>>,
) -> PyResult<Decomposed<'py>> {
    let mut angle_shape = batch.to_vec();
    angle_shape.push(3);
    let angles = zeros::<T>(py, &angle_shape);
    let locked = zeros::<bool>(py, batch);
    let distance = zeros::<T>(py, batch);
    // SAFETY: the three arrays were just made; nothing else refers to them.
    let out = unsafe {
        Outputs {
            angles: fresh_slice(&angles)?,
            locked: fresh_slice(&locked)?,
            distance: fresh_slice(&distance)?,
        }
    };
    py.detach(move || {
        input.with_items(|ms: &[Matrix<T>]| match trial {
            None => pipeline::decompose(ms, kind, form, tolerance, degrees, strategy, out),
            Some(options) => {
                pipeline::decompose_trial(ms, kind, form, tolerance, degrees, options, out)
            }
        })
    })
    .map_err(|r| refused("matrix", r, batch))?;
    Ok((angles.into_any(), locked.into_any(), distance.into_any()))
}

fn decompose_typed<'py, T: Float>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    kind: SequenceKind,
    form: Form,
    degrees: bool,
    strategy: Strategy,
    continuous: bool,
) -> PyResult<Decomposed<'py>> {
    let array = readonly::<T>(m)?;
    let batch = batch_shape(array.shape(), &[3, 3], "m")?;
    let input = Flat::of(&array);
    // With `continuous`, a strategy other than auto runs the general trial
    // path (`make_continuous_frames`), which the fast one must equal: the
    // benchmark and the tests compare the two.
    if continuous && strategy == Strategy::Auto {
        return decompose_continuous(py, input, &batch, kind, form, degrees);
    }
    let trial = continuous.then(|| TrialOptions {
        missing: None,
        continuous: Some(stream_count(&batch)),
    });
    decompose_into(
        py,
        input,
        &batch,
        kind,
        form,
        Some(T::DEFAULT_TOLERANCE),
        degrees,
        strategy,
        trial,
    )
}

/// The checked decomposition of `input` made continuous along the first
/// axis of `batch` (see the `continuous` module).
fn decompose_continuous<'py, T: Float>(
    py: Python<'py>,
    input: Flat<'_, T>,
    batch: &[usize],
    kind: SequenceKind,
    form: Form,
    degrees: bool,
) -> PyResult<Decomposed<'py>> {
    let mut angle_shape = batch.to_vec();
    angle_shape.push(3);
    let angles = zeros::<T>(py, &angle_shape);
    let locked = zeros::<bool>(py, batch);
    let distance = zeros::<T>(py, batch);
    // SAFETY: the three arrays were just made; nothing else refers to them.
    let out = unsafe {
        Outputs {
            angles: fresh_slice(&angles)?,
            locked: fresh_slice(&locked)?,
            distance: fresh_slice(&distance)?,
        }
    };
    let inner = stream_count(batch);
    py.detach(move || {
        input.with_items(|ms: &[Matrix<T>]| {
            continuous::decompose(ms, kind, form, T::DEFAULT_TOLERANCE, degrees, inner, out)
        })
    })
    .map_err(|r| refused("matrix", r, batch))?;
    Ok((angles.into_any(), locked.into_any(), distance.into_any()))
}

/// The number of streams of a batch made continuous along its first axis:
/// the product of the trailing batch dimensions (1 for shapes () and (N,)).
fn stream_count(batch: &[usize]) -> usize {
    batch.iter().skip(1).product()
}

/// decompose(m, seq, form, degrees, strategy="auto", continuous=False)
/// --
///
/// Checked decomposition of float64 or float32 matrices of shape
/// (..., 3, 3): returns (angles (..., 3), locked (...), singularity
/// distance (...)). `strategy` is for the benchmark only: "auto",
/// "serial", "per-element" or "unchecked"; with `continuous`, any of the
/// last three runs the general trial path instead of the fast one.
/// `continuous`: continuity along the first axis, for each trailing index.
#[pyfunction]
#[pyo3(signature = (m, seq, form, degrees, strategy = "auto", continuous = false))]
fn decompose<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    seq: &str,
    form: &str,
    degrees: bool,
    strategy: &str,
    continuous: bool,
) -> PyResult<Decomposed<'py>> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    let strategy = Strategy::parse(strategy).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown strategy `{strategy}`: expected auto, serial, per-element or unchecked"
        ))
    })?;
    match dtype(m, "m")? {
        Dtype::F64 => decompose_typed::<f64>(py, m, kind, form, degrees, strategy, continuous),
        Dtype::F32 => decompose_typed::<f32>(py, m, kind, form, degrees, strategy, continuous),
    }
}

fn compose_typed<'py, T: Float>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    kind: SequenceKind,
    form: Form,
    degrees: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let array = readonly::<T>(angles)?;
    let batch = batch_shape(array.shape(), &[3], "angles")?;
    let mut shape = batch.clone();
    shape.extend([3, 3]);
    let out = zeros::<T>(py, &shape);
    // SAFETY: `out` was just made; nothing else refers to it.
    let slice = unsafe { fresh_slice(&out)? };
    let input = Flat::of(&array);
    py.detach(move || {
        input.with_items(|a: &[[T; 3]]| {
            pipeline::compose(a, kind, form, degrees, arrays::Item::cast_mut(slice))
        })
    });
    Ok(out.into_any())
}

/// compose(angles, seq, form, degrees)
/// --
///
/// The matrices (..., 3, 3) of float64 or float32 angle triples (..., 3).
#[pyfunction]
fn compose<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    seq: &str,
    form: &str,
    degrees: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    match dtype(angles, "angles")? {
        Dtype::F64 => compose_typed::<f64>(py, angles, kind, form, degrees),
        Dtype::F32 => compose_typed::<f32>(py, angles, kind, form, degrees),
    }
}

fn joint_typed<'py, T: Float>(
    py: Python<'py>,
    proximal: &Bound<'py, PyAny>,
    distal: &Bound<'py, PyAny>,
    kind: SequenceKind,
    form: Form,
    degrees: bool,
    continuous: bool,
) -> PyResult<Decomposed<'py>> {
    let p = readonly::<T>(proximal)?;
    let d = readonly::<T>(distal)?;
    let batch = batch_shape(p.shape(), &[3, 3], "proximal")?;
    batch_shape(d.shape(), &[3, 3], "distal")?;
    if p.shape() != d.shape() {
        return Err(PyValueError::new_err(format!(
            "proximal and distal differ in shape: {} and {}; give one distal rotation per proximal one",
            arrays::py_tuple(p.shape()),
            arrays::py_tuple(d.shape())
        )));
    }
    let (fp, fd) = (Flat::of(&p), Flat::of(&d));
    let (joint, missing) = py
        .detach(move || {
            fp.with_items(|ps: &[Matrix<T>]| {
                fd.with_items(|ds: &[Matrix<T>]| {
                    pipeline::joint_rotations(ps, ds, T::DEFAULT_TOLERANCE)
                })
            })
        })
        .map_err(|(which, r)| match which {
            Segment::Proximal => refused("proximal matrix", r, &batch),
            Segment::Distal => refused("distal matrix", r, &batch),
        })?;
    let flat: &[T] = joint.as_flattened().as_flattened();
    let trial = (continuous || missing.is_some()).then(|| TrialOptions {
        missing: missing.as_deref(),
        continuous: continuous.then(|| stream_count(&batch)),
    });
    decompose_into(
        py,
        Flat::Contiguous(flat),
        &batch,
        kind,
        form,
        None,
        degrees,
        Strategy::Auto,
        trial,
    )
}

/// joint_angles(proximal, distal, seq, form, degrees, continuous=False)
/// --
///
/// Decomposes T_c = R_dist^T R_prox frame by frame (both inputs checked).
/// A frame where either matrix is NaN in all nine entries is missing: NaN
/// angles and distance, not locked. `continuous`: along the first axis.
#[pyfunction]
#[pyo3(signature = (proximal, distal, seq, form, degrees, continuous = false))]
fn joint_angles<'py>(
    py: Python<'py>,
    proximal: &Bound<'py, PyAny>,
    distal: &Bound<'py, PyAny>,
    seq: &str,
    form: &str,
    degrees: bool,
    continuous: bool,
) -> PyResult<Decomposed<'py>> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    match (dtype(proximal, "proximal")?, dtype(distal, "distal")?) {
        (Dtype::F64, Dtype::F64) => {
            joint_typed::<f64>(py, proximal, distal, kind, form, degrees, continuous)
        }
        (Dtype::F32, Dtype::F32) => {
            joint_typed::<f32>(py, proximal, distal, kind, form, degrees, continuous)
        }
        _ => Err(PyValueError::new_err(
            "proximal and distal differ in dtype; give both as float64 or both as float32",
        )),
    }
}

fn nearest_typed<'py, T: Float>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let array = readonly::<T>(m)?;
    let batch = batch_shape(array.shape(), &[3, 3], "m")?;
    let out = zeros::<T>(py, array.shape());
    // SAFETY: `out` was just made; nothing else refers to it.
    let slice = unsafe { fresh_slice(&out)? };
    let input = Flat::of(&array);
    py.detach(move || {
        input.with_items(|ms: &[Matrix<T>]| {
            pipeline::nearest_rotations(ms, arrays::Item::cast_mut(slice))
        })
    })
    .map_err(|r| refused("matrix", r, &batch))?;
    Ok(out.into_any())
}

/// nearest_rotation(m)
/// --
///
/// The rotation nearest to each matrix (polar decomposition by SVD).
#[pyfunction]
fn nearest_rotation<'py>(py: Python<'py>, m: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    match dtype(m, "m")? {
        Dtype::F64 => nearest_typed::<f64>(py, m),
        Dtype::F32 => nearest_typed::<f32>(py, m),
    }
}

/// formula(seq, form, format)
/// --
///
/// The derived formulas of one sequence and form: "text", "latex"
/// (c(theta) shorthand), "latex-trig" (\cos\theta) or "markdown".
#[pyfunction]
fn formula(seq: &str, form: &str, format: &str) -> PyResult<&'static str> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    let format = match format.trim().to_ascii_lowercase().as_str() {
        "text" => FormulaFormat::Text,
        "latex" => FormulaFormat::LatexShorthand,
        "latex-trig" => FormulaFormat::LatexTrig,
        "markdown" => FormulaFormat::Markdown,
        _ => {
            return Err(PyValueError::new_err(format!(
                "unknown format `{format}`: expected text, latex, latex-trig or markdown"
            )));
        }
    };
    Ok(kind.formulas().get(form, format))
}

type Pair<'py> = (Bound<'py, PyAny>, Bound<'py, PyAny>);

/// The rate functions' inputs: float arrays of one dtype and one shape
/// (..., 3) (the Python layer broadcasts them), read as triples.
fn triples<'py, T: Float>(
    arrays: &[(&Bound<'py, PyAny>, &str)],
) -> PyResult<(Vec<PyReadonlyArrayDyn<'py, T>>, Vec<usize>)> {
    let read = arrays
        .iter()
        .map(|(a, _)| readonly::<T>(a))
        .collect::<PyResult<Vec<_>>>()?;
    let batch = batch_shape(read[0].shape(), &[3], arrays[0].1)?;
    for (a, (_, name)) in read.iter().zip(arrays).skip(1) {
        if a.shape() != read[0].shape() {
            return Err(PyValueError::new_err(format!(
                "{} and {name} differ in shape: {} and {}",
                arrays[0].1,
                arrays::py_tuple(read[0].shape()),
                arrays::py_tuple(a.shape())
            )));
        }
    }
    Ok((read, batch))
}

/// The same dtype for every array, or the error naming them.
fn common_dtype(arrays: &[(&Bound<'_, PyAny>, &str)]) -> PyResult<Dtype> {
    let first = dtype(arrays[0].0, arrays[0].1)?;
    for (a, name) in &arrays[1..] {
        if dtype(a, name)? != first {
            return Err(PyValueError::new_err(format!(
                "{} and {name} differ in dtype; give all as float64 or all as float32",
                arrays[0].1
            )));
        }
    }
    Ok(first)
}

/// The triples of every input flattened (C order, copied when strided).
fn owned<T: Float>(arrays: &[PyReadonlyArrayDyn<'_, T>]) -> Vec<Vec<T>> {
    arrays
        .iter()
        .map(|a| match Flat::of(a) {
            Flat::Contiguous(s) => s.to_vec(),
            Flat::Strided(v) => v.iter().copied().collect(),
        })
        .collect()
}

fn angles_of<T: Float>(x: &[T; 3], scale: T) -> rotseq::Angles<T> {
    rotseq::Angles::new(x[0] * scale, x[1] * scale, x[2] * scale)
}

/// Two (..., 3) outputs of one per-item function of `inputs` triples.
fn map_pair<'py, T: Float>(
    py: Python<'py>,
    inputs: &[(&Bound<'py, PyAny>, &str)],
    f: impl Fn(&[[T; 3]]) -> ([T; 3], [T; 3]) + Send + Sync,
) -> PyResult<Pair<'py>> {
    let (read, batch) = triples::<T>(inputs)?;
    let mut shape = batch.clone();
    shape.push(3);
    let (o1, o2) = (zeros::<T>(py, &shape), zeros::<T>(py, &shape));
    // SAFETY: both arrays were just made; nothing else refers to them.
    let (s1, s2) = unsafe { (fresh_slice(&o1)?, fresh_slice(&o2)?) };
    let data = owned(&read);
    py.detach(|| {
        let items: Vec<&[[T; 3]]> = data.iter().map(|d| arrays::Item::cast(d)).collect();
        let (s1, s2): (&mut [[T; 3]], &mut [[T; 3]]) =
            (arrays::Item::cast_mut(s1), arrays::Item::cast_mut(s2));
        let mut row = Vec::with_capacity(items.len());
        for (k, (a, b)) in s1.iter_mut().zip(s2.iter_mut()).enumerate() {
            row.clear();
            row.extend(items.iter().map(|it| it[k]));
            (*a, *b) = f(&row);
        }
    });
    Ok((o1.into_any(), o2.into_any()))
}

fn velocity_typed<'py, T: Float>(
    py: Python<'py>,
    inputs: &[(&Bound<'py, PyAny>, &str)],
    kind: SequenceKind,
    form: Form,
    degrees: bool,
) -> PyResult<Pair<'py>> {
    let (to_rad, back) = unit_scales::<T>(degrees);
    map_pair::<T>(py, inputs, |x| {
        let w = kind.angular_velocity(form, angles_of(&x[0], to_rad), angles_of(&x[1], to_rad));
        (w.moving.map(|v| v * back), w.fixed.map(|v| v * back))
    })
}

/// (to radians, back to the caller's unit): (1, 1) or (pi/180, 180/pi).
fn unit_scales<T: Float>(degrees: bool) -> (T, T) {
    if degrees {
        (T::RAD_PER_DEG, T::DEG_PER_RAD)
    } else {
        (T::ONE, T::ONE)
    }
}

/// angular_velocity(angles, rates, seq, form, degrees)
/// --
///
/// (omega_moving, omega_fixed), each (..., 3), of angles and angle rates
/// of one shape (..., 3) and dtype (float64 or float32).
#[pyfunction]
fn angular_velocity<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    rates: &Bound<'py, PyAny>,
    seq: &str,
    form: &str,
    degrees: bool,
) -> PyResult<Pair<'py>> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    let inputs = [(angles, "angles"), (rates, "rates")];
    match common_dtype(&inputs)? {
        Dtype::F64 => velocity_typed::<f64>(py, &inputs, kind, form, degrees),
        Dtype::F32 => velocity_typed::<f32>(py, &inputs, kind, form, degrees),
    }
}

fn acceleration_typed<'py, T: Float>(
    py: Python<'py>,
    inputs: &[(&Bound<'py, PyAny>, &str)],
    kind: SequenceKind,
    form: Form,
    degrees: bool,
) -> PyResult<Pair<'py>> {
    let (to_rad, back) = unit_scales::<T>(degrees);
    map_pair::<T>(py, inputs, |x| {
        let [a, r, dd] = [0, 1, 2].map(|i| angles_of(&x[i], to_rad));
        let w = kind.angular_acceleration(form, a, r, dd);
        (w.moving.map(|v| v * back), w.fixed.map(|v| v * back))
    })
}

/// angular_acceleration(angles, rates, accelerations, seq, form, degrees)
/// --
///
/// (alpha_moving, alpha_fixed), each (..., 3), of angles, their first and
/// second time derivatives, of one shape (..., 3) and dtype.
#[pyfunction]
fn angular_acceleration<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    rates: &Bound<'py, PyAny>,
    accelerations: &Bound<'py, PyAny>,
    seq: &str,
    form: &str,
    degrees: bool,
) -> PyResult<Pair<'py>> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    let inputs = [
        (angles, "angles"),
        (rates, "rates"),
        (accelerations, "accelerations"),
    ];
    match common_dtype(&inputs)? {
        Dtype::F64 => acceleration_typed::<f64>(py, &inputs, kind, form, degrees),
        Dtype::F32 => acceleration_typed::<f32>(py, &inputs, kind, form, degrees),
    }
}

fn angle_rates_typed<'py, T: Float>(
    py: Python<'py>,
    inputs: &[(&Bound<'py, PyAny>, &str)],
    kind: SequenceKind,
    form: Form,
    degrees: bool,
    fixed: bool,
) -> PyResult<Pair<'py>> {
    let (read, batch) = triples::<T>(inputs)?;
    let mut shape = batch.clone();
    shape.push(3);
    let rates = zeros::<T>(py, &shape);
    let singular = zeros::<bool>(py, &batch);
    // SAFETY: both arrays were just made; nothing else refers to them.
    let (r, s) = unsafe { (fresh_slice(&rates)?, fresh_slice(&singular)?) };
    let data = owned(&read);
    let (to_rad, back) = unit_scales::<T>(degrees);
    py.detach(|| {
        let a: &[[T; 3]] = arrays::Item::cast(&data[0]);
        let w: &[[T; 3]] = arrays::Item::cast(&data[1]);
        let r: &mut [[T; 3]] = arrays::Item::cast_mut(r);
        for (((a, w), r), s) in a.iter().zip(w).zip(r.iter_mut()).zip(s.iter_mut()) {
            let angles = angles_of(a, to_rad);
            let omega = w.map(|v| v * to_rad);
            let result = if fixed {
                kind.angle_rates_from_fixed(form, angles, omega)
            } else {
                kind.angle_rates_from_moving(form, angles, omega)
            };
            match result {
                Ok(ok) => {
                    *r = ok.rates.to_array().map(|v| v * back);
                    *s = false;
                }
                Err(e) => {
                    *r = [T::from_f64(f64::NAN); 3];
                    *s = matches!(e, rotseq::rates::RatesError::Singular { .. });
                }
            }
        }
    });
    Ok((rates.into_any(), singular.into_any()))
}

/// angle_rates(angles, omega, seq, form, degrees, fixed=False)
/// --
///
/// (rates (..., 3), singular (...)) from angles and the angular velocity
/// in moving (or, with `fixed`, fixed) coordinates: rates NaN where
/// singular (gimbal lock) or where an input is NaN or infinite.
#[pyfunction]
#[pyo3(signature = (angles, omega, seq, form, degrees, fixed = false))]
fn angle_rates<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    omega: &Bound<'py, PyAny>,
    seq: &str,
    form: &str,
    degrees: bool,
    fixed: bool,
) -> PyResult<Pair<'py>> {
    let kind = parse_sequence(seq)?;
    let form = parse_form(form)?;
    let inputs = [(angles, "angles"), (omega, "omega")];
    match common_dtype(&inputs)? {
        Dtype::F64 => angle_rates_typed::<f64>(py, &inputs, kind, form, degrees, fixed),
        Dtype::F32 => angle_rates_typed::<f32>(py, &inputs, kind, form, degrees, fixed),
    }
}

/// sequence_case(seq)
/// --
///
/// (the sequence's name in upper case, "upper", "lower" or "mixed"): the
/// parse every function uses, with rotseq's message for a bad string.
#[pyfunction]
fn sequence_case(seq: &str) -> PyResult<(&'static str, &'static str)> {
    let kind = parse_sequence(seq)?;
    let letters = seq.chars().filter(char::is_ascii_alphabetic);
    let (upper, lower) = letters.fold((0, 0), |(u, l), c| {
        if c.is_ascii_uppercase() {
            (u + 1, l)
        } else {
            (u, l + 1)
        }
    });
    let case = match (upper, lower) {
        (_, 0) => "upper",
        (0, _) => "lower",
        _ => "mixed",
    };
    Ok((kind.name(), case))
}

/// simd_level()
/// --
///
/// "avx512", "avx2-fma" or "scalar": the code rotseq's batch path runs on
/// this CPU.
#[pyfunction]
fn simd_level() -> &'static str {
    match rotseq::batch::simd_level() {
        rotseq::batch::SimdLevel::Avx512 => "avx512",
        rotseq::batch::SimdLevel::Avx2Fma => "avx2-fma",
        rotseq::batch::SimdLevel::Scalar => "scalar",
    }
}

#[pymodule]
mod _rotseq {
    use super::*;

    #[pymodule_export]
    use super::{
        angle_rates, angular_acceleration, angular_velocity, compose, decompose, formula,
        joint_angles, nearest_rotation, sequence_case, simd_level,
    };
    #[pymodule_export]
    use crate::mocap::{read_c3d, segment_frames};
    #[pymodule_export]
    use crate::trial::{
        closest_labels, plug_in_gait_arrays, plug_in_gait_file, presets, read_trial,
        request_markers, run_joint,
    };

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        let py = m.py();
        m.add("RotationError", py.get_type::<RotationError>())?;
        let names: Vec<&str> = SequenceKind::ALL.iter().map(|k| k.name()).collect();
        m.add("SEQUENCES", names)?;
        let forms: Vec<&str> = Form::ALL.iter().map(|f| f.name()).collect();
        m.add("FORMS", forms)?;
        m.add(
            "DEFAULT_TOLERANCE_F64",
            <f64 as rotseq::Real>::DEFAULT_TOLERANCE,
        )?;
        m.add(
            "DEFAULT_TOLERANCE_F32",
            <f32 as rotseq::Real>::DEFAULT_TOLERANCE,
        )?;
        m.add("LOCK_THRESHOLD_F64", <f64 as rotseq::Real>::LOCK_THRESHOLD)?;
        m.add("LOCK_THRESHOLD_F32", <f32 as rotseq::Real>::LOCK_THRESHOLD)?;
        m.add("PARALLEL_MIN", pipeline::PARALLEL_MIN)?;
        Ok(())
    }
}
