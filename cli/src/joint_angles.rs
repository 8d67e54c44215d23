//! `rotseq joint-angles`: the command line over `rotseq_mocap` (arguments in, CSV and SVG out).
//!
//! Reading the trajectories, the segment frames and the joint angles
//! T_c = R_dist^T R_prox (eq. 1.15) of every frame are `rotseq_mocap`'s;
//! this module parses the arguments, writes the CSV, draws the plot and
//! reports on stderr.

use crate::joint_trials::{self, Proximal};
use crate::output::Outputs;
use crate::plot;
use clap::Args;
use rotseq::{Axis, SequenceKind};
use rotseq_mocap::joint::TrialFrame;
use rotseq_mocap::markers::{self, MarkerError, Trial};
use rotseq_mocap::trial::{Refusal, Segment, TrialAngles, trial_angles_lenient};
use rotseq_mocap::{Construction, Preset};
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
preset when one is used).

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
their closest approach to gimbal lock over the trial (a Markdown table).";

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
    --distal RFEO,RFEA,RFEL,RFEP --degrees --plot right-hip.svg";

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
        if p.signs != [1.0; 3] {
            let signed = [0, 1, 2].map(|i| {
                let sign = if p.signs[i] < 0.0 { "-" } else { "" };
                format!("{sign}a{}", i + 1)
            });
            let _ = write!(help, "; reports {}", signed.join(", "));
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
    /// Marker trajectories: a C3D file, or a CSV with LABEL_x,LABEL_y,LABEL_z columns
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// Sequence: three axis letters in order of application (ZXY, yxy, ...)
    #[arg(
        long,
        value_name = "SEQ",
        required_unless_present_any = ["preset", "compare_sequences"],
        conflicts_with = "preset"
    )]
    sequence: Option<String>,
    /// A preset that fixes the sequence, names and signs the angles (see below)
    #[arg(long, value_name = "NAME")]
    preset: Option<String>,
    /// Proximal segment markers: O,X,Y,Z (four) or O,A,P (three, with --proximal-axes); or `lab`, or `progression` (the walking direction)
    #[arg(long, value_name = "MARKERS")]
    proximal: String,
    /// Distal segment markers: O,X,Y,Z (four) or O,A,P (three, with --distal-axes)
    #[arg(long, value_name = "MARKERS")]
    distal: String,
    /// Three-marker proximal segment: the axis through A and the second axis of P's plane
    #[arg(long, value_name = "AXIS,PLANE")]
    proximal_axes: Option<String>,
    /// Three-marker distal segment: the axis through A and the second axis of P's plane
    #[arg(long, value_name = "AXIS,PLANE")]
    distal_axes: Option<String>,
    /// Angles in degrees (default radians)
    #[arg(long)]
    degrees: bool,
    /// Write the CSV to this file instead of stdout (`-`: stdout; a device or FIFO is written directly)
    #[arg(long, short, value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Also draw the three angles against time as an SVG (`-`: stdout, with --output FILE)
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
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
    plot_velocity: Option<PathBuf>,
    /// Rank the 12 sequences by closest approach to gimbal lock over the trial (Markdown table instead of the CSV)
    #[arg(long, conflicts_with_all = ["velocity", "continuous"])]
    compare_sequences: bool,
    /// Read a truncated file (a C3D with fewer frames than its header says, a CSV cut inside its last row): write the whole frames present, with a warning, and exit 0
    #[arg(long)]
    allow_partial: bool,
    /// A frame whose markers fix no segment frame is an error (exit 1), not a `missing` row
    #[arg(long)]
    strict: bool,
}

/// A finite, positive rate.
fn parse_rate(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(r) if r.is_finite() && r > 0.0 => Ok(r),
        Ok(_) => Err("the rate must be finite and positive".into()),
        Err(e) => Err(format!("not a number: {e}")),
    }
}

/// Exit status of a usage error.
const USAGE_ERROR: u8 = 2;

/// A failure: the message (without `error: `) and the exit status.
struct Failure(String, u8);

