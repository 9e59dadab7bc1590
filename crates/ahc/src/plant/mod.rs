//! The assembled system: the one place that knows the state layout.
//!
//! State `y = [s_0 … s_n, x, (u_1 … u_K), (y_c), ṡ_0 … ṡ_n, ẋ, (u̇_1 … u̇_K), (ẏ_c),
//! (p_A, p_B, y_v, ẏ_v, p_s)]`: wire-transport coordinates of drum (`s_0 = r φ`) and sheaves
//! (docs/model.md §1), payload (or hook) position, the lift line's nodes (docs/model.md §13),
//! the passive compensator's stroke (docs/model.md §15.1), their rates, and — with the hydraulic
//! drive — the motor chamber pressures, the valve spool and the supply pressure.

use crate::Result;
use crate::environment::{MotionSample, RigMotion};
use crate::hydraulics::Drive;
use crate::mechanics::hydro::{Expansion, Sea};
use crate::mechanics::{LiftForces, Rig};
use crate::params::{CompensatorKind, Params};
use crate::sim::OdeSystem;

/// How the drum moves.
// One per plant, read in every evaluation: inline beats a box's indirection.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DrumDrive {
    /// Held still (brake on): the uncompensated reference.
    Held,
    /// Driven by a torque at the drum shaft [N m].
    Torque(f64),
    /// Driven through the gearbox by the valve-controlled motor under the valve command of
    /// [`Inputs`].
    Hydraulic(Drive),
}

/// Everything the outside decides at one instant (docs/model.md §12): the plant is a function
/// of `(t, y, inputs)` and keeps nothing between evaluations.
#[derive(Debug, Clone, Copy, Default)]
pub struct Inputs<'a> {
    /// Valve command u (the valve clamps it to ±1).
    pub valve_command: f64,
    /// Rig heave at the instant.
    pub rig: MotionSample,
    /// The sea above a payload on a lift line (its surface now, its harmonics); `None` in
    /// still water and for the paper's rigid payload.
    pub sea: Option<Sea<'a>>,
}

impl<'a> Inputs<'a> {
    /// The inputs `plant` takes at `t` from `motion`, with `valve_command` held.
    #[inline]
    pub fn from_motion(
        plant: &Plant,
        motion: &'a mut RigMotion,
        t: f64,
        valve_command: f64,
    ) -> Inputs<'a> {
        let rig = motion.at(t);
        let sea = match &plant.rig.lift {
            None => None,
            Some(lift) => motion.surface(t).map(|(now, surface)| {
                // Held below the surface, the water's motion comes from tables at the rest
                // depth (docs/model.md §13.2); crossing it, from the sum.
                let z0 = -plant.payload_depth();
                let expansion = (z0 < -lift.payload.height).then(|| {
                    let [w0, w1, w2] = surface.at_depth(t, z0, lift.gravity);
                    Expansion {
                        z0,
                        w: [w0.z, w1.z, w2.z],
                        w_rate: [w0.zd, w1.zd, w2.zd],
                    }
                });
                Sea {
                    eta: now.z,
                    eta_rate: now.zd,
                    amplitude: &surface.wave.amplitude,
                    omega: &surface.wave.omega,
                    phase: &surface.wave.phase,
                    expansion,
                }
            }),
        };
        Inputs {
            valve_command,
            rig,
            sea,
        }
    }
}

/// Hydro-mechanical plant of one design: rig, reeving, payload and drum drive. Its equations
/// ([`Plant::equations`]) take every input explicitly; [`Driven`] holds them for the
/// integrators.
#[derive(Debug, Clone)]
pub struct Plant {
    /// Rig and drive are fixed once the plant is built: it keeps constants derived from them.
    pub rig: Rig,
    pub drive: DrumDrive,
    /// The drum's equivalent tread mass `J_tot/r²` ([`Plant::drum_inertia`]) and the encoder's
    /// `i_g/r` ([`Plant::motor_angle_speed`]), formed once: per right-hand side they were three
    /// divisions on the drum's chain.
    drum_mass: f64,
    encoder_gain: f64,
    /// The compensation family (docs/model.md §15): what heave the drum's controller sees.
    family: CompensatorKind,
    /// The `[heave]` sinusoid's angular frequency: a compensated load starts in its forced
    /// response to it ([`Plant::initial_state`]).
    heave_omega: f64,
    /// When the compensator's lock valve starts to close ([`Plant::lock_compensator`]).
    lock_from_s: Option<f64>,
    /// The semi-active drum's share of the rig's heave (`compensator.drum_share`).
    drum_share: f64,
}

/// Time the compensator's lock valve takes to close [s] (docs/model.md §15.3).
const LOCK_CLOSING_S: f64 = 0.5;
/// Time constant in which a locked compensator's stroke speed dies away [s].
const LOCK_STOP_S: f64 = 0.05;

/// What one evaluation of the equations ([`Plant::equations`]) is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Purpose {
    /// `f`, and whether a wire section is slack ([`OdeSystem::rhs_and_slack`]).
    RhsAndSlack,
    /// The `f` of the iteration matrix ([`OdeSystem::jacobian_rhs`]).
    Jacobian,
}

/// Hydraulic quantities of one instant (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct HydraulicSample {
    pub pressure_a: f64,
    pub pressure_b: f64,
    pub supply_pressure: f64,
    pub valve_command: f64,
    /// Effective spool stroke: the spool state clamped at its end stops (±1).
    pub valve_stroke: f64,
    pub flow_a: f64,
    pub flow_b: f64,
    pub hpu_flow: f64,
    pub hpu_power: f64,
    pub relief_flow: f64,
    pub motor_speed: f64,
    pub motor_torque: f64,
    /// A chamber is inside the cavitation zone (its bulk modulus is fading).
    pub cavitating: bool,
    /// Where the drive's power goes (docs/model.md §15.4).
    pub power: DrivePowers,
}

