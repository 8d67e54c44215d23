//! `rotseq joint-angles`: the command line over `rotseq_mocap` (arguments in, CSV, MOT, STO, JSON and SVG out).
//!
//! The way of the data is one trip: the arguments become a
//! [`JointRequest`] (parsed by `rotseq_mocap::request`), the trial is read,
//! `rotseq_mocap::pipeline::run` computes the [`JointResult`], and the
//! result's own writers write it. This module only turns arguments into the
//! request, names the outputs, draws the plots and reports on stderr;
//! `joint_trials.rs` runs it over several files.

use crate::output::Outputs;
use crate::plot;
use clap::{Args, ValueEnum};
use rotseq_mocap::markers::{self, MarkerError, Trial};
use rotseq_mocap::model::{self, ModelResult};
use rotseq_mocap::opensim::OpenSimKind;
use rotseq_mocap::pipeline::{self, JointError, JointResult};
use rotseq_mocap::presets::Measure;
use rotseq_mocap::request::{ArgNames, Convention, JointRequest, Proximal, parse_segment};
use rotseq_mocap::trial::{Segment, Side};
use rotseq_mocap::{Preset, frames::Reference};
use std::fmt::Write as _;
use std::io::{self, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// `joint-angles --help`.
pub const ABOUT: &str = "\
Joint angles from marker trajectories. Builds the proximal and distal
segment frames in every frame of FILE, forms the joint's frame rotation
T_c = R_dist^T R_prox (eq. 1.15) and decomposes it, frame/intrinsic, in
--sequence or in the sequence of --preset. Writes CSV: a header, then
`frame,time,a1,a2,a3,lock` per frame (the angle columns are named after the
preset when one is used). --format mot|sto writes an OpenSim motion or
storage file (time and the angle columns, NaN for a missing frame), json
one JSON document (the angles, raw a1..a3, lock and T_c of every frame);
the default is chosen by --output's extension (.mot, .sto, .json, else
CSV).

Several FILEs: with --output-dir DIR each is written to DIR/<stem>.<ext>
(ext from --format, csv by default), in parallel, each exactly as a run on
that FILE alone would write it; a file that fails is named on stderr,
leaves nothing in DIR and makes the exit status 1, the others are still
written. Two FILEs with the same stem are refused before anything runs;
--plot and --plot-velocity draw one trial and are refused with
--output-dir.

FILE is a C3D file or a CSV of trajectories with columns
LABEL_x,LABEL_y,LABEL_z (and optionally `frame` and `time`): a name ending
`.c3d` is read as C3D, `.csv` or `.txt` as CSV; any other name as CSV if it
starts with text, as C3D if it starts with a C3D header (see
docs/JOINT_ANGLES.md). A frame in which a needed marker is missing (C3D:
residual word negative; CSV: empty or NaN cell), or whose markers fix no
segment frame (coincident, collinear), keeps its row with empty angles and
lock `missing`; the numbers of such frames are reported on stderr (with
--strict a refused frame is an error). Nothing is interpolated, nothing
dropped. A C3D file with fewer frames than its header says, or a CSV cut
inside its last row, is an error unless --allow-partial. A run in which
no frame yields an angle exits 1 and writes nothing; a segment that names
a marker twice is refused before FILE is read.

Outputs (--output, --plot, --plot-velocity): `-` is stdout. Every output
is checked before FILE is read (a directory, an output that is the input
or another output, two outputs on stdout are refused). A regular file is
written to a temporary file and renamed into place only when all outputs
are complete; a device, FIFO or /dev/stdout is written directly after the
regular outputs are complete and before they are renamed, and its write
errors are errors.

Trials: --continuous gives each frame the solution nearest the previous
frame (angles run on past +-180 and through gimbal lock, where a3 keeps
its previous value); --velocity adds the joint angular velocity (central
differences of R_prox^T R_dist) in distal and proximal coordinates;
--proximal lab or progression measures the distal segment against the lab
axes or the walking direction (Plug-in Gait's pelvis angles);
--compare-sequences prints, instead of the CSV, the 12 sequences ranked by
their closest approach to gimbal lock over the trial (a Markdown table).

Model: --model plug-in-gait (no --proximal/--distal) writes every Vicon
Plug-in Gait angle output whose segments' bone markers (<SEG>O, <SEG>A,
<SEG>L, <SEG>P) are in FILE, as columns `frame,time,<NAME>_x,<NAME>_y,
<NAME>_z,...` with Vicon's names in Vicon's order (LHipAngles, RHipAngles,
..., RHeadAngles), each computed with its pig-* preset; an output whose
segments are absent is left out and named on stderr, a frame missing a
marker leaves that output's cells empty. --plot draws the report page: a
panel per joint and plane, left and right overlaid (docs/JOINT_ANGLES.md).";

