//! The files of an operability grid (docs/outputs.md §10) — `operability.json` (the library's
//! document with the wall time), `operability.csv` (one row per cell) and the η_rms heat map
//! `plots/operability_eta.{svg,png}` — and the Hs × Tp table the terminal and the report show.
//! `ahc operability` and the study's overview write the same files.

use crate::Result;
use crate::display::{self, PERCENT};
use crate::heatmap::{HeatCell, HeatMap};
use crate::plots::write_chart;
use crate::timeseries::csv_number;
use crate::{write_atomic, write_json};
use ahc::design::operability::{Cell, Operability};
use std::path::Path;

/// Name of the heat map under `plots/`.
pub const HEAT_MAP: &str = "operability_eta";

/// `operability.json`, `operability.csv` and `plots/operability_eta.*` of `o` into `dir`
/// (`wall_time_s` when the grid ran alone, not inside a study).
pub fn write_operability(dir: &Path, o: &Operability, wall_time_s: Option<f64>) -> Result<()> {
    write_json(
        &dir.join("operability.json"),
        &crate::timed_document(o, wall_time_s)?,
    )?;
    write_atomic(&dir.join("operability.csv"), &csv(o)?)?;
    write_chart(&dir.join("plots"), HEAT_MAP, &heat_map(o))
}

/// Every position of the Hs × Tp grid, Hs-major, with its cell (`None` where a shard of a split
/// run does not hold it).
fn placed(o: &Operability) -> Vec<Option<&Cell>> {
    let mut at = vec![None; o.grid.hs_m.len() * o.grid.tp_s.len()];
    for c in &o.cells {
        if let Some(slot) = at.get_mut(c.index) {
            *slot = Some(c);
        }
    }
    at
}

/// Cells by row of the Hs × Tp grid.
fn rows(o: &Operability) -> Vec<(f64, Vec<Option<&Cell>>)> {
    let n = o.grid.tp_s.len().max(1);
    let at = placed(o);
    o.grid
        .hs_m
        .iter()
        .copied()
        .zip(at.chunks(n).map(<[_]>::to_vec))
        .collect()
}

/// Text of a grid position no cell of this run holds.
const ABSENT: &str = "not run here";

/// What stopped a cell, short: the failed requirement's short name (`relief`), `breaking` for
/// a sea state too steep to exist, `run failed` when its simulation failed; `None` when it
/// passes.
pub fn short_failure(c: &Cell) -> Option<String> {
    if c.pass {
        return None;
    }
    if !c.simulated {
        return Some("breaking".into());
    }
    let key = c.failing.as_deref()?.split_whitespace().next()?;
    Some(match display::short_label(key) {
        Some(s) => s.to_string(),
        None if c.rms_efficiency.is_err() => "run failed".into(),
        None => key.to_string(),
    })
}

/// The human name of what stopped a cell (`load pressure |p_A − p_B| (below relief)`).
pub fn failure_name(c: &Cell) -> Option<String> {
    let first = c.failing.as_deref()?.split_whitespace().next()?;
    Some(match (c.simulated, display::short_label(first)) {
        (false, _) => "breaking waves (steepness above 0.1): not simulated".into(),
        (true, Some(_)) => display::label(first).to_string(),
        (true, None) => c.failing.clone().unwrap_or_default(),
    })
}

/// η_rms of a cell in %, one decimal.
fn eta(c: &Cell) -> Option<String> {
    c.rms_efficiency
        .as_ref()
        .ok()
        .map(|v| format!("{:.1}", PERCENT.scale * v))
}

/// The Hs × Tp table, largest Hs on top as in the heat map: header, then `(fails in the row,
/// cells)`, each cell η_rms in % with `mark` after a failing one, `breaking` for a cell not
/// simulated.
pub fn table(o: &Operability, mark: &str) -> (Vec<String>, Vec<(bool, Vec<String>)>) {
    let mut header = vec!["Hs [m] \\ Tp [s]".to_string()];
    header.extend(o.grid.tp_s.iter().map(|t| display::tick(*t)));
    let body = rows(o)
        .into_iter()
        .rev()
        .map(|(hs, cells)| {
            let mut row = vec![display::tick(hs)];
            row.extend(cells.iter().map(|c| match c {
                None => ABSENT.into(),
                Some(c) => match (c.simulated, eta(c)) {
                    (false, _) => "breaking".into(),
                    // Blank where the mark would be, so the numbers of a column line up.
                    (true, Some(v)) if c.pass => {
                        format!("{v} {}", " ".repeat(mark.chars().count()))
                    }
                    (true, Some(v)) => format!("{v} {mark}"),
                    (true, None) => format!("– {mark}"),
                },
            }));
            (cells.iter().flatten().any(|c| !c.pass), row)
        })
        .collect();
    (header, body)
}

