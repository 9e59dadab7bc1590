//! What the plant thread publishes after every step: the values behind the input registers
//! and discrete inputs of the register map ([`crate::map`]).

use ahc::control::cascade::{ControlModel, Gains};
use ahc::control::sensors::Measurement;
use ahc::plant::{HydraulicSample, Sample};

/// Lateness of the plant's steps against their deadlines so far [µs].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Lateness {
    pub last_us: f64,
    pub p50_us: f64,
    pub p99_us: f64,
    pub max_us: f64,
    /// Steps that started more than one wall-clock step after their deadline.
    pub overruns: u64,
}

/// Fault and state flags (the discrete inputs, and the `fault_flags` bit field in this order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Flags {
    /// No valve command within `hil.watchdog_ms` while enabled: valve at 0 until reset.
    pub watchdog_tripped: bool,
    /// A motor chamber is in the cavitation zone.
    pub cavitating: bool,
    /// The valve spool is at an end stop (|stroke| ≥ 0.999).
    pub saturated: bool,
    /// A wire section is below 10 % of its static tension.
    pub slack_wire: bool,
    /// The enable coil is on (the valve follows the command register).
    pub enabled: bool,
}

impl Flags {
    /// The flags as a bit field, bit 0 = `watchdog_tripped`, in field order.
    pub fn bits(&self) -> u16 {
        [
            self.watchdog_tripped,
            self.cavitating,
            self.saturated,
            self.slack_wire,
            self.enabled,
        ]
        .iter()
        .enumerate()
        .map(|(i, &b)| u16::from(b) << i)
        .sum()
    }
}

/// The plant's state after one step, with the server's own figures.
#[derive(Debug, Clone)]
pub struct Snapshot {
    pub steps: u64,
    pub sample: Sample,
    pub readings: Measurement,
    /// The valve command the plant applies (after enable and watchdog).
    pub applied_command: f64,
    pub lateness: Lateness,
    pub watchdog_trips: u64,
    pub flags: Flags,
    /// The drive constants an outside cascade needs (README "Controller").
    pub model: ControlModel,
    pub gains: Gains,
    pub step_s: f64,
    pub watchdog_ms: f64,
}

impl Snapshot {
    /// The hydraulic quantities (the session always runs the hydraulic drive).
    pub fn hydraulic(&self) -> Option<&HydraulicSample> {
        self.sample.hydraulic.as_ref()
    }

    /// A hydraulic quantity, 0 without the drive.
    pub fn hyd(&self, f: fn(&HydraulicSample) -> f64) -> f64 {
        self.hydraulic().map_or(0.0, f)
    }

    /// Smallest and largest upper-end tension over the wire sections [N].
    pub fn tension_range(&self) -> (f64, f64) {
        let t = &self.sample.wire_tension;
        let lo = t.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = t.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if t.is_empty() { (0.0, 0.0) } else { (lo, hi) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flag_bits_follow_field_order() {
        let f = Flags {
            watchdog_tripped: true,
            slack_wire: true,
            ..Default::default()
        };
        assert_eq!(f.bits(), 0b1001);
    }
}
