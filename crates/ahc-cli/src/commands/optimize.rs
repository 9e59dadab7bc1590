//! `ahc optimize`: every candidate sized, tuned and simulated; the cheapest feasible one wins.

use crate::RequirementFailed;
use crate::cli::{Common, OptimizeSweep};
use crate::terminal::Table;
use crate::terminal::progress::{Progress, Show};
use ahc::design::catalog::Catalog;
use ahc::design::optimize::{Document, Optimization, ShardDocument};
use ahc::design::shard::Shard;
use ahc::paper;
use ahc::params::{ControlMode, Params};
use ahc::pipeline;
use ahc_io::display::grouped;
use ahc_io::families;
use ahc_io::manifest::{candidates_entries, manifest, shard_manifest};
use ahc_io::{RunDir, Sources, write_json};
use ahc_io::{lists, load};
use anyhow::Result;
use std::path::Path;
use std::time::Instant;

/// What the flags ask for, each checked: `ahc slurm optimize` checks them the same way before it
/// writes a script.
pub struct Inputs {
    pub sources: Sources,
    pub params: Params,
    pub catalog: Catalog,
    pub sheaves: Vec<u32>,
    pub space: bool,
    pub mode: ControlMode,
    /// `--quiet`: no progress.
    pub quiet: bool,
}

impl Inputs {
    pub fn of(common: &Common, sweep: &OptimizeSweep) -> Result<Inputs> {
        let sources = common.sources();
        let params = load::config(&sources)?;
        let catalog = load::catalog(&sources)?;
        let sheaves = lists::sheave_list(sweep.sheaves.sheaves.as_deref())?;
        let mode = ControlMode::sampled_if(sweep.sampled);
        Ok(Inputs {
            sources,
            params,
            catalog,
            sheaves,
            space: sweep.space,
            mode,
            quiet: common.quiet,
        })
    }

    /// Candidates of the sweep (with `shard`, of that shard).
    pub fn candidates(&self, shard: Option<Shard>) -> usize {
        pipeline::design_sweep_len(&self.sheaves, self.space, &self.catalog, shard)
    }
}

/// Run the sweep with a progress bar on stderr; returns the result and its wall time.
fn sweep(i: &Inputs) -> (Optimization, f64) {
    let show = Show::Now.unless(i.quiet);
    let progress = Progress::start(show, "optimize", i.candidates(None) as u64, "candidates");
    let start = Instant::now();
    let o = pipeline::design_sweep(&i.params, &i.catalog, &i.sheaves, i.space, i.mode, &|| {
        progress.inc()
    });
    progress.finish();
    (o, start.elapsed().as_secs_f64())
}

pub fn run(common: &Common, sweep: &OptimizeSweep, out: &Path, shard: Option<&str>) -> Result<()> {
    let shard = Shard::parse_flag(shard, "--shard")?;
    let inputs = Inputs::of(common, sweep)?;
    let dir = RunDir::prepare(out)?;
    if let Some(shard) = shard {
        return run_shard(common, &inputs, shard, dir);
    }
    let (o, wall) = self::sweep(&inputs);
    let doc = Document::of(&o, wall);
    write_json(&dir.path().join("optimize.json"), &doc)?;
    dir.commit(manifest(
        "optimize",
        &inputs.sources,
        &inputs.params,
        candidates_entries(&o.candidates),
    ))?;
    if common.json {
        crate::failure::print_json(&doc)?;
    } else {
        print!("{}", render(&o, sweep.space));
        println!(
            "{} candidates in {wall:.2} s wall; wrote {}",
            o.candidates.len(),
            out.join("optimize.json").display()
        );
    }
    match o.best {
        Some(_) => Ok(()),
        None => Err(RequirementFailed("no candidate passes every requirement".into()).into()),
    }
}

/// One shard of the sweep: its candidates, unranked, and a manifest that says which shard of
/// which inputs it is (`ahc merge` checks them). Exits 0: whether any candidate wins is the
/// merge's to say.
fn run_shard(common: &Common, i: &Inputs, shard: Shard, dir: RunDir) -> Result<()> {
    let picked = i.candidates(Some(shard));
    let progress = Progress::start(
        Show::Now.unless(i.quiet),
        "optimize",
        picked as u64,
        "candidates",
    );
    let start = Instant::now();
    let sweep = pipeline::design_shard(
        &i.params,
        &i.catalog,
        &i.sheaves,
        i.space,
        i.mode,
        shard,
        &|| progress.inc(),
    );
    progress.finish();
    let wall = start.elapsed().as_secs_f64();
    let candidates = sweep.candidates.iter().map(|c| &c.candidate);
    let mut m = manifest(
        "optimize",
        &i.sources,
        &i.params,
        candidates_entries(candidates),
    );
    m["shard"] = shard_manifest(shard, sweep.points, &i.catalog)?;
    let doc = ShardDocument::of(&sweep, wall);
    write_json(&dir.path().join("optimize.json"), &doc)?;
    let written = dir.target().join("optimize.json");
    dir.commit(m)?;
    if common.json {
        crate::failure::print_json(&doc)?;
    } else {
        println!(
            "shard {}/{}: {picked} of {} candidates in {wall:.2} s wall; wrote {}",
            shard.index,
            shard.count,
            sweep.points,
            written.display()
        );
    }
    Ok(())
}

