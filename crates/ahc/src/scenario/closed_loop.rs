//! The controller in the loop: sampled (a [`Schedule`] that reads the sensors and holds the
//! command for one period) or continuous (the law inside the equations, integrator as a state).

use super::Recording;
use crate::control::cascade::{Cascade, Output};
use crate::control::sensors::{Measurement, Sensors};
use crate::control::trajectory::Reference;
use crate::environment::MotionSample;
use crate::params::{ControlMode, Params};
use crate::plant::{ControlSample, Plant};
use crate::sim::{self, NoEvents, OdeSystem, Schedule};
use crate::{Error, Result};
use std::cell::Cell;
use std::rc::Rc;

/// True sensor values of state `y` at `t`.
pub fn truth(plant: &Plant, t: f64, y: &[f64]) -> Measurement {
    truth_with(plant, y, plant.motion.at(t))
}

/// [`truth`] with the rig motion already evaluated.
fn truth_with(plant: &Plant, y: &[f64], heave: MotionSample) -> Measurement {
    let (angle, speed) = plant.motor_angle_speed(y);
    let (pa, pb) = plant
        .hydraulic_index()
        .map_or((0.0, 0.0), |h| (y[h], y[h + 1]));
    Measurement {
        motor_angle: angle,
        motor_speed: speed,
        heave: heave.z,
        heave_velocity: heave.zd,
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
    plant: &'a Plant,
    cascade: Cascade,
    sensors: Sensors,
    reference: DrumSide<'a>,
    period: f64,
    last: Rc<Cell<Output>>,
}

impl Schedule for Sampled<'_> {
    fn next_event(&self, t: f64) -> f64 {
        ((t / self.period + 1e-9).floor() + 1.0) * self.period
    }
    fn apply(&mut self, t: f64, y: &[f64]) {
        let m = self.sensors.read(truth(self.plant, t, y));
        let (x_ref, x_ref_rate) = self.reference.at(t);
        let out = self.cascade.step(x_ref, x_ref_rate, &m, self.period);
        self.plant.set_command(out.command);
        self.last.set(out);
    }
}

/// The continuous controller: plant state plus the PI integrator.
struct Continuous<'a> {
    plant: &'a Plant,
    cascade: Cascade,
    reference: DrumSide<'a>,
}

impl Continuous<'_> {
    fn output(&self, t: f64, y: &[f64]) -> Output {
        continuous_output(self.plant, &self.cascade, self.reference.at(t), t, y)
    }
}

impl OdeSystem for Continuous<'_> {
    fn dim(&self) -> usize {
        self.plant.dim() + 1
    }
    /// The PI integrator `I = ∫(ω_ref − ω) dt` is a motor angle: its tolerance is the drum
    /// wire's, converted by `ratio_rad_m` (rad per metre), so a step is not held to 1e-6 rad ≈
    /// 1e-8 m of wire (it set the step in 60 % of LC1's steps before).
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
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs_and_slack(t, y, dy);
    }
    fn rhs_and_slack(&self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        continuous_rhs(self.plant, &self.cascade, self.reference.at(t), t, y, dy)
    }
    fn project(&self, y: &mut [f64]) {
        let n = self.plant.dim();
        self.plant.project(&mut y[..n]);
    }
    fn jacobian_rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.plant.dim();
        let out = self.output(t, y);
        self.plant
            .jacobian_rhs_with(t, &y[..n], out.command, &mut dy[..n]);
        dy[n] = out.integral_rate;
    }
}

/// The continuous controller's law (docs/model.md §7, `controller.mode = "continuous"`) on the
/// true readings of `y = [plant state, I]`, tracking the drum-side `reference = (x_ref, ẋ_ref)`.
pub fn continuous_output(
    plant: &Plant,
    cascade: &Cascade,
    reference: (f64, f64),
    t: f64,
    y: &[f64],
) -> Output {
    let n = plant.dim();
    let (x_ref, x_ref_rate) = reference;
    cascade.law(x_ref, x_ref_rate, &truth(plant, t, &y[..n]), y[n])
}

