//! `drive-step`: open-loop check of the hydraulic drive. In still water, the valves get a
//! command profile (hold, haul in, pay out, hold) so pressures, flows, speeds and the relief and
//! cavitation limits can be looked at before a controller exists.

use super::metrics::{Contact, Range, SeabedContact};
use super::online::{Extent, Largest, Smallest};
use super::sink::{Keep, Sink, Tee};
use super::{Recording, simulate_into};
use crate::Result;
use crate::environment::RigMotion;
use crate::params::Params;
use crate::plant::{Driven, Plant, Sample};
use crate::sim::{RunStats, Schedule, check_kept, output_rows};
use serde::Serialize;

/// Piecewise-constant valve command: `(from time [s], command)`, sorted by time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CommandProfile(pub Vec<(f64, f64)>);

impl CommandProfile {
    /// Hold 1 s, `+amplitude` (haul in) for 2 s, `−amplitude` (pay out) for 2 s, then hold.
    pub fn step(amplitude: f64) -> Self {
        CommandProfile(vec![
            (0.0, 0.0),
            (1.0, amplitude),
            (3.0, -amplitude),
            (5.0, 0.0),
        ])
    }

    /// Alternating `±amplitude` every `half_period_s` from 1 s until `duration_s` (a long
    /// open-loop exercise of the drive, used by the benchmark).
    pub fn square(amplitude: f64, half_period_s: f64, duration_s: f64) -> Self {
        let mut points = vec![(0.0, 0.0)];
        let mut t = 1.0;
        let mut sign = 1.0;
        while t < duration_s {
            points.push((t, sign * amplitude));
            sign = -sign;
            t += half_period_s;
        }
        CommandProfile(points)
    }

    /// Command in force at `t`.
    pub fn at(&self, t: f64) -> f64 {
        self.0
            .iter()
            .take_while(|(t0, _)| *t0 <= t)
            .last()
            .map_or(0.0, |(_, u)| *u)
    }
}

/// The profile as a schedule that sets the plant's held command at each breakpoint.
struct Breakpoints<'a> {
    profile: &'a CommandProfile,
}

impl Schedule<Driven<'_>> for Breakpoints<'_> {
    fn next_event(&self, t: f64) -> f64 {
        self.profile
            .0
            .iter()
            .map(|(t0, _)| *t0)
            .find(|t0| *t0 > t)
            .unwrap_or(f64::INFINITY)
    }
    fn apply(&mut self, t: f64, _y: &[f64], system: &mut Driven<'_>) {
        system.valve_command = self.profile.at(t);
    }
}

/// Metrics of an open-loop drive run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: &'static str,
    pub sheaves: u32,
    pub duration_s: f64,
    pub profile: CommandProfile,
    pub payload_m: Range,
    pub pressure_a_pa: Range,
    pub pressure_b_pa: Range,
    pub supply_pressure_pa: Range,
    /// Largest |p_A − p_B| and the relief cracking pressure it is bounded by.
    pub max_pressure_difference_pa: f64,
    pub relief_pressure_pa: f64,
    pub max_relief_flow_m3_s: f64,
    /// Lowest chamber pressure and the vapour pressure it must stay above.
    pub min_pressure_pa: f64,
    pub vapour_pressure_pa: f64,
    /// Time with a chamber inside the cavitation zone.
    pub cavitation_time_s: f64,
    pub max_motor_speed_rad_s: f64,
    /// The motors' catalogue maximum speed (`motor.max_speed_rpm`) [rad/s].
    pub motor_speed_limit_rad_s: f64,
    /// Where the payload reached the seabed: contact speed and the hardest push.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seabed_contact: Option<SeabedContact>,
    pub max_valve_stroke: f64,
    pub max_hpu_flow_m3_s: f64,
    pub max_hpu_power_w: f64,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    pub max_drum_torque_nm: f64,
    /// What an open-loop run must not hide: slack wire, load pressure at the relief setting,
    /// cavitation, motor over-speed, a hard seabed impact.
    pub flags: Vec<String>,
    pub solver: RunStats,
}

/// Run the profile on `sheaves` sheaves for `duration_s`, heave switched off.
pub fn run(
    p: &Params,
    sheaves: u32,
    duration_s: f64,
    profile: &CommandProfile,
) -> Result<(Recording, Summary)> {
    check_kept(duration_s, p.solver.output_interval_s)?;
    let mut keep = Keep::all(output_rows(duration_s, p.solver.output_interval_s) as usize);
    let summary = run_into(p, sheaves, duration_s, profile, &mut keep)?;
    let rec = Recording {
        samples: keep.samples,
        stats: summary.solver,
    };
    Ok((rec, summary))
}

/// [`run`] with every sample handed to `sink` as it is produced, the summary computed from
/// the same stream.
pub fn run_into(
    p: &Params,
    sheaves: u32,
    duration_s: f64,
    profile: &CommandProfile,
    sink: &mut dyn Sink,
) -> Result<Summary> {
    let mut still = p.clone();
    still.heave.amplitude_m = 0.0;
    let plant = Plant::hydraulic(&still, sheaves)?;
    let mut motion = RigMotion::from_params(&still)?;
    let mut schedule = Breakpoints { profile };
    let start = motion.at(0.0);
    let mut record = DriveRecord::default();
    let stats = simulate_into(
        &plant,
        &mut motion,
        &plant.initial_state(start),
        &p.solver,
        duration_s,
        &mut schedule,
        &mut Tee(&mut record, sink),
    )?;
    Ok(record.finish(p, &plant, duration_s, profile, stats))
}

