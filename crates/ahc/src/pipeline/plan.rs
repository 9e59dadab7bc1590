//! The lift plan's pipeline (docs/plan.md): every phase on the lift line that puts the payload
//! where it starts and on the drive the lift needs, the allowable sea states of every phase
//! and peak period, whole or one shard, and shards joined into the whole.

use super::{drive, lift_drive, on_drive};
use crate::design::catalog::Catalog;
use crate::design::operability::{Scatter, cell_params};
use crate::design::plan::{
    self as plan_design, AlphaTable, Hooks, LiftPlan, PlanPhase, ScreenEstimate, workable_percent,
};
use crate::design::screen::{self, Screen};
use crate::design::shard::{Shard, check_complete};
use crate::design::sizing::HydraulicSizing;
use crate::mechanics::Rig;
use crate::params::{ControlMode, Feedback, Params};
use crate::scenario::load_case::LoadCase;
use crate::{Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// A lift plan and the drives its phases ran on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanRun {
    #[serde(flatten)]
    pub plan: LiftPlan,
    /// The catalogue drive of the lift's phases (sized for the heaviest) and of load case 3
    /// on the rig, when `rig.drive = "sized"`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lift_sizing: Option<HydraulicSizing>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sea_sizing: Option<HydraulicSizing>,
}

/// Every phase's parameters: the lift's phases on their lift lines (docs/model.md §13.3) and
/// on the drive the heaviest needs, load case 3 on the configured rig and its own drive.
#[allow(clippy::type_complexity)]
pub fn plan_phase_params(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    phases: &[PlanPhase],
) -> Result<(
    Vec<(PlanPhase, Params)>,
    Option<HydraulicSizing>,
    Option<HydraulicSizing>,
)> {
    Params::check_sheaves("sheaves", sheaves)?;
    if phases.is_empty() {
        return Err(Error::invalid("phases", "none", "at least one phase"));
    }
    let sea = crate::environment::irregular(params);
    let lifted: Vec<(PlanPhase, Params)> = phases
        .iter()
        .filter_map(|ph| ph.lift_phase().map(|lp| (*ph, lp)))
        .map(|(ph, lp)| {
            let mut q = lp.params(&sea)?;
            if q.controller.feedback == Feedback::Payload {
                q.controller.mode = ControlMode::Sampled;
            }
            q.validate()?;
            Ok((ph, q))
        })
        .collect::<Result<_>>()?;
    let lift = match lifted.is_empty() {
        true => None,
        false => {
            let qs: Vec<Params> = lifted.iter().map(|(_, q)| q.clone()).collect();
            Some(lift_drive(params, catalog, sheaves, &qs)?)
        }
    };
    let rig_sea = match phases.contains(&PlanPhase::Sea) {
        true => Some(drive(&sea, catalog, sheaves)?),
        false => None,
    };
    let out = phases
        .iter()
        .map(|ph| match ph.lift_phase() {
            Some(_) => {
                let (_, q) = lifted.iter().find(|(p, _)| p == ph).expect("built above");
                let (d, _) = lift.as_ref().expect("a lift phase has the lift's drive");
                (*ph, on_drive(q, d))
            }
            None => {
                let (d, _) = rig_sea.as_ref().expect("the sea phase has its drive");
                (*ph, on_drive(&sea, d))
            }
        })
        .collect();
    Ok((out, lift.and_then(|l| l.1), rig_sea.and_then(|s| s.1)))
}

/// The allowable sea state of every phase at every peak period in `tp_s` (docs/plan.md §3), by
/// bisection or over the sea states `hs_m` alone, the cells split by `shard`; with a `scatter` a whole plan also gives the share of the year
/// the lift may start. `hooks` hear of every finished seed run and take its record if asked.
#[allow(clippy::too_many_arguments)]
pub fn plan(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    phases: &[PlanPhase],
    tp_s: &[f64],
    hs_m: Option<&[f64]>,
    alpha: Option<&AlphaTable>,
    scatter: Option<&Scatter>,
    shard: Option<Shard>,
    hooks: Hooks<'_>,
) -> Result<PlanRun> {
    if tp_s.is_empty() {
        return Err(Error::invalid("tp", "none", "at least one peak period"));
    }
    let (phase_params, lift_sizing, sea_sizing) =
        plan_phase_params(params, catalog, sheaves, phases)?;
    // One screen per stationary phase, when a search will use it.
    let screens: Vec<Option<Screen>> = phase_params
        .par_iter()
        .map(|(phase, q)| {
            let wanted = params.plan.screen && hs_m.is_none() && phase.stationary();
            wanted
                .then(|| screen::measure(q, sheaves, LoadCase::Sea))
                .transpose()
        })
        .collect::<Result<_>>()?;
    let period = params.load_cases.reference_period_s;
    let guess = |i: usize, tp: f64| {
        let s = screens[i].as_ref()?;
        screen_guess(s, &phase_params[i].1, sheaves, tp, period)
    };
    let mut plan = plan_design::plan(
        params,
        sheaves,
        &phase_params,
        tp_s,
        hs_m,
        alpha,
        shard,
        &guess,
        hooks,
    )?;
    plan.scatter = scatter.cloned();
    if shard.is_none() {
        plan.workable_percent = scatter.map(|s| workable_percent(&plan.cells, &plan.phases, s));
    }
    Ok(PlanRun {
        plan,
        lift_sizing,
        sea_sizing,
    })
}

