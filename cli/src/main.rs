//! `rotseq`: the derived formulas of the twelve rotation sequences, and
//! streaming compose and decompose on the command line.

mod emit;
mod formula;
mod joint_angles;
mod joint_trials;
mod output;
mod plot;
mod stream;

use clap::{ArgGroup, Args, Parser, Subcommand, ValueEnum};
use rotseq::{Form, FormulaFormat, SequenceKind};
use std::io::{self, BufWriter, ErrorKind, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use stream::{Conversion, Options};

/// Exit status of a usage error (clap's own, and a bad SEQ).
const USAGE_ERROR: u8 = 2;

/// `formula --help`.
const FORMULA_ABOUT: &str = "\
Print the derived formulas of a sequence: the nine matrix entries tIJ, the
inverse (the angles in evaluation order) and the two gimbal-lock cases,
exactly as the library's symbolic engine rendered them. With --all, every
sequence in every form; `--all --format markdown` is docs/FORMULAS.md.
With --rates, the angular velocity, angle-rate and angular-acceleration
formulas of one sequence and form instead.";

/// `compose --help`.
const COMPOSE_ABOUT: &str = "\
Angles to matrices. Reads a1 a2 a3 per line from the FILEs (`-` or none:
stdin) (radians, or degrees
with --degrees) and writes the nine entries of the matrix per line, row-major,
comma-separated, each in the shortest form that parses back to the same f64.";

/// `decompose --help`.
const DECOMPOSE_ABOUT: &str = "\
Matrices to angles. Reads the nine entries of a matrix per line from the
FILEs (`-` or none: stdin), row-major, checks that it is a rotation (finite entries, det M > 0 and
M M^T = I to within --tolerance in every entry) and writes `a1,a2,a3,LOCK`
per line:

  a1,a2,a3  the angles in order of application, radians (degrees with
            --degrees), each in the shortest form that parses back to the
            same f64. Cardan a2 in [-pi/2, pi/2], Euler a2 in [0, pi];
            a1, a3 in (-pi, pi].
  LOCK      `none`, or at gimbal lock the singular middle angle and the
            combination a1 then holds: `pi/2:sum`, `-pi/2:difference`,
            `0:sum`, `pi:difference`, ... (a3 is set to 0).

--continuous: the first line as above; every later line the solution
nearest the previous line's angles (of the two solution sets and their
2 pi shifts), so angles run on past +-pi and the middle angle past its
range limit; at lock a3 keeps the previous line's value and a1 takes the
combination the matrix determines with it (LOCK still says so).";

/// The conventions, shown after every `--help`.
const CONVENTIONS: &str = "\
Conventions:
  SEQ      three axis letters in order of application, any case: XYZ, zxy,
           YXY, ... (neighbouring axes must differ; 6 Cardan + 6 Euler).
  Form     frame (passive) intrinsic by default: T = R3(a3) R2(a2) R1(a1).
           --extrinsic: T = R1(a1) R2(a2) R3(a3).
           --vector: vector (active) rotations V = R^T, A = V1 V2 V3
           (SciPy from_euler(\"XYZ\")); with --extrinsic A = V3 V2 V1
           (SciPy from_euler(\"xyz\")).
  Angles   a1, a2, a3 in order of application (a1 about the first axis),
           radians unless --degrees.
  Matrices row-major: t11 t12 t13 t21 t22 t23 t31 t32 t33.";

/// The input format and error handling, shown after the stream commands'
/// `--help`.
const INPUT_FORMAT: &str = "\
Input: one record per line, from each FILE in turn (`-` is stdin; none:
stdin); diagnostics name the FILE. Numbers are separated by commas
and/or whitespace in any mix (\"1,0,0 0 1 0, 0,0,1\"); one trailing comma is
tolerated, an empty field (leading comma, two commas in a row) is not.
Blank lines and lines whose first non-blank character is '#' are skipped;
Windows line endings are accepted; the last line needs no newline. NaN and
infinite values are refused. Lines are numbered from 1, counting every
line read.

Errors: an invalid line prints `error: line N: ...` on stderr and exits
with status 1 after flushing the output written so far; with
--skip-invalid it prints `skipped: line N: ...`, goes on, ends with
`K line(s) skipped` and exits 0. A closed stdout (e.g. `| head -1`) ends
the program quietly with status 0.";

/// The command line.
#[derive(Debug, Parser)]
#[command(
    name = "rotseq",
    version,
    about = "Euler and Cardan angles of the twelve rotation sequences: formulas, compose, decompose",
    long_about = None,
    after_help = CONVENTIONS,
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Print the derived formulas of a sequence: matrix, inverse, gimbal lock.
    #[command(
        long_about = FORMULA_ABOUT,
        after_help = CONVENTIONS
    )]
    Formula(FormulaArgs),
    /// Angles to matrices: three angles per stdin line, nine entries per output line.
    #[command(
        long_about = COMPOSE_ABOUT,
        after_help = format!("{INPUT_FORMAT}\n\n{CONVENTIONS}"),
        mut_arg("degrees", |a| a.help("Input angles are in degrees (default radians)"))
    )]
    Compose(StreamArgs),
    /// Matrices to angles: nine row-major entries per stdin line, `a1,a2,a3,LOCK` out.
    #[command(
        long_about = DECOMPOSE_ABOUT,
        after_help = format!("{INPUT_FORMAT}\n\n{CONVENTIONS}"),
        mut_arg("degrees", |a| a.help("Output angles in degrees (default radians)"))
    )]
    Decompose(DecomposeArgs),
    /// Joint angles from marker trajectories (C3D, TRC or CSV): CSV, MOT/STO or JSON out, optional SVG plot; many files with --output-dir.
    #[command(
        long_about = joint_angles::ABOUT,
        after_help = joint_angles::after_help()
    )]
    JointAngles(Box<joint_angles::JointAnglesArgs>),
    /// Emit the derived compose and decompose as C, NumPy or MATLAB/Octave code.
    #[command(long_about = emit::ABOUT, after_help = CONVENTIONS)]
    Emit(emit::EmitArgs),
}

