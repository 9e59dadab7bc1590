//! The arguments every function shares, loaded and checked as the CLI loads and checks its
//! flags (through ahc-io), so both refuse the same input with the same key.

use crate::convert::{config_of, sets_of};
use crate::errors::{bad_argument, io_err};
use ahc::design::catalog::Catalog;
use ahc::params::Params;
use ahc_io::{Sources, lists, load};
use pyo3::prelude::*;

/// The inputs every function takes: the config (path, TOML text or dict), `set` overrides and
/// a catalogue file, loaded as the CLI loads its flags.
pub struct Inputs {
    pub params: Params,
    pub catalog: Catalog,
    /// Where the inputs came from, as the manifests record it.
    pub sources: Sources,
}

pub fn inputs(
    py: Python<'_>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<std::path::PathBuf>,
) -> PyResult<Inputs> {
    let sources = Sources {
        config: config.map(config_of).transpose()?,
        sets: set.map(sets_of).transpose()?.unwrap_or_default(),
        catalog,
    };
    let params = load::config(&sources).map_err(|e| io_err(py, e))?;
    let catalog = load::catalog(&sources).map_err(|e| io_err(py, e))?;
    Ok(Inputs {
        params,
        catalog,
        sources,
    })
}

/// Sheave counts of `sheaves` (an int or a list of ints; default the paper's 3 … 13), checked
/// as the CLI checks `--sheaves`.
pub fn sheave_counts(py: Python<'_>, sheaves: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<u32>> {
    let Some(s) = sheaves else {
        return Ok(ahc::paper::SHEAVES.to_vec());
    };
    let counts: Vec<u32> = match s.extract::<u32>() {
        Ok(n) => vec![n],
        Err(_) => s.extract::<Vec<u32>>().map_err(|_| {
            bad_argument(
                py,
                "sheaves",
                s.to_string(),
                "an odd int 3..41 or a list of them",
            )
        })?,
    };
    lists::check_sheaves("sheaves", &s.to_string(), counts).map_err(|e| io_err(py, e))
}

/// `values` of the list argument `name` (`hs`, `tp`), checked as the CLI checks `--hs`/`--tp`
/// against config key `key`.
pub fn checked_list(
    py: Python<'_>,
    name: &str,
    values: Option<Vec<f64>>,
    key: &str,
) -> PyResult<Option<Vec<f64>>> {
    values
        .map(|v| lists::check_list(name, &format!("{v:?}"), v, key).map_err(|e| io_err(py, e)))
        .transpose()
}
