//! The lift-planning criteria (docs/plan.md §1) and the responses they judge, recorded online:
//! the fall of tension below static (slack), the dynamic amplification (DAF), the line's and
//! the rig wire's capacity, snap loads and the contact speed at landing. A single record
//! judges them on its own extremes; a seed sweep (`design::plan`) on their most probable
//! maxima over many records.

use super::requirement::{Measured, Requirement};
use crate::Result;
use crate::extremes::rayleigh_mpm;
use crate::mechanics::hydro::PayloadHydro;
use crate::params::Params;
use crate::plant::{Plant, Sample};
use serde::{Deserialize, Serialize};

/// The statistic a single record's criteria are judged on.
pub const RECORD_STATISTIC: &str = "largest of the record";

/// One response's statistics over a record (docs/plan.md §2): its largest value, the mean and
/// standard deviation of its deviation from the static level, the zero up-crossing period of
/// that deviation and the Rayleigh most probable maximum from them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseStats {
    pub max: f64,
    pub mean: f64,
    pub std: f64,
    /// Record length over the up-crossings of the mean; absent without a crossing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub zero_crossing_period_s: Option<f64>,
    /// `mean + σ sqrt(2 ln(T/Tz))` (docs/plan.md §2), or why it cannot be given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rayleigh_mpm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rayleigh_mpm_reason: Option<String>,
}

/// The static tensions the weight tolerance scales (docs/plan.md §1): the lift line's at the
/// hook, with a line, and the largest of the rig wire's sections [N]. They do not depend on
/// the sea: every record of a phase has the same.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StaticTensions {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub static_hook_tension_n: Option<f64>,
    pub static_wire_tension_n: f64,
}

/// The responses of a record the criteria judge (docs/plan.md §1), while the payload hangs
/// free (until first seabed contact).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Responses {
    #[serde(flatten)]
    pub statics: StaticTensions,
    /// Fall of tension below static over static, at the payload's end of the lift line (without
    /// a line: the largest of every rig wire section) [-].
    pub slack_share: ResponseStats,
    /// Tension over static at the hook (without a line: the largest of every section) [-].
    pub dynamic_amplification: ResponseStats,
    /// Tension at the hook end of the lift line [N], with a line.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hook_tension_n: Option<ResponseStats>,
    /// Largest upper-end tension of the rig's wire sections [N].
    pub wire_tension_n: ResponseStats,
    /// `|x − x_ref|` of the payload [m].
    pub payload_excursion_m: ResponseStats,
    /// `|valve stroke|` [-] (1 = full stroke).
    pub valve_stroke: ResponseStats,
    /// Re-tensionings after the line (without a line: a wire section) went slack.
    pub snap_events: usize,
}

/// The lift line at rest: its static tension at the hook and at the payload [N], and the
/// payload's hydrodynamics, whose net load follows its submergence.
#[derive(Debug, Clone)]
struct LineStatics {
    top: f64,
    payload_end: f64,
    hydro: PayloadHydro,
}

/// The static levels a record's responses are measured from.
#[derive(Debug, Clone)]
struct Statics {
    /// Every wire section's static upper-end tension, and the largest of them [N].
    wire: Vec<f64>,
    wire_max: f64,
    line: Option<LineStatics>,
}

/// One response fed sample by sample.
#[derive(Debug, Clone, Default)]
struct Channel {
    max: f64,
    sum: f64,
    sum_sq: f64,
    n: usize,
    up_crossings: usize,
    above: Option<bool>,
}

impl Channel {
    fn new() -> Self {
        Channel {
            max: f64::NEG_INFINITY,
            ..Channel::default()
        }
    }

    /// `value` the extreme counts and `deviation` from the static level the statistics use.
    fn push(&mut self, value: f64, deviation: f64) {
        self.max = self.max.max(value);
        self.sum += deviation;
        self.sum_sq += deviation * deviation;
        self.n += 1;
        // Crossings of the running mean: a response whose mean sits off its static level
        // (drag, a mean offset of the reference) still crosses once per cycle.
        let above = deviation > self.sum / self.n as f64;
        if self.above == Some(false) && above {
            self.up_crossings += 1;
        }
        self.above = Some(above);
    }