/// The screen's estimate of a stationary phase's OPLIM at `tp_s` (docs/plan.md §3): the
/// smallest Hs at which a criterion's predicted most probable maximum reaches its limit — the
/// tension's fall at the payload's end (the lead line's without a lift line) against the slack
/// limit, its rise at the hook against the design DAF and the line's capacity, the lead line's
/// against the wire's capacity — and the Hs at which the valve saturates, above which the
/// screen is not trusted. Only a start: the time domain judges every sea state the search runs.
fn screen_guess(
    screen: &Screen,
    q: &Params,
    sheaves: u32,
    tp_s: f64,
    reference_period_s: f64,
) -> Option<ScreenEstimate> {
    let sea = cell_params(q, 1.0, tp_s, reference_period_s);
    let rig = Rig::new(q, sheaves).ok()?;
    let c = &q.criteria;
    let tol = c.weight_tolerance;
    let statics = rig.static_tensions().ok()?;
    let (lead, wire_max) = (statics[0], statics.iter().copied().fold(f64::MIN, f64::max));
    let slack = |f: f64| c.max_hydrodynamic_share * (1.0 - tol) * f;
    let daf = |f: f64| (c.design_daf - 1.0) * f;
    let mut limits = vec![(
        "lead_tension_n",
        q.wire.min_breaking_load_n / q.wire.design_safety_factor - (1.0 + tol) * wire_max,
    )];
    match &rig.lift {
        Some(l) => {
            let (top, payload) = (l.static_tension[0], l.static_tension[l.nodes() - 1]);
            limits.extend([
                ("payload_tension_n", slack(payload)),
                ("top_tension_n", daf(top)),
                (
                    "top_tension_n",
                    q.line.min_breaking_load_n / q.line.design_safety_factor - (1.0 + tol) * top,
                ),
            ]);
        }
        None => limits.extend([
            ("lead_tension_n", slack(lead)),
            ("lead_tension_n", daf(lead)),
        ]),
    }
    let mut criteria: Option<f64> = None;
    for (channel, limit) in limits {
        // A static load already past a limit: the lowest sea state fails.
        let at = match limit > 0.0 {
            true => screen.hs_at(&sea, channel, limit, reference_period_s).ok(),
            false => Some(0.0),
        };
        criteria = match (criteria, at) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
    }
    Some(ScreenEstimate {
        criteria_hs_m: criteria?,
        saturation_hs_m: screen.saturation_hs(&sea, reference_period_s).ok()?,
    })
}

/// The shards of one plan joined into the whole: cells in index order and the scatter share
/// computed from them as a single machine does (docs/plan.md §3).
pub fn merge_plans(parts: Vec<PlanRun>) -> Result<PlanRun> {
    let shards = parts
        .iter()
        .map(|p| {
            p.plan
                .shard
                .ok_or_else(|| Error::invalid("shards", "a whole plan", "shards of one plan"))
        })
        .collect::<Result<Vec<Shard>>>()?;
    check_complete(&shards)?;
    let mut parts = parts.into_iter();
    let mut whole = parts.next().expect("check_complete refuses no shards");
    for p in parts {
        let key = |r: &PlanRun| {
            (
                r.plan.sheaves,
                r.plan.phases.clone(),
                r.plan.tp_s.clone(),
                r.plan.hs_m.clone(),
                r.plan.settings,
                r.plan.resolution_m,
                r.plan.hs_max_m,
                r.plan.planned_duration_h,
                r.plan.scatter.clone(),
            )
        };
        if key(&p) != key(&whole)
            || (&p.lift_sizing, &p.sea_sizing) != (&whole.lift_sizing, &whole.sea_sizing)
        {
            return Err(Error::invalid(
                "shards",
                format!(
                    "shard {}/{}",
                    p.plan.shard.map_or(0, |s| s.index),
                    shards.len()
                ),
                "shards of one plan: the same design, phases, peak periods, seeds and grid",
            ));
        }
        whole.plan.cells.extend(p.plan.cells);
    }
    whole.plan.cells.sort_by_key(|c| c.index);
    whole.plan.shard = None;
    whole.plan.workable_percent = (whole.plan.scatter.as_ref())
        .map(|s| workable_percent(&whole.plan.cells, &whole.plan.phases, s));
    Ok(whole)
}
