//! docs/model.md §9 metrics, computed from recorded samples only (so they can be recomputed from
//! the CSV), fed one sample at a time as the run produces them (docs/outputs.md §4.1).

use super::online::{Extent, Largest, Smallest};
use super::requirement::{Measured, deserialize_measured, serialize_measured};
use crate::plant::Sample;
use serde::{Deserialize, Serialize};

/// Peak-to-peak of `values`.
pub fn peak_to_peak(values: impl IntoIterator<Item = f64>) -> f64 {
    let mut e = Extent::default();
    values.into_iter().for_each(|v| e.push(v));
    e.peak_to_peak()
}

/// Heave periods evaluated at the end of a hold (docs/model.md §9: the last 3, after ≥ 3 of settling).
pub const EVALUATION_PERIODS: f64 = 3.0;

/// Heave periods after first seabed contact before the LC2 window opens (docs/model.md §9.2).
pub const LANDED_SETTLING_PERIODS: f64 = 2.0;

/// Where the efficiency of a run is measured (docs/model.md §9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Window {
    /// The last 3 full heave periods, after at least 3 of settling (LC1, static-hold).
    LastPeriods,
    /// From first seabed contact plus 2 heave periods to the end, at least one full period
    /// (LC2: the landed payload, never the descent).
    AfterContact,
}

impl Window {
    /// Start of the window in a run of `duration_s`, or why there is none.
    pub fn start(&self, samples: &[Sample], duration_s: f64, period_s: f64) -> Measured {
        self.start_after(first_contact(samples).map(|s| s.t), duration_s, period_s)
    }

    /// [`Window::start`] from the time of first seabed contact alone (`None`: none).
    pub fn start_after(&self, contact_s: Option<f64>, duration_s: f64, period_s: f64) -> Measured {
        match self {
            Window::LastPeriods => {
                let needed = 2.0 * EVALUATION_PERIODS * period_s;
                if duration_s + 1e-9 < needed {
                    return Err(format!(
                        "the run ({duration_s:.1} s) is shorter than {:.0} heave periods \
                         ({needed:.1} s): 3 to settle and 3 to evaluate",
                        2.0 * EVALUATION_PERIODS
                    ));
                }
                Ok(duration_s - EVALUATION_PERIODS * period_s)
            }
            Window::AfterContact => {
                let contact = contact_s.ok_or_else(|| {
                    format!("no seabed contact within the run ({duration_s:.1} s)")
                })?;
                let start = contact + LANDED_SETTLING_PERIODS * period_s;
                if duration_s - start + 1e-9 < period_s {
                    return Err(format!(
                        "less than one heave period ({period_s:.1} s) between first contact \
                         + {LANDED_SETTLING_PERIODS:.0} periods ({start:.1} s) and the end of the \
                         run ({duration_s:.1} s)"
                    ));
                }
                Ok(start)
            }
        }
    }
}

/// The payload's touch of the seabed (docs/model.md §9.2), reported by every scenario whose
/// payload reaches it: how fast it arrived and how hard the seabed pushed back.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeabedContact {
    /// Time of first contact [s].
    pub contact_time_s: f64,
    /// `|ẋ|` at first contact [m/s].
    pub contact_speed_m_s: f64,
    /// Largest seabed force from first contact on [N].
    pub peak_seabed_force_n: f64,
    /// That force over the payload's submerged weight (above 1: an impact spike).
    pub peak_seabed_force_ratio: f64,
}

impl SeabedContact {
    /// The contact in `samples`, `None` when the payload never touched.
    pub fn of(samples: &[Sample], submerged_weight_n: f64) -> Option<SeabedContact> {
        let mut c = Contact::default();
        samples.iter().for_each(|s| c.push(s));
        c.contact(submerged_weight_n)
    }
}

/// The first seabed contact of a stream and the largest seabed force from it on.
#[derive(Debug, Clone, Copy)]
pub struct Contact {
    /// Time and `|ẋ|` of the first sample in contact.
    pub first: Option<(f64, f64)>,
    peak: Largest,
}

impl Default for Contact {
    fn default() -> Self {
        Contact {
            first: None,
            peak: Largest(0.0),
        }
    }
}

impl Contact {
    pub fn push(&mut self, s: &Sample) {
        if self.first.is_none() && s.seabed_force > 0.0 {
            self.first = Some((s.t, s.payload_velocity.abs()));
        }
        if self.first.is_some() {
            self.peak.push(s.seabed_force);
        }
    }

    /// Time of first contact, if any.
    pub fn time(&self) -> Option<f64> {
        self.first.map(|f| f.0)
    }

