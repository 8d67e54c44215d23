//! One joint over one trial, start to end: a [`JointRequest`] in, a [`JointResult`] out, and the result's CSV, JSON and OpenSim writers.
//!
//! [`run`] is the whole trial workflow of the front ends: both segments'
//! frames in every row (or the lab or walking-direction frame as the
//! proximal one), T_c = R_dist^T R_prox (eq. 1.15) decomposed
//! frame/intrinsic in the request's sequence, frames whose markers are
//! missing or fix no segment frame kept as missing rows (or, strict, the
//! first refused one an error), continuity, and the joint angular
//! velocity. The [`JointResult`] holds the raw decompositions with their
//! T_c and answers everything a writer asks: the column names, each row's
//! reported angles (the convention's mapping applied, in the request's
//! unit), its lock column, the velocity, and the summary lines a front
//! end prints. The command line and the Python package write the same
//! bytes because both call these writers.

use crate::compare::{CompareError, SequenceReport, compare_sequences};
use crate::frames::{FrameAnglesError, Up, reference_and_segment};
use crate::joint::{TrialError, TrialFrame, joint_rotation, trial_joint_angles};
use crate::markers::{Trial, quote};
use crate::opensim::{OpenSimError, OpenSimKind, write_table};
use crate::request::{ArgNames, Convention, JointRequest, Proximal};
use crate::trial::{Refusal, Segment, Side, TrialAnglesError, joint_frames};
use crate::velocity::{JointVelocity, VelocityError, joint_angular_velocity};
use nalgebra::Rotation3;
use rotseq::Form;
use std::fmt;
use std::io::{self, Write};

/// A row-major 3x3 matrix.
pub type Matrix = [[f64; 3]; 3];

/// The names of the velocity columns, after the lock column: the joint
/// angular velocity in distal, then in proximal coordinates.
pub const VELOCITY_COLUMNS: [&str; 6] = [
    "w_distal_x",
    "w_distal_y",
    "w_distal_z",
    "w_proximal_x",
    "w_proximal_y",
    "w_proximal_z",
];

/// Why [`run`] (or a writer of its result) gave no result.
#[derive(Debug)]
pub enum JointError {
    /// The segments' markers or frames.
    Trial(TrialAnglesError),
    /// A reference frame (no walking direction).
    Frames(FrameAnglesError),
    /// Strict: a frame whose markers fix no segment frame.
    Strict {
        /// The first refused frame.
        refusal: Refusal,
        /// The refused segment's markers.
        markers: Vec<String>,
        /// Frames refused in all.
        refused: usize,
        /// Frames of the trial.
        frames: usize,
    },
    /// The velocity needs the time of every frame.
    VelocityTimes,
    /// The velocity's central differences.
    Velocity(VelocityError),
    /// An OpenSim file needs the time of every frame.
    OpenSimTimes,
    /// The OpenSim writer refused the table or failed to write it.
    OpenSim(OpenSimError),
    /// The sequence comparison.
    Compare(CompareError),
    /// The trial has no frames.
    NoFrames,
    /// No frame yields an angle: every one misses a marker or is refused.
    NoAngle {
        /// Frames of the trial.
        frames: usize,
    },
}

impl JointError {
    /// The message, one line, naming the arguments as `names` spells them.
    pub fn message(&self, names: &ArgNames) -> String {
        match self {
            JointError::Trial(e) => e.to_string(),
            JointError::Frames(e) => e.to_string(),
            JointError::Strict {
                refusal,
                markers,
                refused,
                frames,
            } => format!(
                "frame {}: {} segment ({}): {} ({}; {refused} of {frames} frame(s) refused, nothing written)",
                refusal.frame,
                refusal.side,
                markers.join(","),
                refusal.error,
                names.strict
            ),
            JointError::VelocityTimes => format!(
                "{} needs the time of every frame: give {} for a CSV without a `time` column",
                names.velocity, names.rate
            ),
            JointError::Velocity(e) => e.to_string(),
            JointError::OpenSimTimes => format!(
                "a MOT or STO file needs the time of every frame: give {} for a CSV without a `time` column",
                names.rate
            ),
            JointError::OpenSim(e) => e.to_string(),
            JointError::Compare(e) => e.to_string(),
            JointError::NoFrames => "the trial has no frames; nothing written".into(),
            JointError::NoAngle { frames } => format!(
                "no frame yields an angle: all {frames} frame(s) are missing a marker or refused by the segment geometry; nothing written"
            ),
        }
    }
}

