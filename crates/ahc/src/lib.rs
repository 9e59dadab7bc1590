//! `ahc`: hydro-mechanical model, simulation and design of an active heave compensated
//! draw-works (docs/model.md; the paper it implements is cited there). No printing, no files:
//! front ends do that.
//!
//! The modules stand on floors, from the ground up (docs/architecture.md). A module uses only
//! modules on lower floors, never one on its own floor or above; `tests/layers.rs` checks every
//! `crate::` path against this list:
//!
//! 0. `error`, `schema`, `paper`, `streams`, `watch`: errors, declared parameters, the paper's
//!    published numbers, seeded random streams, a front end's watch over long runs
//! 1. `sim`, `extremes`: integrators and their settings; extreme-value statistics of maxima.
//!    No domain
//! 2. `params`: the parameter set, plain data
//! 3. `mechanics`, `hydraulics`, `environment`: the components, each a function of its inputs
//! 4. `plant`: the assembled equations with explicit inputs
//! 5. `control`: the cascade, its sensors and references
//! 6. `scenario`: reference experiments and their metrics
//! 7. `design`: statics, sizing, cost, tuning, optimization, operability, the frequency-domain
//!    screen
//! 8. `pipeline`, `cosim`: whole pipelines, and the plant stepped by a caller

// Index loops mirror the equations (section j between sheaves j and j+1) and touch several
// arrays at once; iterator chains would hide the physics.
#![allow(clippy::needless_range_loop)]

pub mod control;
pub mod cosim;
pub mod design;
pub mod environment;
mod error;
pub mod extremes;
pub mod hydraulics;
pub mod mechanics;
pub mod paper;
pub mod params;
pub mod pipeline;
pub mod plant;
pub mod scenario;
pub mod schema;
pub mod sim;
pub mod streams;
pub mod watch;

pub use error::{Error, Result};