/// `--extrinsic` and `--vector`.
#[derive(Debug, Args)]
struct FormFlags {
    /// Extrinsic (fixed axes) instead of intrinsic (moving axes): T = R1 R2 R3
    #[arg(long)]
    extrinsic: bool,
    /// Vector (active) rotations instead of frame (passive) ones: V = R^T
    #[arg(long)]
    vector: bool,
}

impl FormFlags {
    /// The form these flags select.
    fn form(&self) -> Form {
        Form::from_flags(self.vector, self.extrinsic)
    }
}

/// Output format of `formula`.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum Format {
    /// The 14-line text contract: nine `tIJ = ...`, three angle lines, two lock lines
    Text,
    /// LaTeX equations (see --latex-style)
    Latex,
    /// Markdown that reads without any script
    Markdown,
}

/// Notation of the LaTeX format.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum LatexStyle {
    /// `c(\theta)`, `s(\phi)` shorthand
    Shorthand,
    /// `\cos\theta`, `\sin\phi`
    Trig,
}

/// Arguments of `formula`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("which").required(true).args(["seq", "all"])))]
struct FormulaArgs {
    /// Sequence: three axis letters in order of application, any case (XYZ, yxy, ...)
    #[arg(value_name = "SEQ")]
    seq: Option<String>,
    /// Every sequence in every form instead of one
    #[arg(long, conflicts_with_all = ["extrinsic", "vector"])]
    all: bool,
    #[command(flatten)]
    form: FormFlags,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// LaTeX notation (used only with --format latex)
    #[arg(long, value_enum, default_value_t = LatexStyle::Shorthand)]
    latex_style: LatexStyle,
    /// The rate formulas instead: angular velocity in moving and fixed
    /// coordinates, angle rates from omega_moving, angular acceleration and
    /// where they are singular
    #[arg(long, conflicts_with = "all")]
    rates: bool,
}

/// Arguments of `compose`, and the shared part of `decompose`'s. The help
/// of `--degrees` says "input" or "output" per command (`mut_arg` above).
#[derive(Debug, Args)]
struct StreamArgs {
    /// Sequence: three axis letters in order of application, any case (XYZ, yxy, ...)
    #[arg(value_name = "SEQ")]
    seq: String,
    #[command(flatten)]
    form: FormFlags,
    /// Angles in degrees (default radians)
    #[arg(long)]
    degrees: bool,
    /// Report invalid lines and go on instead of stopping at the first
    #[arg(long)]
    skip_invalid: bool,
    /// Input files, read in turn; `-` is stdin (default: stdin)
    #[arg(value_name = "FILE")]
    files: Vec<PathBuf>,
}

impl StreamArgs {
    /// The conversion and options these arguments select, or the SEQ error
    /// (exit status 2).
    fn conversion(&self) -> Result<(Conversion, Options<'static>), ExitCode> {
        let conversion = Conversion {
            kind: sequence(&self.seq)?,
            form: self.form.form(),
            degrees: self.degrees,
        };
        Ok((conversion, Options::new(self.skip_invalid)))
    }
}

