//! `ahc study`: the paper's whole study in one run — static table, slip check, sizing,
//! optimization, LC1 and LC2 of the chosen design with the uncompensated reference, all figures,
//! and one self-contained `DIR/report.html`, also when no design passes (then it says why).

use super::optimize::{Document, candidates_entries, sweep};
use super::simulate::load_case_files;
use super::statics::designs;
use super::text::maybe;
use crate::RequirementFailed;
use crate::cli::{Common, SheaveList};
use crate::config;
use crate::output::manifest::manifest;
use crate::output::report::{Chosen, Study, report};
use crate::output::{RunDir, write_atomic, write_json};
use ahc::design::optimize::Candidate;
use ahc::design::sizing::size;
use ahc::params::{ControlMode, Params};
use ahc::scenario::load_case::{self, LoadCase};
use ahc::scenario::static_hold;
use anyhow::{Result, anyhow};
use serde_json::json;
use std::path::Path;
use std::time::Instant;

/// The chosen design's runs with the sampled controller.
struct Runs {
    lc1: load_case::Summary,
    lc2: load_case::Summary,
    reference: static_hold::Summary,
}

/// LC1 and LC2 of `best` with the sampled 1 ms controller, files under `out/heave|landing`.
fn run_chosen(
    params: &Params,
    catalog: &ahc::design::catalog::Catalog,
    best: &Candidate,
    out: &Path,
) -> Result<Runs> {
    let sized = best
        .sizing
        .as_ref()
        .ok_or_else(|| anyhow!("the best candidate has no sizing"))?;
    let drive = sized.apply(params, catalog);
    let n = best.point.sheaves;
    eprintln!("chosen: {n} sheaves; running LC1 and LC2 with the sampled controller …");
    let (lc1, reference) = load_case_files(&drive, n, LoadCase::Heave, None, &out.join("heave"))?;
    let (lc2, _) = load_case_files(&drive, n, LoadCase::Landing, None, &out.join("landing"))?;
    let reference =
        reference.ok_or_else(|| anyhow!("LC1 ran without its uncompensated reference"))?;
    Ok(Runs {
        lc1,
        lc2,
        reference,
    })
}

pub fn run(common: &Common, sheaves: &SheaveList, target: &Path) -> Result<()> {
    let start = Instant::now();
    let params = config::load(common)?;
    let catalog = config::load_catalog(common.catalog.as_deref())?;
    let sheaves = config::sheave_list(sheaves.sheaves.as_deref())?;
    let dir = RunDir::prepare(target)?;
    let out = dir.path();
    let statics = designs(&params, &sheaves)?;
    write_json(
        &out.join("static.json"),
        &json!({ "configurations": &statics }),
    )?;
    let sizings: Vec<(u32, Result<_, ahc::Error>)> = sheaves
        .iter()
        .map(|&n| (n, size(&params, &catalog, n)))
        .collect();
    let (opt, opt_wall) = sweep(&params, &catalog, &sheaves, false, ControlMode::Continuous);
    write_json(&out.join("optimize.json"), &Document::of(&opt, opt_wall))?;
    let best = opt.best.map(|i| &opt.candidates[i]);
    let runs = best
        .map(|b| run_chosen(&params, &catalog, b, out))
        .transpose()?;
    let chosen = best.zip(runs.as_ref()).map(|(best, r)| Chosen {
        best,
        lc1: &r.lc1,
        lc2: &r.lc2,
        reference: &r.reference,
    });
    let study = Study {
        params: &params,
        statics: &statics,
        sizings: &sizings,
        optimization: &opt,
        chosen,
        plots: out,
        wall_time_s: start.elapsed().as_secs_f64(),
    };
    write_atomic(&out.join("report.html"), report(&study)?.as_bytes())?;
    dir.commit(manifest("study", common, &params, candidates_entries(&opt)))?;
    let report_path = target.join("report.html");
    let mut failures: Vec<String> = runs
        .iter()
        .flat_map(|r| {
            let lc1 = r
                .lc1
                .requirements
                .failures()
                .into_iter()
                .map(|f| format!("lc1.{f}"));
            let lc2 = r
                .lc2
                .requirements
                .failures()
                .into_iter()
                .map(|f| format!("lc2.{f}"));
            lc1.chain(lc2).collect::<Vec<_>>()
        })
        .collect();
    if best.is_none() {
        failures.push(
            "no candidate passes every requirement (report.html says why each failed)".into(),
        );
    }
    if common.json {
        let mut doc = json!({
            "best": best.zip(runs.as_ref()).map(|(b, r)| json!({
                "sheaves": b.point.sheaves, "cost": b.cost, "lc1": r.lc1.window, "lc2": r.lc2.landing,
            })),
            "failures": failures,
            "report": report_path,
            "wall_time_s": start.elapsed().as_secs_f64(),
        });
        if best.is_none() {
            doc["best_reason"] = json!("no candidate passes every requirement");
        }
        crate::failure::print_json(&doc)?;
    } else {
        print!("{}", super::statics::render(&statics));
        println!();
        print!("{}", super::optimize::render(&opt, false));
        if let (Some(b), Some(r)) = (best, &runs) {
            println!(
                "\nChosen design: {} sheaves. LC1 (sampled): η = {}, payload ±{} (paper ≈ ±10 mm). LC2: lowering {} s, landing {} m/s.",
                b.point.sheaves,
                maybe(r.lc1.window.efficiency(), 4),
                super::text::measured(&r.lc1.window.payload_peak_to_peak_m, 500.0, 1, " mm"),
                maybe(r.lc2.lowering_time(), 2),
                maybe(r.lc2.landing_speed(), 3)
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
