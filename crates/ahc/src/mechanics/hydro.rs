//! The payload in the water column and the splash zone (docs/model.md §13.2): buoyancy and added
//! mass of its submerged part, drag relative to the water, Froude–Krylov and added-mass inertia
//! from the water's acceleration, the force of a changing added mass, and slamming as it enters.
//! The time-domain formulation of DNV-RP-N103 §3–4, in our words.

use crate::params;

/// Water motion at the payload (linear wave theory; still water: all zero).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Water {
    /// Surface elevation `η` and its rate above the payload [m, m/s].
    pub eta: f64,
    pub eta_rate: f64,
    /// Vertical particle velocity `w` and acceleration `ẇ` at the payload's centre [m/s, m/s²].
    pub w: f64,
    pub w_rate: f64,
}

/// `ln 1e-6`: components decayed below a millionth at the payload's depth are left out.
const DECAY_EXPONENT_FLOOR: f64 = -13.8;

/// A sea above the payload: its surface elevation now and its harmonics.
#[derive(Debug, Clone, Copy)]
pub struct Sea<'a> {
    /// Surface elevation `η` and its rate [m, m/s].
    pub eta: f64,
    pub eta_rate: f64,
    /// The harmonics, by increasing frequency.
    pub amplitude: &'a [f64],
    pub omega: &'a [f64],
    pub phase: &'a [f64],
    /// The water's motion near the payload's rest depth, as a series ([`expansion`]).
    pub expansion: Option<Expansion>,
}

/// `w` and `ẇ` near elevation `z0` as second-order series in `δ = z − z0`: `[value, ∂/∂z,
/// ∂²/∂z²]` of each. With `k δ` small the third-order term `(kδ)³/6` of each component is
/// negligible, and the series costs no sum over the components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Expansion {
    pub z0: f64,
    pub w: [f64; 3],
    pub w_rate: [f64; 3],
}

/// Distance from the expansion's depth within which [`water_at`] uses it [m].
pub const EXPANSION_REACH_M: f64 = 1.0;

/// The water motion of a sea `η = Σ a_k cos(ω_k t + φ_k)` (deep-water linear theory,
/// docs/model.md §13.2) above and at elevation `z` (positive up, 0 the mean water level): the
/// surface `η`, `η̇` (given), and the vertical particle velocity and acceleration
/// `w = −Σ a_k ω_k e^{k_k z} sin θ_k`, `ẇ = −Σ a_k ω_k² e^{k_k z} cos θ_k`, `k = ω²/g`, with `z`
/// taken at most 0 (no stretching above the mean level). From the first component whose decay
/// `e^{kz}` is below 1e-6 on, the faster ones decay more and are left out: what they would add
/// is below a millionth of their surface motion, and a payload deep down costs no sines.
pub fn water_at(t: f64, z: f64, sea: &Sea, g: f64) -> Water {
    let depth = z.min(0.0);
    let mut water = Water {
        eta: sea.eta,
        eta_rate: sea.eta_rate,
        ..Water::default()
    };
    if let Some(e) = sea.expansion
        && (depth - e.z0).abs() <= EXPANSION_REACH_M
        && e.z0 <= 0.0
    {
        let d = depth - e.z0;
        let series = |c: [f64; 3]| c[0] + d * (c[1] + 0.5 * d * c[2]);
        water.w = series(e.w);
        water.w_rate = series(e.w_rate);
        return water;
    }
    for k in 0..sea.amplitude.len() {
        let w = sea.omega[k];
        let decay_exponent = w * w / g * depth;
        if decay_exponent <= DECAY_EXPONENT_FLOOR {
            break;
        }
        let a = sea.amplitude[k] * decay_exponent.exp();
        let (sin, cos) = (w * t + sea.phase[k]).sin_cos();
        water.w -= a * w * sin;
        water.w_rate -= a * w * w * cos;
    }
    water
}

/// Constants of the payload's hydrodynamics, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PayloadHydro {
    pub mass: f64,
    pub volume: f64,
    pub height: f64,
    /// `A33 = C_A ρ V` when fully submerged [kg].
    pub added_mass: f64,
    /// `½ ρ C_D A_p` [kg/m] and `½ ρ C_s A_p` [kg/m].
    pub half_rho_cd_a: f64,
    pub half_rho_cs_a: f64,
    /// Depth of the bottom below the surface over which slamming acts [m].
    pub slamming_depth: f64,
    pub rho: f64,
    pub g: f64,
}

/// The payload's state in the water at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Immersion {
    /// Submerged share `s` of the payload's height, in `[0, 1]`.
    pub submerged: f64,
    /// Its rate `ṡ` [1/s] (0 when fully in or out).
    pub submerged_rate: f64,
}

