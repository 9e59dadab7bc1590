//! The files of a lift plan (docs/outputs.md §12): `plan.json` (the library's plan with the
//! wall time), `plan.csv` (one row per phase and peak period), `seeds.csv` (every seed's
//! maxima of every sea state run), `plots/plan_oplim.svg|png` (allowable Hs against Tp, one
//! curve per phase) and `plan.html`, which lists the inputs, the criteria and their
//! statistics and the seeds, so that a reviewer can reproduce every number.

use crate::display::{fixed, tick};
use crate::plots::{Chart, PALETTE, Series, Stroke, write_chart};
use crate::report::esc;
use crate::{Result, write_atomic, write_json};
use ahc::design::plan::{BATCH_SEEDS, Cell, Evaluation, ResponseExtremes};
use ahc::pipeline::PlanRun;
use std::fmt::Write as _;
use std::path::Path;

/// Name of the figure under `plots/`.
pub const OPLIM_FIGURE: &str = "plan_oplim";

/// Every file of `run` into `dir`.
pub fn write_plan(dir: &Path, run: &PlanRun, wall_time_s: Option<f64>) -> Result<()> {
    write_json(
        &dir.join("plan.json"),
        &crate::timed_document(run, wall_time_s)?,
    )?;
    write_atomic(&dir.join("plan.csv"), &csv(run)?)?;
    write_atomic(&dir.join("seeds.csv"), &seeds_csv(run)?)?;
    write_chart(&dir.join("plots"), OPLIM_FIGURE, &oplim_chart(run))?;
    write_atomic(&dir.join("plan.html"), html(run).as_bytes())
}

/// A number for CSV: shortest round-trip form, empty when absent.
fn num(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{:?}", v + 0.0))
}

/// `plan.csv`: phase, peak period, OPLIM, whether it is the grid's ceiling, α, OPWF, the
/// sea states run and the criteria that fail above OPLIM.
pub fn csv(run: &PlanRun) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "phase",
        "tp_s",
        "oplim_hs_m",
        "at_ceiling",
        "alpha",
        "opwf_hs_m",
        "sea_states_run",
        "governing",
    ])?;
    for c in &run.plan.cells {
        w.write_record([
            c.label.clone(),
            num(Some(c.tp_s)),
            num(Some(c.oplim_hs_m)),
            c.at_ceiling.to_string(),
            num(c.alpha),
            num(c.opwf_hs_m),
            c.evaluations.len().to_string(),
            c.governing.join("; "),
        ])?;
    }
    Ok(w.into_inner()?)
}

/// `seeds.csv`: one row per seed of every sea state run, with its maxima (SI) and the
/// load case's own failed requirements.
pub fn seeds_csv(run: &PlanRun) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "phase",
        "tp_s",
        "hs_m",
        "seed",
        "slack_share",
        "dynamic_amplification",
        "hook_tension_n",
        "wire_tension_n",
        "payload_excursion_m",
        "valve_stroke",
        "snap_events",
        "contact_speed_m_s",
        "steps",
        "requirement_failures",
    ])?;
    for c in &run.plan.cells {
        for e in &c.evaluations {
            for s in &e.seeds {
                let r = &s.responses;
                w.write_record([
                    c.label.clone(),
                    num(Some(e.tp_s)),
                    num(Some(e.hs_m)),
                    s.seed.to_string(),
                    num(Some(r.slack_share.max)),
                    num(Some(r.dynamic_amplification.max)),
                    num(r.hook_tension_n.as_ref().map(|h| h.max)),
                    num(Some(r.wire_tension_n.max)),
                    num(Some(r.payload_excursion_m.max)),
                    num(Some(r.valve_stroke.max)),
                    r.snap_events.to_string(),
                    num(s.contact_speed_m_s),
                    s.steps.to_string(),
                    s.requirement_failures.join("; "),
                ])?;
            }
        }
    }
    Ok(w.into_inner()?)
}