/// Table-4-like text: costs next to the paper's, simulated Table-3 quantities, the verdicts.
pub fn render(o: &Optimization, space: bool) -> String {
    let mut t = Table::default();
    let shown: Vec<usize> = if space {
        o.pareto.clone()
    } else {
        (0..o.candidates.len()).collect()
    };
    let col = |f: &dyn Fn(&ahc::design::optimize::Candidate) -> String| {
        shown
            .iter()
            .map(|&i| f(&o.candidates[i]))
            .collect::<Vec<_>>()
    };
    let num = |v: Option<f64>, d: usize| v.map_or("–".to_string(), |v| format!("{v:.d$}"));
    t.row(
        "sheaves",
        col(&|c| {
            format!(
                "{}{}",
                c.point.sheaves,
                if Some(c) == o.best.map(|i| &o.candidates[i]) {
                    " *"
                } else {
                    ""
                }
            )
        }),
    );
    if space {
        t.row(
            "drum [mm]",
            col(&|c| format!("{:.0}", c.drum_diameter_m * 1e3)),
        );
        t.row(
            "gear ratio",
            col(&|c| {
                c.sizing
                    .as_ref()
                    .map_or("–".into(), |s| format!("{}", s.gearbox.ratio))
            }),
        );
    }
    t.row(
        "mechanical cost",
        col(&|c| num(c.cost.as_ref().map(|k| k.mechanical), 2)),
    );
    t.row(
        "  paper Table 4",
        col(&|c| num(paper::table4(c.point.sheaves).map(|p| p.mechanical), 2)),
    );
    t.row(
        "hydraulic cost",
        col(&|c| num(c.cost.as_ref().map(|k| k.hydraulic), 2)),
    );
    t.row(
        "  paper Table 4",
        col(&|c| num(paper::table4(c.point.sheaves).map(|p| p.hydraulic), 2)),
    );
    t.row(
        "total cost",
        col(&|c| num(c.cost.as_ref().map(|k| k.total), 2)),
    );
    t.row(
        "  paper Table 4",
        col(&|c| num(paper::table4(c.point.sheaves).map(|p| p.total), 2)),
    );
    t.row(
        "static fall force [N]",
        col(&|c| grouped(c.static_fall_force_n)),
    );
    t.row(
        "LC1 mean fall force [N]",
        col(&|c| {
            c.lc1
                .as_ref()
                .map_or("–".into(), |r| grouped(r.mean_fall_force_n))
        }),
    );
    t.row(
        "  paper simulated [N]",
        col(&|c| {
            paper::table3(c.point.sheaves)
                .map_or("–".into(), |p| grouped(p.simulated_wire_force_n))
        }),
    );
    t.row(
        "LC1 mean drum torque [N m]",
        col(&|c| {
            c.lc1
                .as_ref()
                .map_or("–".into(), |r| grouped(r.mean_drum_torque_nm))
        }),
    );
    t.row(
        "  paper simulated [N m]",
        col(&|c| {
            paper::table3(c.point.sheaves)
                .map_or("–".into(), |p| grouped(p.simulated_drum_torque_nm))
        }),
    );
    t.row(
        "LC1 efficiency",
        col(&|c| num(c.lc1.as_ref().and_then(|r| r.window.efficiency()), 4)),
    );
    let landing = |c: &ahc::design::optimize::Candidate| c.lc2.as_ref()?.landing.clone();
    t.row(
        "LC2 lowering time [s]",
        col(&|c| num(landing(c).and_then(|l| l.lowering_time_s.ok()), 2)),
    );
    t.row(
        "LC2 landing speed [m/s]",
        col(&|c| num(landing(c).and_then(|l| l.landing_speed_m_s.ok()), 3)),
    );
    t.row(
        "LC2 landed efficiency",
        col(&|c| num(c.lc2.as_ref().and_then(|r| r.window.efficiency()), 4)),
    );
    t.row(
        "LC2 max wire tension [N]",
        col(&|c| {
            c.lc2
                .as_ref()
                .map_or("–".into(), |r| grouped(r.max_wire_force_n))
        }),
    );
    let mut out = format!(
        "Design optimization ({}; * = cheapest design that passes every requirement)\n",
        if space {
            "Pareto front of cost vs LC1 efficiency"
        } else {
            "paper §6.2, Table 4"
        }
    );
    out.push_str(&t.render());
    for &i in &shown {
        let c = &o.candidates[i];
        out.push_str(&format!(
            "  {:>2} sheaves{}: {}\n",
            c.point.sheaves,
            c.point
                .drum
                .as_ref()
                .map(|d| format!(" {d}"))
                .unwrap_or_default(),
            c.verdict
        ));
    }
    if o.best.is_none() {
        out.push_str("No candidate passes every requirement.\n");
    }
    out
}

