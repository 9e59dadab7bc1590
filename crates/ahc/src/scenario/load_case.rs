//! Load cases (paper §2, §6.3; SPEC §6): LC1 `heave` — hold the submerged payload still under
//! heave; LC2 `landing` — lower it 5 m onto the seabed and keep compensating there.

use super::Recording;
use super::closed_loop;
use super::metrics::{Range, RunMetrics};
use super::requirement::Requirement;
use super::static_hold;
use crate::Result;
use crate::control::cascade::{Cascade, Gains};
use crate::control::trajectory::Reference;
use crate::params::{ControlMode, Params};
use crate::plant::Plant;
use crate::sim::RunStats;
use serde::Serialize;

/// Which load case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoadCase {
    Heave,
    Landing,
}

/// Every SPEC §6 requirement of a run (LC-specific ones absent for the other case).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Requirements {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensation_efficiency: Option<Requirement>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lowering_time_s: Option<Requirement>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub landing_speed_m_s: Option<Requirement>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_seabed_force_n: Option<Requirement>,
    /// Never slack: the smallest wire force stays above 0.
    pub min_wire_force_n: Requirement,
    /// Within MBL / safety factor.
    pub max_wire_force_n: Requirement,
    /// Eytelwein margin ≥ 1 at every sheave.
    pub min_slip_margin: Requirement,
    /// Valves inside their stroke (1 = saturated).
    pub max_valve_stroke: Requirement,
    /// Load pressure below the relief setting.
    pub max_pressure_difference_pa: Requirement,
    /// No chamber in the cavitation zone.
    pub cavitation_time_s: Requirement,
}

impl Requirements {
    /// Every requirement that applies, by name.
    pub fn entries(&self) -> Vec<(&'static str, Requirement)> {
        [
            ("compensation_efficiency", self.compensation_efficiency),
            ("lowering_time_s", self.lowering_time_s),
            ("landing_speed_m_s", self.landing_speed_m_s),
            ("peak_seabed_force_n", self.peak_seabed_force_n),
            ("min_wire_force_n", Some(self.min_wire_force_n)),
            ("max_wire_force_n", Some(self.max_wire_force_n)),
            ("min_slip_margin", Some(self.min_slip_margin)),
            ("max_valve_stroke", Some(self.max_valve_stroke)),
            (
                "max_pressure_difference_pa",
                Some(self.max_pressure_difference_pa),
            ),
            ("cavitation_time_s", Some(self.cavitation_time_s)),
        ]
        .into_iter()
        .filter_map(|(n, r)| r.map(|r| (n, r)))
        .collect()
    }

    /// Names of the failed requirements with value and limit.
    pub fn failures(&self) -> Vec<String> {
        self.entries()
            .into_iter()
            .filter(|(_, r)| !r.pass)
            .map(|(n, r)| format!("{n} = {:.4} (limit {:.4})", r.value, r.limit))
            .collect()
    }
}

/// The uncompensated reference of LC1 (drum held, same heave, same evaluation window).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Uncompensated {
    pub payload_peak_to_peak_m: f64,
    pub compensation_efficiency: f64,
}

/// SPEC §6 metrics of one load-case run (SI, units in the key names).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: LoadCase,
    pub sheaves: u32,
    pub duration_s: f64,
    pub controller: &'static str,
    pub gains: Gains,
    pub window_start_s: f64,
    pub heave_peak_to_peak_m: f64,
    pub payload_peak_to_peak_m: f64,
    pub compensation_efficiency: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uncompensated: Option<Uncompensated>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lowering_time_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub landing_speed_m_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub touchdown_time_s: Option<f64>,
    pub peak_seabed_force_n: f64,
    pub wire_force_n: Vec<Range>,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    pub min_slip_margin: f64,
    pub max_drum_torque_nm: f64,
    pub max_pressure_pa: f64,
    pub max_pressure_difference_pa: f64,
    pub cavitation_time_s: f64,
    pub max_valve_stroke: f64,
    /// RMS of motor speed reference minus motor speed [rad/s].
    pub speed_tracking_rms_rad_s: f64,
    pub requirements: Requirements,
    pub solver: RunStats,
}

impl Summary {
    pub fn passed(&self) -> bool {
        self.requirements.failures().is_empty()
    }
}

/// Build the plant and reference of `case` and run it.
pub fn run(
    p: &Params,
    sheaves: u32,
    case: LoadCase,
    duration_s: Option<f64>,
) -> Result<(Recording, Summary)> {
    let (rec, summary, _) = run_with_reference(p, sheaves, case, duration_s)?;
    Ok((rec, summary))
}

/// The uncompensated run of LC1 (drum held), kept for figures and reports.
pub type ReferenceRun = (Recording, static_hold::Summary);

/// [`run`], also handing back the uncompensated reference run of LC1 it compares against.
pub fn run_with_reference(
    p: &Params,
    sheaves: u32,
    case: LoadCase,
    duration_s: Option<f64>,
) -> Result<(Recording, Summary, Option<ReferenceRun>)> {
    let plant = Plant::hydraulic(p, sheaves)?;
    let (reference, default_duration) = match case {
        LoadCase::Heave => (Reference::hold(), p.load_cases.heave_duration_s),
        LoadCase::Landing => (
            Reference::lowering(&p.lowering, &p.seabed)?,
            p.load_cases.landing_duration_s,
        ),
    };
    let duration_s = duration_s.unwrap_or(default_duration);
    let rec = closed_loop::run(p, &plant, &reference, &plant.steady_state(0.0), duration_s)?;
    let held = match case {
        LoadCase::Heave => Some(static_hold::run(p, sheaves, duration_s)?),
        LoadCase::Landing => None,
    };
    let uncompensated = held.as_ref().map(|(_, s)| Uncompensated {
        payload_peak_to_peak_m: s.payload_peak_to_peak_m,
        compensation_efficiency: s.compensation_efficiency,
    });
    let summary = summarize(p, &plant, &rec, case, &reference, duration_s, uncompensated);
    Ok((rec, summary, held))
}