impl fmt::Display for JointError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&ArgNames::RUST))
    }
}

impl std::error::Error for JointError {}

impl From<TrialAnglesError> for JointError {
    fn from(e: TrialAnglesError) -> Self {
        JointError::Trial(e)
    }
}

impl From<FrameAnglesError> for JointError {
    fn from(e: FrameAnglesError) -> Self {
        JointError::Frames(e)
    }
}

impl From<TrialError> for JointError {
    fn from(e: TrialError) -> Self {
        JointError::Trial(TrialAnglesError::Joint(e))
    }
}

/// The two sides' frames in every row, and the refused rows.
type Frames = (
    Vec<Option<Rotation3<f64>>>,
    Vec<Option<Rotation3<f64>>>,
    Vec<Refusal>,
);

/// Both sides' frames: a reference frame repeated in every row, or a
/// segment's (with `progress` per row).
fn frames(
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
    progress: impl FnMut(usize),
) -> Result<Frames, JointError> {
    match proximal {
        Proximal::Segment(p) => Ok(joint_frames(trial, p, distal, progress)?),
        Proximal::Reference(r) => {
            let mut refused = Vec::new();
            let (p, d) = reference_and_segment(trial, *r, Up::default(), distal, &mut refused)?;
            Ok((p, d, refused))
        }
    }
}

/// T_c of each row where both frames are present, row-major.
fn joint_rotations(
    p: &[Option<Rotation3<f64>>],
    d: &[Option<Rotation3<f64>>],
) -> Vec<Option<Matrix>> {
    p.iter()
        .zip(d)
        .map(|(p, d)| match (p, d) {
            (Some(p), Some(d)) => {
                let t = joint_rotation(p.matrix(), d.matrix());
                Some([0, 1, 2].map(|i| [0, 1, 2].map(|j| t[(i, j)])))
            }
            _ => None,
        })
        .collect()
}

/// [`run_with_progress`] without progress.
///
/// ```
/// use rotseq_mocap::markers::load;
/// use rotseq_mocap::pipeline::run;
/// use rotseq_mocap::request::{Convention, JointRequest, Proximal, parse_segment};
/// use rotseq_mocap::trial::Side;
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/arm-at-rest.csv");
/// let mut request = JointRequest::new(
///     Convention::parse(Some("thoracohumeral"), None)?,
///     Proximal::parse("THXO,THXX,THXY,THXZ", None)?,
///     parse_segment(Side::Distal, "HUMO,HUMX,HUMY,HUMZ", None)?,
/// );
/// request.degrees = true;
/// let trial = load(&file, &request.markers(), None)?;
/// let result = run(&trial, &request)?;
/// assert_eq!(result.columns()[2..5], ["plane_of_elevation", "elevation", "axial_rotation"]);
/// assert!(result.angles(46).is_none(), "HUMX is missing in frames 45-49");
/// assert!((result.angles(50).unwrap()[1] - 90.0).abs() < 1e-9);
/// assert_eq!(result.summary()[0], "5 of 100 frame(s) missing a marker: written with empty angles and lock `missing`");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run(trial: &Trial, request: &JointRequest) -> Result<JointResult, JointError> {
    run_with_progress(trial, request, |_| {})
}

