//! Operability (docs/seas.md §9; SPEC §11): a grid of sea states, each an LC3 run of a stated
//! duration and seed; a cell passes when every requirement holds. Weighted by a wave scatter
//! diagram, the passing share of the probability is the design's operability. Cells run in
//! parallel (rayon) and keep the grid's order, so results do not depend on thread count.

use super::shard::Shard;
use crate::params::{ControlMode, Params, SeaKind};
use crate::scenario::load_case::{self, LoadCase};
use crate::scenario::requirement::{Measured, serialize_measured};
use crate::{Error, Result};
use rayon::prelude::*;
use serde::Serialize;

/// Steepest sea state simulated, `2π Hs / (g Tp²)`: steeper waves break (DNV-RP-C205 §3.5.5.4
/// gives 1/15 for Tp ≥ 8 s and up to 1/10 for short waves; 1/10 keeps every state that can exist).
pub const MAX_STEEPNESS: f64 = 0.1;

/// The sea states to run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Grid {
    pub hs_m: Vec<f64>,
    pub tp_s: Vec<f64>,
}

impl Default for Grid {
    /// Hs 0.5…4 m by 0.5, Tp 4…16 s by 2 (8 × 7 cells).
    fn default() -> Self {
        Grid {
            hs_m: (1..=8).map(|i| 0.5 * i as f64).collect(),
            tp_s: (2..=8).map(|i| 2.0 * i as f64).collect(),
        }
    }
}

/// A wave scatter diagram: the probability of each (Hs, Tp) cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scatter {
    pub cells: Vec<(f64, f64, f64)>,
}

impl Scatter {
    /// Parse a CSV `hs_m,tp_s,probability` (`#` lines are comments); probabilities ≥ 0 with a
    /// positive sum (they are normalized). `key` names the input in errors.
    pub fn from_csv(text: &str, key: &str) -> Result<Scatter> {
        use crate::environment::numeric_csv;
        let (header, rows) = numeric_csv::read(text, key)?;
        numeric_csv::expect_header(&header, &["hs_m", "tp_s", "probability"], key)?;
        let mut cells = Vec::new();
        for (n, v) in rows.iter().enumerate() {
            let (hs, tp, pr) = (v[0], v[1], v[2]);
            if !(hs > 0.0 && hs <= 20.0 && (2.0..=30.0).contains(&tp) && pr >= 0.0) {
                return Err(Error::invalid(
                    key,
                    format!("row {}: {hs},{tp},{pr}", n + 1),
                    "0 < hs_m <= 20, 2 <= tp_s <= 30, probability >= 0",
                ));
            }
            cells.push((hs, tp, pr));
        }
        let total: f64 = cells.iter().map(|c| c.2).sum();
        if total <= 0.0 {
            return Err(Error::invalid(
                key,
                "a total probability of 0",
                "a positive total",
            ));
        }
        for c in &mut cells {
            c.2 /= total;
        }
        Ok(Scatter { cells })
    }

    /// The grid of the scatter's Hs and Tp values.
    pub fn grid(&self) -> Grid {
        let unique = |f: fn(&(f64, f64, f64)) -> f64| {
            let mut v: Vec<f64> = self.cells.iter().map(f).collect();
            v.sort_by(f64::total_cmp);
            v.dedup();
            v
        };
        Grid {
            hs_m: unique(|c| c.0),
            tp_s: unique(|c| c.1),
        }
    }

    /// Probability of the cell (Hs, Tp), 0 when the scatter does not list it.
    pub fn probability(&self, hs_m: f64, tp_s: f64) -> f64 {
        self.cells
            .iter()
            .filter(|c| (c.0 - hs_m).abs() < 1e-9 && (c.1 - tp_s).abs() < 1e-9)
            .map(|c| c.2)
            .sum()
    }
}

/// One sea state's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// Position in the grid, Hs-major (`i * tp.len() + j`).
    pub index: usize,
    pub hs_m: f64,
    pub tp_s: f64,
    /// `2π Hs / (g Tp²)`.
    pub steepness: f64,
    /// Run at all (not when steeper than [`MAX_STEEPNESS`]).
    pub simulated: bool,
    pub pass: bool,
    pub rms_efficiency: Measured,
    pub significant_residual_m: Measured,
    /// The first failed requirement, or why the cell was not run or failed to run.
    pub failing: Option<String>,
    /// From the scatter diagram, when one was given.
    pub probability: Option<f64>,
    pub steps: u64,
}

impl Serialize for Cell {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("index", &self.index)?;
        m.serialize_entry("hs_m", &self.hs_m)?;
        m.serialize_entry("tp_s", &self.tp_s)?;
        m.serialize_entry("steepness", &self.steepness)?;
        m.serialize_entry("simulated", &self.simulated)?;
        m.serialize_entry("pass", &self.pass)?;
        // Absent when the cell passes: no output holds a bare `null`.
        if let Some(f) = &self.failing {
            m.serialize_entry("failing", f)?;
        }
        if let Some(p) = self.probability {
            m.serialize_entry("probability", &p)?;
        }
        m.serialize_entry("steps", &self.steps)?;
        m.serialize_entry("measured", &CellMetrics(self))?;
        m.end()
    }
}

struct CellMetrics<'a>(&'a Cell);

impl Serialize for CellMetrics<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        serialize_measured(
            s,
            &[
                ("rms_efficiency", &self.0.rms_efficiency),
                ("significant_residual_m", &self.0.significant_residual_m),
            ],
        )
    }
}

