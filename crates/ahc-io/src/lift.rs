//! The files of a subsea lift (docs/outputs.md §11): `lift.json` (the library's run with the
//! wall time), `lift.csv` (one row per phase and feedback), three figures under `plots/` and
//! `lift.html`, which shows the phase table and the figures on one page; and the phase table
//! the terminal shows.

use crate::display::{PERCENT, failure, fixed, short_label, tick};
use crate::plots::{Chart, Level, PALETTE, Series, Stroke, write_chart};
use crate::report::esc;
use crate::{Result, write_atomic, write_json};
use ahc::params::Feedback;
use ahc::pipeline::{LiftRun, PhaseRun};
use ahc::scenario::lift::Phase;
// The slack criterion every load case judges a wire by: taut at 10 % of its static tension.
use ahc::scenario::static_hold::MIN_TENSION_RATIO;
use plotters::style::RGBColor;
use std::fmt::Write as _;
use std::path::Path;

/// Names of the figures under `plots/`.
pub const PERIOD_FIGURE: &str = "lift_period";
pub const AMPLIFICATION_FIGURE: &str = "lift_amplification";
pub const TENSION_FIGURE: &str = "lift_tension";

/// `lift.json`, `lift.csv`, `plots/lift_*.{svg,png}` and `lift.html` of `run` into `dir`.
pub fn write_lift(dir: &Path, run: &LiftRun, wall_time_s: Option<f64>) -> Result<()> {
    write_json(
        &dir.join("lift.json"),
        &crate::timed_document(run, wall_time_s)?,
    )?;
    write_atomic(&dir.join("lift.csv"), &csv(run)?)?;
    let plots = dir.join("plots");
    write_chart(&plots, PERIOD_FIGURE, &period_chart(run))?;
    write_chart(&plots, AMPLIFICATION_FIGURE, &amplification_chart(run))?;
    write_chart(&plots, TENSION_FIGURE, &tension_chart(run))?;
    write_atomic(&dir.join("lift.html"), html(run).as_bytes())
}

/// Column names of [`csv`] and of the phase table, with the SI unit in each.
const COLUMNS: [&str; 18] = [
    "phase",
    "feedback",
    "line_length_m",
    "elements",
    "natural_period_s",
    "lumped_period_s",
    "min_hook_tension_n",
    "max_hook_tension_n",
    "min_payload_tension_n",
    "max_payload_tension_n",
    "min_payload_tension_ratio",
    "slack_events",
    "snap_events",
    "max_snap_tension_n",
    "hook_significant_m",
    "payload_significant_m",
    "rms_efficiency",
    "contact_speed_m_s",
];

/// One phase's values in [`COLUMNS`]' order and SI units; `None` where the phase has no such
/// value (no η outside a sea-state hold, no contact speed before the landing).
fn values(p: &PhaseRun) -> Vec<Option<f64>> {
    let s = &p.summary;
    let line = s.line.as_ref();
    let of = |f: &dyn Fn(&ahc::scenario::lift::LineMetrics) -> f64| line.map(f);
    vec![
        Some(p.line_length_m),
        Some(p.elements as f64),
        Some(p.natural_period_s),
        Some(p.lumped_period_s),
        of(&|l| l.top_tension_n.min),
        of(&|l| l.top_tension_n.max),
        of(&|l| l.payload_tension_n.min),
        of(&|l| l.payload_tension_n.max),
        of(&|l| l.min_payload_tension_ratio),
        of(&|l| l.slack_events as f64),
        of(&|l| l.snap_events as f64),
        of(&|l| l.max_snap_tension_n),
        of(&|l| l.hook_significant_m),
        of(&|l| l.payload_significant_m),
        s.sea.as_ref().and_then(|m| m.rms_efficiency.clone().ok()),
        s.landing_speed(),
    ]
}

/// `lift.csv`: one row per phase and feedback, in the run's order, with `pass` and the failed
/// requirements; an empty cell where the phase has no such value.
pub fn csv(run: &LiftRun) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<&str> = COLUMNS.to_vec();
    header.extend(["pass", "failing"]);
    w.write_record(&header)?;
    for p in &run.phases {
        let mut row = vec![p.label.clone(), p.feedback.name().to_string()];
        row.extend(
            values(p)
                .into_iter()
                .map(|v| v.map_or(String::new(), |v| format!("{:?}", v + 0.0))),
        );
        let failures = p.summary.requirements.failures();
        row.push(failures.is_empty().to_string());
        row.push(failures.join("; "));
        w.write_record(&row)?;
    }
    Ok(w.into_inner()?)
}