/// The marker lists, after the options (the presets follow: [`after_help`]).
const SEGMENTS_HELP: &str = "\
Segments:
  Four markers O,X,Y,Z   the origin and a point on each positive axis; the
                         frame is the rotation nearest (polar decomposition)
                         to the three normalised directions X-O, Y-O, Z-O.
  Three markers O,A,P    with --proximal-axes/--distal-axes AXIS,PLANE (e.g.
                         `z,x`): A lies on the positive AXIS, P in the plane
                         of AXIS and PLANE on PLANE's positive side; the frame
                         is completed by cross products.

Lock column: `none`; at gimbal lock the singular middle angle and the
combination a1 then holds (`pi/2:sum`, `0:sum`, ...; a3 is set to 0);
`missing` when a marker is.

";

/// The example, after the presets.
const EXAMPLE_HELP: &str = "\
Example (the right hip of the c3d.org Plug-in Gait sample, equal to Vicon's
RHipAngles):
  rotseq joint-angles tests/data/c3d-org-sample03/gait-pig-nz.c3d \\
    --preset pig-right-hip --proximal PELO,PELA,PELL,PELP \\
    --distal RFEO,RFEA,RFEL,RFEP --degrees --plot right-hip.svg
Every Plug-in Gait output of a full-body trial, with its report page:
  rotseq joint-angles tests/data/pycgm-full-body/static-trial.c3d \\
    --model plug-in-gait --degrees --output angles.csv --plot report.svg";

/// What `joint-angles --help` shows after the options: the segments, every
/// preset of [`Preset::ALL`] (generated, so the list cannot fall behind the
/// table), then the example.
pub fn after_help() -> String {
    let mut help = format!(
        "{SEGMENTS_HELP}\
         Presets (--preset NAME; ISB: Wu et al. 2002, 2005; pig-*: Vicon's Plug-in\n\
         Gait, with its clinical signs):\n"
    );
    let width = Preset::ALL.iter().map(|p| p.name.len()).max().unwrap_or(0);
    for p in Preset::ALL {
        let _ = write!(help, "  {:width$}  {}  {}", p.name, p.kind, p.joint);
        if p.kind.is_euler() {
            // Euler sequences lock where sin a2 = 0.
            let _ = write!(help, "; locks at {} = 0 or 180", p.angle_names[1]);
        }
        if let Some(mapping) = p.mapping_text() {
            let what = match p.measure {
                Measure::Decomposition => "",
                Measure::ZAxes => " (a1 the angle between the z axes, a2 = a3 = 0)",
            };
            let _ = write!(help, "; reports {mapping}{what}");
        }
        help.push('\n');
    }
    help.push('\n');
    help.push_str(EXAMPLE_HELP);
    help
}

