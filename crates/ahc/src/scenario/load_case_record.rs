//! A load case's summary (docs/model.md §9) fed one sample at a time as the run produces them
//! (docs/outputs.md §4.1): every metric of [`Summary`] from the samples alone, as a reader of
//! `timeseries.csv` would compute them, without keeping the record.

use super::criteria::{Criteria, Judged, RECORD_STATISTIC, ResponseRecord};
use super::energy::{EnergyRecord, Oil};
use super::lift::LineRecord;
use super::load_case::{
    Landing, LoadCase, POSITION_BAND_M, Requirements, StartTransient, Summary, Uncompensated,
};
use super::metrics::{RunRecord, Window};
use super::online::{Largest, Sum};
use super::requirement::Requirement;
use super::sea::{SeaRecord, residual};
use super::sink::Sink;
use super::static_hold::WireRequirements;
use crate::Result;
use crate::control::cascade::Cascade;
use crate::control::trajectory::Reference;
use crate::params::{ControlMode, Params};
use crate::plant::{Plant, Sample};
use crate::sim::{RunStats, output_rows};
use std::f64::consts::PI;

/// LC2's touchdown and the lift-offs after it.
#[derive(Debug, Clone, Default)]
struct LandingRecord {
    contact: Option<(f64, f64)>,
    touching: bool,
    lift_offs: usize,
}

impl LandingRecord {
    fn push(&mut self, s: &Sample) {
        let touching = s.seabed_force > 0.0;
        if self.contact.is_none() {
            if !touching {
                return;
            }
            self.contact = Some((s.t, s.payload_velocity.abs()));
        } else if self.touching && !touching {
            self.lift_offs += 1;
        }
        self.touching = touching;
    }

    fn finish(&self, lowering_start_s: f64, duration_s: f64) -> Landing {
        let Some((t, speed)) = self.contact else {
            let why = format!("no seabed contact within the run ({duration_s:.1} s)");
            return Landing {
                lowering_time_s: Err(why.clone()),
                landing_speed_m_s: Err(why.clone()),
                touchdown_time_s: Err(why.clone()),
                lift_offs: Err(why),
            };
        };
        Landing {
            lowering_time_s: Ok(t - lowering_start_s),
            landing_speed_m_s: Ok(speed),
            touchdown_time_s: Ok(t),
            lift_offs: Ok(self.lift_offs as f64),
        }
    }
}

/// LC1's start: the largest error before the window, and the sample after the last one
/// outside the ±1 cm band.
#[derive(Debug, Clone)]
struct StartRecord {
    window_start_s: f64,
    deviation: Largest,
    first_s: Option<f64>,
    left_band: bool,
    outside_now: bool,
    back_at_s: Option<f64>,
}

impl StartRecord {
    fn new(window_start_s: f64) -> Self {
        StartRecord {
            window_start_s,
            deviation: Largest(0.0),
            first_s: None,
            left_band: false,
            outside_now: false,
            back_at_s: None,
        }
    }

    fn push(&mut self, s: &Sample) {
        let error = residual(s).abs();
        if s.t < self.window_start_s {
            self.deviation.push(error);
        }
        self.first_s.get_or_insert(s.t);
        if self.outside_now {
            self.back_at_s = Some(s.t);
        }
        self.outside_now = error > POSITION_BAND_M;
        self.left_band |= self.outside_now;
    }

    fn finish(&self) -> StartTransient {
        let settling = match (self.left_band, self.outside_now) {
            (false, _) => self.first_s.ok_or_else(|| "no samples".to_string()),
            (true, false) => Ok(self.back_at_s.unwrap_or_default()),
            (true, true) => Err(format!(
                "the payload is outside the ±{:.0} mm band at the end of the run",
                POSITION_BAND_M * 1e3
            )),
        };
        StartTransient {
            start_deviation_m: Ok(self.deviation.0),
            settling_time_s: settling,
        }
    }
}

/// Every metric of a load case's [`Summary`], fed one sample at a time.
pub struct LoadCaseRecord<'a> {
    p: &'a Params,
    plant: &'a Plant,
    case: LoadCase,
    duration_s: f64,
    /// LC3 judges the record after its run-in (docs/seas.md §7): the start from rest in a sea
    /// already moving is not part of the sea state.
    from_s: f64,
    lowering_start_s: Option<f64>,
    run: RunRecord,
    sea: Option<SeaRecord>,
    landing: Option<LandingRecord>,
    start: Option<StartRecord>,
    line: LineRecord,
    responses: ResponseRecord,
    energy: EnergyRecord,
    max_stroke: Largest,
    max_dp: Largest,
    max_pressure: Largest,
    top_speed: Largest,
    cavitating: usize,
    tracking: Sum,
    samples: usize,
}

