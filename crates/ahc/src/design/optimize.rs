//! Design optimization (paper §6.1–6.2, Table 4; docs/model.md §8.3): every candidate is dimensioned, sized
//! from the catalogues, given its derived controller gains and *simulated* in LC1 and LC2 before
//! its cost counts; the cheapest candidate that passes every requirement wins. Candidates run in
//! parallel (rayon); results keep the candidates' order, so they do not depend on thread count.

use super::catalog::Catalog;
use super::compensator::size_compensator;
use super::cost::{Cost, cost};
use super::shard::Shard;
use super::sizing::{HydraulicSizing, duty_params, size};
use super::statics::static_design;
use crate::params::{ControlMode, Params};
use crate::scenario::load_case::{self, Landing, LoadCase};
use crate::scenario::metrics::WindowMetrics;
use crate::scenario::requirement::Requirement;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeMap;

/// One point of the design space: sheave count, and optionally a catalogue drum and a gear
/// ratio the sizing must use (otherwise the config's drum and the cheapest ratio).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignPoint {
    pub sheaves: u32,
    /// Absent: the config's drum.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drum: Option<String>,
    /// Absent: the cheapest ratio the sizing finds.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gear_ratio: Option<f64>,
}

/// What a load-case run says about a candidate (deterministic fields only: no wall times).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseResult {
    /// Efficiency and motion over the case's evaluation window (docs/model.md §9.2).
    #[serde(flatten)]
    pub window: WindowMetrics,
    /// LC2's touchdown metrics.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub landing: Option<Landing>,
    pub peak_seabed_force_n: f64,
    pub max_wire_force_n: f64,
    pub min_wire_force_n: f64,
    /// Mean fall force and mean drum torque over the evaluation window (paper Table 3,
    /// "simulated").
    pub mean_fall_force_n: f64,
    pub mean_drum_torque_nm: f64,
    pub max_valve_stroke: f64,
    pub max_pressure_difference_pa: f64,
    /// The HPU's mean power (docs/model.md §15.4) [W].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hpu_mean_power_w: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hpu_peak_power_w: Option<f64>,
    pub steps: u64,
}

/// A candidate after the whole chain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Candidate {
    #[serde(flatten)]
    pub point: DesignPoint,
    pub drum_diameter_m: f64,
    pub static_fall_force_n: f64,
    pub static_drum_torque_nm: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sizing: Option<HydraulicSizing>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost: Option<Cost>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lc1: Option<CaseResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lc2: Option<CaseResult>,
    /// Every requirement, keyed `lc1.…` / `lc2.…`.
    pub requirements: BTreeMap<String, Requirement>,
    pub feasible: bool,
    /// Why the chain stopped (not sizable, solver failure), if it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    /// Why this candidate won or lost.
    pub verdict: String,
}

/// The result of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Optimization {
    pub candidates: Vec<Candidate>,
    /// Index of the cheapest feasible candidate.
    pub best: Option<usize>,
    /// Indices of the feasible candidates no other beats in both cost and LC1 efficiency,
    /// by ascending cost.
    pub pareto: Vec<usize>,
}

/// `best_reason` of a sweep without a feasible candidate.
pub const NO_BEST_REASON: &str = "no candidate passes every requirement (see each verdict)";

/// The document of a sweep (`optimize.json`, Python's `ahc.optimize`): candidates, the best one
/// (or why there is none), the Pareto front, and the wall time.
#[derive(Serialize)]
pub struct Document<'a> {
    pub candidates: &'a [Candidate],
    pub best: Option<&'a Candidate>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_reason: Option<&'static str>,
    pub pareto: Vec<&'a Candidate>,
    pub wall_time_s: f64,
}

impl<'a> Document<'a> {
    pub fn of(o: &'a Optimization, wall_time_s: f64) -> Self {
        Document {
            candidates: &o.candidates,
            best: o.best.map(|i| &o.candidates[i]),
            best_reason: o.best.is_none().then_some(NO_BEST_REASON),
            pareto: o.pareto.iter().map(|&i| &o.candidates[i]).collect(),
            wall_time_s,
        }
    }
}

/// The verdict a shard gives a feasible candidate: its rank needs every shard's candidates.
pub const PENDING_VERDICT: &str =
    "passes every requirement; `ahc merge` ranks it against the other shards' candidates";