/// Arguments of `joint-angles`.
#[derive(Debug, Args)]
pub struct JointAnglesArgs {
    /// Marker trajectories: a C3D or TRC file, or a CSV with LABEL_x,LABEL_y,LABEL_z columns (several with --output-dir)
    #[arg(value_name = "FILE", required = true, num_args = 1..)]
    pub(crate) files: Vec<PathBuf>,
    /// Sequence: three axis letters in order of application (ZXY, yxy, ...)
    #[arg(
        long,
        value_name = "SEQ",
        required_unless_present_any = ["preset", "compare_sequences", "model"],
        conflicts_with = "preset"
    )]
    sequence: Option<String>,
    /// A preset that fixes the sequence, names and signs the angles (see below)
    #[arg(long, value_name = "NAME")]
    preset: Option<String>,
    /// Proximal segment markers: O,X,Y,Z (four) or O,A,P (three, with --proximal-axes); or `lab`, or `progression` (the walking direction)
    #[arg(long, value_name = "MARKERS", required_unless_present = "model")]
    proximal: Option<String>,
    /// Distal segment markers: O,X,Y,Z (four) or O,A,P (three, with --distal-axes)
    #[arg(long, value_name = "MARKERS", required_unless_present = "model")]
    distal: Option<String>,
    /// Every output of a model instead of one joint: plug-in-gait (Vicon's 26 angle outputs, from the bone markers)
    #[arg(
        long,
        value_enum,
        value_name = "MODEL",
        conflicts_with_all = ["preset", "sequence", "proximal", "distal", "proximal_axes", "distal_axes", "compare_sequences", "velocity", "plot_velocity", "strict"]
    )]
    model: Option<Model>,
    /// Three-marker proximal segment: the axis through A and the second axis of P's plane
    #[arg(long, value_name = "AXIS,PLANE")]
    proximal_axes: Option<String>,
    /// Three-marker distal segment: the axis through A and the second axis of P's plane
    #[arg(long, value_name = "AXIS,PLANE")]
    distal_axes: Option<String>,
    /// Angles in degrees (default radians)
    #[arg(long)]
    degrees: bool,
    /// Write the angles to this file instead of stdout (`-`: stdout; a device or FIFO is written directly); its extension chooses the format
    #[arg(long, short, value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Write each FILE's angles to DIR/<stem>.<ext> (several FILEs, in parallel)
    #[arg(long, value_name = "DIR", conflicts_with = "output")]
    pub(crate) output_dir: Option<PathBuf>,
    /// Output format (default: from --output's extension, .mot, .sto, .json, else csv)
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub(crate) format: Option<Format>,
    /// Also draw the three angles against time as an SVG (`-`: stdout, with --output FILE)
    #[arg(long, value_name = "FILE.svg")]
    pub(crate) plot: Option<PathBuf>,
    /// Frame rate in Hz for a CSV without a `time` column (C3D files carry theirs)
    #[arg(long, value_name = "HZ", value_parser = parse_rate)]
    rate: Option<f64>,
    /// Each frame's angles nearest the previous frame's (continuous past +-180 and through lock)
    #[arg(long)]
    continuous: bool,
    /// Add the joint angular velocity columns w_distal_{x,y,z}, w_proximal_{x,y,z} (rad/s, or deg/s with --degrees)
    #[arg(long)]
    velocity: bool,
    /// Draw the angular velocity against time as an SVG (with --velocity; `-`: stdout)
    #[arg(long, value_name = "FILE.svg", requires = "velocity")]
    pub(crate) plot_velocity: Option<PathBuf>,
    /// Rank the 12 sequences by closest approach to gimbal lock over the trial (Markdown table instead of the angles)
    #[arg(long, conflicts_with_all = ["velocity", "continuous", "format"])]
    pub(crate) compare_sequences: bool,
    /// Read a truncated file (a C3D with fewer frames than its header says, a CSV cut inside its last row): write the whole frames present, with a warning, and exit 0
    #[arg(long)]
    allow_partial: bool,
    /// A frame whose markers fix no segment frame is an error (exit 1), not a `missing` row
    #[arg(long)]
    strict: bool,
}

/// A model of `--model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Model {
    /// Vicon's Plug-in Gait: its 26 angle outputs
    PlugInGait,
}

/// What the angles are written as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// `frame,time,<angles>,lock[,velocity]`
    Csv,
    /// OpenSim motion file
    Mot,
    /// OpenSim storage file
    Sto,
    /// One JSON document
    Json,
}

impl Format {
    /// The format an output name asks for: `.mot`, `.sto`, `.json` (any
    /// case), else CSV.
    pub fn of_path(path: Option<&Path>) -> Format {
        let ext = path
            .and_then(Path::extension)
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("mot") => Format::Mot,
            Some("sto") => Format::Sto,
            Some("json") => Format::Json,
            _ => Format::Csv,
        }
    }

    /// The file extension of an output in `--output-dir`.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::Mot => "mot",
            Format::Sto => "sto",
            Format::Json => "json",
        }
    }
}

/// A finite, positive rate.
fn parse_rate(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(r) if r.is_finite() && r > 0.0 => Ok(r),
        Ok(_) => Err("the rate must be finite and positive".into()),
        Err(e) => Err(format!("not a number: {e}")),
    }
}

/// How the pipeline's messages name this command's options.
const CLI_NAMES: ArgNames = ArgNames {
    proximal: "--proximal",
    proximal_axes: "--proximal-axes",
    distal: "--distal",
    distal_axes: "--distal-axes",
    strict: "--strict",
    velocity: "--velocity",
    rate: "--rate HZ",
};

/// Exit status of a usage error.
const USAGE_ERROR: u8 = 2;

/// A failure: the message (without `error: `) and the exit status.
pub(crate) struct Failure(pub String, pub u8);

pub(crate) fn usage(msg: String) -> Failure {
    Failure(msg, USAGE_ERROR)
}

fn failed(msg: String) -> Failure {
    Failure(msg, 1)
}

fn joint_failure(e: JointError) -> Failure {
    failed(e.message(&CLI_NAMES))
}

/// What a run computes, parsed from the arguments before any file is read.
pub(crate) enum Job {
    /// The joint angles of the request.
    Angles(Box<JointRequest>),
    /// `--model plug-in-gait`.
    Model,
    /// `--compare-sequences`.
    Compare {
        /// The proximal side.
        proximal: Proximal,
        /// The distal segment.
        distal: Segment,
    },
}

