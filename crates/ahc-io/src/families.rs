//! The files of `ahc optimize --families` and Python's `ahc.optimize_families(out=...)`
//! (docs/outputs.md §6): `families.json` (the library's run with the wall time),
//! `plots/families_efficiency.svg|png` (LC1's compensation efficiency of every family against
//! the heave amplitude, beside the paper's quoted figures for passive compensation,
//! docs/model.md §15.5), `plots/families_efficiency_band.svg|png` (the same across the wave
//! band's periods) and `families.html`, which puts the families' costs, energy,
//! efficiencies and verdicts side by side, so that both front ends write the same run
//! directory.

use crate::display::{PERCENT, fixed, tick};
use crate::manifest::{candidates_entries, manifest};
use crate::plots::{Chart, Level, PALETTE, Series, Stroke, write_chart};
use crate::report::{esc, flat_params, meaning, table, verdict};
use crate::{Result, RunDir, Sources, write_atomic, write_json};
use ahc::design::families::{
    EfficiencySweep, FamilyCandidate, FamilyPoint, lossless_spring_efficiency,
};
use ahc::params::{CompensatorKind, Params};
use ahc::pipeline::FamiliesRun;
use std::fmt::Write as _;
use std::path::Path;

/// Names of the figures under `plots/`: against the heave amplitude, across the wave band.
pub const EFFICIENCY_FIGURE: &str = "families_efficiency";
pub const BAND_FIGURE: &str = "families_efficiency_band";

/// What an efficiency sweep varies: the heave's amplitude or its period.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Axis {
    Amplitude,
    Period,
}

impl Axis {
    fn of(self, p: &FamilyPoint) -> f64 {
        match self {
            Axis::Amplitude => p.amplitude_m,
            Axis::Period => p.period_s,
        }
    }
    fn unit(self) -> &'static str {
        match self {
            Axis::Amplitude => "m",
            Axis::Period => "s",
        }
    }
    fn label(self) -> &'static str {
        match self {
            Axis::Amplitude => "heave amplitude",
            Axis::Period => "heave period",
        }
    }
}
/// The run's document and page.
pub const DOCUMENT: &str = "families.json";
pub const PAGE: &str = "families.html";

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
    let band = &run.efficiency_by_period;
    write_chart(
        &out.join("plots"),
        BAND_FIGURE,
        &band_chart(&band.points, band.sheaves, params),
    )?;
    write_atomic(&out.join(PAGE), html(run, params)?.as_bytes())?;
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

