//! Everything a front end of `ahc` needs besides its own argument parsing and terminal
//! rendering: its inputs read into library values, and the files of its runs. The CLI and the
//! Python module both stand on it, so a config, a run directory or a figure is the same
//! whichever front end made it.
//!
//! Inputs:
//! - [`sources`]: where a run's inputs come from (config file or text, `KEY=VALUE` sets,
//!   catalogue), without any front end's flag types;
//! - [`load`]: the config, catalogue and scatter diagram they name, read and checked;
//! - [`lists`]: the `--sheaves`, `--hs` and `--tp` lists, parsed and checked.
//!
//! Outputs:
//! - [`run_dir`]: a run directory written whole or not at all; [`atomic`]: single files the same
//!   way, and JSON refused when it holds a bare `null`;
//! - [`manifest`]: `manifest.json`, what made a run's files;
//! - [`timeseries`], [`scenario_files`]: one simulated run's CSV, summary and figures;
//! - [`display`], [`plots`], [`figures`], [`sea_figures`], [`heatmap`]: units and labels, the
//!   chart engine with its embedded font, and the figures drawn with it;
//! - [`operability`]: an operability grid's document, CSV, heat map and table;
//! - [`lift`]: a subsea lift's document, CSV, figures, page and phase table;
//! - [`report`], [`study`]: the study's HTML report and every file of a study;
//! - [`merge`]: the shard directories of a split sweep joined into one machine's result;
//! - [`fmu`]: the `.fmu` archive of one design;
//! - [`python_stub`]: the config keys' part of the Python module's type stubs.
//!
//! Failures are one enum, [`Error`], with the fields a front end maps to its own contract
//! (exit codes and JSON documents in the CLI, exceptions in Python).

pub mod atomic;
pub mod columnar;
pub mod display;
mod error;
pub mod families;
pub mod figures;
pub mod fmu;
pub mod heatmap;
pub mod lift;
pub mod lists;
pub mod load;
pub mod manifest;
pub mod merge;
pub mod operability;
pub mod plan;
pub mod plots;
pub mod python_stub;
pub mod report;
pub mod run_dir;
pub mod scenario_files;
pub mod sea_figures;
pub mod series_file;
pub mod sources;
pub mod study;
pub mod timeseries;

pub use atomic::{checked_json, timed_document, write_atomic, write_json};
pub use error::{Error, Input, Result};
pub use run_dir::{RunDir, sha256};
pub use sources::{Config, Sources};