/// `ahc optimize --families`: every family for every sheave count, side by side, costed over
/// its life (docs/model.md §15.6); the run and its files are the library's and ahc-io's, which
/// Python's `ahc.optimize_families` shares.
pub fn run_families(common: &Common, sweep: &OptimizeSweep, out: &Path, list: &str) -> Result<()> {
    let kinds = ahc::design::families::parse_families(list, "--families")?;
    let i = Inputs::of(common, sweep)?;
    let dir = RunDir::prepare(out)?;
    let total = (kinds.len() * i.sheaves.len()) as u64;
    let progress = Progress::start(Show::Now.unless(i.quiet), "optimize", total, "candidates");
    let start = Instant::now();
    let run = pipeline::families(&i.params, &i.catalog, &i.sheaves, &kinds, i.mode, &|| {
        progress.inc()
    });
    progress.finish();
    let run = run?;
    let wall = start.elapsed().as_secs_f64();
    families::write_families(dir, &run, &i.params, &i.sources, wall)?;
    let o = &run.optimization;
    if common.json {
        crate::failure::print_json(&families::families_document(&run, Some(wall))?)?;
    } else {
        print!("{}", render_families(o));
        println!(
            "{} candidates in {wall:.2} s wall; wrote {}, plots/{}.svg|png, plots/{}.svg|png and {}",
            o.candidates.len(),
            out.join(families::DOCUMENT).display(),
            families::EFFICIENCY_FIGURE,
            families::BAND_FIGURE,
            out.join(families::PAGE).display()
        );
    }
    match o.best {
        Some(_) => Ok(()),
        None => Err(RequirementFailed("no candidate passes every requirement".into()).into()),
    }
}

/// The families side by side: cost split, η in LC1 and LC2, energy per hour and peak power.
fn render_families(o: &ahc::design::families::FamiliesOptimization) -> String {
    let mut t = Table::default();
    let num = |v: Option<f64>, d: usize| v.map_or("–".to_string(), |v| format!("{v:.d$}"));
    let cells = |f: &dyn Fn(&ahc::design::families::FamilyCandidate) -> String| {
        o.candidates.iter().map(f).collect::<Vec<_>>()
    };
    t.row(
        "family",
        (0..o.candidates.len())
            .map(|i| {
                let star = if o.best == Some(i) { " *" } else { "" };
                format!("{}{star}", o.candidates[i].family.name())
            })
            .collect::<Vec<_>>(),
    );
    t.row("sheaves", cells(&|c| c.candidate.point.sheaves.to_string()));
    t.row(
        "components",
        cells(&|c| num(c.candidate.cost.as_ref().map(|k| k.total), 2)),
    );
    t.row(
        "energy cost / year",
        cells(&|c| num(c.life_cycle.map(|l| l.energy_per_year), 2)),
    );
    t.row(
        "life-cycle cost",
        cells(&|c| num(c.life_cycle.map(|l| l.total), 2)),
    );
    let eta = |r: &Option<ahc::design::optimize::CaseResult>| {
        num(
            r.as_ref()
                .and_then(|r| r.window.compensation_efficiency.clone().ok())
                .map(|e| 100.0 * e),
            1,
        )
    };
    t.row("LC1 η [%]", cells(&|c| eta(&c.candidate.lc1)));
    t.row("LC2 η [%]", cells(&|c| eta(&c.candidate.lc2)));
    let kw = |c: &ahc::design::families::FamilyCandidate,
              f: fn(&ahc::design::optimize::CaseResult) -> Option<f64>| {
        num(c.candidate.lc1.as_ref().and_then(f).map(|w| w / 1e3), 1)
    };
    t.row("LC1 mean [kW]", cells(&|c| kw(c, |r| r.hpu_mean_power_w)));
    t.row("LC1 peak [kW]", cells(&|c| kw(c, |r| r.hpu_peak_power_w)));
    t.row(
        "passes",
        cells(&|c| if c.candidate.feasible { "yes" } else { "no" }.to_string()),
    );
    let mut s = t.render();
    for c in &o.candidates {
        s.push_str(&format!(
            "{} {}: {}\n",
            c.family.name(),
            c.candidate.point.sheaves,
            c.candidate.verdict
        ));
    }
    s
}