/// One curve per family of η against `axis`; a heave a family has no value for (no catalogue
/// drive for it) is left out of its curve.
fn family_series(points: &[FamilyPoint], axis: Axis) -> Vec<Series> {
    // One colour per family whichever run it is in: its place among every family.
    let color = |kind: CompensatorKind| {
        let i = CompensatorKind::ALL.iter().position(|k| *k == kind);
        PALETTE[i.unwrap_or(0) % PALETTE.len()]
    };
    kinds(points)
        .into_iter()
        .map(|kind| Series {
            name: kind.name().to_string(),
            points: (points.iter())
                .filter(|p| p.kind == kind)
                .filter_map(|p| {
                    let eta = p.compensation_efficiency.clone().ok()?;
                    Some((axis.of(p), PERCENT.scale * eta))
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
        .collect()
}

/// η's axis: 0 … 105 %, down to the lowest value where one is negative (a payload moving
/// more than the rig) so that no point is drawn at the edge.
fn eta_range(points: &[FamilyPoint]) -> (f64, f64) {
    let lowest = (points.iter())
        .filter_map(|p| p.compensation_efficiency.clone().ok())
        .fold(0.0, f64::min);
    let low = if lowest < 0.0 {
        (PERCENT.scale * lowest - 5.0).floor()
    } else {
        0.0
    };
    (low, 105.0)
}

/// η against heave amplitude, one curve per family, beside the paper's quoted figures.
pub fn efficiency_chart(points: &[FamilyPoint], sheaves: u32) -> Chart {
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
        series: family_series(points, Axis::Amplitude),
        levels: vec![
            level(PAPER_LARGE_HEAVE, true, PALETTE[5]),
            level(PAPER_SMALL_HEAVE, false, PALETTE[6]),
        ],
        y_range: Some(eta_range(points)),
        ..Chart::default()
    }
}

/// η against the heave period at one amplitude, one curve per family, with the lossless gas
/// spring's bound `1 − 1/((T/T_w)² − 1)` where it isolates (docs/model.md §15.5).
pub fn band_chart(points: &[FamilyPoint], sheaves: u32, params: &Params) -> Chart {
    let mut series = family_series(points, Axis::Period);
    let periods: Vec<f64> = points.iter().map(|p| p.period_s).collect();
    let (low, high) = (
        periods.iter().copied().fold(f64::INFINITY, f64::min),
        periods.iter().copied().fold(0.0, f64::max),
    );
    let bound: Vec<(f64, f64)> = (0..=100)
        .map(|i| low + (high - low) * f64::from(i) / 100.0)
        .filter_map(|t| Some((t, PERCENT.scale * transmissibility_bound(params, t)?)))
        .collect();
    if !bound.is_empty() {
        series.push(Series {
            name: format!(
                "lossless {} s gas spring",
                tick(params.compensator.spring_period_s)
            ),
            points: bound,
            color: PALETTE[4],
            stroke: Stroke::Dashed,
        });
    }
    let amplitude = points.first().map_or(0.0, |p| p.amplitude_m);
    Chart {
        title: format!(
            "LC1 compensation efficiency across the wave band, ±{} m, {sheaves} sheaves",
            tick(amplitude)
        ),
        x_label: "heave period [s]".into(),
        y_label: "compensation efficiency η [%]".into(),
        series,
        y_range: Some(eta_range(points)),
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

/// A candidate's name for a reader: `passive, 3 sheaves`.
fn name(c: &FamilyCandidate) -> String {
    format!("{}, {} sheaves", c.family.name(), c.candidate.point.sheaves)
}

/// A value with `d` decimals, or a dash.
fn cell(v: Option<f64>, d: usize) -> String {
    v.map_or("–".into(), |v| fixed(v, d))
}

/// `a, b and c`.
fn listed(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// The verdict in a table cell: the winner, a passing candidate's extra cost over its life, or
/// that it fails (the reasons follow the table).
fn short_verdict(c: &FamilyCandidate, winner: bool, best_total: Option<f64>) -> String {
    let k = &c.candidate;
    match (winner, k.feasible, c.life_cycle, best_total) {
        (true, _, _, _) => "winner".into(),
        (false, true, Some(l), Some(best)) => format!("passes, +{}", fixed(l.total - best, 2)),
        (false, true, _, _) => "passes".into(),
        (false, false, _, _) if k.failure.is_some() => "stopped (below)".into(),
        (false, false, _, _) => "fails (below)".into(),
    }
}

/// The side-by-side table: one column per candidate as the terminal shows them, sheave count by
/// sheave count so that the families of one count stand together, the winner starred.
fn candidates_table(h: &mut String, run: &FamiliesRun) {
    let o = &run.optimization;
    let mut order: Vec<usize> = (0..o.candidates.len()).collect();
    order.sort_by_key(|&i| o.candidates[i].candidate.point.sheaves);
    let best_total = o
        .best
        .and_then(|b| o.candidates[b].life_cycle)
        .map(|l| l.total);
    let mut header = vec!["family".to_string()];
    header.extend(order.iter().map(|&i| {
        let star = if o.best == Some(i) { " ★" } else { "" };
        format!("{}{star}", o.candidates[i].family.name())
    }));
    let row = |label: &str, f: &dyn Fn(usize, &FamilyCandidate) -> String| {
        let mut r = vec![label.to_string()];
        r.extend(order.iter().map(|&i| f(i, &o.candidates[i])));
        ("", r)
    };
    let cost = |f: fn(&ahc::design::cost::Cost) -> f64| {
        move |_: usize, c: &FamilyCandidate| cell(c.candidate.cost.as_ref().map(f), 2)
    };
    let life = |f: fn(&ahc::design::cost::LifeCycle) -> f64| {
        move |_: usize, c: &FamilyCandidate| cell(c.life_cycle.as_ref().map(f), 2)
    };
    let eta = |lc2: bool| {
        move |_: usize, c: &FamilyCandidate| {
            let r = if lc2 {
                &c.candidate.lc2
            } else {
                &c.candidate.lc1
            };
            let e = r.as_ref().and_then(|r| r.window.efficiency());
            cell(e.map(|e| PERCENT.scale * e), 1)
        }
    };
    let kw = |f: fn(&ahc::design::optimize::CaseResult) -> Option<f64>| {
        move |_: usize, c: &FamilyCandidate| {
            cell(c.candidate.lc1.as_ref().and_then(f).map(|w| w / 1e3), 1)
        }
    };
    let rows = vec![
        row("sheaves", &|_, c| c.candidate.point.sheaves.to_string()),
        row("mechanical", &cost(|k| k.mechanical)),
        row("hydraulic drive", &cost(|k| k.hydraulic - k.compensator())),
        row("compensator", &cost(|k| k.compensator())),
        row("components", &cost(|k| k.total)),
        row("energy cost / year", &life(|l| l.energy_per_year)),
        row("energy cost over life", &life(|l| l.energy)),
        row("life-cycle cost", &life(|l| l.total)),
        row("LC1 η [%]", &eta(false)),
        row("LC2 η [%]", &eta(true)),
        row("LC1 mean [kW]", &kw(|r| r.hpu_mean_power_w)),
        row("LC1 peak [kW]", &kw(|r| r.hpu_peak_power_w)),
        row("verdict", &|i, c| {
            short_verdict(c, o.best == Some(i), best_total)
        }),
    ];
    h.push_str("<div class=\"across\">");
    table(h, &header, &rows);
    h.push_str("</div>");
}

/// The inputs that decide the comparison: every `[cost]` and `[compensator]` key, and the
/// heave and requirement load case 1 runs against, with their meaning from the schema.
fn inputs_table(h: &mut String, params: &Params, families: &[CompensatorKind]) -> Result<()> {
    let extra = [
        "heave.amplitude_m",
        "heave.frequency_hz",
        "load_cases.min_compensation_efficiency",
    ];
    let rows: Vec<(&str, Vec<String>)> = flat_params(params)?
        .into_iter()
        .filter(|(key, _)| {
            key.starts_with("cost.") || key.starts_with("compensator.") || extra.contains(&&**key)
        })
        .map(|(key, value)| {
            let value = match key.as_str() {
                "compensator.kind" => {
                    let names: Vec<String> = families.iter().map(|k| k.name().into()).collect();
                    format!("{} in turn", listed(&names))
                }
                _ => value,
            };
            let meaning = meaning(&key);
            ("", vec![key, value, meaning])
        })
        .collect();
    table(h, &["key", "value", "meaning"].map(String::from), &rows);
    Ok(())
}

/// `values` in % with their amplitudes: `1.3, 43.4 and 63.3 % at 0.5, 1 and 2 m`.
fn at_amplitudes(values: &[(f64, f64)]) -> String {
    let etas: Vec<String> = values
        .iter()
        .map(|(_, e)| fixed(PERCENT.scale * e, 1))
        .collect();
    let amplitudes: Vec<String> = values.iter().map(|(a, _)| tick(*a)).collect();
    format!("{} % at {} m", listed(&etas), listed(&amplitudes))
}

/// The figure's caption: what it shows, and the passive family's η beside the paper's quoted
/// figures, said as docs/model.md §15.5 explains them.
fn caption(run: &FamiliesRun, params: &Params) -> String {
    let by = &run.efficiency_by_amplitude;
    let heave_period = 1.0 / params.heave.frequency_hz;
    let mut s = format!(
        "LC1's compensation efficiency η of each family against the heave amplitude on {} \
         sheaves under the {} s heave, every design sized for the amplitude it runs \
         (docs/model.md §15.5). The two level lines are the paper's figures for passive \
         compensation: ca. {} % when the heave is above ~{} m, ca. {} % below ~{} m.",
        by.sheaves,
        tick(heave_period),
        PAPER_LARGE_HEAVE.0,
        PAPER_LARGE_HEAVE.1,
        PAPER_SMALL_HEAVE.0,
        PAPER_SMALL_HEAVE.1,
    );
    let passive: Vec<(f64, f64)> = (by.points.iter())
        .filter(|p| p.kind == CompensatorKind::Passive)
        .filter_map(|p| Some((p.amplitude_m, p.compensation_efficiency.clone().ok()?)))
        .collect();
    if passive.is_empty() {
        s.push_str(" No passive family ran with a value to set beside them.");
        return s;
    }
    let small: Vec<(f64, f64)> = (passive.iter().copied())
        .filter(|(a, _)| *a <= PAPER_SMALL_HEAVE.1)
        .collect();
    let large: Vec<(f64, f64)> = (passive.iter().copied())
        .filter(|(a, _)| *a >= PAPER_LARGE_HEAVE.1)
        .collect();
    let mut parts = Vec::new();
    if !small.is_empty() {
        parts.push(format!(
            "{} against the paper's {} %",
            at_amplitudes(&small),
            PAPER_SMALL_HEAVE.0
        ));
    }
    if !large.is_empty() {
        parts.push(format!(
            "{} against its {} %",
            at_amplitudes(&large),
            PAPER_LARGE_HEAVE.0
        ));
    }
    if !parts.is_empty() {
        let _ = write!(s, " The passive family here: {}.", parts.join("; "));
    }
    let bound = transmissibility_bound(params, heave_period).map(|b| {
        format!(
            " (at most {} % for the {} s spring)",
            fixed(PERCENT.scale * b, 1),
            tick(params.compensator.spring_period_s)
        )
    });
    let _ = write!(
        s,
        " Its η rises with the heave as the paper's claim does: at small heave the seals' \
         breakaway force holds the crown and the payload rides the heave; at large heave the gas \
         spring's transmissibility{} less the orifice's losses bounds it. Seal friction, orifice \
         and spring period are assumptions (the [compensator] keys below), not fitted to the \
         paper's figures.",
        bound.unwrap_or_default()
    );
    s
}

/// The lossless gas spring's efficiency under a heave of `heave_period_s`
/// ([`lossless_spring_efficiency`]).
fn transmissibility_bound(params: &Params, heave_period_s: f64) -> Option<f64> {
    lossless_spring_efficiency(params.compensator.spring_period_s, heave_period_s)
}

/// η of every family at every heave of `sweep` along `axis`, as its figure draws it, and why
/// a heave has no value.
fn sweep_table(h: &mut String, sweep: &EfficiencySweep, axis: Axis) {
    let mut xs: Vec<f64> = sweep.points.iter().map(|p| axis.of(p)).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut header = vec![format!("LC1 η [%] at {}", axis.label())];
    header.extend(xs.iter().map(|x| format!("{} {}", tick(*x), axis.unit())));
    let rows: Vec<(&str, Vec<String>)> = kinds(&sweep.points)
        .into_iter()
        .map(|kind| {
            let mut row = vec![kind.name().to_string()];
            row.extend(xs.iter().map(|x| {
                let p = (sweep.points.iter()).find(|p| p.kind == kind && axis.of(p) == *x);
                let eta = p.and_then(|p| p.compensation_efficiency.clone().ok());
                cell(eta.map(|e| PERCENT.scale * e), 1)
            }));
            ("", row)
        })
        .collect();
    table(h, &header, &rows);
    // Each reason once, with the points it holds for, without the error's list of what is
    // allowed (families.json keeps the whole text).
    let mut missing: Vec<(String, Vec<String>)> = Vec::new();
    for p in &sweep.points {
        let Err(why) = &p.compensation_efficiency else {
            continue;
        };
        let why = why.split(" (allowed: ").next().unwrap_or(why).to_string();
        let at = format!("{} at {} {}", p.kind.name(), tick(axis.of(p)), axis.unit());
        match missing.iter_mut().find(|(w, _)| *w == why) {
            Some((_, points)) => points.push(at),
            None => missing.push((why, vec![at])),
        }
    }
    if !missing.is_empty() {
        h.push_str("<p>No value (–), as families.json gives it:</p><ul>");
        for (why, points) in missing {
            let _ = write!(h, "<li>{}: {}</li>", esc(&listed(&points)), esc(&why));
        }
        h.push_str("</ul>");
    }
}

/// The band figure's caption: what it shows and why the passive family's η moves with the
/// period (docs/model.md §15.5).
fn band_caption(run: &FamiliesRun, params: &Params) -> String {
    let band = &run.efficiency_by_period;
    let amplitude = band
        .points
        .first()
        .map_or(params.heave.amplitude_m, |p| p.amplitude_m);
    format!(
        "LC1's compensation efficiency η of each family at ±{} m of heave against its period on \
         {} sheaves, every design sized for the heave it runs. The purple dashed line is the bound of a \
         lossless gas spring of the {} s design period, 1 − 1/((T/T_w)² − 1): the shorter the \
         heave's period against the spring's, the better it isolates, and the larger the \
         payload's inertia force against the seals' fixed breakaway force. In a long swell, \
         nearer the spring's own period, the passive family passes more of the heave to the \
         load; the active and semi-active families' drums compensate every period the \
         catalogue has a drive fast enough for.",
        tick(amplitude),
        band.sheaves,
        tick(params.compensator.spring_period_s),
    )
}

/// A sweep's section: its heading, its figure under `plots/` with `caption`, and its table.
fn sweep_section(
    h: &mut String,
    (title, figure): (&str, &str),
    caption: &str,
    sweep: &EfficiencySweep,
    axis: Axis,
) {
    let _ = write!(
        h,
        "<h2>{title}</h2><figure><img src=\"plots/{figure}.svg\" alt=\"LC1 compensation \
         efficiency of each family against the {}\"><figcaption>{}</figcaption></figure>",
        axis.label(),
        esc(caption)
    );
    h.push_str("<div class=\"across\">");
    sweep_table(h, sweep, axis);
    h.push_str("</div>");
}

/// `families.html`: what ran, the winner, the candidates side by side with each failing one's
/// reasons, the efficiency against the heave amplitude and across the wave band, and the
/// inputs.
fn html(run: &FamiliesRun, params: &Params) -> Result<String> {
    let o = &run.optimization;
    let families = kinds(&run.efficiency_by_amplitude.points);
    let names: Vec<String> = families.iter().map(|k| k.name().to_string()).collect();
    let mut counts: Vec<u32> = (o.candidates.iter())
        .map(|c| c.candidate.point.sheaves)
        .collect();
    counts.sort_unstable();
    counts.dedup();
    let counts: Vec<String> = counts.iter().map(u32::to_string).collect();
    let mut h = crate::lift::page_start("ahc optimize --families");
    let _ = write!(
        h,
        "<h1>Compensation families side by side: {} on {} sheaves</h1>",
        esc(&listed(&names)),
        listed(&counts)
    );
    let c = &params.cost;
    let _ = write!(
        h,
        "<p>Each family is sized from the catalogue for every sheave count (the passive family's \
         drive for holding and lowering only; the passive and semi-active families' cylinders \
         and gas bottles), tuned, run through load case 1 (±{} m heave at {} s) and load case 2 \
         (lowering onto the seabed), and costed over its life: its components plus the HPU's \
         mean power in load case 1 for {} h a year at {} a kWh, discounted over {} years at \
         {} % (docs/model.md §15.6). The cheapest over its life that passes every requirement \
         wins. Costs are in the cost model's units (the paper's Table 4 units); every config \
         key the run used is in manifest.json.</p>",
        tick(params.heave.amplitude_m),
        tick(1.0 / params.heave.frequency_hz),
        tick(c.operating_hours_per_year),
        crate::display::scientific(c.energy_price_per_kwh),
        tick(c.years),
        tick(PERCENT.scale * c.discount_rate),
    );
    match o.best.map(|b| &o.candidates[b]) {
        Some(w) => {
            let l = w.life_cycle.expect("the winner has a life-cycle cost");
            let _ = write!(
                h,
                "<p><b>Winner: {}</b> (★), {} over its life: {} for its components and {} for \
                 its energy ({} a year).</p>",
                esc(&name(w)),
                fixed(l.total, 2),
                fixed(l.components, 2),
                fixed(l.energy, 2),
                fixed(l.energy_per_year, 2)
            );
        }
        None => {
            let _ = write!(
                h,
                "<p><b>No candidate passes every requirement</b>; the reasons follow the table. \
                 The efficiencies against the heave are drawn on rig.sheaves = {}.</p>",
                run.efficiency_by_amplitude.sheaves
            );
        }
    }
    h.push_str("<h2>Candidates</h2>");
    candidates_table(&mut h, run);
    h.push_str(
        "<p>Mechanical: travelling block, sheaves, wire and drum; hydraulic drive: gearbox, \
         motors, servo valves, HPUs and their accumulators; compensator: the crown's cylinders \
         and gas bottles (families.json counts them in <code>hydraulic</code>). Energy cost per \
         year at the HPU's mean power in load case 1 (LC1 mean), over life its present value. \
         η is LC1's over its window and LC2's over the landed window.</p>",
    );
    let failing: Vec<&FamilyCandidate> = (o.candidates.iter())
        .filter(|c| !c.candidate.feasible)
        .collect();
    if !failing.is_empty() {
        h.push_str("<h3>Why each failing candidate fails</h3><ul>");
        for c in failing {
            let why = verdict(&c.candidate);
            let why = why.strip_prefix("fails: ").unwrap_or(&why);
            let _ = write!(h, "<li><b>{}</b>: {}</li>", esc(&name(c)), esc(why));
        }
        h.push_str("</ul>");
    }
    sweep_section(
        &mut h,
        ("Efficiency against the heave amplitude", EFFICIENCY_FIGURE),
        &caption(run, params),
        &run.efficiency_by_amplitude,
        Axis::Amplitude,
    );
    sweep_section(
        &mut h,
        ("Efficiency across the wave band", BAND_FIGURE),
        &band_caption(run, params),
        &run.efficiency_by_period,
        Axis::Period,
    );
    h.push_str("<h2>Inputs</h2><div class=\"inputs\">");
    inputs_table(&mut h, params, &families)?;
    h.push_str("</div>");
    h.push_str("</body></html>\n");
    Ok(h)
}
