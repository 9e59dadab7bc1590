//! The payload at depth (docs/model.md §13): the lift line's nodes below the hook and the
//! payload at its end, in the water column and the splash zone. Positions are displacements
//! from the static rest state, as the rig's are; elevations (metres above the mean water level)
//! are the rest elevation plus the displacement.

use super::hydro::{self, PayloadHydro, Sea, Water};
use super::line::{Line, submerged_share};
use super::payload::seabed_force;
use crate::params::Params;
use crate::{Error, Result};

/// Sweeps of the static solution: the tensions set the elevations and the elevations the wet
/// weights; a handful settles them to rounding (the stretch is a small share of the length).
const STATIC_SWEEPS: usize = 8;

/// The line and the payload below the hook, with their static rest state.
#[derive(Debug, Clone, PartialEq)]
pub struct Lift {
    pub line: Line,
    pub payload: PayloadHydro,
    /// Rest elevation of every node, the hook (0) to the payload's top (K) [m].
    pub rest: Vec<f64>,
    /// Static stretch and tension of every element, 1..=K at index `i − 1` [m, N].
    pub prestretch: Vec<f64>,
    pub static_tension: Vec<f64>,
    /// Weight of the hook's half element, carried by the block with it [N].
    pub hook_weight: f64,
    /// Seabed elevation `−d` and its spring and damper (docs/model.md §3).
    pub seabed_z: f64,
    pub seabed_k: f64,
    pub seabed_c: f64,
    pub gravity: f64,
}

/// Forces of the lift at one instant besides the node accelerations.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LiftForces {
    /// What the line hangs on the block: the top element's tension and the hook's half
    /// element [N].
    pub hanging: f64,
    /// Tension of the top element (at the hook) and of the bottom one (at the payload) [N].
    pub top_tension: f64,
    pub bottom_tension: f64,
    pub seabed: f64,
    /// Submerged share of the payload and the surface elevation above it.
    pub submerged: f64,
    pub eta: f64,
    /// Whether an element is slack.
    pub slack: bool,
}

impl Lift {
    /// The lift `p` configures with `line.length_m > 0`, at rest in still water below a hook
    /// at `environment.hook_height_m`; `None` for the paper's rigid attachment. Refuses a
    /// payload that would rest below the seabed or float.
    pub fn new(p: &Params) -> Result<Option<Lift>> {
        let Some(line) = Line::new(p) else {
            return Ok(None);
        };
        let payload = PayloadHydro::new(p);
        let k = line.elements;
        let (ell, hook_z) = (line.element_length, p.environment.hook_height_m);
        // Half elements at the ends: the hook's hangs below it, the payload's above its top.
        let span = |i: usize| if i == 0 || i == k { 0.5 * ell } else { ell };
        let centre = |i: usize, z: f64| match i {
            0 => z - 0.25 * ell,
            i if i == k => z + 0.25 * ell,
            _ => z,
        };
        let share = |i: usize| if i == 0 || i == k { 0.5 } else { 1.0 };
        let mut rest = vec![hook_z; k + 1];
        let mut tension = vec![0.0; k];
        for _ in 0..STATIC_SWEEPS {
            let wet = |i: usize| submerged_share(centre(i, rest[i]), span(i), 0.0);
            let immersed = payload.immersion(rest[k], 0.0, &Water::default()).submerged;
            tension[k - 1] = payload.submerged_weight(immersed) + line.node_weight(0.5, wet(k));
            for i in (1..k).rev() {
                tension[i - 1] = tension[i] + line.node_weight(share(i), wet(i));
            }
            for i in 1..=k {
                rest[i] = rest[i - 1] - ell - tension[i - 1] / line.stiffness;
            }
        }
        if tension[k - 1] <= 0.0 {
            return Err(Error::invalid(
                "payload.volume_m3",
                p.payload.volume_m3,
                format!(
                    "a payload that hangs in the line: its buoyancy {:.0} N must stay below its weight {:.0} N",
                    payload.rho * payload.g * payload.volume,
                    payload.mass * payload.g
                ),
            ));
        }
        let seabed_z = -p.environment.water_depth_m;
        let bottom = rest[k] - payload.height;
        if bottom < seabed_z {
            let stretched = hook_z - rest[k];
            return Err(Error::invalid(
                "line.length_m",
                p.line.length_m,
                format!(
                    "a payload that hangs above the seabed: at rest its bottom would lie {:.1} m \
                     below it (environment.water_depth_m = {}, hook {} m up, the line stretches \
                     to {stretched:.1} m): at most {:.1} m",
                    seabed_z - bottom,
                    p.environment.water_depth_m,
                    hook_z,
                    p.line.length_m - (seabed_z - bottom) * p.line.length_m / stretched
                ),
            ));
        }
        let hook_share = submerged_share(centre(0, hook_z), span(0), 0.0);
        Ok(Some(Lift {
            prestretch: tension.iter().map(|t| t / line.stiffness).collect(),
            hook_weight: line.node_weight(0.5, hook_share),
            static_tension: tension,
            rest,
            line,
            payload,
            seabed_z,
            seabed_k: p.seabed.stiffness_n_m,
            seabed_c: p.seabed.damping_n_s_m,
            gravity: p.environment.gravity_m_s2,
        }))
    }

