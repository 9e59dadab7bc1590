//! Reference experiments (SPEC §6): what to run, for how long, and the metrics to judge it.

pub mod closed_loop;
pub mod drive_step;
pub mod load_case;
pub mod metrics;
pub mod requirement;
mod run;
pub mod sea;
pub mod static_hold;
pub mod timeseries;

pub use run::{Recording, simulate, simulate_with};