fn usage(msg: String) -> Failure {
    Failure(msg, USAGE_ERROR)
}

fn failed(msg: String) -> Failure {
    Failure(msg, 1)
}

fn axis(s: &str) -> Option<Axis> {
    match s.trim() {
        "x" | "X" => Some(Axis::X),
        "y" | "Y" => Some(Axis::Y),
        "z" | "Z" => Some(Axis::Z),
        _ => None,
    }
}

/// Parses `--proximal`/`--distal` with its `--...-axes`.
fn segment_spec(which: &str, markers: &str, axes: Option<&str>) -> Result<Segment, String> {
    let list: Vec<String> = markers.split(',').map(|m| m.trim().to_string()).collect();
    if list.iter().any(String::is_empty) {
        return Err(format!(
            "--{which} `{markers}`: an empty marker name; give O,X,Y,Z or O,A,P"
        ));
    }
    let construction = match (list.len(), axes) {
        (4, None) => Construction::AxisPoints,
        (4, Some(_)) => {
            return Err(format!(
                "--{which}-axes is for three-marker segments; --{which} names four markers (O,X,Y,Z)"
            ));
        }
        (3, None) => {
            return Err(format!(
                "--{which} names three markers (O,A,P): say which axis A lies on and which plane P lies in with --{which}-axes AXIS,PLANE, e.g. `z,x`"
            ));
        }
        (3, Some(a)) => {
            let parts: Vec<&str> = a.split(',').collect();
            match parts.as_slice() {
                [p, q] => match (axis(p), axis(q)) {
                    (Some(axis), Some(plane)) if axis != plane => {
                        Construction::ThreePoints { axis, plane }
                    }
                    (Some(_), Some(_)) => {
                        return Err(format!("--{which}-axes `{a}`: the two axes must differ"));
                    }
                    _ => {
                        return Err(format!(
                            "--{which}-axes `{a}`: expected two of x, y, z, like `z,x`"
                        ));
                    }
                },
                _ => {
                    return Err(format!(
                        "--{which}-axes `{a}`: expected two of x, y, z, like `z,x`"
                    ));
                }
            }
        }
        (n, _) => {
            return Err(format!(
                "--{which} names {n} marker(s); give four (O,X,Y,Z) or three (O,A,P with --{which}-axes)"
            ));
        }
    };
    // A label twice fixes no frame in any row: refused before anything is read.
    rotseq_mocap::check_definition(construction, &list)
        .map_err(|e| format!("{which} segment (--{which} {}): {e}", list.join(",")))?;
    Ok(Segment {
        markers: list,
        construction,
    })
}

/// What the angles are called and how they are signed.
#[derive(Clone, Debug)]
struct Convention {
    /// The sequence.
    pub kind: SequenceKind,
    /// Column names of a1, a2, a3.
    pub names: [String; 3],
    /// Signs applied to a1, a2, a3.
    pub signs: [f64; 3],
    /// The preset's name, if any.
    pub preset: Option<&'static str>,
}

