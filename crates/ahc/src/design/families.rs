//! The three families side by side (docs/model.md §15.5): load case 1's compensation
//! efficiency of the active, passive and semi-active rig against the heave amplitude, each
//! sized for the amplitude it runs (drive, and compensator with a stroke for the heave).

use super::catalog::Catalog;
use super::sizing::drive_params;
use crate::params::{CompensatorKind, Params};
use crate::scenario::load_case::{self, LoadCase};
use serde::Serialize;

/// Load case 1 of one family at one heave amplitude.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamilyPoint {
    pub kind: CompensatorKind,
    pub amplitude_m: f64,
    /// η, or why there is none (no drive in the catalogue for the heave, a window too short).
    pub compensation_efficiency: std::result::Result<f64, String>,
    /// HPU mean power over the evaluation window [W], with a drive.
    pub hpu_mean_power_w: Option<f64>,
}

/// The stroke a compensator needs for heave amplitude `a`: the configured one, or the design
/// heave `2a` with a fifth to spare when that is longer (docs/model.md §15.2).
pub fn stroke_for(p: &Params, amplitude_m: f64) -> f64 {
    p.compensator.stroke_m.max(2.4 * amplitude_m)
}

/// Load case 1 of `sheaves` for every family of `kinds` at every heave amplitude of
/// `amplitudes` [m], at `[heave]`'s frequency.
pub fn efficiency_by_amplitude(
    p: &Params,
    catalog: &Catalog,
    sheaves: u32,
    kinds: &[CompensatorKind],
    amplitudes: &[f64],
) -> Vec<FamilyPoint> {
    let mut out = Vec::with_capacity(kinds.len() * amplitudes.len());
    for &kind in kinds {
        for &a in amplitudes {
            let mut q = p.clone();
            q.compensator.kind = kind;
            q.heave.amplitude_m = a;
            q.compensator.stroke_m = stroke_for(p, a);
            let summary = q
                .validate()
                .and_then(|_| drive_params(&q, catalog, sheaves))
                .and_then(|q| load_case::summary(&q, sheaves, LoadCase::Heave, None));
            out.push(match summary {
                Ok(s) => FamilyPoint {
                    kind,
                    amplitude_m: a,
                    compensation_efficiency: s.window.compensation_efficiency.clone(),
                    hpu_mean_power_w: s.energy.map(|e| e.hpu_mean_power_w),
                },
                Err(e) => FamilyPoint {
                    kind,
                    amplitude_m: a,
                    compensation_efficiency: Err(e.to_string()),
                    hpu_mean_power_w: None,
                },
            });
        }
    }
    out
}
