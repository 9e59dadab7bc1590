//! The passive heave compensator at the crown (docs/model.md §15.1): the crown rides on `n_c`
//! gas-spring cylinders, its stroke `y_c` (positive down, compressing the gas) a state of the
//! plant. Pure laws of the gas, the orifice, the seals and the end stops, and the design rules
//! that set pre-charge and gas volume from the load (docs/model.md §15.2).

use super::sheave::smooth_sign;
use crate::params::{self, CompensatorKind, Params};
use crate::{Error, Result};

/// Ambient pressure on the cylinders' vented side [Pa] (one standard atmosphere).
pub const AMBIENT_PA: f64 = 101_325.0;

/// Constants of one compensator, SI, each cylinder's (the crown's forces are `n_c` times).
#[derive(Debug, Clone, PartialEq)]
pub struct Compensator {
    /// Cylinders `n_c`.
    pub cylinders: f64,
    /// Piston area `A_c` [m²].
    pub area: f64,
    /// Stroke `S` [m]; the static load sits at `S/2`.
    pub stroke: f64,
    /// Pre-charge `p_0` [Pa] of the gas volume `V_0` [m³] at full extension (`y_c = 0`).
    pub precharge: f64,
    pub gas_volume: f64,
    /// Polytropic exponent `n`.
    pub exponent: f64,
    /// Orifice coefficient `K_or` [Pa s²/m⁶]: `Δp = K_or |q| q`, `q = A_c ẏ_c`.
    pub orifice: f64,
    /// Seal friction: Coulomb `F_c` [N], viscous `c_f` [N s/m], smoothing speed `v_ε` [m/s].
    pub coulomb: f64,
    pub viscous: f64,
    pub friction_velocity: f64,
    /// End-stop stiffness past either end of the stroke [N/m].
    pub stop_stiffness: f64,
    /// Moving crown mass: frame and crown sheaves [kg].
    pub mass: f64,
}

/// The crown's resisting forces of one instant, each pushing it up when it strokes down
/// (`ẏ_c > 0`), so that `F ẏ_c ≥ 0` is heat (docs/model.md §15.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Losses {
    /// Orifice force `n_c A_c K_or |q| q` [N].
    pub orifice: f64,
    /// Seal friction `n_c (F_c tanh(ẏ_c/v_ε) + c_f ẏ_c)` [N].
    pub friction: f64,
}

impl Losses {
    pub fn total(&self) -> f64 {
        self.orifice + self.friction
    }
}

/// The moving mass and the static load a compensator is designed for (docs/model.md §15.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Duty {
    /// What the crown carries at rest: the falls' upper-end tensions and its own weight [N].
    pub load: f64,
    /// Mass that moves on the gas spring: crown, block and payload [kg].
    pub moving_mass: f64,
}

impl Compensator {
    /// The compensator of `p` for `duty`, `None` for the active family. The bore is
    /// `compensator.bore_m`, or with 0 the smallest whose full-stroke pressure meets the rating
    /// ([`Compensator::area_for_rating`]); pre-charge and gas volume follow from the load and
    /// the spring period ([`Compensator::designed`]).
    pub fn new(p: &Params, crown_mass: f64, duty: Duty) -> Result<Option<Compensator>> {
        let c = &p.compensator;
        if c.kind == CompensatorKind::Active {
            return Ok(None);
        }
        let area = match c.bore_m {
            b if b > 0.0 => 0.25 * std::f64::consts::PI * b * b,
            _ => Compensator::area_for_rating(c, duty)?,
        };
        Compensator::designed(c, area, crown_mass, duty).map(Some)
    }

    /// Pre-charge and gas volume for piston area `area` (docs/model.md §15.2): the gas at
    /// mid-stroke carries `duty.load`, `n_c A_c (p_mid − p_amb) = load`, and its small-motion
    /// stiffness `k = n_c n p_mid A_c² / V_mid` gives the period, `k = M_eff (2π/T)²`.
    pub fn designed(
        c: &params::Compensator,
        area: f64,
        crown_mass: f64,
        duty: Duty,
    ) -> Result<Compensator> {
        let n_c = f64::from(c.cylinders);
        let n = c.gas_exponent;
        let p_mid = duty.load / (n_c * area) + AMBIENT_PA;
        let omega = 2.0 * std::f64::consts::PI / c.spring_period_s;
        let v_mid = n_c * n * p_mid * area * area / (duty.moving_mass * omega * omega);
        let v0 = v_mid + 0.5 * area * c.stroke_m;
        let comp = Compensator {
            cylinders: n_c,
            area,
            stroke: c.stroke_m,
            precharge: p_mid * (v_mid / v0).powf(n),
            gas_volume: v0,
            exponent: n,
            orifice: c.orifice_drop_bar * 1e5 / (area * area),
            coulomb: c.seal_friction_share * duty.load / n_c,
            viscous: c.viscous_friction_n_s_m,
            friction_velocity: c.friction_velocity_m_s,
            stop_stiffness: c.end_stop_stiffness_n_m,
            mass: crown_mass,
        };
        let peak = comp.gas_pressure(comp.stroke);
        if !(peak.is_finite() && comp.precharge > 0.0) {
            return Err(Error::invalid(
                "compensator.spring_period_s",
                c.spring_period_s,
                "a period whose gas volume holds the stroke (shorter periods need less gas than the piston displaces)",
            ));
        }
        Ok(comp)
    }

