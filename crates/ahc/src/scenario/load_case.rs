//! Load cases (paper §2, §6.3; docs/model.md §9): LC1 `heave` — hold the submerged payload still under
//! heave; LC2 `landing` — lower it 5 m onto the seabed and keep compensating there.

use super::Recording;
use super::closed_loop;
use super::criteria::{Criteria, Responses};
use super::lift::LineMetrics;
use super::load_case_record::LoadCaseRecord;
use super::metrics::{Range, SeabedContact, WindowMetrics};
use super::requirement::{self, Measured, Requirement, deserialize_measured, serialize_measured};
use super::sea::SeaMetrics;
use super::sink::{Discard, Keep, Sink, Tee};
use super::static_hold::{self, WireRequirements};
use crate::Result;
use crate::control::cascade::Gains;
use crate::control::trajectory::Reference;
use crate::environment::RigMotion;
use crate::params::{CompensatorKind, Params, SeaKind};
use crate::plant::Plant;
use crate::sim::{RunStats, output_rows};
use serde::{Deserialize, Serialize};

/// Which load case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoadCase {
    Heave,
    Landing,
    /// LC3: hold the payload in an irregular sea (docs/seas.md §7).
    Sea,
    /// LC4: lower the payload on its lift line from in air through the splash zone in an
    /// irregular sea (docs/model.md §13.3).
    Splash,
}

/// Time LC4 runs on after the splash zone's descent ends [s].
pub const SPLASH_AFTER_S: f64 = 30.0;

/// Position band of the paper's Fig 16 (±1 cm): LC1 reports when the payload settles into it.
pub const POSITION_BAND_M: f64 = crate::paper::LC1_PAYLOAD_AMPLITUDE_M;

/// Every docs/model.md §9 requirement of a run (LC-specific ones absent for the other case).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Requirements {
    /// LC1: η ≥ the configured minimum.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensation_efficiency: Option<Requirement>,
    /// LC3: η_rms ≥ the configured minimum.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rms_efficiency: Option<Requirement>,
    /// LC2: from lowering start to first contact.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lowering_time_s: Option<Requirement>,
    /// LC2 soft landing: first-contact speed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub landing_speed_m_s: Option<Requirement>,
    /// LC2 soft landing, no impact spike: the seabed never pushes harder than the payload's
    /// submerged weight.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_seabed_force_n: Option<Requirement>,
    /// LC2 soft landing: one touchdown, no lift-off afterwards.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lift_offs: Option<Requirement>,
    /// Never slack, within MBL / safety factor, no slip.
    #[serde(flatten)]
    pub wire: WireRequirements,
    /// Valves inside their stroke (1 = saturated).
    pub max_valve_stroke: Requirement,
    /// Load pressure below the relief setting.
    pub max_pressure_difference_pa: Requirement,
    /// No chamber in the cavitation zone.
    pub cavitation_time_s: Requirement,
    /// The motors within their catalogue maximum speed.
    pub max_motor_speed_rad_s: Requirement,
}

impl Requirements {
    /// Every requirement that applies, by name.
    pub fn entries(&self) -> Vec<(&'static str, &Requirement)> {
        let optional = [
            ("compensation_efficiency", &self.compensation_efficiency),
            ("rms_efficiency", &self.rms_efficiency),
            ("lowering_time_s", &self.lowering_time_s),
            ("landing_speed_m_s", &self.landing_speed_m_s),
            ("peak_seabed_force_n", &self.peak_seabed_force_n),
            ("lift_offs", &self.lift_offs),
        ];
        let mut all: Vec<_> = optional
            .into_iter()
            .filter_map(|(n, r)| r.as_ref().map(|r| (n, r)))
            .collect();
        all.extend(self.wire.entries());
        all.extend([
            ("max_valve_stroke", &self.max_valve_stroke),
            (
                "max_pressure_difference_pa",
                &self.max_pressure_difference_pa,
            ),
            ("cavitation_time_s", &self.cavitation_time_s),
            ("max_motor_speed_rad_s", &self.max_motor_speed_rad_s),
        ]);
        all
    }

