//! `ahc tune`: search the cascade gains for one configuration and print them as config keys.

use crate::cli::{Common, OneSheave};
use crate::terminal::progress::{Progress, Show};
use ahc::watch;
use ahc_io::{lists, load};
use anyhow::Result;
use std::sync::Arc;

pub fn run(common: &Common, sheaves: &OneSheave, iterations: u64) -> Result<()> {
    let params = load::config(&common.sources())?;
    let sheaves = lists::single_sheave(sheaves.sheaves.as_deref(), &params)?;
    let catalog = load::catalog(&common.sources())?;
    // Shown once the drive is chosen (bad input fails before any bar).
    let progress = Arc::new(Progress::start(
        Show::AfterASecond.unless(common.quiet),
        &format!("tune {sheaves} sheaves (LC1 runs, continuous mode)"),
        iterations,
        "simplex steps",
    ));
    let t = watch::watched(progress.clone(), || {
        ahc::pipeline::tune(&params, &catalog, sheaves, iterations, &|| {})
    });
    progress.finish();
    let t = t?;
    if common.json {
        return crate::failure::print_json(&t);
    }
    println!(
        "# {} sheaves: η {:.4} with the derived gains, {:.4} tuned ({:.4} with the tuned gains doubled); {} LC1 runs",
        t.sheaves,
        t.derived_efficiency,
        t.tuned_efficiency,
        t.doubled_gain_efficiency,
        t.evaluations
    );
    println!("[controller]\ngains = \"manual\"");
    println!("position_gain_1_s = {:.4}", t.tuned.position_gain_1_s);
    println!("speed_loop_gain = {:.4}", t.tuned.speed_loop_gain);
    println!(
        "speed_integral_time_s = {:.4}",
        t.tuned.speed_integral_time_s
    );
    Ok(())
}