impl Job {
    /// The markers the trial is read with.
    fn markers(&self) -> Vec<String> {
        match self {
            Job::Angles(r) => r.markers(),
            Job::Model => model::labels(),
            Job::Compare { proximal, distal } => proximal
                .markers()
                .iter()
                .chain(&distal.markers)
                .cloned()
                .collect(),
        }
    }
}

/// The arguments as a [`Job`]: the convention (unknown presets and bad
/// sequences first), then the proximal side, then the distal segment.
pub(crate) fn job(args: &JointAnglesArgs) -> Result<Job, Failure> {
    if args.model.is_some() {
        return Ok(Job::Model);
    }
    let convention = match (args.compare_sequences, &args.preset, &args.sequence) {
        // The comparison needs no sequence; one given is checked all the same.
        (true, None, None) => None,
        _ => Some(
            Convention::parse(args.preset.as_deref(), args.sequence.as_deref())
                .map_err(|e| usage(e.to_string()))?,
        ),
    };
    let spec = |e: rotseq_mocap::request::SpecError| usage(e.message(&CLI_NAMES));
    // clap requires both without --model.
    let required = |flag: &str| usage(format!("{flag} is required (or --model)"));
    let proximal = args
        .proximal
        .as_deref()
        .ok_or_else(|| required("--proximal"))?;
    let distal = args.distal.as_deref().ok_or_else(|| required("--distal"))?;
    let proximal = Proximal::parse(proximal, args.proximal_axes.as_deref()).map_err(spec)?;
    let distal = parse_segment(Side::Distal, distal, args.distal_axes.as_deref()).map_err(spec)?;
    Ok(match convention {
        Some(convention) if !args.compare_sequences => Job::Angles(Box::new(JointRequest {
            degrees: args.degrees,
            continuous: args.continuous,
            velocity: args.velocity,
            strict: args.strict,
            ..JointRequest::new(convention, proximal, distal)
        })),
        _ => Job::Compare { proximal, distal },
    })
}

/// Where one run writes: the angles (or the comparison) and the plots.
pub(crate) struct Destinations<'a> {
    /// `None`: standard output.
    pub output: Option<&'a Path>,
    /// The angles' format.
    pub format: Format,
    pub plot: Option<&'a Path>,
    pub plot_velocity: Option<&'a Path>,
    /// A progress line on a terminal for long trials.
    pub progress: bool,
}

/// Progress on stderr, only when it is a terminal and the trial is long.
struct Progress {
    total: usize,
    step: usize,
    on: bool,
}

impl Progress {
    /// Trials shorter than this finish too fast to need a progress line.
    const MIN_ROWS: usize = 5_000;

    fn new(total: usize, wanted: bool) -> Progress {
        Progress {
            total,
            step: (total / 100).max(1),
            on: wanted && total >= Self::MIN_ROWS && io::stderr().is_terminal(),
        }
    }

    fn tick(&self, done: usize) {
        if self.on && done.is_multiple_of(self.step) {
            let _ = write!(
                io::stderr(),
                "\rjoint-angles: frame {done} of {}",
                self.total
            );
        }
    }

    fn finish(&self) {
        if self.on {
            let _ = write!(io::stderr(), "\r\x1b[K");
        }
    }
}

/// Reads the trial; a truncated file is an error, or with --allow-partial
/// a warning (pushed to `log`) and the frames present.
fn load_trial(
    args: &JointAnglesArgs,
    file: &Path,
    wanted: &[String],
    log: &mut dyn FnMut(String),
) -> Result<Trial, Failure> {
    partial_or_fail(args, markers::load(file, wanted, args.rate), log)
}

/// Reads the trial of a job against the walking direction: its markers
/// and those of [`model::PROGRESSION_MARKERS`], `PELO` and `PELA` the file
/// has (the walker and the pelvis facing direction of Vicon's rule, so a
/// single output is the model's); one of those it lacks is dropped and
/// the file read again.
fn load_progression_trial(
    args: &JointAnglesArgs,
    file: &Path,
    wanted: &[String],
    log: &mut dyn FnMut(String),
) -> Result<Trial, Failure> {
    let mut extra: Vec<String> = model::PROGRESSION_MARKERS
        .iter()
        .chain(&["PELO", "PELA"])
        .map(|s| s.to_string())
        .filter(|m| !wanted.contains(m))
        .collect();
    loop {
        let all: Vec<String> = wanted.iter().chain(&extra).cloned().collect();
        match markers::load(file, &all, args.rate) {
            Err(MarkerError::UnknownLabel { label, .. }) if extra.contains(&label) => {
                extra.retain(|l| *l != label);
            }
            read => return partial_or_fail(args, read, log),
        }
    }
}

