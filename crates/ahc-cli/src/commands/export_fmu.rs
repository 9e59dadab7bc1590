//! `ahc export-fmu`: the plant of one design as an FMI 2.0 FMU (docs/interfaces.md §2).

use crate::cli::{Common, OneSheave};
use ahc_io::{fmu, lists, load};
use anyhow::{Context, Result};
use std::path::Path;

pub fn run(common: &Common, sheaves: &OneSheave, out: &Path) -> Result<()> {
    fmu::check_out(out)?;
    let sources = common.sources();
    let params = load::config(&sources)?;
    let sheaves = lists::single_sheave(sheaves.sheaves.as_deref(), &params)?;
    let catalog = load::catalog(&sources)?;
    let exe = std::env::current_exe().context("cannot locate the ahc executable")?;
    let binary = fmu::locate_binary(&exe)?;
    let exported = fmu::export(&params, &catalog, sheaves, out, &binary)?;
    if common.json {
        return crate::failure::print_json(&exported.document(out, &binary));
    }
    let fmu::Exported {
        contents,
        size_bytes,
    } = exported;
    println!(
        "{}: FMI 2.0 ME + CS, {} sheaves, {} variables, {} continuous states ({} kB; binary {})",
        out.display(),
        contents.sheaves,
        contents.variables,
        contents.states,
        size_bytes / 1000,
        binary.display()
    );
    Ok(())
}
