//! Hydraulic power units: pressure-compensated pumps feeding a supply line with optional gas
//! accumulators (docs/model.md §6.1).

use crate::params;

/// Gas-charged accumulators on the supply line (docs/model.md §6.1): above the pre-charge `p_0`
/// the gas of volume `V_0` at pre-charge is squeezed to `V_g = V_0 (p_0/p)^{1/n}` and the
/// accumulators hold the oil `V_0 − V_g`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accumulator {
    pub gas_volume: f64,
    pub precharge: f64,
    pub exponent: f64,
}

impl Accumulator {
    /// Gas volume at pressure `p`: `V_0` at and below the pre-charge.
    fn gas_at(&self, p: f64) -> f64 {
        if p > self.precharge {
            self.gas_volume * (self.precharge / p).powf(1.0 / self.exponent)
        } else {
            self.gas_volume
        }
    }

    /// Oil held at pressure `p`, `V_0 − V_g` [m³].
    pub fn oil_volume(&self, p: f64) -> f64 {
        self.gas_volume - self.gas_at(p)
    }

    /// `dV_oil/dp = V_g / (n p)` above the pre-charge, 0 below [m³/Pa].
    pub fn capacitance(&self, p: f64) -> f64 {
        if p > self.precharge {
            self.gas_at(p) / (self.exponent * p)
        } else {
            0.0
        }
    }

    /// Work stored in the gas, `∫ p dV_oil` from the pre-charge: `(p V_g − p_0 V_0)/(n − 1)`,
    /// `p_0 V_0 ln(V_0/V_g)` at `n = 1` [J].
    pub fn stored_energy(&self, p: f64) -> f64 {
        let v = self.gas_at(p);
        if (self.exponent - 1.0).abs() < 1e-9 {
            self.precharge * self.gas_volume * (self.gas_volume / v).ln()
        } else {
            (p.max(self.precharge) * v - self.precharge * self.gas_volume) / (self.exponent - 1.0)
        }
    }
}

/// HPU constants, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hpu {
    pub set_pressure: f64,
    pub tank_pressure: f64,
    /// Total flow limit of all units [m³/s] (∞ when unlimited).
    pub max_flow: f64,
    /// Compensator gain [m³/s/Pa]: full flow at the droop below the setting.
    pub gain: f64,
    pub line_volume: f64,
    pub accumulator: Option<Accumulator>,
}

impl Hpu {
    /// `reference_flow` scales the compensator when the units have no flow limit.
    pub fn new(h: &params::Hpu, reference_flow: f64) -> Self {
        let per_unit = h.max_flow_l_min / 60_000.0;
        let max_flow = if per_unit > 0.0 {
            per_unit * f64::from(h.count)
        } else {
            f64::INFINITY
        };
        let full = if max_flow.is_finite() {
            max_flow
        } else {
            reference_flow
        };
        Hpu {
            set_pressure: h.supply_pressure_bar * 1e5,
            tank_pressure: h.tank_pressure_bar * 1e5,
            max_flow,
            gain: full / (h.compensator_droop_bar * 1e5),
            line_volume: h.line_volume_l * 1e-3,
            accumulator: (h.accumulator_volume_l > 0.0).then_some(Accumulator {
                gas_volume: h.accumulator_volume_l * 1e-3,
                precharge: h.accumulator_precharge_bar * 1e5,
                exponent: h.accumulator_gas_exponent,
            }),
        }
    }

    /// Pump flow of the compensator, `clamp(G (p_set − p_s), 0, Q_max)`.
    pub fn pump_flow(&self, supply_pressure: f64) -> f64 {
        (self.gain * (self.set_pressure - supply_pressure)).clamp(0.0, self.max_flow)
    }

    /// Supply line continuity `(V/β + dV_acc/dp) ṗ_s = Q_pump − Q_valves`.
    pub fn supply_rate(&self, supply_pressure: f64, valve_flow: f64, bulk_modulus: f64) -> f64 {
        self.pressure_rate(
            supply_pressure,
            self.pump_flow(supply_pressure) - valve_flow,
            bulk_modulus,
        )
    }

