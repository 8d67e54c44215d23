//! rotseq
