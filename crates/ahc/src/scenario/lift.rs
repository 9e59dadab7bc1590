//! The phases of a subsea lift (docs/model.md §13.3): in air, through the splash zone, at the
//! stations of the water column, landing at depth — each one load case on the configured rig
//! with a lift line whose length puts the payload where the phase starts — and the lift line's
//! own metrics.

use super::metrics::Range;
use super::online::{Deviation, Extent};
use crate::mechanics::Lift;
use crate::params::Params;
use crate::plant::Sample;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Secant steps that find a line length: the stretch is a small share of it, so the rest
/// elevation is nearly linear in the length and a few steps settle it to a micrometre.
const LENGTH_STEPS: usize = 12;

/// One phase of a lift.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "phase", rename_all = "kebab-case")]
pub enum Phase {
    /// Hanging in air under the hook, its bottom `lift.clearance_m` above the water.
    InAir,
    /// Lowered from in air until its top is `lift.clearance_m` under the water, at
    /// `lift.splash_speed_m_s`.
    Splash,
    /// Held with its bottom `depth_m` below the mean water level.
    Station { depth_m: f64 },
    /// Lowered from `lift.landing_height_m` above the seabed onto it (LC2 at depth).
    Landing,
}

impl Phase {
    /// A short name for tables: `in-air`, `splash`, `station 1000 m`, `landing`.
    pub fn label(&self) -> String {
        match self {
            Phase::InAir => "in-air".into(),
            Phase::Splash => "splash".into(),
            Phase::Station { depth_m } => format!("station {depth_m} m"),
            Phase::Landing => "landing".into(),
        }
    }

    /// Elevation of the payload's bottom at the phase's start [m above the mean water level].
    pub fn start_bottom(&self, p: &Params) -> f64 {
        match self {
            Phase::InAir | Phase::Splash => p.lift.clearance_m,
            Phase::Station { depth_m } => -depth_m,
            Phase::Landing => -p.environment.water_depth_m + p.lift.landing_height_m,
        }
    }

    /// `p` with the lift line whose length puts the payload's bottom where the phase starts,
    /// at rest below the hook.
    pub fn params(&self, p: &Params) -> Result<Params> {
        if let Phase::Station { depth_m } = self
            && !(*depth_m > 0.0 && *depth_m < p.environment.water_depth_m)
        {
            return Err(Error::invalid(
                "depths",
                depth_m,
                format!(
                    "a station below the water and above the seabed: 0 < depth < \
                     environment.water_depth_m = {} m",
                    p.environment.water_depth_m
                ),
            ));
        }
        let mut q = p.clone();
        q.line.length_m = line_length_for(p, self.start_bottom(p))?;
        Ok(q)
    }
}

/// The unstretched line length that rests the payload's bottom at elevation `bottom_z`: the
/// rest state of [`Lift::new`] solved for it by secant steps.
pub fn line_length_for(p: &Params, bottom_z: f64) -> Result<f64> {
    let hook = p.environment.hook_height_m;
    let first = hook - bottom_z - p.payload.height_m;
    if first <= 0.0 {
        return Err(Error::invalid(
            "environment.hook_height_m",
            hook,
            format!(
                "a hook above the payload's top at the phase's start ({:.2} m)",
                bottom_z + p.payload.height_m
            ),
        ));
    }
    let bottom_of = |length: f64| -> Result<f64> {
        let mut q = p.clone();
        q.line.length_m = length;
        // The search may try a line that reaches the seabed; only the rest elevation counts.
        q.environment.water_depth_m = f64::MAX;
        let lift = Lift::new(&q)?.expect("a positive length gives a line");
        Ok(lift.rest[lift.nodes()] - lift.payload.height)
    };
    let (mut a, mut fa) = (first, bottom_of(first)? - bottom_z);
    let mut b = first - fa;
    for _ in 0..LENGTH_STEPS {
        let fb = bottom_of(b)? - bottom_z;
        if fb.abs() < 1e-9 || fb == fa {
            break;
        }
        let next = b - fb * (b - a) / (fb - fa);
        (a, fa, b) = (b, fb, next);
    }
    Ok(b)
}

/// The lift line's metrics over a record (docs/model.md §13.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineMetrics {
    /// Tension at the hook and at the payload, over the record [N], and at rest.
    pub top_tension_n: Range,
    pub payload_tension_n: Range,
    pub static_top_tension_n: f64,
    pub static_payload_tension_n: f64,
    /// Smallest payload tension over its static value.
    pub min_payload_tension_ratio: f64,
    /// Times the payload's end went slack (tension 0), and the re-tensionings after them
    /// (snap loads) with the largest tension within a second of one [N].
    pub slack_events: usize,
    pub snap_events: usize,
    pub max_snap_tension_n: f64,
    /// Significant (4σ) motion of the hook and of the payload about the reference, and their
    /// ratio.
    pub hook_significant_m: f64,
    pub payload_significant_m: f64,
    pub payload_over_hook: f64,
}

