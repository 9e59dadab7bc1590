//! Lift-plan benchmarks (run: `cargo bench -p ahc --bench plan`): one sea state of a plan —
//! every seed's record run in parallel, their maxima fitted and the criteria judged
//! (`design::plan::evaluate`). Load case 3 on the paper's rig (7 sheaves, continuous
//! controller) at Hs 2.5 m, Tp 8 s with the plan's defaults, 20 seeds × 3 h; and a station at
//! 1,000 m on its lift line (3 sheaves) with 5 seeds × 20 min. Each case reports the wall
//! time, the simulated seconds per wall second over all cores, the process's peak resident
//! memory and the plan document's bytes per simulated hour. Set `AHC_PLAN_SEEDS` and
//! `AHC_PLAN_PERIOD_S` to run the first case smaller.

use ahc::design::catalog::Catalog;
use ahc::design::plan::{Hooks, PlanPhase, SweepSettings, evaluate};
use ahc::params::{ControlMode, Params};
use ahc::pipeline::plan_phase_params;
use std::fmt::Write;
use std::time::Instant;

mod report;
use report::{machine, write_perf_table};

/// The process's peak resident set so far [MB] (Linux `VmHWM`).
fn peak_rss_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            let line = s.lines().find(|l| l.starts_with("VmHWM:"))?.to_string();
            line.split_whitespace().nth(1)?.parse::<f64>().ok()
        })
        .map_or(0.0, |kb| kb / 1024.0)
}

struct Row {
    name: String,
    seeds: u32,
    record_s: f64,
    simulated_s: f64,
    wall_s: f64,
    steps: u64,
    rss_mb: f64,
    bytes_per_hour: f64,
}

fn case(name: &str, phase: PlanPhase, sheaves: u32, seeds: u32, period_s: f64) -> Row {
    let mut p = Params::default();
    p.controller.mode = ControlMode::Continuous;
    p.plan.seeds = seeds;
    p.load_cases.reference_period_s = period_s;
    let (phases, _, _) = plan_phase_params(&p, &Catalog::embedded(), sheaves, &[phase])
        .expect("the phase's drive sizes");
    let settings = SweepSettings::of(&p);
    let start = Instant::now();
    let e = evaluate(
        &phases[0].1,
        sheaves,
        phase,
        2.5,
        8.0,
        &settings,
        Hooks::progress(&|| ()),
    )
    .expect("the sea state runs");
    let wall_s = start.elapsed().as_secs_f64();
    let simulated_s = seeds as f64 * (p.load_cases.sea_settling_s + period_s);
    let bytes = serde_json::to_vec(&e).expect("serializes").len() as f64;
    let row = Row {
        name: name.into(),
        seeds,
        record_s: period_s,
        simulated_s,
        wall_s,
        steps: e.seeds.iter().map(|s| s.steps).sum(),
        rss_mb: peak_rss_mb(),
        bytes_per_hour: bytes / (simulated_s / 3600.0),
    };
    eprintln!(
        "{name}: {seeds} seeds × {period_s} s in {wall_s:.1} s wall, {:.0}× real time over all \
         cores, {} steps, peak RSS {:.0} MB, {:.0} B per simulated hour",
        simulated_s / wall_s,
        row.steps,
        row.rss_mb,
        row.bytes_per_hour
    );
    row
}

fn main() {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    let seeds = env("AHC_PLAN_SEEDS").map_or(20, |s| s as u32);
    let period = env("AHC_PLAN_PERIOD_S").unwrap_or(10_800.0);
    let rows = [
        case("LC3 n=7 continuous", PlanPhase::Sea, 7, seeds, period),
        case(
            "station 1000 m, n=3",
            PlanPhase::Station { depth_m: 1000.0 },
            3,
            5,
            1200.0,
        ),
    ];
    let mut t = format!("\n{}\n\n", machine());
    t.push_str(
        "| case | seeds × record | simulated | wall | real-time factor (all cores) | steps | peak RSS | plan.json per simulated hour |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for r in &rows {
        let _ = writeln!(
            t,
            "| {} | {} × {:.0} s | {:.0} s | {:.1} s | {:.0}× | {} | {:.0} MB | {:.0} B |",
            r.name,
            r.seeds,
            r.record_s,
            r.simulated_s,
            r.wall_s,
            r.simulated_s / r.wall_s,
            r.steps,
            r.rss_mb,
            r.bytes_per_hour
        );
    }
    t.push('\n');
    write_perf_table("plan", &t);
}
