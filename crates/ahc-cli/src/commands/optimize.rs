//! `ahc optimize`: every candidate sized, tuned and simulated; the cheapest feasible one wins.

use super::grouped;
use crate::cli::Common;
use crate::config;
use crate::output::{Table, write_json};
use ahc::design::catalog::Catalog;
use ahc::design::optimize::{Optimization, grid_points, optimize, sheave_points};
use ahc::design::paper;
use ahc::params::{ControlMode, Params};
use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// The JSON document: candidates, the best one, the Pareto front, and the wall time.
#[derive(Serialize)]
pub struct Document<'a> {
    pub candidates: &'a [ahc::design::optimize::Candidate],
    pub best: Option<&'a ahc::design::optimize::Candidate>,
    pub pareto: Vec<&'a ahc::design::optimize::Candidate>,
    pub wall_time_s: f64,
}

impl<'a> Document<'a> {
    pub fn of(o: &'a Optimization, wall_time_s: f64) -> Self {
        Document {
            candidates: &o.candidates,
            best: o.best.map(|i| &o.candidates[i]),
            pareto: o.pareto.iter().map(|&i| &o.candidates[i]).collect(),
            wall_time_s,
        }
    }
}

/// Run the sweep with a progress bar on stderr; returns the result and its wall time.
pub fn sweep(
    params: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
    space: bool,
    mode: ControlMode,
) -> (Optimization, f64) {
    let points = if space {
        grid_points(sheaves, catalog)
    } else {
        sheave_points(sheaves)
    };
    let bar = ProgressBar::new(points.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:40}] {pos}/{len} candidates, {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_prefix("optimize");
    let start = Instant::now();
    let o = optimize(params, catalog, &points, mode, &|| bar.inc(1));
    bar.finish_and_clear();
    (o, start.elapsed().as_secs_f64())
}

pub fn run(common: &Common, out: &Path, space: bool, sampled: bool) -> Result<()> {
    let params = config::load(common.config.as_deref())?;
    let catalog = config::load_catalog(common.catalog.as_deref())?;
    let sheaves = config::sheave_list(common.sheaves.as_deref())?;
    let mode = if sampled {
        ControlMode::Sampled
    } else {
        ControlMode::Continuous
    };
    let (o, wall) = sweep(&params, &catalog, &sheaves, space, mode);
    let doc = Document::of(&o, wall);
    write_json(&out.join("optimize.json"), &doc)?;
    if common.json {
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        print!("{}", render(&o, space));
        println!(
            "{} candidates in {wall:.2} s wall; wrote {}",
            o.candidates.len(),
            out.join("optimize.json").display()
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
        col(&|c| num(c.lc1.as_ref().map(|r| r.compensation_efficiency), 4)),
    );
    t.row(
        "LC2 lowering time [s]",
        col(&|c| num(c.lc2.as_ref().and_then(|r| r.lowering_time_s), 2)),
    );
    t.row(
        "LC2 landing speed [m/s]",
        col(&|c| num(c.lc2.as_ref().and_then(|r| r.landing_speed_m_s), 3)),
    );
    t.row(
        "max wire force [N]",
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
