//! Derived constants of one design (n sheaves), its static equilibrium, and the force
//! evaluation shared by the equations of motion and the recorder.

use super::compensator::{Compensator, Duty};
use super::{Lift, Reeving, drum, payload, sheave, wire};
use crate::params::Params;
use crate::{Error, Result};

/// Constants of the mechanical model of one design, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Rig {
    pub reeving: Reeving,
    /// Section lengths L_j [m].
    pub length: Vec<f64>,
    /// Section stiffness k_j [N/m] and damping c_j = τ_c k_j [N s/m].
    pub stiffness: Vec<f64>,
    pub damping: Vec<f64>,
    /// Half the apparent weight of each section, w_j/2 [N] (docs/model.md §2–4).
    pub half_weight: Vec<f64>,
    /// Pre-stretch δ_j0 [m] that makes `s = 0, x = 0` the static equilibrium.
    pub prestretch: Vec<f64>,
    /// Combined payload mass m_c [kg] and buoyancy B [N] (eq 1 fixed).
    pub payload_mass: f64,
    pub buoyancy: f64,
    /// ½ ρ C_d A_pl [kg/m].
    pub half_rho_cd_a: f64,
    pub seabed_x: f64,
    pub seabed_k: f64,
    pub seabed_c: f64,
    /// Sheave: tread radius r, equivalent tread mass I_sh/r², mass, and its pin friction.
    pub sheave_radius: f64,
    pub sheave_mass_equiv: f64,
    pub sheave_mass: f64,
    pub bearing: sheave::BearingFriction,
    pub sheaves_locked: bool,
    /// Drum radius and equivalent tread mass J/r².
    pub drum_radius: f64,
    pub drum_inertia: f64,
    pub gravity: f64,
    pub slip_ratio: f64,
    /// The lift line and the payload below the block (docs/model.md §13); `None`: the payload
    /// hangs from the block as in the paper, part of the combined mass.
    pub lift: Option<Lift>,
    /// The passive compensator carrying the crown (docs/model.md §15.1); `None`: the crown is
    /// fixed to the rig, as in the paper.
    pub compensator: Option<Compensator>,
}

/// The forces of one instant that are not per section or per sheave ([`Rig::forces`]).
#[derive(Debug, Clone, Copy)]
pub struct Forces {
    pub drum_tension: f64,
    pub seabed: f64,
    pub drag: f64,
    pub payload_accel: f64,
}