/// A read trial, or with --allow-partial the frames of a truncated one
/// (with a warning pushed to `log`), or the failure.
fn partial_or_fail(
    args: &JointAnglesArgs,
    read: Result<Trial, MarkerError>,
    log: &mut dyn FnMut(String),
) -> Result<Trial, Failure> {
    let e = match read {
        Ok(t) => return Ok(t),
        Err(e) => e,
    };
    let msg = e.to_string();
    match e {
        MarkerError::Truncated { partial, .. } | MarkerError::CsvCut { partial, .. }
            if args.allow_partial =>
        {
            log(format!(
                "warning: {msg}; --allow-partial: writing the frames present"
            ));
            Ok(*partial)
        }
        MarkerError::Truncated { .. } | MarkerError::CsvCut { .. } => Err(failed(format!(
            "{msg}; nothing written (--allow-partial writes the frames present)"
        ))),
        _ => Err(failed(msg)),
    }
}

/// Reads the trial for the model ([`model::read_trial`]).
fn load_model_trial(
    args: &JointAnglesArgs,
    file: &Path,
    log: &mut dyn FnMut(String),
) -> Result<Trial, Failure> {
    partial_or_fail(args, model::read_trial(file, args.rate), log)
}

/// `--model plug-in-gait`: every output the trial has, in the format,
/// and with --plot the report page.
fn write_model(
    args: &JointAnglesArgs,
    file: &Path,
    to: &Destinations<'_>,
    outputs: Outputs,
    log: &mut dyn FnMut(String),
) -> Result<(), Failure> {
    let trial = load_model_trial(args, file, log)?;
    if trial.frames.is_empty() {
        return Err(failed("the trial has no frames; nothing written".into()));
    }
    let result = model::run(&trial, args.degrees, args.continuous);
    for line in result.summary() {
        log(line);
    }
    if result.outputs.is_empty() {
        return Err(failed(
            "no Plug-in Gait output: the trial has the bone markers of none of its segments; nothing written".into(),
        ));
    }
    let any = result
        .outputs
        .iter()
        .any(|c| (0..c.result.len()).any(|r| c.result.angles(r).is_some()));
    if !any {
        return Err(failed(format!(
            "no frame yields an angle: all {} frame(s) are missing a marker of every output; nothing written",
            result.len()
        )));
    }
    let mut bytes = Vec::new();
    let table = match to.format {
        Format::Csv => None,
        Format::Json => {
            result
                .write_json(&mut bytes)
                .map_err(|e| failed(e.to_string()))?;
            Some(bytes)
        }
        Format::Mot | Format::Sto => {
            let kind = if to.format == Format::Mot {
                OpenSimKind::Mot
            } else {
                OpenSimKind::Sto
            };
            result
                .write_opensim(&mut bytes, kind, &table_name(file))
                .map_err(|e| failed(e.to_string()))?;
            Some(bytes)
        }
    };
    let mut plot_svg = None;
    if let Some(path) = to.plot {
        let svg = report_plot(file, &result)
            .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        plot_svg = Some(svg);
    }
    outputs
        .commit(|_, flag, w| match flag {
            "--output" => match &table {
                Some(bytes) => w.write_all(bytes),
                None => result.write_csv(w),
            },
            "--plot" => svg_bytes(w, &plot_svg),
            other => Err(io::Error::other(format!("no content for {other}"))),
        })
        .map_err(failed)
}

/// The joints of the report page, top to bottom (the order of clinical
/// gait reports), by Vicon's names without the side and the suffix.
const REPORT_JOINTS: [&str; 13] = [
    "Pelvis",
    "Hip",
    "Knee",
    "Ankle",
    "FootProgress",
    "AbsAnkle",
    "Thorax",
    "Spine",
    "Neck",
    "Head",
    "Shoulder",
    "Elbow",
    "Wrist",
];

