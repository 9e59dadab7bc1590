//! Extremes over a reference period (docs/seas.md §10): the largest value of a response in each
//! of N independent records (seeds), a Gumbel distribution fitted to them by maximum
//! likelihood, its mode as the most probable maximum (MPM) and a stated quantile, each with a
//! bootstrap confidence interval; beside them the single-record Rayleigh estimate
//! `σ·sqrt(2 ln(T/Tz))`. Plain statistics of numbers: no model, no run.

use crate::streams::{self, Stream};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Fewest maxima a Gumbel fit takes: with fewer, two parameters are a guess (docs/seas.md §10).
pub const MIN_MAXIMA: usize = 5;

/// Fewest zero-crossing periods a reference period spans for the Rayleigh estimate: below it
/// `ln(T/Tz)` is small and the peaks are too few for the asymptotics (docs/seas.md §10).
pub const MIN_PERIODS: f64 = 10.0;

/// A Gumbel (type I extreme value) distribution `F(x) = exp(−exp(−(x − μ)/β))`
/// (docs/seas.md §10).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gumbel {
    /// Location `μ`, also the mode: the most probable maximum.
    pub location: f64,
    /// Scale `β > 0`.
    pub scale: f64,
}

impl Gumbel {
    /// The maximum-likelihood fit to `maxima` (docs/seas.md §10): `β` solves
    /// `β = x̄ − Σ x_i e^{−x_i/β} / Σ e^{−x_i/β}`, then `μ = −β ln((1/n) Σ e^{−x_i/β})`.
    /// Refuses fewer than [`MIN_MAXIMA`] values, a value that is not finite, and maxima that
    /// are all equal (no spread to fit).
    pub fn fit(maxima: &[f64]) -> Result<Gumbel> {
        let n = maxima.len();
        if n < MIN_MAXIMA {
            return Err(Error::invalid(
                "seeds",
                n,
                format!(">= {MIN_MAXIMA} maxima for a Gumbel fit"),
            ));
        }
        if let Some(bad) = maxima.iter().find(|x| !x.is_finite()) {
            return Err(Error::invalid("maxima", bad, "finite numbers"));
        }
        let mean = maxima.iter().sum::<f64>() / n as f64;
        let var = maxima.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        let top = maxima.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if var.sqrt() <= 1e-12 * top.abs().max(f64::MIN_POSITIVE) {
            return Err(Error::invalid(
                "maxima",
                format!("{n} values all {top}"),
                "maxima that differ: a fit needs their spread",
            ));
        }
        // Exponentials of `top − x ≥ 0` over β never overflow; the weighted mean is the same.
        let weighted = |beta: f64| {
            let (mut sw, mut swx) = (0.0, 0.0);
            for &x in maxima {
                let w = (-(x - top) / beta).exp();
                sw += w;
                swx += w * (x - top);
            }
            (sw, top + swx / sw)
        };
        let g = |beta: f64| beta - mean + weighted(beta).1;
        // g < 0 as β → 0 (the weighted mean tends to the smallest value), g → β as β → ∞: one
        // root, bracketed from the moment estimate β₀ = σ √6 / π.
        let start = var.sqrt() * 6f64.sqrt() / std::f64::consts::PI;
        let (mut lo, mut hi) = (start, start);
        while g(lo) >= 0.0 {
            lo *= 0.5;
        }
        while g(hi) <= 0.0 {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if g(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let scale = 0.5 * (lo + hi);
        let (sw, _) = weighted(scale);
        let location = top - scale * (sw / n as f64).ln();
        Ok(Gumbel { location, scale })
    }

    /// The mode `μ`: the most probable maximum (docs/seas.md §10).
    pub fn mode(&self) -> f64 {
        self.location
    }

    /// The value not exceeded with probability `p`, `μ − β ln(−ln p)` (docs/seas.md §10);
    /// `0 < p < 1`.
    pub fn quantile(&self, p: f64) -> Result<f64> {
        check_share("quantile", p)?;
        Ok(self.location - self.scale * (-p.ln()).ln())
    }

    /// `F(x) = exp(−exp(−(x − μ)/β))`.
    pub fn cdf(&self, x: f64) -> f64 {
        (-(-(x - self.location) / self.scale).exp()).exp()
    }
}

/// `value` with `0 < value < 1`, or bad input naming `key`.
fn check_share(key: &str, value: f64) -> Result<()> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, value, "0 < value < 1"))
    }
}

/// An estimate with its confidence interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    pub value: f64,
    /// The interval's ends: the bootstrap's `(1 − level)/2` and `(1 + level)/2` percentiles.
    pub low: f64,
    pub high: f64,
}

impl Estimate {
    /// Whether `x` lies in the interval, its ends included.
    pub fn covers(&self, x: f64) -> bool {
        self.low <= x && x <= self.high
    }
}

