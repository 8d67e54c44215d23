//! Proc macros of rotseq, and the symbolic engine they stand on.
//!
//! The entry points only parse and hand over; the engine ([`symbolic`],
//! [`sequence`], [`solve`], [`render`]) is plain Rust with no proc-macro
//! types in it.

pub(crate) mod render;
pub(crate) mod sequence;
pub(crate) mod solve;
pub(crate) mod symbolic;

#[cfg(test)]
mod engine_tests;
