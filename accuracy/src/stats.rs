//! Summaries of error samples: maximum, median and NaN count.

/// Errors of one (class, library, precision) cell, in the unit the
/// report states.
#[derive(Clone, Debug, Default)]
pub struct Sample {
    values: Vec<f64>,
}

/// A summary of a [`Sample`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Largest finite error (NaN excluded, see `nan`).
    pub max: f64,
    /// Median, NaN counted as larger than everything.
    pub median: f64,
    /// Errors that were NaN (the library returned a NaN angle).
    pub nan: usize,
    /// Sample size.
    pub n: usize,
}

impl Sample {
    /// An empty sample.
    pub fn new() -> Sample {
        Sample::default()
    }

    /// Adds one error.
    pub fn push(&mut self, x: f64) {
        self.values.push(x);
    }

    /// Adds all of `other`.
    pub fn extend(&mut self, other: &Sample) {
        self.values.extend_from_slice(&other.values);
    }

    /// Number of errors.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether empty (an unsupported case).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Max, median and NaN count.
    pub fn summary(&self) -> Summary {
        let mut v: Vec<f64> = self
            .values
            .iter()
            .map(|&x| if x.is_nan() { f64::INFINITY } else { x })
            .collect();
        v.sort_by(f64::total_cmp);
        let nan = self.values.iter().filter(|x| x.is_nan()).count();
        let max = self
            .values
            .iter()
            .copied()
            .filter(|x| !x.is_nan())
            .fold(0.0, f64::max);
        let median = if v.is_empty() {
            f64::NAN
        } else {
            v[v.len() / 2]
        };
        Summary {
            max,
            median,
            nan,
            n: self.values.len(),
        }
    }
}