/// The equations of plant and continuous controller, `y = [plant state, I]` (dimension
/// `plant.dim() + 1`): the plant driven by the law's command, then `İ`. True when a wire
/// section is slack ([`OdeSystem::rhs_and_slack`]).
pub fn continuous_rhs(
    plant: &Plant,
    cascade: &Cascade,
    reference: (f64, f64),
    t: f64,
    y: &[f64],
    dy: &mut [f64],
) -> bool {
    let n = plant.dim();
    // The motion once per call: the law reads it and the plant is driven by it.
    let heave = plant.motion.at(t);
    let (x_ref, x_ref_rate) = reference;
    let out = cascade.law(x_ref, x_ref_rate, &truth_with(plant, &y[..n], heave), y[n]);
    let slack = plant.rhs_inputs(&y[..n], out.command, heave, &mut dy[..n]);
    dy[n] = out.integral_rate;
    slack
}

/// Where a closed-loop run starts: `y0` with the spool where the controller puts it for the
/// reference `(x_ref, ẋ_ref)` at `t = 0`, so the valve already passes the flow of the initial
/// drum speed (no start-up pressure spike).
pub fn start_state(
    plant: &Plant,
    cascade: &Cascade,
    reference: (f64, f64),
    y0: &[f64],
) -> Vec<f64> {
    let mut y0 = y0.to_vec();
    if let Some(h) = plant.hydraulic_index() {
        let (x_ref, x_ref_rate) = reference;
        y0[h + 2] = cascade
            .law(x_ref, x_ref_rate, &truth(plant, 0.0, &y0), 0.0)
            .command;
    }
    y0
}

/// Run `plant` under the cascade from `y0` for `duration_s`, recording every output sample
/// with the controller's signals. Stops with the time and reason if the payload runs away.
pub fn run(
    p: &Params,
    plant: &Plant,
    reference: &Reference,
    y0: &[f64],
    duration_s: f64,
) -> Result<Recording> {
    let cascade = Cascade::new(plant, &p.controller)
        .ok_or_else(|| Error::invalid("drive", "not hydraulic", "the hydraulic drive"))?;
    let drum_side = DrumSide::new(plant, reference);
    let y0 = start_state(plant, &cascade, drum_side.at(0.0), y0);
    let y0 = y0.as_slice();
    let solver = p
        .solver
        .resolved(p.controller.mode == ControlMode::Continuous);
    let mut stepper = sim::stepper(&solver);
    let output = solver.output(duration_s);
    let mut samples = Vec::with_capacity(output.samples(duration_s));
    let record =
        |t: f64, y: &[f64], out: Output, samples: &mut Vec<crate::plant::Sample>| -> Result<()> {
            let mut s = plant.sample(t, y);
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
            samples.push(s);
            Ok(())
        };
    let stats = match p.controller.mode {
        ControlMode::Sampled => {
            let last = Rc::new(Cell::new(Output::default()));
            let mut schedule = Sampled {
                plant,
                cascade,
                sensors: Sensors::new(&p.sensors, p.controller.sample_period_s),
                reference: drum_side,
                period: p.controller.sample_period_s,
                last: last.clone(),
            };
            sim::run(
                plant,
                stepper.as_mut(),
                &mut schedule,
                0.0,
                y0,
                duration_s,
                output,
                |t, y| record(t, y, last.get(), &mut samples),
            )?
        }
        ControlMode::Continuous => {
            let sys = Continuous {
                plant,
                cascade,
                reference: drum_side,
            };
            let mut y = y0.to_vec();
            y.push(0.0);
            let n = plant.dim();
            sim::run(
                &sys,
                stepper.as_mut(),
                &mut NoEvents,
                0.0,
                &y,
                duration_s,
                output,
                |t, y| {
                    let out = sys.output(t, y);
                    record(t, &y[..n], out, &mut samples)
                },
            )?
        }
    };
    Ok(Recording { samples, stats })
}