/// The phase table for a reader: header and rows of display values (kN, mm, %), `✗` and the
/// failed requirements' names at the end of a failing row.
pub fn table(run: &LiftRun) -> (Vec<String>, Vec<(bool, Vec<String>)>) {
    let header = [
        "phase",
        "feedback",
        "line [m]",
        "T_n [s]",
        "hook tension [kN]",
        "payload tension [kN]",
        "min / static",
        "slack / snap",
        "hook 4σ [mm]",
        "payload 4σ [mm]",
        "η_rms",
        "contact [m/s]",
        "verdict",
    ]
    .map(String::from)
    .to_vec();
    let blank = || "–".to_string();
    let rows = run
        .phases
        .iter()
        .map(|p| {
            let s = &p.summary;
            let failures = s.requirements.failures();
            let pass = failures.is_empty();
            let mut r = vec![
                p.label.clone(),
                p.feedback.name().to_string(),
                fixed(p.line_length_m, 1),
                fixed(p.natural_period_s, 2),
            ];
            match &s.line {
                Some(l) => r.extend([
                    format!(
                        "{} … {}",
                        fixed(l.top_tension_n.min / 1e3, 1),
                        fixed(l.top_tension_n.max / 1e3, 1)
                    ),
                    format!(
                        "{} … {}",
                        fixed(l.payload_tension_n.min / 1e3, 1),
                        fixed(l.payload_tension_n.max / 1e3, 1)
                    ),
                    format!(
                        "{} %",
                        fixed(PERCENT.scale * l.min_payload_tension_ratio, 0)
                    ),
                    format!("{} / {}", l.slack_events, l.snap_events),
                    fixed(1e3 * l.hook_significant_m, 0),
                    fixed(1e3 * l.payload_significant_m, 0),
                ]),
                None => r.extend((0..6).map(|_| blank())),
            }
            let eta = s.sea.as_ref().and_then(|m| m.rms_efficiency.clone().ok());
            r.push(eta.map_or_else(blank, |e| format!("{} %", fixed(PERCENT.scale * e, 1))));
            r.push(s.landing_speed().map_or_else(blank, |v| fixed(v, 3)));
            r.push(if pass {
                "pass".into()
            } else {
                let names: Vec<String> = s
                    .requirements
                    .entries()
                    .into_iter()
                    .filter(|(_, req)| !req.pass)
                    .map(|(k, _)| short_label(k).unwrap_or(k).to_string())
                    .collect();
                format!("✗ {}", names.join(", "))
            });
            (pass, r)
        })
        .collect();
    (header, rows)
}

/// Every failed requirement of every phase in a sentence, labelled with the phase and its
/// feedback: `landing (hook feedback): landing speed 0.283 m/s (limit 0.1 m/s)`.
pub fn failures(run: &LiftRun) -> Vec<String> {
    run.phases
        .iter()
        .flat_map(|p| {
            p.summary
                .requirements
                .entries()
                .into_iter()
                .filter(|(_, r)| !r.pass)
                .map(move |(k, r)| {
                    format!(
                        "{} ({} feedback): {}",
                        p.label,
                        p.feedback.name(),
                        failure(k, r)
                    )
                })
        })
        .collect()
}