/// Allowable Hs against Tp: OPLIM of every phase as a solid curve, OPWF dashed beside it, and
/// the grid's top the bisection could reach.
fn oplim_chart(run: &PlanRun) -> Chart {
    let mut series = Vec::new();
    for (i, phase) in run.plan.phases.iter().enumerate() {
        let cells: Vec<&Cell> = run
            .plan
            .cells
            .iter()
            .filter(|c| c.phase == *phase)
            .collect();
        let color = PALETTE[i % PALETTE.len()];
        let label = phase.label();
        series.push(Series {
            name: format!("{label}: OPLIM"),
            points: cells.iter().map(|c| (c.tp_s, c.oplim_hs_m)).collect(),
            color,
            stroke: Stroke::Solid,
        });
        if cells.iter().any(|c| c.opwf_hs_m.is_some()) {
            series.push(Series {
                name: format!("{label}: OPWF = α·OPLIM"),
                points: cells
                    .iter()
                    .filter_map(|c| Some((c.tp_s, c.opwf_hs_m?)))
                    .collect(),
                color,
                stroke: Stroke::Dashed,
            });
        }
    }
    if run.plan.hs_m.is_none()
        && let Some(first) = run.plan.phases.first()
    {
        series.push(Series {
            name: "grid's top: plan.hs_max_m or breaking waves (steepness 1/10)".into(),
            points: (run.plan.cells.iter())
                .filter(|c| c.phase == *first)
                .map(|c| (c.tp_s, c.ceiling_hs_m))
                .collect(),
            color: PALETTE[7],
            stroke: Stroke::Dashed,
        });
    }
    let top = run
        .plan
        .cells
        .iter()
        .map(|c| c.oplim_hs_m.max(c.ceiling_hs_m))
        .fold(run.plan.resolution_m, f64::max);
    Chart {
        title: format!(
            "Allowable sea state per phase: most probable maxima of {}{} seeds",
            if run.plan.settings.early_stop {
                "up to "
            } else {
                ""
            },
            run.plan.settings.seeds
        ),
        x_label: "peak period T_p [s]".into(),
        y_label: "allowable H_s [m]".into(),
        series,
        y_range: Some((0.0, 1.15 * top)),
        ..Chart::default()
    }
}

/// A response's most probable maximum with its interval, or why there is none.
fn mpm_text(r: &ResponseExtremes, scale: f64, decimals: usize) -> String {
    match &r.extremes {
        Some(e) => format!(
            "{} [{} … {}]",
            fixed(scale * e.mpm.value, decimals),
            fixed(scale * e.mpm.low, decimals),
            fixed(scale * e.mpm.high, decimals)
        ),
        None => match r.mpm() {
            Ok(v) => fixed(scale * v, decimals),
            Err(why) => format!("– ({why})"),
        },
    }
}

/// A criterion's name for a reader, and the scale of its values to that unit.
fn criterion_label(name: &str) -> (&'static str, f64) {
    match name {
        "slack" => (
            "slack: fall below static over the minimum static weight",
            1.0,
        ),
        "dynamic_amplification" => ("dynamic amplification factor", 1.0),
        "line_capacity_n" => ("line tension at the maximum weight [kN]", 1e-3),
        "wire_capacity_n" => ("rig wire tension at the maximum weight [kN]", 1e-3),
        "snap_events" => ("snap events", 1.0),
        "contact_speed_m_s" => ("contact speed [m/s]", 1.0),
        _ => ("criterion", 1.0),
    }
}

/// A failed criterion's name and its value against its limit, without the sentence:
/// `dynamic_amplification (value 1.349, limit 1.300)`.
pub fn short_failure(failure: &str) -> String {
    let name = failure.split([' ', ':']).next().unwrap_or(failure);
    match failure.rfind(" (") {
        Some(at) => format!("{name}{}", &failure[at..]),
        None => name.to_string(),
    }
}

/// The rows of one sea state run: the criteria with limit, value and verdict.
fn criteria_rows(e: &Evaluation) -> Vec<(&'static str, Vec<String>)> {
    e.criteria
        .entries()
        .into_iter()
        .map(|(name, r)| {
            let (label, scale) = criterion_label(name);
            let shown = |v: f64| {
                let (v, l) = ahc::scenario::requirement::distinct(scale * v, scale * r.limit);
                (v, l)
            };
            let (value, limit) = match r.value {
                Some(v) => shown(v),
                None => ("–".into(), shown(r.limit).1),
            };
            (
                if r.pass { "" } else { "fail" },
                vec![
                    label.to_string(),
                    value,
                    limit,
                    if r.pass {
                        "pass".into()
                    } else {
                        r.reason.clone().unwrap_or_else(|| "fail".into())
                    },
                ],
            )
        })
        .collect()
}

