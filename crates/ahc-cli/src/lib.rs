//! The `ahc` front end as a library: the commands, their files (run directories, CSV, JSON,
//! figures, the HTML report) and their failures. The binary (`main.rs`) parses flags and maps
//! failures to exit codes; the Python module reuses the writers (`ahc.study(out=...)`).

pub mod cli;
pub mod commands;
pub mod config;
pub mod failure;
pub mod output;

pub use failure::{BadInput, RequirementFailed};
