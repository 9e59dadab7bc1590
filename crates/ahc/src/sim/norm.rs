//! Error norm and step-size control shared by the adaptive methods.

/// Weighted RMS norm `√(mean((e_i / (atol + rtol·max(|a_i|, |b_i|)))²))` (Hairer–Wanner II, IV.8).
pub(crate) fn wrms(e: &[f64], a: &[f64], b: &[f64], rtol: f64, atol: f64) -> f64 {
    let sum: f64 = e
        .iter()
        .zip(a.iter().zip(b))
        .map(|(ei, (ai, bi))| {
            let w = atol + rtol * ai.abs().max(bi.abs());
            (ei / w) * (ei / w)
        })
        .sum();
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