/// The stations of `feedback`, deepest last: `(depth, phase)`.
fn stations(run: &LiftRun, feedback: Feedback) -> Vec<(f64, &PhaseRun)> {
    let mut v: Vec<(f64, &PhaseRun)> = run
        .phases
        .iter()
        .filter(|p| p.feedback == feedback)
        .filter_map(|p| match p.phase {
            Phase::Station { depth_m } => Some((depth_m, p)),
            _ => None,
        })
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// Curve styles of the two feedbacks, as a palette colour and a stroke: the hook's solid, the
/// payload's dashed.
fn styled(feedback: Feedback) -> (RGBColor, Stroke) {
    match feedback {
        Feedback::Hook => (PALETTE[0], Stroke::Solid),
        Feedback::Payload => (PALETTE[1], Stroke::Dashed),
    }
}

/// Natural period against line length (docs/model.md §13.1): the bar formula as a curve, the
/// lumped model's own period at every phase's line, and the lift's sea's band.
fn period_chart(run: &LiftRun) -> Chart {
    let mut lumped: Vec<(f64, f64)> = run
        .phases
        .iter()
        .filter(|p| p.feedback == Feedback::Hook || !matches!(p.phase, Phase::Station { .. }))
        .map(|p| (p.line_length_m, p.lumped_period_s))
        .collect();
    lumped.sort_by(|a, b| a.0.total_cmp(&b.0));
    lumped.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-6);
    let (lo, hi) = run.wave_band_s;
    // Both edges under one name: one legend entry.
    let band = |y| Level {
        name: format!(
            "sea's band: 90 % of its energy, {}–{} s",
            fixed(lo, 1),
            fixed(hi, 1)
        ),
        y,
        color: PALETTE[2],
    };
    let top = run
        .period_curve
        .iter()
        .map(|p| p.natural_period_s)
        .fold(hi, f64::max);
    Chart {
        title: "Lift line: fundamental axial period against line length".into(),
        x_label: "line length L [m]".into(),
        y_label: "natural period T_n [s]".into(),
        series: vec![
            Series {
                name: "bar with end mass: (βL) tan(βL) = μL / M_eff".into(),
                points: run
                    .period_curve
                    .iter()
                    .map(|p| (p.line_length_m, p.natural_period_s))
                    .collect(),
                color: PALETTE[0],
                stroke: Stroke::Wide,
            },
            Series {
                name: "lumped model of each phase".into(),
                points: lumped,
                color: PALETTE[1],
                stroke: Stroke::Dashed,
            },
        ],
        levels: vec![
            band(lo),
            band(hi),
            Level {
                name: format!("peak period T_p {} s", tick(run.peak_period_s)),
                y: run.peak_period_s,
                color: PALETTE[3],
            },
        ],
        y_range: Some((0.0, 1.1 * top)),
        ..Chart::default()
    }
}

/// Payload motion over hook motion (4σ each) against station depth, one curve per feedback.
fn amplification_chart(run: &LiftRun) -> Chart {
    let series = [Feedback::Hook, Feedback::Payload]
        .into_iter()
        .map(|f| {
            let (color, stroke) = styled(f);
            Series {
                name: format!("{} feedback", f.name()),
                points: stations(run, f)
                    .into_iter()
                    .filter_map(|(d, p)| Some((d, p.summary.line.as_ref()?.payload_over_hook)))
                    .collect(),
                color,
                stroke,
            }
        })
        .collect();
    Chart {
        title: "Payload motion over hook motion at each station (significant, 4σ)".into(),
        x_label: "station depth [m]".into(),
        y_label: "payload / hook motion [-]".into(),
        series,
        levels: vec![Level {
            name: "rigid line: payload moves with the hook".into(),
            y: 1.0,
            color: PALETTE[5],
        }],
        ..Chart::default()
    }
}

/// The payload end's tension range over its static value against station depth, per
/// feedback. The slack limit is drawn when the range comes within half the way to it, and
/// named in the title otherwise, so that a small range is not flattened against a far limit.
fn tension_chart(run: &LiftRun) -> Chart {
    let mut series = Vec::new();
    let mut lowest: f64 = 1.0;
    for f in [Feedback::Hook, Feedback::Payload] {
        let (color, stroke) = styled(f);
        let at = stations(run, f);
        for (end, pick) in [
            (
                "min",
                (|r: &ahc::scenario::metrics::Range| r.min) as fn(&_) -> f64,
            ),
            ("max", |r| r.max),
        ] {
            series.push(Series {
                name: format!("{end}, {} feedback", f.name()),
                points: at
                    .iter()
                    .filter_map(|(d, p)| {
                        let l = p.summary.line.as_ref()?;
                        let ratio = pick(&l.payload_tension_n) / l.static_payload_tension_n;
                        lowest = lowest.min(ratio);
                        Some((*d, PERCENT.scale * ratio))
                    })
                    .collect(),
                color,
                stroke,
            });
        }
    }
    let limit = format!(
        "slack limit: {} % of static",
        fixed(PERCENT.scale * MIN_TENSION_RATIO, 0)
    );
    let near = lowest < 0.5 * (1.0 + MIN_TENSION_RATIO);
    let mut levels = vec![Level {
        name: "static (wet weight)".into(),
        y: PERCENT.scale,
        color: PALETTE[2],
    }];
    let mut title =
        "Tension at the payload over its static value: range at each station".to_string();
    if near {
        levels.push(Level {
            name: limit,
            y: PERCENT.scale * MIN_TENSION_RATIO,
            color: PALETTE[1],
        });
    } else {
        title.push_str(&format!(" ({limit}, far below)"));
    }
    Chart {
        title,
        x_label: "station depth [m]".into(),
        y_label: "payload tension / static [%]".into(),
        series,
        levels,
        ..Chart::default()
    }
}