impl Rig {
    /// Build the model of `n` sheaves from validated parameters.
    pub fn new(p: &Params, n: u32) -> Result<Rig> {
        Params::check_sheaves("sheaves", n)?;
        let reeving = Reeving::new(n as usize);
        let g = p.environment.gravity_m_s2;
        let rho = p.environment.water_density_kg_m3;
        let w = &p.wire;
        let sections = reeving.sections();
        let length: Vec<f64> = (0..sections)
            .map(|j| {
                if reeving.is_fall(j) {
                    w.fall_length_m
                } else {
                    w.lead_length_m
                }
            })
            .collect();
        let stiffness: Vec<f64> = length
            .iter()
            .map(|l| wire::stiffness(w.modulus_pa, w.metallic_area_m2, *l))
            .collect();
        let damping = stiffness.iter().map(|k| w.damping_time_s * k).collect();
        let half_weight = (0..sections)
            .map(|j| {
                let fall = reeving.is_fall(j);
                let m = w.mass_per_length_kg_m * length[j];
                let v = w.metallic_area_m2 * length[j];
                0.5 * wire::apparent_weight(m, v, rho, g, fall && w.falls_submerged)
            })
            .collect();
        let n_f = reeving.falls() as f64;
        let fall_mass = w.mass_per_length_kg_m * w.fall_length_m;
        let fall_volume = w.metallic_area_m2 * w.fall_length_m;
        let submerged_wire = if w.falls_submerged {
            n_f * fall_volume / 2.0
        } else {
            0.0
        };
        let s = &p.sheave;
        let r = s.outer_diameter_m / 2.0;
        let lift = Lift::new(p)?;
        // With a lift line the block moves alone: the payload, its buoyancy, drag and seabed
        // are the line's (docs/model.md §13.1), and the hook's half element rides with it.
        let (payload_mass, payload_volume, payload_drag) = match &lift {
            None => (
                p.payload.mass_kg,
                p.payload.volume_m3,
                p.payload.drag_coefficient,
            ),
            Some(l) => (l.hook_mass(), 0.0, 0.0),
        };
        let mut rig = Rig {
            reeving,
            length,
            stiffness,
            damping,
            half_weight,
            prestretch: vec![0.0; sections],
            payload_mass: payload_mass
                + p.travelling_block.mass_kg
                + s.mass_kg * reeving.travelling_sheaves() as f64
                + 0.5 * n_f * fall_mass,
            buoyancy: rho * g * (payload_volume + submerged_wire),
            half_rho_cd_a: 0.5 * rho * payload_drag * p.payload.area_m2,
            seabed_x: p.seabed.position_m,
            seabed_k: if lift.is_some() {
                0.0
            } else {
                p.seabed.stiffness_n_m
            },
            seabed_c: p.seabed.damping_n_s_m,
            sheave_radius: r,
            sheave_mass_equiv: sheave::inertia(s.mass_kg, s.bore_diameter_m, s.outer_diameter_m)
                / (r * r),
            sheave_mass: s.mass_kg,
            bearing: sheave::BearingFriction::new(
                s.bearing_friction,
                s.bore_diameter_m / 2.0,
                r,
                s.friction_velocity_m_s,
            ),
            sheaves_locked: s.locked,
            drum_radius: p.drum.diameter_m / 2.0,
            drum_inertia: drum::inertia(&p.drum),
            gravity: g,
            slip_ratio: (p.slip.wire_sheave_friction * p.slip.wrap_angle_rad).exp(),
            lift,
            compensator: None,
        };
        if rig.suspended_load() <= 0.0 {
            return Err(Error::invalid(
                "payload.volume_m3",
                p.payload.volume_m3,
                format!(
                    "small enough for the payload to sink (buoyancy {:.0} N must stay below the weight {:.0} N)",
                    rig.buoyancy,
                    rig.payload_mass * g
                ),
            ));
        }
        let springs = rig.static_spring_forces()?;
        rig.prestretch = springs
            .iter()
            .zip(&rig.stiffness)
            .map(|(w, k)| w / k)
            .collect();
        let crown_mass = p.compensator.crown_mass_kg + s.mass_kg * reeving.crown_sheaves() as f64;
        rig.compensator = Compensator::new(p, crown_mass, rig.crown_duty(crown_mass))?;
        Ok(rig)
    }

    /// Quasi-static compliance of the hanging payload, `τ² = m_c / k_eff` [s²], with
    /// `1/k_eff = Σ_j 1/(n_f² k_j)`: a payload force F puts F/n_f in every section
    /// (frictionless sheaves), and the sections' stretch, shared by the n_f falls, lowers the
    /// block by `Σ (F/n_f)/k_j / n_f` with the drum held (docs/model.md §2–4).
    /// With a lift line the payload also stretches the line, `(M + A33 + μL/3) L / EA` by
    /// Rayleigh's share of the line's mass, and the falls carry the line and the payload too.
    pub fn payload_compliance_s2(&self) -> f64 {
        let nf = self.reeving.falls() as f64;
        let flexibility: f64 = self.stiffness.iter().map(|k| 1.0 / (nf * nf * k)).sum();
        match &self.lift {
            None => self.payload_mass * flexibility,
            Some(l) => {
                let end = l.payload.mass + l.payload.added_mass;
                let line = l.line.element_mass * l.nodes() as f64;
                let line_flexibility = l.nodes() as f64 / l.line.stiffness;
                (self.payload_mass + end + line) * flexibility
                    + (end + line / 3.0) * line_flexibility
            }
        }
    }