impl LineMetrics {
    /// The line's metrics of `samples` (those with line data), `None` without a line.
    pub fn of(samples: &[Sample], lift: Option<&Lift>) -> Option<LineMetrics> {
        let mut r = LineRecord::default();
        samples.iter().for_each(|s| r.push(s));
        r.finish(lift)
    }
}

/// [`LineMetrics`] fed one sample at a time; a snap's peak is followed for the second after
/// the line re-tensions, so only the snaps of the last second are open.
#[derive(Debug, Clone, Default)]
pub struct LineRecord {
    previous: Option<f64>,
    slack_events: usize,
    /// Re-tensioning times and the largest payload tension since each, within a second.
    open: Vec<(f64, f64)>,
    snaps: Vec<f64>,
    top: Extent,
    payload_tension: Extent,
    hook: Deviation,
    payload: Deviation,
}

impl LineRecord {
    /// Room reserved for `expected` line samples.
    pub fn with_capacity(expected: usize) -> Self {
        LineRecord {
            hook: Deviation::with_capacity(expected),
            payload: Deviation::with_capacity(expected),
            ..LineRecord::default()
        }
    }

    pub fn push(&mut self, s: &Sample) {
        let Some(l) = &s.line else {
            return;
        };
        let is = l.payload_tension;
        if let Some(was) = self.previous {
            if was > 0.0 && is <= 0.0 {
                self.slack_events += 1;
            }
            if was <= 0.0 && is > 0.0 {
                self.open.push((s.t, 0.0));
            }
        }
        self.previous = Some(is);
        let (done, open): (Vec<_>, Vec<_>) =
            self.open.drain(..).partition(|(t0, _)| s.t > t0 + 1.0);
        self.snaps.extend(done.into_iter().map(|(_, peak)| peak));
        self.open = open
            .into_iter()
            .map(|(t0, peak)| (t0, f64::max(peak, is)))
            .collect();
        self.top.push(l.top_tension);
        self.payload_tension.push(is);
        // Motions about the reference: a descent is not a payload's motion.
        let reference = s.control.map_or(0.0, |c| c.payload_ref);
        self.hook.push(l.hook - reference);
        self.payload.push(s.payload - reference);
    }

    /// The metrics, `None` without a line or without line samples.
    pub fn finish(&self, lift: Option<&Lift>) -> Option<LineMetrics> {
        let lift = lift?;
        if self.hook.is_empty() {
            return None;
        }
        let static_payload = lift.static_tension[lift.nodes() - 1];
        let snaps: Vec<f64> = (self.snaps.iter().copied())
            .chain(self.open.iter().map(|(_, peak)| *peak))
            .collect();
        let significant = |d: &Deviation| 4.0 * d.mean_std().1;
        let hook = significant(&self.hook);
        let payload = significant(&self.payload);
        let payload_tension = self.payload_tension.range();
        Some(LineMetrics {
            top_tension_n: self.top.range(),
            min_payload_tension_ratio: payload_tension.min / static_payload,
            payload_tension_n: payload_tension,
            static_top_tension_n: lift.static_tension[0],
            static_payload_tension_n: static_payload,
            slack_events: self.slack_events,
            snap_events: snaps.len(),
            max_snap_tension_n: snaps.iter().copied().fold(0.0, f64::max),
            hook_significant_m: hook,
            payload_significant_m: payload,
            payload_over_hook: if hook > 0.0 { payload / hook } else { 0.0 },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The solved length rests the payload's bottom where each phase starts, within 1e-6 m; a
    /// station outside the water column is refused.
    #[test]
    fn each_phase_starts_where_it_says() {
        let mut p = Params::default();
        p.payload.mass_kg = 100e3;
        p.payload.volume_m3 = 12.5;
        p.payload.height_m = 2.5;
        p.environment.water_depth_m = 3000.0;
        for phase in [
            Phase::InAir,
            Phase::Station { depth_m: 100.0 },
            Phase::Station { depth_m: 2000.0 },
            Phase::Landing,
        ] {
            let q = phase.params(&p).unwrap();
            let lift = Lift::new(&q).unwrap().unwrap();
            let bottom = lift.rest[lift.nodes()] - lift.payload.height;
            assert!(
                (bottom - phase.start_bottom(&p)).abs() < 1e-6,
                "{phase:?}: {bottom}"
            );
        }
        assert!(Phase::Station { depth_m: 3500.0 }.params(&p).is_err());
        assert!(Phase::Station { depth_m: -1.0 }.params(&p).is_err());
    }
}