    /// The contact, `None` when the payload never touched.
    pub fn contact(&self, submerged_weight_n: f64) -> Option<SeabedContact> {
        let (t, speed) = self.first?;
        let peak = self.peak.0;
        Some(SeabedContact {
            contact_time_s: t,
            contact_speed_m_s: speed,
            peak_seabed_force_n: peak,
            peak_seabed_force_ratio: peak / submerged_weight_n,
        })
    }
}

/// Largest `|ω|` of the motors in `samples` [rad/s] (0 without a hydraulic drive).
pub fn max_motor_speed(samples: &[Sample]) -> f64 {
    samples
        .iter()
        .filter_map(|s| s.hydraulic.as_ref())
        .map(|h| h.motor_speed.abs())
        .fold(0.0, f64::max)
}

/// The first sample in seabed contact.
pub fn first_contact(samples: &[Sample]) -> Option<&Sample> {
    samples.iter().find(|s| s.seabed_force > 0.0)
}

/// Smallest heave peak-to-peak an efficiency is computed for [m]: below a micrometre the ratio
/// only measures the integrator's error.
pub const MIN_HEAVE_PP_M: f64 = 1e-6;

/// Compensation efficiency `η = 1 − pp(x)/pp(z)` (docs/model.md §9); undefined without heave.
pub fn compensation_efficiency(payload_pp: f64, heave_pp: f64) -> Measured {
    if heave_pp >= MIN_HEAVE_PP_M {
        Ok(1.0 - payload_pp / heave_pp)
    } else {
        Err(format!(
            "no heave in the window (peak-to-peak {heave_pp:.1e} m < {MIN_HEAVE_PP_M:.0e} m): nothing to compensate"
        ))
    }
}

/// Min, max and mean of one signal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub mean: f64,
}

impl Range {
    pub fn of(values: impl IntoIterator<Item = f64>) -> Range {
        let mut e = Extent::default();
        values.into_iter().for_each(|v| e.push(v));
        e.range()
    }
}

/// Heave and payload motion over the evaluation window, and the efficiency from them; each
/// absent, with the reason, when the run has no window (docs/model.md §9.2). Written flat into a summary.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowMetrics {
    pub window_start_s: Measured,
    pub heave_peak_to_peak_m: Measured,
    pub payload_peak_to_peak_m: Measured,
    pub compensation_efficiency: Measured,
}

impl WindowMetrics {
    /// η, when it could be computed.
    pub fn efficiency(&self) -> Option<f64> {
        self.compensation_efficiency.clone().ok()
    }
    /// Payload peak-to-peak in the window, when there is one [m].
    pub fn payload_pp(&self) -> Option<f64> {
        self.payload_peak_to_peak_m.clone().ok()
    }
    /// Heave peak-to-peak in the window, when there is one [m].
    pub fn heave_pp(&self) -> Option<f64> {
        self.heave_peak_to_peak_m.clone().ok()
    }
}

impl Serialize for WindowMetrics {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize_measured(
            s,
            &[
                ("window_start_s", &self.window_start_s),
                ("heave_peak_to_peak_m", &self.heave_peak_to_peak_m),
                ("payload_peak_to_peak_m", &self.payload_peak_to_peak_m),
                ("compensation_efficiency", &self.compensation_efficiency),
            ],
        )
    }
}

impl<'de> Deserialize<'de> for WindowMetrics {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let [
            window_start_s,
            heave_peak_to_peak_m,
            payload_peak_to_peak_m,
            compensation_efficiency,
        ] = deserialize_measured(
            d,
            [
                "window_start_s",
                "heave_peak_to_peak_m",
                "payload_peak_to_peak_m",
                "compensation_efficiency",
            ],
        )?;
        Ok(WindowMetrics {
            window_start_s,
            heave_peak_to_peak_m,
            payload_peak_to_peak_m,
            compensation_efficiency,
        })
    }
}

/// The metrics every run shares: heave and payload motion over the evaluation window, and the
/// wire, slip, drum-torque and seabed extremes over the whole run. Wire forces are the
/// tensions at the sections' upper ends, the largest along each (docs/model.md §9.2).
#[derive(Debug, Clone, PartialEq)]
pub struct RunMetrics {
    pub window: WindowMetrics,
    /// Upper-end tension of every section, section 0 = lead line at the drum.
    pub wire_tension_n: Vec<Range>,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    /// Smallest tension over its static value, over every section and the whole run
    /// (docs/model.md §9.2: never slack means ≥ 10 %).
    pub min_tension_ratio: f64,
    pub min_slip_margin: f64,
    pub max_drum_torque_nm: f64,
    pub peak_seabed_force_n: f64,
}