    /// Nodes below the hook (the payload's included).
    pub fn nodes(&self) -> usize {
        self.line.elements
    }

    /// What the line hangs on the hook at rest: the top tension and the hook's half element.
    pub fn static_hanging(&self) -> f64 {
        self.static_tension[0] + self.hook_weight
    }

    /// Mass the block carries besides its own: the hook's half element [kg].
    pub fn hook_mass(&self) -> f64 {
        0.5 * self.line.element_mass
    }

    /// The line's and the payload's equations (docs/model.md §13.1–13.2) for the hook at
    /// displacement `(x, ẋ)` and the nodes at `(u, u̇)` (1..=K at index `i − 1`): their
    /// accelerations into `accel`, the rest returned. `t` and `sea` give the water's motion
    /// (none in still water).
    #[inline]
    pub fn evaluate(
        &self,
        t: f64,
        (x, xd): (f64, f64),
        (u, ud): (&[f64], &[f64]),
        sea: Option<Sea>,
        accel: &mut [f64],
    ) -> LiftForces {
        let (line, k) = (&self.line, self.line.elements);
        let ell = line.element_length;
        let eta = sea.map_or(0.0, |s| s.eta);
        let payload_top = self.rest[k] + u[k - 1];
        let water = match &sea {
            None => Water::default(),
            // In air, above the surface: no water force reads the water's motion.
            Some(s) if payload_top - self.payload.height >= s.eta => Water {
                eta: s.eta,
                eta_rate: s.eta_rate,
                ..Water::default()
            },
            Some(s) => {
                let centre = payload_top - 0.5 * self.payload.height;
                hydro::water_at(t, centre, s, self.gravity)
            }
        };
        let tension = |i: usize| {
            // Element i (1..=K) between node i − 1 (the hook for i = 1) and node i.
            let (above, above_rate) = if i == 1 {
                (x, xd)
            } else {
                (u[i - 2], ud[i - 2])
            };
            let stretch = self.prestretch[i - 1] + above - u[i - 1];
            line.tension(stretch, above_rate - ud[i - 1])
        };
        let mut slack = false;
        let mut upper = tension(1);
        let top_tension = upper;
        for i in 1..k {
            let lower = tension(i + 1);
            slack |= upper == 0.0;
            let z = self.rest[i] + u[i - 1];
            let wet = submerged_share(z, ell, eta);
            let force =
                upper - lower - line.node_weight(1.0, wet) - line.node_drag(1.0, wet, ud[i - 1]);
            accel[i - 1] = force / line.element_mass;
            upper = lower;
        }
        slack |= upper == 0.0;
        // The payload's node: its half element above its top, the payload below.
        let v = ud[k - 1];
        let wet = submerged_share(payload_top + 0.25 * ell, 0.5 * ell, eta);
        let immersion = self.payload.immersion(payload_top, v, &water);
        let bottom = payload_top - self.payload.height;
        let seabed = seabed_force(bottom, v, self.seabed_z, self.seabed_k, self.seabed_c);
        let force = upper - line.node_weight(0.5, wet) - line.node_drag(0.5, wet, v)
            + self
                .payload
                .force(&immersion, water.eta - bottom, v, &water)
            + seabed;
        accel[k - 1] = force / (self.payload.inertia(&immersion) + 0.5 * line.element_mass);
        LiftForces {
            hanging: top_tension + self.hook_weight,
            top_tension,
            bottom_tension: upper,
            seabed,
            submerged: immersion.submerged,
            eta,
            slack,
        }
    }

