//! One-sided wave spectra by significant height and peak period (docs/seas.md §1).

use std::f64::consts::PI;

/// A wave spectrum `S(ω)` [m² s/rad] of a sea state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spectrum {
    /// Pierson–Moskowitz (ITTC/ISSC two-parameter form).
    PiersonMoskowitz { hs_m: f64, tp_s: f64 },
    /// JONSWAP (DNV-RP-C205 §3.5.5) with peak enhancement `gamma`, scaled by `normalization`
    /// ([`jonswap_normalization`]); build it with [`Spectrum::jonswap`].
    Jonswap {
        hs_m: f64,
        tp_s: f64,
        gamma: f64,
        normalization: f64,
    },
}

/// DNV-RP-C205's default peak enhancement: `γ = 5` for `Tp/√Hs ≤ 3.6`, `exp(5.75 − 1.15 Tp/√Hs)`
/// up to 5, `1` above (Hs 2.5 m, Tp 7 s → 1.93).
pub fn dnv_gamma(hs_m: f64, tp_s: f64) -> f64 {
    let r = tp_s / hs_m.sqrt();
    if r <= 3.6 {
        5.0
    } else if r < 5.0 {
        (5.75 - 1.15 * r).exp()
    } else {
        1.0
    }
}

/// `S_PM(ω) = (5/16) Hs² ω_p⁴ ω⁻⁵ exp(−1.25 (ω_p/ω)⁴)`, `ω_p = 2π/Tp` (docs/seas.md §1): its
/// `m0` is `Hs²/16` exactly.
pub fn pierson_moskowitz(omega: f64, hs_m: f64, tp_s: f64) -> f64 {
    if omega <= 0.0 {
        return 0.0;
    }
    let wp = 2.0 * PI / tp_s;
    let r4 = (wp / omega).powi(4);
    5.0 / 16.0 * hs_m * hs_m * r4 / omega * (-1.25 * r4).exp()
}

/// `S_J(ω) = A_γ S_PM(ω) γ^exp(−(ω − ω_p)²/(2σ²ω_p²))`, `σ = 0.07` at and below the peak,
/// `0.09` above (DNV-RP-C205 eq 3.5.5.1; docs/seas.md §1), with `A_γ = normalization`.
pub fn jonswap(omega: f64, hs_m: f64, tp_s: f64, gamma: f64, normalization: f64) -> f64 {
    let wp = 2.0 * PI / tp_s;
    normalization * pierson_moskowitz(omega, hs_m, tp_s) * gamma.powf(peak_shape(omega / wp))
}

/// `exp(−(x − 1)²/(2σ²))` at `x = ω/ω_p`, `σ = 0.07` at and below the peak, `0.09` above.
fn peak_shape(x: f64) -> f64 {
    let sigma = if x <= 1.0 { 0.07 } else { 0.09 };
    (-(x - 1.0).powi(2) / (2.0 * sigma * sigma)).exp()
}

/// `A_γ` that makes the JONSWAP spectrum's `m0` exactly `Hs²/16`, by integration in
/// `x = ω/ω_p` (the ratio depends on γ alone): `A_γ = I_PM / (I_PM + ∫ f (γ^shape − 1) dx)` with
/// `f = x⁻⁵ exp(−1.25 x⁻⁴)`, `I_PM = ∫ f dx = 1/5`. DNV-RP-C205's fit `1 − 0.287 ln γ` is
/// within 1 % up to γ ≈ 5 but leaves `m0` 7 % low at γ = 10 (docs/seas.md §1). The peak
/// factor `γ^shape − 1` is below 1e-15 outside `0.5 < x < 2`; Simpson's rule on 4,000
/// intervals there is exact to ~1e-12.
pub fn jonswap_normalization(gamma: f64) -> f64 {
    const N: usize = 4000;
    let (a, b) = (0.5, 2.0);
    let h = (b - a) / N as f64;
    let g = |x: f64| x.powi(-5) * (-1.25 * x.powi(-4)).exp() * (gamma.powf(peak_shape(x)) - 1.0);
    let inner: f64 = (1..N)
        .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * g(a + i as f64 * h))
        .sum();
    let peak = h / 3.0 * (g(a) + inner + g(b));
    0.2 / (0.2 + peak)
}

