//! Extremes over a reference period (docs/seas.md §10) on a response whose theory is known: a
//! linear oscillator driven by a JONSWAP sea is a Gaussian process, and the most probable
//! maximum of one over `T` is `σ sqrt(2 ln(T/Tz))`.

use ahc::environment::MotionSample;
use ahc::environment::spectrum::Spectrum;
use ahc::environment::waves::Harmonics;
use ahc::extremes::{Extremes, Settings, rayleigh_mpm, zero_crossing_period};
use ahc::params::Amplitudes;
use std::f64::consts::PI;

/// `x'' + 2ζω_n x' + ω_n² x = ω_n² η`: `H(ω) = 1 / (1 − r² + 2iζr)`, `r = ω/ω_n`, as (gain,
/// phase).
fn oscillator(omega_n: f64, zeta: f64) -> impl Fn(f64) -> (f64, f64) {
    move |w| {
        let r = w / omega_n;
        let (re, im) = (1.0 - r * r, 2.0 * zeta * r);
        (1.0 / re.hypot(im), -im.atan2(re))
    }
}

/// The largest response of one seed's record over `period_s`, sampled every `dt`.
fn maximum(h: &Harmonics, period_s: f64, dt: f64) -> f64 {
    let count = (period_s / dt).round() as usize + 1;
    let mut block = vec![MotionSample::default(); 4096];
    let mut top = f64::NEG_INFINITY;
    let mut i = 0;
    while i < count {
        let n = block.len().min(count - i);
        let out = &mut block[..n];
        out.fill(MotionSample::default());
        h.add_uniform(i as f64 * dt, dt, out);
        top = out.iter().map(|m| m.z).fold(top, f64::max);
        i += n;
    }
    top
}

/// Source: docs/seas.md §10 (Rice's up-crossings; the Rayleigh most probable maximum). A
/// lightly damped oscillator (ζ 0.1, tuned to the peak) under JONSWAP Hs 2.5 m, Tp 8 s with
/// random amplitudes, 50 seeds of 3 hours: the Gumbel fit's most probable maximum has a 90 %
/// bootstrap interval that holds `σ sqrt(2 ln(T/Tz))` with `σ`, `Tz` from the response
/// spectrum's moments.
#[test]
fn gumbel_mpm_over_50_seeds_matches_rayleigh_theory() {
    let spectrum = Spectrum::jonswap(2.5, 8.0, 3.3);
    let omega_n = 2.0 * PI / 8.0;
    let h = oscillator(omega_n, 0.1);
    // The response spectrum's moments on a fine grid of [0.1, 6] rad/s.
    let (mut m0, mut m2) = (0.0, 0.0);
    let dw = 1e-4;
    let mut w = 0.1;
    while w < 6.0 {
        let s = spectrum.density(w) * h(w).0.powi(2) * dw;
        m0 += s;
        m2 += s * w * w;
        w += dw;
    }
    let period_s = 10_800.0;
    let tz = zero_crossing_period(m0, m2).unwrap();
    let theory = rayleigh_mpm(m0.sqrt(), period_s, tz).unwrap();
    let maxima: Vec<f64> = (1..=50)
        .map(|seed| {
            let sea = Harmonics::discretize(&spectrum, 300, seed, Amplitudes::Random);
            maximum(&sea.through(&h), period_s, 0.1)
        })
        .collect();
    let e = Extremes::of(&maxima, Settings::default()).unwrap();
    assert!(
        e.mpm.covers(theory),
        "Rayleigh {theory:.4} m outside the Gumbel MPM {:.4} m [{:.4}, {:.4}] (σ {:.4} m, Tz {tz:.2} s)",
        e.mpm.value,
        e.mpm.low,
        e.mpm.high,
        m0.sqrt()
    );
    assert!(e.quantile.value > e.mpm.high, "{e:?}");
    // Ten zero-crossing periods are the shortest reference period the estimate takes.
    let short = rayleigh_mpm(m0.sqrt(), 9.0 * tz, tz)
        .unwrap_err()
        .to_string();
    assert!(short.contains("reference_period_s"), "{short}");
}
