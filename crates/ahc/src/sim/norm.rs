//! Error norm and step-size control shared by the adaptive methods.

/// Error tolerances with a per-component scale (as CVODE's vector tolerances): component i is
/// held to `s_i (atol + rtol·|y_i|)`.
#[derive(Debug, Clone, Default)]
pub(crate) struct Tolerance {
    pub rtol: f64,
    pub atol: f64,
    pub scale: Vec<f64>,
}

impl Tolerance {
    pub fn new(rtol: f64, atol: f64) -> Self {
        Tolerance {
            rtol,
            atol,
            scale: Vec::new(),
        }
    }

    /// Take the system's component scales.
    pub fn bind(&mut self, sys: &dyn super::OdeSystem) {
        self.scale = (0..sys.dim()).map(|i| sys.tolerance_scale(i)).collect();
    }

    /// Weighted RMS norm `√(mean((e_i / (s_i (atol + rtol·max(|a_i|, |b_i|))))²))`
    /// (Hairer–Wanner II, IV.8).
    pub fn wrms(&self, e: &[f64], a: &[f64], b: &[f64]) -> f64 {
        let sum: f64 = (0..e.len())
            .map(|i| {
                let s = self.scale.get(i).copied().unwrap_or(1.0);
                let w = s * self.atol + self.rtol * s * a[i].abs().max(b[i].abs());
                (e[i] / w) * (e[i] / w)
            })
            .sum();
        (sum / e.len().max(1) as f64).sqrt()
    }
}

impl Tolerance {
    /// `1 / (s_i (atol + rtol·|y_i|))` into `w`: the weights of [`weighted_rms`] at `y`.
    pub fn inverse_weights(&self, y: &[f64], w: &mut [f64]) {
        for (i, (wi, yi)) in w.iter_mut().zip(y).enumerate() {
            let s = self.scale.get(i).copied().unwrap_or(1.0);
            *wi = 1.0 / (s * (self.atol + self.rtol * yi.abs()));
        }
    }
}

/// `√(mean((e_i w_i)²))`: the WRMS norm of [`Tolerance::wrms`] with precomputed inverse
/// weights (one division per component per step instead of one per norm).
pub(crate) fn weighted_rms(e: &[f64], w: &[f64]) -> f64 {
    let sum: f64 = e.iter().zip(w).map(|(e, w)| (e * w) * (e * w)).sum();
    (sum / e.len().max(1) as f64).sqrt()
}

/// Next step size from the error ratio `err` (≤ 1 accepted) of an estimate of order `q`
/// (the error behaves like `h^(q+1)`), with the usual safety factor and growth limits.
pub(crate) fn next_step(h: f64, err: f64, q: f64) -> f64 {
    let factor = if err <= 1e-10 {
        4.0
    } else {
        0.9 * err.powf(-1.0 / (q + 1.0))
    };
    let (lo, hi) = if err <= 1.0 { (0.2, 4.0) } else { (0.1, 0.9) };
    h * factor.clamp(lo, hi)
}