/// One shard of a sweep, evaluated: the sweep's point count and the shard's candidates with
/// their index in the sweep and the verdicts they have on their own ([`own_verdict`], else
/// [`PENDING_VERDICT`]); ranking them needs every shard's.
#[derive(Debug, Clone, PartialEq)]
pub struct ShardSweep {
    pub shard: Shard,
    pub points: usize,
    pub candidates: Vec<Indexed>,
}

/// A candidate with its index among the sweep's points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Indexed {
    pub index: usize,
    #[serde(flatten)]
    pub candidate: Candidate,
}

/// The document of one shard of a sweep (`optimize.json` of `optimize --shard K/N`): the
/// shard, the sweep's point count, the shard's candidates, and the wall time.
#[derive(Serialize)]
pub struct ShardDocument<'a> {
    pub shard: Shard,
    pub points: usize,
    pub candidates: &'a [Indexed],
    pub wall_time_s: f64,
}

impl<'a> ShardDocument<'a> {
    pub fn of(sweep: &'a ShardSweep, wall_time_s: f64) -> Self {
        ShardDocument {
            shard: sweep.shard,
            points: sweep.points,
            candidates: &sweep.candidates,
            wall_time_s,
        }
    }
}

/// The design `p` adapted to `point`: its drum (with the end disks scaled) and `rig.sheaves`.
fn design_params(p: &Params, catalog: &Catalog, point: &DesignPoint) -> Params {
    let mut q = p.clone();
    q.rig.sheaves = point.sheaves;
    if let Some(d) = point
        .drum
        .as_ref()
        .and_then(|name| catalog.drum.iter().find(|d| &d.name == name))
    {
        q.drum.diameter_m = d.diameter_mm / 1e3;
        q.drum.width_m = d.width_mm / 1e3;
        q.drum.end_disk_diameter_m = d.end_disk_diameter_mm / 1e3;
    }
    q
}

fn case_result(
    s: &load_case::Summary,
    rec: &crate::scenario::Recording,
    falls: usize,
) -> CaseResult {
    // Table 3's "simulated" values are means over the window, else over the whole run.
    let from = s.window.window_start_s.clone().unwrap_or(0.0);
    let window: Vec<_> = rec.samples.iter().filter(|x| x.t >= from - 1e-9).collect();
    let n = window.len().max(1) as f64;
    CaseResult {
        window: s.window.clone(),
        landing: s.landing.clone(),
        peak_seabed_force_n: s.peak_seabed_force_n,
        max_wire_force_n: s.max_wire_force_n,
        min_wire_force_n: s.min_wire_force_n,
        mean_fall_force_n: window
            .iter()
            .map(|x| x.wire_force[1..=falls].iter().sum::<f64>() / falls as f64)
            .sum::<f64>()
            / n,
        mean_drum_torque_nm: window.iter().map(|x| x.drum_torque).sum::<f64>() / n,
        max_valve_stroke: s.max_valve_stroke,
        max_pressure_difference_pa: s.max_pressure_difference_pa,
        hpu_mean_power_w: s.energy.map(|e| e.hpu_mean_power_w),
        hpu_peak_power_w: s.energy.map(|e| e.hpu_peak_power_w),
        steps: s.solver.solver.steps,
    }
}

