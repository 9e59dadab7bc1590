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

/// The metrics every run shares: heave and payload motion over the evaluation window (the
/// last `EVALUATION_PERIODS` heave periods, SPEC §6), and the wire, slip, drum-torque and seabed
/// extremes over the whole run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMetrics {
    pub window_start_s: f64,
    pub heave_peak_to_peak_m: f64,
    pub payload_peak_to_peak_m: f64,
    pub compensation_efficiency: f64,
    /// Spring force of every section, section 0 = lead line at the drum.
    pub wire_force_n: Vec<Range>,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    pub min_slip_margin: f64,
    pub max_drum_torque_nm: f64,
    pub peak_seabed_force_n: f64,
}

/// Heave periods evaluated at the end of a run (SPEC §6).
pub const EVALUATION_PERIODS: f64 = 3.0;

impl RunMetrics {
    /// From the samples alone, as a reader of `timeseries.csv` would compute them.
    pub fn of(samples: &[crate::plant::Sample], duration_s: f64, heave_period_s: f64) -> Self {
        let t0 = window_start(duration_s, heave_period_s, EVALUATION_PERIODS);
        let window = || samples.iter().filter(move |s| s.t >= t0 - 1e-9);
        let heave_pp = peak_to_peak(window().map(|s| s.heave));
        let payload_pp = peak_to_peak(window().map(|s| s.payload));
        let sections = samples.first().map_or(0, |s| s.wire_force.len());
        let wire_force_n: Vec<Range> = (0..sections)
            .map(|j| Range::of(samples.iter().map(|s| s.wire_force[j])))
            .collect();
        let max = |it: &mut dyn Iterator<Item = f64>| it.fold(0.0, f64::max);
        RunMetrics {
            window_start_s: t0,
            heave_peak_to_peak_m: heave_pp,
            payload_peak_to_peak_m: payload_pp,
            compensation_efficiency: compensation_efficiency(payload_pp, heave_pp),
            max_wire_force_n: max(&mut wire_force_n.iter().map(|r| r.max)),
            min_wire_force_n: wire_force_n
                .iter()
                .map(|r| r.min)
                .fold(f64::INFINITY, f64::min),
            wire_force_n,
            min_slip_margin: samples
                .iter()
                .map(|s| s.slip_margin)
                .fold(f64::INFINITY, f64::min),
            max_drum_torque_nm: max(&mut samples.iter().map(|s| s.drum_torque.abs())),
            peak_seabed_force_n: max(&mut samples.iter().map(|s| s.seabed_force)),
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