    /// The statistics over a record of `record_s`; `level` is added back to the mean, and a
    /// two-sided response (a magnitude) counts both crossings (docs/plan.md §2).
    fn finish(&self, level: f64, record_s: f64, two_sided: bool) -> ResponseStats {
        let n = self.n.max(1) as f64;
        let mean = self.sum / n;
        let std = (self.sum_sq / n - mean * mean).max(0.0).sqrt();
        let crossings = self.up_crossings * if two_sided { 2 } else { 1 };
        let tz = (crossings > 0).then(|| record_s / crossings as f64);
        let centre = if two_sided { 0.0 } else { level + mean };
        let rayleigh: Measured = match tz {
            None => Err("the response never crossed its mean".into()),
            Some(tz) => rayleigh_mpm(std, record_s, tz)
                .map(|m| centre + m)
                .map_err(|e| e.to_string()),
        };
        ResponseStats {
            max: if self.n == 0 { level } else { self.max },
            mean: level + mean,
            std,
            zero_crossing_period_s: tz,
            rayleigh_mpm: rayleigh.as_ref().ok().copied(),
            rayleigh_mpm_reason: rayleigh.err(),
        }
    }
}

/// [`Responses`] fed one sample at a time.
#[derive(Debug, Clone)]
pub struct ResponseRecord {
    statics: Statics,
    slack: Channel,
    daf: Channel,
    hook: Channel,
    wire: Channel,
    excursion: Channel,
    stroke: Channel,
    slack_now: bool,
    snaps: usize,
    landed: bool,
    first_s: Option<f64>,
    last_s: f64,
}

impl ResponseRecord {
    pub fn new(plant: &Plant) -> Result<Self> {
        let rig = &plant.rig;
        let wire = rig.static_tensions()?;
        Ok(ResponseRecord {
            statics: Statics {
                wire_max: wire.iter().copied().fold(f64::MIN, f64::max),
                wire,
                line: rig.lift.as_ref().map(|l| LineStatics {
                    top: l.static_tension[0],
                    payload_end: l.static_tension[l.nodes() - 1],
                    hydro: l.payload,
                }),
            },
            slack: Channel::new(),
            daf: Channel::new(),
            hook: Channel::new(),
            wire: Channel::new(),
            excursion: Channel::new(),
            stroke: Channel::new(),
            slack_now: false,
            snaps: 0,
            landed: false,
            first_s: None,
            last_s: 0.0,
        })
    }

    /// Responses while the payload hangs free: from the first seabed contact on the payload
    /// is landed, and its tension's fall is the landing's purpose, not slack.
    pub fn push(&mut self, s: &Sample) {
        if self.landed || s.seabed_force > 0.0 {
            self.landed = true;
            return;
        }
        self.first_s.get_or_insert(s.t);
        self.last_s = s.t;
        let (low_share, high_ratio, slack) = match (&s.line, &self.statics.line) {
            (Some(l), Some(at_rest)) => {
                // The static tension follows the payload's submergence (the splash zone): the
                // payload's end carries its submerged weight, the hook that change too.
                let payload_static = at_rest.hydro.submerged_weight(l.submerged);
                let top_static = at_rest.top + payload_static - at_rest.payload_end;
                self.hook.push(l.top_tension, l.top_tension - top_static);
                (
                    1.0 - l.payload_tension / payload_static,
                    l.top_tension / top_static,
                    l.payload_tension <= 0.0,
                )
            }
            _ => {
                let (mut low, mut high) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
                for (t, t0) in s.wire_tension.iter().zip(&self.statics.wire) {
                    low = low.max(1.0 - t / t0);
                    high = high.max(t / t0);
                }
                (low, high, low >= 1.0)
            }
        };
        self.slack.push(low_share, low_share);
        self.daf.push(high_ratio, high_ratio - 1.0);
        let wire_max = s.wire_tension.iter().copied().fold(f64::MIN, f64::max);
        self.wire.push(wire_max, wire_max - self.statics.wire_max);
        let reference = s.control.map_or(0.0, |c| c.payload_ref);
        let residual = s.payload - reference;
        self.excursion.push(residual.abs(), residual);
        if let Some(h) = &s.hydraulic {
            self.stroke.push(h.valve_stroke.abs(), h.valve_stroke);
        }
        if self.slack_now && !slack {
            self.snaps += 1;
        }
        self.slack_now = slack;
    }

