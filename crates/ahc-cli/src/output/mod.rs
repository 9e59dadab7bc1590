//! Files and tables: atomic writes, the time-series CSV, aligned text tables.

mod atomic;
pub mod display;
pub mod figures;
pub mod plots;
pub mod report;
mod table;
mod timeseries;

pub use atomic::{write_atomic, write_json};
pub use table::Table;
pub use timeseries::timeseries_csv;
