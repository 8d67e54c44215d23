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

// The named-angles struct of `sequence!`, with serde's derives when this
// crate's `serde` feature is on. The macro expands in the downstream crate,
// where a `cfg(feature = "serde")` would test *that* crate's features; this
// wrapper decides in rotseq instead, and the derives reach serde through
// the re-export below, so the downstream crate needs no serde dependency.
#[cfg(feature = "serde")]
pub use serde;

#[cfg(feature = "serde")]
#[doc(hidden)]
#[macro_export]
macro_rules! __named_angles_struct {
    ($($item:tt)*) => {
        #[derive(::rotseq::__private::serde::Serialize, ::rotseq::__private::serde::Deserialize)]
        #[serde(crate = "::rotseq::__private::serde")]
        $($item)*
    };
}

#[cfg(not(feature = "serde"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __named_angles_struct {
    ($($item:tt)*) => {
        $($item)*
    };
}

pub use crate::__named_angles_struct as named_angles_struct;
