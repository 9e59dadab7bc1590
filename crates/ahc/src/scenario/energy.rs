//! Energy of a load case (docs/model.md §15.4): the HPU's power drawn, mean and peak, and where
//! it goes as heat — valves, relief, leakage, motor, gearbox, and the passive compensator's
//! orifices and seals — as means over the record, from the samples alone — and how fast that
//! heat warms the oil against its cooler.

use super::online::{Largest, Sum};
use crate::plant::Sample;
use serde::{Deserialize, Serialize};

/// Mean heat of the passive compensator [W].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CompensatorHeat {
    pub orifice_heat_w: f64,
    pub friction_heat_w: f64,
    /// The lock valve's mean power on the stroke (docs/model.md §15.3), 0 without a lock.
    #[serde(default)]
    pub lock_power_w: f64,
}

/// The energy metrics of one record: means over the samples from `from_s` on [W].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Energy {
    /// Start of the averaged record (LC1: its evaluation window) [s].
    pub from_s: f64,
    /// HPU power `(p_s − p_T) Q_pump`: mean, peak, and one hour at the mean [J].
    pub hpu_mean_power_w: f64,
    pub hpu_peak_power_w: f64,
    pub hpu_energy_per_hour_j: f64,
    pub valve_heat_w: f64,
    pub relief_heat_w: f64,
    pub leakage_heat_w: f64,
    pub motor_loss_w: f64,
    pub gearbox_loss_w: f64,
    /// Motor shaft power `τ_m ω`, mean (negative: the load drives the motor on balance).
    pub shaft_power_w: f64,
    /// The heat that goes into the hydraulic oil: valves, relief, leakage and motor (the
    /// gearbox and the compensator have oil of their own) [W].
    pub oil_heat_w: f64,
    /// The lumped oil's temperature rise at the mean heat less the cooler's,
    /// `3600 (Q_oil − P_cooler) / (m c)`; negative when the cooler has power to spare [K/h].
    pub oil_temperature_rise_k_per_h: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensator: Option<CompensatorHeat>,
}

/// The lumped oil the drive's heat warms (docs/model.md §15.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oil {
    /// Oil mass times its specific heat [J/K].
    pub heat_capacity_j_k: f64,
    pub cooler_power_w: f64,
}

impl Oil {
    pub fn of(h: &crate::params::Hpu) -> Self {
        Oil {
            heat_capacity_j_k: h.oil_mass_kg * h.oil_specific_heat_j_kg_k,
            cooler_power_w: h.cooler_power_kw * 1e3,
        }
    }
}

/// [`Energy`] fed one sample at a time.
#[derive(Debug, Clone)]
pub struct EnergyRecord {
    from_s: f64,
    oil: Oil,
    /// HPU, valve, relief, leakage, motor, gearbox, shaft.
    drive: [Sum; 7],
    peak: Largest,
    /// Orifice, friction, lock.
    compensator: [Sum; 3],
}

impl EnergyRecord {
    /// The record of the samples at and after `from_s`.
    pub fn new(from_s: f64, oil: Oil) -> Self {
        EnergyRecord {
            from_s,
            oil,
            drive: Default::default(),
            peak: Largest(f64::NEG_INFINITY),
            compensator: Default::default(),
        }
    }

    pub fn push(&mut self, s: &Sample) {
        if s.t < self.from_s - 1e-9 {
            return;
        }
        if let Some(h) = &s.hydraulic {
            let w = &h.power;
            let terms = [
                h.hpu_power,
                w.valve_heat,
                w.relief_heat,
                w.leakage_heat,
                w.motor_loss,
                w.gearbox_loss,
                w.shaft_power,
            ];
            for (sum, v) in self.drive.iter_mut().zip(terms) {
                sum.push(v);
            }
            self.peak.push(h.hpu_power);
        }
        if let Some(c) = &s.compensator {
            self.compensator[0].push(c.orifice_power);
            self.compensator[1].push(c.friction_power);
            self.compensator[2].push(c.lock_power);
        }
    }

    /// The means, `None` without a hydraulic sample in the record.
    pub fn finish(&self) -> Option<Energy> {
        let mean = |s: &Sum| s.sum / s.n as f64;
        let d = &self.drive;
        let oil_heat = mean(&d[1]) + mean(&d[2]) + mean(&d[3]) + mean(&d[4]);
        (d[0].n > 0).then(|| Energy {
            from_s: self.from_s,
            hpu_mean_power_w: mean(&d[0]),
            hpu_peak_power_w: self.peak.0,
            hpu_energy_per_hour_j: 3600.0 * mean(&d[0]),
            valve_heat_w: mean(&d[1]),
            relief_heat_w: mean(&d[2]),
            leakage_heat_w: mean(&d[3]),
            motor_loss_w: mean(&d[4]),
            gearbox_loss_w: mean(&d[5]),
            shaft_power_w: mean(&d[6]),
            oil_heat_w: oil_heat,
            oil_temperature_rise_k_per_h: 3600.0 * (oil_heat - self.oil.cooler_power_w)
                / self.oil.heat_capacity_j_k,
            compensator: (self.compensator[0].n > 0).then(|| CompensatorHeat {
                orifice_heat_w: mean(&self.compensator[0]),
                friction_heat_w: mean(&self.compensator[1]),
                lock_power_w: mean(&self.compensator[2]),
            }),
        })
    }
}