/// The OPLIM table for a reader, as the terminal and `plan.html` show it: header and rows, each
/// with whether the phase allows any sea state there (docs/plan.md §3).
pub fn table(run: &PlanRun) -> (Vec<String>, Vec<(bool, Vec<String>)>) {
    let header = [
        "phase",
        "T_p [s]",
        "OPLIM H_s [m]",
        "α",
        "OPWF H_s [m]",
        "sea states run",
        "governing criterion",
    ]
    .map(String::from)
    .to_vec();
    let rows = (run.plan.cells.iter())
        .map(|c| {
            let governing = match c.governing.is_empty() {
                true => "none up to the grid's top".into(),
                false => (c.governing.iter())
                    .map(|f| short_failure(f))
                    .collect::<Vec<_>>()
                    .join("; "),
            };
            let at_least = if c.at_ceiling { "≥ " } else { "" };
            let row = vec![
                c.label.clone(),
                tick(c.tp_s),
                format!("{at_least}{}", fixed(c.oplim_hs_m, 1)),
                c.alpha.map_or("–".into(), |a| fixed(a, 2)),
                c.opwf_hs_m.map_or("–".into(), |v| fixed(v, 2)),
                c.evaluations.len().to_string(),
                governing,
            ];
            (c.oplim_hs_m > 0.0, row)
        })
        .collect();
    (header, rows)
}

/// `plan.html`: inputs, the OPLIM table and figure, then every sea state run with its criteria,
/// extremes and seeds.
fn html(run: &PlanRun) -> String {
    let p = &run.plan;
    let mut h = crate::lift::page_start("ahc plan");
    let _ = write!(
        h,
        "<h1>Lift plan: {} sheaves, phases {}</h1>",
        p.sheaves,
        esc(&p
            .phases
            .iter()
            .map(|ph| ph.label())
            .collect::<Vec<_>>()
            .join(", "))
    );
    let s = &p.settings;
    let _ = write!(
        h,
        "<p>Each sea state runs {}{} seeds (sea.seed {} to {}) with random amplitudes; a \
         stationary phase's maxima are over {} s after the run-in, the splash zone's and the \
         landing's over their run. The maxima are fitted by a Gumbel distribution (maximum \
         likelihood); every criterion is judged on its mode, the most probable maximum, shown \
         with its {} % bootstrap interval ({} resamples) (docs/plan.md §2). The allowable Hs \
         (OPLIM) is the largest on a {} m grid up to {} m at which every criterion holds \
         (docs/plan.md §3).{} Every config key the plan ran with is in manifest.json.</p>",
        if s.early_stop { "up to " } else { "" },
        s.seeds,
        s.first_seed,
        s.first_seed + s.seeds as u64 - 1,
        tick(s.reference_period_s),
        tick(100.0 * s.confidence),
        s.resamples,
        tick(p.resolution_m),
        tick(p.hs_max_m),
        if s.early_stop {
            format!(
                " The seeds ran in batches of {BATCH_SEEDS}, and a sea state stopped once every \
                 criterion passed at the upper end of its interval or one failed at the lower \
                 end, the intervals at the {} level shared among the batches (plan.early_stop; \
                 each sea state below lists the seeds it ran).",
                tick(100.0 * s.stopping_level()) + " %"
            )
        } else {
            String::new()
        }
    );
    for (name, sz) in [("lift", &run.lift_sizing), ("load case 3", &run.sea_sizing)] {
        if let Some(sz) = sz {
            let _ = write!(
                h,
                "<p>Drive of the {name} phases: {}.</p>",
                esc(&crate::lift::drive_text(sz))
            );
        }
    }
    if let Some(w) = p.workable_percent {
        let _ = write!(
            h,
            "<p><b>The lift may start in {} % of the scatter diagram's sea states</b> \
             (weighted by probability; by OPWF where an α table is given, else OPLIM).</p>",
            fixed(w, 1)
        );
    }
    let (header, rows) = table(run);
    let rows: Vec<(&str, Vec<String>)> = rows
        .into_iter()
        .map(|(allows, r)| (if allows { "" } else { "fail" }, r))
        .collect();
    crate::report::table(&mut h, &header, &rows);
    let _ = write!(
        h,
        "<figure><img src=\"plots/{OPLIM_FIGURE}.svg\" alt=\"allowable Hs against Tp\">\
         <figcaption>Allowable Hs against the peak period, one curve per phase.</figcaption></figure>"
    );
    h.push_str("<h2>Every sea state run</h2>");
    for c in &p.cells {
        for e in &c.evaluations {
            let _ = write!(
                h,
                "<h3>{}, T<sub>p</sub> {} s, H<sub>s</sub> {} m: {}</h3><p>{}</p>",
                esc(&c.label),
                tick(e.tp_s),
                tick(e.hs_m),
                if e.pass { "pass" } else { "fail" },
                esc(&e.criteria.statistic)
            );
            let header = ["criterion", "value", "limit", "verdict"].map(String::from);
            crate::report::table(&mut h, &header, &criteria_rows(e));
            let x = &e.extremes;
            let mut rows = vec![
                ("slack share [%]", mpm_text(&x.slack_share, 100.0, 2)),
                ("DAF [-]", mpm_text(&x.dynamic_amplification, 1.0, 4)),
                (
                    "rig wire tension [kN]",
                    mpm_text(&x.wire_tension_n, 1e-3, 2),
                ),
                (
                    "payload excursion [mm]",
                    mpm_text(&x.payload_excursion_m, 1e3, 1),
                ),
                ("valve stroke [%]", mpm_text(&x.valve_stroke, 100.0, 1)),
            ];
            if let Some(t) = &x.hook_tension_n {
                rows.insert(2, ("hook tension [kN]", mpm_text(t, 1e-3, 2)));
            }
            if let Some(v) = &x.contact_speed_m_s {
                rows.push(("contact speed [m/s]", mpm_text(v, 1.0, 3)));
            }
            let header = ["response", "most probable maximum [interval]"].map(String::from);
            let rows: Vec<(&str, Vec<String>)> = rows
                .into_iter()
                .map(|(k, v)| ("", vec![k.to_string(), v]))
                .collect();
            crate::report::table(&mut h, &header, &rows);
            let seeds: Vec<String> = e.seeds.iter().map(|s| s.seed.to_string()).collect();
            let _ = write!(
                h,
                "<p>Seeds {}; snap events over all seeds: {}. Each seed's maxima are in seeds.csv.</p>",
                seeds.join(", "),
                x.snap_events
            );
        }
    }
    h.push_str("</body></html>\n");
    h
}

