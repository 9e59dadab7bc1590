//! Model Exchange: the plant's equations for the importer's integrator. With the internal
//! controller the cascade runs in continuous time (docs/model.md §7, `continuous`), its PI
//! integrator the last state; with the external one the valve command is the input.

use crate::inputs::{Inputs, report};
use ahc::control::cascade::{Cascade, Output};
use ahc::params::Params;
use ahc::plant::{Plant, Sample};
use ahc::scenario::closed_loop::{continuous_output, continuous_rhs, start_state};
use ahc::sim::OdeSystem;
use ahc::{Error, Result};

pub struct Exchange {
    plant: Plant,
    /// The cascade, under the internal controller.
    cascade: Option<Cascade>,
    seabed_m: f64,
    external_heave: bool,
    pub t: f64,
    /// Plant state, then the PI integrator.
    pub y: Vec<f64>,
}

impl Exchange {
    /// The plant of `p` at the compensated steady state of `t = 0` (as [`ahc::cosim::Session`]).
    pub fn new(
        p: &Params,
        sheaves: u32,
        internal: bool,
        inputs: &Inputs,
        external_heave: bool,
    ) -> Result<Self> {
        let mut plant = Plant::hydraulic(p, sheaves)?;
        if external_heave {
            plant.use_external_motion();
            plant.set_motion(inputs.heave);
        }
        let cascade = Cascade::new(&plant, &p.controller)
            .ok_or_else(|| Error::invalid("drive", "not hydraulic", "the hydraulic drive"))?;
        let mut y = plant.steady_state(0.0);
        if internal {
            y = start_state(&plant, &cascade, (inputs.payload_reference_m, 0.0), &y);
        }
        y.push(0.0);
        Ok(Exchange {
            plant,
            cascade: internal.then_some(cascade),
            seabed_m: p.seabed.position_m,
            external_heave,
            t: 0.0,
            y,
        })
    }

    pub fn dim(&self) -> usize {
        self.y.len()
    }

    /// Hand the held inputs to the plant (external heave).
    pub fn apply(&self, inputs: &Inputs) {
        if self.external_heave {
            self.plant.set_motion(inputs.heave);
        }
    }

    fn law(&self, inputs: &Inputs) -> Option<Output> {
        let c = self.cascade.as_ref()?;
        let reference = (inputs.payload_reference_m, 0.0);
        Some(continuous_output(
            &self.plant,
            c,
            reference,
            self.t,
            &self.y,
        ))
    }

    /// `dy/dt` at the current time and state.
    pub fn derivatives(&self, inputs: &Inputs, dy: &mut [f64]) {
        let n = self.plant.dim();
        match &self.cascade {
            Some(c) => {
                let reference = (inputs.payload_reference_m, 0.0);
                continuous_rhs(&self.plant, c, reference, self.t, &self.y, dy);
            }
            None => {
                let u = inputs.valve_command.clamp(-1.0, 1.0);
                self.plant.rhs_with(self.t, &self.y[..n], u, &mut dy[..n]);
                dy[n] = 0.0;
            }
        }
    }

    /// The seabed gap `x − x_sb` (docs/model.md §3): contact begins where it crosses zero.
    pub fn event_indicators(&self) -> [f64; crate::variables::EVENT_INDICATORS] {
        [self.y[self.plant.payload_index()] - self.seabed_m]
    }

    /// Magnitudes of the states for the importer's error control: the equilibrium's size
    /// (pressures) or the plant's own tolerance scale (spool rate), at least 1.
    pub fn nominals(&self) -> Vec<f64> {
        let eq = self.plant.equilibrium();
        let mut v: Vec<f64> = (0..self.plant.dim())
            .map(|i| eq[i].abs().max(self.plant.tolerance_scale(i)).max(1.0))
            .collect();
        v.push(1.0);
        v
    }

    /// Everything the outputs report now.
    pub fn sample(&self, inputs: &Inputs) -> Sample {
        let n = self.plant.dim();
        let y = &self.y[..n];
        let out = self.law(inputs);
        let command = out.map_or(inputs.valve_command.clamp(-1.0, 1.0), |o| o.command);
        self.plant.set_command(command);
        let s = self.plant.sample(self.t, y);
        report(s, &self.plant, y, command, inputs.payload_reference_m, out)
    }
}