/// The joint angles `request` asks for over every row of `trial` (read
/// with at least [`JointRequest::markers`]): see the module documentation.
/// `progress` is called with a row's index before each of its segment
/// frames is built (proximal rows, then distal ones; not for a reference
/// frame).
///
/// # Errors
/// A marker not in the trial, no walking direction, with `strict` a
/// refused frame, with `velocity` a trial without times (or times that do
/// not increase). A trial in which no frame yields an angle is a result;
/// [`JointResult::check_yield`] makes it an error.
pub fn run_with_progress(
    trial: &Trial,
    request: &JointRequest,
    progress: impl FnMut(usize),
) -> Result<JointResult, JointError> {
    let (p, d, refused) = frames(trial, &request.proximal, &request.distal, progress)?;
    let mut decompositions = trial_joint_angles(request.convention.kind, &p, &d)?;
    if request.strict
        && let Some(r) = refused.first()
    {
        let markers = match r.side {
            Side::Proximal => request.proximal.markers(),
            Side::Distal => &request.distal.markers,
        };
        return Err(JointError::Strict {
            refusal: r.clone(),
            markers: markers.to_vec(),
            refused: refused.len(),
            frames: decompositions.len(),
        });
    }
    if request.continuous {
        rotseq::continuity::make_continuous_trial(&mut decompositions);
    }
    let velocity = if request.velocity {
        let times = trial
            .times
            .iter()
            .map(|t| t.ok_or(JointError::VelocityTimes))
            .collect::<Result<Vec<f64>, _>>()?;
        Some(joint_angular_velocity(&p, &d, &times).map_err(JointError::Velocity)?)
    } else {
        None
    };
    let mut result = JointResult {
        convention: request.convention.clone(),
        degrees: request.degrees,
        continuous: request.continuous,
        frames: trial.frames.clone(),
        times: trial.times.clone(),
        rotations: joint_rotations(&p, &d),
        decompositions,
        velocity,
        refused,
        shift: [0.0; 3],
    };
    if request.continuous {
        result.shift = result.continuous_shift();
    }
    Ok(result)
}

/// The twelve sequences ranked by their closest approach to gimbal lock
/// over the trial's joint rotations T_c ([`compare_sequences`],
/// frame/intrinsic).
///
/// # Errors
/// As [`run`]; no frame with both sides present.
pub fn compare(
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
) -> Result<Vec<SequenceReport>, JointError> {
    let (p, d, _) = frames(trial, proximal, distal, |_| {})?;
    compare_sequences(Form::FrameIntrinsic, &joint_rotations(&p, &d)).map_err(JointError::Compare)
}

/// What [`run`] computed: one row per row of the trial.
#[derive(Clone, Debug)]
pub struct JointResult {
    /// The sequence, names and signs of the request.
    pub convention: Convention,
    /// Angles reported in degrees (velocities in degrees per second).
    pub degrees: bool,
    /// The decompositions were made continuous.
    pub continuous: bool,
    /// The trial's frame numbers.
    pub frames: Vec<i64>,
    /// The trial's times, seconds, where known.
    pub times: Vec<Option<f64>>,
    /// The raw decomposition of T_c (radians, before signs; after
    /// continuity when asked); `None` for a missing or refused row.
    pub decompositions: Vec<TrialFrame>,
    /// T_c = R_dist^T R_prox, row-major, where both frames are present.
    pub rotations: Vec<Option<Matrix>>,
    /// The joint angular velocity (radians per second), when asked.
    pub velocity: Option<Vec<Option<JointVelocity>>>,
    /// The rows whose markers fixed no segment frame.
    pub refused: Vec<Refusal>,
    /// Added to every continuous row's reported angles (in the unit): the
    /// multiple of 360 degrees that puts the first present row into
    /// (-180, 180], so a continuous series starts where the wrapped one
    /// does. Zero without continuity.
    pub shift: [f64; 3],
}

impl JointResult {
    /// Rows.
    pub fn len(&self) -> usize {
        self.decompositions.len()
    }

