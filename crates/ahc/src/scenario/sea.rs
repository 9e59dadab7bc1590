//! Load case 3 (docs/seas.md §7; docs/seas.md): hold the payload in an irregular sea. Metrics of
//! the record after settling: RMS compensation, residual motion, wire-tension range,
//! saturation and cavitation time, HPU power and energy.

use super::online::{Deviation, Largest, Smallest, Sum};
use super::requirement::{Measured, always_measured, deserialize_measured, serialize_measured};
use crate::plant::Sample;
use serde::Serialize;

/// Stroke beyond which the valves count as saturated (at their end stops).
pub const SATURATED_STROKE: f64 = 0.999;

/// The irregular-sea metrics of one record.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaMetrics {
    /// Start of the evaluated record (after settling) [s].
    pub record_start_s: f64,
    /// `η_rms = 1 − rms(x − x_ref) / rms(z − z̄)` over the record.
    pub rms_efficiency: Measured,
    /// Significant crane-tip heave `4·std(z)` over the record [m].
    pub heave_significant_m: f64,
    /// Largest `|x − x_ref|` [m].
    pub max_residual_m: f64,
    /// `4·std(x − x_ref)` [m].
    pub significant_residual_m: f64,
    /// Lead-line tension max − min over the record [N].
    pub lead_tension_range_n: f64,
    /// Time with the valve spool at its end stops [s].
    pub saturation_time_s: f64,
    /// Time with a motor chamber in the cavitation zone [s].
    pub cavitation_time_s: f64,
    pub hpu_mean_power_w: Measured,
    pub hpu_peak_power_w: Measured,
    /// HPU energy of one hour at the mean power [J] (kWh in display).
    pub energy_per_hour_j: Measured,
}

impl Serialize for SeaMetrics {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let ok = |v: f64| -> Measured { Ok(v) };
        serialize_measured(
            s,
            &[
                ("record_start_s", &ok(self.record_start_s)),
                ("rms_efficiency", &self.rms_efficiency),
                ("heave_significant_m", &ok(self.heave_significant_m)),
                ("max_residual_m", &ok(self.max_residual_m)),
                ("significant_residual_m", &ok(self.significant_residual_m)),
                ("lead_tension_range_n", &ok(self.lead_tension_range_n)),
                ("saturation_time_s", &ok(self.saturation_time_s)),
                ("record_cavitation_time_s", &ok(self.cavitation_time_s)),
                ("hpu_mean_power_w", &self.hpu_mean_power_w),
                ("hpu_peak_power_w", &self.hpu_peak_power_w),
                ("energy_per_hour_j", &self.energy_per_hour_j),
            ],
        )
    }
}

impl<'de> serde::Deserialize<'de> for SeaMetrics {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        const KEYS: [&str; 11] = [
            "record_start_s",
            "rms_efficiency",
            "heave_significant_m",
            "max_residual_m",
            "significant_residual_m",
            "lead_tension_range_n",
            "saturation_time_s",
            "record_cavitation_time_s",
            "hpu_mean_power_w",
            "hpu_peak_power_w",
            "energy_per_hour_j",
        ];
        let [
            start,
            rms,
            heave,
            max_res,
            sig_res,
            range,
            saturation,
            cavitation,
            mean,
            peak,
            energy,
        ] = deserialize_measured(d, KEYS)?;
        let plain = |i: usize, m: Measured| always_measured::<D::Error>(KEYS[i], m);
        Ok(SeaMetrics {
            record_start_s: plain(0, start)?,
            rms_efficiency: rms,
            heave_significant_m: plain(2, heave)?,
            max_residual_m: plain(3, max_res)?,
            significant_residual_m: plain(4, sig_res)?,
            lead_tension_range_n: plain(5, range)?,
            saturation_time_s: plain(6, saturation)?,
            cavitation_time_s: plain(7, cavitation)?,
            hpu_mean_power_w: mean,
            hpu_peak_power_w: peak,
            energy_per_hour_j: energy,
        })
    }
}

/// The residual `x − x_ref` of a sample (the reference is 0 without a controller).
pub fn residual(s: &Sample) -> f64 {
    s.payload - s.control.map_or(0.0, |c| c.payload_ref)
}