/// The full records of a plan's seeds (`--records`, docs/outputs.md §12): each seed's time
/// series streamed into `records/<phase>/tp-<Tp>/hs-<Hs>/seed-<k>/timeseries.csv` (or
/// `.parquet`) under the run directory as it runs.
pub struct RecordFiles {
    dir: std::path::PathBuf,
    format: crate::series_file::Format,
    /// The first write that failed, for the front end to report (the library only hears that
    /// a run stopped).
    failed: std::sync::Mutex<Option<crate::Error>>,
}

impl RecordFiles {
    pub fn new(run_dir: &Path, format: crate::series_file::Format) -> Self {
        RecordFiles {
            dir: run_dir.join("records"),
            format,
            failed: std::sync::Mutex::new(None),
        }
    }

    /// The write that stopped the plan, if one did.
    pub fn take_failure(&self) -> Option<crate::Error> {
        self.failed.lock().unwrap_or_else(|p| p.into_inner()).take()
    }

    fn fail(&self, e: crate::Error, t: f64, what: &Path) -> ahc::Error {
        let mut slot = self.failed.lock().unwrap_or_else(|p| p.into_inner());
        slot.get_or_insert(e);
        ahc::Error::SolverFailed {
            t,
            reason: format!("{} could not be written", what.display()),
        }
    }
}

impl ahc::design::plan::Records for RecordFiles {
    fn record(
        &self,
        key: &ahc::design::plan::RecordKey,
        run: &mut dyn FnMut(
            &mut dyn ahc::scenario::sink::Sink,
        ) -> ahc::Result<ahc::scenario::load_case::Summary>,
    ) -> ahc::Result<ahc::scenario::load_case::Summary> {
        let dir = self
            .dir
            .join(key.label.replace(' ', "-"))
            .join(format!("tp-{}", tick(key.tp_s)))
            .join(format!("hs-{}", tick(key.hs_m)))
            .join(format!("seed-{}", key.seed));
        std::fs::create_dir_all(&dir)
            .map_err(|e| self.fail(crate::Error::io("create", &dir)(e), 0.0, &dir))?;
        let mut file = crate::series_file::SeriesFile::create(&dir, self.format)
            .map_err(|e| self.fail(e, 0.0, &dir))?;
        let summary = run(&mut file);
        if let Some(e) = file.take_failure() {
            return Err(self.fail(e, 0.0, &dir));
        }
        let summary = summary?;
        file.finish()
            .map_err(|e| self.fail(e, summary.duration_s, &dir))?;
        Ok(summary)
    }
}
