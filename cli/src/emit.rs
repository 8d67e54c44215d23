//! `rotseq emit`: the derived compose, decompose and rate functions as a C header, a NumPy module, MATLAB/Octave files or a JavaScript module.

use crate::output::Outputs;
use clap::{Args, Subcommand, ValueEnum};
use rotseq_engine::emit::{Function, Options, Plan, Precision, c, js, matlab, numpy};
use rotseq_engine::{Form, Sequence};
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// `emit --help`.
pub const ABOUT: &str = "\
Emit the derived compose, decompose and rate functions for another language, from
the same derivation the Rust code is generated from: the same steps (a2 by
atan2 over sqrt of its pair, a3 from its pair, a1 from the residual), the
same lock threshold (2 eps) and lock policy (a3 = 0, a1 the combination),
the same ranges; the angular velocity and the angle rates from the engine's
rate derivation, singular where rotseq's angle_rates_from_moving is (the
singular factor exactly 0, or a rate overflowing). See docs/EMIT.md.

  c       one C99 / C++11 header, <math.h> only, static inline, double and
          float (_f): rotseq_<seq>_<form>_decompose / _compose /
          _angular_velocity / _angle_rates (0 ok, 1 singular, 2 NaN input)
  numpy   one Python module, vectorised over (..., 3, 3) and (..., 3):
          <seq>_<form>_decompose(m) -> (angles, locked), <seq>_<form>_compose,
          _angular_velocity(angles, rates) -> (omega_moving, omega_fixed),
          _angle_rates(angles, omega_moving) -> (rates, singular)
  matlab  one .m file per function in --out DIR, vectorised over 3x3xN
          and Nx3: rotseq_<seq>_<form>_decompose(m) -> [angles, locked],
          _compose, _angular_velocity, _angle_rates -> [rates, singular]
  js      one dependency-free ES module, one matrix (9 numbers, row-major)
          per call: <seq>_<form>_decompose(m) -> {angles, locked}, _compose,
          _angular_velocity -> {moving, fixed}, _angle_rates -> {rates,
          singular}, and `formulas` (LaTeX); --types: its .d.ts

A NaN in any entry gives NaN angles and the lock flag. decompose does not
check that m is a rotation; --checked adds <seq>_<form>_decompose_checked,
flag 3 (NaN angles) for a matrix rotseq's checked path refuses.";

/// The language.
#[derive(Debug, Subcommand)]
pub enum Language {
    /// One C99 / C++11 header on stdout (or --out FILE)
    C(CArgs),
    /// One NumPy module on stdout (or --out FILE)
    Numpy(CodeArgs),
    /// One .m function file per function in --out DIR
    Matlab(MatlabArgs),
    /// One ES module (or with --types its TypeScript declarations) on stdout (or --out FILE)
    Js(JsArgs),
}

/// Arguments of `emit`.
#[derive(Debug, Args)]
pub struct EmitArgs {
    #[command(subcommand)]
    language: Language,
}

/// A form by its command-line name.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum FormName {
    /// T = R3(a3) R2(a2) R1(a1)
    FrameIntrinsic,
    /// T = R1(a1) R2(a2) R3(a3)
    FrameExtrinsic,
    /// A = V1 V2 V3 (SciPy from_euler("XYZ"))
    VectorIntrinsic,
    /// A = V3 V2 V1 (SciPy from_euler("xyz"))
    VectorExtrinsic,
}

impl FormName {
    fn form(self) -> Form {
        match self {
            FormName::FrameIntrinsic => Form::FrameIntrinsic,
            FormName::FrameExtrinsic => Form::FrameExtrinsic,
            FormName::VectorIntrinsic => Form::VectorIntrinsic,
            FormName::VectorExtrinsic => Form::VectorExtrinsic,
        }
    }
}

/// Which sequences and forms to emit.
#[derive(Debug, Args)]
pub struct Selection {
    /// Sequences, comma-separated (XYZ,zxy,...); all twelve by default
    #[arg(long, value_name = "SEQ,...", value_delimiter = ',')]
    sequences: Vec<String>,
    /// Forms, comma-separated; all four by default
    #[arg(long, value_name = "FORM,...", value_delimiter = ',', value_enum)]
    forms: Vec<FormName>,
}

/// A function by its command-line name.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum FunctionName {
    /// The angles and the lock flag of a matrix
    Decompose,
    /// The matrix of the angles
    Compose,
    /// w_m and w_f from the angles and their rates
    #[value(alias = "angular_velocity")]
    AngularVelocity,
    /// The angle rates from w_m
    #[value(alias = "angle_rates")]
    AngleRates,
}

/// The precisions of the C header.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum PrecisionName {
    /// double only
    Double,
    /// float only (the _f functions)
    Float,
    /// double and float
    Both,
}

/// Arguments of `emit c`.
#[derive(Debug, Args)]
pub struct CArgs {
    #[command(flatten)]
    code: CodeArgs,
    /// Functions, comma-separated (decompose,compose,angular-velocity,angle-rates); all four by default
    #[arg(long, value_name = "NAME,...", value_delimiter = ',', value_enum)]
    functions: Vec<FunctionName>,
    /// double, float (the _f functions) or both
    #[arg(long, value_enum, default_value = "both")]
    precision: PrecisionName,
}

/// Arguments of `emit js`.
#[derive(Debug, Args)]
pub struct JsArgs {
    #[command(flatten)]
    code: CodeArgs,
    /// Write the TypeScript declarations (.d.ts) of the module instead
    #[arg(long)]
    types: bool,
}

