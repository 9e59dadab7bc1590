//! The three families side by side: load case 1's compensation efficiency of the active,
//! passive and semi-active rig against the heave amplitude and across the wave band's periods,
//! each sized for the heave it runs (docs/model.md §15.5), and the families sized, simulated
//! and costed over their life for every sheave count, the cheapest that passes chosen
//! (docs/model.md §15.6).

use super::catalog::Catalog;
use super::cost::{LifeCycle, life_cycle};
use super::optimize::{Candidate, DesignPoint, NO_BEST_REASON, evaluate};
use super::sizing::drive_params;
use crate::params::{CompensatorKind, ControlMode, Params};
use crate::scenario::load_case::{self, LoadCase};
use crate::scenario::requirement::{Measured, measured_entries};
use crate::{Error, Result};
use rayon::prelude::*;
use serde::Serialize;

/// The heave amplitudes of the families' efficiency against amplitude [m]: from a calm sea's
/// to past the paper's "> ~4 m" (paper §1; docs/model.md §15.5).
pub const AMPLITUDES_M: [f64; 6] = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0];

/// The heave periods of the families' efficiency across the wave band [s]: the band of swell
/// and wind sea a vessel heaves in (docs/model.md §15.5).
pub const PERIODS_S: [f64; 6] = [5.0, 6.0, 8.0, 10.0, 12.0, 15.0];

/// The families of a comma list such as `active,passive,semi-active`, each at most once; bad
/// input names `key`, the argument it came from (`--families`, `families`).
pub fn parse_families(spec: &str, key: &str) -> Result<Vec<CompensatorKind>> {
    let allowed = || format!("a comma list of {}", CompensatorKind::NAMES.join(", "));
    let mut kinds = Vec::new();
    for item in spec.split(',').map(str::trim) {
        let kind = (CompensatorKind::ALL.iter().copied())
            .find(|k| k.name() == item)
            .ok_or_else(|| Error::invalid(key, format!("\"{item}\""), allowed()))?;
        if kinds.contains(&kind) {
            return Err(Error::invalid(
                key,
                format!("\"{item}\" twice"),
                format!("{}, each at most once", allowed()),
            ));
        }
        kinds.push(kind);
    }
    Ok(kinds)
}

/// Load case 1 of one family under one sinusoidal heave. Written as `family`, `amplitude_m`,
/// `period_s`, `hpu_mean_power_w` (with a drive) and `compensation_efficiency`, `null` with
/// `compensation_efficiency_reason` where there is none (docs/outputs.md §6).
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyPoint {
    pub kind: CompensatorKind,
    pub amplitude_m: f64,
    pub period_s: f64,
    /// η, or why there is none (no drive in the catalogue for the heave, a window too short).
    pub compensation_efficiency: Measured,
    /// HPU mean power over the evaluation window [W], with a drive.
    pub hpu_mean_power_w: Option<f64>,
}

impl Serialize for FamilyPoint {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(None)?;
        map.serialize_entry("family", self.kind.name())?;
        map.serialize_entry("amplitude_m", &self.amplitude_m)?;
        map.serialize_entry("period_s", &self.period_s)?;
        if let Some(w) = self.hpu_mean_power_w {
            map.serialize_entry("hpu_mean_power_w", &w)?;
        }
        measured_entries(
            &mut map,
            &[("compensation_efficiency", &self.compensation_efficiency)],
        )?;
        map.end()
    }
}

/// Load case 1's efficiency of every family over a sweep of the heave (its amplitude or its
/// period) on one sheave count.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EfficiencySweep {
    pub sheaves: u32,
    /// Family-major, in the order of the families asked for, each over the sweep.
    pub points: Vec<FamilyPoint>,
}

/// The compensation efficiency of an undamped gas spring of natural period `spring_period_s`
/// under a heave of `heave_period_s`, `1 − 1/((T/T_w)² − 1)`, where it isolates at all
/// (`(T/T_w)² > 2`, docs/model.md §15.5).
pub fn lossless_spring_efficiency(spring_period_s: f64, heave_period_s: f64) -> Option<f64> {
    let r2 = (spring_period_s / heave_period_s).powi(2);
    (r2 > 2.0).then(|| 1.0 - 1.0 / (r2 - 1.0))
}

/// The stroke a compensator needs for heave amplitude `a`: the configured one, or the design
/// heave `2a` with a fifth to spare when that is longer (docs/model.md §15.2).
pub fn stroke_for(p: &Params, amplitude_m: f64) -> f64 {
    p.compensator.stroke_m.max(2.4 * amplitude_m)
}

/// Load case 1 of `sheaves` for every family of `kinds` at every heave amplitude of
/// `amplitudes` [m], at `[heave]`'s period.
pub fn efficiency_by_amplitude(
    p: &Params,
    catalog: &Catalog,
    sheaves: u32,
    kinds: &[CompensatorKind],
    amplitudes: &[f64],
) -> Vec<FamilyPoint> {
    let period = 1.0 / p.heave.frequency_hz;
    let heaves: Vec<(f64, f64)> = amplitudes.iter().map(|&a| (a, period)).collect();
    efficiency_under(p, catalog, sheaves, kinds, &heaves)
}

/// Load case 1 of `sheaves` for every family of `kinds` at every heave period of `periods`
/// [s], at `[heave]`'s amplitude.
pub fn efficiency_by_period(
    p: &Params,
    catalog: &Catalog,
    sheaves: u32,
    kinds: &[CompensatorKind],
    periods: &[f64],
) -> Vec<FamilyPoint> {
    let heaves: Vec<(f64, f64)> = periods.iter().map(|&t| (p.heave.amplitude_m, t)).collect();
    efficiency_under(p, catalog, sheaves, kinds, &heaves)
}

