//! The controller in the loop: sampled (a [`Schedule`] that reads the sensors and holds the
//! command for one period) or continuous (the law inside the equations, integrator as a state).

use super::Recording;
use super::sink::{Keep, Sink};
use crate::control::acoustic::PayloadFeedback;
use crate::control::cascade::{Cascade, Output};
use crate::control::sensors::{Measurement, Sensors};
use crate::control::trajectory::Reference;
use crate::environment::{MotionSample, RigMotion};
use crate::params::{ControlMode, Feedback, Params};
use crate::plant::{ControlSample, Driven, Inputs, Plant, Sample};
use crate::sim::{self, NoEvents, OdeSystem, Schedule};
use crate::{Error, Result};

/// True sensor values of state `y` under rig heave `heave`.
pub fn truth(plant: &Plant, y: &[f64], heave: MotionSample) -> Measurement {
    let (angle, speed) = plant.motor_angle_speed(y);
    let (heave, heave_velocity) = plant.compensated_heave(y, heave);
    let (pa, pb) = plant
        .hydraulic_index()
        .map_or((0.0, 0.0), |h| (y[h], y[h + 1]));
    Measurement {
        motor_angle: angle,
        motor_speed: speed,
        heave,
        heave_velocity,
        pressure_a: pa,
        pressure_b: pb,
    }
}

/// The reference the cascade tracks: the payload reference led by the wire stretch of its
/// acceleration ([`Reference::drum_side`]), with the payload's compliance computed once.
#[derive(Clone, Copy)]
struct DrumSide<'a> {
    reference: &'a Reference,
    compliance_s2: f64,
}

impl<'a> DrumSide<'a> {
    fn new(plant: &Plant, reference: &'a Reference) -> Self {
        DrumSide {
            reference,
            compliance_s2: plant.rig.payload_compliance_s2(),
        }
    }
    fn at(&self, t: f64) -> (f64, f64) {
        self.reference.drum_side(t, self.compliance_s2)
    }
}

/// The sampled controller: at every period it reads the sensors and sets the held command.
struct Sampled<'a> {
    cascade: Cascade,
    sensors: Sensors,
    reference: DrumSide<'a>,
    period: f64,
    /// The acoustic correction of the hook's reference (`controller.feedback = "payload"`).
    payload: Option<PayloadFeedback>,
    /// The output of the last sample, which the recorder reports.
    last: Output,
}

impl Schedule<Driven<'_>> for Sampled<'_> {
    fn next_event(&self, t: f64) -> f64 {
        ((t / self.period + 1e-9).floor() + 1.0) * self.period
    }
    fn apply(&mut self, t: f64, y: &[f64], system: &mut Driven<'_>) {
        let heave = system.motion.at(t);
        let m = self.sensors.read(truth(system.plant, y, heave));
        let (mut x_ref, x_ref_rate) = self.reference.at(t);
        if let Some(f) = self.payload.as_mut() {
            let error = y[system.plant.payload_index()] - self.reference.reference.at(t).0;
            x_ref -= f.update(t, error);
        }
        self.last = self.cascade.step(x_ref, x_ref_rate, &m, self.period);
        system.valve_command = self.last.command;
    }
}

/// The continuous controller (docs/model.md §7, `controller.mode = "continuous"`): plant state
/// plus the PI integrator `I`, `y = [plant state, I]`, the plant driven by the law's command.
pub struct Continuous<'a, R: Fn(f64) -> (f64, f64)> {
    pub plant: &'a Plant,
    pub motion: &'a mut RigMotion,
    pub cascade: &'a Cascade,
    /// The drum-side reference `(x_ref, ẋ_ref)` at `t`.
    pub reference: R,
}

impl<R: Fn(f64) -> (f64, f64)> Continuous<'_, R> {
    /// The law's output and the plant's inputs at `(t, y)`.
    #[inline]
    pub fn output(&mut self, t: f64, y: &[f64]) -> (Output, Inputs<'_>) {
        let n = self.plant.dim();
        // The law reads the motion, and the plant is driven by the same sample (remembered).
        let heave = self.motion.at(t);
        let (x_ref, x_ref_rate) = (self.reference)(t);
        let out = self
            .cascade
            .law(x_ref, x_ref_rate, &truth(self.plant, &y[..n], heave), y[n]);
        let inputs = Inputs::from_motion(self.plant, self.motion, t, out.command);
        (out, inputs)
    }

    /// What a recorder stores at `(t, y)`: the plant's sample with the law's command.
    pub fn sample(&mut self, t: f64, y: &[f64]) -> (Sample, Output) {
        let (plant, n) = (self.plant, self.plant.dim());
        let (out, inputs) = self.output(t, y);
        (plant.sample(t, &y[..n], &inputs), out)
    }
}