/// Metrics from the recorded samples alone (as a reader of `timeseries.csv` would compute them).
pub fn summarize(
    p: &Params,
    plant: &Plant,
    rec: &Recording,
    case: LoadCase,
    reference: &Reference,
    duration_s: f64,
    uncompensated: Option<Uncompensated>,
) -> Summary {
    let samples = &rec.samples;
    let m = RunMetrics::of(samples, duration_s, plant.heave.period_s());
    let h = || samples.iter().filter_map(|s| s.hydraulic.as_ref());
    let dt = p.solver.output_interval_s;
    let contact = samples.iter().find(|s| s.seabed_force > 0.0);
    let start = reference.start_time();
    let lowering_time = match (start, contact) {
        (Some(t_start), Some(c)) => Some(c.t - t_start),
        (Some(_), None) => Some(f64::INFINITY),
        _ => None,
    };
    let landing_speed = start.map(|_| contact.map_or(f64::INFINITY, |c| c.payload_velocity.abs()));
    let max_stroke = h().map(|s| s.valve_stroke.abs()).fold(0.0, f64::max);
    let max_dp = h()
        .map(|s| (s.pressure_a - s.pressure_b).abs())
        .fold(0.0, f64::max);
    let cavitation = h().filter(|s| s.cavitating).count() as f64 * dt;
    let tracking = samples
        .iter()
        .filter_map(|s| {
            Some((s.control?.motor_speed_ref - s.hydraulic.as_ref()?.motor_speed).powi(2))
        })
        .sum::<f64>();
    let lc = &p.load_cases;
    let submerged_weight = plant.rig.submerged_weight();
    let requirements = Requirements {
        compensation_efficiency: (case == LoadCase::Heave).then(|| {
            Requirement::at_least(m.compensation_efficiency, lc.min_compensation_efficiency)
        }),
        lowering_time_s: lowering_time.map(|t| Requirement::below(t, lc.max_lowering_time_s)),
        landing_speed_m_s: landing_speed.map(|v| Requirement::at_most(v, lc.max_landing_speed_m_s)),
        // No impact spike: the seabed never pushes harder than the payload's submerged weight.
        peak_seabed_force_n: (case == LoadCase::Landing)
            .then(|| Requirement::at_most(m.peak_seabed_force_n, submerged_weight)),
        min_wire_force_n: Requirement::above(m.min_wire_force_n, 0.0),
        max_wire_force_n: Requirement::at_most(
            m.max_wire_force_n,
            p.wire.min_breaking_load_n / p.wire.design_safety_factor,
        ),
        min_slip_margin: Requirement::at_least(m.min_slip_margin, 1.0),
        max_valve_stroke: Requirement::below(max_stroke, 1.0),
        max_pressure_difference_pa: Requirement::below(max_dp, p.motor.relief_pressure_bar * 1e5),
        cavitation_time_s: Requirement::at_most(cavitation, 0.0),
    };
    Summary {
        scenario: case,
        sheaves: plant.rig.reeving.sheaves as u32,
        duration_s,
        controller: match (p.controller.mode, p.controller.flow_feedforward) {
            (ControlMode::Sampled, true) => "sampled cascade P-PI with valve-flow feed-forward",
            (ControlMode::Sampled, false) => "sampled plain cascade P-PI (paper)",
            (ControlMode::Continuous, true) => {
                "continuous cascade P-PI with valve-flow feed-forward"
            }
            (ControlMode::Continuous, false) => "continuous plain cascade P-PI (paper)",
        },
        gains: Cascade::new(plant, &p.controller)
            .map(|c| c.gains)
            .unwrap_or_default(),
        window_start_s: m.window_start_s,
        heave_peak_to_peak_m: m.heave_peak_to_peak_m,
        payload_peak_to_peak_m: m.payload_peak_to_peak_m,
        compensation_efficiency: m.compensation_efficiency,
        uncompensated,
        lowering_time_s: lowering_time,
        landing_speed_m_s: landing_speed,
        touchdown_time_s: contact.map(|c| c.t),
        peak_seabed_force_n: m.peak_seabed_force_n,
        max_wire_force_n: m.max_wire_force_n,
        min_wire_force_n: m.min_wire_force_n,
        min_slip_margin: m.min_slip_margin,
        max_drum_torque_nm: m.max_drum_torque_nm,
        wire_force_n: m.wire_force_n,
        max_pressure_pa: h()
            .map(|s| s.pressure_a.max(s.pressure_b))
            .fold(0.0, f64::max),
        max_pressure_difference_pa: max_dp,
        cavitation_time_s: cavitation,
        max_valve_stroke: max_stroke,
        speed_tracking_rms_rad_s: (tracking / samples.len().max(1) as f64).sqrt(),
        requirements,
        solver: rec.stats,
    }
}
