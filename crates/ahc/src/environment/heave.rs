//! Rig heave (paper eq 10, eq 34).

use crate::params::Heave;
use std::f64::consts::PI;

/// Sinusoidal heave `z = A sin(2π f t)`, positive up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sinusoid {
    pub amplitude_m: f64,
    pub frequency_hz: f64,
}

impl Sinusoid {
    pub fn new(p: &Heave) -> Self {
        Sinusoid {
            amplitude_m: p.amplitude_m,
            frequency_hz: p.frequency_hz,
        }
    }

    /// Position, velocity and acceleration at `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let w = 2.0 * PI * self.frequency_hz;
        let (s, c) = (w * t).sin_cos();
        (
            self.amplitude_m * s,
            self.amplitude_m * w * c,
            -self.amplitude_m * w * w * s,
        )
    }

    /// Heave period [s].
    pub fn period_s(&self) -> f64 {
        1.0 / self.frequency_hz
    }

    /// Largest heave speed `2π f A` (paper eq 34: 0.628 m/s).
    pub fn max_speed(&self) -> f64 {
        2.0 * PI * self.frequency_hz * self.amplitude_m
    }
}