    /// What a compensator of `crown_mass` at the crown carries at rest and moves
    /// (docs/model.md §15.2): the falls' upper-end tensions (the lead and dead line reach the
    /// crown over sheaves that keep their lengths, so they pull it neither up nor down) and its
    /// own weight; the crown, the combined mass and, with a lift line, the payload with its
    /// added mass and a third of the line (Rayleigh) move on it.
    pub fn crown_duty(&self, crown_mass: f64) -> Duty {
        let falls = self.reeving.falls() as f64;
        let fall_tension = self.suspended_load() / falls;
        let load = (1..self.reeving.sheaves)
            .map(|j| top_of_section(fall_tension, self.half_weight[j]))
            .sum::<f64>()
            + crown_mass * self.gravity;
        let below = self.lift.as_ref().map_or(0.0, |l| {
            l.payload.mass + l.payload.added_mass + l.line.element_mass * l.nodes() as f64 / 3.0
        });
        Duty {
            load,
            moving_mass: crown_mass + self.payload_mass + below,
        }
    }

    /// Sum of the falls' upper-end tensions for their spring forces `spring[1..n]`: the wire's
    /// pull on a compensated crown [N].
    pub fn crown_pull(&self, spring: &[f64]) -> f64 {
        (1..self.reeving.sheaves)
            .map(|j| top_of_section(spring[j], self.half_weight[j]))
            .sum()
    }

    /// The combined mass's net downward load `m_c g − B` [N]: the paper's payload with the
    /// block, or the block alone with a lift line.
    pub fn submerged_weight(&self) -> f64 {
        self.payload_mass * self.gravity - self.buoyancy
    }

    /// What the lift line hangs on the block at rest [N] (0 without one).
    pub fn hanging(&self) -> f64 {
        self.lift.as_ref().map_or(0.0, Lift::static_hanging)
    }

    /// Everything the falls carry at rest: the combined mass and the line with the payload [N].
    pub fn suspended_load(&self) -> f64 {
        self.submerged_weight() + self.hanging()
    }

    /// The payload's own net load in water [N], the scale of a seabed push.
    pub fn payload_weight(&self) -> f64 {
        match &self.lift {
            None => self.submerged_weight(),
            Some(l) => l.payload.submerged_weight(1.0),
        }
    }

    /// Frictionless static equilibrium at `x = 0` (paper §3.1, generalized): every fall carries
    /// `W = (m_c g − B)/n_f`; crown sheaves equalize upper-end tensions, so lead and dead line
    /// carry `W + (w_fall − w_lead)/2`.
    pub fn static_spring_forces(&self) -> Result<Vec<f64>> {
        let fall = self.suspended_load() / self.reeving.falls() as f64;
        if fall <= 0.0 {
            return Err(Error::invalid(
                "payload.volume_m3",
                "(floats)",
                format!(
                    "a payload that sinks (raise payload.mass_kg or lower payload.volume_m3): \
                     m_c g = {:.0} N must exceed the buoyancy {:.0} N",
                    self.payload_mass * self.gravity,
                    self.buoyancy
                ),
            ));
        }
        let n = self.reeving.sheaves;
        Ok((0..=n)
            .map(|j| {
                if self.reeving.is_fall(j) {
                    fall
                } else {
                    let inner = if j == 0 { 1 } else { n - 1 };
                    fall + self.half_weight[inner] - self.half_weight[j]
                }
            })
            .collect())
    }

    /// Static upper-end tension of every section (`W_j + w_j/2`, docs/model.md §9.2): the reference
    /// of the slack criterion.
    pub fn static_tensions(&self) -> Result<Vec<f64>> {
        Ok(self
            .static_spring_forces()?
            .into_iter()
            .enumerate()
            .map(|(j, w)| self.upper_tension(j, w))
            .collect())
    }

    /// Tension of section j at its upper end (`W + w/2`) and lower end (`max(0, W − w/2)`).
    pub fn upper_tension(&self, j: usize, spring: f64) -> f64 {
        top_of_section(spring, self.half_weight[j])
    }
    pub fn lower_tension(&self, j: usize, spring: f64) -> f64 {
        (spring - self.half_weight[j]).max(0.0)
    }

    /// Tensions at sheave `j` (1..=n) from its drum-side and its anchor-side section, given the
    /// sections' spring forces: at a crown sheave the tensions of the sections' upper ends, at
    /// a travelling one the spring forces (docs/model.md §2–4). Inlined: it runs once per
    /// sheave inside [`Rig::forces`], and as a call it would cost about as much as its work.
    #[inline(always)]
    pub fn sheave_tensions(&self, j: usize, spring: &[f64]) -> (f64, f64) {
        self.sheave_tensions_with(j, spring, &self.half_weight[..spring.len()])
    }