/// How the extremes of N maxima are estimated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// The quantile stated beside the mode (default 0.9).
    pub quantile: f64,
    /// Confidence level of the intervals (default 0.9).
    pub level: f64,
    /// Bootstrap resamples (default 1000).
    pub resamples: usize,
    /// Seed of the resampling's stream: the same seed, the same intervals.
    pub seed: u64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            quantile: 0.9,
            level: 0.9,
            resamples: 1000,
            seed: 1,
        }
    }
}

/// The extremes of one response over N records (docs/seas.md §10).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Extremes {
    /// How many maxima were fitted.
    pub maxima: usize,
    pub gumbel: Gumbel,
    /// The most probable maximum, the fit's mode.
    pub mpm: Estimate,
    /// The quantile `settings.quantile` of the maximum.
    pub quantile: Estimate,
    pub settings: Settings,
}

impl Extremes {
    /// The Gumbel fit of `maxima` and the percentile bootstrap of its mode and quantile:
    /// `settings.resamples` resamples of the maxima with replacement, each refitted
    /// (docs/seas.md §10). Refuses what [`Gumbel::fit`] refuses, a quantile or level outside
    /// (0, 1) and fewer than 100 resamples.
    pub fn of(maxima: &[f64], settings: Settings) -> Result<Extremes> {
        check_share("quantile", settings.quantile)?;
        check_share("level", settings.level)?;
        if settings.resamples < 100 {
            return Err(Error::invalid(
                "resamples",
                settings.resamples,
                ">= 100 bootstrap resamples",
            ));
        }
        let gumbel = Gumbel::fit(maxima)?;
        let p = settings.quantile;
        let mut rng = streams::rng(settings.seed, Stream::Bootstrap);
        let n = maxima.len();
        let mut modes = Vec::with_capacity(settings.resamples);
        let mut quantiles = Vec::with_capacity(settings.resamples);
        let mut resample = vec![0.0; n];
        while modes.len() < settings.resamples {
            for x in resample.iter_mut() {
                *x = maxima[rng.usize(..n)];
            }
            // A resample that drew one value n times has no spread; it is drawn again.
            let Ok(fit) = Gumbel::fit(&resample) else {
                continue;
            };
            modes.push(fit.mode());
            quantiles.push(fit.quantile(p)?);
        }
        let interval = |mut v: Vec<f64>, value: f64| {
            v.sort_by(f64::total_cmp);
            let at = |q: f64| v[((q * v.len() as f64).floor() as usize).min(v.len() - 1)];
            Estimate {
                value,
                low: at(0.5 * (1.0 - settings.level)),
                high: at(0.5 * (1.0 + settings.level)),
            }
        };
        Ok(Extremes {
            maxima: n,
            gumbel,
            mpm: interval(modes, gumbel.mode()),
            quantile: interval(quantiles, gumbel.quantile(p)?),
            settings,
        })
    }
}

/// The zero up-crossing period `Tz = 2π sqrt(m0/m2)` of a response with spectral moments `m0`,
/// `m2` (docs/seas.md §10).
pub fn zero_crossing_period(m0: f64, m2: f64) -> Result<f64> {
    if !(m0 > 0.0 && m0.is_finite()) {
        return Err(Error::invalid("m0", m0, "> 0 and finite"));
    }
    if !(m2 > 0.0 && m2.is_finite()) {
        return Err(Error::invalid("m2", m2, "> 0 and finite"));
    }
    Ok(2.0 * std::f64::consts::PI * (m0 / m2).sqrt())
}