/// The hydraulic drive's power flows of one instant [W] (docs/model.md §15.4): what the valves,
/// the relief, the leakage, the motor and the gearbox turn into heat, what the motor's shaft
/// delivers, and the flow back to the tank [m³/s] that the balance of the circuit needs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DrivePowers {
    /// Σ over the metering edges of flow × drop.
    pub valve_heat: f64,
    /// Relief flow × the drop across it.
    pub relief_heat: f64,
    /// `C_i Δp² + C_e (p_A² + p_B²)`.
    pub leakage_heat: f64,
    /// Motor `D Δp ω − τ_m ω` (hydromechanical and viscous, never negative).
    pub motor_loss: f64,
    /// Gearbox `τ_m ω − τ_drum ω_drum`.
    pub gearbox_loss: f64,
    /// Motor shaft `τ_m ω`.
    pub shaft_power: f64,
    /// Valve flow to the tank [m³/s].
    pub tank_flow: f64,
}

/// Recorded quantities of one instant (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub heave: f64,
    pub heave_velocity: f64,
    pub payload: f64,
    pub payload_velocity: f64,
    /// Spring force W_j of every section (mid-section; docs/model.md §2–4).
    pub wire_force: Vec<f64>,
    /// Tension at the upper end of every section, `W_j + w_j/2`: the largest along it, the
    /// one every wire-force metric uses (docs/model.md §9.2).
    pub wire_tension: Vec<f64>,
    pub drum_torque: f64,
    pub seabed_force: f64,
    /// Smallest Eytelwein margin `T_low e^{μβ} / T_high` over all sheaves (≥ 1: no slip).
    pub slip_margin: f64,
    pub hydraulic: Option<HydraulicSample>,
    /// Controller signals, when a controller runs the drive.
    pub control: Option<ControlSample>,
    /// The lift line and the payload in the water, when there is a line.
    pub line: Option<LineSample>,
    /// The passive compensator at the crown, when there is one.
    pub compensator: Option<CompensatorSample>,
}

/// The passive compensator of one instant (SI; docs/model.md §15.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompensatorSample {
    /// Stroke `y_c` from full extension (down) and its rate [m, m/s].
    pub stroke: f64,
    pub stroke_speed: f64,
    /// Gas pressure of one cylinder [Pa].
    pub gas_pressure: f64,
    /// Heat flow in the orifices and the seals, `F ẏ_c` [W].
    pub orifice_power: f64,
    pub friction_power: f64,
    /// The closing lock valve's power on the stroke, `F_lock ẏ_c` [W] (docs/model.md §15.3): a
    /// constraint's, so it may change sign while the valve closes; 0 without a lock.
    pub lock_power: f64,
    /// Gas and end-stop energy against full extension [J].
    pub stored_energy: f64,
}

/// The lift line and the payload of one instant (SI; docs/model.md §13).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineSample {
    /// Hook (travelling block) displacement from rest and its velocity [m, m/s].
    pub hook: f64,
    pub hook_velocity: f64,
    /// Tension at the hook and at the payload [N].
    pub top_tension: f64,
    pub payload_tension: f64,
    /// The payload top's elevation above the mean water level [m] and its submerged share.
    pub payload_elevation: f64,
    pub submerged: f64,
    /// The sea surface above the payload [m].
    pub water_elevation: f64,
}

/// Controller signals of one instant (SI).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlSample {
    pub payload_ref: f64,
    pub motor_angle: f64,
    pub motor_angle_ref: f64,
    pub motor_speed_ref: f64,
}

/// What the equations of one instant produce besides the per-section and per-sheave forces,
/// which [`Rig::forces`] writes into the caller's slices.
struct Evaluation {
    forces: crate::mechanics::rig::Forces,
    drum_torque: f64,
    hydraulic: Option<DriveState>,
    lift: Option<LiftForces>,
    /// The compensated crown: `ÿ_c` and its losses (docs/model.md §15.1).
    crown: Option<Crown>,
}

/// The compensated crown of one instant.
#[derive(Debug, Clone, Copy)]
struct Crown {
    accel: f64,
    losses: crate::mechanics::compensator::Losses,
    /// The lock valve's force on the crown, up [N].
    lock_force: f64,
}

/// What the equations of the hydraulic drive compute at one instant; the recorder derives its
/// extra quantities (HPU power, cavitation flag) from it only when it samples.
struct DriveState {
    pressure_a: f64,
    pressure_b: f64,
    supply_pressure: f64,
    command: f64,
    spool: f64,
    flows: crate::hydraulics::servo_valve::ValveFlows,
    relief_flow: f64,
    motor_speed: f64,
    motor_torque: f64,
    /// `[ṗ_A, ṗ_B, ẏ, ÿ, ṗ_s]`.
    rates: [f64; 5],
}

/// One component of the state vector: its name, unit and meaning (the layout above).
#[derive(Debug, Clone, PartialEq)]
pub struct StateInfo {
    pub name: String,
    /// SI unit (`m`, `m/s`, `Pa`, `1/s`); empty for the spool stroke (dimensionless).
    pub unit: &'static str,
    pub description: String,
}

