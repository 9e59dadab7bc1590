//! `ahc study`: the paper's whole study in one run — static table, slip check, sizing,
//! optimization, LC1 and LC2 of the chosen design with the uncompensated reference, all figures,
//! and one self-contained `DIR/report.html`.

use super::optimize::{Document, sweep};
use super::simulate::load_case_files;
use super::statics::designs;
use crate::cli::{Common, SheaveList};
use crate::config;
use crate::output::manifest::manifest;
use crate::output::report::{Study, report};
use crate::output::{RunDir, write_atomic, write_json};
use ahc::design::sizing::size;
use ahc::params::ControlMode;
use ahc::scenario::load_case::LoadCase;
use anyhow::{Result, anyhow};
use std::path::Path;
use std::time::Instant;

pub fn run(common: &Common, sheaves: &SheaveList, out: &Path) -> Result<()> {
    let start = Instant::now();
    let params = config::load(common)?;
    let catalog = config::load_catalog(common.catalog.as_deref())?;
    let sheaves = config::sheave_list(sheaves.sheaves.as_deref())?;
    let dir = RunDir::prepare(out)?;
    let target = out;
    let out = dir.path();
    let statics = designs(&params, &sheaves)?;
    write_json(
        &out.join("static.json"),
        &serde_json::json!({ "configurations": &statics }),
    )?;
    let sizings: Vec<(u32, Result<_, ahc::Error>)> = sheaves
        .iter()
        .map(|&n| (n, size(&params, &catalog, n)))
        .collect();
    let (opt, opt_wall) = sweep(&params, &catalog, &sheaves, false, ControlMode::Continuous);
    write_json(&out.join("optimize.json"), &Document::of(&opt, opt_wall))?;
    let best = opt.best.map(|i| opt.candidates[i].clone()).ok_or_else(|| {
        anyhow!(
            "no candidate passes every requirement; see {}",
            target.join("optimize.json").display()
        )
    })?;
    let sized = best
        .sizing
        .clone()
        .ok_or_else(|| anyhow!("the best candidate has no sizing"))?;
    let chosen = sized.apply(&params, &catalog);
    eprintln!(
        "chosen: {} sheaves; running LC1 and LC2 with the sampled controller …",
        best.point.sheaves
    );
    let (lc1, reference) = load_case_files(
        &chosen,
        best.point.sheaves,
        LoadCase::Heave,
        None,
        &out.join("heave"),
    )?;
    let (lc2, _) = load_case_files(
        &chosen,
        best.point.sheaves,
        LoadCase::Landing,
        None,
        &out.join("landing"),
    )?;
    let reference =
        reference.ok_or_else(|| anyhow!("LC1 ran without its uncompensated reference"))?;
    let study = Study {
        params: &params,
        statics: &statics,
        sizings: &sizings,
        optimization: &opt,
        best: &best,
        lc1: &lc1,
        lc2: &lc2,
        reference: &reference,
        plots: out,
        wall_time_s: start.elapsed().as_secs_f64(),
    };
    let html = report(&study)?;
    write_atomic(&out.join("report.html"), html.as_bytes())?;
    let used = super::optimize::candidates_entries(&opt);
    dir.commit(manifest("study", common, &params, used))?;
    let verdict = serde_json::json!({
        "best": { "sheaves": best.point.sheaves, "cost": best.cost, "lc1": lc1.window, "lc2": lc2.landing },
        "report": target.join("report.html"),
        "wall_time_s": start.elapsed().as_secs_f64(),
    });
    if common.json {
        crate::failure::print_json(&verdict)?;
    } else {
        print!("{}", super::statics::render(&statics));
        println!();
        print!("{}", super::optimize::render(&opt, false));
        println!(
            "\nChosen design: {} sheaves. LC1 (sampled): η = {}, payload ±{} (paper ≈ ±10 mm). LC2: lowering {}, landing {}.",
            best.point.sheaves,
            super::text::maybe(lc1.window.efficiency(), 4),
            super::text::measured(&lc1.window.payload_peak_to_peak_m, 500.0, 1, " mm"),
            super::text::maybe(lc2.lowering_time(), 2) + " s",
            super::text::maybe(lc2.landing_speed(), 3) + " m/s"
        );
        println!(
            "Study in {:.2} s wall; wrote {}",
            start.elapsed().as_secs_f64(),
            target.join("report.html").display()
        );
    }
    Ok(())
}