/// Load case 1 of every family of `kinds` under every heave `(amplitude [m], period [s])`,
/// in parallel, each design sized for the heave it runs (drive and compensator stroke) and the
/// run as long in periods as the configured one is in `[heave]`'s, so that its evaluation
/// window holds as many periods.
fn efficiency_under(
    p: &Params,
    catalog: &Catalog,
    sheaves: u32,
    kinds: &[CompensatorKind],
    heaves: &[(f64, f64)],
) -> Vec<FamilyPoint> {
    let runs: Vec<(CompensatorKind, f64, f64)> = (kinds.iter())
        .flat_map(|&kind| heaves.iter().map(move |&(a, t)| (kind, a, t)))
        .collect();
    // A point scaled past the key's range runs the longest load case 1 it allows rather than
    // fail on a value nobody set.
    let longest = Params::upper_bound("load_cases.heave_duration_s")
        .expect("load_cases.heave_duration_s is a real key");
    runs.par_iter()
        .map(|&(kind, a, t)| {
            let mut q = p.clone();
            q.compensator.kind = kind;
            q.heave.amplitude_m = a;
            q.heave.frequency_hz = 1.0 / t;
            q.load_cases.heave_duration_s =
                (p.load_cases.heave_duration_s * t * p.heave.frequency_hz).min(longest);
            q.compensator.stroke_m = stroke_for(p, a);
            let summary = q
                .validate()
                .and_then(|_| drive_params(&q, catalog, sheaves))
                .and_then(|q| load_case::summary(&q, sheaves, LoadCase::Heave, None));
            let (compensation_efficiency, hpu_mean_power_w) = match summary {
                Ok(s) => (
                    s.window.compensation_efficiency.clone(),
                    s.energy.map(|e| e.hpu_mean_power_w),
                ),
                Err(e) => (Err(e.to_string()), None),
            };
            FamilyPoint {
                kind,
                amplitude_m: a,
                period_s: t,
                compensation_efficiency,
                hpu_mean_power_w,
            }
        })
        .collect()
}

/// One family's candidate of a three-family optimization (docs/model.md §15.6): the chain of
/// [`evaluate`] and its life-cycle cost.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamilyCandidate {
    pub family: CompensatorKind,
    #[serde(flatten)]
    pub candidate: Candidate,
    /// Components and energy over the service life, when both load cases ran.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub life_cycle: Option<LifeCycle>,
}

/// The families side by side: every family's candidate per sheave count and the cheapest over
/// its life that passes every requirement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamiliesOptimization {
    pub candidates: Vec<FamilyCandidate>,
    /// Index of the winner in `candidates`.
    pub best: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_reason: Option<&'static str>,
}

/// Size and simulate every family of `kinds` for every sheave count of `sheaves` (LC1 and LC2,
/// under `mode`), cost each over its life, and pick the cheapest that passes
/// (docs/model.md §15.6). `progress` is called once per finished candidate.
pub fn optimize_families(
    p: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
    kinds: &[CompensatorKind],
    mode: ControlMode,
    progress: &(dyn Fn() + Sync),
) -> FamiliesOptimization {
    let jobs: Vec<(CompensatorKind, u32)> = kinds
        .iter()
        .flat_map(|&k| sheaves.iter().map(move |&n| (k, n)))
        .collect();
    let mut candidates: Vec<FamilyCandidate> = jobs
        .par_iter()
        .map(|&(family, n)| {
            let mut q = p.clone();
            q.compensator.kind = family;
            let point = DesignPoint {
                sheaves: n,
                drum: None,
                gear_ratio: None,
            };
            let candidate = evaluate(&q, catalog, &point, mode);
            let life_cycle = match (&candidate.cost, &candidate.lc1) {
                (Some(c), Some(lc1)) => lc1
                    .hpu_mean_power_w
                    .map(|w| life_cycle(&p.cost, c.total, w)),
                _ => None,
            };
            progress();
            FamilyCandidate {
                family,
                candidate,
                life_cycle,
            }
        })
        .collect();
    let total = |c: &FamilyCandidate| c.life_cycle.map_or(f64::INFINITY, |l| l.total);
    let best = (0..candidates.len())
        .filter(|&i| candidates[i].candidate.feasible && candidates[i].life_cycle.is_some())
        .min_by(|&a, &b| total(&candidates[a]).total_cmp(&total(&candidates[b])));
    let best_total = best.map(|i| total(&candidates[i]));
    for (i, c) in candidates.iter_mut().enumerate() {
        c.candidate.verdict = if Some(i) == best {
            "cheapest over its life of the candidates that pass every requirement".into()
        } else if let Some(why) = &c.candidate.failure {
            why.clone()
        } else if !c.candidate.feasible {
            let failed: Vec<&str> = c
                .candidate
                .requirements
                .iter()
                .filter(|(_, r)| !r.pass)
                .map(|(k, _)| k.as_str())
                .collect();
            format!("fails {}", failed.join(", "))
        } else {
            format!(
                "passes, but costs {:.2} more over its life",
                total(c) - best_total.unwrap_or(f64::NAN)
            )
        };
    }
    FamiliesOptimization {
        best_reason: best.is_none().then_some(NO_BEST_REASON),
        candidates,
        best,
    }
}
