//! The pure symbolic engine: trigonometric polynomials in the angles and the
//! matrix entries, 3x3 matrices of them, and the simplification passes.
//!
//! Nothing here knows about `proc_macro`, `syn` or `quote`; every type has an
//! `eval` so tests compare symbolic and numeric results directly.

pub mod angle;
pub mod matrix;
pub mod pass;
pub mod poly;
pub mod term;

pub use angle::{Angle, Arg};
pub use matrix::Mat3;
pub use poly::{Env, Poly};
pub use term::Factor;
