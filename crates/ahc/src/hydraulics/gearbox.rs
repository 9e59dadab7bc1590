//! Gearbox between motor and drum (SPEC §4, eqs 31–32).

use crate::params;

/// Ratio `i_g = ω_motor / ω_drum`, efficiency, inertia at the input shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gearbox {
    pub ratio: f64,
    pub efficiency: f64,
    pub input_inertia: f64,
}

impl Gearbox {
    pub fn new(g: &params::Gearbox) -> Self {
        Gearbox {
            ratio: g.ratio,
            efficiency: g.efficiency,
            input_inertia: g.input_inertia_kg_m2,
        }
    }

    /// Drum torque from motor torque, `i_g η_g τ_m` (SPEC §3 drum equation).
    pub fn output_torque(&self, motor_torque: f64) -> f64 {
        self.ratio * self.efficiency * motor_torque
    }

    /// Motor-side inertia reflected to the drum, `i_g² (J_motor + J_gear_in)`.
    pub fn reflected_inertia(&self, motor_inertia: f64) -> f64 {
        self.ratio * self.ratio * (motor_inertia + self.input_inertia)
    }
}