/// The extremes of an open-loop run, fed one sample at a time.
#[derive(Debug, Clone)]
struct DriveRecord {
    payload: Extent,
    pressure_a: Extent,
    pressure_b: Extent,
    supply: Extent,
    max_dp: Largest,
    max_relief_flow: Largest,
    min_pressure: Smallest,
    cavitating: usize,
    top_speed: Largest,
    max_stroke: Largest,
    max_hpu_flow: Largest,
    max_hpu_power: Largest,
    max_tension: Largest,
    min_tension: Smallest,
    max_torque: Largest,
    slack: usize,
    contact: Contact,
}

impl Default for DriveRecord {
    fn default() -> Self {
        let low = Largest(f64::NEG_INFINITY);
        DriveRecord {
            payload: Extent::default(),
            pressure_a: Extent::default(),
            pressure_b: Extent::default(),
            supply: Extent::default(),
            max_dp: low,
            max_relief_flow: low,
            min_pressure: Smallest(f64::INFINITY),
            cavitating: 0,
            top_speed: Largest(0.0),
            max_stroke: low,
            max_hpu_flow: low,
            max_hpu_power: low,
            max_tension: low,
            min_tension: Smallest(f64::INFINITY),
            max_torque: low,
            slack: 0,
            contact: Contact::default(),
        }
    }
}

impl Sink for DriveRecord {
    fn push(&mut self, s: &Sample) -> Result<()> {
        self.payload.push(s.payload);
        if let Some(h) = &s.hydraulic {
            self.pressure_a.push(h.pressure_a);
            self.pressure_b.push(h.pressure_b);
            self.supply.push(h.supply_pressure);
            self.max_dp.push((h.pressure_a - h.pressure_b).abs());
            self.max_relief_flow.push(h.relief_flow.abs());
            self.min_pressure.push(h.pressure_a.min(h.pressure_b));
            self.cavitating += usize::from(h.cavitating);
            self.top_speed.push(h.motor_speed.abs());
            self.max_stroke.push(h.valve_stroke.abs());
            self.max_hpu_flow.push(h.hpu_flow);
            self.max_hpu_power.push(h.hpu_power);
        }
        for t in &s.wire_tension {
            self.max_tension.push(*t);
            self.min_tension.push(*t);
        }
        // Slack = the spring carries nothing (a wire cannot push; docs/model.md §2–4).
        self.slack += usize::from(s.wire_force.iter().any(|w| *w <= 0.0));
        self.max_torque.push(s.drum_torque.abs());
        self.contact.push(s);
        Ok(())
    }
}

impl DriveRecord {
    fn finish(
        &self,
        p: &Params,
        plant: &Plant,
        duration_s: f64,
        profile: &CommandProfile,
        solver: RunStats,
    ) -> Summary {
        let dt = p.solver.output_interval_s;
        let landing_speed_limit_m_s = p.load_cases.max_landing_speed_m_s;
        let motor = match &plant.drive {
            crate::plant::DrumDrive::Hydraulic(d) => d.motor,
            _ => unreachable!("drive-step always builds the hydraulic plant"),
        };
        let dt_slack = self.slack as f64 * dt;
        let max_dp = self.max_dp.0;
        let cavitation = self.cavitating as f64 * dt;
        let mut flags = Vec::new();
        if dt_slack > 0.0 {
            flags.push(format!("a wire section was slack for {dt_slack:.2} s"));
        }
        if max_dp >= motor.relief_pressure {
            flags.push(format!(
                "the load pressure reached {:.0} bar, at or above the relief setting {:.0} bar",
                max_dp / 1e5,
                motor.relief_pressure / 1e5
            ));
        }
        if cavitation > 0.0 {
            flags.push(format!(
                "a motor chamber was in the cavitation zone for {cavitation:.2} s"
            ));
        }
        let top_speed = self.top_speed.0;
        if top_speed > motor.max_speed {
            flags.push(format!(
                "the motors ran at {:.0} % of their catalogue maximum speed ({:.0} rpm)",
                100.0 * top_speed / motor.max_speed,
                motor.max_speed * 30.0 / std::f64::consts::PI
            ));
        }
        let contact = self.contact.contact(plant.rig.submerged_weight());
        if let Some(c) = contact.filter(|c| {
            c.contact_speed_m_s > landing_speed_limit_m_s || c.peak_seabed_force_ratio > 1.0
        }) {
            flags.push(format!(
                "the payload hit the seabed at {:.2} m/s (soft landing: at most {landing_speed_limit_m_s} m/s), \
                 pushed back with {:.1} times its submerged weight",
                c.contact_speed_m_s, c.peak_seabed_force_ratio
            ));
        }
        Summary {
            scenario: "drive-step",
            sheaves: plant.rig.reeving.sheaves as u32,
            duration_s,
            profile: profile.clone(),
            payload_m: self.payload.range(),
            pressure_a_pa: self.pressure_a.range(),
            pressure_b_pa: self.pressure_b.range(),
            supply_pressure_pa: self.supply.range(),
            max_pressure_difference_pa: max_dp,
            relief_pressure_pa: motor.relief_pressure,
            max_relief_flow_m3_s: self.max_relief_flow.0,
            min_pressure_pa: self.min_pressure.0,
            vapour_pressure_pa: motor.vapour_pressure,
            cavitation_time_s: cavitation,
            max_motor_speed_rad_s: top_speed,
            motor_speed_limit_rad_s: motor.max_speed,
            seabed_contact: contact,
            max_valve_stroke: self.max_stroke.0,
            max_hpu_flow_m3_s: self.max_hpu_flow.0,
            max_hpu_power_w: self.max_hpu_power.0,
            max_wire_force_n: self.max_tension.0,
            min_wire_force_n: self.min_tension.0,
            max_drum_torque_nm: self.max_torque.0,
            flags,
            solver,
        }
    }
}
