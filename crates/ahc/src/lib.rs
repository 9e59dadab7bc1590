//! `ahc`: hydro-mechanical model, simulation and design of an active heave compensated
//! draw-works (docs/model.md; the paper it implements is cited there). No printing, no files: front-ends do that.

// Index loops mirror the equations (section j between sheaves j and j+1) and touch several
// arrays at once; iterator chains would hide the physics.
#![allow(clippy::needless_range_loop)]

pub mod control;
pub mod cosim;
pub mod design;
pub mod environment;
mod error;
pub mod hydraulics;
pub mod mechanics;
pub mod params;
pub mod pipeline;
pub mod plant;
pub mod scenario;
pub mod sim;

pub use error::{Error, Result};