/// The most probable maximum of a narrow-band Gaussian response of standard deviation `σ`
/// over `reference_period_s` with zero up-crossing period `tz_s`: `σ sqrt(2 ln(T/Tz))`, the
/// mode of the largest of `T/Tz` Rayleigh peaks (docs/seas.md §10). Refuses a period shorter
/// than [`MIN_PERIODS`] zero-crossing periods.
pub fn rayleigh_mpm(sigma: f64, reference_period_s: f64, tz_s: f64) -> Result<f64> {
    if !(sigma >= 0.0 && sigma.is_finite()) {
        return Err(Error::invalid("sigma", sigma, ">= 0 and finite"));
    }
    if !(tz_s > 0.0 && tz_s.is_finite()) {
        return Err(Error::invalid("tz_s", tz_s, "> 0 s and finite"));
    }
    if !(reference_period_s >= MIN_PERIODS * tz_s && reference_period_s.is_finite()) {
        return Err(Error::invalid(
            "reference_period_s",
            reference_period_s,
            format!(
                ">= {MIN_PERIODS} zero-crossing periods ({:.1} s for Tz {tz_s:.2} s)",
                MIN_PERIODS * tz_s
            ),
        ));
    }
    Ok(sigma * (2.0 * (reference_period_s / tz_s).ln()).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Maxima drawn from `Gumbel(μ, β)` by its inverse CDF.
    fn draws(mu: f64, beta: f64, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = fastrand::Rng::with_seed(seed);
        (0..n)
            .map(|_| mu - beta * (-(1.0 - rng.f64()).ln()).ln())
            .collect()
    }

    /// Source: the likelihood equations of docs/seas.md §10. 20,000 draws of a known Gumbel
    /// give back its parameters within 2 %, and the fitted β satisfies its equation.
    #[test]
    fn the_fit_recovers_a_known_gumbel() {
        let x = draws(4.0, 0.5, 20_000, 7);
        let g = Gumbel::fit(&x).unwrap();
        assert!((g.location - 4.0).abs() < 0.02 * 4.0, "{g:?}");
        assert!((g.scale - 0.5).abs() < 0.02 * 0.5, "{g:?}");
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let sw: f64 = x.iter().map(|v| (-v / g.scale).exp()).sum();
        let swx: f64 = x.iter().map(|v| v * (-v / g.scale).exp()).sum();
        assert!((g.scale - (mean - swx / sw)).abs() < 1e-9, "{g:?}");
        assert!((g.location + g.scale * (sw / n).ln()).abs() < 1e-9, "{g:?}");
    }

    /// Source: `F(μ − β ln(−ln p)) = p`, and the mode is the location.
    #[test]
    fn quantile_inverts_the_cdf() {
        let g = Gumbel {
            location: 2.0,
            scale: 0.3,
        };
        for p in [0.01, 0.37, 0.5, 0.9, 0.999] {
            assert!((g.cdf(g.quantile(p).unwrap()) - p).abs() < 1e-12, "{p}");
        }
        assert_eq!(g.mode(), 2.0);
        assert!((g.cdf(g.mode()) - (-1f64).exp()).abs() < 1e-15);
        assert!(g.quantile(1.0).is_err() && g.quantile(0.0).is_err());
    }

    /// Source: docs/seas.md §10. Too few maxima, a NaN and maxima that are all equal are bad
    /// input naming what is wrong; never a panic.
    #[test]
    fn bad_maxima_are_refused_by_name() {
        let e = Gumbel::fit(&[1.0, 2.0, 3.0, 4.0]).unwrap_err().to_string();
        assert!(e.contains("seeds") && e.contains(">= 5"), "{e}");
        let e = Gumbel::fit(&[1.0, 2.0, f64::NAN, 4.0, 5.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("maxima") && e.contains("finite"), "{e}");
        let e = Gumbel::fit(&[3.0; 8]).unwrap_err().to_string();
        assert!(e.contains("differ"), "{e}");
        let bad = Settings {
            quantile: 1.5,
            ..Settings::default()
        };
        let e = Extremes::of(&draws(1.0, 0.1, 20, 1), bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("quantile") && e.contains("0 < value < 1"), "{e}");
    }

    /// Source: docs/seas.md §10. The bootstrap's intervals hold their estimates, repeat for the
    /// same seed, and cover the true mode in about `level` of repeated experiments (90 % of
    /// 200, within the binomial spread).
    #[test]
    fn bootstrap_intervals_cover_the_truth() {
        let settings = Settings {
            resamples: 400,
            ..Settings::default()
        };
        let mut covered = 0;
        for trial in 0..200 {
            let x = draws(3.0, 0.4, 30, 1000 + trial);
            let e = Extremes::of(&x, settings).unwrap();
            assert!(e.mpm.covers(e.mpm.value) && e.quantile.covers(e.quantile.value));
            assert!(e.quantile.value > e.mpm.value);
            covered += usize::from(e.mpm.covers(3.0));
        }
        assert!((160..=195).contains(&covered), "{covered} of 200");
        let x = draws(3.0, 0.4, 30, 5);
        assert_eq!(
            Extremes::of(&x, settings).unwrap(),
            Extremes::of(&x, settings).unwrap()
        );
    }

    /// Source: docs/seas.md §10, `σ sqrt(2 ln(T/Tz))`; a reference period under ten
    /// zero-crossing periods is refused naming it.
    #[test]
    fn rayleigh_estimate_and_its_limits() {
        let tz = zero_crossing_period(1.0, 0.25).unwrap();
        assert!((tz - 4.0 * std::f64::consts::PI).abs() < 1e-12);
        let mpm = rayleigh_mpm(0.5, 10_800.0, 8.0).unwrap();
        assert!((mpm - 0.5 * (2.0 * 1350f64.ln()).sqrt()).abs() < 1e-12);
        let e = rayleigh_mpm(0.5, 70.0, 8.0).unwrap_err().to_string();
        assert!(
            e.contains("reference_period_s") && e.contains("80.0 s"),
            "{e}"
        );
        assert!(zero_crossing_period(0.0, 1.0).is_err());
    }
}