impl RunMetrics {
    /// From the samples alone, as a reader of `timeseries.csv` would compute them;
    /// `static_tension_n` is the static upper-end tension of every section.
    pub fn of(
        samples: &[Sample],
        duration_s: f64,
        heave_period_s: f64,
        window: Window,
        static_tension_n: &[f64],
    ) -> Self {
        let mut m = RunRecord::new(window, duration_s, heave_period_s);
        samples.iter().for_each(|s| m.push(s));
        m.finish(static_tension_n)
    }
}

/// [`RunMetrics`] fed one sample at a time: the window's start is known from the duration
/// (the last periods) or from first contact (after contact) before the samples it covers.
#[derive(Debug, Clone)]
pub struct RunRecord {
    window: Window,
    duration_s: f64,
    period_s: f64,
    contact: Contact,
    heave: Extent,
    payload: Extent,
    wire: Vec<Extent>,
    slip: Smallest,
    torque: Largest,
    seabed: Largest,
}

impl RunRecord {
    pub fn new(window: Window, duration_s: f64, period_s: f64) -> Self {
        RunRecord {
            window,
            duration_s,
            period_s,
            contact: Contact::default(),
            heave: Extent::default(),
            payload: Extent::default(),
            wire: Vec::new(),
            slip: Smallest(f64::INFINITY),
            torque: Largest(0.0),
            seabed: Largest(0.0),
        }
    }

    /// The first seabed contact and the peak force from it on.
    pub fn contact(&self) -> &Contact {
        &self.contact
    }

    /// The window's start so far: final for the last periods, and after first contact.
    fn start(&self) -> Measured {
        self.window
            .start_after(self.contact.time(), self.duration_s, self.period_s)
    }

    pub fn push(&mut self, s: &Sample) {
        self.contact.push(s);
        if let Ok(t0) = self.start()
            && s.t >= t0 - 1e-9
        {
            self.heave.push(s.heave);
            self.payload.push(s.payload);
        }
        if self.wire.is_empty() {
            self.wire = vec![Extent::default(); s.wire_tension.len()];
        }
        for (e, t) in self.wire.iter_mut().zip(&s.wire_tension) {
            e.push(*t);
        }
        self.slip.push(s.slip_margin);
        self.torque.push(s.drum_torque.abs());
        self.seabed.push(s.seabed_force);
    }

    /// The metrics; `static_tension_n` is the static upper-end tension of every section.
    pub fn finish(&self, static_tension_n: &[f64]) -> RunMetrics {
        let t0 = self.start();
        let pp = |e: &Extent| -> Measured { t0.clone().map(|_| e.peak_to_peak()) };
        let heave_pp = pp(&self.heave);
        let payload_pp = pp(&self.payload);
        let efficiency = match (&payload_pp, &heave_pp) {
            (Ok(x), Ok(z)) => compensation_efficiency(*x, *z),
            (Err(e), _) | (_, Err(e)) => Err(e.clone()),
        };
        let wire_tension_n: Vec<Range> = self.wire.iter().map(Extent::range).collect();
        let min_tension_ratio = wire_tension_n
            .iter()
            .zip(static_tension_n)
            .map(|(r, t)| if *t > 0.0 { r.min / t } else { 1.0 })
            .fold(f64::INFINITY, f64::min);
        RunMetrics {
            window: WindowMetrics {
                window_start_s: t0,
                heave_peak_to_peak_m: heave_pp,
                payload_peak_to_peak_m: payload_pp,
                compensation_efficiency: efficiency,
            },
            max_wire_force_n: wire_tension_n.iter().map(|r| r.max).fold(0.0, f64::max),
            min_wire_force_n: wire_tension_n
                .iter()
                .map(|r| r.min)
                .fold(f64::INFINITY, f64::min),
            min_tension_ratio: if min_tension_ratio.is_finite() {
                min_tension_ratio
            } else {
                1.0
            },
            wire_tension_n,
            min_slip_margin: self.slip.0,
            max_drum_torque_nm: self.torque.0,
            peak_seabed_force_n: self.seabed.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn efficiency_of_a_perfect_and_a_useless_compensator() {
        assert_eq!(compensation_efficiency(0.0, 2.0), Ok(1.0));
        assert_eq!(compensation_efficiency(2.0, 2.0), Ok(0.0));
        assert!(compensation_efficiency(0.0, 0.0).is_err());
        assert_eq!(peak_to_peak([1.0, -1.5, 0.3]), 2.5);
        assert_eq!(Window::LastPeriods.start(&[], 100.0, 10.0,), Ok(70.0));
        // Issue 8: a 5 s run has no 3 settled periods of a 10 s heave.
        assert!(Window::LastPeriods.start(&[], 5.0, 10.0).is_err());
        assert!(Window::AfterContact.start(&[], 40.0, 10.0).is_err());
    }
}