/// The settings of the run in one line: spectrum, record, settling, seed, controller.
pub fn settings(o: &Operability) -> String {
    format!(
        "{} sheaves, {}, {} s record after {} s settling, seed {}, {} controller",
        o.sheaves,
        match o.spectrum.as_str() {
            "pierson-moskowitz" => "Pierson–Moskowitz",
            _ => "JONSWAP",
        },
        display::tick(o.duration_s),
        display::tick(o.settling_s),
        o.seed,
        o.controller
    )
}

/// `operability.csv`: one row per cell, Hs-major; an empty metric cell when it was not
/// computed (`failing` says why), an empty `probability` without a scatter diagram.
pub fn csv(o: &Operability) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "hs_m",
        "tp_s",
        "steepness",
        "simulated",
        "pass",
        "rms_efficiency",
        "significant_residual_m",
        "failing",
        "probability",
        "steps",
    ])?;
    let num = |v: &Result<f64, String>| v.as_ref().map_or(String::new(), |v| csv_number(*v));
    for c in &o.cells {
        w.write_record([
            csv_number(c.hs_m),
            csv_number(c.tp_s),
            csv_number(c.steepness),
            c.simulated.to_string(),
            c.pass.to_string(),
            num(&c.rms_efficiency),
            num(&c.significant_residual_m),
            c.failing.clone().unwrap_or_default(),
            c.probability.map_or(String::new(), csv_number),
            c.steps.to_string(),
        ])?;
    }
    Ok(w.into_inner()?)
}

/// The colour scale of η_rms [%]: from the lowest value in the grid, rounded down to 5 %, to
/// 100 %, but spanning 5 % at least and 20 % at most (lower cells take the end colour; their
/// labels give the value), so the differences near the requirement stay visible.
fn scale(o: &Operability) -> (f64, f64) {
    let lowest = o
        .cells
        .iter()
        .filter_map(|c| c.rms_efficiency.as_ref().ok())
        .map(|v| PERCENT.scale * v)
        .fold(f64::INFINITY, f64::min);
    let lo = if lowest.is_finite() {
        (lowest / 5.0).floor() * 5.0
    } else {
        90.0
    };
    (lo.clamp(80.0, 95.0), 100.0)
}

/// The η_rms heat map of `o`: Hs up, Tp across.
pub fn heat_map(o: &Operability) -> HeatMap {
    let mut title = "Operability: RMS compensation η_rms over Hs × Tp".to_string();
    if let Some(p) = o.operability_percent {
        title.push_str(&format!(" — operable {p:.1} % of the time"));
    }
    let cells = placed(o)
        .into_iter()
        .map(|c| {
            let Some(c) = c else {
                return HeatCell {
                    value: None,
                    text: vec![ABSENT.into()],
                    fail: false,
                };
            };
            let short = short_failure(c);
            let mut text: Vec<String> = if c.simulated {
                vec![eta(c).unwrap_or_else(|| "–".into())]
            } else {
                vec![]
            };
            text.extend(short);
            HeatCell {
                value: c.rms_efficiency.as_ref().ok().map(|v| PERCENT.scale * v),
                text,
                fail: c.simulated && !c.pass,
            }
        })
        .collect();
    HeatMap {
        title,
        subtitle: settings(o),
        x_label: "peak period Tp [s]".into(),
        y_label: "significant wave height Hs [m]".into(),
        columns: o.grid.tp_s.iter().map(|t| display::tick(*t)).collect(),
        rows: o.grid.hs_m.iter().map(|h| display::tick(*h)).collect(),
        cells,
        scale: scale(o),
        scale_label: "η_rms [%]".into(),
        fail_legend: "fails a requirement (named)".into(),
        blank_legend: "not simulated: steeper than 0.1, waves break".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ahc::design::operability::Grid;

    /// `operability.csv` writes a zero without its sign (`-0.0` is rounding noise) and every
    /// number as a float.
    #[test]
    fn the_csv_writes_no_negative_zero() {
        let cell = Cell {
            index: 0,
            hs_m: 1.0,
            tp_s: 8.0,
            steepness: 0.01,
            simulated: true,
            pass: true,
            rms_efficiency: Ok(-0.0),
            significant_residual_m: Ok(-0.0),
            failing: None,
            probability: Some(-0.0),
            steps: 3,
        };
        let o = Operability {
            sheaves: 7,
            grid: Grid {
                hs_m: vec![1.0],
                tp_s: vec![8.0],
            },
            duration_s: 30.0,
            settling_s: 60.0,
            seed: 7,
            spectrum: "jonswap".into(),
            controller: "continuous".into(),
            shard: None,
            cells: vec![cell],
            operability_percent: None,
        };
        let text = String::from_utf8(csv(&o).unwrap()).unwrap();
        let row = text.lines().nth(1).unwrap();
        assert_eq!(row, "1.0,8.0,0.01,true,true,0.0,0.0,,0.0,3");
        assert!(!text.contains("-0"), "{text}");
    }
}
