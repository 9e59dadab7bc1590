//! Cascade P-PI heave compensation controller (paper §5, Fig 13; docs/model.md §7).
//!
//! ```text
//! θ_ref = G (x_ref − z_meas),  G = i_g n_f / r_drum        (pay out as the rig rises)
//! ω_ref = G (ẋ_ref − ż_meas) + K_θ (θ_ref − θ_m)           (paper eq 36 feed-forward + outer P)
//! ω_d   = K_ω (e + I / T_i),  e = ω_ref − ω_m              (inner PI on motor speed)
//! u     = (D (ω_ref + ω_d) + C_i p_L) / (n_sv K_v √Δp_edge) (valve-flow feed-forward, default)
//! u     = ω_d / k_v                                         (the paper's plain cascade)
//! İ     = e + (sat(u) − u)·k_v / (K_ω T_t)                  (back-calculation anti-windup)
//! ```
//! With the feed-forward the command inverts the valve's orifice law at the measured load
//! pressure `p_L = p_A − p_B`, `Δp_edge = (p_s − p_T ∓ p_L)/2`: the edge drop is small when the
//! valve meters in against the load (hauling) and large when it meters out an overrunning load
//! (paying out), the asymmetry docs/model.md §6.4 warns about. Inverting it gives the speed loop the same
//! gain in both directions; a fixed gain tuned for hauling is 1.7× too high when paying out and
//! the loop oscillates and cavitates there. `k_v` is the motor speed per unit stroke at the
//! holding pressure.

use super::sensors::Measurement;
use crate::hydraulics::Drive;
use crate::params::{Controller, GainSource};
use crate::plant::Plant;
use serde::Serialize;

/// Controller gains.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, serde::Deserialize)]
pub struct Gains {
    /// Outer P on motor angle [1/s].
    pub position_gain_1_s: f64,
    /// Inner PI loop gain K_ω [-] (speed demand per speed error) and integral time [s].
    pub speed_loop_gain: f64,
    pub speed_integral_time_s: f64,
    pub anti_windup_time_s: f64,
}

/// What the plant tells the controller: kinematic ratio and the valve/motor model for `u_ff`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ControlModel {
    /// `G = i_g n_f / r_drum` [rad motor per m payload].
    pub ratio_rad_m: f64,
    pub displacement_m3_rad: f64,
    /// `n_sv K_v` [m³/s/√Pa].
    pub valve_gain: f64,
    pub supply_pressure_pa: f64,
    pub tank_pressure_pa: f64,
    /// Natural frequency of the motor's oil springs with the drive-side inertia [rad/s].
    pub hydraulic_frequency_rad_s: f64,
    /// Motor speed per unit valve stroke at the holding load pressure [rad/s].
    pub speed_per_stroke_rad_s: f64,
    /// Internal leakage as motor speed per pascal of load pressure, `C_i / D` [rad/s/Pa]: the
    /// speed the load drives the motor at through its leakage, which the feed-forward adds to
    /// the valve flow (else the payload sinks by it until the slow integral catches up: a
    /// start transient of some 20 mm).
    pub leakage_speed_rad_s_pa: f64,
}

impl ControlModel {
    /// From the plant (hydraulic drive required).
    pub fn of(plant: &Plant) -> Option<ControlModel> {
        let crate::plant::DrumDrive::Hydraulic(d) = &plant.drive else {
            return None;
        };
        let rig = &plant.rig;
        let r = rig.drum_radius;
        let Drive {
            hpu,
            valve,
            motor,
            gearbox,
        } = *d;
        let i_g = gearbox.ratio;
        let j_drive = motor.inertia + gearbox.input_inertia + rig.drum_inertia / (i_g * i_g);
        let k_oil = 2.0 * motor.bulk_modulus * motor.d_rad * motor.d_rad / motor.volume;
        let p_hold = d.holding_pressure_difference(plant.holding_torque());
        let edge = (0.5 * (hpu.set_pressure - hpu.tank_pressure - p_hold.abs())).max(1e5);
        Some(ControlModel {
            ratio_rad_m: i_g * rig.reeving.falls() as f64 / r,
            displacement_m3_rad: motor.d_rad,
            valve_gain: valve.count * valve.k,
            supply_pressure_pa: hpu.set_pressure,
            tank_pressure_pa: hpu.tank_pressure,
            hydraulic_frequency_rad_s: (k_oil / j_drive).sqrt(),
            speed_per_stroke_rad_s: valve.count * valve.k * edge.sqrt() / motor.d_rad,
            leakage_speed_rad_s_pa: motor.c_internal / motor.d_rad,
        })
    }