/// `--model --plot`: the report page of the outputs computed.
fn report_plot(file: &Path, result: &ModelResult) -> Result<String, String> {
    let n = result.len();
    let x_is_time = result.times.iter().all(Option::is_some);
    let x: Vec<f64> = (0..n)
        .map(|i| match result.times[i] {
            Some(t) if x_is_time => t,
            _ if n > 1 => 100.0 * i as f64 / (n - 1) as f64,
            _ => 0.0,
        })
        .collect();
    let side = |prefix: &str, joint: &str| {
        result.outputs.iter().find(|c| {
            let name = c.output.name;
            name.strip_prefix(prefix)
                .and_then(|rest| rest.strip_prefix(joint))
                .is_some_and(|rest| rest == "Angles" || rest == "Angle")
        })
    };
    let joints = REPORT_JOINTS
        .iter()
        .filter_map(|joint| {
            let (l, r) = (side("L", joint), side("R", joint));
            let any = l.or(r)?;
            let rows = |c: Option<&model::Computed>| {
                c.map(|c| (0..n).map(|i| c.result.angles(i)).collect())
            };
            let name = match *joint {
                "FootProgress" => "Foot progression",
                "AbsAnkle" => "Absolute ankle",
                other => other,
            };
            Some(plot::ReportJoint {
                name: name.to_string(),
                x_only: any.output.preset().measure == Measure::ZAxes,
                left: rows(l),
                right: rows(r),
            })
        })
        .collect();
    let continuous = if result.continuous {
        " (continuous)"
    } else {
        ""
    };
    plot::report_svg(&plot::Report {
        title: format!(
            "Plug-in Gait angles, {}{continuous}: {} output(s)",
            file_label(file),
            result.outputs.len()
        ),
        unit: if result.degrees { "degrees" } else { "radians" },
        x,
        x_is_time,
        joints,
    })
}

/// The OpenSim table's name (its first line): the input's stem where the
/// format allows it, else `joint-angles`.
fn table_name(file: &Path) -> String {
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let fits = !stem.is_empty()
        && !stem.chars().any(char::is_control)
        && !stem.contains('=')
        && !stem.contains("endheader");
    if fits { stem } else { "joint-angles".into() }
}

/// The angles in `format`, rendered before anything is committed (so a
/// table the OpenSim writer refuses writes nothing); `None` for CSV,
/// which is streamed into the output.
fn render(result: &JointResult, format: Format, file: &Path) -> Result<Option<Vec<u8>>, Failure> {
    let mut bytes = Vec::new();
    match format {
        Format::Csv => return Ok(None),
        Format::Json => result
            .write_json(&mut bytes)
            .map_err(|e| failed(e.to_string()))?,
        Format::Mot | Format::Sto => {
            let kind = if format == Format::Mot {
                OpenSimKind::Mot
            } else {
                OpenSimKind::Sto
            };
            result
                .write_opensim(&mut bytes, kind, &table_name(file))
                .map_err(joint_failure)?;
        }
    }
    Ok(Some(bytes))
}

/// One FILE, start to end: outputs checked, trial read, the job run, the
/// outputs written. Lines for stderr (warnings and the summary) go to
/// `log` in order, before the outputs are written; the failure, if any,
/// comes after them.
pub(crate) fn run_file(
    args: &JointAnglesArgs,
    job: &Job,
    file: &Path,
    to: &Destinations<'_>,
    log: &mut dyn FnMut(String),
) -> Result<(), Failure> {
    // Before anything is read or written: every output checked (not the
    // input, not each other, not a directory, its directory writable) and
    // opened; the angles (or the comparison) go to stdout without --output.
    let mut requests: Vec<(&str, Option<&Path>)> = vec![("--output", to.output)];
    for (flag, p) in [("--plot", to.plot), ("--plot-velocity", to.plot_velocity)] {
        if let Some(p) = p {
            requests.push((flag, Some(p)));
        }
    }
    let outputs = Outputs::prepare(Some(file), &requests).map_err(failed)?;
    let request = match job {
        Job::Angles(r) => r,
        Job::Model => return write_model(args, file, to, outputs, log),
        Job::Compare { proximal, distal } => {
            let trial = load_trial(args, file, &job.markers(), log)?;
            return write_comparison(file, to, outputs, &trial, proximal, distal);
        }
    };
    let trial = match request.proximal {
        Proximal::Reference(Reference::Progression) => {
            load_progression_trial(args, file, &job.markers(), log)?
        }
        _ => load_trial(args, file, &job.markers(), log)?,
    };
    let progress = Progress::new(trial.frames.len(), to.progress);
    let result = pipeline::run_with_progress(&trial, request, |row| progress.tick(row));
    progress.finish();
    let result = result.map_err(joint_failure)?;
    for line in result.summary() {
        log(line);
    }
    result.check_yield().map_err(joint_failure)?;
    let table = render(&result, to.format, file)?;
    let mut plot_svg = None;
    if let Some(path) = to.plot {
        let svg = angle_plot(file, request, &result)
            .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        plot_svg = Some(svg);
    }
    let mut velocity_svg = None;
    if let Some(path) = to.plot_velocity {
        let svg = velocity_plot(file, request, &result)
            .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        velocity_svg = Some(svg);
    }
    // Everything is computed: write the outputs, and only then replace the
    // old files.
    outputs
        .commit(|_, flag, w| match flag {
            "--output" => match &table {
                Some(bytes) => w.write_all(bytes),
                None => result.write_csv(w),
            },
            "--plot" => svg_bytes(w, &plot_svg),
            "--plot-velocity" => svg_bytes(w, &velocity_svg),
            other => Err(io::Error::other(format!("no content for {other}"))),
        })
        .map_err(failed)
}