    /// Whether the trial had no rows.
    pub fn is_empty(&self) -> bool {
        self.decompositions.is_empty()
    }

    /// The unit of the reported angles: `degrees` or `radians`.
    pub fn unit(&self) -> &'static str {
        if self.degrees { "degrees" } else { "radians" }
    }

    /// The CSV's columns: `frame`, `time`, the three angle names, `lock`,
    /// then with velocity [`VELOCITY_COLUMNS`].
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["frame".to_string(), "time".to_string()];
        c.extend(self.convention.reported_names());
        c.push("lock".into());
        if self.velocity.is_some() {
            c.extend(VELOCITY_COLUMNS.map(String::from));
        }
        c
    }

    /// Row `row`'s angles as reported: the convention's mapping applied,
    /// in the unit; wrapped into (-180, 180], or with continuity shifted
    /// by [`shift`](Self::shift) and left unwrapped.
    pub fn angles(&self, row: usize) -> Option<[f64; 3]> {
        let (d, t) = (self.decompositions[row].as_ref()?, self.rotations[row]?);
        let a = self
            .convention
            .report(&d.angles, &t, self.degrees, !self.continuous);
        Some([0, 1, 2].map(|k| a[k] + self.shift[k]))
    }

    /// The shift of a continuous series: its first present row wrapped.
    fn continuous_shift(&self) -> [f64; 3] {
        let first = self
            .decompositions
            .iter()
            .zip(&self.rotations)
            .find_map(|(d, t)| Some((d.as_ref()?, (*t)?)));
        match first {
            Some((d, t)) => {
                let c = &self.convention;
                let wrapped = c.report(&d.angles, &t, self.degrees, true);
                let raw = c.report(&d.angles, &t, self.degrees, false);
                [0, 1, 2].map(|k| wrapped[k] - raw[k])
            }
            None => [0.0; 3],
        }
    }

    /// Row `row`'s lock column: `none`, the lock case, or `missing`.
    pub fn lock_label(&self, row: usize) -> String {
        match &self.decompositions[row] {
            Some(d) => d.lock.label(),
            None => "missing".into(),
        }
    }

    /// Whether row `row` is at gimbal lock.
    pub fn is_locked(&self, row: usize) -> bool {
        self.decompositions[row].is_some_and(|d| d.lock.is_locked())
    }

    /// Row `row`'s velocity in the unit (per second): distal x, y, z, then
    /// proximal x, y, z; `None` without velocity or central difference.
    pub fn velocity(&self, row: usize) -> Option<[f64; 6]> {
        let w = self.velocity.as_ref()?[row]?;
        let k = if self.degrees {
            180.0 / std::f64::consts::PI
        } else {
            1.0
        };
        Some([
            w.distal[0] * k,
            w.distal[1] * k,
            w.distal[2] * k,
            w.proximal[0] * k,
            w.proximal[1] * k,
            w.proximal[2] * k,
        ])
    }

    /// Rows missing a marker (not counting refused ones).
    pub fn missing(&self) -> usize {
        self.decompositions.iter().filter(|f| f.is_none()).count() - self.refused.len()
    }

    /// Rows at gimbal lock.
    pub fn locked(&self) -> usize {
        (0..self.len()).filter(|&r| self.is_locked(r)).count()
    }

    /// The lines a front end reports (stderr on the command line): the
    /// missing rows, the refused ones per segment and reason with the
    /// first such frame, the locked ones; none when every row is clean.
    pub fn summary(&self) -> Vec<String> {
        let total = self.len();
        // Nothing is written when no frame yields an angle (check_yield).
        let written = if self.decompositions.iter().all(Option::is_none) {
            ""
        } else {
            ": written with empty angles and lock `missing`"
        };
        let mut lines = Vec::new();
        let missing = self.missing();
        if missing > 0 {
            lines.push(format!(
                "{missing} of {total} frame(s) missing a marker{written}"
            ));
        }
        if !self.refused.is_empty() {
            lines.push(refusal_summary(&self.refused, total, written));
        }
        let locked = self.locked();
        if locked > 0 {
            let a3 = if self.continuous {
                "a3 kept from the previous frame"
            } else {
                "a3 set to 0"
            };
            lines.push(format!(
                "{locked} frame(s) at gimbal lock: {a3}, a1 holds the combination in the lock column"
            ));
        }
        lines
    }

    /// A run that computes nothing is not a success a script could mistake
    /// for one.
    ///
    /// # Errors
    /// [`JointError::NoFrames`] or [`JointError::NoAngle`] when no row has
    /// an angle.
    pub fn check_yield(&self) -> Result<(), JointError> {
        if self.is_empty() {
            Err(JointError::NoFrames)
        } else if self.decompositions.iter().all(Option::is_none) {
            Err(JointError::NoAngle { frames: self.len() })
        } else {
            Ok(())
        }
    }

    /// Writes the CSV: the [`columns`](Self::columns) header, then per row
    /// the frame, the time (empty when unknown), the reported angles and
    /// the lock column (a missing row: empty angles, `missing`), then the
    /// velocity (empty without a central difference). Numbers in their
    /// shortest round-trip form (`{}`), -0 written as 0.
    pub fn write_csv<W: Write>(&self, mut out: W) -> io::Result<()> {
        writeln!(out, "{}", self.columns().join(","))?;
        for row in 0..self.len() {
            write!(out, "{},", self.frames[row])?;
            if let Some(t) = self.times[row] {
                write!(out, "{t}")?;
            }
            match self.angles(row) {
                // + 0.0: no -0 in the output.
                Some([a1, a2, a3]) => write!(out, ",{},{},{},", a1 + 0.0, a2 + 0.0, a3 + 0.0)?,
                None => write!(out, ",,,,")?,
            }
            write!(out, "{}", self.lock_label(row))?;
            if self.velocity.is_some() {
                match self.velocity(row) {
                    Some(w) => {
                        for x in w {
                            write!(out, ",{}", x + 0.0)?;
                        }
                    }
                    None => write!(out, "{}", ",".repeat(VELOCITY_COLUMNS.len()))?,
                }
            }
            writeln!(out)?;
        }
        out.flush()
    }

    /// The OpenSim table: `time`, the angle columns and with velocity the
    /// velocity columns, NaN where a row has no value.
    ///
    /// # Errors
    /// [`JointError::OpenSimTimes`] when a row has no time.
    #[allow(clippy::type_complexity)]
    pub fn opensim_table(&self) -> Result<(Vec<String>, Vec<Vec<f64>>), JointError> {
        let mut columns: Vec<String> = self.convention.reported_names().to_vec();
        if self.velocity.is_some() {
            columns.extend(VELOCITY_COLUMNS.map(String::from));
        }
        let rows = (0..self.len())
            .map(|row| {
                let t = self.times[row].ok_or(JointError::OpenSimTimes)?;
                let mut r = vec![t];
                r.extend(self.angles(row).unwrap_or([f64::NAN; 3]));
                if self.velocity.is_some() {
                    r.extend(self.velocity(row).unwrap_or([f64::NAN; 6]));
                }
                Ok(r)
            })
            .collect::<Result<Vec<_>, JointError>>()?;
        Ok((columns, rows))
    }

    /// Writes an OpenSim motion or storage file ([`write_table`]) named
    /// `name`: `inDegrees` as the unit, `time` first, the columns of
    /// [`opensim_table`](Self::opensim_table).
    ///
    /// # Errors
    /// A row without a time, and [`write_table`]'s refusals (checked before
    /// anything is written) and write errors.
    pub fn write_opensim<W: Write>(
        &self,
        out: W,
        kind: OpenSimKind,
        name: &str,
    ) -> Result<(), JointError> {
        let (columns, rows) = self.opensim_table()?;
        write_table(out, kind, name, self.degrees, &columns, &rows).map_err(JointError::OpenSim)
    }

    /// Writes the JSON document: one object with `sequence`, `form`
    /// (`frame-intrinsic`), `preset` (or null), `names`, `signs` (with
    /// `order`, `offsets` in degrees and `measure` when the convention is
    /// more than signs), `unit`,
    /// `continuous`, `columns` (the CSV's) and `rows`, one object a line:
    /// `frame`, `time`, `angles` (as reported), `raw` (a1, a2, a3 before
    /// the signs, radians), `lock`, `T_c` (row-major, 9 numbers) and with
    /// velocity `velocity_distal` and `velocity_proximal` (in the unit per
    /// second); null for what a row does not have.
    pub fn write_json<W: Write>(&self, mut out: W) -> io::Result<()> {
        let c = &self.convention;
        write!(
            out,
            "{{\"sequence\":\"{}\",\"form\":\"{}\",\"preset\":",
            c.kind,
            Form::FrameIntrinsic.name()
        )?;
        match &c.preset {
            Some(p) => write!(out, "{}", json_string(p.name))?,
            None => write!(out, "null")?,
        }
        let names: Vec<String> = c.names.iter().map(|n| json_string(n)).collect();
        write!(
            out,
            ",\"names\":[{}],\"signs\":{},\"unit\":\"{}\",\"continuous\":{},\"columns\":[{}],\"rows\":[",
            names.join(","),
            if c.is_plain() {
                json_numbers(&c.signs)
            } else {
                format!(
                    "{},\"order\":{},\"offsets\":{},\"measure\":\"{}\"",
                    json_numbers(&c.signs),
                    json_numbers(&c.order.map(|k| k as f64)),
                    json_numbers(&c.offsets),
                    match c.measure {
                        crate::presets::Measure::Decomposition => "decomposition",
                        crate::presets::Measure::ZAxes => "z-axes",
                    }
                )
            },
            self.unit(),
            self.continuous,
            self.columns()
                .iter()
                .map(|s| json_string(s))
                .collect::<Vec<_>>()
                .join(",")
        )?;
        for row in 0..self.len() {
            let sep = if row == 0 { "" } else { "," };
            write!(
                out,
                "{sep}\n{{\"frame\":{},\"time\":{}",
                self.frames[row],
                self.times[row].map_or("null".into(), json_number)
            )?;
            let d = self.decompositions[row].as_ref();
            write!(
                out,
                ",\"angles\":{},\"raw\":{},\"lock\":{},\"T_c\":{}",
                self.angles(row).map_or("null".into(), |a| json_numbers(&a)),
                d.map_or("null".into(), |d| json_numbers(&d.angles.to_array())),
                json_string(&self.lock_label(row)),
                self.rotations[row].map_or("null".into(), |m| json_numbers(m.as_flattened()))
            )?;
            if self.velocity.is_some() {
                let w = self.velocity(row);
                write!(
                    out,
                    ",\"velocity_distal\":{},\"velocity_proximal\":{}",
                    w.map_or("null".into(), |w| json_numbers(&w[..3])),
                    w.map_or("null".into(), |w| json_numbers(&w[3..]))
                )?;
            }
            write!(out, "}}")?;
        }
        writeln!(out, "\n]}}")?;
        out.flush()
    }
}

