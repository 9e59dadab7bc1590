//! Sensors (SPEC §5): motor encoder (angle, speed), motion reference unit (heave position and
//! velocity), chamber pressure transducers; with white noise, bias and a common delay.

use crate::params;
use std::collections::VecDeque;

/// One set of readings.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurement {
    pub motor_angle: f64,
    pub motor_speed: f64,
    pub heave: f64,
    pub heave_velocity: f64,
    pub pressure_a: f64,
    pub pressure_b: f64,
}

/// Sensor chain sampled at the controller period: delay line, then bias and noise.
#[derive(Debug, Clone)]
pub struct Sensors {
    cfg: params::Sensors,
    delay_samples: usize,
    history: VecDeque<Measurement>,
    rng: fastrand::Rng,
}

impl Sensors {
    pub fn new(cfg: &params::Sensors, sample_period_s: f64) -> Self {
        Sensors {
            cfg: cfg.clone(),
            delay_samples: (cfg.delay_s / sample_period_s).round() as usize,
            history: VecDeque::new(),
            rng: fastrand::Rng::with_seed(cfg.seed),
        }
    }

    /// Standard normal draw (Box–Muller).
    fn gauss(&mut self) -> f64 {
        let u1 = self.rng.f64().max(f64::MIN_POSITIVE);
        let u2 = self.rng.f64();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    /// What the controller reads now, given the true values now.
    pub fn read(&mut self, truth: Measurement) -> Measurement {
        self.history.push_back(truth);
        while self.history.len() > self.delay_samples + 1 {
            self.history.pop_front();
        }
        let mut m = *self.history.front().expect("just pushed");
        let c = self.cfg.clone();
        m.heave += c.mru_bias_m + c.mru_noise_m * self.gauss();
        m.heave_velocity += c.mru_velocity_noise_m_s * self.gauss();
        m.motor_angle += c.encoder_noise_rad * self.gauss();
        m.pressure_a += c.pressure_noise_bar * 1e5 * self.gauss();
        m.pressure_b += c.pressure_noise_bar * 1e5 * self.gauss();
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delay_returns_the_reading_from_k_samples_ago() {
        let cfg = params::Sensors {
            delay_s: 0.003,
            ..Default::default()
        };
        let mut s = Sensors::new(&cfg, 1e-3);
        let out: Vec<f64> = (0..6)
            .map(|k| {
                s.read(Measurement {
                    heave: k as f64,
                    ..Default::default()
                })
                .heave
            })
            .collect();
        assert_eq!(out, vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0]);
    }

    #[test]
    fn noise_has_the_configured_spread_and_is_reproducible() {
        let cfg = params::Sensors {
            mru_noise_m: 0.01,
            ..Default::default()
        };
        let draw = || {
            let mut s = Sensors::new(&cfg, 1e-3);
            (0..20_000)
                .map(|_| s.read(Measurement::default()).heave)
                .collect::<Vec<_>>()
        };
        let a = draw();
        assert_eq!(a, draw());
        let sd = (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt();
        assert!((sd / 0.01 - 1.0).abs() < 0.03, "{sd}");
    }
}
