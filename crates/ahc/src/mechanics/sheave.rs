//! Sheave rotary dynamics (paper §3.2.7–3.3.2, docs/model.md §4).

/// Polar inertia of a thick-walled cylinder (paper eq 30): `½ m (r_i² + r_o²)`.
pub fn inertia(mass_kg: f64, bore_diameter_m: f64, outer_diameter_m: f64) -> f64 {
    0.5 * mass_kg * ((bore_diameter_m / 2.0).powi(2) + (outer_diameter_m / 2.0).powi(2))
}

/// Bearing-pin friction as a force at the tread (eqs 24–29): `tanh(v/v_ε) μ N R_b / r`.
/// `tanh` is the smooth sign the paper's appendix asks for; it vanishes at rest, so the model
/// has no stick phase (a friction brake is modelled with `sheave.locked`). The constants are
/// folded once: the two divisions per sheave and call were a fifth of `Rig::forces` (perf).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingFriction {
    /// `μ R_b / r`: tread force per newton of bearing load when sliding.
    gain: f64,
    /// `1 / v_ε` [s/m].
    inverse_velocity: f64,
}

impl BearingFriction {
    /// Pin friction coefficient `mu`, pin radius `R_b`, tread radius `r`, smoothing speed `v_ε`.
    pub fn new(mu: f64, bearing_radius: f64, radius: f64, v_eps: f64) -> Self {
        BearingFriction {
            gain: mu * bearing_radius / radius,
            inverse_velocity: 1.0 / v_eps,
        }
    }

    /// Friction force at the tread for tread speed `v` and bearing load `normal_force`.
    pub fn force(&self, tread_speed: f64, normal_force: f64) -> f64 {
        smooth_sign(tread_speed * self.inverse_velocity) * self.gain * normal_force.abs()
    }
}

/// `tanh z`, within 2ε (relative) of libm's and a fraction of its cost (libm's calls the
/// slower `expm1`; the friction law was a tenth of an irregular-sea run and, below ½, a tenth of
/// a drum-held one). It is exactly ±1 in f64 for `|z| ≥ 22` (`1 − tanh z < 2e-19`), so a sheave
/// turning faster than 22 `v_ε` skips the exponential. For `½ ≤ |z| < 22` it is
/// `(1 − e)/(1 + e)` with `e = e^{−2|z|} ≤ 0.37`, free of cancellation. Below ½, Cephes'
/// rational approximation `z + z³ P(z²)/Q(z²)` (S. L. Moshier, Cephes Math Library, `tanh.c`,
/// for `|z| < 0.625`; 1.75ε from libm's at most, measured over 8 million points), odd, and 0 at
/// 0 (`+0` for `−0`: the sign of a zero force does not matter).
pub(crate) fn smooth_sign(z: f64) -> f64 {
    let a = z.abs();
    if a >= 22.0 {
        z.signum()
    } else if a >= 0.5 {
        let e = (-2.0 * a).exp();
        ((1.0 - e) / (1.0 + e)).copysign(z)
    } else {
        const P: [f64; 3] = [
            -9.643_991_794_250_523e-1,
            -9.928_772_310_019_186e1,
            -1.614_687_684_417_084_5e3,
        ];
        const Q: [f64; 3] = [
            1.128_116_784_916_329_3e2,
            2.235_488_390_601_004_6e3,
            4.844_063_053_251_255e3,
        ];
        let s = z * z;
        let p = (P[0] * s + P[1]) * s + P[2];
        let q = ((s + Q[0]) * s + Q[1]) * s + Q[2];
        z + z * s * p / q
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

    /// Source: the definition of `tanh` (libm's as the reference): within 2ε everywhere (also
    /// far below ½, where the rational approximation takes over), odd, exactly ±1 from 22 on.
    #[test]
    fn smooth_sign_is_tanh() {
        let small = (0..=100_000).map(|i| 0.5 * f64::from(i) / 1e5 * 1e-6);
        for z in (0..=300_000)
            .map(|i| 30.0 * f64::from(i) / 3e5)
            .chain(small)
        {
            let (got, want) = (smooth_sign(z), z.tanh());
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want,
                "{z}: {got} vs {want}"
            );
            assert_eq!(smooth_sign(-z), -got, "{z}");
            if z >= 22.0 || z == 0.0 {
                assert_eq!(got, want, "{z}");
            }
        }
        assert_eq!(smooth_sign(1e6), 1.0);
    }

    /// Source: eqs 24–29 by hand: sliding fast, `μ N R_b / r`; at rest, none.
    #[test]
    fn friction_opposes_motion_and_vanishes_at_rest() {
        let bearing = BearingFriction::new(0.1, 0.0375, 0.2625, 1e-3);
        assert_eq!(bearing.force(0.0, 1e4), 0.0);
        let f = bearing.force(1.0, 1e4);
        assert!((f - 1e4 * 0.1 * 0.0375 / 0.2625).abs() < 1e-9, "{f}");
        assert_eq!(bearing.force(-1.0, -1e4), -f);
        let half_zone = bearing.force(0.5e-3, 1e4);
        assert!((half_zone / f - 0.5f64.tanh()).abs() < 1e-15, "{half_zone}");
    }
}
