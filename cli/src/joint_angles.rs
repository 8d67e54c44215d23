//! `rotseq joint-angles`: the command line over `rotseq_mocap` (arguments in, CSV and SVG out).
//!
//! Reading the trajectories, the segment frames and the joint angles
//! T_c = R_dist^T R_prox (eq. 1.15) of every frame are `rotseq_mocap`'s;
//! this module parses the arguments, writes the CSV, draws the plot and
//! reports on stderr.

use crate::plot;
use clap::Args;
use rotseq::{Axis, SequenceKind};
use rotseq_mocap::joint::TrialFrame;
use rotseq_mocap::markers::{self, Trial};
use rotseq_mocap::trial::{Segment, trial_angles_with_progress};
use rotseq_mocap::{Construction, Preset};
use std::fmt::Write as _;
use std::fs::File;
use std::io::{self, BufWriter, ErrorKind, IsTerminal, Write};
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

FILE is a C3D file (`.c3d`) or a CSV of trajectories with columns
LABEL_x,LABEL_y,LABEL_z (and optionally `frame` and `time`). A frame in
which a needed marker is missing (C3D: residual word negative; CSV: empty or
NaN cell) keeps its row with empty angles and lock `missing`; the number of
such frames is reported on stderr. Nothing is interpolated, nothing dropped.";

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
        required_unless_present = "preset",
        conflicts_with = "preset"
    )]
    sequence: Option<String>,
    /// A preset that fixes the sequence, names and signs the angles (see below)
    #[arg(long, value_name = "NAME")]
    preset: Option<String>,
    /// Proximal segment markers: O,X,Y,Z (four) or O,A,P (three, with --proximal-axes)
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
    /// Write the CSV to this file instead of stdout
    #[arg(long, short, value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Also draw the three angles against time as an SVG
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Frame rate in Hz for a CSV without a `time` column (C3D files carry theirs)
    #[arg(long, value_name = "HZ", value_parser = parse_rate)]
    rate: Option<f64>,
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
) -> Result<Vec<TrialFrame>, Failure> {
    let progress = Progress::new(trial.frames.len());
    let result = trial_angles_with_progress(trial, kind, proximal, distal, |row| {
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
) -> io::Result<()> {
    writeln!(
        out,
        "frame,time,{},{},{},lock",
        conv.names[0], conv.names[1], conv.names[2]
    )?;
    for (row, frame) in angles.iter().enumerate() {
        write!(out, "{},", trial.frames[row])?;
        if let Some(t) = trial.times[row] {
            write!(out, "{t}")?;
        }
        match reported(frame, conv, degrees) {
            Some([a1, a2, a3]) => write!(out, ",{a1},{a2},{a3},")?,
            None => write!(out, ",,,,")?,
        }
        writeln!(out, "{}", lock_label(frame))?;
    }
    out.flush()
}

fn write_output(
    args: &JointAnglesArgs,
    trial: &Trial,
    angles: &[TrialFrame],
    conv: &Convention,
) -> Result<(), Failure> {
    let result = match &args.output {
        Some(path) => {
            let f = File::create(path)
                .map_err(|e| failed(format!("creating {}: {e}", path.display())))?;
            write_csv(
                BufWriter::with_capacity(64 * 1024, f),
                trial,
                angles,
                conv,
                args.degrees,
            )
            .map_err(|e| (e, Some(path.as_path())))
        }
        None => write_csv(
            BufWriter::with_capacity(64 * 1024, io::stdout().lock()),
            trial,
            angles,
            conv,
            args.degrees,
        )
        .map_err(|e| (e, None)),
    };
    match result {
        Ok(()) => Ok(()),
        // A closed stdout (`| head`) is not an error.
        Err((e, None)) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        Err((e, None)) => Err(failed(format!("writing output: {e}"))),
        Err((e, Some(p))) => Err(failed(format!("writing {}: {e}", p.display()))),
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

fn title(
    args: &JointAnglesArgs,
    conv: &Convention,
    proximal: &Segment,
    distal: &Segment,
) -> String {
    let file = args.file.file_name().map_or_else(
        || args.file.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    );
    let what = match conv.preset.and_then(Preset::find) {
        Some(p) => format!("{} ({}), {}", p.name, conv.kind, p.joint),
        None => format!("{} sequence", conv.kind),
    };
    format!(
        "{what}: {} relative to {}, {file}",
        segment_name(distal),
        segment_name(proximal)
    )
}

fn run_inner(args: &JointAnglesArgs) -> Result<(), Failure> {
    let conv = convention(args)?;
    let proximal =
        segment_spec("proximal", &args.proximal, args.proximal_axes.as_deref()).map_err(usage)?;
    let distal =
        segment_spec("distal", &args.distal, args.distal_axes.as_deref()).map_err(usage)?;
    let wanted: Vec<String> = proximal
        .markers
        .iter()
        .chain(&distal.markers)
        .cloned()
        .collect();
    let trial = markers::load(&args.file, &wanted, args.rate).map_err(|e| failed(e.to_string()))?;
    let angles = compute(&trial, conv.kind, &proximal, &distal)?;
    write_output(args, &trial, &angles, &conv)?;
    let missing = angles.iter().filter(|f| f.is_none()).count();
    let locked = angles
        .iter()
        .filter(|f| f.is_some_and(|d| d.lock.is_locked()))
        .count();
    let mut err = io::stderr().lock();
    if missing > 0 {
        let _ = writeln!(
            err,
            "{missing} of {} frame(s) missing a marker: written with empty angles and lock `missing`",
            angles.len()
        );
    }
    if locked > 0 {
        let _ = writeln!(
            err,
            "{locked} frame(s) at gimbal lock: a3 set to 0, a1 holds the combination in the lock column"
        );
    }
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
        })
        .map_err(|e| failed(format!("drawing {}: {e}", path.display())))?;
        write_file(path, svg.as_bytes())?;
    }
    Ok(())
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    std::fs::write(path, bytes).map_err(|e| failed(format!("writing {}: {e}", path.display())))
}

/// `rotseq joint-angles`: 0 on success (and on a closed stdout), 1 for
/// unreadable input or an I/O error, 2 for a usage error.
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
        ] {
            assert!(segment_spec("distal", m, a).is_err(), "{m} {a:?}");
        }
    }

    #[test]
    fn help_lists_every_preset() {
        let help = after_help();
        for p in Preset::ALL {
            let row = format!("  {:14}  {}  {}", p.name, p.kind, p.joint);
            assert!(help.contains(&row), "{row}");
        }
        assert!(
            help.contains(
                "pig-left-hip    YXZ  left thigh relative to pelvis; reports -a1, -a2, -a3"
            )
        );
    }

    #[test]
    fn rate_parser() {
        assert_eq!(parse_rate("120"), Ok(120.0));
        assert!(parse_rate("0").is_err());
        assert!(parse_rate("-1").is_err());
        assert!(parse_rate("inf").is_err());
    }
}
