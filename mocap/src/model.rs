//! Vicon's Plug-in Gait model: its 26 angle outputs from the bone markers of a trial, each run through the one pipeline with its preset.
//!
//! Every output ([`PLUG_IN_GAIT`], Vicon's names in Vicon's order) is a
//! preset of [`crate::Preset::ALL`] with its two sides: a segment's four
//! bone markers (`<SEG>O`, `<SEG>A`, `<SEG>L`, `<SEG>P`: origin and a point
//! on x, y, z) for PEL, RFE/LFE, RTI/LTI, RFO/LFO, HED, TRX, RHU/LHU,
//! RRA/LRA, RHN/LHN, or the progression frame
//! ([`crate::frames::trial_progression`]) as the proximal one. [`run`]
//! computes each with [`crate::pipeline::run`], so an output is exactly
//! what `--preset` gives for the same segments; an output whose markers
//! the trial lacks (or whose progression frame cannot be built) is left
//! out and named in [`ModelResult::left_out`].

use crate::markers::{MarkerError, Trial};
use crate::opensim::{OpenSimError, OpenSimKind, write_table};
use crate::pipeline::{self, JointResult, json_number, json_string};
use crate::presets::Preset;
use crate::request::{Convention, JointRequest, Proximal};
use crate::segment::Construction;
use crate::trial::Segment;
use std::io::{self, Write};
use std::path::Path;

/// One output of the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Output {
    /// Vicon's name: `LHipAngles`, `RAbsAnkleAngle`, ...
    pub name: &'static str,
    /// Its preset in [`Preset::ALL`].
    pub preset: &'static str,
    /// The proximal segment's bone-marker prefix; `None` for the
    /// progression frame.
    pub proximal: Option<&'static str>,
    /// The distal segment's bone-marker prefix.
    pub distal: &'static str,
}

const fn out(
    name: &'static str,
    preset: &'static str,
    proximal: Option<&'static str>,
    distal: &'static str,
) -> Output {
    Output {
        name,
        preset,
        proximal,
        distal,
    }
}

/// Plug-in Gait's 26 angle outputs, in Vicon's order. Neck and spine have
/// the head and the thorax as their proximal segments (T_c = R_TRX^T R_HED
/// and R_PEL^T R_TRX), as Vicon computes them.
pub const PLUG_IN_GAIT: [Output; 26] = [
    out("LHipAngles", "pig-left-hip", Some("PEL"), "LFE"),
    out("RHipAngles", "pig-right-hip", Some("PEL"), "RFE"),
    out("LKneeAngles", "pig-left-knee", Some("LFE"), "LTI"),
    out("RKneeAngles", "pig-right-knee", Some("RFE"), "RTI"),
    out("LAnkleAngles", "pig-left-ankle", Some("LTI"), "LFO"),
    out("RAnkleAngles", "pig-right-ankle", Some("RTI"), "RFO"),
    out("LAbsAnkleAngle", "pig-left-abs-ankle", Some("LTI"), "LFO"),
    out("RAbsAnkleAngle", "pig-right-abs-ankle", Some("RTI"), "RFO"),
    out("LPelvisAngles", "pig-left-pelvis", None, "PEL"),
    out("RPelvisAngles", "pig-right-pelvis", None, "PEL"),
    out(
        "LFootProgressAngles",
        "pig-left-foot-progression",
        None,
        "LFO",
    ),
    out(
        "RFootProgressAngles",
        "pig-right-foot-progression",
        None,
        "RFO",
    ),
    out("LNeckAngles", "pig-left-neck", Some("HED"), "TRX"),
    out("RNeckAngles", "pig-right-neck", Some("HED"), "TRX"),
    out("LSpineAngles", "pig-left-spine", Some("TRX"), "PEL"),
    out("RSpineAngles", "pig-right-spine", Some("TRX"), "PEL"),
    out("LShoulderAngles", "pig-left-shoulder", Some("TRX"), "LHU"),
    out("RShoulderAngles", "pig-right-shoulder", Some("TRX"), "RHU"),
    out("LElbowAngles", "pig-left-elbow", Some("LHU"), "LRA"),
    out("RElbowAngles", "pig-right-elbow", Some("RHU"), "RRA"),
    out("LWristAngles", "pig-left-wrist", Some("LRA"), "LHN"),
    out("RWristAngles", "pig-right-wrist", Some("RRA"), "RHN"),
    out("LThoraxAngles", "pig-left-thorax", None, "TRX"),
    out("RThoraxAngles", "pig-right-thorax", None, "TRX"),
    out("LHeadAngles", "pig-left-head", None, "HED"),
    out("RHeadAngles", "pig-right-head", None, "HED"),
];