impl Plant {
    pub fn new(p: &Params, sheaves: u32, drive: DrumDrive) -> Result<Plant> {
        let mut plant = Plant {
            rig: Rig::new(p, sheaves)?,
            drive,
            drum_mass: f64::NAN,
            encoder_gain: f64::NAN,
            family: p.compensator.kind,
            heave_omega: 2.0 * std::f64::consts::PI * p.heave.frequency_hz,
            lock_from_s: None,
            drum_share: p.compensator.drum_share,
        };
        let r = plant.rig.drum_radius;
        plant.drum_mass = plant.drum_inertia() / (r * r);
        let i_g = match &plant.drive {
            DrumDrive::Hydraulic(d) => d.gearbox.ratio,
            _ => 1.0,
        };
        plant.encoder_gain = i_g / r;
        Ok(plant)
    }

    /// Plant with the hydraulic drive of `p`.
    pub fn hydraulic(p: &Params, sheaves: u32) -> Result<Plant> {
        Plant::new(p, sheaves, DrumDrive::Hydraulic(Drive::new(p)))
    }

    /// Every state component in order (docs/model.md §12): the one description of the layout
    /// the FMU's state variables and anything else that names states are made from.
    pub fn state_layout(&self) -> Vec<StateInfo> {
        let n = self.rig.reeving.sheaves;
        let info = |name: String, unit, description: String| StateInfo {
            name,
            unit,
            description,
        };
        let coordinate = |j: usize| match j {
            0 => "drum".to_string(),
            j => format!("sheave {j}"),
        };
        let mut v: Vec<StateInfo> = (0..=n)
            .map(|j| {
                let what = format!("wire transport s_{j} over the {}", coordinate(j));
                info(format!("s_{j}"), "m", what)
            })
            .collect();
        let line = self.line_nodes();
        let (x, xd) = match line {
            0 => ("payload position x", "payload velocity dx/dt"),
            _ => ("hook position x", "hook velocity dx/dt"),
        };
        let node = |i: usize| match i {
            i if i == line => "the payload".to_string(),
            i => format!("lift-line node {i}"),
        };
        v.push(info("x".into(), "m", x.into()));
        for i in 1..=line {
            v.push(info(
                format!("u_{i}"),
                "m",
                format!("displacement of {}", node(i)),
            ));
        }
        let stroke = self.compensator_index().is_some();
        if stroke {
            let what = "compensator stroke y_c, down from full extension";
            v.push(info("y_c".into(), "m", what.into()));
        }
        for j in 0..=n {
            let what = format!("wire speed ds_{j}/dt over the {}", coordinate(j));
            v.push(info(format!("v_{j}"), "m/s", what));
        }
        v.push(info("xd".into(), "m/s", xd.into()));
        for i in 1..=line {
            v.push(info(
                format!("ud_{i}"),
                "m/s",
                format!("velocity of {}", node(i)),
            ));
        }
        if stroke {
            let what = "compensator stroke speed dy_c/dt";
            v.push(info("yd_c".into(), "m/s", what.into()));
        }
        if self.hydraulic_index().is_some() {
            v.extend([
                info("p_a".into(), "Pa", "motor chamber pressure p_A".into()),
                info("p_b".into(), "Pa", "motor chamber pressure p_B".into()),
                info("y_v".into(), "", "valve spool stroke y_v".into()),
                info("yd_v".into(), "1/s", "valve spool rate dy_v/dt".into()),
                info("p_s".into(), "Pa", "supply line pressure p_s".into()),
            ]);
        }
        debug_assert_eq!(v.len(), self.dim());
        v
    }

    /// Number of position coordinates: drum, n sheaves, the block (hook), the lift line's
    /// nodes, the compensator's stroke.
    fn dof(&self) -> usize {
        self.rig.reeving.sheaves
            + 2
            + self.line_nodes()
            + usize::from(self.rig.compensator.is_some())
    }

    /// Index of the compensator's stroke `y_c` in the state, with a compensator.
    pub fn compensator_index(&self) -> Option<usize> {
        self.rig
            .compensator
            .as_ref()
            .map(|_| self.payload_index() + 1)
    }

    /// The crown's displacement from rest relative to the rig, up, `−(y_c − S/2)`, and its
    /// rate: 0 without a compensator (docs/model.md §15.1).
    pub fn crown_offset(&self, y: &[f64]) -> (f64, f64) {
        match (&self.rig.compensator, self.compensator_index()) {
            (Some(c), Some(i)) => (c.rest_stroke() - y[i], -y[self.dof() + i]),
            _ => (0.0, 0.0),
        }
    }

    /// Nodes of the lift line below the hook, the payload's included (0 without a line).
    pub fn line_nodes(&self) -> usize {
        self.rig.lift.as_ref().map_or(0, |l| l.nodes())
    }

    /// Index of the payload position in the state (the block's without a lift line).
    pub fn payload_index(&self) -> usize {
        self.rig.reeving.sheaves + 1 + self.line_nodes()
    }

    /// Depth of the payload's centre below the mean water level at rest (0 for the paper's
    /// payload, whose depth the paper does not give: a position sensor on the block).
    pub fn payload_depth(&self) -> f64 {
        self.rig
            .lift
            .as_ref()
            .map_or(0.0, |l| -(l.rest[l.nodes()] - 0.5 * l.payload.height))
    }

    /// Index of the hook (travelling block) position in the state.
    pub fn hook_index(&self) -> usize {
        self.rig.reeving.sheaves + 1
    }

    /// Index of the first hydraulic state (p_A), if the drive is hydraulic.
    pub fn hydraulic_index(&self) -> Option<usize> {
        matches!(self.drive, DrumDrive::Hydraulic(_)).then(|| 2 * self.dof())
    }