    /// The period of the line's fundamental axial mode with the hook held, from its own
    /// equations (docs/model.md §13.1): the tridiagonal `A = ∂ü/∂u` at rest by central
    /// differences and its smallest eigenvalue by inverse iteration.
    pub fn lumped_period(&self) -> f64 {
        let k = self.nodes();
        let rates = vec![0.0; k];
        let accel = |u: &[f64]| {
            let mut a = vec![0.0; k];
            self.evaluate(0.0, (0.0, 0.0), (u, &rates), None, &mut a);
            a
        };
        // Column j of −A has entries in rows j − 1, j, j + 1 only (a chain).
        let (mut sub, mut diag, mut sup) = (vec![0.0; k], vec![0.0; k], vec![0.0; k]);
        let h = 1e-4;
        for j in 0..k {
            let (mut up, mut down) = (vec![0.0; k], vec![0.0; k]);
            up[j] = h;
            down[j] = -h;
            let (a, b) = (accel(&up), accel(&down));
            let d = |i: usize| -(a[i] - b[i]) / (2.0 * h);
            diag[j] = d(j);
            if j > 0 {
                sup[j - 1] = d(j - 1);
            }
            if j + 1 < k {
                sub[j + 1] = d(j + 1);
            }
        }
        let mut v = vec![1.0; k];
        let mut lambda = 0.0;
        for _ in 0..200 {
            let w = thomas(&sub, &diag, &sup, &v);
            let norm = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            let next: Vec<f64> = w.iter().map(|x| x / norm).collect();
            lambda = (0..k)
                .map(|i| {
                    let left = if i > 0 { sub[i] * next[i - 1] } else { 0.0 };
                    let right = if i + 1 < k { sup[i] * next[i + 1] } else { 0.0 };
                    next[i] * (left + diag[i] * next[i] + right)
                })
                .sum();
            v = next;
        }
        2.0 * std::f64::consts::PI / lambda.sqrt()
    }

    /// Kinetic, strain and potential energy of the line and the payload [J] for the hook at
    /// `x` and the nodes at `(u, u̇)`, fully submerged nodes and payload in still water: with
    /// damping and drag off they exchange it with the rig and lose none (docs/model.md §13.1).
    pub fn energy(&self, x: f64, (u, ud): (&[f64], &[f64])) -> f64 {
        let (line, k) = (&self.line, self.line.elements);
        let payload_mass = self.payload.mass + self.payload.added_mass;
        let kinetic: f64 = (0..k)
            .map(|i| {
                let m = if i + 1 == k {
                    payload_mass + 0.5 * line.element_mass
                } else {
                    line.element_mass
                };
                0.5 * m * ud[i] * ud[i]
            })
            .sum();
        let strain: f64 = (1..=k)
            .map(|i| {
                let above = if i == 1 { x } else { u[i - 2] };
                let d = self.prestretch[i - 1] + above - u[i - 1];
                if d > 0.0 {
                    0.5 * line.stiffness * d * d
                } else {
                    0.0
                }
            })
            .sum();
        let potential: f64 = (1..=k)
            .map(|i| {
                let weight = if i == k {
                    self.payload.submerged_weight(1.0) + line.node_weight(0.5, 1.0)
                } else {
                    line.node_weight(1.0, 1.0)
                };
                weight * u[i - 1]
            })
            .sum();
        kinetic + strain + potential
    }
}

/// `x` with `T x = b` for the tridiagonal `T` (`sub[i]` left of, `sup[i]` right of the
/// diagonal in row `i`), by the Thomas algorithm (no pivoting: the chain's matrix is
/// diagonally dominant).
fn thomas(sub: &[f64], diag: &[f64], sup: &[f64], b: &[f64]) -> Vec<f64> {
    let k = diag.len();
    let (mut c, mut d) = (vec![0.0; k], vec![0.0; k]);
    for i in 0..k {
        let (lower, prev_c, prev_d) = match i {
            0 => (0.0, 0.0, 0.0),
            _ => (sub[i], c[i - 1], d[i - 1]),
        };
        let m = diag[i] - lower * prev_c;
        c[i] = sup[i] / m;
        d[i] = (b[i] - lower * prev_d) / m;
    }
    for i in (0..k.saturating_sub(1)).rev() {
        d[i] -= c[i] * d[i + 1];
    }
    d
}