impl SeaMetrics {
    /// From the samples at and after `record_start_s`, `dt` apart.
    pub fn of(samples: &[Sample], record_start_s: f64, dt: f64) -> SeaMetrics {
        let mut m = SeaRecord::new(record_start_s, dt, samples.len());
        samples.iter().for_each(|s| m.push(s));
        m.finish()
    }
}

/// [`SeaMetrics`] fed one sample at a time.
#[derive(Debug, Clone)]
pub struct SeaRecord {
    record_start_s: f64,
    dt: f64,
    heave: Deviation,
    residual: Deviation,
    residual_square: Sum,
    max_residual: Largest,
    lead_max: Largest,
    lead_min: Smallest,
    hydraulic: usize,
    saturated: usize,
    cavitating: usize,
    power: Sum,
    peak_power: Largest,
}

impl SeaRecord {
    /// The record from `record_start_s` on, samples `dt` apart, room for `expected` of them.
    pub fn new(record_start_s: f64, dt: f64, expected: usize) -> Self {
        SeaRecord {
            record_start_s,
            dt,
            heave: Deviation::with_capacity(expected),
            residual: Deviation::with_capacity(expected),
            residual_square: Sum::default(),
            max_residual: Largest(0.0),
            lead_max: Largest(f64::MIN),
            lead_min: Smallest(f64::MAX),
            hydraulic: 0,
            saturated: 0,
            cavitating: 0,
            power: Sum::default(),
            peak_power: Largest(0.0),
        }
    }

    pub fn push(&mut self, s: &Sample) {
        if s.t < self.record_start_s - 1e-9 {
            return;
        }
        let r = residual(s);
        self.heave.push(s.heave);
        self.residual.push(r);
        self.residual_square.push(r.powi(2));
        self.max_residual.push(r.abs());
        if let Some(lead) = s.wire_tension.first() {
            self.lead_max.push(*lead);
            self.lead_min.push(*lead);
        }
        if let Some(h) = &s.hydraulic {
            self.hydraulic += 1;
            self.saturated += usize::from(h.valve_stroke.abs() >= SATURATED_STROKE);
            self.cavitating += usize::from(h.cavitating);
            self.power.push(h.hpu_power);
            self.peak_power.push(h.hpu_power);
        }
    }

    pub fn finish(&self) -> SeaMetrics {
        let record_start_s = self.record_start_s;
        let (_, heave_std) = self.heave.mean_std();
        let (_, res_std) = self.residual.mean_std();
        let res_rms = (self.residual_square.sum / self.heave.len().max(1) as f64).sqrt();
        let rms_efficiency = if self.heave.is_empty() {
            Err(format!("no samples after settling ({record_start_s:.0} s)"))
        } else if heave_std > 1e-6 {
            Ok(1.0 - res_rms / heave_std)
        } else {
            Err("the rig did not heave (rms < 1 µm)".to_string())
        };
        let range = self.lead_max.0 - self.lead_min.0;
        let no_drive = || Err("no hydraulic drive".to_string());
        let (mean_power, peak_power) = if self.hydraulic == 0 {
            (no_drive(), no_drive())
        } else {
            (
                Ok(self.power.sum / self.hydraulic as f64),
                Ok(self.peak_power.0),
            )
        };
        SeaMetrics {
            record_start_s,
            rms_efficiency,
            heave_significant_m: 4.0 * heave_std,
            max_residual_m: self.max_residual.0,
            significant_residual_m: 4.0 * res_std,
            lead_tension_range_n: if range.is_finite() { range } else { 0.0 },
            saturation_time_s: self.saturated as f64 * self.dt,
            cavitation_time_s: self.cavitating as f64 * self.dt,
            energy_per_hour_j: mean_power.clone().map(|p| p * 3600.0),
            hpu_mean_power_w: mean_power,
            hpu_peak_power_w: peak_power,
        }
    }
}

