//! Accuracy measurement of rotseq, glam and nalgebra on the same inputs:
//! the input classes, the library adapters, the error measures and the
//! `ACCURACY.md` report.
//!
//! Everything is seeded ([`rng::Rng`] is a fixed SplitMix64, not a crate
//! whose stream could change between versions), so the report is the
//! same on every run and every machine with IEEE floats and the same libm
//! results. Regenerate it with
//! `cargo run --release -p rotseq-accuracy > ACCURACY.md`.

pub mod inputs;
pub mod libs;
pub mod matrices;
pub mod reference;
pub mod report;
pub mod rng;
pub mod stats;

use rotseq::{Form, SequenceKind};

/// A row-major 3x3 matrix: `m[i][j]` is t_{i+1,j+1}.
pub type M3<T> = [[T; 3]; 3];

/// One of the 48 forms: a sequence in one matrix form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    /// The sequence.
    pub kind: SequenceKind,
    /// The matrix form.
    pub form: Form,
}

impl Case {
    /// All 48, sequence-major in the order of [`SequenceKind::ALL`] and
    /// [`Form::ALL`].
    pub fn all() -> Vec<Case> {
        SequenceKind::ALL
            .into_iter()
            .flat_map(|kind| Form::ALL.into_iter().map(move |form| Case { kind, form }))
            .collect()
    }

    /// `XYZ frame-intrinsic` and so on.
    pub fn label(&self) -> String {
        format!("{} {}", self.kind.name(), self.form)
    }
}

/// The float types measured: `f32` and `f64`, with what the report needs
/// beyond [`rotseq::Real`] (glam's matrix type differs per precision).
pub trait Prec:
    rotseq::Real + rotseq::batch::BatchReal + nalgebra::RealField + matrices::Ring + Copy
{
    /// `f32` or `f64`.
    const NAME: &'static str;
    /// The nearest value of this type to a decimal string (correctly
    /// rounded, straight from the decimal, so no double rounding via f64).
    fn parse_decimal(s: &str) -> Self;
    /// glam's `to_euler` on `m` (row-major), in `order`.
    fn glam_to_euler(m: &M3<Self>, order: glam::EulerRot) -> [Self; 3];
}

impl Prec for f64 {
    const NAME: &'static str = "f64";
    fn parse_decimal(s: &str) -> f64 {
        s.parse().expect("astro-float prints a decimal number")
    }
    fn glam_to_euler(m: &M3<f64>, order: glam::EulerRot) -> [f64; 3] {
        // glam takes columns: column j of M is row j of M^T.
        let g = glam::DMat3::from_cols_array_2d(&matrices::transpose(m));
        let (a, b, c) = g.to_euler(order);
        [a, b, c]
    }
}

impl Prec for f32 {
    const NAME: &'static str = "f32";
    fn parse_decimal(s: &str) -> f32 {
        s.parse().expect("astro-float prints a decimal number")
    }
    fn glam_to_euler(m: &M3<f32>, order: glam::EulerRot) -> [f32; 3] {
        let g = glam::Mat3::from_cols_array_2d(&matrices::transpose(m));
        let (a, b, c) = g.to_euler(order);
        [a, b, c]
    }
}
