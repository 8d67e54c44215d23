//! `rotseq emit`: the derived compose, decompose and rate functions as a C header, a NumPy module or MATLAB/Octave files.

use crate::output::Outputs;
use clap::{Args, Subcommand, ValueEnum};
use rotseq_engine::emit::{Plan, c, matlab, numpy};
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
          _compose, _angular_velocity, _angle_rates -> [rates, singular]";

/// The language.
#[derive(Debug, Subcommand)]
pub enum Language {
    /// One C99 / C++11 header on stdout (or --out FILE)
    C(CodeArgs),
    /// One NumPy module on stdout (or --out FILE)
    Numpy(CodeArgs),
    /// One .m function file per function in --out DIR
    Matlab(MatlabArgs),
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

/// Arguments of `emit c` and `emit numpy`.
#[derive(Debug, Args)]
pub struct CodeArgs {
    #[command(flatten)]
    selection: Selection,
    /// Write to FILE (through a temporary file and a rename; `-` is stdout; a device or FIFO is written directly) instead of stdout
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// Arguments of `emit matlab`.
#[derive(Debug, Args)]
pub struct MatlabArgs {
    #[command(flatten)]
    selection: Selection,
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

/// `rotseq emit`.
pub fn run(args: &EmitArgs) -> Result<ExitCode, ExitCode> {
    let version = env!("CARGO_PKG_VERSION");
    Ok(match &args.language {
        Language::C(a) => output(&[(a.out.clone(), c::header(&plans(&a.selection)?, version))]),
        Language::Numpy(a) => {
            output(&[(a.out.clone(), numpy::module(&plans(&a.selection)?, version))])
        }
        Language::Matlab(a) => {
            let files = matlab::files(&plans(&a.selection)?, version);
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
