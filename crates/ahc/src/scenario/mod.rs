//! Reference experiments (docs/model.md §9): what to run, for how long, and the metrics to judge it.

pub mod closed_loop;
pub mod criteria;
pub mod drive_step;
pub mod energy;
pub mod lift;
pub mod load_case;
mod load_case_record;
pub mod metrics;
pub mod online;
pub mod requirement;
mod run;
pub mod sea;
pub mod sink;
pub mod static_hold;
pub mod timeseries;

pub use load_case_record::LoadCaseRecord;
pub use run::{Recording, simulate, simulate_into, simulate_with};

use crate::Result;
use crate::control::trajectory::Reference;
use crate::params::Params;

/// Refuse a config that no scenario can run, before any work, with the checks that need the
/// domain (the parameter set checks itself, [`Params::validate`]): the LC2 lowering profile fits
/// between the start and the seabed (docs/model.md §9.1). Front ends call it after loading a
/// config, so every command refuses such a config alike (exit 2).
pub fn check(p: &Params) -> Result<()> {
    Reference::lowering(&p.lowering, lowering_distance(p)).map(|_| ())
}

/// How far LC2 lowers the payload: to the paper's seabed `−seabed.position_m`, or with a lift
/// line `lift.landing_height_m`, where the landing at depth starts (docs/model.md §13.3).
pub fn lowering_distance(p: &Params) -> f64 {
    if p.line.length_m > 0.0 {
        p.lift.landing_height_m
    } else {
        -p.seabed.position_m
    }
}
