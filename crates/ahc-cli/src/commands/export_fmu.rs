//! `ahc export-fmu`: the plant of one design as an FMI 2.0 FMU (docs/interfaces.md §2).

use crate::cli::{Common, OneSheave};
use crate::config;
use crate::output::fmu;
use ahc::pipeline;
use anyhow::Result;
use serde_json::json;
use std::path::Path;

pub fn run(common: &Common, sheaves: &OneSheave, out: &Path) -> Result<()> {
    fmu::check_out(out)?;
    let params = config::load(common)?;
    let sheaves = config::single_sheave(sheaves.sheaves.as_deref(), &params)?;
    let catalog = config::load_catalog(common.catalog.as_deref())?;
    let binary = fmu::locate_binary()?;
    let (drive, _) = pipeline::drive(&params, &catalog, sheaves)?;
    let contents = ahc_fmu::package::contents(&drive, sheaves)?;
    let size = fmu::write(out, &contents, &binary)?;
    if common.json {
        return crate::failure::print_json(&json!({
            "fmu": out.display().to_string(),
            "guid": contents.guid,
            "sheaves": contents.sheaves,
            "variables": contents.variables,
            "continuous_states": contents.states,
            "binary": binary.display().to_string(),
            "size_bytes": size,
        }));
    }
    println!(
        "{}: FMI 2.0 ME + CS, {} sheaves, {} variables, {} continuous states ({} kB; binary {})",
        out.display(),
        contents.sheaves,
        contents.variables,
        contents.states,
        size / 1000,
        binary.display()
    );
    Ok(())
}
