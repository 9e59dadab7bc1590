//! `static-hold`: drum held, rig heaving (docs/model.md §9 "uncompensated reference").

use super::metrics::{Range, RunMetrics, RunRecord, SeabedContact, Window, WindowMetrics};
use super::requirement::{self, Requirement};
use super::sink::{Keep, Sink, Tee};
use super::{Recording, simulate_into};
use crate::Result;
use crate::environment::RigMotion;
use crate::params::Params;
use crate::plant::{DrumDrive, Plant, Sample};
use crate::sim::{NoEvents, RunStats, check_kept, output_rows};
use serde::Serialize;

/// Smallest tension as a share of its static value that still counts as "not slack"
/// (docs/model.md §9.2, the slack-sling criterion of offshore lifting standards).
pub const MIN_TENSION_RATIO: f64 = 0.1;

/// The wire requirements every run has (docs/model.md §9).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct WireRequirements {
    /// Never slack: every upper-end tension stays ≥ 10 % of its static value.
    pub min_tension_ratio: Requirement,
    /// Largest tension within MBL / safety factor.
    pub max_wire_force_n: Requirement,
    /// Eytelwein margin ≥ 1 at every sheave.
    pub min_slip_margin: Requirement,
}

impl WireRequirements {
    pub fn check(p: &Params, m: &RunMetrics) -> Self {
        WireRequirements {
            min_tension_ratio: Requirement::at_least(m.min_tension_ratio, MIN_TENSION_RATIO),
            max_wire_force_n: Requirement::at_most(
                m.max_wire_force_n,
                p.wire.min_breaking_load_n / p.wire.design_safety_factor,
            ),
            min_slip_margin: Requirement::at_least(m.min_slip_margin, 1.0),
        }
    }

    /// Every requirement by name.
    pub fn entries(&self) -> [(&'static str, &Requirement); 3] {
        [
            ("min_tension_ratio", &self.min_tension_ratio),
            ("max_wire_force_n", &self.max_wire_force_n),
            ("min_slip_margin", &self.min_slip_margin),
        ]
    }

    /// The failed ones, each with value and limit or the reason.
    pub fn failures(&self) -> Vec<String> {
        requirement::failures(self.entries())
    }
}

/// Metrics of an uncompensated run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: &'static str,
    pub sheaves: u32,
    pub duration_s: f64,
    /// Evaluation window (last 3 heave periods) and the motion in it.
    #[serde(flatten)]
    pub window: WindowMetrics,
    /// Upper-end tension of every section over the whole run, section 0 = lead line at the drum.
    pub wire_tension_n: Vec<Range>,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    /// Smallest tension over its static value (docs/model.md §9.2).
    pub min_tension_ratio: f64,
    pub max_drum_torque_nm: f64,
    pub max_seabed_force_n: f64,
    /// Where the heaving payload reached the seabed: contact speed and the hardest push.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seabed_contact: Option<SeabedContact>,
    /// Smallest Eytelwein margin seen (≥ 1: no slip anywhere).
    pub min_slip_margin: f64,
    pub requirements: WireRequirements,
    pub solver: RunStats,
}

/// Run `static-hold` for `sheaves` over `duration_s`.
pub fn run(p: &Params, sheaves: u32, duration_s: f64) -> Result<(Recording, Summary)> {
    check_kept(duration_s, p.solver.output_interval_s)?;
    let mut keep = Keep::all(output_rows(duration_s, p.solver.output_interval_s) as usize);
    let summary = run_into(p, sheaves, duration_s, &mut keep)?;
    let rec = Recording {
        samples: keep.samples,
        stats: summary.solver,
    };
    Ok((rec, summary))
}

/// [`run`] with every sample handed to `sink` as it is produced, the summary computed from
/// the same stream.
pub fn run_into(p: &Params, sheaves: u32, duration_s: f64, sink: &mut dyn Sink) -> Result<Summary> {
    let plant = Plant::new(p, sheaves, DrumDrive::Held)?;
    let mut motion = RigMotion::from_params(p)?;
    let y0 = plant.initial_state(motion.at(0.0));
    let period_s = motion.period_s(1.0 / p.heave.frequency_hz);
    let mut record = HoldRecord {
        run: RunRecord::new(Window::LastPeriods, duration_s, period_s),
    };
    let stats = simulate_into(
        &plant,
        &mut motion,
        &y0,
        &p.solver,
        duration_s,
        &mut NoEvents,
        &mut Tee(&mut record, sink),
    )?;
    record.finish(p, &plant, duration_s, stats)
}

/// The metrics of an uncompensated run, fed one sample at a time.
struct HoldRecord {
    run: RunRecord,
}

impl Sink for HoldRecord {
    fn push(&mut self, s: &Sample) -> Result<()> {
        self.run.push(s);
        Ok(())
    }
}

impl HoldRecord {
    fn finish(
        &self,
        p: &Params,
        plant: &Plant,
        duration_s: f64,
        stats: RunStats,
    ) -> Result<Summary> {
        let m = self.run.finish(&plant.rig.static_tensions()?);
        let contact = self.run.contact().contact(plant.rig.submerged_weight());
        Ok(summary(p, plant, duration_s, m, contact, stats))
    }
}

fn summary(
    p: &Params,
    plant: &Plant,
    duration_s: f64,
    m: RunMetrics,
    seabed_contact: Option<SeabedContact>,
    solver: RunStats,
) -> Summary {
    Summary {
        scenario: "static-hold",
        sheaves: plant.rig.reeving.sheaves as u32,
        duration_s,
        requirements: WireRequirements::check(p, &m),
        window: m.window,
        wire_tension_n: m.wire_tension_n,
        max_wire_force_n: m.max_wire_force_n,
        min_wire_force_n: m.min_wire_force_n,
        min_tension_ratio: m.min_tension_ratio,
        max_drum_torque_nm: m.max_drum_torque_nm,
        max_seabed_force_n: m.peak_seabed_force_n,
        seabed_contact,
        min_slip_margin: m.min_slip_margin,
        solver,
    }
}
