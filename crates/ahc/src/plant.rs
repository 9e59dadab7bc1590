//! The assembled system: the one place that knows the state layout.
//!
//! State `y = [s_0 … s_n, x, ṡ_0 … ṡ_n, ẋ]`: wire-transport coordinates of drum (`s_0 = r φ`)
//! and sheaves (SPEC §2), payload position, then their rates.

use crate::Result;
use crate::environment::heave::Sinusoid;
use crate::mechanics::{DrumDrive, Rig};
use crate::params::Params;
use crate::sim::OdeSystem;

/// Mechanical plant of one design driven by rig heave and a drum drive.
#[derive(Debug, Clone)]
pub struct Plant {
    pub rig: Rig,
    pub heave: Sinusoid,
    pub drive: DrumDrive,
}

/// Recorded quantities of one instant (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub heave: f64,
    pub payload: f64,
    pub payload_velocity: f64,
    /// Spring force W_j of every section.
    pub wire_force: Vec<f64>,
    pub drum_torque: f64,
    pub seabed_force: f64,
    /// Smallest Eytelwein margin `T_low e^{μβ} / T_high` over all sheaves (≥ 1: no slip).
    pub slip_margin: f64,
}

impl Plant {
    pub fn new(p: &Params, sheaves: u32, drive: DrumDrive) -> Result<Plant> {
        Ok(Plant {
            rig: Rig::new(p, sheaves)?,
            heave: Sinusoid::new(&p.heave),
            drive,
        })
    }

    /// Number of position coordinates: drum, n sheaves, payload.
    fn dof(&self) -> usize {
        self.rig.reeving.sheaves + 2
    }

    /// Index of the payload position in the state.
    pub fn payload_index(&self) -> usize {
        self.rig.reeving.sheaves + 1
    }

    /// The static equilibrium (SPEC §3: no slack transient at the start).
    pub fn equilibrium(&self) -> Vec<f64> {
        vec![0.0; 2 * self.dof()]
    }

    /// Where runs start: the static equilibrium, with the hanging payload already moving at the
    /// rig's initial heave velocity so that no wire is jerked at `t = 0` (every `δ̇_j = 0`; a
    /// sinusoid `z = A sin ωt` starts at full speed).
    pub fn initial_state(&self) -> Vec<f64> {
        let mut y = self.equilibrium();
        let (_, zd, _) = self.heave.at(0.0);
        y[self.dof() + self.payload_index()] = zd;
        y
    }

    /// Drum torque that holds the equilibrium: `r_drum · T_0(at drum)`.
    pub fn holding_torque(&self) -> Result<f64> {
        let w0 = self.rig.static_spring_forces()?[0];
        Ok(self.rig.drum_radius * self.rig.lower_tension(0, w0))
    }

    fn split<'a>(&self, y: &'a [f64]) -> (&'a [f64], f64, &'a [f64], f64) {
        let m = self.dof();
        (&y[..m - 1], y[m - 1], &y[m..2 * m - 1], y[2 * m - 1])
    }

    /// What a recorder stores at `(t, y)`.
    pub fn sample(&self, t: f64, y: &[f64]) -> Sample {
        let (s, x, v, xd) = self.split(y);
        let (z, zd, _) = self.heave.at(t);
        let f = self.rig.forces(s, v, x, xd, z, zd);
        let n = self.rig.reeving.sheaves;
        let slip_margin = (1..=n)
            .map(|j| {
                let (lo, hi) = (f.left[j].min(f.right[j]), f.left[j].max(f.right[j]));
                if hi > 0.0 {
                    lo * self.rig.slip_ratio / hi
                } else {
                    self.rig.slip_ratio
                }
            })
            .fold(f64::INFINITY, f64::min);
        Sample {
            t,
            heave: z,
            payload: x,
            payload_velocity: xd,
            wire_force: f.spring[..=n].to_vec(),
            drum_torque: self.rig.drum_radius * f.drum_tension,
            seabed_force: f.seabed,
            slip_margin,
        }
    }

    /// Kinetic + strain + gravity/buoyancy potential energy [J], for a held drum and no heave
    /// (SPEC §3 is conservative when damping, friction and drag are off).
    pub fn mechanical_energy(&self, y: &[f64]) -> f64 {
        let (s, x, v, xd) = self.split(y);
        let rig = &self.rig;
        let n = rig.reeving.sheaves;
        let kinetic = 0.5 * rig.payload_mass * xd * xd
            + 0.5 * rig.sheave_mass_equiv * v[1..=n].iter().map(|u| u * u).sum::<f64>()
            + 0.5 * rig.drum_inertia / rig.drum_radius.powi(2) * v[0] * v[0];
        let strain: f64 = (0..=n)
            .map(|j| {
                let s_next = if j < n { s[j + 1] } else { 0.0 };
                let g = if rig.reeving.is_fall(j) { 1.0 } else { 0.0 };
                let d = rig.prestretch[j] + s[j] - s_next - g * x;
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
        kinetic + strain + wire_weight + rig.submerged_weight() * x
    }
}

impl OdeSystem for Plant {
    fn dim(&self) -> usize {
        2 * self.dof()
    }

    /// Equations of motion (SPEC §3): payload eq 1, sheaves `(I/r²) s̈ = T_l − T_r − F_f`,
    /// drum `(J/r²) s̈_0 = τ/r − T_0(at drum)` (eq 31).
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let m = self.dof();
        let (s, x, v, xd) = self.split(y);
        let (z, zd, _) = self.heave.at(t);
        let rig = &self.rig;
        let f = rig.forces(s, v, x, xd, z, zd);
        dy[..m].copy_from_slice(&y[m..]);
        let r = rig.drum_radius;
        dy[m] = match self.drive {
            DrumDrive::Held => 0.0,
            DrumDrive::Torque(tau) => (tau / r - f.drum_tension) / (rig.drum_inertia / (r * r)),
        };
        for j in 1..=rig.reeving.sheaves {
            dy[m + j] = if rig.sheaves_locked {
                0.0
            } else {
                (f.left[j] - f.right[j] - f.friction[j]) / rig.sheave_mass_equiv
            };
        }
        dy[2 * m - 1] = f.payload_accel;
    }
}