impl PayloadHydro {
    pub fn new(p: &params::Params) -> PayloadHydro {
        let (rho, g) = (
            p.environment.water_density_kg_m3,
            p.environment.gravity_m_s2,
        );
        let pl = &p.payload;
        PayloadHydro {
            mass: pl.mass_kg,
            volume: pl.volume_m3,
            height: pl.height_m,
            added_mass: pl.added_mass_coefficient * rho * pl.volume_m3,
            half_rho_cd_a: 0.5 * rho * pl.drag_coefficient * pl.area_m2,
            half_rho_cs_a: 0.5 * rho * pl.slamming_coefficient * pl.area_m2,
            slamming_depth: pl.slamming_depth_m,
            rho,
            g,
        }
    }

    /// How much of a payload whose top is at `z_top` (moving at `v`) is under the surface:
    /// `s = clamp((η − z_bottom)/H, 0, 1)`, `ṡ = (η̇ − v)/H` while it crosses.
    #[inline]
    pub fn immersion(&self, z_top: f64, v: f64, water: &Water) -> Immersion {
        let raw = (water.eta - (z_top - self.height)) / self.height;
        let crossing = raw > 0.0 && raw < 1.0;
        Immersion {
            submerged: raw.clamp(0.0, 1.0),
            submerged_rate: if crossing {
                (water.eta_rate - v) / self.height
            } else {
                0.0
            },
        }
    }

    /// Mass the payload's node accelerates, `M + A33 s` [kg].
    #[inline]
    pub fn inertia(&self, immersion: &Immersion) -> f64 {
        self.mass + self.added_mass * immersion.submerged
    }

    /// Every force on the payload but the line's and the seabed's, for a payload whose bottom is
    /// `bottom_depth` below the surface (negative above it) moving at `v` [N]:
    ///
    /// `−M g + ρ g V s + (ρ V + A33) s ẇ − ½ ρ C_D A |v − w| (v − w) s − A33 ṡ (v − w) + F_slam`
    ///
    /// with `F_slam = ½ ρ C_s A (v − w)²` upward while the bottom is within the slamming depth
    /// of the surface and moves down relative to the water.
    #[inline]
    pub fn force(&self, immersion: &Immersion, bottom_depth: f64, v: f64, water: &Water) -> f64 {
        let s = immersion.submerged;
        let relative = v - water.w;
        let weight = self.mass * self.g;
        let buoyancy = self.rho * self.g * self.volume * s;
        let inertia = (self.rho * self.volume + self.added_mass) * s * water.w_rate;
        let drag = self.half_rho_cd_a * relative.abs() * relative * s;
        let added_mass_change = self.added_mass * immersion.submerged_rate * relative;
        -weight + buoyancy + inertia - drag - added_mass_change
            + self.slamming(bottom_depth, relative)
    }

    /// `½ ρ C_s A (v − w)²` upward while the bottom is between the surface and the slamming
    /// depth below it and moves down relative to the water; 0 otherwise [N].
    #[inline]
    pub fn slamming(&self, bottom_depth: f64, relative: f64) -> f64 {
        if relative < 0.0 && bottom_depth > 0.0 && bottom_depth < self.slamming_depth {
            self.half_rho_cs_a * relative * relative
        } else {
            0.0
        }
    }

