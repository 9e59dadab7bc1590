//! Sheave rotary dynamics (paper §3.2.7–3.3.2, SPEC §3).

/// Polar inertia of a thick-walled cylinder (paper eq 30): `½ m (r_i² + r_o²)`.
pub fn inertia(mass_kg: f64, bore_diameter_m: f64, outer_diameter_m: f64) -> f64 {
    0.5 * mass_kg * ((bore_diameter_m / 2.0).powi(2) + (outer_diameter_m / 2.0).powi(2))
}

/// Bearing-pin friction as a force at the tread (eqs 24–29): `tanh(v/v_ε) μ N R_b / r`.
/// `tanh` is the smooth sign the paper's appendix asks for; it vanishes at rest, so the model
/// has no stick phase (a friction brake is modelled with `sheave.locked`).
pub fn friction_force(
    tread_speed: f64,
    normal_force: f64,
    mu: f64,
    bearing_radius: f64,
    radius: f64,
    v_eps: f64,
) -> f64 {
    smooth_sign(tread_speed / v_eps) * mu * normal_force.abs() * bearing_radius / radius
}

/// `tanh z`, which is exactly ±1 in f64 for `|z| ≥ 22` (`1 − tanh z < 2e-19`): a sheave turning
/// faster than 22 `v_ε` skips the libm call and gets the same bits.
fn smooth_sign(z: f64) -> f64 {
    if z.abs() >= 22.0 {
        z.signum()
    } else {
        z.tanh()
    }
}

/// Eytelwein's limit (paper eq 33): the high-side tension at which the wire starts to slip,
/// `T_low e^{μ β}`.
pub fn slip_limit(tension_low: f64, mu: f64, wrap_angle: f64) -> f64 {
    tension_low * (mu * wrap_angle).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Paper Table 3: slippage force 89,793 N = 40,940 N · e^{0.25 π} (within 0.1 %).
    #[test]
    fn eytelwein_reproduces_table_3() {
        let limit = slip_limit(40_940.0, 0.25, std::f64::consts::PI);
        assert!((limit / 89_793.0 - 1.0).abs() < 1e-3, "{limit}");
    }

    #[test]
    fn smooth_sign_is_tanh_bit_for_bit() {
        for z in [0.0, 1e-3, 0.5, 3.0, 19.0, 21.99, 22.0, 30.0, 1e6] {
            assert_eq!(smooth_sign(z), z.tanh(), "{z}");
            assert_eq!(smooth_sign(-z), (-z).tanh(), "{z}");
        }
    }

    #[test]
    fn friction_opposes_motion_and_vanishes_at_rest() {
        assert_eq!(friction_force(0.0, 1e4, 0.1, 0.0375, 0.2625, 1e-3), 0.0);
        let f = friction_force(1.0, 1e4, 0.1, 0.0375, 0.2625, 1e-3);
        assert!((f - 1e4 * 0.1 * 0.0375 / 0.2625).abs() < 1e-6);
        assert!(friction_force(-1.0, 1e4, 0.1, 0.0375, 0.2625, 1e-3) < 0.0);
    }
}