    /// The failed requirements, each with value and limit or the reason.
    pub fn failures(&self) -> Vec<String> {
        requirement::failures(self.entries())
    }
}

/// The uncompensated reference of LC1 (drum held, same heave, same evaluation window).
#[derive(Debug, Clone, PartialEq)]
pub struct Uncompensated {
    pub payload_peak_to_peak_m: Measured,
    pub compensation_efficiency: Measured,
}

impl Serialize for Uncompensated {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        serialize_measured(
            s,
            &[
                ("payload_peak_to_peak_m", &self.payload_peak_to_peak_m),
                ("compensation_efficiency", &self.compensation_efficiency),
            ],
        )
    }
}

impl<'de> Deserialize<'de> for Uncompensated {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let [payload_peak_to_peak_m, compensation_efficiency] =
            deserialize_measured(d, ["payload_peak_to_peak_m", "compensation_efficiency"])?;
        Ok(Uncompensated {
            payload_peak_to_peak_m,
            compensation_efficiency,
        })
    }
}

/// LC1's start: how far the payload strays before the evaluation window and when it settles
/// into the ±1 cm band for good: the evaluation window alone would hide the start.
#[derive(Debug, Clone, PartialEq)]
pub struct StartTransient {
    /// Largest `|x − x_ref|` before the evaluation window (the whole run without one) [m].
    pub start_deviation_m: Measured,
    /// First time after which `|x − x_ref|` stays within ±1 cm to the end [s].
    pub settling_time_s: Measured,
}

impl Serialize for StartTransient {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        serialize_measured(
            s,
            &[
                ("start_deviation_m", &self.start_deviation_m),
                ("settling_time_s", &self.settling_time_s),
            ],
        )
    }
}

impl<'de> Deserialize<'de> for StartTransient {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let [start_deviation_m, settling_time_s] =
            deserialize_measured(d, ["start_deviation_m", "settling_time_s"])?;
        Ok(StartTransient {
            start_deviation_m,
            settling_time_s,
        })
    }
}

/// LC2's landing (docs/model.md §9), each absent with the reason when the payload never touched.
#[derive(Debug, Clone, PartialEq)]
pub struct Landing {
    /// From lowering start to first seabed contact [s].
    pub lowering_time_s: Measured,
    /// `|ẋ|` at first contact [m/s].
    pub landing_speed_m_s: Measured,
    /// Time of first contact [s].
    pub touchdown_time_s: Measured,
    /// Times the seabed force fell back to zero after first contact (0: one touchdown).
    pub lift_offs: Measured,
}

impl Serialize for Landing {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        serialize_measured(
            s,
            &[
                ("lowering_time_s", &self.lowering_time_s),
                ("landing_speed_m_s", &self.landing_speed_m_s),
                ("touchdown_time_s", &self.touchdown_time_s),
                ("lift_offs", &self.lift_offs),
            ],
        )
    }
}

impl<'de> Deserialize<'de> for Landing {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let [
            lowering_time_s,
            landing_speed_m_s,
            touchdown_time_s,
            lift_offs,
        ] = deserialize_measured(
            d,
            [
                "lowering_time_s",
                "landing_speed_m_s",
                "touchdown_time_s",
                "lift_offs",
            ],
        )?;
        Ok(Landing {
            lowering_time_s,
            landing_speed_m_s,
            touchdown_time_s,
            lift_offs,
        })
    }
}

