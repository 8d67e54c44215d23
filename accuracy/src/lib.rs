//! Accuracy measurement.