impl Spectrum {
    /// Spectral density at `omega` [rad/s].
    pub fn density(&self, omega: f64) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { hs_m, tp_s } => pierson_moskowitz(omega, hs_m, tp_s),
            Spectrum::Jonswap {
                hs_m,
                tp_s,
                gamma,
                normalization,
            } => jonswap(omega, hs_m, tp_s, gamma, normalization),
        }
    }

    /// JONSWAP normalized to `m0 = Hs²/16` ([`jonswap_normalization`]).
    pub fn jonswap(hs_m: f64, tp_s: f64, gamma: f64) -> Spectrum {
        Spectrum::Jonswap {
            hs_m,
            tp_s,
            gamma,
            normalization: jonswap_normalization(gamma),
        }
    }

    /// Peak period [s].
    pub fn peak_period_s(&self) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { tp_s, .. } | Spectrum::Jonswap { tp_s, .. } => tp_s,
        }
    }

    /// Significant wave height the spectrum was built for [m].
    pub fn hs_m(&self) -> f64 {
        match *self {
            Spectrum::PiersonMoskowitz { hs_m, .. } | Spectrum::Jonswap { hs_m, .. } => hs_m,
        }
    }

    /// The spectrum's energy on a fine grid: `(ω_i, cumulative ∫_0^ω_i S dω)`, trapezoidal on
    /// `[0.2 ω_p, 12 ω_p]`, which holds all but ≈ 1e-5 of `m0` (the PM tail above `ω` holds
    /// `1.25 (ω_p/ω)⁴` of it).
    pub fn cumulative(&self) -> (Vec<f64>, Vec<f64>) {
        const POINTS: usize = 20_000;
        let wp = 2.0 * PI / self.peak_period_s();
        let (lo, hi) = (0.2 * wp, 12.0 * wp);
        let dw = (hi - lo) / (POINTS - 1) as f64;
        let omega: Vec<f64> = (0..POINTS).map(|i| lo + i as f64 * dw).collect();
        let mut energy = Vec::with_capacity(POINTS);
        let mut acc = 0.0;
        let mut prev = self.density(lo);
        energy.push(0.0);
        for w in &omega[1..] {
            let s = self.density(*w);
            acc += 0.5 * (prev + s) * dw;
            prev = s;
            energy.push(acc);
        }
        (omega, energy)
    }

    /// Moment `m_k = ∫ ω^k S dω` on [`Spectrum::cumulative`]'s grid (trapezoidal).
    pub fn moment(&self, k: i32) -> f64 {
        let (omega, energy) = self.cumulative();
        (1..omega.len())
            .map(|i| {
                let w = 0.5 * (omega[i] + omega[i - 1]);
                w.powi(k) * (energy[i] - energy[i - 1])
            })
            .sum()
    }

    /// Zeroth moment `m0 = ∫ S dω` [m²] (numerical, [`Spectrum::cumulative`]).
    pub fn m0(&self) -> f64 {
        *self.cumulative().1.last().unwrap_or(&0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// DNV-RP-C205 rule and the figures of the `jonswap` crate's example (Hs 2.5 m, Tp 7 s:
    /// γ 1.932, m0 0.3897 m² with 200 harmonics).
    #[test]
    fn dnv_gamma_and_m0_match_a_published_implementation() {
        let g = dnv_gamma(2.5, 7.0);
        assert!((g - 1.932).abs() < 0.005, "{g}");
        let m0 = Spectrum::jonswap(2.5, 7.0, g).m0();
        assert!((m0 / 0.3897 - 1.0).abs() < 0.005, "{m0}");
        assert_eq!(dnv_gamma(4.0, 6.0), 5.0);
        assert_eq!(dnv_gamma(1.0, 16.0), 1.0);
    }

    /// `m0 = Hs²/16` (definition of Hm0) within 1 % for PM and JONSWAP at γ 1, 3.3 and 5 on the
    /// discretization grid (its band leaves out ≈ 1e-5 of `m0`).
    #[test]
    fn m0_is_hs_squared_over_16() {
        for (hs, tp) in [(1.0, 5.0), (2.5, 8.0), (4.0, 12.0)] {
            for s in [
                Spectrum::PiersonMoskowitz { hs_m: hs, tp_s: tp },
                Spectrum::jonswap(hs, tp, 3.3),
                Spectrum::jonswap(hs, tp, 5.0),
            ] {
                let r = s.m0() / (hs * hs / 16.0);
                assert!((r - 1.0).abs() < 0.01, "{s:?}: {r}");
            }
        }
    }

    /// JONSWAP with γ = 1 is Pierson–Moskowitz (A_γ = 1, γ^x = 1).
    #[test]
    fn jonswap_with_unit_gamma_is_pierson_moskowitz() {
        for w in [0.3, 0.8, 0.9, 1.5, 3.0] {
            let a = jonswap(w, 3.0, 9.0, 1.0, jonswap_normalization(1.0));
            let b = pierson_moskowitz(w, 3.0, 9.0);
            assert!((a - b).abs() <= 1e-15 * b.abs(), "{w}: {a} {b}");
        }
    }

    /// Source: the definition of Hm0 (`m0 = Hs²/16`) and DNV-RP-C205's fit. Normalized
    /// numerically, JONSWAP's `m0` is `Hs²/16` within 1e-4 over the allowed γ (1 … 10): 1, 3.3,
    /// 7, 10, by an independent trapezoidal integral in ω. The fit `1 − 0.287 ln γ` agrees
    /// within 1 % up to γ 5, 2 % low at 7 and 7 % at 10 (m0 = 0.931 Hs²/16: what the
    /// normalization corrects).
    #[test]
    fn jonswap_carries_hs_at_every_allowed_gamma() {
        let (hs, tp) = (2.5, 7.0);
        for gamma in [1.0, 3.3, 7.0, 10.0] {
            let wp = 2.0 * PI / tp;
            let (n, lo, hi) = (200_000, 0.05 * wp, 40.0 * wp);
            let dw = (hi - lo) / n as f64;
            let s = Spectrum::jonswap(hs, tp, gamma);
            let m0: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n { 0.5 } else { 1.0 };
                    w * s.density(lo + i as f64 * dw) * dw
                })
                .sum();
            let r = m0 / (hs * hs / 16.0);
            assert!((r - 1.0).abs() < 1e-4, "γ {gamma}: m0 ratio {r}");
            let fit = (1.0 - 0.287 * gamma.ln()) / jonswap_normalization(gamma);
            match gamma {
                g if g <= 5.0 => assert!((fit - 1.0).abs() < 0.01, "γ {g}: fit {fit}"),
                7.0 => assert!((0.97..0.99).contains(&fit), "γ 7: fit {fit}"),
                _ => assert!((fit - 0.931).abs() < 0.005, "γ 10: fit {fit}"),
            }
        }
    }
}