impl<R: Fn(f64) -> (f64, f64)> OdeSystem for Continuous<'_, R> {
    fn dim(&self) -> usize {
        self.plant.dim() + 1
    }
    /// The PI integrator `I = ∫(ω_ref − ω) dt` is a motor angle: its tolerance is the drum
    /// wire's, converted by `ratio_rad_m` (rad per metre), so a step is not held to 1e-6 rad ≈
    /// 1e-8 m of wire.
    fn tolerance_scale(&self, i: usize) -> f64 {
        if i == self.plant.dim() {
            self.cascade.model.ratio_rad_m
        } else {
            self.plant.tolerance_scale(i)
        }
    }
    fn second_order(&self) -> usize {
        self.plant.second_order()
    }
    /// The plant's (the integrator, past the plant's states, is none of them).
    fn slaved(&self, i: usize, step_s: f64) -> bool {
        self.plant.slaved(i, step_s)
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs_and_slack(t, y, dy);
    }
    fn rhs_and_slack(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        let (plant, n) = (self.plant, self.plant.dim());
        let (out, inputs) = self.output(t, y);
        let slack = plant.equations(t, &y[..n], &inputs, &mut dy[..n]);
        dy[n] = out.integral_rate;
        slack
    }
    fn project(&self, y: &mut [f64]) {
        let n = self.plant.dim();
        self.plant.project(&mut y[..n]);
    }
    fn jacobian_rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let (plant, n) = (self.plant, self.plant.dim());
        let (out, inputs) = self.output(t, y);
        plant.jacobian_equations(t, &y[..n], &inputs, &mut dy[..n]);
        dy[n] = out.integral_rate;
    }
}

/// Where a closed-loop run starts: `y0` with the spool where the controller puts it for the
/// reference `(x_ref, ẋ_ref)` at `t = 0`, so the valve already passes the flow of the initial
/// drum speed (no start-up pressure spike).
pub fn start_state(
    plant: &Plant,
    cascade: &Cascade,
    reference: (f64, f64),
    heave: MotionSample,
    y0: &[f64],
) -> Vec<f64> {
    let mut y0 = y0.to_vec();
    if let Some(h) = plant.hydraulic_index() {
        let (x_ref, x_ref_rate) = reference;
        y0[h + 2] = cascade
            .law(x_ref, x_ref_rate, &truth(plant, &y0, heave), 0.0)
            .command;
    }
    y0
}

/// Run `plant` under the cascade in the rig motion `motion` from `y0` for `duration_s`,
/// recording every output sample with the controller's signals. Stops with the time and reason
/// if the payload runs away.
pub fn run(
    p: &Params,
    plant: &Plant,
    motion: &mut RigMotion,
    reference: &Reference,
    y0: &[f64],
    duration_s: f64,
) -> Result<Recording> {
    crate::sim::check_kept(duration_s, p.solver.output_interval_s)?;
    let output = p.solver.output(duration_s);
    let mut keep = Keep::all(output.samples(duration_s));
    let stats = run_into(p, plant, motion, reference, y0, duration_s, &mut keep)?;
    Ok(Recording {
        samples: keep.samples,
        stats,
    })
}

/// [`run`] with every output sample handed to `sink` as it is produced, none kept.
pub fn run_into(
    p: &Params,
    plant: &Plant,
    motion: &mut RigMotion,
    reference: &Reference,
    y0: &[f64],
    duration_s: f64,
    sink: &mut dyn Sink,
) -> Result<crate::sim::RunStats> {
    let cascade = Cascade::new(plant, &p.controller)
        .ok_or_else(|| Error::invalid("drive", "not hydraulic", "the hydraulic drive"))?;
    let drum_side = DrumSide::new(plant, reference);
    let y0 = start_state(plant, &cascade, drum_side.at(0.0), motion.at(0.0), y0);
    let y0 = y0.as_slice();
    let solver = p
        .solver
        .resolved(p.controller.mode == ControlMode::Continuous);
    let mut stepper = sim::stepper(&solver);
    let output = solver.output(duration_s);
    let mut record = |t: f64, y: &[f64], mut s: Sample, out: Output| -> Result<()> {
        super::run::check_divergence(&s)?;
        if let Some(h) = s.hydraulic.as_mut() {
            h.valve_command = out.command;
        }
        s.control = Some(ControlSample {
            payload_ref: reference.at(t).0,
            motor_angle: plant.motor_angle_speed(y).0,
            motor_angle_ref: out.angle_ref,
            motor_speed_ref: out.speed_ref,
        });
        sink.push(&s)
    };
    let stats = match p.controller.mode {
        ControlMode::Sampled => {
            let mut schedule = Sampled {
                cascade,
                sensors: Sensors::new(&p.sensors, p.controller.sample_period_s),
                reference: drum_side,
                period: p.controller.sample_period_s,
                payload: (p.controller.feedback == Feedback::Payload).then(|| {
                    let time_s = p.controller.payload_feedback_time_s;
                    PayloadFeedback::new(&p.sensors, plant.payload_depth(), time_s)
                }),
                last: Output::default(),
            };
            let mut driven = Driven {
                plant,
                valve_command: 0.0,
                motion,
            };
            sim::run(
                &mut driven,
                stepper.as_mut(),
                &mut schedule,
                0.0,
                y0,
                duration_s,
                output,
                |t, y, driven, schedule| record(t, y, driven.sample(t, y), schedule.last),
            )?
        }
        ControlMode::Continuous => {
            let mut sys = Continuous {
                plant,
                motion,
                cascade: &cascade,
                reference: |t| drum_side.at(t),
            };
            let mut y = y0.to_vec();
            y.push(0.0);
            let n = plant.dim();
            sim::run(
                &mut sys,
                stepper.as_mut(),
                &mut NoEvents,
                0.0,
                &y,
                duration_s,
                output,
                |t, y, sys, _| {
                    let (sample, out) = sys.sample(t, y);
                    record(t, &y[..n], sample, out)
                },
            )?
        }
    };
    Ok(stats)
}