    /// The static equilibrium at rest (docs/model.md §2–4: no slack transient at the start). With the
    /// hydraulic drive the chambers hold the drum torque around mid-pressure, spool centred.
    pub fn equilibrium(&self) -> Vec<f64> {
        let mut y = vec![0.0; 2 * self.dof()];
        if let (Some(c), Some(i)) = (&self.rig.compensator, self.compensator_index()) {
            y[i] = c.rest_stroke();
        }
        if let DrumDrive::Hydraulic(d) = &self.drive {
            let dp = d.holding_pressure_difference(self.holding_torque());
            let mid = 0.5 * (d.hpu.set_pressure + d.hpu.tank_pressure);
            y.extend([mid + 0.5 * dp, mid - 0.5 * dp, 0.0, 0.0, d.hpu.set_pressure]);
        }
        y
    }

    /// Where runs start: the static equilibrium, with the hanging payload already moving at the
    /// rig's initial heave velocity `start.zd` so that no wire is jerked at `t = 0` (every
    /// `δ̇_j = 0`; a sinusoid `z = A sin ωt` starts at full speed).
    ///
    /// With a compensator at the crown the load starts in its undamped steady response to the
    /// `[heave]` sinusoid instead, `ẋ = ż / (1 − (ω/ω_n)²)` with `ω_n² = k / M_eff`
    /// (docs/model.md §15.2), the crown moving with it (`ẏ_c = ż − ẋ`): a soft gas spring's
    /// free swing, started by a load moving with the rig, would outlast any evaluation window.
    pub fn initial_state(&self, start: MotionSample) -> Vec<f64> {
        let mut y = self.equilibrium();
        let (payload, stroke) = self.compensated_start(start.zd).unwrap_or((start.zd, 0.0));
        for i in self.hook_index()..=self.payload_index() {
            y[self.dof() + i] = payload;
        }
        if let Some(i) = self.compensator_index() {
            y[self.dof() + i] = stroke;
        }
        y
    }

    /// The load's and the stroke's speeds of [`Plant::initial_state`] with a compensator
    /// (the rig's speed itself next to resonance, where the response has no steady state).
    fn compensated_start(&self, zd: f64) -> Option<(f64, f64)> {
        let c = self.rig.compensator.as_ref()?;
        let omega_n2 = c.stiffness(c.rest_stroke()) / self.rig.crown_duty(c.mass).moving_mass;
        let detuning = 1.0 - self.heave_omega * self.heave_omega / omega_n2;
        let payload = if detuning.abs() > 0.05 {
            zd / detuning
        } else {
            zd
        };
        Some((payload, zd - payload))
    }

    /// The static equilibrium with the payload moving at `payload_velocity` while every wire
    /// section keeps its length rate zero (`δ̇_j = 0`): the drum and sheaves move with it. For the
    /// compensated load cases the payload starts still and the drum already pays out at the
    /// rig's initial heave speed `start.zd`, `ṡ_0 = −n_f (ż(0) − ẋ)`.
    /// The passive family's drum does not compensate (docs/model.md §15.3): its load starts
    /// as under a held drum ([`Plant::initial_state`]).
    pub fn steady_state(&self, start: MotionSample, payload_velocity: f64) -> Vec<f64> {
        if self.family == CompensatorKind::Passive && self.rig.compensator.is_some() {
            return self.initial_state(start);
        }
        let mut y = self.equilibrium();
        // The crown's speed over the payload's, which the drum pays out; and the payload's and
        // the stroke's speeds. A semi-active drum with a share γ of the heave pays out γ ż; the
        // rest of the heave drives payload and gas springs, which start in their forced
        // response to it (docs/model.md §15.5).
        let (relative, payload_velocity, stroke_rate) = match self.family {
            CompensatorKind::SemiActive if self.drum_share < 1.0 => {
                let rest = (1.0 - self.drum_share) * start.zd;
                let (payload, stroke) = self.compensated_start(rest).unwrap_or((rest, 0.0));
                (
                    self.drum_share * start.zd,
                    payload_velocity + payload,
                    stroke,
                )
            }
            _ => (start.zd - payload_velocity, payload_velocity, 0.0),
        };
        let m = self.dof();
        let n = self.rig.reeving.sheaves;
        let mut v = -(self.rig.reeving.falls() as f64) * relative;
        for j in 0..=n {
            y[m + j] = v;
            if self.rig.reeving.is_fall(j) {
                v += relative;
            }
        }
        for i in self.hook_index()..=self.payload_index() {
            y[m + i] = payload_velocity;
        }
        if let Some(i) = self.compensator_index() {
            y[m + i] = stroke_rate;
        }
        y
    }

    /// Close the compensator's lock valve from `t_s` on (docs/model.md §15.3): over
    /// [`LOCK_CLOSING_S`] the crown goes from riding its gas springs to stroking with the rig,
    /// its stroke speed dying away in [`LOCK_STOP_S`].
    pub fn lock_compensator(&mut self, t_s: f64) {
        self.lock_from_s = Some(t_s);
    }

    /// How far the lock valve has closed at `t`, 0 … 1 (a smoothstep).
    fn lock_share(&self, t: f64) -> f64 {
        self.lock_from_s.map_or(0.0, |t0| {
            let u = ((t - t0) / LOCK_CLOSING_S).clamp(0.0, 1.0);
            u * u * (3.0 - 2.0 * u)
        })
    }

    /// The heave the drum's controller compensates, and its rate (docs/model.md §15.3): the
    /// rig's for the active family; none for the passive one, whose drum only follows the
    /// payload's reference; the crown's (the rig's heave less the compensator's stroke, from
    /// the MRU and a stroke sensor) for the semi-active one, which corrects what the gas
    /// springs leave, or with `compensator.drum_share` below 1 that share of the rig's heave.
    pub fn compensated_heave(&self, y: &[f64], rig: MotionSample) -> (f64, f64) {
        match self.family {
            CompensatorKind::Active => (rig.z, rig.zd),
            CompensatorKind::Passive => (0.0, 0.0),
            CompensatorKind::SemiActive if self.drum_share < 1.0 => {
                (self.drum_share * rig.z, self.drum_share * rig.zd)
            }
            CompensatorKind::SemiActive => {
                let (crown, crown_rate) = self.crown_offset(y);
                (rig.z + crown, rig.zd + crown_rate)
            }
        }
    }

