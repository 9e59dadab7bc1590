//! `ahc plan`: the library's lift plan (`pipeline::plan`) on one design, written by ahc-io as
//! `plan.json`, `plan.csv`, `seeds.csv`, the OPLIM figure, `plan.html` and a manifest, and
//! shown as the OPLIM table. A phase that allows no sea state is a result: exit 0.

use crate::cli::{Common, PlanArgs, PlanSweep};
use crate::terminal::Table;
use crate::terminal::progress::{Progress, Show};
use ahc::design::plan::{AlphaTable, Hooks, Overrides, PlanPhase, seed_runs_at_most};
use ahc::design::shard::Shard;
use ahc::params::Params;
use ahc::pipeline::{self, PlanRun};
use ahc_io::display::{fixed, tick};
use ahc_io::lists::{self, parse_list};
use ahc_io::manifest::{entries_used_by, manifest, shard_manifest};
use ahc_io::plan::{RecordFiles, write_plan};
use ahc_io::{RunDir, load};
use anyhow::Result;
use std::time::Instant;

/// What the flags ask for, each checked (bad input names its flag or key) before any work:
/// `ahc slurm plan` checks them the same way before it writes a script.
pub struct Inputs {
    pub sources: ahc_io::Sources,
    pub params: Params,
    pub catalog: ahc::design::catalog::Catalog,
    pub sheaves: u32,
    pub phases: Vec<PlanPhase>,
    pub tp: Vec<f64>,
    pub hs: Option<Vec<f64>>,
    pub alpha: Option<AlphaTable>,
    pub scatter: Option<ahc::design::operability::Scatter>,
}

impl Inputs {
    pub fn of(common: &Common, a: &PlanSweep) -> Result<Inputs> {
        let sources = common.sources();
        let mut params = load::config(&sources)?;
        // The flags override their config keys, checked by the keys' rules.
        Overrides {
            seeds: a.seeds.map(|n| (n, "--seeds")),
            reference_period_s: a.duration.map(|d| (d, "--duration")),
            planned_duration_h: a.planned_hours.map(|h| (h, "--planned-hours")),
            sampled: a.sampled,
            screen: a.no_screen.then_some(false),
            early_stop: a.early_stop.then_some(true),
        }
        .apply(&mut params)?;
        let sheaves = lists::single_sheave(a.sheaves.sheaves.as_deref(), &params)?;
        let catalog = load::catalog(&sources)?;
        let phases = a
            .phases
            .split(',')
            .map(|t| PlanPhase::parse(t, &params, "--phases").map_err(Into::into))
            .collect::<Result<Vec<_>>>()?;
        let tp = parse_list("--tp", &a.tp, "sea.peak_period_s")?;
        let hs =
            a.hs.as_deref()
                .map(|s| parse_list("--hs", s, "sea.significant_wave_height_m"))
                .transpose()?;
        let alpha = load::plan_alpha(
            &sources,
            &params,
            a.alpha.as_deref().map(|p| (p, "--alpha")),
        )?;
        let scatter = a
            .scatter
            .as_deref()
            .map(|p| load::scatter(p, "--scatter"))
            .transpose()?;
        // The checks the plan makes before its first run: phases that fit the water, the
        // reference period against the sea's zero-crossing period, the α table.
        pipeline::plan_phase_params(&params, &catalog, sheaves, &phases)?;
        if phases.iter().any(|p| p.stationary()) {
            for &t in &tp {
                ahc::design::plan::check_reference_period(&params, t)?;
            }
        }
        if let Some(t) = &alpha {
            t.alpha(params.plan.planned_duration_h, 0.0)?;
        }
        Ok(Inputs {
            sources,
            params,
            catalog,
            sheaves,
            phases,
            tp,
            hs,
            alpha,
            scatter,
        })
    }

    /// Phase × Tp cells: the points a shard splits.
    pub fn cells(&self) -> usize {
        self.phases.len() * self.tp.len()
    }
}

