//! SPEC §6 metrics, computed from recorded samples only (so they can be recomputed from the CSV).

use serde::Serialize;

/// Peak-to-peak of `values`.
pub fn peak_to_peak(values: impl IntoIterator<Item = f64>) -> f64 {
    let (lo, hi) = values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if hi >= lo { hi - lo } else { 0.0 }
}

/// Start of the evaluation window: the last `periods` full heave periods of a run of
/// `duration_s` (SPEC §6: last 3 periods after ≥ 3 of settling).
pub fn window_start(duration_s: f64, period_s: f64, periods: f64) -> f64 {
    (duration_s - periods * period_s).max(0.0)
}

/// Compensation efficiency `η = 1 − pp(x)/pp(z)` (SPEC §6).
pub fn compensation_efficiency(payload_pp: f64, heave_pp: f64) -> f64 {
    if heave_pp > 0.0 {
        1.0 - payload_pp / heave_pp
    } else {
        0.0
    }
}

/// Min, max and mean of one signal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub mean: f64,
}

impl Range {
    pub fn of(values: impl IntoIterator<Item = f64>) -> Range {
        let (mut min, mut max, mut sum, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0usize);
        for v in values {
            min = min.min(v);
            max = max.max(v);
            sum += v;
            n += 1;
        }
        if n == 0 {
            return Range {
                min: 0.0,
                max: 0.0,
                mean: 0.0,
            };
        }
        Range {
            min,
            max,
            mean: sum / n as f64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn efficiency_of_a_perfect_and_a_useless_compensator() {
        assert_eq!(compensation_efficiency(0.0, 2.0), 1.0);
        assert_eq!(compensation_efficiency(2.0, 2.0), 0.0);
        assert_eq!(peak_to_peak([1.0, -1.5, 0.3]), 2.5);
        assert_eq!(window_start(100.0, 10.0, 3.0), 70.0);
    }
}