fn convention(args: &JointAnglesArgs) -> Result<Convention, Failure> {
    if let Some(name) = &args.preset {
        let p = Preset::find(name).ok_or_else(|| {
            let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name).collect();
            usage(format!(
                "unknown preset `{name}`; presets: {}",
                names.join(", ")
            ))
        })?;
        return Ok(Convention {
            kind: p.kind,
            names: p.angle_names.map(str::to_string),
            signs: p.signs,
            preset: Some(p.name),
        });
    }
    let seq = args.sequence.as_deref().unwrap_or_default();
    let kind = seq
        .parse::<SequenceKind>()
        .map_err(|e| usage(e.to_string()))?;
    Ok(Convention {
        kind,
        names: ["a1", "a2", "a3"].map(str::to_string),
        signs: [1.0; 3],
        preset: None,
    })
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

    fn new(total: usize) -> Progress {
        Progress {
            total,
            step: (total / 100).max(1),
            on: total >= Self::MIN_ROWS && io::stderr().is_terminal(),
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

/// The joint angles of every row, with progress on a terminal.
fn compute(
    trial: &Trial,
    kind: SequenceKind,
    proximal: &Segment,
    distal: &Segment,
) -> Result<TrialAngles, Failure> {
    let progress = Progress::new(trial.frames.len());
    let result = trial_angles_lenient(trial, kind, proximal, distal, |row| {
        progress.tick(row);
    });
    progress.finish();
    result.map_err(|e| failed(e.to_string()))
}

/// The reported angles of one row: signs applied, in the chosen unit.
fn reported(frame: &TrialFrame, conv: &Convention, degrees: bool) -> Option<[f64; 3]> {
    frame.as_ref().map(|d| {
        let raw = if degrees {
            d.angles.to_degrees()
        } else {
            d.angles.to_array()
        };
        [0, 1, 2].map(|i| conv.signs[i] * raw[i])
    })
}

/// The lock column of one row.
fn lock_label(frame: &TrialFrame) -> String {
    match frame {
        Some(d) => d.lock.label(),
        None => "missing".into(),
    }
}

/// Writes the CSV: header, then one row per frame.
fn write_csv<W: Write>(
    mut out: W,
    trial: &Trial,
    angles: &[TrialFrame],
    conv: &Convention,
    degrees: bool,
    velocity: Option<&[Option<joint_trials::JointVelocity>]>,
) -> io::Result<()> {
    write!(
        out,
        "frame,time,{},{},{},lock",
        conv.names[0], conv.names[1], conv.names[2]
    )?;
    if velocity.is_some() {
        write!(out, ",{}", joint_trials::VELOCITY_COLUMNS.join(","))?;
    }
    writeln!(out)?;
    for (row, frame) in angles.iter().enumerate() {
        write!(out, "{},", trial.frames[row])?;
        if let Some(t) = trial.times[row] {
            write!(out, "{t}")?;
        }
        match reported(frame, conv, degrees) {
            // + 0.0: no -0 in the output.
            Some([a1, a2, a3]) => write!(out, ",{},{},{},", a1 + 0.0, a2 + 0.0, a3 + 0.0)?,
            None => write!(out, ",,,,")?,
        }
        write!(out, "{}", lock_label(frame))?;
        if let Some(w) = velocity {
            write!(out, "{}", joint_trials::velocity_cells(&w[row], degrees))?;
        }
        writeln!(out)?;
    }
    out.flush()
}

/// Reads the trial; a truncated C3D is an error, or with --allow-partial
/// a warning and the frames present.
fn load_trial(args: &JointAnglesArgs, wanted: &[String]) -> Result<Trial, Failure> {
    let e = match markers::load(&args.file, wanted, args.rate) {
        Ok(t) => return Ok(t),
        Err(e) => e,
    };
    let msg = e.to_string();
    match e {
        MarkerError::Truncated { partial, .. } | MarkerError::CsvCut { partial, .. }
            if args.allow_partial =>
        {
            let _ = writeln!(
                io::stderr(),
                "warning: {msg}; --allow-partial: writing the frames present"
            );
            Ok(*partial)
        }
        MarkerError::Truncated { .. } | MarkerError::CsvCut { .. } => Err(failed(format!(
            "{msg}; nothing written (--allow-partial writes the frames present)"
        ))),
        _ => Err(failed(msg)),
    }
}

/// The stderr summary of the refused frames: how many, and per segment and
/// reason the count and the first such frame.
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
                markers::quote(&r.error.to_string(), 120)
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

/// The input file's name as the plots' captions show it.
fn file_label(args: &JointAnglesArgs) -> String {
    args.file.file_name().map_or_else(
        || args.file.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    )
}

fn title(
    args: &JointAnglesArgs,
    conv: &Convention,
    proximal: &Proximal,
    distal: &Segment,
) -> String {
    let file = file_label(args);
    let what = match conv.preset.and_then(Preset::find) {
        Some(p) => format!("{} ({}), {}", p.name, conv.kind, p.joint),
        None => format!("{} sequence", conv.kind),
    };
    let proximal = match proximal {
        Proximal::Segment(p) => segment_name(p),
        Proximal::Reference(_) => proximal.name().unwrap_or_default().to_string(),
    };
    let continuous = if args.continuous { " (continuous)" } else { "" };
    format!(
        "{what}: {} relative to {proximal}, {file}{continuous}",
        segment_name(distal),
    )
}

fn run_inner(args: &JointAnglesArgs) -> Result<(), Failure> {
    let conv = match (args.compare_sequences, &args.preset, &args.sequence) {
        // The comparison needs no sequence; one given is checked all the same.
        (true, None, None) => None,
        _ => Some(convention(args)?),
    };
    let proximal = proximal_spec(args)?;
    let distal =
        segment_spec("distal", &args.distal, args.distal_axes.as_deref()).map_err(usage)?;
    let wanted: Vec<String> = proximal
        .markers()
        .iter()
        .chain(&distal.markers)
        .cloned()
        .collect();
    // Before anything is read or written: every output checked (not the
    // input, not each other, not a directory, its directory writable) and
    // opened; the CSV (or the comparison) goes to stdout without --output.
    let mut requests: Vec<(&str, Option<&Path>)> = vec![("--output", args.output.as_deref())];
    for (flag, p) in [
        ("--plot", &args.plot),
        ("--plot-velocity", &args.plot_velocity),
    ] {
        if let Some(p) = p {
            requests.push((flag, Some(p.as_path())));
        }
    }
    let outputs = Outputs::prepare(Some(&args.file), &requests).map_err(failed)?;
    let trial = load_trial(args, &wanted)?;
    let Some(conv) = conv else {
        return write_comparison(args, outputs, &trial, &proximal, &distal);
    };
    let TrialAngles {
        mut angles,
        refused,
    } = match &proximal {
        Proximal::Segment(p) => compute(&trial, conv.kind, p, &distal)?,
        Proximal::Reference(r) => rotseq_mocap::frames::trial_angles_in_lenient(
            &trial,
            conv.kind,
            *r,
            rotseq_mocap::frames::Up::default(),
            &distal,
        )
        .map_err(|e| failed(e.to_string()))?,
    };
    if args.strict
        && let Some(r) = refused.first()
    {
        let markers = match r.side {
            rotseq_mocap::trial::Side::Proximal => proximal.markers(),
            rotseq_mocap::trial::Side::Distal => &distal.markers,
        };
        return Err(failed(format!(
            "frame {}: {} segment ({}): {} (--strict; {} of {} frame(s) refused, nothing written)",
            r.frame,
            r.side,
            markers.join(","),
            r.error,
            refused.len(),
            angles.len()
        )));
    }
    if args.continuous {
        rotseq::continuity::make_continuous_trial(&mut angles);
    }
    let velocity = if args.velocity {
        Some(joint_trials::velocity(&trial, &proximal, &distal).map_err(failed)?)
    } else {
        None
    };
    let missing = angles.iter().filter(|f| f.is_none()).count() - refused.len();
    let locked = angles
        .iter()
        .filter(|f| f.is_some_and(|d| d.lock.is_locked()))
        .count();
    // Nothing is written when no frame yields an angle (the error below).
    let none = angles.iter().all(Option::is_none);
    let written = if none {
        ""
    } else {
        ": written with empty angles and lock `missing`"
    };
    let mut err = io::stderr().lock();
    if missing > 0 {
        let _ = writeln!(
            err,
            "{missing} of {} frame(s) missing a marker{written}",
            angles.len()
        );
    }
    if !refused.is_empty() {
        let _ = writeln!(err, "{}", refusal_summary(&refused, angles.len(), written));
    }
    if locked > 0 {
        let a3 = if args.continuous {
            "a3 kept from the previous frame"
        } else {
            "a3 set to 0"
        };
        let _ = writeln!(
            err,
            "{locked} frame(s) at gimbal lock: {a3}, a1 holds the combination in the lock column"
        );
    }
    drop(err);
    // A run that computes nothing is not a success a script could mistake
    // for one: nothing is written.
    if none {
        return Err(failed(if angles.is_empty() {
            "the trial has no frames; nothing written".into()
        } else {
            format!(
                "no frame yields an angle: all {} frame(s) are missing a marker or refused by the segment geometry; nothing written",
                angles.len()
            )
        }));
    }
    let mut plot_svg = None;
    if let Some(path) = &args.plot {
        let x_is_time = trial.times.iter().all(Option::is_some);
        let svg = plot::svg(&plot::Series {
            title: title(args, &conv, &proximal, &distal),
            names: conv.names.clone(),
            unit: if args.degrees { "degrees" } else { "radians" },
            x: trial
                .times
                .iter()
                .zip(&trial.frames)
                .map(|(t, &f)| match t {
                    Some(t) if x_is_time => *t,
                    _ => f as f64,
                })
                .collect(),
            x_is_time,
            angles: angles
                .iter()
                .map(|f| reported(f, &conv, args.degrees))
                .collect(),
            locked: angles
                .iter()
                .map(|f| f.is_some_and(|d| d.lock.is_locked()))
                .collect(),
            continuous: args.continuous,
            velocity: false,
        })
        .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        plot_svg = Some(svg);
    }
    let mut velocity_svg = None;
    if let (Some(path), Some(w)) = (&args.plot_velocity, &velocity) {
        let svg = velocity_plot(args, &trial, &conv, &proximal, &distal, w)
            .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        velocity_svg = Some(svg);
    }
    // Everything is computed: write the outputs, and only then replace the
    // old files.
    outputs
        .commit(|_, flag, w| match flag {
            "--output" => write_csv(w, &trial, &angles, &conv, args.degrees, velocity.as_deref()),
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

/// `--proximal`: `lab`, `progression`, or a segment's markers.
fn proximal_spec(args: &JointAnglesArgs) -> Result<Proximal, Failure> {
    match Proximal::reference(&args.proximal) {
        Some(_) if args.proximal_axes.is_some() => Err(usage(format!(
            "--proximal-axes is for a three-marker segment; --proximal {} is a reference frame",
            args.proximal.trim()
        ))),
        Some(r) => Ok(Proximal::Reference(r)),
        None => segment_spec("proximal", &args.proximal, args.proximal_axes.as_deref())
            .map(Proximal::Segment)
            .map_err(usage),
    }
}

/// The rows' x values for a plot: times when every row has one.
fn plot_x(trial: &Trial) -> (Vec<f64>, bool) {
    let x_is_time = trial.times.iter().all(Option::is_some);
    let x = trial
        .times
        .iter()
        .zip(&trial.frames)
        .map(|(t, &f)| match t {
            Some(t) if x_is_time => *t,
            _ => f as f64,
        })
        .collect();
    (x, x_is_time)
}

/// `--plot-velocity`: the three components in distal coordinates.
fn velocity_plot(
    args: &JointAnglesArgs,
    trial: &Trial,
    conv: &Convention,
    proximal: &Proximal,
    distal: &Segment,
    w: &[Option<joint_trials::JointVelocity>],
) -> Result<String, String> {
    let (x, x_is_time) = plot_x(trial);
    let k = if args.degrees {
        180.0 / std::f64::consts::PI
    } else {
        1.0
    };
    plot::svg(&plot::Series {
        title: velocity_title(args, conv, proximal, distal),
        names: ["w_distal_x", "w_distal_y", "w_distal_z"].map(String::from),
        unit: if args.degrees { "deg/s" } else { "rad/s" },
        x,
        x_is_time,
        angles: w
            .iter()
            .map(|w| w.map(|w| [0, 1, 2].map(|i| k * w.distal[i])))
            .collect(),
        locked: vec![false; w.len()],
        continuous: false,
        velocity: true,
    })
}

/// The velocity plot's caption: what moves relative to what, in whose
/// coordinates.
fn velocity_title(
    args: &JointAnglesArgs,
    conv: &Convention,
    proximal: &Proximal,
    distal: &Segment,
) -> String {
    let file = file_label(args);
    let what = match conv.preset.and_then(Preset::find) {
        Some(p) => p.joint.to_string(),
        None => {
            let prox = match proximal {
                Proximal::Segment(p) => segment_name(p),
                Proximal::Reference(_) => proximal.name().unwrap_or_default().to_string(),
            };
            format!("{} relative to {prox}", segment_name(distal))
        }
    };
    format!("angular velocity, distal coordinates: {what}, {file}")
}

/// `--compare-sequences`: the ranking as a Markdown table (stdout or
/// --output), and with --plot the summary figure.
fn write_comparison(
    args: &JointAnglesArgs,
    outputs: Outputs,
    trial: &Trial,
    proximal: &Proximal,
    distal: &Segment,
) -> Result<(), Failure> {
    let reports = joint_trials::compare(trial, proximal, distal).map_err(failed)?;
    let table = rotseq_mocap::compare::markdown(&reports);
    let mut plot_svg = None;
    if let Some(path) = &args.plot {
        let file = file_label(args);
        let prox = match proximal {
            Proximal::Segment(p) => segment_name(p),
            Proximal::Reference(_) => proximal.name().unwrap_or_default().to_string(),
        };
        let svg = plot::compare_svg(
            &format!(
                "sequences compared: {} relative to {prox}, {file}",
                segment_name(distal)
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

/// `rotseq joint-angles`: 0 on success (and on a closed stdout), 1 for
/// unreadable input, an I/O error or a run in which no frame yields an
/// angle, 2 for a usage error (a marker named twice among them).
pub fn run(args: &JointAnglesArgs) -> ExitCode {
    match run_inner(args) {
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
    fn segment_specs() {
        let s = segment_spec("proximal", "A, B,C,D", None).unwrap();
        assert_eq!(s.markers, ["A", "B", "C", "D"]);
        assert_eq!(s.construction, Construction::AxisPoints);
        let s = segment_spec("distal", "A,B,C", Some("z,X")).unwrap();
        assert_eq!(
            s.construction,
            Construction::ThreePoints {
                axis: Axis::Z,
                plane: Axis::X
            }
        );
        for (m, a) in [
            ("A,B,C", None),
            ("A,B,C,D", Some("x,y")),
            ("A,B", None),
            ("A,,C,D", None),
            ("A,B,C", Some("x,x")),
            ("A,B,C", Some("x")),
            ("A,B,C", Some("w,x")),
            ("A,B,A,D", None),
            ("A,B,B", Some("z,x")),
        ] {
            assert!(segment_spec("distal", m, a).is_err(), "{m} {a:?}");
        }
    }

    #[test]
    fn a_marker_named_twice_is_one_line_naming_the_segment_and_the_marker() {
        let e = segment_spec("proximal", "PELO,PELO, PELL,PELP", None).unwrap_err();
        assert_eq!(
            e,
            "proximal segment (--proximal PELO,PELO,PELL,PELP): marker `PELO` is named twice (markers 1 and 2); the segment's frame needs different markers"
        );
    }

    #[test]
    fn help_lists_every_preset() {
        let help = after_help();
        for p in Preset::ALL {
            let row = format!("  {:16}  {}  {}", p.name, p.kind, p.joint);
            assert!(help.contains(&row), "{row}");
        }
        assert!(help.contains(
            "pig-left-hip      YXZ  left thigh relative to pelvis; reports -a1, -a2, -a3"
        ));
    }

    #[test]
    fn rate_parser() {
        assert_eq!(parse_rate("120"), Ok(120.0));
        assert!(parse_rate("0").is_err());
        assert!(parse_rate("-1").is_err());
        assert!(parse_rate("inf").is_err());
    }
}