/// Arguments of `emit numpy` (and, flattened, of `c` and `js`).
#[derive(Debug, Args)]
pub struct CodeArgs {
    #[command(flatten)]
    selection: Selection,
    /// Also emit <seq>_<form>_decompose_checked: flag 3 and NaN angles for a matrix that is not a rotation within rotseq's tolerance
    #[arg(long)]
    checked: bool,
    /// Write to FILE (through a temporary file and a rename; `-` is stdout; a device or FIFO is written directly) instead of stdout
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// Arguments of `emit matlab`.
#[derive(Debug, Args)]
pub struct MatlabArgs {
    #[command(flatten)]
    selection: Selection,
    /// Also emit rotseq_<seq>_<form>_decompose_checked.m: flag 3 and NaN angles for a matrix that is not a rotation within rotseq's tolerance
    #[arg(long)]
    checked: bool,
    /// The folder for the .m files (created if missing; files of the same name are replaced)
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// The plans selected, or the one-line error and the exit status.
fn plans(sel: &Selection) -> Result<Vec<Plan>, ExitCode> {
    let mut seqs = Vec::new();
    for s in &sel.sequences {
        match Sequence::parse(s.trim()) {
            Ok(q) => seqs.push(q),
            Err(e) => return Err(fail(&format!("--sequences: {e}"), super::USAGE_ERROR)),
        }
    }
    if seqs.is_empty() {
        seqs = Sequence::all();
    }
    let mut forms: Vec<Form> = sel.forms.iter().map(|f| f.form()).collect();
    if forms.is_empty() {
        forms = Form::ALL.to_vec();
    }
    seqs.dedup();
    forms.dedup();
    Plan::select(&seqs, &forms)
        .map_err(|e| fail(&format!("internal error in rotseq (please report): {e}"), 1))
}

fn fail(msg: &str, code: u8) -> ExitCode {
    let _ = writeln!(io::stderr(), "error: {msg}");
    ExitCode::from(code)
}

/// Writes `texts` (each a path, `None` for stdout, and its text) with
/// the same safety as `joint-angles`' outputs (cli/src/output.rs): checked
/// and opened first, regular files through temporary files renamed into
/// place only when all are written, devices and FIFOs written directly.
fn output(texts: &[(Option<PathBuf>, String)]) -> ExitCode {
    let requests: Vec<(&str, Option<&Path>)> =
        texts.iter().map(|(p, _)| ("--out", p.as_deref())).collect();
    let written = Outputs::prepare(None, &requests)
        .and_then(|o| o.commit(|i, _, w| w.write_all(texts[i].1.as_bytes())));
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => fail(&e, 1),
    }
}

/// The options of `emit c`, or the one-line usage error.
fn c_options(a: &CArgs) -> Result<Options, ExitCode> {
    let mut functions: Vec<Function> = a
        .functions
        .iter()
        .map(|f| match f {
            FunctionName::Decompose => Function::Decompose,
            FunctionName::Compose => Function::Compose,
            FunctionName::AngularVelocity => Function::AngularVelocity,
            FunctionName::AngleRates => Function::AngleRates,
        })
        .collect();
    if functions.is_empty() {
        functions = Function::ALL.to_vec();
    }
    functions.sort();
    functions.dedup();
    if a.code.checked && !functions.contains(&Function::Decompose) {
        return Err(fail(
            "--checked needs decompose among --functions (decompose_checked calls it)",
            super::USAGE_ERROR,
        ));
    }
    let precisions = match a.precision {
        PrecisionName::Double => vec![Precision::F64],
        PrecisionName::Float => vec![Precision::F32],
        PrecisionName::Both => vec![Precision::F64, Precision::F32],
    };
    Ok(Options {
        functions,
        precisions,
        checked: a.code.checked,
    })
}

fn checked(on: bool) -> Options {
    Options {
        checked: on,
        ..Options::default()
    }
}

/// `rotseq emit`.
pub fn run(args: &EmitArgs) -> Result<ExitCode, ExitCode> {
    let version = env!("CARGO_PKG_VERSION");
    Ok(match &args.language {
        Language::C(a) => {
            let opts = c_options(a)?;
            let text = c::header_with(&plans(&a.code.selection)?, version, &opts);
            output(&[(a.code.out.clone(), text)])
        }
        Language::Numpy(a) => {
            let text = numpy::module_with(&plans(&a.selection)?, version, &checked(a.checked));
            output(&[(a.out.clone(), text)])
        }
        Language::Js(a) => {
            let p = plans(&a.code.selection)?;
            let opts = checked(a.code.checked);
            let text = if a.types {
                js::declarations(&p, version, &opts)
            } else {
                js::module_with(&p, version, &opts)
            };
            output(&[(a.code.out.clone(), text)])
        }
        Language::Matlab(a) => {
            let files = matlab::files_with(&plans(&a.selection)?, version, &checked(a.checked));
            if let Err(e) = fs::create_dir_all(&a.out) {
                return Err(fail(&format!("creating {}: {e}", a.out.display()), 1));
            }
            // All the files or none: one set of outputs.
            let texts: Vec<(Option<PathBuf>, String)> = files
                .into_iter()
                .map(|(name, text)| (Some(a.out.join(name)), text))
                .collect();
            output(&texts)
        }
    })
}