/// docs/model.md §9 metrics of one load-case run (SI, units in the key names).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub scenario: LoadCase,
    pub sheaves: u32,
    pub duration_s: f64,
    pub controller: String,
    pub gains: Gains,
    /// LC1: the last 3 heave periods; LC2: from first contact + 2 periods (docs/model.md §9.2).
    #[serde(flatten)]
    pub window: WindowMetrics,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uncompensated: Option<Uncompensated>,
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub start: Option<StartTransient>,
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub landing: Option<Landing>,
    /// LC3: the sea that ran (`sinusoid` reads as JONSWAP there, docs/seas.md §7).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sea_kind: Option<SeaKind>,
    /// LC3's irregular-sea metrics of the record after settling.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub sea: Option<SeaMetrics>,
    pub peak_seabed_force_n: f64,
    /// LC1, LC3, LC4: where the payload reached the seabed all the same (LC2 reports its
    /// landing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seabed_contact: Option<SeabedContact>,
    /// The lift line's tensions, slack and snap events and motions, with a lift line.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<LineMetrics>,
    /// HPU power and where it goes as heat (docs/model.md §15.4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub energy: Option<super::energy::Energy>,
    /// Upper-end tension of every section, section 0 = lead line at the drum (docs/model.md §9.2).
    pub wire_tension_n: Vec<Range>,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    pub min_tension_ratio: f64,
    pub min_slip_margin: f64,
    pub max_drum_torque_nm: f64,
    pub max_pressure_pa: f64,
    pub max_pressure_difference_pa: f64,
    pub cavitation_time_s: f64,
    pub max_valve_stroke: f64,
    pub max_motor_speed_rad_s: f64,
    /// RMS of motor speed reference minus motor speed [rad/s].
    pub speed_tracking_rms_rad_s: f64,
    pub requirements: Requirements,
    /// The responses the lift-planning criteria judge, and the criteria judged on this
    /// record's extremes (docs/plan.md §1).
    pub responses: Responses,
    pub criteria: Criteria,
    pub solver: RunStats,
}

impl Summary {
    pub fn passed(&self) -> bool {
        self.requirements.failures().is_empty()
    }

    /// LC2's lowering time, when the payload touched down [s].
    pub fn lowering_time(&self) -> Option<f64> {
        self.landing.as_ref()?.lowering_time_s.clone().ok()
    }

    /// LC2's first-contact speed, when the payload touched down [m/s].
    pub fn landing_speed(&self) -> Option<f64> {
        self.landing.as_ref()?.landing_speed_m_s.clone().ok()
    }