/// Writes an SVG drawn before the commit.
fn svg_bytes(w: &mut dyn Write, svg: &Option<String>) -> io::Result<()> {
    match svg {
        Some(s) => w.write_all(s.as_bytes()),
        None => Err(io::Error::other("the plot was not drawn")),
    }
}

/// A segment's name for the plot: its markers' common prefix (`PEL` for
/// PELO,PELA,PELL,PELP), or the list when they share none.
fn segment_name(spec: &Segment) -> String {
    let first = &spec.markers[0];
    let mut n = first.len();
    for m in &spec.markers[1..] {
        n = n.min(
            first
                .chars()
                .zip(m.chars())
                .take_while(|(a, b)| a == b)
                .map(|(a, _)| a.len_utf8())
                .sum(),
        );
    }
    if n >= 2 {
        format!("{}*", &first[..n])
    } else {
        spec.markers.join(",")
    }
}

/// The proximal side's name in a plot title.
fn proximal_name(proximal: &Proximal) -> String {
    match proximal {
        Proximal::Segment(p) => segment_name(p),
        Proximal::Reference(Reference::Lab) => "the lab axes".into(),
        Proximal::Reference(Reference::Progression) => "the walking direction".into(),
    }
}

/// The input file's name as the plots' captions show it.
fn file_label(file: &Path) -> String {
    file.file_name().map_or_else(
        || file.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    )
}

/// The rows' x values for a plot: times when every row has one.
fn plot_x(result: &JointResult) -> (Vec<f64>, bool) {
    let x_is_time = result.times.iter().all(Option::is_some);
    let x = result
        .times
        .iter()
        .zip(&result.frames)
        .map(|(t, &f)| match t {
            Some(t) if x_is_time => *t,
            _ => f as f64,
        })
        .collect();
    (x, x_is_time)
}

/// `--plot`: the three reported angles against time.
fn angle_plot(file: &Path, request: &JointRequest, result: &JointResult) -> Result<String, String> {
    let conv = &request.convention;
    let what = match &conv.preset {
        Some(p) => format!("{} ({}), {}", p.name, conv.kind, p.joint),
        None => format!("{} sequence", conv.kind),
    };
    let continuous = if request.continuous {
        " (continuous)"
    } else {
        ""
    };
    let title = format!(
        "{what}: {} relative to {}, {}{continuous}",
        segment_name(&request.distal),
        proximal_name(&request.proximal),
        file_label(file)
    );
    let (x, x_is_time) = plot_x(result);
    plot::svg(&plot::Series {
        title,
        names: conv.names.clone(),
        unit: result.unit(),
        x,
        x_is_time,
        angles: (0..result.len()).map(|r| result.angles(r)).collect(),
        locked: (0..result.len()).map(|r| result.is_locked(r)).collect(),
        continuous: request.continuous,
        velocity: false,
    })
}

/// `--plot-velocity`: the three components in distal coordinates.
fn velocity_plot(
    file: &Path,
    request: &JointRequest,
    result: &JointResult,
) -> Result<String, String> {
    let what = match &request.convention.preset {
        Some(p) => p.joint.to_string(),
        None => format!(
            "{} relative to {}",
            segment_name(&request.distal),
            proximal_name(&request.proximal)
        ),
    };
    let (x, x_is_time) = plot_x(result);
    plot::svg(&plot::Series {
        title: format!(
            "angular velocity, distal coordinates: {what}, {}",
            file_label(file)
        ),
        names: ["w_distal_x", "w_distal_y", "w_distal_z"].map(String::from),
        unit: if request.degrees { "deg/s" } else { "rad/s" },
        x,
        x_is_time,
        angles: (0..result.len())
            .map(|r| result.velocity(r).map(|w| [w[0], w[1], w[2]]))
            .collect(),
        locked: vec![false; result.len()],
        continuous: false,
        velocity: true,
    })
}