pub fn run(a: &PlanArgs) -> Result<()> {
    let common = &a.common;
    let shard = Shard::parse_flag(a.shard.as_deref(), "--shard")?;
    let inputs = Inputs::of(common, &a.sweep)?;
    let Inputs {
        sources,
        params,
        catalog,
        sheaves,
        phases,
        tp,
        hs,
        alpha,
        scatter,
    } = &inputs;
    let sheaves = *sheaves;
    let dir = RunDir::prepare(&a.out)?;
    let cells = inputs.cells();
    let picked = Shard::indices(shard, cells).len();
    let total = seed_runs_at_most(params, picked, tp, hs.as_deref()) as u64;
    let show = Show::Now.unless(common.quiet);
    let progress = Progress::start(show, "plan", total, "seed runs");
    let start = Instant::now();
    let records = a.sweep.records.then(|| {
        let format = match a.sweep.format {
            crate::cli::Format::Csv => ahc_io::series_file::Format::Csv,
            crate::cli::Format::Parquet => ahc_io::series_file::Format::Parquet,
        };
        RecordFiles::new(dir.path(), format)
    });
    let tick = || progress.inc();
    let hooks = Hooks {
        progress: &tick,
        records: records
            .as_ref()
            .map(|r| r as &dyn ahc::design::plan::Records),
    };
    let result = pipeline::plan(
        params,
        catalog,
        sheaves,
        phases,
        tp,
        hs.as_deref(),
        alpha.as_ref(),
        scatter.as_ref(),
        shard,
        hooks,
    );
    progress.finish();
    let run = match result {
        Ok(run) => run,
        Err(e) => {
            return Err(match records.as_ref().and_then(RecordFiles::take_failure) {
                Some(failure) => failure.into(),
                None => e.into(),
            });
        }
    };
    let wall = start.elapsed().as_secs_f64();
    write_plan(dir.path(), &run, Some(wall))?;
    let used = match (&run.lift_sizing, &run.sea_sizing) {
        (lift, None) => entries_used_by(lift.as_ref(), true),
        (None, sea) => entries_used_by(sea.as_ref(), true),
        (lift, sea) => serde_json::json!({
            "lift": entries_used_by(lift.as_ref(), true),
            "load case 3": entries_used_by(sea.as_ref(), true),
        }),
    };
    let mut m = manifest("plan", sources, params, used);
    if let Some(shard) = shard {
        m["shard"] = shard_manifest(shard, cells, catalog)?;
    }
    dir.commit(m)?;
    if common.json {
        crate::failure::print_json(&ahc_io::timed_document(&run, Some(wall))?)?;
    } else {
        print!("{}", render(&run));
    }
    let runs: usize = run
        .plan
        .cells
        .iter()
        .flat_map(|c| &c.evaluations)
        .map(|e| e.seeds.len())
        .sum();
    eprintln!(
        "{runs} seed runs in {wall:.1} s wall; wrote {}/ (plan.json, plan.csv, seeds.csv, plan.html, plots/plan_oplim.svg|png, manifest.json)",
        a.out.display()
    );
    Ok(())
}

/// The terminal text: the OPLIM table and the governing criteria.
fn render(run: &PlanRun) -> String {
    let p = &run.plan;
    let mut out = format!(
        "Lift plan — {} sheaves; {}{} seeds per sea state, maxima over {} s (stationary phases)\n",
        p.sheaves,
        if p.settings.early_stop { "up to " } else { "" },
        p.settings.seeds,
        tick(p.settings.reference_period_s)
    );
    let (header, rows) = ahc_io::plan::table(run);
    let mut t = Table::default();
    t.row(header[0].clone(), header[1..].to_vec());
    for (_, r) in rows {
        t.row(r[0].clone(), r[1..].to_vec());
    }
    out.push_str(&t.render());
    if let Some(w) = p.workable_percent {
        out.push_str(&format!(
            "the lift may start in {} % of the scatter diagram\n",
            fixed(w, 1)
        ));
    }
    out
}