/// An operability study of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Operability {
    pub sheaves: u32,
    pub grid: Grid,
    /// Evaluated record of every cell, after `settling_s` [s].
    pub duration_s: f64,
    pub settling_s: f64,
    /// `sea.seed` of every cell.
    pub seed: u64,
    pub spectrum: &'static str,
    pub controller: &'static str,
    /// The part of the grid this run holds, when it is one shard of a split run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    /// Cells Hs-major: without a shard `cells[i * tp.len() + j]` is `(hs[i], tp[j])`; a
    /// shard holds its cells only, each with its grid `index`.
    pub cells: Vec<Cell>,
    /// Passing share of the scatter's probability [%], when a scatter was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operability_percent: Option<f64>,
}

/// The sea state of one cell laid over `p`: JONSWAP (Pierson–Moskowitz if `p` asks for it) of
/// `hs_m`, `tp_s`, with `duration_s` of record.
pub fn cell_params(p: &Params, hs_m: f64, tp_s: f64, duration_s: f64) -> Params {
    let mut q = p.clone();
    if q.sea.kind != SeaKind::PiersonMoskowitz {
        q.sea.kind = SeaKind::Jonswap;
    }
    q.sea.significant_wave_height_m = hs_m;
    q.sea.peak_period_s = tp_s;
    q.load_cases.sea_duration_s = duration_s;
    q
}

fn run_cell(p: &Params, sheaves: u32, index: usize, hs_m: f64, tp_s: f64, duration_s: f64) -> Cell {
    let steepness = 2.0 * std::f64::consts::PI * hs_m / (p.environment.gravity_m_s2 * tp_s * tp_s);
    let mut cell = Cell {
        index,
        hs_m,
        tp_s,
        steepness,
        simulated: false,
        pass: false,
        rms_efficiency: Err("not simulated".into()),
        significant_residual_m: Err("not simulated".into()),
        failing: None,
        probability: None,
        steps: 0,
    };
    if steepness > MAX_STEEPNESS {
        let why = format!("steepness {steepness:.3} > {MAX_STEEPNESS}: the waves would break");
        cell.rms_efficiency = Err(why.clone());
        cell.significant_residual_m = Err(why.clone());
        cell.failing = Some(why);
        return cell;
    }
    cell.simulated = true;
    match load_case::run(
        &cell_params(p, hs_m, tp_s, duration_s),
        sheaves,
        LoadCase::Sea,
        None,
    ) {
        Ok((_, s)) => {
            let failures = s.requirements.failures();
            cell.pass = failures.is_empty();
            cell.failing = failures.into_iter().next();
            if let Some(m) = &s.sea {
                cell.rms_efficiency = m.rms_efficiency.clone();
                cell.significant_residual_m = Ok(m.significant_residual_m);
            }
            cell.steps = s.solver.solver.steps;
        }
        Err(e) => {
            cell.rms_efficiency = Err(e.to_string());
            cell.significant_residual_m = Err(e.to_string());
            cell.failing = Some(e.to_string());
        }
    }
    cell
}

/// Passing share of the probability [%] of a complete set of cells in index order, when each
/// carries a probability (one expression for single runs and merged shards: same bytes).
pub fn operability_percent(cells: &[Cell]) -> Option<f64> {
    let mut passing = 0.0;
    for c in cells {
        if c.pass {
            passing += c.probability?;
        }
        c.probability?;
    }
    Some(100.0 * passing)
}

/// Run every cell of `grid` (those `shard` picks, when given) for design `p` (its drive
/// already applied) with `mode`; with a `scatter`, weight the passing cells by it (`progress`
/// is called once per finished cell).
#[allow(clippy::too_many_arguments)]
pub fn operability(
    p: &Params,
    sheaves: u32,
    grid: &Grid,
    duration_s: f64,
    mode: ControlMode,
    scatter: Option<&Scatter>,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<Operability> {
    Params::check_sheaves("sheaves", sheaves)?;
    if grid.hs_m.is_empty() || grid.tp_s.is_empty() {
        return Err(Error::invalid(
            "grid",
            "no cells",
            "at least one Hs and one Tp",
        ));
    }
    let mut q = p.clone();
    q.controller.mode = mode;
    let points: Vec<(f64, f64)> = grid
        .hs_m
        .iter()
        .flat_map(|h| grid.tp_s.iter().map(move |t| (*h, *t)))
        .collect();
    let mut cells: Vec<Cell> = Shard::indices(shard, points.len())
        .par_iter()
        .map(|&i| {
            let (hs, tp) = points[i];
            let c = run_cell(&q, sheaves, i, hs, tp, duration_s);
            progress();
            c
        })
        .collect();
    if let Some(s) = scatter {
        for c in &mut cells {
            c.probability = Some(s.probability(c.hs_m, c.tp_s));
        }
    }
    let operability_percent = match shard {
        None => operability_percent(&cells),
        Some(_) => None,
    };
    Ok(Operability {
        sheaves,
        grid: grid.clone(),
        duration_s,
        settling_s: p.load_cases.sea_settling_s,
        seed: p.sea.seed,
        spectrum: match p.sea.kind {
            SeaKind::PiersonMoskowitz => "pierson-moskowitz",
            _ => "jonswap",
        },
        controller: match mode {
            ControlMode::Sampled => "sampled",
            ControlMode::Continuous => "continuous",
        },
        shard,
        cells,
        operability_percent,
    })
}
