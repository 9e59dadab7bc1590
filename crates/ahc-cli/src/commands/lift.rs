//! `ahc lift`: the library's subsea lift (`pipeline::lift`) on one design, written as
//! `lift.json`, `lift.csv`, three figures, `lift.html` and a manifest, and shown as the phase
//! table. Failing phases are the result, not an error: exit 0. With `--shard K/N` only that
//! shard's phases run; `ahc merge` joins the shards.

use super::simulate::flag_names;
use crate::cli::{Common, LiftArgs, LiftSweep};
use crate::terminal::Table;
use crate::terminal::progress::{Progress, Show};
use ahc::design::shard::Shard;
use ahc::params::Params;
use ahc::pipeline::{self, LiftRun};
use ahc_io::lift::{self, drive_text, write_lift};
use ahc_io::lists::{self, parse_list};
use ahc_io::manifest::{entries_used_by, manifest, shard_manifest};
use ahc_io::{RunDir, load};
use anyhow::Result;
use std::time::Instant;

/// What the flags ask for, each checked (bad input names its flag or key) before any work:
/// `ahc slurm lift` checks them the same way before it writes a script.
pub struct Inputs {
    pub sources: ahc_io::Sources,
    pub params: Params,
    pub catalog: ahc::design::catalog::Catalog,
    pub sheaves: u32,
    pub depths: Vec<f64>,
}

impl Inputs {
    pub fn of(common: &Common, a: &LiftSweep) -> Result<Inputs> {
        let sources = common.sources();
        let params = load::config(&sources)?;
        let sheaves = lists::single_sheave(a.sheaves.sheaves.as_deref(), &params)?;
        let catalog = load::catalog(&sources)?;
        let depths = parse_list("--depths", &a.depths, "lift.station_depth_m")?;
        pipeline::checked_duration(a.duration).map_err(|e| flag_names(e, a.duration, None))?;
        // Bad depths stop before any progress shows.
        for &depth_m in &depths {
            ahc::scenario::lift::Phase::Station { depth_m }
                .params(&params)
                .map_err(depth_flag)?;
        }
        Ok(Inputs {
            sources,
            params,
            catalog,
            sheaves,
            depths,
        })
    }

    /// In air, the splash zone, each station with both feedbacks, the landing: the points a
    /// shard splits.
    pub fn phases(&self) -> usize {
        pipeline::lift_phase_count(&self.depths)
    }
}

pub fn run(a: &LiftArgs) -> Result<()> {
    let common = &a.common;
    let shard = Shard::parse_flag(a.shard.as_deref(), "--shard")?;
    let inputs = Inputs::of(common, &a.sweep)?;
    let Inputs {
        sources,
        params,
        catalog,
        sheaves,
        depths,
    } = &inputs;
    let duration = a.sweep.duration;
    let dir = RunDir::prepare(&a.out)?;
    let phases = Shard::indices(shard, inputs.phases()).len();
    let show = Show::Now.unless(common.quiet);
    let progress = Progress::start(show, "lift", phases as u64, "phases");
    let start = Instant::now();
    let result = pipeline::lift_shard(params, catalog, *sheaves, depths, duration, shard, &|| {
        progress.inc()
    });
    progress.finish();
    let run = result.map_err(|e| flag_names(e, duration, None))?;
    let wall = start.elapsed().as_secs_f64();
    write_lift(dir.path(), &run, Some(wall))?;
    let used = entries_used_by(run.sizing.as_ref(), true);
    let mut m = manifest("lift", sources, params, used);
    if let Some(shard) = shard {
        m["shard"] = shard_manifest(shard, inputs.phases(), catalog)?;
    }
    dir.commit(m)?;
    if common.json {
        crate::failure::print_json(&ahc_io::timed_document(&run, Some(wall))?)?;
    } else {
        print!("{}", render(&run));
    }
    eprintln!(
        "{phases} phases in {wall:.1} s wall; wrote {}/ (lift.json, lift.csv, lift.html, plots/lift_*.svg|png, manifest.json)",
        a.out.display()
    );
    Ok(())
}

/// The library names a station's depth `depths`; on the command line it is `--depths`.
fn depth_flag(e: ahc::Error) -> anyhow::Error {
    match e {
        ahc::Error::InvalidParameter {
            key,
            value,
            allowed,
        } if key == "depths" => ahc_io::Error::bad_value("--depths", value, allowed).into(),
        e => e.into(),
    }
}

/// The terminal text: the drive, the sea's band, the phase table and what failed.
fn render(run: &LiftRun) -> String {
    let mut out = format!("Subsea lift — {} sheaves", run.sheaves);
    if let Some(sz) = &run.sizing {
        out.push_str(&format!(
            "; drive sized for the heaviest phase: {}",
            drive_text(sz)
        ));
    }
    out.push_str(&format!(
        "\nsea: peak period {:.1} s, 90 % of its energy in {:.1}–{:.1} s\n",
        run.peak_period_s, run.wave_band_s.0, run.wave_band_s.1
    ));
    let (header, rows) = lift::table(run);
    let mut t = Table::default();
    t.row(header[0].clone(), header[1..].to_vec());
    for (_, r) in rows {
        t.row(r[0].clone(), r[1..].to_vec());
    }
    out.push_str(&t.render());
    let failures = lift::failures(run);
    if failures.is_empty() {
        out.push_str("every phase passes its requirements\n");
    } else {
        out.push_str(&format!(
            "{} of {} phase runs fail a requirement:\n",
            run.phases
                .iter()
                .filter(|p| !p.summary.requirements.failures().is_empty())
                .count(),
            run.phases.len()
        ));
        for f in failures {
            out.push_str(&format!("  ✗ {f}\n"));
        }
    }
    out
}
