//! Operability (docs/seas.md §9; docs/seas.md): a grid of sea states, each an LC3 run of a stated
//! duration and seed; a cell passes when every requirement holds. Weighted by a wave scatter
//! diagram, the passing share of the probability is the design's operability. Cells run in
//! parallel (rayon) and keep the grid's order, so results do not depend on thread count.

use super::shard::{Shard, check_complete};
use crate::params::{ControlMode, Params, SeaKind};
use crate::scenario::load_case::{self, LoadCase};
use crate::scenario::requirement::{Measured, measured_from, serialize_measured};
use crate::{Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Steepest sea state simulated, `2π Hs / (g Tp²)`: steeper waves break (DNV-RP-C205 §3.5.5.4
/// gives 1/15 for Tp ≥ 8 s and up to 1/10 for short waves; 1/10 keeps every state that can exist).
pub const MAX_STEEPNESS: f64 = 0.1;

/// The sea states to run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

impl Grid {
    /// The grid of `hs_m` and `tp_s`; a list left out takes the scatter's values when there is
    /// one, otherwise the default's.
    pub fn of(hs_m: Option<Vec<f64>>, tp_s: Option<Vec<f64>>, scatter: Option<&Scatter>) -> Grid {
        let fallback = scatter.map_or_else(Grid::default, Scatter::grid);
        Grid {
            hs_m: hs_m.unwrap_or(fallback.hs_m),
            tp_s: tp_s.unwrap_or(fallback.tp_s),
        }
    }

    /// Cells of the grid.
    pub fn cells(&self) -> usize {
        self.hs_m.len() * self.tp_s.len()
    }
}

/// A wave scatter diagram: the probability of each (Hs, Tp) cell.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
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
        let mut cells: Vec<(f64, f64, f64)> = Vec::new();
        for (n, v) in rows.iter().enumerate() {
            let (hs, tp, pr) = (v[0], v[1], v[2]);
            let row = format!("{key} row {}", n + 1);
            // The same ranges as the sea state's keys: each cell is run as one.
            Params::check_as(
                "sea.significant_wave_height_m",
                &format!("{row} hs_m"),
                &hs.into(),
            )?;
            Params::check_as("sea.peak_period_s", &format!("{row} tp_s"), &tp.into())?;
            if !(pr.is_finite() && pr >= 0.0) {
                return Err(Error::invalid(format!("{row} probability"), pr, ">= 0"));
            }
            if let Some(first) = cells.iter().position(|c| c.0 == hs && c.1 == tp) {
                return Err(Error::invalid(
                    row,
                    format!("Hs {hs} m, Tp {tp} s"),
                    format!("one row per cell (row {} has this cell)", first + 1),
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

/// A cell as its document holds it (the serialization above), for [`Cell`]'s `Deserialize`.
#[derive(Deserialize)]
struct CellDocument {
    index: usize,
    hs_m: f64,
    tp_s: f64,
    steepness: f64,
    simulated: bool,
    pass: bool,
    #[serde(default)]
    failing: Option<String>,
    #[serde(default)]
    probability: Option<f64>,
    steps: u64,
    measured: CellMetricsDocument,
}

#[derive(Deserialize)]
struct CellMetricsDocument {
    rms_efficiency: Option<f64>,
    #[serde(default)]
    rms_efficiency_reason: Option<String>,
    significant_residual_m: Option<f64>,
    #[serde(default)]
    significant_residual_m_reason: Option<String>,
}

impl<'de> Deserialize<'de> for Cell {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let c = CellDocument::deserialize(d)?;
        let m = c.measured;
        Ok(Cell {
            index: c.index,
            hs_m: c.hs_m,
            tp_s: c.tp_s,
            steepness: c.steepness,
            simulated: c.simulated,
            pass: c.pass,
            rms_efficiency: measured_from(m.rms_efficiency, m.rms_efficiency_reason),
            significant_residual_m: measured_from(
                m.significant_residual_m,
                m.significant_residual_m_reason,
            ),
            failing: c.failing,
            probability: c.probability,
            steps: c.steps,
        })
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

/// An operability study of one design (read back from its document by `ahc merge`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Operability {
    pub sheaves: u32,
    pub grid: Grid,
    /// Evaluated record of every cell, after `settling_s` [s].
    pub duration_s: f64,
    pub settling_s: f64,
    /// `sea.seed` of every cell.
    pub seed: u64,
    pub spectrum: String,
    pub controller: String,
    /// The part of the grid this run holds, when it is one shard of a split run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    /// Cells Hs-major: without a shard `cells[i * tp.len() + j]` is `(hs[i], tp[j])`; a
    /// shard holds its cells only, each with its grid `index`.
    pub cells: Vec<Cell>,
    /// Passing share of the scatter's probability [%], when a scatter was given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub operability_percent: Option<f64>,
}

/// The sea state of one cell laid over `p`: JONSWAP (Pierson–Moskowitz if `p` asks for it) of
/// `hs_m`, `tp_s`, with `duration_s` of record.
pub fn cell_params(p: &Params, hs_m: f64, tp_s: f64, duration_s: f64) -> Params {
    let mut q = crate::environment::irregular(p);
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
        let (s, limit) = crate::scenario::requirement::distinct(steepness, MAX_STEEPNESS);
        let why = format!("steepness {s} > {limit}: the waves would break");
        cell.rms_efficiency = Err(why.clone());
        cell.significant_residual_m = Err(why.clone());
        cell.failing = Some(why);
        return cell;
    }
    cell.simulated = true;
    match load_case::summary(
        &cell_params(p, hs_m, tp_s, duration_s),
        sheaves,
        LoadCase::Sea,
        None,
    ) {
        Ok(s) => {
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

/// The shards of one split grid (each an [`operability`] run of the same inputs with its
/// `shard`), joined into the single run's result: every cell in index order and the percent of
/// [`operability_percent`], as one run computes it.
pub fn merge(parts: Vec<Operability>) -> Result<Operability> {
    let shards = parts
        .iter()
        .map(|p| {
            p.shard
                .ok_or_else(|| Error::invalid("shards", "a whole grid", "shards of one grid"))
        })
        .collect::<Result<Vec<Shard>>>()?;
    check_complete(&shards)?;
    let mut parts = parts.into_iter();
    let mut whole = parts.next().expect("check_complete refuses no shards");
    for p in parts {
        let same = (p.sheaves, &p.grid, p.duration_s, p.settling_s, p.seed)
            == (
                whole.sheaves,
                &whole.grid,
                whole.duration_s,
                whole.settling_s,
                whole.seed,
            )
            && (&p.spectrum, &p.controller) == (&whole.spectrum, &whole.controller);
        if !same {
            return Err(Error::invalid(
                "shards",
                format!("shard {}/{}", p.shard.map_or(0, |s| s.index), shards.len()),
                "shards of one grid: the same design, grid, record, settling, seed, spectrum and controller",
            ));
        }
        whole.cells.extend(p.cells);
    }
    whole.cells.sort_by_key(|c| c.index);
    let n = whole.grid.cells();
    if whole.cells.len() != n || whole.cells.iter().enumerate().any(|(i, c)| c.index != i) {
        return Err(Error::invalid(
            "shards",
            format!("{} cells", whole.cells.len()),
            format!("each of the grid's {n} cells once"),
        ));
    }
    whole.shard = None;
    whole.operability_percent = operability_percent(&whole.cells);
    Ok(whole)
}

/// What [`operability`] refuses before it runs a cell (front ends call it before they start a
/// progress display): a sheave count out of range, an empty grid, and a measured record as the
/// sea, which has one Hs and Tp and cannot be rescaled to the grid's.
pub fn check(p: &Params, sheaves: u32, grid: &Grid) -> Result<()> {
    Params::check_sheaves("sheaves", sheaves)?;
    if grid.hs_m.is_empty() || grid.tp_s.is_empty() {
        return Err(Error::invalid(
            "grid",
            "no cells",
            "at least one Hs and one Tp",
        ));
    }
    if p.sea.kind == SeaKind::TimeSeries {
        return Err(Error::invalid(
            "sea.kind",
            "\"time-series\"",
            "a spectrum for the grid's cells: \"jonswap\" or \"pierson-moskowitz\" (\"sinusoid\" \
             runs JONSWAP); a measured record is one sea state: `ahc simulate --scenario sea`",
        ));
    }
    Ok(())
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
    check(p, sheaves, grid)?;
    let mut q = p.clone();
    q.controller.mode = mode;
    let points: Vec<(f64, f64)> = grid
        .hs_m
        .iter()
        .flat_map(|h| grid.tp_s.iter().map(move |t| (*h, *t)))
        .collect();
    let watch = crate::watch::current();
    let mut cells: Vec<Cell> = Shard::indices(shard, points.len())
        .par_iter()
        .map(|&i| {
            let (hs, tp) = points[i];
            let c = crate::watch::on_worker(watch.as_ref(), || {
                run_cell(&q, sheaves, i, hs, tp, duration_s)
            });
            progress();
            c
        })
        .collect();
    // A stopped cell reads as failed; the grid as a whole did not run.
    if watch.as_ref().is_some_and(|w| w.stop_requested()) {
        return Err(Error::Stopped { t: 0.0 });
    }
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
        }
        .into(),
        controller: match mode {
            ControlMode::Sampled => "sampled",
            ControlMode::Continuous => "continuous",
        }
        .into(),
        shard,
        cells,
        operability_percent,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scatter row is a sea state: the sea keys' ranges hold for it, a cell appears once,
    /// and the probabilities are normalized.
    #[test]
    fn scatter_rows_are_checked_and_normalized() {
        let head = "hs_m,tp_s,probability\n";
        let s = Scatter::from_csv(&format!("{head}1,8,1\n2,8,3\n"), "--scatter").unwrap();
        assert_eq!(s.probability(2.0, 8.0), 0.75);
        for (rows, key) in [
            ("0.01,8,1\n", "--scatter row 1 hs_m"),
            ("1,40,1\n", "--scatter row 1 tp_s"),
            ("1,8,-1\n", "--scatter row 1 probability"),
            ("1,8,1\n2,8,1\n1,8,1\n", "--scatter row 3"),
        ] {
            match Scatter::from_csv(&format!("{head}{rows}"), "--scatter") {
                Err(Error::InvalidParameter { key: k, .. }) => assert_eq!(k, key, "{rows}"),
                other => panic!("{rows}: {other:?}"),
            }
        }
    }

    fn cell(index: usize, pass: bool) -> Cell {
        Cell {
            index,
            hs_m: 1.0 + index as f64,
            tp_s: 8.0,
            steepness: 0.01,
            simulated: index != 2,
            pass,
            rms_efficiency: if index == 2 {
                Err("not simulated".into())
            } else {
                Ok(0.97 + 1e-17 * index as f64)
            },
            significant_residual_m: Ok(f64::INFINITY),
            failing: (!pass).then(|| "lc3.rms_efficiency".into()),
            probability: Some(0.1 * (index + 1) as f64),
            steps: 10 * index as u64,
        }
    }

    fn study(shard: Option<Shard>, cells: Vec<Cell>) -> Operability {
        Operability {
            sheaves: 7,
            grid: Grid {
                hs_m: vec![1.0, 2.0, 3.0],
                tp_s: vec![8.0],
            },
            duration_s: 30.0,
            settling_s: 60.0,
            seed: 7,
            spectrum: "jonswap".into(),
            controller: "continuous".into(),
            operability_percent: shard
                .is_none()
                .then(|| operability_percent(&cells))
                .flatten(),
            shard,
            cells,
        }
    }

    /// A document read back is the study it was written from, and writes the same bytes (a
    /// non-finite metric comes back as its reason).
    #[test]
    fn documents_read_back_and_shards_merge() {
        let one = study(None, vec![cell(0, true), cell(1, false), cell(2, false)]);
        let text = serde_json::to_string(&one).unwrap();
        let back: Operability = serde_json::from_str(&text).unwrap();
        assert_eq!(serde_json::to_string(&back).unwrap(), text);
        let s = |index| Some(Shard { index, count: 2 });
        let parts = vec![
            study(s(2), vec![cell(1, false)]),
            study(s(1), vec![cell(0, true), cell(2, false)]),
        ];
        let merged = merge(parts.clone()).unwrap();
        assert_eq!(serde_json::to_string(&merged).unwrap(), text);
        assert!(merge(parts[..1].to_vec()).is_err());
        let mut other = parts.clone();
        other[0].seed = 8;
        assert!(merge(other).is_err());
    }

    /// A cell too steep to run writes its steepness and the limit alike: four significant
    /// digits, more where fewer would show one number on both sides of the `>`.
    #[test]
    fn breaking_cells_write_steepness_and_limit_alike() {
        let p = Params::default();
        let g = p.environment.gravity_m_s2;
        let cell = run_cell(&p, 7, 0, 4.0, 4.0, 30.0);
        assert!(!cell.simulated);
        assert_eq!(
            cell.failing.as_deref(),
            Some("steepness 0.1601 > 0.1000: the waves would break")
        );
        let tp: f64 = 5.0;
        let hs = 0.10004 * g * tp * tp / (2.0 * std::f64::consts::PI);
        let cell = run_cell(&p, 7, 0, hs, tp, 30.0);
        assert_eq!(
            cell.failing.as_deref(),
            Some("steepness 0.10004 > 0.10000: the waves would break")
        );
    }
}