/// Run the whole chain for one design point (the config's controller mode is replaced by
/// `mode`: continuous for sweeps, checked against sampled by the test suite).
pub fn evaluate(
    p: &Params,
    catalog: &Catalog,
    point: &DesignPoint,
    mode: ControlMode,
) -> Candidate {
    let q = design_params(p, catalog, point);
    let mut c = Candidate {
        point: point.clone(),
        drum_diameter_m: q.drum.diameter_m,
        static_fall_force_n: 0.0,
        static_drum_torque_nm: 0.0,
        sizing: None,
        cost: None,
        lc1: None,
        lc2: None,
        requirements: BTreeMap::new(),
        feasible: false,
        failure: None,
        verdict: String::new(),
    };
    match static_design(&q, point.sheaves) {
        Ok(s) => {
            c.static_fall_force_n = s.fall_tension_n;
            c.static_drum_torque_nm = s.drum_torque_nm;
        }
        Err(e) => {
            c.failure = Some(format!("static design: {e}"));
            return c;
        }
    }
    let mut cat = catalog.clone();
    if let Some(ratio) = point.gear_ratio {
        cat.gearbox.retain(|g| g.ratio == ratio);
    }
    let sized = match size(&duty_params(&q), &cat, point.sheaves) {
        Ok(s) => s,
        Err(e) => {
            c.failure = Some(format!("not sizable: {e}"));
            return c;
        }
    };
    c.cost = Some(cost(&q, catalog, point.sheaves, &sized));
    let mut sim = sized.apply(&q, &cat);
    // The passive and semi-active families' catalogue compensator (docs/model.md §15.2).
    match size_compensator(&sim, catalog, point.sheaves) {
        Ok(Some(compensator)) => sim = compensator.apply(&sim),
        Ok(None) => {}
        Err(e) => {
            c.failure = Some(format!("no compensator: {e}"));
            return c;
        }
    }
    sim.controller.mode = mode;
    c.sizing = Some(sized);
    let falls = point.sheaves as usize - 1;
    for (case, prefix) in [(LoadCase::Heave, "lc1"), (LoadCase::Landing, "lc2")] {
        match load_case::run(&sim, point.sheaves, case, None) {
            Ok((rec, s)) => {
                for (name, r) in s.requirements.entries() {
                    c.requirements.insert(format!("{prefix}.{name}"), r.clone());
                }
                let r = Some(case_result(&s, &rec, falls));
                if case == LoadCase::Heave {
                    c.lc1 = r
                } else {
                    c.lc2 = r
                }
            }
            Err(e) => {
                c.failure = Some(format!("{prefix} simulation: {e}"));
                return c;
            }
        }
    }
    c.feasible = c.requirements.values().all(|r| r.pass);
    c
}

/// Evaluate every point in parallel (`progress` is called once per finished candidate), pick the
/// cheapest feasible one, say why each other lost, and find the cost/efficiency Pareto front.
pub fn optimize(
    p: &Params,
    catalog: &Catalog,
    points: &[DesignPoint],
    mode: ControlMode,
    progress: &(dyn Fn() + Sync),
) -> Optimization {
    decide(evaluate_points(p, catalog, points, mode, None, progress))
}

/// Evaluate the points `shard` picks (all without one), in parallel, in index order; each
/// candidate's verdict is left for [`decide`], which needs them all.
pub fn evaluate_points(
    p: &Params,
    catalog: &Catalog,
    points: &[DesignPoint],
    mode: ControlMode,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Vec<Candidate> {
    let watch = crate::watch::current();
    Shard::indices(shard, points.len())
        .par_iter()
        .map(|&i| {
            let c =
                crate::watch::on_worker(watch.as_ref(), || evaluate(p, catalog, &points[i], mode));
            progress();
            c
        })
        .collect()
}

/// Evaluate the points `shard` picks, in parallel, each with its index and its own verdict
/// (`progress` is called once per finished candidate).
pub fn evaluate_shard(
    p: &Params,
    catalog: &Catalog,
    points: &[DesignPoint],
    mode: ControlMode,
    shard: Shard,
    progress: &(dyn Fn() + Sync),
) -> ShardSweep {
    let evaluated = evaluate_points(p, catalog, points, mode, Some(shard), progress);
    let candidates = Shard::indices(Some(shard), points.len())
        .into_iter()
        .zip(evaluated)
        .map(|(index, mut candidate)| {
            candidate.verdict = own_verdict(&candidate).unwrap_or_else(|| PENDING_VERDICT.into());
            Indexed { index, candidate }
        })
        .collect();
    ShardSweep {
        shard,
        points: points.len(),
        candidates,
    }
}

/// What ranking needs of a candidate: total cost (∞ when not sizable), feasibility, LC1 η
/// (−∞ when absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Standing {
    pub total_cost: f64,
    pub feasible: bool,
    pub efficiency: f64,
}

impl Standing {
    pub fn of(c: &Candidate) -> Standing {
        Standing {
            total_cost: c.cost.as_ref().map_or(f64::INFINITY, |k| k.total),
            feasible: c.feasible,
            efficiency: c
                .lc1
                .as_ref()
                .and_then(|r| r.window.compensation_efficiency.clone().ok())
                .unwrap_or(f64::NEG_INFINITY),
        }
    }
}

