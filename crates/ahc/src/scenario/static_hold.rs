//! `static-hold`: drum held, rig heaving (SPEC §6 "uncompensated reference").

use super::metrics::{Range, RunMetrics};
use super::{Recording, simulate};
use crate::Result;
use crate::params::Params;
use crate::plant::{DrumDrive, Plant};
use crate::sim::RunStats;
use serde::Serialize;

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
    let m = RunMetrics::of(&rec.samples, duration_s, plant.heave.period_s());
    Summary {
        scenario: "static-hold",
        sheaves: plant.rig.reeving.sheaves as u32,
        duration_s,
        window_start_s: m.window_start_s,
        heave_peak_to_peak_m: m.heave_peak_to_peak_m,
        payload_peak_to_peak_m: m.payload_peak_to_peak_m,
        compensation_efficiency: m.compensation_efficiency,
        wire_force_n: m.wire_force_n,
        max_wire_force_n: m.max_wire_force_n,
        min_wire_force_n: m.min_wire_force_n,
        max_drum_torque_nm: m.max_drum_torque_nm,
        max_seabed_force_n: m.peak_seabed_force_n,
        min_slip_margin: m.min_slip_margin,
        solver: rec.stats,
    }
}