/// `--compare-sequences`: the ranking as a Markdown table (stdout or
/// --output), and with --plot the summary figure.
fn write_comparison(
    file: &Path,
    to: &Destinations<'_>,
    outputs: Outputs,
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
) -> Result<(), Failure> {
    let reports = pipeline::compare(trial, proximal, distal).map_err(joint_failure)?;
    let table = rotseq_mocap::compare::markdown(&reports);
    let mut plot_svg = None;
    if let Some(path) = to.plot {
        let svg = plot::compare_svg(
            &format!(
                "sequences compared: {} relative to {}, {}",
                segment_name(distal),
                proximal_name(proximal),
                file_label(file)
            ),
            &reports,
        )
        .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        plot_svg = Some(svg);
    }
    outputs
        .commit(|_, flag, w| match flag {
            "--output" => w.write_all(table.as_bytes()),
            "--plot" => svg_bytes(w, &plot_svg),
            other => Err(io::Error::other(format!("no content for {other}"))),
        })
        .map_err(failed)
}

/// One FILE without --output-dir: today's single run.
fn run_single(args: &JointAnglesArgs) -> Result<(), Failure> {
    if args.files.len() > 1 {
        return Err(usage(format!(
            "{} FILEs given: several FILEs need --output-dir DIR (one output per trial)",
            args.files.len()
        )));
    }
    let job = job(args)?;
    let to = Destinations {
        output: args.output.as_deref(),
        format: args
            .format
            .unwrap_or_else(|| Format::of_path(args.output.as_deref())),
        plot: args.plot.as_deref(),
        plot_velocity: args.plot_velocity.as_deref(),
        progress: true,
    };
    run_file(args, &job, &args.files[0], &to, &mut |line| {
        let _ = writeln!(io::stderr(), "{line}");
    })
}

/// `rotseq joint-angles`: 0 on success (and on a closed stdout), 1 for
/// unreadable input, an I/O error or a run in which no frame yields an
/// angle (with --output-dir: for any file that failed), 2 for a usage
/// error (a marker named twice among them).
pub fn run(args: &JointAnglesArgs) -> ExitCode {
    let result = if args.output_dir.is_some() {
        crate::joint_trials::run(args)
    } else {
        run_single(args)
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(msg, code)) => {
            let _ = writeln!(io::stderr(), "error: {msg}");
            ExitCode::from(code)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_errors_name_the_options() {
        let msg = |m: &str, a: Option<&str>| Proximal::parse(m, a).unwrap_err().message(&CLI_NAMES);
        assert_eq!(
            msg("PELO,PELO, PELL,PELP", None),
            "proximal segment (--proximal PELO,PELO,PELL,PELP): marker `PELO` is named twice (markers 1 and 2); the segment's frame needs different markers"
        );
        assert_eq!(
            msg("A,B,C", Some("x,q")),
            "--proximal-axes `x,q`: expected two of x, y, z, like `z,x`"
        );
        assert_eq!(
            msg("lab", Some("x,y")),
            "--proximal-axes is for a three-marker segment; --proximal lab is a reference frame"
        );
        assert_eq!(
            msg("A,B", None),
            "--proximal names 2 marker(s); give four (O,X,Y,Z) or three (O,A,P with --proximal-axes)"
        );
    }

    #[test]
    fn formats_from_extensions() {
        for (name, f) in [
            ("a.mot", Format::Mot),
            ("a.STO", Format::Sto),
            ("dir/a.json", Format::Json),
            ("a.csv", Format::Csv),
            ("a.txt", Format::Csv),
            ("-", Format::Csv),
        ] {
            assert_eq!(Format::of_path(Some(Path::new(name))), f, "{name}");
        }
        assert_eq!(Format::of_path(None), Format::Csv);
        assert_eq!(table_name(Path::new("x/walk 1.c3d")), "walk 1");
        assert_eq!(table_name(Path::new("a=b.c3d")), "joint-angles");
    }

    #[test]
    fn help_lists_every_preset() {
        let help = after_help();
        let width = Preset::ALL.iter().map(|p| p.name.len()).max().unwrap();
        for p in Preset::ALL {
            let row = format!("  {:width$}  {}  {}", p.name, p.kind, p.joint);
            assert!(help.contains(&row), "{row}");
        }
        assert!(help.contains(
            "pig-left-hip                YXZ  left thigh relative to pelvis; reports -a1, -a2, -a3\n"
        ));
        assert!(help.contains(
            "pig-right-ankle             YXZ  right foot relative to tibia; reports -a1 - 90, a3, a2\n"
        ));
        assert!(help.contains("pig-left-shoulder           XYZ  left humerus relative to thorax; reports -a2, a1 - 180, -a3 - 180\n"));
    }

    #[test]
    fn rate_parser() {
        assert_eq!(parse_rate("120"), Ok(120.0));
        assert!(parse_rate("0").is_err());
        assert!(parse_rate("-1").is_err());
        assert!(parse_rate("inf").is_err());
    }
}