/// How a whole sweep ranks: the cheapest feasible candidate (ties: the lower index), the
/// feasible candidates no other beats in both cost and efficiency (by ascending cost), and the
/// verdict of each feasible candidate (`None` for the others, whose own verdict stands).
#[derive(Debug, Clone, PartialEq)]
pub struct Ranking {
    pub best: Option<usize>,
    pub pareto: Vec<usize>,
    pub verdicts: Vec<Option<String>>,
}

/// Rank candidates by what [`Standing`] says of them: one rule for a single machine's sweep
/// ([`decide`]) and for merged shards, which rank their documents' standings.
pub fn rank(s: &[Standing]) -> Ranking {
    let by_cost =
        |a: &usize, b: &usize| s[*a].total_cost.total_cmp(&s[*b].total_cost).then(a.cmp(b));
    let feasible: Vec<usize> = (0..s.len()).filter(|&i| s[i].feasible).collect();
    let best = feasible.iter().copied().min_by(by_cost);
    let mut pareto: Vec<usize> = feasible
        .iter()
        .copied()
        .filter(|&i| {
            !feasible.iter().any(|&j| {
                let (ci, cj) = (&s[i], &s[j]);
                j != i
                    && cj.total_cost <= ci.total_cost
                    && cj.efficiency >= ci.efficiency
                    && (cj.total_cost < ci.total_cost || cj.efficiency > ci.efficiency)
            })
        })
        .collect();
    pareto.sort_by(by_cost);
    let best_cost = best.map_or(0.0, |i| s[i].total_cost);
    let verdicts = (0..s.len())
        .map(|i| {
            s[i].feasible
                .then(|| feasible_verdict(Some(i) == best, s[i].total_cost, best_cost))
        })
        .collect();
    Ranking {
        best,
        pareto,
        verdicts,
    }
}

/// The verdict of a feasible candidate, given the best one's cost.
fn feasible_verdict(is_best: bool, total_cost: f64, best_cost: f64) -> String {
    if is_best {
        "best: the cheapest design that passes every requirement".into()
    } else {
        format!(
            "passes, but costs {:+.2} more than the best",
            total_cost - best_cost
        )
    }
}

/// The verdict of a candidate that fails (why the chain stopped, or which requirements fail),
/// which the other candidates do not change; `None` for a feasible one, whose verdict needs the
/// best ([`rank`]). A shard writes these before the shards are merged.
pub fn own_verdict(c: &Candidate) -> Option<String> {
    if c.feasible {
        return None;
    }
    Some(match &c.failure {
        Some(f) => f.clone(),
        None => {
            let failed = crate::scenario::requirement::failures(
                c.requirements.iter().map(|(k, r)| (k.as_str(), r)),
            );
            format!("fails {}", failed.join(", "))
        }
    })
}

/// Rank evaluated candidates and give each its verdict.
pub fn decide(mut candidates: Vec<Candidate>) -> Optimization {
    let standings: Vec<Standing> = candidates.iter().map(Standing::of).collect();
    let Ranking {
        best,
        pareto,
        verdicts,
    } = rank(&standings);
    for (c, verdict) in candidates.iter_mut().zip(verdicts) {
        c.verdict = own_verdict(c).or(verdict).unwrap_or_default();
    }
    Optimization {
        candidates,
        best,
        pareto,
    }
}

/// The paper's six configurations with the config's drum and the cheapest ratio each.
pub fn sheave_points(sheaves: &[u32]) -> Vec<DesignPoint> {
    sheaves
        .iter()
        .map(|&n| DesignPoint {
            sheaves: n,
            drum: None,
            gear_ratio: None,
        })
        .collect()
}

/// The larger space: sheave count × every catalogue drum × every catalogue gear ratio (the
/// sizing chooses motors, valves and HPUs for each; unsizable points are reported and skipped).
pub fn grid_points(sheaves: &[u32], catalog: &Catalog) -> Vec<DesignPoint> {
    let mut ratios: Vec<f64> = catalog.gearbox.iter().map(|g| g.ratio).collect();
    ratios.sort_by(f64::total_cmp);
    ratios.dedup();
    let mut points = Vec::new();
    for &n in sheaves {
        for d in &catalog.drum {
            for &r in &ratios {
                points.push(DesignPoint {
                    sheaves: n,
                    drum: Some(d.name.clone()),
                    gear_ratio: Some(r),
                });
            }
        }
    }
    points
}
