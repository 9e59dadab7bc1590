//! `static-hold`: drum held, rig heaving (SPEC §6 "uncompensated reference").

use super::metrics::{Range, compensation_efficiency, peak_to_peak, window_start};
use super::{Recording, simulate};
use crate::Result;
use crate::params::Params;
use crate::plant::{DrumDrive, Plant};
use crate::sim::RunStats;
use serde::Serialize;

/// Heave periods evaluated at the end of a run (SPEC §6).
pub const EVALUATION_PERIODS: f64 = 3.0;

/// Metrics of an uncompensated run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: &'static str,
    pub sheaves: u32,
    pub duration_s: f64,
    /// Evaluation window start (last 3 heave periods).
    pub window_start_s: f64,
    pub heave_peak_to_peak_m: f64,
    pub payload_peak_to_peak_m: f64,
    pub compensation_efficiency: f64,
    /// Spring force of every section over the whole run, section 0 = lead line at the drum.
    pub wire_force_n: Vec<Range>,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    pub max_drum_torque_nm: f64,
    pub max_seabed_force_n: f64,
    /// Smallest Eytelwein margin seen (≥ 1: no slip anywhere).
    pub min_slip_margin: f64,
    pub solver: RunStats,
}

/// Run `static-hold` for `sheaves` over `duration_s`.
pub fn run(p: &Params, sheaves: u32, duration_s: f64) -> Result<(Recording, Summary)> {
    let plant = Plant::new(p, sheaves, DrumDrive::Held)?;
    let rec = simulate(&plant, &plant.initial_state(), &p.solver, duration_s)?;
    let summary = summarize(&plant, &rec, duration_s);
    Ok((rec, summary))
}

/// Metrics of a recorded run (only from the samples, as a CSV reader would compute them).
pub fn summarize(plant: &Plant, rec: &Recording, duration_s: f64) -> Summary {
    let t0 = window_start(duration_s, plant.heave.period_s(), EVALUATION_PERIODS);
    let window = || rec.samples.iter().filter(move |s| s.t >= t0 - 1e-9);
    let heave_pp = peak_to_peak(window().map(|s| s.heave));
    let payload_pp = peak_to_peak(window().map(|s| s.payload));
    let sections = plant.rig.reeving.sections();
    let wire_force_n: Vec<Range> = (0..sections)
        .map(|j| Range::of(rec.samples.iter().map(|s| s.wire_force[j])))
        .collect();
    Summary {
        scenario: "static-hold",
        sheaves: plant.rig.reeving.sheaves as u32,
        duration_s,
        window_start_s: t0,
        heave_peak_to_peak_m: heave_pp,
        payload_peak_to_peak_m: payload_pp,
        compensation_efficiency: compensation_efficiency(payload_pp, heave_pp),
        max_wire_force_n: wire_force_n.iter().map(|r| r.max).fold(0.0, f64::max),
        min_wire_force_n: wire_force_n
            .iter()
            .map(|r| r.min)
            .fold(f64::INFINITY, f64::min),
        wire_force_n,
        max_drum_torque_nm: rec
            .samples
            .iter()
            .map(|s| s.drum_torque)
            .fold(0.0, f64::max),
        max_seabed_force_n: rec
            .samples
            .iter()
            .map(|s| s.seabed_force)
            .fold(0.0, f64::max),
        min_slip_margin: rec
            .samples
            .iter()
            .map(|s| s.slip_margin)
            .fold(f64::INFINITY, f64::min),
        solver: rec.stats,
    }
}
