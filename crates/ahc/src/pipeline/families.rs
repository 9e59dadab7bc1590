//! The three families side by side (docs/model.md §15.5–15.6), the run of
//! `ahc optimize --families` and Python's `ahc.optimize_families`: every family sized,
//! simulated and costed over its life per sheave count, then LC1's efficiency of every family
//! against the heave amplitude and across the wave band on the winner's sheave count.

use crate::design::catalog::Catalog;
use crate::design::families::{
    AMPLITUDES_M, EfficiencySweep, FamiliesOptimization, PERIODS_S, efficiency_by_amplitude,
    efficiency_by_period, optimize_families,
};
use crate::params::{CompensatorKind, ControlMode, Params};
use crate::{Error, Result};
use serde::Serialize;

/// The families optimized and their efficiency against the heave amplitude and across the
/// wave band: the document of `families.json` without its wall time (docs/outputs.md §6).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamiliesRun {
    #[serde(flatten)]
    pub optimization: FamiliesOptimization,
    pub efficiency_by_amplitude: EfficiencySweep,
    pub efficiency_by_period: EfficiencySweep,
}

/// Every family of `kinds` on every sheave count of `sheaves` (LC1 and LC2 under `mode`),
/// costed over its life, the cheapest that passes chosen; then every family's LC1 at each
/// amplitude of [`AMPLITUDES_M`] and each period of [`PERIODS_S`] on the winner's sheave count
/// (`rig.sheaves` when none passes), each sized for the heave it runs. `progress` is called
/// once per candidate.
pub fn families(
    params: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
    kinds: &[CompensatorKind],
    mode: ControlMode,
    progress: &(dyn Fn() + Sync),
) -> Result<FamiliesRun> {
    if kinds.is_empty() {
        return Err(Error::invalid("families", "none", "at least one family"));
    }
    if sheaves.is_empty() {
        return Err(Error::invalid(
            "sheaves",
            "none",
            "at least one sheave count",
        ));
    }
    for &n in sheaves {
        Params::check_sheaves("sheaves", n)?;
    }
    let optimization = optimize_families(params, catalog, sheaves, kinds, mode, progress);
    let on = optimization.best.map_or(params.rig.sheaves, |b| {
        optimization.candidates[b].candidate.point.sheaves
    });
    let sweep = |points| EfficiencySweep {
        sheaves: on,
        points,
    };
    Ok(FamiliesRun {
        optimization,
        efficiency_by_amplitude: sweep(efficiency_by_amplitude(
            params,
            catalog,
            on,
            kinds,
            &AMPLITUDES_M,
        )),
        efficiency_by_period: sweep(efficiency_by_period(params, catalog, on, kinds, &PERIODS_S)),
    })
}
