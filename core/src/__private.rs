//! Support for generated code; not public API (hidden, may change).
//!
//! Only re-exports, under the names `sequence!`'s expansion uses
//! (`macros/src/expand.rs`), so that the generated code stays fixed while
//! the logic lives in files named for it: the scalar steps and the
//! gimbal-lock policy in `decompose.rs`, their lane twin in
//! `batch/decompose.rs`.

// The scalar path.
pub use crate::decompose::{Middle, middle};

// The lane (batch) path.
pub use crate::batch::decompose::{LaneDecomposition, LaneMiddle, middle_lanes};
pub use crate::batch::lanes::Lanes;

// The rate functions.
pub use crate::rates::finish_angle_rates;