/// The four bone markers of a segment, in O, X, Y, Z order: Plug-in
/// Gait's x = A - O (anterior), y = L - O (lateral), z = P - O (proximal).
pub fn bone_markers(prefix: &str) -> Vec<String> {
    ["O", "A", "L", "P"]
        .iter()
        .map(|s| format!("{prefix}{s}"))
        .collect()
}

/// The markers the progression frame reads when the trial has them (the
/// walker and the pelvis facing direction: [`crate::frames::facing`]).
pub const PROGRESSION_MARKERS: [&str; 5] = ["LASI", "RASI", "LPSI", "RPSI", "SACR"];

/// Every label the model reads, each once: the bone markers of every
/// segment, then [`PROGRESSION_MARKERS`]. A trial read for the model needs
/// only those of them the file has.
pub fn labels() -> Vec<String> {
    let mut labels: Vec<String> = Vec::new();
    for o in PLUG_IN_GAIT {
        for seg in o.proximal.into_iter().chain([o.distal]) {
            for m in bone_markers(seg) {
                if !labels.contains(&m) {
                    labels.push(m);
                }
            }
        }
    }
    labels.extend(PROGRESSION_MARKERS.map(String::from));
    labels
}

/// Reads `path` for the model: a C3D file whole ([`crate::markers::read_all`]);
/// a CSV or TRC file ([`crate::markers::load`], `rate` for a CSV without
/// times) with those of [`labels`] it has: a label it lacks is dropped and
/// the file read again, and the outputs that need it are left out by
/// [`run`].
///
/// # Errors
/// The readers' errors (a truncated file is
/// [`MarkerError::Truncated`] or [`MarkerError::CsvCut`], with the frames
/// present).
pub fn read_trial(path: &Path, rate: Option<f64>) -> Result<Trial, MarkerError> {
    match crate::markers::read_all(path) {
        Err(MarkerError::NotC3d { .. }) => {}
        read => return read.map(|all| all.trial),
    }
    let mut wanted = labels();
    loop {
        match crate::markers::load(path, &wanted, rate) {
            Err(MarkerError::UnknownLabel { label, .. }) if wanted.contains(&label) => {
                wanted.retain(|l| *l != label);
            }
            read => return read,
        }
    }
}

impl Output {
    /// The output's preset.
    pub fn preset(&self) -> Preset {
        Preset::find(self.preset).expect("every model output names a preset of the table")
    }

    /// The request the output is: its preset, its two sides.
    pub fn request(&self, degrees: bool, continuous: bool) -> JointRequest {
        let segment = |prefix: &str| Segment {
            markers: bone_markers(prefix),
            construction: Construction::AxisPoints,
        };
        let proximal = match self.proximal {
            Some(p) => Proximal::Segment(segment(p)),
            None => Proximal::Reference(crate::frames::Reference::Progression),
        };
        JointRequest {
            degrees,
            continuous,
            ..JointRequest::new(
                Convention::of_preset(self.preset()),
                proximal,
                segment(self.distal),
            )
        }
    }
}

/// One output computed.
#[derive(Clone, Debug)]
pub struct Computed {
    /// Which.
    pub output: Output,
    /// Its pipeline result: [`JointResult::angles`] gives x, y, z per row.
    pub result: JointResult,
}

/// An output left out, and why (one line).
#[derive(Clone, Debug, PartialEq)]
pub struct LeftOut {
    /// Which.
    pub output: Output,
    /// The markers the trial lacks, or the progression frame's error.
    pub why: String,
}

/// What [`run`] computed: the outputs whose segments the trial has, in
/// [`PLUG_IN_GAIT`]'s order, and the others.
#[derive(Clone, Debug)]
pub struct ModelResult {
    /// The trial's frame numbers.
    pub frames: Vec<i64>,
    /// The trial's times, seconds, where known.
    pub times: Vec<Option<f64>>,
    /// Angles in degrees.
    pub degrees: bool,
    /// Each output's series was made continuous.
    pub continuous: bool,
    /// The outputs computed.
    pub outputs: Vec<Computed>,
    /// The outputs left out.
    pub left_out: Vec<LeftOut>,
}

