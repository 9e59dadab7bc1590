//! The three-family optimization benchmark (run: `cargo bench -p ahc --bench families`):
//! active, passive and semi-active for 3 … 13 sheaves — 18 candidates, each sized, its gains
//! derived, and run through load cases 1 and 2 under the continuous controller, in parallel on
//! every core — and the chosen design's cost (`design::families::optimize_families`,
//! docs/model.md §15.6). It reports the wall time of the best of three runs and the range,
//! with the candidates that passed; `AHC_PERF_MD=docs/perf.md` writes the table.

use ahc::design::catalog::Catalog;
use ahc::design::families::{FamiliesOptimization, optimize_families};
use ahc::params::{CompensatorKind, ControlMode, Params};
use std::time::Instant;

mod report;
use report::{machine, write_perf_table};

const SHEAVES: [u32; 6] = [3, 5, 7, 9, 11, 13];

fn families() -> FamiliesOptimization {
    optimize_families(
        &Params::default(),
        &Catalog::embedded(),
        &SHEAVES,
        CompensatorKind::ALL,
        ControlMode::Continuous,
        &|| (),
    )
}

fn main() {
    let mut walls = Vec::new();
    let mut last = None;
    for _ in 0..3 {
        let start = Instant::now();
        last = Some(families());
        walls.push(start.elapsed().as_secs_f64());
    }
    walls.sort_by(f64::total_cmp);
    let o = last.expect("three runs");
    let passed = o.candidates.iter().filter(|c| c.candidate.feasible).count();
    let best = o.best.map_or("none".to_string(), |b| {
        let c = &o.candidates[b];
        format!("{} {}", c.family.name(), c.candidate.point.sheaves)
    });
    eprintln!(
        "families: {} candidates in {:.2} s (best of 3; {:.2}–{:.2} s), {passed} pass, chosen {best}",
        o.candidates.len(),
        walls[0],
        walls[0],
        walls[2]
    );
    let table = format!(
        "\n{}\n\n| case | candidates | wall: best of 3 (range) | pass | chosen |\n|---|---|---|---|---|\n\
         | 3 families × 3 … 13 sheaves, LC1 + LC2 continuous | {} | {:.2} s ({:.2}–{:.2} s) | {passed} | {best} |\n\n",
        machine(),
        o.candidates.len(),
        walls[0],
        walls[0],
        walls[2]
    );
    write_perf_table("families", &table);
    divan::main();
}

#[divan::bench(sample_count = 3)]
fn three_families_3_to_13_sheaves() -> FamiliesOptimization {
    families()
}
