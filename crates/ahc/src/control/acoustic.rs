//! The payload's position from an acoustic positioning system, and the slow loop that corrects
//! the hook's reference with it (docs/model.md §13.4). A reading is taken every update period,
//! `2 d / c` old when it arrives (the ping's way down and back from depth `d`), with white
//! noise; the correction integrates its error at a gain the delay allows, so it removes drift
//! (a line's stretch, a current) and leaves the wave-frequency motion to the hook's loop.

use crate::params;
use crate::streams::{self, Stream};
use std::collections::VecDeque;

/// The integral gain is at most `1 / (4 τ)`, `τ` the loop's delay (ping round trip plus half an
/// update): a phase margin of about 75°.
const DELAY_SHARES: f64 = 4.0;

/// The acoustic reading and the reference correction it drives.
#[derive(Debug, Clone)]
pub struct PayloadFeedback {
    update_s: f64,
    delay_s: f64,
    noise_m: f64,
    gain_1_s: f64,
    rng: fastrand::Rng,
    next_reading_s: f64,
    /// Errors `x − x_ref` measured, with the time each arrives.
    in_flight: VecDeque<(f64, f64)>,
    /// The correction subtracted from the hook's reference [m].
    pub correction_m: f64,
}

impl PayloadFeedback {
    /// The loop for a payload `depth_m` below the surface, correcting with time constant
    /// `time_s` (or four times its delay, if longer).
    pub fn new(cfg: &params::Sensors, depth_m: f64, time_s: f64) -> PayloadFeedback {
        let delay_s = 2.0 * depth_m.max(0.0) / cfg.sound_speed_m_s;
        PayloadFeedback {
            update_s: cfg.acoustic_update_s,
            delay_s,
            noise_m: cfg.acoustic_noise_m,
            gain_1_s: 1.0 / time_s.max(DELAY_SHARES * (delay_s + 0.5 * cfg.acoustic_update_s)),
            rng: streams::rng(cfg.seed, Stream::AcousticNoise),
            next_reading_s: 0.0,
            in_flight: VecDeque::new(),
            correction_m: 0.0,
        }
    }

    /// At controller sample `t`, with the payload's true error `x − x_ref`: take a reading when
    /// one is due, apply the readings that arrive by `t`; returns the correction.
    pub fn update(&mut self, t: f64, error_m: f64) -> f64 {
        if t >= self.next_reading_s - 1e-9 {
            let noise = self.noise_m * normal(&mut self.rng);
            self.in_flight
                .push_back((t + self.delay_s, error_m + noise));
            self.next_reading_s += self.update_s;
        }
        while let Some(&(arrives, error)) = self.in_flight.front() {
            if arrives > t + 1e-9 {
                break;
            }
            self.in_flight.pop_front();
            self.correction_m += self.gain_1_s * self.update_s * error;
        }
        self.correction_m
    }

    /// How old a reading is when it arrives [s].
    pub fn delay_s(&self) -> f64 {
        self.delay_s
    }
}

/// A standard normal draw (Box–Muller).
fn normal(rng: &mut fastrand::Rng) -> f64 {
    let u = 1.0 - rng.f64();
    let v = rng.f64();
    (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the loop's definition. A reading from 1,500 m arrives 2 s late; a steady error
    /// of 1 m, noise off, integrates into the correction at `1 / (4 τ)` per second of readings,
    /// `τ` = 2 s + half the 1 s update, when the time constant asked for is shorter.
    #[test]
    fn readings_arrive_late_and_integrate() {
        let cfg = params::Sensors {
            acoustic_noise_m: 0.0,
            ..params::Sensors::default()
        };
        let mut f = PayloadFeedback::new(&cfg, 1500.0, 1.0);
        assert!((f.delay_s() - 2.0).abs() < 1e-12);
        let mut t = 0.0;
        while t < 1.999 {
            assert_eq!(f.update(t, 1.0), 0.0, "nothing arrives before 2 s ({t})");
            t += 1e-3;
        }
        let after = f.update(2.0, 1.0);
        assert!((after - 1.0 / (4.0 * 2.5)).abs() < 1e-12, "{after}");
        let at_five = (0..3000).fold(0.0, |_, k| f.update(2.0 + 1e-3 * (k + 1) as f64, 1.0));
        assert!((at_five - 4.0 / 10.0).abs() < 1e-12, "{at_five}");
    }
}
