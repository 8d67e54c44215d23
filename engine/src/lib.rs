//! The symbolic engine of rotseq: derives every formula of the twelve rotation sequences.
//!
//! A plain library with no proc-macro types in it (no syn, quote or
//! proc-macro2), so the proc macros (`rotseq-macros`, at compile time) and
//! the command-line tool (`rotseq-cli`, at run time) call the same
//! derivation, as `pest_derive` and `pest_vm` both call `pest_meta`.
//!
//! The layers, each importing only the ones above it:
//!
//! - [`symbolic`]: angles, trigonometric polynomials, 3x3 matrices of them,
//!   the simplification passes, and numeric evaluation;
//! - [`sequence`]: the checked model of a sequence ([`Sequence`], its
//!   [`Family`]) and its four matrix [`Form`]s;
//! - [`derive`](mod@derive): the [`Derivation`] of one sequence in one form (inverse
//!   formulas and the two gimbal-lock cases), found by inspecting the
//!   symbolic matrix, never tabulated per sequence; with it, the
//!   [`rates`] of the form (angular velocity, angle rates with the singular
//!   factor explicit, angular acceleration), from the matrix's time derivative;
//! - [`render`]: the derivation as text (the SymPy-syntax contract), an
//!   aligned layout, LaTeX and Markdown;
//! - [`emit`]: the derivation as code for C, NumPy and MATLAB/Octave, from
//!   one language-neutral plan of the decomposition's steps.
//!
//! ```
//! use rotseq_engine::render::{Names, text};
//! use rotseq_engine::{Derivation, Form, Sequence};
//!
//! let seq = Sequence::parse("XYZ").unwrap();
//! let d = Derivation::new(seq, Form::FrameIntrinsic).unwrap();
//! let lines = text::derivation(&d, &Names::standard());
//! assert!(lines.starts_with("t11 = cos(theta)*cos(psi)\n"));
//! ```

#![deny(missing_docs)]

pub mod derive;
pub mod emit;
pub mod rates;
pub mod render;
pub mod sequence;
pub mod symbolic;

pub use derive::{Derivation, DeriveError, LockAt, MiddleTrig};
pub use sequence::{AXIS_RULE, Axis, Family, Form, Sequence, SequenceError};