    /// The smallest piston area whose gas pressure at full stroke is the rating: the
    /// full-stroke to mid-stroke pressure ratio depends on the area only through the ambient
    /// term, so a few fixed-point steps settle it (docs/model.md §15.2).
    pub fn area_for_rating(c: &params::Compensator, duty: Duty) -> Result<f64> {
        let n_c = f64::from(c.cylinders);
        let rating = c.pressure_rating_bar * 1e5;
        let mut area = duty.load / (n_c * (rating - AMBIENT_PA));
        for _ in 0..50 {
            let trial = Compensator::designed(c, area, 0.0, duty)?;
            let ratio = trial.gas_pressure(c.stroke_m) / trial.gas_pressure(0.5 * c.stroke_m);
            let next = duty.load / (n_c * (rating / ratio - AMBIENT_PA));
            if !(next.is_finite() && next > 0.0) {
                return Err(Error::invalid(
                    "compensator.pressure_rating_bar",
                    c.pressure_rating_bar,
                    format!(
                        "above the gas's full-stroke rise: {ratio:.2} × the mid-stroke pressure plus ambient"
                    ),
                ));
            }
            if (next - area).abs() <= 1e-12 * area {
                return Ok(next);
            }
            area = next;
        }
        Ok(area)
    }

    /// Gas volume of one cylinder at stroke `y`, `V_0 − A_c y`, kept above a thousandth of
    /// `V_0` so that an end-stop overshoot never makes it vanish.
    fn volume(&self, y: f64) -> f64 {
        (self.gas_volume - self.area * y).max(1e-3 * self.gas_volume)
    }

    /// Polytropic gas pressure `p_0 (V_0 / (V_0 − A_c y))^n` [Pa] (docs/model.md §15.1).
    pub fn gas_pressure(&self, y: f64) -> f64 {
        self.precharge * (self.gas_volume / self.volume(y)).powf(self.exponent)
    }

    /// The gas springs' force on the crown, up, `n_c A_c (p_gas − p_amb)` [N].
    pub fn spring_force(&self, y: f64) -> f64 {
        self.cylinders * self.area * (self.gas_pressure(y) - AMBIENT_PA)
    }

    /// Small-motion stiffness of the gas springs `n_c n p A_c² / V` [N/m].
    pub fn stiffness(&self, y: f64) -> f64 {
        self.cylinders * self.exponent * self.gas_pressure(y) * self.area * self.area
            / self.volume(y)
    }

    /// The end stops' force on the crown, up: `k_s (y − S)` below the stroke's end, `k_s y`
    /// (down) above its start [N].
    pub fn stop_force(&self, y: f64) -> f64 {
        self.stop_stiffness * ((y - self.stroke).max(0.0) + y.min(0.0))
    }

    /// Energy stored in gas and end stops at stroke `y` against `y = 0`, the work of
    /// [`Compensator::spring_force`] and [`Compensator::stop_force`]:
    /// `n_c (p_0 V_0 ((V_0/V)^{n−1} − 1)/(n − 1) − p_amb A_c y)` (`p_0 V_0 ln(V_0/V)` at n = 1)
    /// plus `½ k_s` times the overshoot squared [J].
    pub fn stored_energy(&self, y: f64) -> f64 {
        let ratio = self.gas_volume / self.volume(y);
        let gas = if (self.exponent - 1.0).abs() < 1e-12 {
            self.precharge * self.gas_volume * ratio.ln()
        } else {
            self.precharge * self.gas_volume * (ratio.powf(self.exponent - 1.0) - 1.0)
                / (self.exponent - 1.0)
        };
        let over = (y - self.stroke).max(0.0).powi(2) + y.min(0.0).powi(2);
        self.cylinders * (gas - AMBIENT_PA * self.area * y) + 0.5 * self.stop_stiffness * over
    }