    /// Motor angle and speed from the drum coordinate, `θ_m = i_g s_0 / r` (zero at the start).
    pub fn motor_angle_speed(&self, y: &[f64]) -> (f64, f64) {
        let k = self.encoder_gain;
        (k * y[0], k * y[self.dof()])
    }

    /// Drum torque that holds the equilibrium: `r_drum · T_0(at drum)`.
    pub fn holding_torque(&self) -> f64 {
        let w0 = self.rig.prestretch[0] * self.rig.stiffness[0];
        self.rig.drum_radius * self.rig.lower_tension(0, w0)
    }

    /// Drum inertia including the reflected motor and gearbox, `I_drum + i_g² (J_m + J_gi)`.
    pub fn drum_inertia(&self) -> f64 {
        match &self.drive {
            DrumDrive::Hydraulic(d) => {
                self.rig.drum_inertia + d.gearbox.reflected_inertia(d.motor.inertia)
            }
            _ => self.rig.drum_inertia,
        }
    }

    /// Drum and sheave positions, the block's, their rates and the block's rate.
    fn split<'a>(&self, y: &'a [f64]) -> (&'a [f64], f64, &'a [f64], f64) {
        let (m, h) = (self.dof(), self.hook_index());
        (&y[..h], y[h], &y[m..m + h], y[m + h])
    }

    /// The lift line's node displacements and rates (empty without a line).
    fn line_state<'a>(&self, y: &'a [f64]) -> (&'a [f64], &'a [f64]) {
        let (m, h, k) = (self.dof(), self.hook_index(), self.line_nodes());
        (&y[h + 1..h + 1 + k], &y[m + h + 1..m + h + 1 + k])
    }

    /// The equations of one instant; `for_jacobian` takes the supply law without the pump's
    /// lower stop ([`Hpu::supply_rate_for_jacobian`](crate::hydraulics::hpu::Hpu::supply_rate_for_jacobian)).
    /// The sections' spring forces go to `spring[0..=n]` and the sheaves' net forces to
    /// `net[1..=n]` ([`Rig::forces`]). Inlined into its callers (the right-hand side is the
    /// hot one): the `Evaluation` then stays in registers, and the drive state's fields that
    /// only a sample reads are never formed.
    #[inline(always)]
    fn evaluate(
        &self,
        (t, y, inputs): (f64, &[f64], &Inputs),
        for_jacobian: bool,
        spring: &mut [f64],
        net: &mut [f64],
        line_accel: &mut [f64],
    ) -> Evaluation {
        let (u, heave) = (inputs.valve_command, inputs.rig);
        let (s, x, v, xd) = self.split(y);
        let lift = self
            .rig
            .lift
            .as_ref()
            .map(|l| l.evaluate(t, (x, xd), self.line_state(y), inputs.sea, line_accel));
        let hanging = lift.map_or(0.0, |l| l.hanging);
        let (crown, crown_rate) = self.crown_offset(y);
        let mut e = Evaluation {
            forces: self.rig.forces(
                (s, v),
                (x, xd),
                (heave.z + crown, heave.zd + crown_rate),
                hanging,
                spring,
                net,
            ),
            drum_torque: 0.0,
            hydraulic: None,
            lift,
            crown: None,
        };
        if let (Some(c), Some(i)) = (&self.rig.compensator, self.compensator_index()) {
            // docs/model.md §15.1: M_cr ḧ = F_gas + F_stop + F_loss − M_cr g − Σ_falls T_top,
            // with the crown's height h = z − y_c, so ÿ_c = z̈ − ḧ.
            let (stroke, rate) = (y[i], y[self.dof() + i]);
            let losses = c.losses(rate);
            let up = c.spring_force(stroke) + c.stop_force(stroke) + losses.total()
                - c.mass * self.rig.gravity
                - self.rig.crown_pull(spring);
            // A closing lock valve blends in `ÿ_c = −ẏ_c/τ`; the force that takes, up on the
            // crown, is the lock's (docs/model.md §15.3).
            let free = heave.zdd - up / c.mass;
            let lock = self.lock_share(t);
            let accel = free + lock * (-rate / LOCK_STOP_S - free);
            e.crown = Some(Crown {
                accel,
                losses,
                lock_force: c.mass * (free - accel),
            });
        }
        (e.drum_torque, e.hydraulic) = match &self.drive {
            DrumDrive::Held => (0.0, None),
            DrumDrive::Torque(tau) => (*tau, None),
            DrumDrive::Hydraulic(d) => {
                let h = 2 * self.dof();
                let (p_a, p_b, spool, spool_rate, p_s) =
                    (y[h], y[h + 1], y[h + 2], y[h + 3], y[h + 4]);
                // One formula with the encoder reading (`motor_angle_speed`), to the bit.
                let (_, omega) = self.motor_angle_speed(y);
                let q = d.valve.flows(spool, p_s, d.hpu.tank_pressure, p_a, p_b);
                let chambers = d.motor.chamber_rates(q.a, q.b, p_a, p_b, omega);
                let beta_supply = d.motor.bulk_modulus_at(p_s);
                let rates = [
                    chambers.p_a,
                    chambers.p_b,
                    spool_rate,
                    d.valve.spool_accel(u, spool, spool_rate),
                    if for_jacobian {
                        d.hpu.supply_rate_for_jacobian(p_s, q.supply, beta_supply)
                    } else {
                        d.hpu.supply_rate(p_s, q.supply, beta_supply)
                    },
                ];
                let direction = d.motor.power_direction(p_a, p_b, omega);
                let motor_torque = d.motor.torque(p_a, p_b, omega, direction);
                let state = DriveState {
                    pressure_a: p_a,
                    pressure_b: p_b,
                    supply_pressure: p_s,
                    command: u,
                    spool,
                    flows: q,
                    relief_flow: chambers.relief_flow,
                    motor_speed: omega,
                    motor_torque,
                    rates,
                };
                (
                    d.gearbox.output_torque(motor_torque, direction),
                    Some(state),
                )
            }
        };
        e
    }

    /// What a recorder stores at `(t, y)` under `inputs`.
    pub fn sample(&self, t: f64, y: &[f64], inputs: &Inputs) -> Sample {
        let (_, x, _, xd) = self.split(y);
        let n = self.rig.reeving.sheaves;
        // The sheaves' net forces are not recorded: the tension vector holds them until it is
        // filled.
        let (mut spring, mut wire_tension) = (vec![0.0; n + 1], vec![0.0; n + 1]);
        let mut line_accel = vec![0.0; self.line_nodes()];
        let heave = inputs.rig;
        let e = self.evaluate(
            (t, y, inputs),
            false,
            &mut spring,
            &mut wire_tension,
            &mut line_accel,
        );
        for (tension, (j, w)) in wire_tension.iter_mut().zip(spring.iter().enumerate()) {
            *tension = self.rig.upper_tension(j, *w);
        }
        let f = &e.forces;
        let slip_margin = (1..=n)
            .map(|j| {
                let (l, r) = self.rig.sheave_tensions(j, &spring);
                let (lo, hi) = (l.min(r), l.max(r));
                if hi > 0.0 {
                    lo * self.rig.slip_ratio / hi
                } else {
                    self.rig.slip_ratio
                }
            })
            .fold(f64::INFINITY, f64::min);
        let (payload, payload_velocity) = (
            y[self.payload_index()],
            y[self.dof() + self.payload_index()],
        );
        let line = match (&self.rig.lift, e.lift) {
            (Some(lift), Some(l)) => Some(LineSample {
                hook: x,
                hook_velocity: xd,
                top_tension: l.top_tension,
                payload_tension: l.bottom_tension,
                payload_elevation: lift.rest[lift.nodes()] + payload,
                submerged: l.submerged,
                water_elevation: l.eta,
            }),
            _ => None,
        };
        Sample {
            t,
            heave: heave.z,
            heave_velocity: heave.zd,
            payload,
            payload_velocity,
            wire_tension,
            wire_force: spring,
            drum_torque: match self.drive {
                DrumDrive::Held => self.rig.drum_radius * f.drum_tension,
                _ => e.drum_torque,
            },
            seabed_force: e.lift.map_or(f.seabed, |l| l.seabed),
            slip_margin,
            hydraulic: e.hydraulic.as_ref().and_then(|h| self.hydraulic_sample(h)),
            control: None,
            line,
            compensator: self.compensator_sample(y, e.crown),
        }
    }

    fn compensator_sample(&self, y: &[f64], crown: Option<Crown>) -> Option<CompensatorSample> {
        let (c, i, crown) = (
            self.rig.compensator.as_ref()?,
            self.compensator_index()?,
            crown?,
        );
        let (stroke, rate) = (y[i], y[self.dof() + i]);
        Some(CompensatorSample {
            stroke,
            stroke_speed: rate,
            gas_pressure: c.gas_pressure(stroke),
            orifice_power: crown.losses.orifice * rate,
            lock_power: crown.lock_force * rate,
            friction_power: crown.losses.friction * rate,
            stored_energy: c.stored_energy(stroke),
        })
    }

    fn hydraulic_sample(&self, h: &DriveState) -> Option<HydraulicSample> {
        let DrumDrive::Hydraulic(d) = &self.drive else {
            return None;
        };
        let zone = d.motor.vapour_pressure + d.motor.cavitation_zone;
        let (p_a, p_b, p_s, omega) = (h.pressure_a, h.pressure_b, h.supply_pressure, h.motor_speed);
        let (q, m, dp) = (h.flows, &d.motor, h.pressure_a - h.pressure_b);
        let shaft = h.motor_torque * omega;
        let direction = m.power_direction(p_a, p_b, omega);
        let drum = d.gearbox.output_torque(h.motor_torque, direction) * omega / d.gearbox.ratio;
        let power = DrivePowers {
            valve_heat: p_s * q.supply - d.hpu.tank_pressure * q.tank - p_a * q.a - p_b * q.b,
            relief_heat: h.relief_flow * dp,
            leakage_heat: m.c_internal * dp * dp + m.c_external * (p_a * p_a + p_b * p_b),
            motor_loss: m.d_rad * dp * omega - shaft,
            gearbox_loss: shaft - drum,
            shaft_power: shaft,
            tank_flow: q.tank,
        };
        Some(HydraulicSample {
            pressure_a: h.pressure_a,
            pressure_b: h.pressure_b,
            supply_pressure: h.supply_pressure,
            valve_command: h.command,
            valve_stroke: h.spool.clamp(-1.0, 1.0),
            flow_a: h.flows.a,
            flow_b: h.flows.b,
            hpu_flow: d.hpu.pump_flow(h.supply_pressure),
            hpu_power: d.hpu.power(h.supply_pressure),
            relief_flow: h.relief_flow,
            motor_speed: h.motor_speed,
            motor_torque: h.motor_torque,
            cavitating: h.pressure_a < zone || h.pressure_b < zone,
            power,
        })
    }

    /// Energy of the compressed oil in the motor chambers and the supply line at the pressures
    /// of `h`, `Σ V p² / (2β)`, and of the accumulators' gas [J] (docs/model.md §15.4): exact
    /// while every pressure stays above the cavitation zone, where the bulk modulus is constant;
    /// 0 without the hydraulic drive.
    pub fn oil_energy(&self, h: &HydraulicSample) -> f64 {
        match &self.drive {
            DrumDrive::Hydraulic(d) => {
                let (p_a, p_b, p_s) = (h.pressure_a, h.pressure_b, h.supply_pressure);
                (d.motor.volume * (p_a * p_a + p_b * p_b) + d.hpu.line_volume * p_s * p_s)
                    / (2.0 * d.motor.bulk_modulus)
                    + d.hpu.accumulator_energy(p_s)
            }
            _ => 0.0,
        }
    }

    /// Kinetic + strain + gravity/buoyancy potential energy [J], for a held drum and no heave
    /// (docs/model.md §2–4 is conservative when damping, friction and drag are off).
    pub fn mechanical_energy(&self, y: &[f64]) -> f64 {
        let (s, x, v, xd) = self.split(y);
        let rig = &self.rig;
        let n = rig.reeving.sheaves;
        let kinetic = 0.5 * rig.payload_mass * xd * xd
            + 0.5 * rig.sheave_mass_equiv * v[1..=n].iter().map(|u| u * u).sum::<f64>()
            + 0.5 * self.drum_mass * v[0] * v[0];
        let (crown, crown_rate) = self.crown_offset(y);
        let strain: f64 = (0..=n)
            .map(|j| {
                let s_next = if j < n { s[j + 1] } else { 0.0 };
                let g = if rig.reeving.is_fall(j) { 1.0 } else { 0.0 };
                let d = rig.prestretch[j] + s[j] - s_next + g * (crown - x);
                if d > 0.0 {
                    0.5 * rig.stiffness[j] * d * d
                } else {
                    0.0
                }
            })
            .sum();
        // Crown sheaves carry the constant half-weights of their two sections.
        let wire_weight: f64 = (1..=n)
            .filter(|j| rig.reeving.is_crown(*j))
            .map(|j| -(rig.half_weight[j - 1] - rig.half_weight[j]) * s[j])
            .sum();
        let hook_weight = rig.lift.as_ref().map_or(0.0, |l| l.hook_weight);
        let line = rig
            .lift
            .as_ref()
            .map_or(0.0, |l| l.energy(x, self.line_state(y)));
        // The crown on its gas springs: its motion, its weight and the falls' upper halves
        // it lifts, the gas and the stops (docs/model.md §15.1).
        let compensator = rig.compensator.as_ref().map_or(0.0, |c| {
            let fall_tops: f64 = (1..n).map(|j| rig.half_weight[j]).sum();
            let stroke = c.rest_stroke() - crown;
            0.5 * c.mass * crown_rate * crown_rate
                + (c.mass * rig.gravity + fall_tops) * crown
                + c.stored_energy(stroke)
        });
        kinetic
            + strain
            + wire_weight
            + (rig.submerged_weight() + hook_weight) * x
            + line
            + compensator
    }
}