/// Arguments of `decompose`.
#[derive(Debug, Args)]
struct DecomposeArgs {
    #[command(flatten)]
    stream: StreamArgs,
    /// Largest entry of |M M^T - I| accepted as a rotation
    #[arg(long, value_name = "X", default_value_t = stream::DEFAULT_TOLERANCE, value_parser = parse_tolerance)]
    tolerance: f64,
    /// Each line the solution nearest the previous line (angles continuous over a trial)
    #[arg(long)]
    continuous: bool,
}

/// A finite, non-negative tolerance.
fn parse_tolerance(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() && t >= 0.0 => Ok(t),
        Ok(_) => Err("the tolerance must be finite and not negative".into()),
        Err(e) => Err(format!("not a number: {e}")),
    }
}

/// Parses SEQ, or reports the one-line error (exit status 2).
fn sequence(s: &str) -> Result<SequenceKind, ExitCode> {
    s.parse::<SequenceKind>().map_err(|e| {
        let _ = writeln!(io::stderr(), "error: {e}");
        ExitCode::from(USAGE_ERROR)
    })
}

/// Writes `text` to stdout; a closed stdout is not an error.
fn print(text: &str) -> ExitCode {
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            let _ = writeln!(io::stderr(), "error: writing output: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `rotseq formula`.
fn run_formula(args: &FormulaArgs) -> Result<ExitCode, ExitCode> {
    let format = match (args.format, args.latex_style) {
        (Format::Text, _) => FormulaFormat::Text,
        (Format::Markdown, _) => FormulaFormat::Markdown,
        (Format::Latex, LatexStyle::Shorthand) => FormulaFormat::LatexShorthand,
        (Format::Latex, LatexStyle::Trig) => FormulaFormat::LatexTrig,
    };
    let formulas = match &args.seq {
        Some(seq) if args.rates => formula::rates(sequence(seq)?, args.form.form(), format),
        Some(seq) => formula::one(sequence(seq)?, args.form.form(), format),
        None => formula::all(format),
    };
    match formulas {
        Ok(text) => Ok(print(&text)),
        Err(e) => {
            let _ = writeln!(
                io::stderr(),
                "error: internal error in rotseq (please report): {e}"
            );
            Err(ExitCode::FAILURE)
        }
    }
}

/// Runs a stream conversion over the inputs `files` names (stdin by
/// default) into locked, buffered stdout.
fn run_stream(
    files: &[PathBuf],
    options: Options<'_>,
    mut f: impl FnMut(
        &mut dyn io::BufRead,
        &mut BufWriter<io::StdoutLock<'static>>,
        &mut io::StderrLock<'static>,
        Options<'_>,
    ) -> stream::Outcome,
) -> ExitCode {
    let inputs = match stream::open_inputs(files) {
        Ok(i) => i,
        Err(e) => {
            let _ = writeln!(io::stderr(), "error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut output = BufWriter::with_capacity(64 * 1024, io::stdout().lock());
    let outcome = stream::run_inputs(inputs, io::stderr().lock(), options, |i, e, o| {
        f(i, &mut output, e, o)
    });
    ExitCode::from(outcome.exit_code())
}

/// Parses the command line, runs the subcommand and returns its status: 0
/// on success (and on a closed stdout), 1 for invalid input or an I/O
/// error, 2 for a usage error.
fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Formula(args) => run_formula(&args),
        Command::Compose(args) => args.conversion().map(|(conversion, options)| {
            run_stream(&args.files, options, |i, o, e, opt| {
                stream::compose(conversion, i, o, e, opt)
            })
        }),
        Command::Decompose(args) => args.stream.conversion().map(|(conversion, options)| {
            let mut d = stream::Decomposer::new(conversion, args.tolerance, args.continuous);
            run_stream(&args.stream.files, options, |i, o, e, opt| {
                d.run(i, o, e, opt)
            })
        }),
        Command::JointAngles(args) => Ok(joint_angles::run(&args)),
        Command::Emit(args) => emit::run(&args),
    };
    result.unwrap_or_else(|code| code)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn tolerance_parser() {
        assert_eq!(parse_tolerance("1e-9"), Ok(1e-9));
        assert_eq!(parse_tolerance("0"), Ok(0.0));
        assert!(parse_tolerance("-1").is_err());
        assert!(parse_tolerance("nan").is_err());
        assert!(parse_tolerance("x").is_err());
    }
}
