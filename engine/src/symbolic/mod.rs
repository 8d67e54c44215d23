//! The pure symbolic engine: trigonometric polynomials, 3x3 matrices of them, simplification and evaluation.
//!
//! Layers, each importing only those before it: [`angle`] (angles and their
//! linear combinations) -> [`term`] (factors, monomials, terms) -> [`poly`]
//! (sums of terms, raw arithmetic) -> [`diff`] (the time derivative) -> [`pass`] (the simplification passes
//! that rewrite polynomials) -> [`matrix`] (products simplified by the
//! passes) -> [`eval`] (numeric values of all of them, for tests and the
//! reference decomposition).
//!
//! Nothing here knows about `proc_macro`, `syn` or `quote`.

pub mod angle;
pub mod diff;
pub mod eval;
pub mod matrix;
pub mod pass;
pub mod poly;
pub mod term;

pub use angle::{Angle, Arg};
pub use eval::Env;
pub use matrix::Mat3;
pub use poly::Poly;
pub use term::{Factor, Symbol, VelocityFrame};
