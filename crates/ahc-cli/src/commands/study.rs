//! `ahc study`: the paper's whole study (the library's [`pipeline::study`]) written out: the
//! static table, sizing, optimization, LC1 and LC2 of the chosen design with the uncompensated
//! reference and all figures, and one self-contained `DIR/report.html` — also when no design
//! passes (then it says why).

use super::optimize::{Document, candidates_entries};
use super::simulate::write_scenario;
use super::text::maybe;
use crate::RequirementFailed;
use crate::cli::{Common, SheaveList};
use crate::config;
use crate::output::manifest::manifest;
use crate::output::operability::write_operability;
use crate::output::progress::Progress;
use crate::output::report::{Chosen, Study, report};
use crate::output::{RunDir, write_atomic, write_json};
use ahc::params::Params;
use ahc::pipeline::{self, StudyResult};
use anyhow::Result;
use serde_json::json;
use std::path::Path;
use std::time::Instant;

pub fn run(common: &Common, sheaves: &SheaveList, target: &Path) -> Result<()> {
    let start = Instant::now();
    let params = config::load(common)?;
    let catalog = config::load_catalog(common.catalog.as_deref())?;
    let sheaves = config::sheave_list(sheaves.sheaves.as_deref())?;
    let dir = RunDir::prepare(target)?;
    let progress = Progress::new("study", sheaves.len() as u64, "candidates");
    let result = pipeline::study(&params, &catalog, &sheaves, &|| progress.inc());
    progress.finish();
    let result = result?;
    write_files(dir, &result, &params, common, start.elapsed().as_secs_f64())?;
    let opt = &result.optimization;
    let report_path = target.join("report.html");
    let failures = result.failures();
    if common.json {
        let mut doc = json!({
            "best": result.chosen.as_ref().map(|c| json!({
                "sheaves": c.lc1.sheaves,
                "cost": opt.candidates[c.candidate].cost,
                "lc1": c.lc1().window,
                "lc2": c.lc2().landing,
            })),
            "failures": failures,
            "report": report_path,
            "wall_time_s": start.elapsed().as_secs_f64(),
        });
        if result.chosen.is_none() {
            doc["best_reason"] = json!("no candidate passes every requirement");
        }
        crate::failure::print_json(&doc)?;
    } else {
        print!("{}", super::statics::render(&result.statics));
        println!();
        print!("{}", super::optimize::render(opt, false));
        if let Some(c) = &result.chosen {
            println!(
                "\nChosen design: {} sheaves. LC1 (sampled): η = {}, payload ±{} (paper ≈ ±10 mm). LC2: lowering {} s, landing {} m/s.",
                c.lc1.sheaves,
                maybe(c.lc1().window.efficiency(), 4),
                super::text::measured(&c.lc1().window.payload_peak_to_peak_m, 500.0, 1, " mm"),
                maybe(c.lc2().lowering_time(), 2),
                maybe(c.lc2().landing_speed(), 3)
            );
        }
        println!(
            "Study in {:.2} s wall; wrote {}",
            start.elapsed().as_secs_f64(),
            report_path.display()
        );
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(RequirementFailed(failures.join("; ")).into())
    }
}

/// Every file of a study into `dir` — `static.json`, `optimize.json`, `heave/`, `landing/`,
/// `operability/`, `report.html` — and the directory moved into place with its manifest (the CLI and Python's
/// `ahc.study(out=...)` share it).
pub fn write_files(
    dir: RunDir,
    result: &StudyResult,
    params: &Params,
    common: &Common,
    wall_time_s: f64,
) -> Result<()> {
    let out = dir.path();
    let opt = &result.optimization;
    write_json(
        &out.join("static.json"),
        &json!({ "configurations": &result.statics }),
    )?;
    write_json(&out.join("optimize.json"), &Document::of(opt, wall_time_s))?;
    if let Some(c) = &result.chosen {
        write_scenario(&out.join("heave"), &c.lc1)?;
        write_scenario(&out.join("landing"), &c.lc2)?;
    }
    if let Some(Ok(o)) = &result.operability {
        write_operability(&out.join("operability"), o, None)?;
    }
    let study = Study {
        params,
        statics: &result.statics,
        sizings: &result.sizings,
        optimization: opt,
        chosen: result.chosen.as_ref().map(|c| Chosen {
            best: &opt.candidates[c.candidate],
            lc1: c.lc1(),
            lc2: c.lc2(),
            reference: c.reference(),
        }),
        operability: result.operability.as_ref(),
        plots: out,
        wall_time_s,
    };
    write_atomic(&out.join("report.html"), report(&study)?.as_bytes())?;
    dir.commit(manifest(
        "study",
        common,
        params,
        candidates_entries(&opt.candidates),
    ))
}