/// A JSON number: shortest round-trip digits, -0 as 0; null if not finite
/// (JSON has no NaN).
pub(crate) fn json_number(x: f64) -> String {
    if x.is_finite() {
        format!("{}", x + 0.0)
    } else {
        "null".into()
    }
}

/// A JSON array of numbers.
pub(crate) fn json_numbers(xs: &[f64]) -> String {
    let cells: Vec<String> = xs.iter().map(|&x| json_number(x)).collect();
    format!("[{}]", cells.join(","))
}

/// A JSON string, with quotes, backslashes and control characters escaped.
pub(crate) fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for ch in s.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The summary of the refused rows: how many, and per segment and reason
/// the count and the first such frame.
fn refusal_summary(refused: &[Refusal], total: usize, written: &str) -> String {
    // Group by segment and kind of reason (the variant, not its numbers).
    let mut groups: Vec<(String, usize, &Refusal)> = Vec::new();
    for r in refused {
        let debug = format!("{:?}", r.error);
        let variant = debug
            .split(|c: char| !c.is_alphanumeric())
            .next()
            .unwrap_or("");
        let key = format!("{} {variant}", r.side);
        match groups.iter_mut().find(|g| g.0 == key) {
            Some(g) => g.1 += 1,
            None => groups.push((key, 1, r)),
        }
    }
    let shown: Vec<String> = groups
        .iter()
        .take(3)
        .map(|(_, n, r)| {
            format!(
                "{n} {}, first frame {}: {}",
                r.side,
                r.frame,
                quote(&r.error.to_string(), 120)
            )
        })
        .collect();
    let more = if groups.len() > 3 { "; ..." } else { "" };
    format!(
        "{} of {total} frame(s) refused by the segment geometry{written} ({}{more})",
        refused.len(),
        shown.join("; ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::request::{Convention, parse_segment};
    use crate::segment::SegmentError;
    use nalgebra::Vector3;
    use rotseq::SequenceKind;

    /// Proximal PO..PZ on the lab axes; distal DO..DZ turned by `angle(f)`
    /// about z (`None`: DX missing; NaN: DX on DO, refused).
    fn trial(angles: &[Option<f64>]) -> Trial {
        let labels: Vec<String> = ["P", "D"]
            .iter()
            .flat_map(|p| ["O", "X", "Y", "Z"].map(|s| format!("{p}{s}")))
            .collect();
        let mut points = vec![Vec::new(); 8];
        for a in angles {
            let r = Rotation3::from_axis_angle(
                &Vector3::z_axis(),
                a.filter(|x| !x.is_nan()).unwrap_or(0.0),
            );
            let o = Vector3::zeros();
            for (m, v) in [o, Vector3::x(), Vector3::y(), Vector3::z()]
                .iter()
                .enumerate()
            {
                points[m].push(Some(*v));
                let dv = if a.is_some_and(f64::is_nan) && m == 1 {
                    o
                } else {
                    r * v
                };
                points[m + 4].push(if a.is_none() && m == 1 {
                    None
                } else {
                    Some(dv)
                });
            }
        }
        let n = angles.len();
        Trial {
            labels,
            frames: (1..=n as i64).collect(),
            times: (0..n).map(|k| Some(k as f64 * 0.01)).collect(),
            points,
        }
    }

    fn request(preset: Option<&str>) -> JointRequest {
        JointRequest::new(
            Convention::parse(preset, Some("ZXY")).unwrap(),
            Proximal::parse("PO,PX,PY,PZ", None).unwrap(),
            parse_segment(Side::Distal, "DO,DX,DY,DZ", None).unwrap(),
        )
    }

    #[test]
    fn rows_signs_missing_refused_and_the_writers() {
        let t = trial(&[Some(0.5), None, Some(f64::NAN), Some(-0.25)]);
        // pig-right-hip: Y-X-Z with a1 reported negated; about z is its a3.
        let mut req = request(Some("pig-right-hip"));
        req.velocity = true;
        let r = run(&t, &req).unwrap();
        assert_eq!(r.len(), 4);
        let a = r.angles(0).unwrap();
        assert!((a[2] - 0.5).abs() < 1e-15 && a[0] == 0.0, "{a:?}");
        assert!(r.angles(1).is_none() && r.angles(2).is_none());
        assert_eq!(r.missing(), 1);
        assert_eq!(r.refused.len(), 1);
        assert_eq!(r.refused[0].error, SegmentError::Coincident { marker: 1 });
        assert_eq!(r.lock_label(1), "missing");
        // T_c is the matrix decomposed: composing the raw angles gives it.
        let t_c = r.rotations[3].unwrap();
        let back = SequenceKind::Yxz
            .compose_rows(Form::FrameIntrinsic, r.decompositions[3].unwrap().angles);
        for i in 0..3 {
            for j in 0..3 {
                assert!((t_c[i][j] - back[i][j]).abs() < 1e-15);
            }
        }
        assert_eq!(r.summary().len(), 2);
        r.check_yield().unwrap();

        let mut csv = Vec::new();
        r.write_csv(&mut csv).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "frame,time,flexion,adduction,internal_rotation,lock,w_distal_x,w_distal_y,w_distal_z,w_proximal_x,w_proximal_y,w_proximal_z"
        );
        assert_eq!(lines[1], "1,0,0,0,0.5,none,,,,,,");
        assert_eq!(lines[2], "2,0.01,,,,missing,,,,,,");

        let mut json = Vec::new();
        r.write_json(&mut json).unwrap();
        let json = String::from_utf8(json).unwrap();
        assert!(json.starts_with("{\"sequence\":\"YXZ\",\"form\":\"frame-intrinsic\",\"preset\":\"pig-right-hip\",\"names\":[\"flexion\",\"adduction\",\"internal_rotation\"],\"signs\":[-1,1,1],\"unit\":\"radians\""), "{json}");
        assert!(json.contains("\n{\"frame\":2,\"time\":0.01,\"angles\":null,\"raw\":null,\"lock\":\"missing\",\"T_c\":null,\"velocity_distal\":null,\"velocity_proximal\":null}"), "{json}");

        let mut mot = Vec::new();
        r.write_opensim(&mut mot, OpenSimKind::Mot, "hip").unwrap();
        let mot = String::from_utf8(mot).unwrap();
        assert!(
            mot.contains(
                "inDegrees=no\nendheader\ntime\tflexion\tadduction\tinternal_rotation\tw_distal_x"
            ),
            "{mot}"
        );
        assert!(mot.contains("\n0.01\tNaN\tNaN\tNaN\tNaN"), "{mot}");
    }

    #[test]
    fn strict_no_times_and_no_angle() {
        let t = trial(&[Some(0.5), Some(f64::NAN)]);
        let mut req = request(None);
        req.strict = true;
        let e = run(&t, &req).unwrap_err();
        assert_eq!(
            e.to_string(),
            "frame 2: distal segment (DO,DX,DY,DZ): marker 2 of the segment coincides with its origin (marker 1), so it gives no axis direction (strict; 1 of 2 frame(s) refused, nothing written)"
        );
        let mut t = trial(&[Some(0.5), Some(0.25)]);
        t.times[1] = None;
        let mut req = request(None);
        let r = run(&t, &req).unwrap();
        assert!(matches!(r.opensim_table(), Err(JointError::OpenSimTimes)));
        req.velocity = true;
        assert!(matches!(run(&t, &req), Err(JointError::VelocityTimes)));
        let t = trial(&[None, Some(f64::NAN)]);
        let r = run(&t, &request(None)).unwrap();
        assert_eq!(
            r.summary(),
            [
                "1 of 2 frame(s) missing a marker",
                "1 of 2 frame(s) refused by the segment geometry (1 distal, first frame 2: marker 2 of the segment coincides with its origin (marker 1), so it gives no axis direction)"
            ]
        );
        assert!(matches!(
            r.check_yield(),
            Err(JointError::NoAngle { frames: 2 })
        ));
    }

    #[test]
    fn json_strings_are_escaped() {
        assert_eq!(json_string("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
        assert_eq!(json_number(-0.0), "0");
        assert_eq!(json_number(f64::NAN), "null");
    }
}