    /// Gains from the plant (docs/model.md §7). The oil springs and the drive inertia make a
    /// lightly damped resonance ω_h (ζ_h ≈ 0.1), so the speed loop gain stays at ζ_h (its peak
    /// at ω_h then stays below 1/2), the integral time is 30/ω_h, and the outer position loop,
    /// which acts straight on the valve through the feed-forward, crosses over at ω_h/20.
    pub fn derived_gains(&self) -> Gains {
        let w_h = self.hydraulic_frequency_rad_s;
        Gains {
            position_gain_1_s: 0.05 * w_h,
            speed_loop_gain: 0.1,
            speed_integral_time_s: 30.0 / w_h,
            anti_windup_time_s: 0.05,
        }
    }

    /// Motor speed per unit stroke at the load pressure `load` for motion of sign `direction`.
    fn speed_per_stroke(&self, direction: f64, load: f64) -> f64 {
        let edge =
            0.5 * (self.supply_pressure_pa - self.tank_pressure_pa - direction.signum() * load);
        self.valve_gain * edge.max(5e5).sqrt() / self.displacement_m3_rad
    }
}

/// Everything one evaluation of the law produces.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, serde::Deserialize)]
pub struct Output {
    /// Saturated valve command.
    pub command: f64,
    pub angle_ref: f64,
    pub speed_ref: f64,
    /// `İ` for the anti-windup integrator.
    pub integral_rate: f64,
}

/// The cascade with its integrator.
#[derive(Debug, Clone, PartialEq)]
pub struct Cascade {
    pub gains: Gains,
    pub model: ControlModel,
    pub flow_feedforward: bool,
    pub integral: f64,
}

impl Cascade {
    /// Controller for `plant` configured by `c` (derived or manual gains).
    pub fn new(plant: &Plant, c: &Controller) -> Option<Cascade> {
        let model = ControlModel::of(plant)?;
        let gains = match c.gains {
            GainSource::Derived => Gains {
                anti_windup_time_s: c.anti_windup_time_s,
                ..model.derived_gains()
            },
            GainSource::Manual => Gains {
                position_gain_1_s: c.position_gain_1_s,
                speed_loop_gain: c.speed_loop_gain,
                speed_integral_time_s: c.speed_integral_time_s,
                anti_windup_time_s: c.anti_windup_time_s,
            },
        };
        Some(Cascade {
            gains,
            model,
            flow_feedforward: c.flow_feedforward,
            integral: 0.0,
        })
    }

    /// The law for reference `(x_ref, ẋ_ref)`, readings `m` and integrator value `integral`.
    pub fn law(&self, x_ref: f64, x_ref_rate: f64, m: &Measurement, integral: f64) -> Output {
        let g = &self.gains;
        let md = &self.model;
        let angle_ref = md.ratio_rad_m * (x_ref - m.heave);
        let speed_ref = md.ratio_rad_m * (x_ref_rate - m.heave_velocity)
            + g.position_gain_1_s * (angle_ref - m.motor_angle);
        let e = speed_ref - m.motor_speed;
        let correction = g.speed_loop_gain * (e + integral / g.speed_integral_time_s);
        let (demand, per_stroke) = if self.flow_feedforward {
            let load = m.pressure_a - m.pressure_b;
            let demand = speed_ref + correction + md.leakage_speed_rad_s_pa * load;
            (demand, md.speed_per_stroke(demand, load))
        } else {
            (correction, md.speed_per_stroke_rad_s)
        };
        let raw = demand / per_stroke;
        let command = raw.clamp(-1.0, 1.0);
        let integral_rate =
            e + (command - raw) * per_stroke / (g.speed_loop_gain * g.anti_windup_time_s);
        Output {
            command,
            angle_ref,
            speed_ref,
            integral_rate,
        }
    }

    /// One sample of period `dt` (integrator by forward Euler, as a PLC runs it).
    pub fn step(&mut self, x_ref: f64, x_ref_rate: f64, m: &Measurement, dt: f64) -> Output {
        let out = self.law(x_ref, x_ref_rate, m, self.integral);
        self.integral += dt * out.integral_rate;
        out
    }
}
