//! Step lateness statistics in bounded memory: a histogram of 1 µs bins up to 100 ms (later
//! steps land in the last bin; the maximum is kept exactly).

const BINS: usize = 100_000;

/// Lateness of every step against its deadline [µs].
#[derive(Debug, Clone)]
pub struct Histogram {
    bins: Vec<u32>,
    count: u64,
    sum_us: f64,
    max_us: f64,
}

impl Default for Histogram {
    fn default() -> Self {
        Histogram {
            bins: vec![0; BINS],
            count: 0,
            sum_us: 0.0,
            max_us: 0.0,
        }
    }
}

impl Histogram {
    /// Record one step `us` late (negative: early, counted as 0).
    pub fn add(&mut self, us: f64) {
        let us = us.max(0.0);
        let bin = (us as usize).min(BINS - 1);
        self.bins[bin] = self.bins[bin].saturating_add(1);
        self.count += 1;
        self.sum_us += us;
        self.max_us = self.max_us.max(us);
    }

    /// Steps recorded.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The `q` quantile (0..1), to the bin's upper edge [µs]; 0 before any step.
    pub fn quantile(&self, q: f64) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let rank = ((q * self.count as f64).ceil() as u64).clamp(1, self.count);
        let mut seen = 0u64;
        for (i, &n) in self.bins.iter().enumerate() {
            seen += u64::from(n);
            if seen >= rank {
                return ((i + 1) as f64).min(self.max_us);
            }
        }
        self.max_us
    }

    pub fn max_us(&self) -> f64 {
        self.max_us
    }

    pub fn mean_us(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum_us / self.count as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_of_a_known_spread() {
        let mut h = Histogram::default();
        for k in 0..1000 {
            h.add(k as f64 + 0.5);
        }
        assert_eq!(h.quantile(0.5), 500.0);
        assert_eq!(h.quantile(0.99), 990.0);
        assert_eq!(h.max_us(), 999.5);
        assert_eq!(h.quantile(1.0), 999.5);
        h.add(5e6);
        assert_eq!(h.max_us(), 5e6);
        assert_eq!(h.count(), 1001);
    }
}