/// Target and realized crane-tip heave spectra of a record (for the LC3 figure).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaSpectra {
    pub omega_rad_s: Vec<f64>,
    /// Welch estimate of the recorded heave [m² s/rad].
    pub realized_m2_s_rad: Vec<f64>,
    /// `S(ω)|H(ω)|²` of the configured sea; absent for a measured record or the sinusoid.
    pub target_m2_s_rad: Option<Vec<f64>>,
    /// Number, lowest and highest frequency of the components the record is made of (a
    /// spectral sea): outside that band the record has no energy, and in the tail the
    /// equal-energy components lie far apart (docs/seas.md §2).
    pub components: Option<(usize, f64, f64)>,
}

/// Spacing the record is decimated to before Welch's method [s]: waves faster than 1 s carry
/// no energy worth showing.
const SPECTRUM_DT_S: f64 = 0.1;

/// Spectra of the heave recorded at and after `record_start_s` (segments of ≈ 205 s: a
/// resolution of 0.03 rad/s).
pub fn spectra(
    p: &crate::params::Params,
    samples: &[Sample],
    record_start_s: f64,
) -> crate::Result<SeaSpectra> {
    let mut r = SpectrumRecord::new(p, record_start_s);
    samples.iter().for_each(|s| r.push(s));
    r.finish(p)
}

/// Welch's segments of the realized heave, fed one sample at a time: the record decimated to
/// [`SPECTRUM_DT_S`], each segment transformed once it is complete, so only one segment is held.
pub struct SpectrumRecord {
    record_start_s: f64,
    step: usize,
    seen: usize,
    welch: Welch,
}

impl super::sink::Sink for SpectrumRecord {
    fn push(&mut self, s: &Sample) -> crate::Result<()> {
        SpectrumRecord::push(self, s);
        Ok(())
    }
}

/// Samples of one Welch segment of the decimated record.
const SPECTRUM_SEGMENT: usize = 2048;

impl SpectrumRecord {
    pub fn new(p: &crate::params::Params, record_start_s: f64) -> Self {
        let step = (SPECTRUM_DT_S / p.solver.output_interval_s)
            .round()
            .max(1.0) as usize;
        SpectrumRecord {
            record_start_s,
            step,
            seen: 0,
            welch: Welch::new(step as f64 * p.solver.output_interval_s, SPECTRUM_SEGMENT),
        }
    }

    pub fn push(&mut self, s: &Sample) {
        if s.t < self.record_start_s - 1e-9 {
            return;
        }
        if self.seen.is_multiple_of(self.step) {
            self.welch.push(s.heave);
        }
        self.seen += 1;
    }

    /// The realized spectrum beside the configured sea's.
    pub fn finish(&self, p: &crate::params::Params) -> crate::Result<SeaSpectra> {
        let (omega, realized) = self.welch.finish();
        use crate::environment::motion;
        let target = motion::crane_tip_spectrum(p, &omega).transpose()?;
        let components = match motion::spectrum(p) {
            Some(s) => {
                let h = motion::crane_tip_harmonics(p, &s)?;
                let (lo, hi) = h
                    .omega
                    .iter()
                    .fold((f64::INFINITY, 0.0_f64), |(lo, hi), w| {
                        (lo.min(*w), hi.max(*w))
                    });
                Some((h.omega.len(), lo, hi))
            }
            None => None,
        };
        Ok(SeaSpectra {
            omega_rad_s: omega,
            realized_m2_s_rad: realized,
            target_m2_s_rad: target,
            components,
        })
    }
}

/// One-sided power spectral density by Welch's method: Hann-windowed segments of `segment`
/// samples with 50 % overlap, each segment's mean removed, `S(ω_k) = 2 dt |X_k|² / (2π Σw²)`
/// averaged, so that `Σ S(ω_k) Δω = var(x)` (Parseval) — `(ω [rad/s], S [unit² s/rad])`,
/// the DC bin left out.
pub fn welch(x: &[f64], dt: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let n = segment.min(x.len()) & !1;
    if n < 8 {
        return (vec![], vec![]);
    }
    let mut s = Segments::new(n);
    for seg in (0..=x.len() - n).step_by(n / 2).map(|s| &x[s..s + n]) {
        s.add(seg);
    }
    s.finish(dt)
}