    /// The payload's net load on the line at rest in still water with `s` submerged,
    /// `M g − ρ g V s` [N].
    pub fn submerged_weight(&self, submerged: f64) -> f64 {
        self.mass * self.g - self.rho * self.g * self.volume * submerged
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn payload() -> PayloadHydro {
        let mut p = params::Params::default();
        p.payload.mass_kg = 100e3;
        p.payload.volume_m3 = 50.0;
        p.payload.height_m = 4.0;
        p.payload.area_m2 = 16.0;
        p.payload.added_mass_coefficient = 1.0;
        p.payload.slamming_coefficient = 5.0;
        p.payload.slamming_depth_m = 0.5;
        PayloadHydro::new(&p)
    }

    /// Source: Archimedes. In still water at rest the force is `−M g + ρ g V s`, with `s` the
    /// submerged share of the height; the added mass `C_A ρ V` acts in proportion to `s`.
    #[test]
    fn buoyancy_and_added_mass_follow_the_submerged_share() {
        let h = payload();
        let still = Water::default();
        for (top, s) in [(5.0, 0.0), (3.0, 0.25), (2.0, 0.5), (-1.0, 1.0)] {
            let im = h.immersion(top, 0.0, &still);
            assert!((im.submerged - s).abs() < 1e-15, "{top}");
            let f = h.force(&im, 4.0 - top, 0.0, &still);
            let expected = -h.mass * h.g + h.rho * h.g * h.volume * s;
            assert!(
                (f - expected).abs() < 1e-9 * h.mass * h.g,
                "{top}: {f} vs {expected}"
            );
            assert!((h.inertia(&im) - (h.mass + h.added_mass * s)).abs() < 1e-9);
        }
    }

    /// Source: the definition of the slamming force (DNV-RP-N103 §3.2). A flat-bottomed payload
    /// entering calm water at a constant 1 m/s takes the impulse `∫ ½ ρ C_s A v² dt` over the
    /// time its bottom needs to cross the slamming depth, `½ ρ C_s A v² · d_s / v` (within 0.1 %
    /// by midpoint summation); rising, or with the bottom out of the zone, there is none.
    #[test]
    fn slamming_impulse_of_a_constant_speed_entry() {
        let h = payload();
        let v = -1.0;
        let dt = 1e-5;
        let impulse: f64 = (0..200_000)
            .map(|k| {
                let depth = -0.5 + (k as f64 + 0.5) * dt * (-v);
                h.slamming(depth, v) * dt
            })
            .sum();
        let expected = h.half_rho_cs_a * v * v * h.slamming_depth / v.abs();
        assert!(
            (impulse / expected - 1.0).abs() < 1e-3,
            "{impulse} vs {expected}"
        );
        assert_eq!(h.slamming(0.2, 1.0), 0.0);
        assert_eq!(h.slamming(1.0, -1.0), 0.0);
        assert_eq!(h.slamming(-0.1, -1.0), 0.0);
    }

    /// Source: linear wave theory. At the surface `w = η̇` and `ẇ = η̈`; one wavelength down
    /// both are `e^{−2π}` of that; above the mean level the surface values hold.
    #[test]
    fn water_motion_decays_with_depth() {
        let (a, w, phase): ([f64; 1], [f64; 1], [f64; 1]) = ([0.8], [0.9], [0.3]);
        let g = 9.81;
        let t = 2.0;
        let theta = w[0] * t + phase[0];
        let c = &Sea {
            eta: a[0] * theta.cos(),
            eta_rate: -a[0] * w[0] * theta.sin(),
            expansion: None,
            amplitude: &a,
            omega: &w,
            phase: &phase,
        };
        let top = water_at(t, 0.0, c, g);
        assert!((top.w - top.eta_rate).abs() < 1e-15);
        assert!((top.w_rate + a[0] * w[0] * w[0] * theta.cos()).abs() < 1e-15);
        let wavelength = 2.0 * std::f64::consts::PI * g / (w[0] * w[0]);
        let deep = water_at(t, -wavelength, c, g);
        let decay = (-2.0 * std::f64::consts::PI).exp();
        assert!((deep.w / top.w - decay).abs() < 1e-12 && (deep.eta - top.eta).abs() < 1e-15);
        assert_eq!(water_at(t, 3.0, c, g), top);
        // The series about 50 m down matches the sum within its third-order term `(k δ)³/6`
        // (1.2e-5 here) half a metre away.
        let z0 = -50.0;
        let (k, decay) = (w[0] * w[0] / g, (w[0] * w[0] / g * z0).exp());
        let (w0, wr0) = (
            -a[0] * w[0] * decay * theta.sin(),
            -a[0] * w[0] * w[0] * decay * theta.cos(),
        );
        let near = Sea {
            expansion: Some(Expansion {
                z0,
                w: [w0, k * w0, k * k * w0],
                w_rate: [wr0, k * wr0, k * k * wr0],
            }),
            ..*c
        };
        for d in [-0.5, 0.0, 0.3, 0.5] {
            let (series, sum) = (water_at(t, z0 + d, &near, g), water_at(t, z0 + d, c, g));
            let bound = 1.1 * (k * d).abs().powi(3) / 6.0 + 1e-12;
            assert!((series.w - sum.w).abs() <= bound * sum.w.abs(), "{d}");
            assert!(
                (series.w_rate - sum.w_rate).abs() <= bound * sum.w_rate.abs(),
                "{d}"
            );
        }
    }

    /// The changing added mass resists entry: entering at 1 m/s (ṡ > 0), the term
    /// `−A33 ṡ (v − w)` pushes up by `A33 v²/H`.
    #[test]
    fn a_growing_added_mass_pushes_back_on_entry() {
        let h = payload();
        let still = Water::default();
        let im = h.immersion(2.0, -1.0, &still);
        assert!((im.submerged_rate - 0.25).abs() < 1e-15);
        let with = h.force(&im, 2.0, -1.0, &still);
        let without = h.force(
            &Immersion {
                submerged_rate: 0.0,
                ..im
            },
            2.0,
            -1.0,
            &still,
        );
        assert!((with - without - h.added_mass * 1.0 / 4.0).abs() < 1e-6);
    }
}