    /// η of the evaluation window, 0 when it could not be computed (for objectives that need
    /// a number; the summary itself keeps the reason).
    pub fn efficiency_or_zero(&self) -> f64 {
        self.window.compensation_efficiency.clone().unwrap_or(0.0)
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

/// [`run`] for its summary alone: no sample is kept (sweeps, tuning, operability cells).
pub fn summary(
    p: &Params,
    sheaves: u32,
    case: LoadCase,
    duration_s: Option<f64>,
) -> Result<Summary> {
    let (summary, _) = Setup::new(p, sheaves, case, duration_s)?.run(&mut Discard, &mut Discard)?;
    Ok(summary)
}

/// The uncompensated run of LC1 (drum held), kept for figures and reports.
pub type ReferenceRun = (Recording, static_hold::Summary);

/// [`run`], also handing back the uncompensated reference run of LC1 it compares against.
/// `duration_s` is the run's length; for LC3 the record's after the run-in
/// (`load_cases.sea_settling_s`), as for `operability` (docs/seas.md §7).
pub fn run_with_reference(
    p: &Params,
    sheaves: u32,
    case: LoadCase,
    duration_s: Option<f64>,
) -> Result<(Recording, Summary, Option<ReferenceRun>)> {
    let setup = Setup::new(p, sheaves, case, duration_s)?;
    crate::sim::check_kept(setup.duration_s, p.solver.output_interval_s)?;
    let mut keep = Keep::all(setup.samples());
    let mut held = Keep::all(setup.samples());
    let (summary, reference) = setup.run(&mut keep, &mut held)?;
    let rec = Recording {
        samples: keep.samples,
        stats: summary.solver,
    };
    let reference = reference.map(|s| {
        let rec = Recording {
            samples: held.samples,
            stats: s.solver,
        };
        (rec, s)
    });
    Ok((rec, summary, reference))
}

/// A load case ready to run: its sea, plant, reference and length, known before the first
/// sample so that a front end can size what it keeps.
pub struct Setup {
    params: Params,
    sheaves: u32,
    case: LoadCase,
    plant: Plant,
    reference: Reference,
    motion: RigMotion,
    /// The run's whole length (LC3: run-in and record) [s].
    pub duration_s: f64,
}

impl Setup {
    /// `duration_s` as for [`run_with_reference`].
    pub fn new(p: &Params, sheaves: u32, case: LoadCase, duration_s: Option<f64>) -> Result<Setup> {
        let p = match case {
            LoadCase::Sea | LoadCase::Splash => crate::environment::irregular(p),
            LoadCase::Heave | LoadCase::Landing => p.clone(),
        };
        let mut plant = Plant::hydraulic(&p, sheaves)?;
        let lc = &p.load_cases;
        let (reference, duration_s) = match case {
            LoadCase::Heave => (Reference::hold(), duration_s.unwrap_or(lc.heave_duration_s)),
            LoadCase::Landing => {
                let r = Reference::lowering(&p.lowering, super::lowering_distance(&p))?;
                let c = &p.compensator;
                if c.kind == CompensatorKind::SemiActive
                    && c.lock_for_landing
                    && let Some(t) = r.start_time()
                {
                    plant.lock_compensator(t);
                }
                (r, duration_s.unwrap_or(lc.landing_duration_s))
            }
            LoadCase::Sea => (
                Reference::hold(),
                lc.sea_settling_s + duration_s.unwrap_or(lc.sea_duration_s),
            ),
            LoadCase::Splash => {
                let l = &p.lift;
                let distance = 2.0 * l.clearance_m + p.payload.height_m;
                let r = Reference::descent(
                    lc.sea_settling_s,
                    distance,
                    l.splash_speed_m_s,
                    l.splash_accel_m_s2,
                );
                let end = r.end_time().unwrap_or(lc.sea_settling_s);
                (r, duration_s.unwrap_or(end + SPLASH_AFTER_S))
            }
        };
        crate::sim::check_streamed(duration_s, p.solver.output_interval_s)?;
        let motion = RigMotion::from_params(&p)?;
        if let Some(end) = motion.end_s()
            && duration_s > end + 1e-9
        {
            return Err(crate::Error::invalid(
                "sea.file",
                format!("a record of {end} s"),
                format!("a record covering the run's {duration_s} s"),
            ));
        }
        Ok(Setup {
            params: p,
            sheaves,
            case,
            plant,
            reference,
            motion,
            duration_s,
        })
    }

    /// The parameters the run uses (LC3 and LC4: an irregular sea).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// How many samples the run records.
    pub fn samples(&self) -> usize {
        output_rows(self.duration_s, self.params.solver.output_interval_s) as usize
    }

    /// Run it: every sample into `sink` as it is produced, the summary computed from the same
    /// stream; LC1's drum-held reference run into `reference`.
    pub fn run(
        mut self,
        sink: &mut dyn Sink,
        reference: &mut dyn Sink,
    ) -> Result<(Summary, Option<static_hold::Summary>)> {
        let (p, plant, duration_s) = (&self.params, &self.plant, self.duration_s);
        let y0 = plant.steady_state(self.motion.at(0.0), 0.0);
        let period_s = self.motion.period_s(1.0 / p.heave.frequency_hz);
        let mut record =
            LoadCaseRecord::new(p, plant, self.case, &self.reference, duration_s, period_s)?;
        let stats = closed_loop::run_into(
            p,
            plant,
            &mut self.motion,
            &self.reference,
            &y0,
            duration_s,
            &mut Tee(&mut record, sink),
        )?;
        let held = match self.case {
            LoadCase::Heave => Some(static_hold::run_into(
                p,
                self.sheaves,
                duration_s,
                reference,
            )?),
            LoadCase::Landing | LoadCase::Sea | LoadCase::Splash => None,
        };
        let uncompensated = held.as_ref().map(|s| Uncompensated {
            payload_peak_to_peak_m: s.window.payload_peak_to_peak_m.clone(),
            compensation_efficiency: s.window.compensation_efficiency.clone(),
        });
        Ok((record.finish(stats, uncompensated)?, held))
    }
}