/// Plug-in Gait's outputs over `trial` (read with any subset of
/// [`labels`]): each output whose bone markers are all in the trial, run
/// through [`pipeline::run`] with its preset (lenient: a frame missing a
/// marker or refused by the geometry is an empty row), in degrees when
/// `degrees`, each series made continuous when `continuous`.
///
/// ```
/// use rotseq_mocap::markers::load;
/// use rotseq_mocap::model;
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR"))
///     .join("../tests/data/c3d-org-sample03/gait-pig-nz.c3d");
/// let wanted: Vec<String> = ["PEL", "RFE", "LFE"].iter().flat_map(|s| model::bone_markers(s)).collect();
/// let trial = load(&file, &wanted, None)?;
/// let r = model::run(&trial, true, false);
/// // The hips, and the pelvis against the progression frame.
/// assert_eq!(r.names(), ["LHipAngles", "RHipAngles", "LPelvisAngles", "RPelvisAngles"]);
/// assert_eq!(r.left_out.len(), 22);
/// assert_eq!(r.left_out[0].why, "the trial has no LTIO, LTIA, LTIL, LTIP");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run(trial: &Trial, degrees: bool, continuous: bool) -> ModelResult {
    let mut outputs = Vec::new();
    let mut left_out = Vec::new();
    for output in PLUG_IN_GAIT {
        let request = output.request(degrees, continuous);
        let absent: Vec<String> = request
            .markers()
            .into_iter()
            .filter(|m| trial.marker(m).is_none())
            .collect();
        if !absent.is_empty() {
            left_out.push(LeftOut {
                output,
                why: format!("the trial has no {}", absent.join(", ")),
            });
            continue;
        }
        match pipeline::run(trial, &request) {
            Ok(result) => outputs.push(Computed { output, result }),
            Err(e) => left_out.push(LeftOut {
                output,
                why: e.to_string(),
            }),
        }
    }
    ModelResult {
        frames: trial.frames.clone(),
        times: trial.times.clone(),
        degrees,
        continuous,
        outputs,
        left_out,
    }
}