/// Chamber and supply pressures are held to 100× the configured tolerances (1e-4 relative at
/// the default 1e-6, ≈ 0.02 bar at 190 bar): an error of that size moves the motor torque by
/// 0.01 % and the payload by far less than 1e-6 m (docs/solver.md §3.2).
pub const PRESSURE_TOLERANCE_SCALE: f64 = 100.0;

impl Plant {
    /// Length of the state vector: positions and rates of drum, sheaves and payload, and the
    /// five hydraulic states with the hydraulic drive.
    pub fn dim(&self) -> usize {
        2 * self.dof()
            + if self.hydraulic_index().is_some() {
                5
            } else {
                0
            }
    }

    /// Equations of motion (docs/model.md §3, §4): payload eq 1, sheaves `(I/r²) s̈ = T_l − T_r −
    /// F_f`, drum `(J_tot/r²) s̈_0 = τ/r − T_0(at drum)` (eq 31) with `τ = i_g η_g τ_m` under the
    /// hydraulic drive, whose chamber, spool and supply equations follow the mechanics. True
    /// when a wire section is slack ([`OdeSystem::rhs_and_slack`]).
    #[inline]
    pub fn equations(&self, t: f64, y: &[f64], inputs: &Inputs, dy: &mut [f64]) -> bool {
        self.evaluate_rates(t, y, inputs, Purpose::RhsAndSlack, dy)
    }

