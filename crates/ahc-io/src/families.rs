//! The files of `ahc optimize --families` (docs/outputs.md §6): `families.json` (the library's
//! run with the wall time) and `plots/families_efficiency.svg|png` (LC1's compensation
//! efficiency of every family against the heave amplitude, beside the paper's quoted figures
//! for passive compensation, docs/model.md §15.5).

use crate::display::PERCENT;
use crate::manifest::{candidates_entries, manifest};
use crate::plots::{Chart, Level, PALETTE, Series, Stroke, write_chart};
use crate::{Result, RunDir, Sources, write_json};
use ahc::design::families::FamilyPoint;
use ahc::params::{CompensatorKind, Params};
use ahc::pipeline::FamiliesRun;
use std::path::Path;

/// Name of the figure under `plots/`.
pub const EFFICIENCY_FIGURE: &str = "families_efficiency";
/// The run's document.
pub const DOCUMENT: &str = "families.json";

/// The paper's figures for passive compensation (paper §1: "ca. 85 % efficiency when ship
/// heave is > ~4 m, but only ca. 40 % when < ~2 m"): η [%] and the heave [m] it is quoted for.
const PAPER_LARGE_HEAVE: (f64, f64) = (85.0, 4.0);
const PAPER_SMALL_HEAVE: (f64, f64) = (40.0, 2.0);

/// The document of `families.json`: the run with `wall_time_s` when given; the CLI prints it
/// with `--json` and Python returns it.
pub fn families_document(run: &FamiliesRun, wall_time_s: Option<f64>) -> Result<serde_json::Value> {
    crate::timed_document(run, wall_time_s)
}

/// Every file of `run` into `dir`, then the directory moved into place with its manifest;
/// `sources` and `params` are the inputs it ran on.
pub fn write_families(
    dir: RunDir,
    run: &FamiliesRun,
    params: &Params,
    sources: &Sources,
    wall_time_s: f64,
) -> Result<()> {
    let out = dir.path();
    write_json(
        &out.join(DOCUMENT),
        &families_document(run, Some(wall_time_s))?,
    )?;
    let by = &run.efficiency_by_amplitude;
    write_efficiency(out, &by.points, by.sheaves)?;
    let candidates = run.optimization.candidates.iter().map(|c| &c.candidate);
    dir.commit(manifest(
        "optimize",
        sources,
        params,
        candidates_entries(candidates),
    ))
}

/// The families of `points` in the order they ran.
fn kinds(points: &[FamilyPoint]) -> Vec<CompensatorKind> {
    let mut kinds: Vec<CompensatorKind> = Vec::new();
    for p in points {
        if !kinds.contains(&p.kind) {
            kinds.push(p.kind);
        }
    }
    kinds
}

/// η against heave amplitude, one curve per family; an amplitude a family has no value for
/// (no catalogue drive for that heave) is left out of its curve.
pub fn efficiency_chart(points: &[FamilyPoint], sheaves: u32) -> Chart {
    // One colour per family whichever run it is in: its place among every family.
    let color = |kind: CompensatorKind| {
        let i = CompensatorKind::ALL.iter().position(|k| *k == kind);
        PALETTE[i.unwrap_or(0) % PALETTE.len()]
    };
    let series = kinds(points)
        .into_iter()
        .map(|kind| Series {
            name: kind.name().to_string(),
            points: (points.iter())
                .filter(|p| p.kind == kind)
                .filter_map(|p| {
                    let eta = p.compensation_efficiency.clone().ok()?;
                    Some((p.amplitude_m, PERCENT.scale * eta))
                })
                .collect(),
            color: color(kind),
            // Active and semi-active lie on one another near 100 %: the active wide and pale
            // below, the semi-active dashed over it.
            stroke: match kind {
                CompensatorKind::Active => Stroke::Wide,
                CompensatorKind::Passive => Stroke::Solid,
                CompensatorKind::SemiActive => Stroke::Dashed,
            },
        })
        .collect();
    let level = |(eta, heave): (f64, f64), above: bool, color| Level {
        name: format!(
            "paper: passive ≈ {eta} % when heave {} ~{heave} m",
            if above { ">" } else { "<" }
        ),
        y: eta,
        color,
    };
    Chart {
        title: format!("LC1 compensation efficiency against heave amplitude, {sheaves} sheaves"),
        x_label: "heave amplitude [m]".into(),
        y_label: "compensation efficiency η [%]".into(),
        series,
        levels: vec![
            level(PAPER_LARGE_HEAVE, true, PALETTE[5]),
            level(PAPER_SMALL_HEAVE, false, PALETTE[6]),
        ],
        y_range: Some((0.0, 105.0)),
        ..Chart::default()
    }
}

/// `plots/families_efficiency.svg|png` in `dir`.
pub fn write_efficiency(dir: &Path, points: &[FamilyPoint], sheaves: u32) -> Result<()> {
    write_chart(
        &dir.join("plots"),
        EFFICIENCY_FIGURE,
        &efficiency_chart(points, sheaves),
    )
}
