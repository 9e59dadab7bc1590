//! Files and tables: run directories, atomic writes, the time-series CSV, aligned text tables.

mod atomic;
pub mod display;
pub mod figures;
pub mod fmu;
pub mod heatmap;
pub mod manifest;
pub mod operability;
pub mod plots;
pub mod progress;
pub mod report;
mod run_dir;
pub mod sea_figures;
mod table;
mod timeseries;

pub use atomic::{checked_json, write_atomic, write_json};
pub use run_dir::{RunDir, sha256};
pub use table::Table;
pub use timeseries::timeseries_csv;