    /// [`Plant::equations`] with the supply law without the pump's lower stop: the `f` of the
    /// implicit methods' iteration matrix ([`OdeSystem::jacobian_rhs`]).
    pub fn jacobian_equations(&self, t: f64, y: &[f64], inputs: &Inputs, dy: &mut [f64]) {
        self.evaluate_rates(t, y, inputs, Purpose::Jacobian, dy);
    }

    /// Pressures: [`PRESSURE_TOLERANCE_SCALE`]. Spool velocity: measured in strokes per
    /// `1/ω_v`, so its tolerance is `ω_v` times the stroke's (an absolute 1e-6 /s on a 40 Hz
    /// spool's speed holds the step far below 1 ms for nothing).
    pub fn tolerance_scale(&self, i: usize) -> f64 {
        match (&self.drive, self.hydraulic_index()) {
            (DrumDrive::Hydraulic(_), Some(h)) if i == h || i == h + 1 || i == h + 4 => {
                PRESSURE_TOLERANCE_SCALE
            }
            (DrumDrive::Hydraulic(d), Some(h)) if i == h + 3 => d.valve.omega,
            _ => 1.0,
        }
    }

    /// The positions whose derivatives are the next states ([`OdeSystem::second_order`]).
    pub fn second_order(&self) -> usize {
        self.dof()
    }

