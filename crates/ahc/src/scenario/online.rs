//! Accumulators a run's metrics are fed sample by sample (docs/outputs.md §4.1): each performs
//! the operations of its batch formula in the same order, so a streamed summary equals the one
//! computed from the kept samples bit for bit.

use super::metrics::Range;

/// Min, max, sum and count of one signal: a [`Range`] of everything pushed.
#[derive(Debug, Clone, Copy)]
pub struct Extent {
    min: f64,
    max: f64,
    sum: f64,
    n: usize,
}

impl Default for Extent {
    fn default() -> Self {
        Extent {
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            sum: 0.0,
            n: 0,
        }
    }
}

impl Extent {
    pub fn push(&mut self, v: f64) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
        self.sum += v;
        self.n += 1;
    }

    /// Zeros when nothing was pushed.
    pub fn range(&self) -> Range {
        if self.n == 0 {
            return Range {
                min: 0.0,
                max: 0.0,
                mean: 0.0,
            };
        }
        Range {
            min: self.min,
            max: self.max,
            mean: self.sum / self.n as f64,
        }
    }

    /// `max − min`, 0 when nothing was pushed.
    pub fn peak_to_peak(&self) -> f64 {
        if self.max >= self.min {
            self.max - self.min
        } else {
            0.0
        }
    }
}

/// The largest value pushed, `from` when none is larger (a fold with `f64::max`).
#[derive(Debug, Clone, Copy)]
pub struct Largest(pub f64);

impl Largest {
    pub fn push(&mut self, v: f64) {
        self.0 = self.0.max(v);
    }
}

/// The smallest value pushed, `from` when none is smaller (a fold with `f64::min`).
#[derive(Debug, Clone, Copy)]
pub struct Smallest(pub f64);

impl Smallest {
    pub fn push(&mut self, v: f64) {
        self.0 = self.0.min(v);
    }
}

/// A running sum in arrival order and its count, started as `Iterator::sum` starts (at −0.0).
#[derive(Debug, Clone, Copy)]
pub struct Sum {
    pub sum: f64,
    pub n: usize,
}

impl Default for Sum {
    fn default() -> Self {
        Sum { sum: -0.0, n: 0 }
    }
}

impl Sum {
    pub fn push(&mut self, v: f64) {
        self.sum += v;
        self.n += 1;
    }

    /// `sum / n`, the mean of a non-empty stream.
    pub fn mean(&self) -> f64 {
        self.sum / self.n as f64
    }
}

/// Mean and population standard deviation by two passes over the values, which it keeps (8
/// bytes a sample): a one-pass variance rounds differently, and the summaries' `4σ` figures are
/// kept bit for bit.
#[derive(Debug, Clone, Default)]
pub struct Deviation {
    values: Vec<f64>,
}

impl Deviation {
    /// Room for `expected` values reserved at once: a growing store would overshoot it by up
    /// to twice and copy itself on the way.
    pub fn with_capacity(expected: usize) -> Self {
        Deviation {
            values: Vec::with_capacity(expected),
        }
    }

    pub fn push(&mut self, v: f64) {
        self.values.push(v);
    }

    /// How many values were pushed.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// `(mean, std)`, the count taken as at least 1.
    pub fn mean_std(&self) -> (f64, f64) {
        let n = self.values.len().max(1) as f64;
        let mean = self.values.iter().sum::<f64>() / n;
        let var = self.values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        (mean, var.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The accumulators against the batch folds they replace, on values of mixed sign and
    /// magnitude: equal bit for bit.
    #[test]
    fn accumulators_equal_their_batch_folds() {
        let v: Vec<f64> = (0..1000)
            .map(|i| ((i as f64) * 0.37).sin() * 10f64.powi(i % 7 - 3))
            .collect();
        let mut e = Extent::default();
        let mut s = Sum::default();
        let mut d = Deviation::default();
        let (mut hi, mut lo) = (Largest(0.0), Smallest(f64::INFINITY));
        for &x in &v {
            e.push(x);
            s.push(x);
            d.push(x);
            hi.push(x);
            lo.push(x);
        }
        assert_eq!(e.range(), Range::of(v.iter().copied()));
        assert_eq!(
            e.peak_to_peak(),
            super::super::metrics::peak_to_peak(v.iter().copied())
        );
        assert_eq!(s.sum.to_bits(), v.iter().sum::<f64>().to_bits());
        assert_eq!(hi.0, v.iter().copied().fold(0.0, f64::max));
        assert_eq!(lo.0, v.iter().copied().fold(f64::INFINITY, f64::min));
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let std = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        assert_eq!(d.mean_std(), (mean, std));
        assert_eq!(
            Sum::default().sum.to_bits(),
            [0f64; 0].iter().sum::<f64>().to_bits()
        );
    }
}