    /// The statistics of everything pushed.
    pub fn finish(&self) -> Responses {
        let record_s = self.first_s.map_or(0.0, |t0| self.last_s - t0);
        let top = self.statics.line.as_ref().map(|l| l.top);
        Responses {
            statics: StaticTensions {
                static_hook_tension_n: top,
                static_wire_tension_n: self.statics.wire_max,
            },
            slack_share: self.slack.finish(0.0, record_s, false),
            dynamic_amplification: self.daf.finish(1.0, record_s, false),
            hook_tension_n: top.map(|top| self.hook.finish(top, record_s, false)),
            wire_tension_n: self.wire.finish(self.statics.wire_max, record_s, false),
            payload_excursion_m: self.excursion.finish(0.0, record_s, true),
            valve_stroke: self.stroke.finish(0.0, record_s, true),
            snap_events: self.snaps,
        }
    }
}

/// The values the criteria judge: a record's extremes or the most probable maxima over seeds.
#[derive(Debug, Clone, PartialEq)]
pub struct Judged {
    pub slack_share: Measured,
    pub dynamic_amplification: Measured,
    pub hook_tension_n: Option<Measured>,
    pub wire_tension_n: Measured,
    pub snap_events: Option<f64>,
    pub contact_speed_m_s: Option<Measured>,
}

impl Judged {
    /// A record's own extremes, with LC2's contact speed when it landed.
    pub fn record(r: &Responses, contact_speed_m_s: Option<Measured>) -> Judged {
        let line = r.hook_tension_n.is_some();
        Judged {
            slack_share: Ok(r.slack_share.max),
            dynamic_amplification: Ok(r.dynamic_amplification.max),
            hook_tension_n: r.hook_tension_n.as_ref().map(|h| Ok(h.max)),
            wire_tension_n: Ok(r.wire_tension_n.max),
            snap_events: line.then_some(r.snap_events as f64),
            contact_speed_m_s,
        }
    }
}

/// The criteria of docs/plan.md §1, each `{limit, value, pass, reason}`, and the statistic
/// they were judged on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Criteria {
    /// "largest of the record", or the most probable maximum over N seeds.
    pub statistic: String,
    /// Slack: the fall of tension below static over the minimum static weight
    /// `(1 − tol) F_static`, at most `criteria.max_hydrodynamic_share`.
    pub slack: Requirement,
    /// DAF: the largest tension over static, at most `criteria.design_daf`.
    pub dynamic_amplification: Requirement,
    /// The lift line's largest tension at the maximum static weight `(1 + tol) F_static`,
    /// within its MBL over its safety factor.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line_capacity_n: Option<Requirement>,
    /// The rig wire's largest tension at the maximum static weight, within its MBL over its
    /// safety factor.
    pub wire_capacity_n: Requirement,
    /// No snap load: no re-tensioning after a slack interval.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub snap_events: Option<Requirement>,
    /// Landing: the contact speed within `load_cases.max_landing_speed_m_s`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_speed_m_s: Option<Requirement>,
}

impl Criteria {
    /// `values` judged against `p`'s limits (docs/plan.md §1), the weight tolerance scaling
    /// the static tensions `statics`.
    pub fn judge(
        p: &Params,
        values: &Judged,
        statics: StaticTensions,
        statistic: impl Into<String>,
    ) -> Criteria {
        let (static_hook_n, static_wire_n) =
            (statics.static_hook_tension_n, statics.static_wire_tension_n);
        let c = &p.criteria;
        let tol = c.weight_tolerance;
        let shift = |m: &Measured, static_n: f64| m.clone().map(|v| v + tol * static_n);
        Criteria {
            statistic: statistic.into(),
            slack: Requirement::at_most(
                values.slack_share.clone().map(|s| s / (1.0 - tol)),
                c.max_hydrodynamic_share,
            )
            .explained("slack: the tension falls below static by more than allowed"),
            dynamic_amplification: Requirement::at_most(
                &values.dynamic_amplification,
                c.design_daf,
            )
            .explained("the dynamic amplification exceeds the rigging's design factor"),
            line_capacity_n: values
                .hook_tension_n
                .as_ref()
                .zip(static_hook_n)
                .map(|(m, s)| {
                    Requirement::at_most(
                        shift(m, s),
                        p.line.min_breaking_load_n / p.line.design_safety_factor,
                    )
                    .explained("the lift line exceeds its MBL over its safety factor")
                }),
            wire_capacity_n: Requirement::at_most(
                shift(&values.wire_tension_n, static_wire_n),
                p.wire.min_breaking_load_n / p.wire.design_safety_factor,
            )
            .explained("the rig's wire exceeds its MBL over its safety factor"),
            snap_events: values.snap_events.map(|n| {
                Requirement::at_most(n, 0.0)
                    .explained("snap loads: the line re-tensioned after going slack")
            }),
            contact_speed_m_s: values.contact_speed_m_s.as_ref().map(|m| {
                Requirement::at_most(m, p.load_cases.max_landing_speed_m_s)
                    .explained("lands too fast")
            }),
        }
    }