/// The sized drive in a line: valves, motors, gearbox with its ratio, HPUs.
pub fn drive_text(sz: &ahc::design::sizing::HydraulicSizing) -> String {
    format!(
        "{} × {} valve, {} × {} motor, gearbox {} (ratio {}), {} × {} HPU, {} kW installed",
        sz.valves.count,
        sz.valves.name,
        sz.motor.count,
        sz.motor.name,
        sz.gearbox.name,
        tick(sz.gearbox.ratio),
        sz.hpu.count,
        sz.hpu.name,
        fixed(sz.installed_power_kw, 0)
    )
}

/// The head of a one-page result (`lift.html`, `plan.html`, `families.html`): readable from
/// 600 px up, wide tables scrolling in their own box, failing rows shaded. A table whose last
/// column holds numbers too (`.across`) keeps it a number column; an inputs table (`.inputs`)
/// reads left to right, its values and meanings wrapping.
pub fn page_start(title: &str) -> String {
    let title = esc(title);
    format!(
        "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{title}</title><style>\
         body{{font-family:sans-serif;margin:1rem auto;max-width:1400px;padding:0 1rem;line-height:1.4}}\
         .scroll{{overflow-x:auto}}table{{border-collapse:collapse;font-size:0.9rem}}\
         td,th{{border:1px solid #ccc;padding:0.2rem 0.4rem;text-align:right;white-space:nowrap}}\
         td:first-child,th:first-child{{text-align:left}}tr.fail td{{background:#fde8e8}}\
         td:last-child{{white-space:normal;text-align:left;min-width:10rem}}\
         .across td:last-child{{white-space:nowrap;text-align:right;min-width:0}}\
         .inputs td,.inputs th{{text-align:left;white-space:normal}}\
         figure{{margin:1rem 0}}figure img{{width:100%;max-width:960px;height:auto}}\
         </style></head><body>"
    )
}

/// `lift.html`: the settings, the phase table and the three figures, readable at any width.
fn html(run: &LiftRun) -> String {
    let mut h = page_start("ahc lift");
    let _ = write!(
        h,
        "<h1>Subsea lift: {} sheaves, stations at {} m</h1>",
        run.sheaves,
        run.depths_m
            .iter()
            .map(|d| tick(*d))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if let Some(sz) = &run.sizing {
        let _ = write!(
            h,
            "<p>Drive sized for the phase that loads it most: {}.</p>",
            esc(&drive_text(sz))
        );
    }
    let _ = write!(
        h,
        "<p>Sea: peak period {} s, 90 % of its energy between {} and {} s. Each station runs \
         with the hook's feedback and with the payload's (docs/model.md §13.4).</p>",
        tick(run.peak_period_s),
        fixed(run.wave_band_s.0, 1),
        fixed(run.wave_band_s.1, 1)
    );
    let (header, rows) = table(run);
    let rows: Vec<(&str, Vec<String>)> = rows
        .into_iter()
        .map(|(pass, r)| (if pass { "" } else { "fail" }, r))
        .collect();
    crate::report::table(&mut h, &header, &rows);
    for (name, caption) in [
        (
            PERIOD_FIGURE,
            "The line's axial period grows with its length; where it enters the sea's band the \
             payload moves more than the hook.",
        ),
        (
            AMPLIFICATION_FIGURE,
            "Payload motion over hook motion at each station, for both feedbacks.",
        ),
        (
            TENSION_FIGURE,
            "The payload end's tension range at each station over its static value, with the \
             slack limit.",
        ),
    ] {
        let _ = write!(
            h,
            "<figure><img src=\"plots/{name}.svg\" alt=\"{caption}\"><figcaption>{caption}</figcaption></figure>"
        );
    }
    h.push_str("</body></html>\n");
    h
}