/// The summed periodograms of Welch's segments of one length.
struct Segments {
    window: Vec<f64>,
    power: f64,
    fft: std::sync::Arc<dyn rustfft::Fft<f64>>,
    psd: Vec<f64>,
    count: usize,
}

impl Segments {
    fn new(n: usize) -> Self {
        let window: Vec<f64> = (0..n)
            .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
            .collect();
        Segments {
            power: window.iter().map(|w| w * w).sum(),
            window,
            fft: rustfft::FftPlanner::new().plan_fft_forward(n),
            psd: vec![0.0; n / 2],
            count: 0,
        }
    }

    fn add(&mut self, seg: &[f64]) {
        use rustfft::num_complex::Complex;
        let n = self.window.len();
        let mean = seg.iter().sum::<f64>() / n as f64;
        let mut buf: Vec<Complex<f64>> = seg
            .iter()
            .zip(&self.window)
            .map(|(v, w)| Complex::new((v - mean) * w, 0.0))
            .collect();
        self.fft.process(&mut buf);
        for (p, c) in self.psd.iter_mut().zip(&buf) {
            *p += c.norm_sqr();
        }
        self.count += 1;
    }

    fn finish(&self, dt: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.window.len();
        let d_omega = 2.0 * std::f64::consts::PI / (n as f64 * dt);
        let scale = 2.0 * dt / (2.0 * std::f64::consts::PI * self.power * self.count as f64);
        let omega = (1..n / 2).map(|k| k as f64 * d_omega).collect();
        (omega, self.psd[1..].iter().map(|p| p * scale).collect())
    }
}

/// [`welch`] fed one value at a time: every full segment is transformed as it completes and
/// half of it dropped; a record shorter than one segment is kept and transformed whole at the
/// end, as [`welch`] does.
pub struct Welch {
    dt: f64,
    segment: usize,
    buffer: Vec<f64>,
    segments: Option<Segments>,
}

impl Welch {
    /// Values `dt` apart, segments of `segment` values.
    pub fn new(dt: f64, segment: usize) -> Self {
        Welch {
            dt,
            segment,
            buffer: Vec::new(),
            segments: None,
        }
    }

    pub fn push(&mut self, v: f64) {
        self.buffer.push(v);
        let n = self.segment & !1;
        if n >= 8 && self.buffer.len() == n {
            self.segments
                .get_or_insert_with(|| Segments::new(n))
                .add(&self.buffer);
            self.buffer.drain(..n / 2);
        }
    }

    /// `(ω, S)` as [`welch`] gives them for every value pushed.
    pub fn finish(&self) -> (Vec<f64>, Vec<f64>) {
        match &self.segments {
            Some(s) => s.finish(self.dt),
            None => welch(&self.buffer, self.dt, self.segment),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parseval: a unit-amplitude sinusoid has variance 1/2; the Welch estimate integrates to it
    /// within 2 % and peaks at its frequency.
    #[test]
    fn welch_integrates_to_the_variance_and_peaks_at_the_frequency() {
        let dt = 0.1;
        let w0 = 0.9;
        let x: Vec<f64> = (0..12_000).map(|i| (w0 * i as f64 * dt).sin()).collect();
        let (omega, s) = welch(&x, dt, 1024);
        let d = omega[1] - omega[0];
        let var: f64 = s.iter().sum::<f64>() * d;
        assert!((var / 0.5 - 1.0).abs() < 0.02, "{var}");
        let peak = omega[s
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0];
        assert!((peak - w0).abs() <= d, "{peak}");
    }

    /// The streamed estimate is the batch one bit for bit, for records longer and shorter than
    /// a segment.
    #[test]
    fn streamed_welch_is_the_batch_one() {
        for len in [5, 700, 1024, 1500, 12_345] {
            let x: Vec<f64> = (0..len)
                .map(|i| (0.31 * i as f64).sin() + 1e-3 * i as f64)
                .collect();
            let mut w = Welch::new(0.1, 1024);
            x.iter().for_each(|v| w.push(*v));
            assert_eq!(w.finish(), welch(&x, 0.1, 1024), "{len}");
        }
    }
}