impl<'a> LoadCaseRecord<'a> {
    /// The record of `case` on `plant` over `duration_s` under `reference`, its windows counted
    /// in heave periods of `period_s`.
    pub fn new(
        p: &'a Params,
        plant: &'a Plant,
        case: LoadCase,
        reference: &Reference,
        duration_s: f64,
        period_s: f64,
    ) -> Result<Self> {
        let window = match case {
            LoadCase::Heave | LoadCase::Sea | LoadCase::Splash => Window::LastPeriods,
            LoadCase::Landing => Window::AfterContact,
        };
        let run = RunRecord::new(window, duration_s, period_s);
        let settling = p.load_cases.sea_settling_s;
        let dt = p.solver.output_interval_s;
        // The whole run's samples: at least as many as the record holds.
        let expected = output_rows(duration_s, dt) as usize;
        let window_start = window
            .start_after(None, duration_s, period_s)
            .unwrap_or(f64::INFINITY);
        let start = (case == LoadCase::Heave).then(|| StartRecord::new(window_start));
        // docs/model.md §15.4: LC1's energy in its evaluation window (the steady cycle), LC3's
        // after the run-in, the others' over the whole run.
        let energy_from = match case {
            LoadCase::Heave if window_start.is_finite() => window_start,
            LoadCase::Sea => settling,
            _ => 0.0,
        };
        Ok(LoadCaseRecord {
            p,
            plant,
            case,
            duration_s,
            from_s: if case == LoadCase::Sea {
                settling - 1e-9
            } else {
                f64::NEG_INFINITY
            },
            lowering_start_s: reference.start_time(),
            run,
            sea: (case == LoadCase::Sea).then(|| SeaRecord::new(settling, dt, expected)),
            // The splash's descent has a start time too, but only LC2 lands (docs/model.md §9).
            landing: (reference.start_time())
                .filter(|_| case == LoadCase::Landing)
                .map(|_| LandingRecord::default()),
            start,
            line: match plant.rig.lift {
                Some(_) => LineRecord::with_capacity(expected),
                None => LineRecord::default(),
            },
            responses: ResponseRecord::new(plant)?,
            energy: EnergyRecord::new(energy_from, Oil::of(&p.hpu)),
            max_stroke: Largest(0.0),
            max_dp: Largest(0.0),
            max_pressure: Largest(0.0),
            top_speed: Largest(0.0),
            cavitating: 0,
            tracking: Sum::default(),
            samples: 0,
        })
    }