    /// `ṗ_s` of a net inflow into the line and its accumulators.
    fn pressure_rate(&self, supply_pressure: f64, inflow: f64, bulk_modulus: f64) -> f64 {
        match &self.accumulator {
            None => bulk_modulus / self.line_volume * inflow,
            Some(a) => inflow / (self.line_volume / bulk_modulus + a.capacitance(supply_pressure)),
        }
    }

    /// Energy stored in the accumulators' gas at `supply_pressure` [J]; 0 without.
    pub fn accumulator_energy(&self, supply_pressure: f64) -> f64 {
        self.accumulator
            .map_or(0.0, |a| a.stored_energy(supply_pressure))
    }

    /// The supply line's law for the iteration matrix of the implicit methods: the compensator
    /// without its lower stop, `(β/V) (G (p_set − p_s) − Q_valves)` up to `Q_max`. Above the
    /// setting the pump delivers nothing, but a matrix without the compensator's stiffness
    /// `β G / V` (≈ 3,000 1/s) lets a 1 ms step overshoot below the setting, where it acts, and
    /// back: Newton diverges, a Rosenbrock step cycles (docs/solver.md §4.5).
    pub fn supply_rate_for_jacobian(
        &self,
        supply_pressure: f64,
        valve_flow: f64,
        bulk_modulus: f64,
    ) -> f64 {
        let pump = (self.gain * (self.set_pressure - supply_pressure)).min(self.max_flow);
        self.pressure_rate(supply_pressure, pump - valve_flow, bulk_modulus)
    }

    /// Hydraulic power delivered, `(p_s − p_T) Q_pump` [W].
    pub fn power(&self, supply_pressure: f64) -> f64 {
        (supply_pressure - self.tank_pressure) * self.pump_flow(supply_pressure)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the polytropic gas law (docs/model.md §6.1). The capacitance is the derivative
    /// of the oil held, and the stored energy's derivative is `p dV_oil/dp`, to 1e-6.
    #[test]
    fn the_accumulator_is_a_polytropic_gas_spring() {
        for exponent in [1.0, 1.2, 1.4] {
            let a = Accumulator {
                gas_volume: 0.05,
                precharge: 198e5,
                exponent,
            };
            assert_eq!(
                a.oil_volume(150e5),
                0.0,
                "below the pre-charge it holds no oil"
            );
            assert!(a.stored_energy(198e5).abs() < 1e-6);
            for p in [200e5, 230e5, 260e5] {
                let h = 1e3;
                let dv = (a.oil_volume(p + h) - a.oil_volume(p - h)) / (2.0 * h);
                assert!(
                    (dv / a.capacitance(p) - 1.0).abs() < 1e-6,
                    "n {exponent}, p {p}"
                );
                let de = (a.stored_energy(p + h) - a.stored_energy(p - h)) / (2.0 * h);
                assert!((de / (p * dv) - 1.0).abs() < 1e-6, "n {exponent}, p {p}");
            }
            // Boyle at n = 1: p V_g = p_0 V_0.
            if exponent == 1.0 {
                let p = 250e5;
                let vg = a.gas_volume - a.oil_volume(p);
                assert!((p * vg / (a.precharge * a.gas_volume) - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn compensator_holds_the_setting_and_limits_flow() {
        let p = params::Hpu {
            max_flow_l_min: 200.0,
            ..Default::default()
        };
        let h = Hpu::new(&p, 0.0);
        assert_eq!(h.pump_flow(h.set_pressure), 0.0);
        assert!(
            (h.pump_flow(0.0) - 400.0 / 60_000.0).abs() < 1e-12,
            "two units of 200 l/min"
        );
        let half = h.pump_flow(h.set_pressure - 2.5e5);
        assert!(
            (half - 200.0 / 60_000.0).abs() < 1e-9,
            "half the droop, half the flow"
        );
    }
}