    /// [`Rig::sheave_tensions`] with the half-weights sliced to the sections once by the
    /// caller: [`Rig::forces`] checked `j` against them at every sheave otherwise.
    #[inline(always)]
    fn sheave_tensions_with(&self, j: usize, spring: &[f64], half_weight: &[f64]) -> (f64, f64) {
        if self.reeving.is_crown(j) {
            (
                top_of_section(spring[j - 1], half_weight[j - 1]),
                top_of_section(spring[j], half_weight[j]),
            )
        } else {
            (spring[j - 1], spring[j])
        }
    }

    /// All forces for wire-transport positions `s[0..=n]` (drum first), their rates, payload
    /// `(x, ẋ)` and heave `(z, ż)` (docs/model.md §2–4: elongation, one-sided wire, eq 1, sheave loads).
    /// Writes the spring force `W_j` of every section into `spring[0..=n]` and the net force at
    /// the tread of every sheave (drum-side minus anchor-side tension minus bearing friction,
    /// [`Rig::sheave_tensions`]) into `net[1..=n]`. The caller owns that storage, so a
    /// right-hand side copies nothing.
    /// `hanging` is what the lift line pulls the block down with (0 without one).
    #[allow(clippy::too_many_arguments)]
    pub fn forces(
        &self,
        (s, v): (&[f64], &[f64]),
        (x, xd): (f64, f64),
        (z, zd): (f64, f64),
        hanging: f64,
        spring: &mut [f64],
        net: &mut [f64],
    ) -> Forces {
        let n = self.reeving.sheaves;
        let (s, v) = (&s[..=n], &v[..=n]);
        let (spring, net) = (&mut spring[..=n], &mut net[..=n]);
        let (prestretch, k, c) = (
            &self.prestretch[..=n],
            &self.stiffness[..=n],
            &self.damping[..=n],
        );
        // The lead line (0) runs from the drum to the first sheave, the falls (1..n,
        // [`Reeving::is_fall`]) from sheave to sheave with the block's motion relative to the
        // crown, and the dead line (n) to its anchor.
        spring[0] = wire::spring_force(prestretch[0] + s[0] - s[1], v[0] - v[1], k[0], c[0]);
        let mut pull = 0.0;
        for j in 1..n {
            let delta = prestretch[j] + s[j] - s[j + 1] + (z - x);
            let rate = v[j] - v[j + 1] + (zd - xd);
            spring[j] = wire::spring_force(delta, rate, k[j], c[j]);
            pull += spring[j];
        }
        spring[n] = wire::spring_force(prestretch[n] + s[n], v[n], k[n], c[n]);
        let drag = payload::drag(xd, self.half_rho_cd_a);
        let seabed = payload::seabed_force(x, xd, self.seabed_x, self.seabed_k, self.seabed_c);
        let payload_accel =
            (pull + self.buoyancy - self.payload_mass * self.gravity - drag + seabed - hanging)
                / self.payload_mass;
        let m_sh_g = self.sheave_mass * self.gravity;
        let half_weight = &self.half_weight[..=n];
        for j in 1..=n {
            let (l, r) = self.sheave_tensions_with(j, spring, half_weight);
            let normal = if self.reeving.is_crown(j) {
                l + r + m_sh_g
            } else {
                l + r - m_sh_g - self.sheave_mass * payload_accel
            };
            let friction = self.bearing.force(v[j], normal);
            net[j] = l - r - friction;
        }
        Forces {
            drum_tension: self.lower_tension(0, spring[0]),
            seabed,
            drag,
            payload_accel,
        }
    }
}

/// A section's tension at its upper end, its spring force plus half its apparent weight
/// (docs/model.md §2–4): one formula for [`Rig::upper_tension`] and the crown sheaves' loads in
/// [`Rig::forces`].
#[inline(always)]
fn top_of_section(spring: f64, half_weight: f64) -> f64 {
    spring + half_weight
}
