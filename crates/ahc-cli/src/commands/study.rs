//! `ahc study`: the paper's whole study (the library's [`pipeline::study`]) written out by
//! ahc-io — the static table, sizing, optimization, LC1 and LC2 of the chosen design with the
//! uncompensated reference and all figures, and one self-contained `DIR/report.html`, also when
//! no design passes (then it says why) — and summed up on the terminal.

use super::text::maybe;
use crate::RequirementFailed;
use crate::cli::{Common, SheaveList};
use crate::terminal::progress::{Progress, Show};
use ahc::pipeline;
use ahc_io::study::write_study;
use ahc_io::{RunDir, lists, load};
use anyhow::Result;
use serde_json::json;
use std::path::Path;
use std::time::Instant;

pub fn run(common: &Common, sheaves: &SheaveList, target: &Path) -> Result<()> {
    let start = Instant::now();
    let sources = common.sources();
    let params = load::config(&sources)?;
    let catalog = load::catalog(&sources)?;
    let sheaves = lists::sheave_list(sheaves.sheaves.as_deref())?;
    let dir = RunDir::prepare(target)?;
    let show = Show::Now.unless(common.quiet);
    let progress = Progress::start(show, "study", sheaves.len() as u64, "candidates");
    let result = pipeline::study(&params, &catalog, &sheaves, &|| progress.inc());
    progress.finish();
    let result = result?;
    write_study(
        dir,
        &result,
        &params,
        &sources,
        start.elapsed().as_secs_f64(),
    )?;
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
