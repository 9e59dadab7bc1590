//! The lift line between the hook (travelling block) and the payload (docs/model.md §13.1): `K`
//! lumped-mass axial elements that carry no compression, their nodes weighed in air above the
//! water line and wet below it, with tangential skin-friction drag in the water.

use super::wire;
use crate::params;

/// Constants of one lift line, SI. Node 0 is the hook, node `K` the payload's attachment;
/// element `i` (1..=K) joins nodes `i − 1` and `i`.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    pub elements: usize,
    /// Unstretched length `L` [m] and element length `ℓ = L / K`.
    pub length: f64,
    pub element_length: f64,
    /// Element stiffness `EA/ℓ` [N/m] and damping `τ_a EA/ℓ` [N s/m].
    pub stiffness: f64,
    pub damping: f64,
    /// Mass of one element `μ ℓ` [kg]: each inner node carries it, the end nodes half.
    pub element_mass: f64,
    /// Weight of one element in air `μ ℓ g` and its buoyancy `ρ A_w ℓ g` when under water [N].
    pub element_weight: f64,
    pub element_buoyancy: f64,
    /// Tangential drag of one element's length, `½ ρ C_t π d ℓ` [kg/m].
    pub half_rho_ct_area: f64,
}

impl Line {
    /// The line `p` configures, `None` for the paper's rigid attachment (`line.length_m = 0`).
    pub fn new(p: &params::Params) -> Option<Line> {
        let l = &p.line;
        if l.length_m <= 0.0 {
            return None;
        }
        let elements = element_count(l.length_m, l.elements, l.max_element_length_m);
        let ell = l.length_m / elements as f64;
        let (rho, g) = (
            p.environment.water_density_kg_m3,
            p.environment.gravity_m_s2,
        );
        let stiffness = wire::stiffness(l.axial_stiffness_n, 1.0, ell);
        let area = std::f64::consts::PI * l.diameter_m * l.diameter_m / 4.0;
        Some(Line {
            elements,
            length: l.length_m,
            element_length: ell,
            stiffness,
            damping: l.damping_time_s * stiffness,
            element_mass: l.mass_per_length_kg_m * ell,
            element_weight: l.mass_per_length_kg_m * ell * g,
            element_buoyancy: rho * area * ell * g,
            half_rho_ct_area: 0.5
                * rho
                * l.tangential_drag_coefficient
                * std::f64::consts::PI
                * l.diameter_m
                * ell,
        })
    }

    /// Tension of element `i` from its stretch beyond the unstretched length, `δ`, and its
    /// rate: `max(0, k δ + c δ̇)` while stretched, 0 slack — a rope carries no compression.
    #[inline]
    pub fn tension(&self, stretch: f64, stretch_rate: f64) -> f64 {
        wire::spring_force(stretch, stretch_rate, self.stiffness, self.damping)
    }

    /// Weight of the line's length around a node, `share` elements of it (1 for an inner node,
    /// ½ for an end), with `submerged` of it under water [N]: `(μ g − ρ A_w g s) ℓ`.
    #[inline]
    pub fn node_weight(&self, share: f64, submerged: f64) -> f64 {
        share * (self.element_weight - self.element_buoyancy * submerged)
    }

    /// Tangential drag of the line's length around a node moving at `v` [m/s] relative to the
    /// water, `share` elements of it with `submerged` of it in water: `½ ρ C_t π d ℓ |v| v`
    /// (skin friction along the rope; none in air).
    #[inline]
    pub fn node_drag(&self, share: f64, submerged: f64, v: f64) -> f64 {
        share * submerged * self.half_rho_ct_area * v.abs() * v
    }
}

/// Fundamental axial period of a line of `length_m`, mass `mu` per metre and stiffness `ea`,
/// held at the top with `m_eff` at its end (docs/model.md §13.1): `2π/ω` for the root `βL` in
/// `(0, π/2)` of `(βL) tan(βL) = μL / m_eff`, `β = ω √(μ/EA)`, by bisection.
pub fn fundamental_period(length_m: f64, mu: f64, ea: f64, m_eff: f64) -> f64 {
    let ratio = mu * length_m / m_eff;
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mid * mid.tan() < ratio {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let omega = 0.5 * (lo + hi) / (length_m * (mu / ea).sqrt());
    2.0 * std::f64::consts::PI / omega
}

/// Elements of a line of `length_m`: `elements` when it is set (> 0), else the fewest whose
/// length is at most `max_element_m`.
pub fn element_count(length_m: f64, elements: u32, max_element_m: f64) -> usize {
    if elements > 0 {
        elements as usize
    } else {
        ((length_m / max_element_m).ceil() as usize).max(1)
    }
}

/// Share of a length `span` centred at elevation `z` that lies below the water surface `eta`,
/// in `[0, 1]` (linear across the surface: a node's weight changes continuously as it crosses).
#[inline]
pub fn submerged_share(z: f64, span: f64, eta: f64) -> f64 {
    ((eta - (z - 0.5 * span)) / span).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The element count from the largest element length, or as given.
    #[test]
    fn elements_from_the_largest_length_or_as_given() {
        assert_eq!(element_count(2000.0, 0, 50.0), 40);
        assert_eq!(element_count(2001.0, 0, 50.0), 41);
        assert_eq!(element_count(10.0, 0, 50.0), 1);
        assert_eq!(element_count(2000.0, 25, 50.0), 25);
    }

    /// A node's submerged share is 0 above the water, 1 below, linear across.
    #[test]
    fn submerged_share_is_linear_across_the_surface() {
        assert_eq!(submerged_share(5.0, 2.0, 0.0), 0.0);
        assert_eq!(submerged_share(-5.0, 2.0, 0.0), 1.0);
        assert_eq!(submerged_share(0.0, 2.0, 0.0), 0.5);
        assert!((submerged_share(-0.5, 2.0, 0.0) - 0.75).abs() < 1e-15);
    }
}
