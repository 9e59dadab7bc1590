//! The summary of a served session (`summary.json` under `--out`).

use crate::net::NetSummary;
use crate::plant_loop::Run;
use ahc::scenario::metrics::{RunMetrics, Window, WindowMetrics};
use serde::Serialize;

/// Step lateness against the deadlines [µs].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LatenessSummary {
    pub p50_us: f64,
    pub p99_us: f64,
    pub max_us: f64,
    pub mean_us: f64,
}

/// CPU time over wall time, as a share of one core.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CpuShare {
    /// The plant thread alone (stepping, pacing spin, publishing).
    pub plant_thread: f64,
    /// The whole process (plus the network thread).
    pub process: f64,
}

/// `summary.json` of `ahc serve`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub sheaves: u32,
    pub step_s: f64,
    pub speed: f64,
    pub simulated_time_s: f64,
    pub wall_time_s: f64,
    pub steps: u64,
    pub lateness: LatenessSummary,
    /// Steps that started more than one wall-clock step after their deadline.
    pub overruns: u64,
    pub cpu_share_of_one_core: CpuShare,
    pub watchdog_trips: u64,
    pub valve_command_writes: u64,
    pub modbus: NetSummary,
    pub recorded_samples: usize,
    pub dropped_samples: u64,
    /// η over the last 3 heave periods (after 3 to settle) when the payload reference stayed
    /// constant and the valve followed the controller in that window; else `null` with the
    /// reason.
    #[serde(flatten)]
    pub window: WindowMetrics,
}

/// η of the run when the payload was held: the reference register constant and the valve
/// following the controller throughout the window.
pub fn window(run: &Run, heave_period_s: f64, static_tension_n: &[f64]) -> WindowMetrics {
    let duration = run.samples.last().map_or(0.0, |s| s.t);
    let m = RunMetrics::of(
        &run.samples,
        duration,
        heave_period_s,
        Window::LastPeriods,
        static_tension_n,
    );
    let Ok(t0) = m.window.window_start_s.clone() else {
        return m.window;
    };
    let window: Vec<(f64, bool)> = run
        .samples
        .iter()
        .zip(&run.references)
        .filter(|(s, _)| s.t >= t0 - 1e-9)
        .map(|(_, r)| *r)
        .collect();
    let spread = ahc::scenario::metrics::peak_to_peak(window.iter().map(|r| r.0));
    let why = if window.iter().any(|r| !r.1) {
        "the valve did not follow the controller in the whole window (enable coil off or \
         watchdog tripped): the payload was not held"
            .to_string()
    } else if spread != 0.0 {
        format!(
            "the payload reference moved by {spread:.3e} m in the window: the payload was not held"
        )
    } else {
        return m.window;
    };
    WindowMetrics {
        heave_peak_to_peak_m: m.window.heave_peak_to_peak_m,
        payload_peak_to_peak_m: m.window.payload_peak_to_peak_m,
        window_start_s: Ok(t0),
        compensation_efficiency: Err(why),
    }
}
