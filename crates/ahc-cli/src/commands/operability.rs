//! `ahc operability`: the library's operability grid (`pipeline::operability`) on one design,
//! written as `operability.json`, `operability.csv`, the η_rms heat map and a manifest, and
//! shown as an Hs × Tp table. Failing cells are the result, not an error: exit 0.

use super::simulate::flag_names;
use crate::cli::{Common, OperabilityArgs, OperabilitySweep};
use crate::terminal::Table;
use crate::terminal::progress::{Progress, Show};
use ahc::design::catalog::Catalog;
use ahc::design::operability::{Grid, Operability, Scatter};
use ahc::design::shard::Shard;
use ahc::params::{ControlMode, Params};
use ahc::pipeline;
use ahc_io::display::tick;
use ahc_io::lists::{self, parse_list};
use ahc_io::manifest::{entries_used_by, manifest, shard_manifest};
use ahc_io::operability::{self, failure_name, settings, write_operability};
use ahc_io::{RunDir, Sources, load};
use anyhow::Result;
use std::time::Instant;

/// The grid of `--hs`/`--tp`; a flag left out takes the scatter's values with `--scatter`,
/// otherwise the default (Hs 0.5…4 by 0.5, Tp 4…16 by 2).
fn grid(a: &OperabilitySweep, scatter: Option<&Scatter>) -> Result<Grid> {
    let hs =
        a.hs.as_deref()
            .map(|s| parse_list("--hs", s, "sea.significant_wave_height_m"))
            .transpose()?;
    let tp =
        a.tp.as_deref()
            .map(|s| parse_list("--tp", s, "sea.peak_period_s"))
            .transpose()?;
    Ok(Grid::of(hs, tp, scatter))
}

/// What the flags ask for, each checked (bad input names its flag): `ahc slurm operability`
/// checks them the same way before it writes a script.
pub struct Inputs {
    pub sources: Sources,
    pub params: Params,
    pub catalog: Catalog,
    pub sheaves: u32,
    pub scatter: Option<Scatter>,
    pub grid: Grid,
}

impl Inputs {
    pub fn of(common: &Common, a: &OperabilitySweep) -> Result<Inputs> {
        let sources = common.sources();
        let params = load::config(&sources)?;
        let sheaves = lists::single_sheave(a.sheaves.sheaves.as_deref(), &params)?;
        let catalog = load::catalog(&sources)?;
        let scatter = a
            .scatter
            .as_deref()
            .map(|path| load::scatter(path, "--scatter"))
            .transpose()?;
        let grid = grid(a, scatter.as_ref())?;
        pipeline::check_operability(&params, sheaves, &grid, a.duration)
            .map_err(|e| flag_names(e, a.duration, None))?;
        Ok(Inputs {
            sources,
            params,
            catalog,
            sheaves,
            scatter,
            grid,
        })
    }

    /// Cells of the grid.
    pub fn cells(&self) -> usize {
        self.grid.cells()
    }
}

pub fn run(a: &OperabilityArgs) -> Result<()> {
    let common = &a.common;
    let shard = Shard::parse_flag(a.shard.as_deref(), "--shard")?;
    let inputs = Inputs::of(common, &a.sweep)?;
    let Inputs {
        sources,
        params,
        catalog,
        sheaves,
        scatter,
        grid,
    } = &inputs;
    let dir = RunDir::prepare(&a.out)?;
    let (drive, sizing) = pipeline::drive(params, catalog, *sheaves)?;
    let mode = ControlMode::sampled_if(a.sweep.sampled);
    let cells = Shard::indices(shard, inputs.cells()).len();
    let show = Show::Now.unless(common.quiet);
    let progress = Progress::start(show, "operability", cells as u64, "sea states");
    let start = Instant::now();
    let run = pipeline::OperabilityRun {
        grid,
        duration_s: a.sweep.duration,
        mode,
        scatter: scatter.as_ref(),
        shard,
    };
    let result = pipeline::operability_on(&drive, *sheaves, &run, &|| progress.inc());
    progress.finish();
    let o = result.map_err(|e| flag_names(e, a.sweep.duration, None))?;
    let wall = start.elapsed().as_secs_f64();
    write_operability(dir.path(), &o, Some(wall))?;
    let used = entries_used_by(sizing.as_ref(), true);
    let mut m = manifest("operability", sources, params, used);
    if let Some(shard) = shard {
        m["shard"] = shard_manifest(shard, inputs.cells(), catalog)?;
    }
    dir.commit(m)?;
    if common.json {
        crate::failure::print_json(&ahc_io::timed_document(&o, Some(wall))?)?;
    } else {
        print!("{}", render(&o));
    }
    eprintln!(
        "{cells} sea states in {wall:.1} s wall; wrote {}/ (operability.json, operability.csv, plots/{}.svg|png, manifest.json)",
        a.out.display(),
        operability::HEAT_MAP
    );
    Ok(())
}

/// The terminal text: settings, the Hs × Tp table of η_rms, what failed, the operability.
fn render(o: &Operability) -> String {
    let mut out = format!(
        "Operability — {}\nη_rms [%] per sea state (✗ = fails a requirement; breaking = steeper than 0.1, not simulated)\n",
        settings(o)
    );
    let (header, rows) = operability::table(o, "✗");
    let mut t = Table::default();
    t.row(header[0].clone(), header[1..].to_vec());
    for (_, r) in rows {
        t.row(r[0].clone(), r[1..].to_vec());
    }
    out.push_str(&t.render());
    // What failed, by requirement, in the order first met.
    let mut why: Vec<(String, Vec<String>)> = Vec::new();
    for c in o.cells.iter().filter(|c| c.simulated && !c.pass) {
        let name = failure_name(c).unwrap_or_default();
        let at = format!("{}/{}", tick(c.hs_m), tick(c.tp_s));
        match why.iter_mut().find(|(n, _)| *n == name) {
            Some((_, cells)) => cells.push(at),
            None => why.push((name, vec![at])),
        }
    }
    for (name, cells) in &why {
        out.push_str(&format!(
            "  ✗ {name}: {} cell{} (Hs/Tp {})\n",
            cells.len(),
            if cells.len() == 1 { "" } else { "s" },
            cells.join(", ")
        ));
    }
    let simulated = o.cells.iter().filter(|c| c.simulated).count();
    let passing = o.cells.iter().filter(|c| c.pass).count();
    out.push_str(&format!(
        "{passing} of {} sea states pass ({simulated} simulated)",
        o.cells.len()
    ));
    match o.operability_percent {
        Some(p) => {
            let covered: f64 = o.cells.iter().filter_map(|c| c.probability).sum();
            out.push_str(&format!(
                "; operability {p:.1} % of the scatter diagram's probability"
            ));
            if covered < 1.0 - 1e-9 {
                out.push_str(&format!(
                    " ({:.1} % of it lies outside the grid and counts as not operable)",
                    100.0 * (1.0 - covered)
                ));
            }
            out.push_str(".\n");
        }
        None => out.push_str(" (give --scatter CSV for the operability in %).\n"),
    }
    out
}