    /// A sheave's tread speed (docs/model.md §3) whose relaxation time `(I/r²)/(c_l + c_r)` is
    /// at most the step ([`OdeSystem::slaved`]). A sheave is a light wheel (`I/r²` = 13.3 kg by
    /// default) between two sections whose damping `c = τ_c k` ties it to them: its speed
    /// relative to theirs decays at `(c_l + c_r)/(I/r²)`, 1,313 /s between two falls (0.76 ms),
    /// and tens of thousands /s more in its bearing-friction zone, where `tanh(v/v_ε)` is
    /// steepest, in proportion to the sheave's load. Those zones, passed at every heave
    /// reversal, would otherwise split nearly every fixed step (docs/solver.md). Without wire
    /// damping, or with a sheave ten times heavier, the speed no longer relaxes within 1 ms and
    /// is judged.
    pub fn slaved(&self, i: usize, step_s: f64) -> bool {
        let rig = &self.rig;
        let j = i.wrapping_sub(self.dof());
        (1..=rig.reeving.sheaves).contains(&j)
            && rig.sheave_mass_equiv <= step_s * (rig.damping[j - 1] + rig.damping[j])
    }

    /// Chamber and supply pressures at least the vapour pressure (docs/model.md §4: the bulk
    /// modulus fades to zero there, so the exact flow never crosses it).
    pub fn project(&self, y: &mut [f64]) {
        if let (DrumDrive::Hydraulic(d), Some(h)) = (&self.drive, self.hydraulic_index()) {
            for i in [h, h + 1, h + 4] {
                y[i] = y[i].max(d.motor.vapour_pressure);
            }
        }
    }

    /// The equations of motion for `purpose`; true when it asks whether a wire section is
    /// slack and one is.
    #[inline(always)]
    fn evaluate_rates(
        &self,
        t: f64,
        y: &[f64],
        inputs: &Inputs,
        purpose: Purpose,
        dy: &mut [f64],
    ) -> bool {
        let m = self.dof();
        let rig = &self.rig;
        let n = rig.reeving.sheaves;
        // The spring forces are only needed until the position rows' derivatives (the
        // velocities, copied last) are written, so those rows hold them (`m = n + 2`); the
        // sheaves' net forces land in their acceleration rows and are divided there.
        let (position_rates, accelerations) = dy.split_at_mut(m);
        let (rig_accelerations, line_accelerations) = accelerations.split_at_mut(n + 2);
        let (line_accelerations, crown_acceleration) =
            line_accelerations.split_at_mut(self.line_nodes());
        let e = self.evaluate(
            (t, y, inputs),
            purpose == Purpose::Jacobian,
            &mut position_rates[..=n],
            &mut rig_accelerations[..=n],
            line_accelerations,
        );
        if let Some(crown) = e.crown {
            crown_acceleration[0] = crown.accel;
        }
        let accelerations = rig_accelerations;
        let f = &e.forces;
        let r = rig.drum_radius;
        accelerations[0] = match self.drive {
            DrumDrive::Held => 0.0,
            _ => (e.drum_torque / r - f.drum_tension) / self.drum_mass,
        };
        for a in &mut accelerations[1..=n] {
            *a = if rig.sheaves_locked {
                0.0
            } else {
                *a / rig.sheave_mass_equiv
            };
        }
        accelerations[n + 1] = f.payload_accel;
        // A section without force is slack (`wire::spring_force`).
        let slack = purpose == Purpose::RhsAndSlack
            && (position_rates[..=n].contains(&0.0) || e.lift.is_some_and(|l| l.slack));
        position_rates.copy_from_slice(&y[m..2 * m]);
        if let Some(DriveState { rates, .. }) = e.hydraulic {
            dy[2 * m..2 * m + 5].copy_from_slice(&rates);
        }
        slack
    }
}

/// The plant as the integrators step it: its equations under the inputs held between a
/// schedule's events — the valve command as last set, the rig heave from its source at every
/// evaluation time. A schedule (controller, command profile) or a caller (FMU, HIL) sets them.
pub struct Driven<'a> {
    pub plant: &'a Plant,
    /// Valve command held since the last event.
    pub valve_command: f64,
    pub motion: &'a mut RigMotion,
}

impl Driven<'_> {
    /// What a recorder stores at `(t, y)`.
    pub fn sample(&mut self, t: f64, y: &[f64]) -> Sample {
        let plant = self.plant;
        let inputs = Inputs::from_motion(plant, self.motion, t, self.valve_command);
        plant.sample(t, y, &inputs)
    }
}

impl OdeSystem for Driven<'_> {
    fn dim(&self) -> usize {
        self.plant.dim()
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs_and_slack(t, y, dy);
    }
    fn rhs_and_slack(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        let plant = self.plant;
        let inputs = Inputs::from_motion(plant, self.motion, t, self.valve_command);
        plant.equations(t, y, &inputs, dy)
    }
    fn jacobian_rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let plant = self.plant;
        let inputs = Inputs::from_motion(plant, self.motion, t, self.valve_command);
        plant.jacobian_equations(t, y, &inputs, dy);
    }
    fn project(&self, y: &mut [f64]) {
        self.plant.project(y);
    }
    fn tolerance_scale(&self, i: usize) -> f64 {
        self.plant.tolerance_scale(i)
    }
    fn second_order(&self) -> usize {
        self.plant.second_order()
    }
    fn slaved(&self, i: usize, step_s: f64) -> bool {
        self.plant.slaved(i, step_s)
    }
}