    /// Every criterion that applies, by name.
    pub fn entries(&self) -> Vec<(&'static str, &Requirement)> {
        let mut all = vec![
            ("slack", &self.slack),
            ("dynamic_amplification", &self.dynamic_amplification),
        ];
        all.extend(
            self.line_capacity_n
                .as_ref()
                .map(|r| ("line_capacity_n", r)),
        );
        all.push(("wire_capacity_n", &self.wire_capacity_n));
        all.extend(self.snap_events.as_ref().map(|r| ("snap_events", r)));
        all.extend(
            self.contact_speed_m_s
                .as_ref()
                .map(|r| ("contact_speed_m_s", r)),
        );
        all
    }

    /// The failed criteria, each with value and limit or the reason.
    pub fn failures(&self) -> Vec<String> {
        super::requirement::failures(self.entries())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sinusoid `L + A sin(2πt/T)` over 100 periods: its largest value `L + A`, standard
    /// deviation `A/√2`, zero-crossing period `T`, and the Rayleigh estimate the formula gives
    /// from them (docs/plan.md §2).
    #[test]
    fn a_sinusoid_gives_its_amplitude_deviation_and_period() {
        let (level, a, period, dt) = (5.0, 2.0, 8.0, 0.01);
        let record = |periods: f64| {
            let mut c = Channel::new();
            let n = (periods * period / dt) as usize;
            for i in 0..=n {
                let v = level + a * (2.0 * std::f64::consts::PI * i as f64 * dt / period).sin();
                c.push(v, v - level);
            }
            c.finish(level, n as f64 * dt, false)
        };
        let s = record(100.0);
        assert!((s.max - (level + a)).abs() < 1e-6, "{}", s.max);
        assert!((s.std / (a / 2f64.sqrt()) - 1.0).abs() < 1e-3, "{}", s.std);
        let tz = s.zero_crossing_period_s.unwrap();
        assert!((tz / period - 1.0).abs() < 0.01, "{tz}");
        let expected = level + s.std * (2.0 * (100.0 * period / tz).ln()).sqrt();
        assert!((s.rayleigh_mpm.unwrap() - expected).abs() < 1e-9);
        // A record shorter than 10 zero-crossing periods has no Rayleigh estimate, and says so.
        let short = record(5.0);
        assert!(short.rayleigh_mpm.is_none());
        assert!(short.rayleigh_mpm_reason.unwrap().contains("zero-crossing"));
    }

    /// The criteria's arithmetic (docs/plan.md §1): the slack share over the minimum static
    /// weight, the capacity at the maximum static weight, and a failing criterion's reason.
    #[test]
    fn criteria_scale_by_the_weight_tolerance() {
        let p = Params::default();
        let statics = StaticTensions {
            static_hook_tension_n: Some(90e3),
            static_wire_tension_n: 40e3,
        };
        let judged = Judged {
            slack_share: Ok(0.45),
            dynamic_amplification: Ok(1.2),
            hook_tension_n: Some(Ok(100e3)),
            wire_tension_n: Ok(50e3),
            snap_events: Some(0.0),
            contact_speed_m_s: Some(Ok(0.2)),
        };
        let c = Criteria::judge(&p, &judged, statics, "test");
        let tol = p.criteria.weight_tolerance;
        assert_eq!(c.slack.value, Some(0.45 / (1.0 - tol)));
        assert!(c.slack.pass && c.dynamic_amplification.pass);
        let line = c.line_capacity_n.as_ref().unwrap();
        assert_eq!(line.value, Some(100e3 + tol * 90e3));
        assert_eq!(
            line.limit,
            p.line.min_breaking_load_n / p.line.design_safety_factor
        );
        assert_eq!(c.wire_capacity_n.value, Some(50e3 + tol * 40e3));
        let contact = c.contact_speed_m_s.as_ref().unwrap();
        assert!(!contact.pass && contact.reason.as_deref() == Some("lands too fast"));
        assert_eq!(c.failures().len(), 1, "{:?}", c.failures());
        let slack = Judged {
            slack_share: Ok(0.9),
            ..judged
        };
        let c = Criteria::judge(&p, &slack, statics, "test");
        assert!(!c.slack.pass, "0.9 / 0.95 > 0.9");
    }
}