impl ModelResult {
    /// Rows.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// Whether the trial had no rows.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// The names of the outputs computed, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.outputs.iter().map(|c| c.output.name).collect()
    }

    /// The output called `name`, if computed.
    pub fn get(&self, name: &str) -> Option<&Computed> {
        self.outputs.iter().find(|c| c.output.name == name)
    }

    /// Output `name`'s x, y, z in every row (NaN where the row has none):
    /// the table a front end hands out as an array.
    pub fn table(&self, name: &str) -> Option<Vec<[f64; 3]>> {
        let c = self.get(name)?;
        Some(
            (0..self.len())
                .map(|r| c.result.angles(r).unwrap_or([f64::NAN; 3]))
                .collect(),
        )
    }

    /// The lines a front end reports: each output left out, once, with
    /// why; then per computed output its missing, refused and locked rows.
    pub fn summary(&self) -> Vec<String> {
        let mut lines: Vec<String> = self
            .left_out
            .iter()
            .map(|l| format!("{} left out: {}", l.output.name, l.why))
            .collect();
        for c in &self.outputs {
            for line in c.result.summary() {
                lines.push(format!("{}: {line}", c.output.name));
            }
        }
        lines
    }

    /// The CSV's columns: `frame`, `time`, then `<NAME>_x`, `<NAME>_y`,
    /// `<NAME>_z` per output computed.
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["frame".to_string(), "time".to_string()];
        c.extend(self.value_columns());
        c
    }

    fn value_columns(&self) -> Vec<String> {
        self.outputs
            .iter()
            .flat_map(|c| ["x", "y", "z"].map(|k| format!("{}_{k}", c.output.name)))
            .collect()
    }

    /// Writes the CSV: the [`columns`](Self::columns) header, then per row
    /// the frame, the time (empty when unknown) and each output's x, y, z
    /// (empty where a segment's marker is missing). Numbers in their
    /// shortest round-trip form, -0 written as 0.
    pub fn write_csv<W: Write>(&self, mut out: W) -> io::Result<()> {
        writeln!(out, "{}", self.columns().join(","))?;
        for row in 0..self.len() {
            write!(out, "{},", self.frames[row])?;
            if let Some(t) = self.times[row] {
                write!(out, "{t}")?;
            }
            for c in &self.outputs {
                match c.result.angles(row) {
                    Some([x, y, z]) => write!(out, ",{},{},{}", x + 0.0, y + 0.0, z + 0.0)?,
                    None => write!(out, ",,,")?,
                }
            }
            writeln!(out)?;
        }
        out.flush()
    }

    /// Writes an OpenSim motion or storage file named `name`: `time`, then
    /// the `<NAME>_x`... columns, NaN where a row has no value.
    ///
    /// # Errors
    /// A row without a time ([`pipeline::JointError::OpenSimTimes`]'s
    /// message), the writer's refusals and write errors.
    pub fn write_opensim<W: Write>(
        &self,
        out: W,
        kind: OpenSimKind,
        name: &str,
    ) -> Result<(), ModelWriteError> {
        let rows = (0..self.len())
            .map(|row| {
                let t = self.times[row].ok_or(ModelWriteError::Times)?;
                let mut r = vec![t];
                for c in &self.outputs {
                    r.extend(c.result.angles(row).unwrap_or([f64::NAN; 3]));
                }
                Ok(r)
            })
            .collect::<Result<Vec<_>, _>>()?;
        write_table(out, kind, name, self.degrees, &self.value_columns(), &rows)
            .map_err(ModelWriteError::OpenSim)
    }

    /// Writes one JSON document: `model` (`plug-in-gait`), `unit`,
    /// `continuous`, `outputs` (per output computed: `name`, `preset`,
    /// `proximal` (null for the progression frame), `distal`), `left_out`
    /// (`name`, `why`), `columns` (the CSV's) and `rows`, one a line:
    /// `frame`, `time`, `values` (the CSV's cells, null where empty).
    pub fn write_json<W: Write>(&self, mut out: W) -> io::Result<()> {
        let unit = if self.degrees { "degrees" } else { "radians" };
        write!(
            out,
            "{{\"model\":\"plug-in-gait\",\"unit\":\"{unit}\",\"continuous\":{},\"outputs\":[",
            self.continuous
        )?;
        let outputs: Vec<String> = self
            .outputs
            .iter()
            .map(|c| {
                let o = c.output;
                format!(
                    "{{\"name\":{},\"preset\":{},\"proximal\":{},\"distal\":{}}}",
                    json_string(o.name),
                    json_string(o.preset),
                    o.proximal.map_or("null".into(), json_string),
                    json_string(o.distal)
                )
            })
            .collect();
        let left: Vec<String> = self
            .left_out
            .iter()
            .map(|l| {
                format!(
                    "{{\"name\":{},\"why\":{}}}",
                    json_string(l.output.name),
                    json_string(&l.why)
                )
            })
            .collect();
        let columns: Vec<String> = self.columns().iter().map(|c| json_string(c)).collect();
        write!(
            out,
            "{}],\"left_out\":[{}],\"columns\":[{}],\"rows\":[",
            outputs.join(","),
            left.join(","),
            columns.join(",")
        )?;
        for row in 0..self.len() {
            let sep = if row == 0 { "" } else { "," };
            let values: Vec<String> = self
                .outputs
                .iter()
                .flat_map(|c| match c.result.angles(row) {
                    Some(a) => a.map(json_number),
                    None => ["null".to_string(), "null".to_string(), "null".to_string()],
                })
                .collect();
            write!(
                out,
                "{sep}\n{{\"frame\":{},\"time\":{},\"values\":[{}]}}",
                self.frames[row],
                self.times[row].map_or("null".into(), json_number),
                values.join(",")
            )?;
        }
        writeln!(out, "\n]}}")?;
        out.flush()
    }
}

/// Why [`ModelResult::write_opensim`] wrote nothing.
#[derive(Debug)]
pub enum ModelWriteError {
    /// A row without a time.
    Times,
    /// The OpenSim writer refused the table or failed to write it.
    OpenSim(OpenSimError),
}

impl std::fmt::Display for ModelWriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelWriteError::Times => f.write_str(
                "a MOT or STO file needs the time of every frame: give a rate for a CSV without a `time` column",
            ),
            ModelWriteError::OpenSim(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ModelWriteError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_output_names_a_preset_and_both_sides_are_there() {
        for o in PLUG_IN_GAIT {
            let p = o.preset();
            assert_eq!(p.name, o.preset);
            let side = if o.name.starts_with('L') {
                "left"
            } else {
                "right"
            };
            assert!(p.name.contains(side), "{} {}", o.name, p.name);
        }
        let mut names: Vec<&str> = PLUG_IN_GAIT.iter().map(|o| o.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 26);
        let labels = labels();
        assert_eq!(labels.len(), 15 * 4 + PROGRESSION_MARKERS.len());
    }
}