    /// The summary of everything pushed, with the run's solver statistics and LC1's
    /// uncompensated reference.
    pub fn finish(&self, stats: RunStats, uncompensated: Option<Uncompensated>) -> Result<Summary> {
        let (p, plant, case) = (self.p, self.plant, self.case);
        let m = self.run.finish(&plant.rig.static_tensions()?);
        let sea = self.sea.as_ref().map(SeaRecord::finish);
        let landing = (self.landing.as_ref())
            .zip(self.lowering_start_s)
            .map(|(l, t0)| l.finish(t0, self.duration_s));
        let start = self.start.as_ref().map(StartRecord::finish);
        let dt = p.solver.output_interval_s;
        let max_stroke = self.max_stroke.0;
        let max_dp = self.max_dp.0;
        let cavitation = self.cavitating as f64 * dt;
        let lc = &p.load_cases;
        let submerged_weight = plant.rig.payload_weight();
        let top_speed = self.top_speed.0;
        let requirements = Requirements {
            compensation_efficiency: (case == LoadCase::Heave).then(|| {
                Requirement::at_least(
                    &m.window.compensation_efficiency,
                    lc.min_compensation_efficiency,
                )
            }),
            rms_efficiency: sea
                .as_ref()
                .map(|s| Requirement::at_least(&s.rms_efficiency, lc.min_rms_efficiency)),
            lowering_time_s: landing
                .as_ref()
                .map(|l| Requirement::below(&l.lowering_time_s, lc.max_lowering_time_s)),
            landing_speed_m_s: landing
                .as_ref()
                .map(|l| Requirement::at_most(&l.landing_speed_m_s, lc.max_landing_speed_m_s)),
            peak_seabed_force_n: (case == LoadCase::Landing)
                .then(|| Requirement::at_most(m.peak_seabed_force_n, submerged_weight)),
            lift_offs: landing.as_ref().map(|l| {
                Requirement::at_most(&l.lift_offs, 0.0)
                    .explained("bounced: the payload lifted off the seabed after touchdown")
            }),
            wire: WireRequirements::check(p, &m),
            max_valve_stroke: Requirement::below(max_stroke, 1.0)
                .explained("saturated: the valves reached full stroke"),
            max_pressure_difference_pa: Requirement::below(
                max_dp,
                p.motor.relief_pressure_bar * 1e5,
            )
            .explained("reached the relief setting"),
            cavitation_time_s: Requirement::at_most(cavitation, 0.0)
                .explained("a motor chamber entered the cavitation zone"),
            max_motor_speed_rad_s: Requirement::at_most(
                top_speed,
                p.motor.max_speed_rpm * PI / 30.0,
            )
            .explained("over-speed: the motors ran above their catalogue maximum speed"),
        };
        let responses = self.responses.finish();
        let criteria = Criteria::judge(
            p,
            &Judged::record(
                &responses,
                landing.as_ref().map(|l| l.landing_speed_m_s.clone()),
            ),
            responses.statics,
            RECORD_STATISTIC,
        );
        Ok(Summary {
            scenario: case,
            sheaves: plant.rig.reeving.sheaves as u32,
            duration_s: self.duration_s,
            controller: controller_name(p).into(),
            gains: Cascade::new(plant, &p.controller)
                .map(|c| c.gains)
                .unwrap_or_default(),
            window: m.window.clone(),
            uncompensated,
            start,
            landing,
            sea_kind: (case == LoadCase::Sea).then_some(p.sea.kind),
            sea,
            peak_seabed_force_n: m.peak_seabed_force_n,
            seabed_contact: match case {
                LoadCase::Landing => None,
                _ => self.run.contact().contact(submerged_weight),
            },
            line: self.line.finish(plant.rig.lift.as_ref()),
            energy: self.energy.finish(),
            max_wire_force_n: m.max_wire_force_n,
            min_wire_force_n: m.min_wire_force_n,
            min_tension_ratio: m.min_tension_ratio,
            min_slip_margin: m.min_slip_margin,
            max_drum_torque_nm: m.max_drum_torque_nm,
            wire_tension_n: m.wire_tension_n,
            max_pressure_pa: self.max_pressure.0,
            max_pressure_difference_pa: max_dp,
            cavitation_time_s: cavitation,
            max_valve_stroke: max_stroke,
            max_motor_speed_rad_s: top_speed,
            speed_tracking_rms_rad_s: (self.tracking.sum / self.samples.max(1) as f64).sqrt(),
            requirements,
            responses,
            criteria,
            solver: stats,
        })
    }
}

impl Sink for LoadCaseRecord<'_> {
    fn push(&mut self, s: &Sample) -> Result<()> {
        if s.t < self.from_s {
            return Ok(());
        }
        self.samples += 1;
        self.run.push(s);
        if let Some(sea) = &mut self.sea {
            sea.push(s);
        }
        if let Some(l) = &mut self.landing {
            l.push(s);
        }
        if let Some(st) = &mut self.start {
            st.push(s);
        }
        self.line.push(s);
        self.responses.push(s);
        self.energy.push(s);
        if let Some(h) = &s.hydraulic {
            self.max_stroke.push(h.valve_stroke.abs());
            self.max_dp.push((h.pressure_a - h.pressure_b).abs());
            self.max_pressure.push(h.pressure_a.max(h.pressure_b));
            self.top_speed.push(h.motor_speed.abs());
            self.cavitating += usize::from(h.cavitating);
            if let Some(c) = s.control {
                self.tracking
                    .push((c.motor_speed_ref - h.motor_speed).powi(2));
            }
        }
        Ok(())
    }
}

/// What the summary calls the controller that ran.
fn controller_name(p: &Params) -> &'static str {
    match (p.controller.mode, p.controller.flow_feedforward) {
        (ControlMode::Sampled, true) => "sampled cascade P-PI with valve-flow feed-forward",
        (ControlMode::Sampled, false) => "sampled plain cascade P-PI (paper)",
        (ControlMode::Continuous, true) => "continuous cascade P-PI with valve-flow feed-forward",
        (ControlMode::Continuous, false) => "continuous plain cascade P-PI (paper)",
    }
}