    /// Orifice and seal-friction forces at stroke speed `yd` ([`Losses`]).
    pub fn losses(&self, yd: f64) -> Losses {
        let q = self.area * yd;
        Losses {
            orifice: self.cylinders * self.area * self.orifice * q.abs() * q,
            friction: self.cylinders
                * (self.coulomb * smooth_sign(yd / self.friction_velocity) + self.viscous * yd),
        }
    }

    /// The stroke where the gas alone carries `load` [m]: mid-stroke for the design load.
    pub fn rest_stroke(&self) -> f64 {
        0.5 * self.stroke
    }

    /// Undamped natural period of `mass` on the gas springs at mid-stroke, `2π sqrt(M/k)` [s].
    pub fn natural_period(&self, mass: f64) -> f64 {
        2.0 * std::f64::consts::PI * (mass / self.stiffness(self.rest_stroke())).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn passive() -> Params {
        let mut p = Params::default();
        p.compensator.kind = CompensatorKind::Passive;
        p
    }

    const DUTY: Duty = Duty {
        load: 100e3,
        moving_mass: 10e3,
    };

    /// Source: docs/model.md §15.2. The design's mid-stroke gas carries the load to rounding,
    /// its stiffness there gives the stated period, and its full-stroke pressure is the rating.
    #[test]
    fn the_design_carries_the_load_at_mid_stroke_with_the_stated_period() {
        let p = passive();
        let c = Compensator::new(&p, 2000.0, DUTY).unwrap().unwrap();
        let mid = c.rest_stroke();
        assert!((c.spring_force(mid) - DUTY.load).abs() <= 1e-9 * DUTY.load);
        let period = c.natural_period(DUTY.moving_mass);
        assert!((period - p.compensator.spring_period_s).abs() < 1e-9 * period);
        let rating = p.compensator.pressure_rating_bar * 1e5;
        assert!((c.gas_pressure(c.stroke) - rating).abs() < 1e-6 * rating);
    }

    /// Source: the polytropic law. The stiffness is the derivative of the spring force (central
    /// difference, 1e-6 relative) and the stored energy's derivative is the force.
    #[test]
    fn stiffness_and_energy_are_the_derivatives_of_the_gas_law() {
        for n in [1.0, 1.2, 1.4] {
            let mut p = passive();
            p.compensator.gas_exponent = n;
            p.compensator.spring_period_s = 8.0;
            let c = Compensator::new(&p, 0.0, DUTY).unwrap().unwrap();
            for y in [0.3, c.rest_stroke(), c.stroke - 0.1] {
                let h = 1e-4;
                let dk = (c.spring_force(y + h) - c.spring_force(y - h)) / (2.0 * h);
                assert!((dk - c.stiffness(y)).abs() < 1e-6 * dk, "n {n} y {y}");
                let de = (c.stored_energy(y + h) - c.stored_energy(y - h)) / (2.0 * h);
                let f = c.spring_force(y);
                assert!((de - f).abs() < 1e-6 * f, "n {n} y {y}: {de} vs {f}");
            }
            // Past the stroke's ends the stops' work is stored too.
            for y in [-0.01, c.stroke + 0.01] {
                let h = 1e-5;
                let de = (c.stored_energy(y + h) - c.stored_energy(y - h)) / (2.0 * h);
                let f = c.spring_force(y) + c.stop_force(y);
                assert!((de - f).abs() < 1e-5 * f.abs(), "stop at {y}");
            }
        }
    }

    /// Source: docs/model.md §15.1. Losses oppose the stroke speed (their power is heat) and the
    /// orifice's grows with its square.
    #[test]
    fn losses_oppose_the_motion() {
        let c = Compensator::new(&passive(), 0.0, DUTY).unwrap().unwrap();
        for v in [-2.0, -0.1, -1e-4, 1e-4, 0.1, 2.0] {
            assert!(c.losses(v).total() * v > 0.0);
        }
        let (a, b) = (c.losses(0.5).orifice, c.losses(1.0).orifice);
        assert!((b / a - 4.0).abs() < 1e-12);
        let f = c.losses(1.0).orifice / (c.cylinders * c.area);
        assert!((f - passive().compensator.orifice_drop_bar * 1e5).abs() < 1e-6);
    }

    #[test]
    fn the_active_family_has_no_compensator() {
        assert!(
            Compensator::new(&Params::default(), 0.0, DUTY)
                .unwrap()
                .is_none()
        );
    }
}
