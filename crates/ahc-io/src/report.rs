//! `report.html`: one self-contained page (inline SVG, tables, no network) that puts the study's
//! numbers next to the paper's and says where and why they differ.

use crate::Result;
use crate::display;
use crate::display::grouped;
use crate::operability;
use crate::plots;
use ahc::control::cascade::Gains;
use ahc::design::operability::Operability;
use ahc::design::optimize::{Candidate, Optimization};
use ahc::design::sizing::HydraulicSizing;
use ahc::design::statics::StaticDesign;
use ahc::paper;
use ahc::params::{GainSource, Params};
use ahc::scenario::load_case::Summary;
use ahc::scenario::static_hold;
use std::fmt::Write;
use std::path::Path;

/// Everything the report shows.
pub struct Study<'a> {
    pub params: &'a Params,
    pub statics: &'a [StaticDesign],
    pub sizings: &'a [(u32, Result<HydraulicSizing, ahc::Error>)],
    pub optimization: &'a Optimization,
    /// The cheapest passing design and its sampled LC1/LC2 runs; `None` when no candidate
    /// passes (the report then says why each failed — when the user needs it most).
    pub chosen: Option<Chosen<'a>>,
    /// The operability overview of the chosen design (`None` without one).
    pub operability: Option<&'a Result<Operability, ahc::Error>>,
    /// Directory holding `heave/plots`, `landing/plots` and `operability/plots`.
    pub plots: &'a Path,
    pub wall_time_s: f64,
}

impl Study<'_> {
    /// The parameters of the runs the report describes: the chosen design's, or without one
    /// the config every candidate was sized from.
    fn ran(&self) -> &Params {
        self.chosen.as_ref().map_or(self.params, |c| c.params)
    }
}

/// The chosen design and its load-case runs with the sampled controller.
pub struct Chosen<'a> {
    pub best: &'a Candidate,
    /// The parameters its runs used: the config with the sized drive and sheave count put in.
    pub params: &'a Params,
    pub lc1: &'a Summary,
    pub lc2: &'a Summary,
    pub reference: &'a static_hold::Summary,
}

pub(crate) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Metric `key` in its display unit, or a dash when there is none (not computed, not finite).
fn maybe(key: &str, v: Option<f64>) -> String {
    v.filter(|v| v.is_finite())
        .map_or("–".into(), |v| display::quantity(key, v))
}

/// A cost (the paper's dimensionless units, two decimals as its Table 4), or a dash.
fn cost_cell(v: Option<f64>) -> String {
    v.map_or("–".into(), |v| display::fixed(v, 2))
}

/// A table: header cells, then rows of (class, cells). It scrolls sideways inside its own box
/// when the page is narrower than the table, instead of being cut off.
pub(crate) fn table(h: &mut String, header: &[String], rows: &[(&str, Vec<String>)]) {
    table_with(h, header, rows, esc);
}

/// [`table`] with each body cell rendered to HTML by `cell`.
fn table_with(
    h: &mut String,
    header: &[String],
    rows: &[(&str, Vec<String>)],
    cell: impl Fn(&str) -> String,
) {
    h.push_str("<div class=\"scroll\"><table><tr>");
    for c in header {
        let _ = write!(h, "<th>{}</th>", esc(c));
    }
    h.push_str("</tr>");
    for (class, cells) in rows {
        let _ = write!(h, "<tr class=\"{class}\">");
        for c in cells {
            let _ = write!(h, "<td>{}</td>", cell(c));
        }
        h.push_str("</tr>");
    }
    h.push_str("</table></div>");
}

fn figure(h: &mut String, dir: &Path, name: &str, caption: &str) {
    let Ok(svg) = std::fs::read_to_string(dir.join(format!("{name}.svg"))) else {
        return;
    };
    // The page carries the embedded font once (in its head) instead of once per figure.
    let svg = plots::without_font(&svg);
    let body = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
    let _ = write!(
        h,
        "<figure>{body}<figcaption>{}</figcaption></figure>",
        esc(caption)
    );
}

/// The requirement table of a load case: human name, value and limit in display units, verdict.
fn requirements(h: &mut String, s: &Summary) {
    let rows: Vec<(&str, Vec<String>)> = s
        .requirements
        .entries()
        .into_iter()
        .map(|(key, r)| {
            let (value, limit) = display::requirement_values(key, r);
            (
                if r.pass { "" } else { "fail" },
                vec![
                    display::label(key).to_string(),
                    value,
                    limit,
                    display::verdict(key, r),
                ],
            )
        })
        .collect();
    table(
        h,
        &[
            "requirement".into(),
            "value".into(),
            "limit".into(),
            "".into(),
        ],
        &rows,
    );
}

/// Why a candidate won or lost. A failed one is retold from its requirements in display units,
/// so a valve at its end stop reads "saturated (100 %)" rather than "1.0000 (limit 1.0000)".
pub(crate) fn verdict(c: &Candidate) -> String {
    if c.feasible || c.failure.is_some() {
        return c.verdict.clone();
    }
    let failed: Vec<String> = c
        .requirements
        .iter()
        .filter(|(_, r)| !r.pass)
        .map(|(k, r)| display::failure(k, r))
        .collect();
    format!("fails: {}", failed.join("; "))
}

/// Every key of `ran` (the parameters the described runs used) with its value and meaning
/// (from the schema), so a report says what it was computed from; a value that differs from
/// the `config`'s (the sized drive, the chosen sheave count) says what the config had. With
/// derived gains the three manual gain keys show the gains the runs derived, `gains`.
fn inputs(h: &mut String, ran: &Params, config: &Params, gains: Option<Gains>) -> Result<()> {
    let configured: std::collections::HashMap<String, String> =
        flat_params(config)?.into_iter().collect();
    let derived: Vec<(&str, f64)> = match gains {
        Some(g) if ran.controller.gains == GainSource::Derived => vec![
            ("controller.position_gain_1_s", g.position_gain_1_s),
            ("controller.speed_loop_gain", g.speed_loop_gain),
            ("controller.speed_integral_time_s", g.speed_integral_time_s),
        ],
        _ => vec![],
    };
    let rows: Vec<(&str, Vec<String>)> = flat_params(ran)?
        .into_iter()
        .map(|(key, value)| {
            let meaning = meaning(&key);
            if let Some((_, g)) = derived.iter().find(|(k, _)| *k == key) {
                let note = format!(
                    "{meaning}; derived for this drive (controller.gains = derived), the key's {value} is not used"
                );
                return ("changed", vec![key, display::number(*g), note]);
            }
            match configured.get(&key) {
                Some(c) if *c != value => {
                    let note = format!("{meaning} (config: {c})");
                    ("changed", vec![key, value, note])
                }
                _ => ("", vec![key, value, meaning]),
            }
        })
        .collect();
    h.push_str("<div class=\"inputs\">");
    table(h, &["key".into(), "value".into(), "meaning".into()], &rows);
    h.push_str("</div>");
    Ok(())
}

/// What config key `key` means, from the schema; empty for a key it does not list.
pub(crate) fn meaning(key: &str) -> String {
    (ahc::params::SCHEMA.iter())
        .find(|d| d.key == key)
        .map_or(String::new(), |d| d.meaning.to_string())
}

/// `section.key` and value of every parameter, in the config file's order (TOML keeps the
/// structs' field order; JSON maps would sort).
pub fn flat_params(p: &Params) -> Result<Vec<(String, String)>> {
    let mut flat = Vec::new();
    flatten("", &toml::Value::try_from(p)?, &mut flat);
    Ok(flat)
}

/// `section.key = value` of every leaf of `v`, in serialization order.
fn flatten(prefix: &str, v: &toml::Value, out: &mut Vec<(String, String)>) {
    match v {
        toml::Value::Table(m) => {
            for (k, v) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out);
            }
        }
        toml::Value::String(s) => out.push((prefix.to_string(), s.clone())),
        other => out.push((prefix.to_string(), other.to_string())),
    }
}

/// The page's widths [rem of 16 px]: the body's largest width and side padding (smaller on a
/// narrow screen), the gap between figures, the page width from which figures go two per row,
/// the smallest width a figure is shown at (narrower, it scrolls sideways in its own box), and
/// the screen width below which the padding shrinks.
pub mod layout {
    pub const BODY_MAX_REM: f64 = 80.0;
    pub const PAD_REM: f64 = 1.2;
    pub const NARROW_PAD_REM: f64 = 0.6;
    pub const NARROW_REM: f64 = 40.0;
    pub const GAP_REM: f64 = 1.0;
    pub const TWO_COLUMNS_REM: f64 = 72.0;
    pub const FIGURE_MIN_REM: f64 = 34.0;
    pub const PX_PER_REM: f64 = 16.0;

    /// Width [px] of one figure on a screen `screen_px` wide.
    pub fn figure_px(screen_px: f64) -> f64 {
        let pad = if screen_px <= NARROW_REM * PX_PER_REM {
            NARROW_PAD_REM
        } else {
            PAD_REM
        };
        let body = screen_px.min(BODY_MAX_REM * PX_PER_REM) - 2.0 * pad * PX_PER_REM;
        let column = if screen_px >= TWO_COLUMNS_REM * PX_PER_REM {
            (body - GAP_REM * PX_PER_REM) / 2.0
        } else {
            body
        };
        column.max(FIGURE_MIN_REM * PX_PER_REM)
    }
}

/// The page's style sheet. Figures are one per row until two fit at [`layout::FIGURE_MIN_REM`]
/// each, where their smallest text still reads at 11 px (plots::LABEL_PX); wide tables scroll
/// inside their own box with the row names held in view, and on a narrow screen their text and
/// padding shrink (and the Inputs table's words may break) so that the tables fit a 600 px
/// screen.
fn style() -> String {
    use layout::*;
    format!(
        "body{{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;max-width:{BODY_MAX_REM}rem;margin:2rem auto;padding:0 {PAD_REM}rem;color:#1d1d1f;line-height:1.45}}\
         h1{{margin-bottom:.2rem}}h2{{margin-top:2.4rem;border-bottom:2px solid #e5e5e5;padding-bottom:.3rem}}\
         table{{border-collapse:collapse;margin:.8rem 0 1.2rem;font-size:.92rem}}td,th{{border:1px solid #d5d5d5;padding:.28rem .6rem;text-align:right}}\
         th{{background:#f4f4f6}}td:first-child,th:first-child{{text-align:left}}#optimization table:first-of-type td:last-child,#optimization table:first-of-type th:last-child{{text-align:left}}tr.paper td{{color:#777;font-style:italic}}\
         td{{background:#fff}}tr.best td{{background:#eaf6ea;font-weight:600}}tr.fail td{{background:#fdecec}}tr.changed td{{background:#fff4d6}}.mark.unseen{{visibility:hidden}}\
         figure{{margin:1rem 0;min-width:0;overflow-x:auto}}figure svg{{display:block;box-sizing:border-box;width:100%;min-width:{FIGURE_MIN_REM}rem;height:auto;border:1px solid #eee}}figcaption{{color:#555;font-size:.9rem}}\
         .grid{{display:grid;grid-template-columns:minmax(0,1fr);gap:{GAP_REM}rem}}.note{{color:#555}}.kpi{{font-size:1.15rem}}\
         .scroll{{overflow-x:auto;max-width:100%}}.scroll td:first-child,.scroll th:first-child{{position:sticky;left:0;z-index:1}}\
         .inputs td:nth-child(2){{text-align:left;font-family:ui-monospace,monospace}}.inputs td:last-child,.inputs th{{text-align:left}}.inputs td:last-child{{min-width:18rem}}#optimization td:last-child{{min-width:16rem}}\
         td{{white-space:nowrap}}td:first-child,#optimization td:last-child,.inputs td:last-child{{white-space:normal}}\
         @media (min-width:{TWO_COLUMNS_REM}rem){{.grid{{grid-template-columns:repeat(2,minmax(0,1fr))}}}}\
         @media (max-width:{NARROW_REM}rem){{body{{padding:0 {NARROW_PAD_REM}rem}}table{{font-size:.8rem}}td,th{{padding:.2rem .35rem}}.inputs td{{overflow-wrap:anywhere;white-space:normal}}.inputs td:first-child{{min-width:8rem}}.inputs td:nth-child(2){{min-width:4.5rem}}.inputs td:last-child{{min-width:12rem}}}}"
    )
}

pub fn report(s: &Study) -> Result<String> {
    let mut h = format!(
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>ahc study report</title><style>{}",
        style()
    );
    // The figures' embedded font, once for every inline SVG (see plots::font_css).
    let _ = write!(
        h,
        "{}</style></head><body>\n<h1>Active heave compensation — study report</h1>\n",
        plots::font_css()
    );
    let _ = write!(
        h,
        "<p class=\"note\">Hoisting-rig draw-works of <em>Modeling, simulation and design optimization of a hoisting rig active heave compensation system</em>, \
         modelled as docs/model.md describes and simulated by ahc {} in {:.1} s wall. Italic rows are the paper's numbers.</p>",
        env!("CARGO_PKG_VERSION"),
        s.wall_time_s,
    );
    match &s.chosen {
        Some(c) => summary_section(&mut h, c),
        None => no_design_section(&mut h, s.optimization),
    }

    h.push_str("<section id=\"static\"><h2>Static dimensioning and slip check (paper §3.1, §3.4, Table 3)</h2>");
    let mut header = vec!["sheaves".to_string()];
    header.extend(s.statics.iter().map(|d| d.sheaves.to_string()));
    let row = |f: &dyn Fn(&StaticDesign) -> String| s.statics.iter().map(f).collect::<Vec<_>>();
    let prow = |f: &dyn Fn(&paper::Table3) -> f64| {
        s.statics
            .iter()
            .map(|d| paper::table3(d.sheaves).map_or("–".into(), |p| grouped(f(&p))))
            .collect::<Vec<_>>()
    };
    let with = |label: &str, cells: Vec<String>| {
        let mut v = vec![label.to_string()];
        v.extend(cells);
        v
    };
    table(
        &mut h,
        &header,
        &[
            (
                "",
                with("fall force W [N]", row(&|d| grouped(d.fall_tension_n))),
            ),
            (
                "paper",
                with("paper static [N]", prow(&|p| p.static_wire_force_n)),
            ),
            (
                "paper",
                with("paper simulated [N]", prow(&|p| p.simulated_wire_force_n)),
            ),
            (
                "",
                with("drum torque [N m]", row(&|d| grouped(d.drum_torque_nm))),
            ),
            (
                "paper",
                with("paper static [N m]", prow(&|p| p.static_drum_torque_nm)),
            ),
            (
                "paper",
                with(
                    "paper simulated [N m]",
                    prow(&|p| p.simulated_drum_torque_nm),
                ),
            ),
            (
                "",
                with(
                    "slip limit, worst sheave [N]",
                    row(&|d| grouped(d.slip_limit_n)),
                ),
            ),
            (
                "paper",
                with(
                    "paper slippage force [N]",
                    prow(&|p| p.slippage_wire_force_n),
                ),
            ),
            (
                "",
                with(
                    "slip margin (≥ 1)",
                    row(&|d| format!("{:.3}", d.slip_margin)),
                ),
            ),
            (
                "",
                with(
                    "D_sh/D_w (advisory: ≥ 24)",
                    row(&|d| {
                        format!(
                            "{:.1}{}",
                            d.d_over_d,
                            if d.d_over_d_advice_met { "" } else { " below" }
                        )
                    }),
                ),
            ),
            (
                "",
                with(
                    "wire safety factor (≥ 5)",
                    row(&|d| format!("{:.2}", d.wire_safety_factor)),
                ),
            ),
        ],
    );
    h.push_str(
        "<p>Why ours differ: the paper's static calculation treats the wire as massless and applies a factor; ours carries the lower half of every fall with \
         the payload and counts wire weight and buoyancy (docs/model.md §2–5), which lands within 7 % of the paper's simulated wire force for every count \
         (below it for 3 and 5 sheaves, above it from 7 on). The paper's drum torques do not follow from its own wire forces (12,880 N m / 0.22 m = 58.5 kN); ours are the drum radius times \
         the lead-line tension. Its 525 mm sheave on a 22 mm rope gives D/d = 23.9, just under the 24 it asks for; the paper accepts that as \
         \"≈ 24\", so D/d is advisory here, not a requirement (a larger sheave, <code>sheave.outer_diameter_m</code>, meets it).</p></section>",
    );

    h.push_str("<section id=\"sizing\"><h2>Hydraulic sizing (paper §4.1, Table 2)</h2>");
    let sized: Vec<&HydraulicSizing> = s
        .sizings
        .iter()
        .filter_map(|(_, r)| r.as_ref().ok())
        .collect();
    let mut header = vec!["sheaves".to_string()];
    header.extend(sized.iter().map(|z| z.sheaves.to_string()));
    let srow = |label: &str, f: &dyn Fn(&HydraulicSizing) -> String| {
        with(label, sized.iter().map(|z| f(z)).collect())
    };
    table(
        &mut h,
        &header,
        &[
            (
                "",
                srow("drum speed heave+lowering [rpm]", &|z| {
                    format!("{:.0}", z.duty.drum_speed_rpm)
                }),
            ),
            (
                "",
                srow("  heave only (paper eq 35) [rpm]", &|z| {
                    format!("{:.0}", z.duty.drum_speed_heave_rpm)
                }),
            ),
            (
                "",
                srow("design drum torque [N m]", &|z| grouped(z.drum_torque_nm)),
            ),
            (
                "",
                srow("gearbox ratio", &|z| format!("{}", z.gearbox.ratio)),
            ),
            (
                "",
                srow("motors × displacement [cm³]", &|z| {
                    format!("{} × {:.0}", z.motor.count, z.motor.displacement_cm3)
                }),
            ),
            (
                "",
                srow("D_min (eq 40) [cm³]", &|z| {
                    format!("{:.0}", z.motor.displacement_min_cm3)
                }),
            ),
            (
                "",
                srow("required flow (eq 41) [l/min]", &|z| {
                    format!("{:.0}", z.valves.required_flow_l_min)
                }),
            ),
            (
                "",
                srow("  heave only [l/min]", &|z| {
                    format!("{:.0}", z.valves.required_flow_heave_l_min)
                }),
            ),
            (
                "",
                srow("servo valves × nominal flow [l/min]", &|z| {
                    format!("{} × {:.0}", z.valves.count, z.valves.nominal_flow_l_min)
                }),
            ),
            // Count and flow apart from the pressure keep the cells narrow: the table of all
            // counts 3 … 13 fits a 1200 px page.
            (
                "",
                srow("HPUs × flow [l/min]", &|z| {
                    format!(
                        "{} × {:.0}",
                        z.hpu.count,
                        z.hpu.flow_l_min / f64::from(z.hpu.count)
                    )
                }),
            ),
            (
                "",
                srow("HPU pressure [bar]", &|z| {
                    format!("{:.0}", z.hpu.pressure_bar)
                }),
            ),
            (
                "",
                srow("installed power [kW]", &|z| {
                    format!("{:.0}", z.installed_power_kw)
                }),
            ),
        ],
    );
    h.push_str(
        "<p>Paper Table 2 (3 sheaves): gear ratio 23.2, one 250 cm³ motor, 2 × 200 l/min valves, 2 × 260 bar HPUs — sized for the heave speed 0.628 m/s \
         and its static drum torque 12,880 N m, for which eq 40 gives D_min = 253 cm³ (reproduced by our tests). The paper's duty leaves out the LC2 lowering \
         speed; ours adds it and the payload's acceleration, which is why the flows are larger.</p></section>",
    );

    h.push_str("<section id=\"optimization\"><h2>Cost and performance optimization (paper §6.2, Table 4)</h2>");
    let cands = &s.optimization.candidates;
    let header = vec![
        "sheaves".to_string(),
        "mechanical".into(),
        "paper mech.".into(),
        "hydraulic".into(),
        "paper hydr.".into(),
        "total".into(),
        "paper total".into(),
        "LC1 η".into(),
        "LC2 lowering".into(),
        "verdict".into(),
    ];
    let rows: Vec<(&str, Vec<String>)> = cands
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let class = if Some(i) == s.optimization.best {
                "best"
            } else if c.feasible {
                ""
            } else {
                "fail"
            };
            let ours = |f: fn(&ahc::design::cost::Cost) -> f64| cost_cell(c.cost.as_ref().map(f));
            let theirs = |f: fn(&paper::Table4) -> f64| {
                cost_cell(paper::table4(c.point.sheaves).map(|p| f(&p)))
            };
            (
                class,
                vec![
                    c.point.sheaves.to_string(),
                    ours(|k| k.mechanical),
                    theirs(|p| p.mechanical),
                    ours(|k| k.hydraulic),
                    theirs(|p| p.hydraulic),
                    ours(|k| k.total),
                    theirs(|p| p.total),
                    maybe(
                        "compensation_efficiency",
                        c.lc1.as_ref().and_then(|r| r.window.efficiency()),
                    ),
                    maybe(
                        "lowering_time_s",
                        c.lc2
                            .as_ref()
                            .and_then(|r| r.landing.clone()?.lowering_time_s.ok()),
                    ),
                    verdict(c),
                ],
            )
        })
        .collect();
    table(&mut h, &header, &rows);
    if let Some(cost) = s.chosen.as_ref().and_then(|c| c.best.cost.as_ref()) {
        h.push_str("<p>Bill of materials of the chosen design (counts explicit: the paper's Table 4 counts one valve and one HPU although Table 2 lists two):</p>");
        let rows: Vec<(&str, Vec<String>)> = cost
            .items
            .iter()
            .map(|i| {
                (
                    "",
                    vec![
                        i.component.clone(),
                        i.name.clone(),
                        display::count(i.count),
                        display::number(i.unit_cost),
                        display::fixed(i.cost, 2),
                    ],
                )
            })
            .collect();
        table(
            &mut h,
            &[
                "component".into(),
                "catalogue entry".into(),
                "count".into(),
                "unit cost".into(),
                "cost".into(),
            ],
            &rows,
        );
    }
    h.push_str("<p class=\"note\">Costs are the paper's dimensionless units; other sizes are scaled smoothly from its Table 1/2 values (rules in data/catalog). Candidates are simulated with the continuous controller mode, which a test checks against the sampled one; the chosen design is then run with the sampled 1 ms controller below.</p></section>");

    if let Some(c) = &s.chosen {
        load_case_sections(&mut h, s, c);
    }
    let _ = write!(
        h,
        "<section id=\"model\"><h2>Model and assumptions</h2><ul>\
         <li>Runs start in static equilibrium (the paper's 0–2 s slack transient is not copied); the payload starts still, the drum already paying out.</li>\
         <li>Buoyancy with ρ, quadratic drag, one-sided wire and seabed laws, tanh bearing friction (v_ε = {} m/s) — the paper's typos fixed (docs/model.md).</li>\
         <li>Critically lapped servo valves with a regularized square root, motor chambers with leakage, cross-port relief at {:.0} bar and a fading bulk modulus near the vapour pressure.</li>\
         <li>The cascade adds a valve-flow feed-forward that inverts the orifice law at the measured load pressure; the paper's plain cascade is available (<code>controller.flow_feedforward = false</code>).</li>\
         </ul></section>",
        s.ran().sheave.friction_velocity_m_s,
        s.ran().motor.relief_pressure_bar,
    );
    match &s.chosen {
        Some(c) => {
            let _ = write!(
                h,
                "<section id=\"inputs\"><h2>Inputs</h2><p>Every parameter of the chosen design's runs (LC1, LC2, the operability overview; ahc {}): \
                 the config after defaults, the config file and overlays, with the {} sheaves and the drive sized for them put in. \
                 Shaded rows hold what the runs used in place of the config: the sheave count and the sized drive (the meaning ends with the config's value) \
                 and, with derived gains, the gains derived for this drive; the operability overview runs these with the continuous controller and its own records (section Operability).</p>",
                env!("CARGO_PKG_VERSION"),
                c.best.point.sheaves,
            );
        }
        None => {
            let _ = write!(
                h,
                "<section id=\"inputs\"><h2>Inputs</h2><p>Every config key after defaults, the config file and overlays (ahc {}): \
                 each candidate's drive is sized from these (section Hydraulic sizing).</p>",
                env!("CARGO_PKG_VERSION")
            );
        }
    }
    // LC1 and LC2 run one drive, so one set of derived gains; were they to differ the table
    // would show neither.
    let gains = s
        .chosen
        .as_ref()
        .filter(|c| c.lc1.gains == c.lc2.gains)
        .map(|c| c.lc1.gains);
    inputs(&mut h, s.ran(), s.params, gains)?;
    h.push_str("</section></body></html>\n");
    Ok(h)
}

/// The operability overview of the chosen design: the heat map, the Hs × Tp table and what the
/// short cells are (and are not).
fn operability_section(h: &mut String, s: &Study, o: &Result<Operability, ahc::Error>) {
    h.push_str("<section id=\"operability\"><h2>Operability (overview)</h2>");
    let o = match o {
        Ok(o) => o,
        Err(e) => {
            let _ = write!(
                h,
                "<p>The operability grid could not be run: {}</p></section>",
                esc(&e.to_string())
            );
            return;
        }
    };
    let _ = write!(
        h,
        "<p>The chosen design in {} irregular sea states (JONSWAP, Hs × Tp below): each cell a load case 3 run with a \
         <b>{} s record after {} s settling</b>, seed {} (<code>sea.seed</code>), {} controller, crane-tip motion through \
         <code>vessel.rao</code> = \"{}\". A cell passes when η_rms ≥ {} and every LC1 limit holds. These short records are an \
         overview, not a certification: <code>ahc operability</code> runs the full {} s cells (<code>load_cases.sea_duration_s</code>) \
         on the default 8 × 7 grid and, with <code>--scatter</code>, gives the operability in % of a site's wave scatter diagram.</p>",
        o.cells.len(),
        display::tick(o.duration_s),
        display::tick(o.settling_s),
        o.seed,
        o.controller,
        esc(&s.ran().vessel.rao),
        display::quantity("rms_efficiency", s.ran().load_cases.min_rms_efficiency),
        display::tick(s.ran().load_cases.sea_duration_s),
    );
    figure(
        h,
        &s.plots.join("operability/plots"),
        operability::HEAT_MAP,
        "η_rms per sea state; hatched, outlined cells fail the named requirement; grey cells are too steep to exist (breaking waves).",
    );
    let (header, rows) = operability::table(o, "✗");
    let rows: Vec<(&str, Vec<String>)> = rows.into_iter().map(|(_, cells)| ("", cells)).collect();
    // A passing number carries an invisible mark, so the numbers of a column line up (HTML
    // collapses the terminal's padding).
    table_with(h, &header, &rows, |c| {
        match c.trim_end().strip_suffix('✗') {
            Some(value) => format!("{}<span class=\"mark\">✗</span>", esc(value)),
            None if c.ends_with(' ') => {
                format!("{} <span class=\"mark unseen\">✗</span>", esc(c.trim_end()))
            }
            None => esc(c),
        }
    });
    let failed: Vec<String> = o
        .cells
        .iter()
        .filter(|c| c.simulated && !c.pass)
        .map(|c| {
            format!(
                "Hs {} m, Tp {} s: {}",
                display::tick(c.hs_m),
                display::tick(c.tp_s),
                operability::failure_name(c).unwrap_or_default()
            )
        })
        .collect();
    if !failed.is_empty() {
        h.push_str("<p>η_rms in %; ✗ marks a failing cell (the first failed requirement):</p><ul>");
        for f in failed {
            let _ = write!(h, "<li>{}</li>", esc(&f));
        }
        h.push_str("</ul>");
    }
    h.push_str("</section>");
}

/// The summary of a study with a chosen design.
fn summary_section(h: &mut String, c: &Chosen) {
    let b = c.best;
    let cost = b.cost.as_ref().map_or(0.0, |c| c.total);
    let _ = write!(
        h,
        "<section id=\"summary\"><h2>Summary</h2><p class=\"kpi\">Chosen design: <b>{} sheaves</b> ({} falls), total cost {:.2}. \
         LC1: compensation efficiency <b>{}</b> (payload ±{} for ±1 m heave; paper Fig 16 ≈ ±{}; drum held: {}). \
         LC2: lowering {}, landing speed {}, peak seabed force {}.</p>\
         <p>The paper picks 7 sheaves from its Table 4. Here every candidate is sized for the real duty — the heave speed <em>plus</em> the LC2 lowering speed \
         (docs/model.md, sizing) — and simulated before its cost counts. More falls gear the payload down, so the drum turns faster and the drive needs more flow; \
         with the catalogues' costs the hydraulic side grows faster than the mechanical side shrinks, and fewer sheaves win. \
         Set <code>sizing.include_lowering = false</code> to size for heave only as the paper did.</p></section>",
        b.point.sheaves,
        b.point.sheaves - 1,
        cost,
        maybe("compensation_efficiency", c.lc1.window.efficiency()),
        c.lc1
            .window
            .payload_pp()
            .map_or("–".into(), |pp| display::in_unit(display::MM, 0.5 * pp)),
        display::in_unit(display::MM, paper::LC1_PAYLOAD_AMPLITUDE_M),
        maybe("compensation_efficiency", c.reference.window.efficiency()),
        maybe("lowering_time_s", c.lc2.lowering_time()),
        maybe("landing_speed_m_s", c.lc2.landing_speed()),
        display::quantity("peak_seabed_force_n", c.lc2.peak_seabed_force_n),
    );
}

/// The summary of a study in which no candidate passes: what failed, candidate by candidate.
fn no_design_section(h: &mut String, o: &Optimization) {
    h.push_str(
        "<section id=\"summary\"><h2>Summary</h2><p class=\"kpi\"><b>No design passes every requirement.</b> \
         Each candidate below was sized and simulated; the list says what stopped it. The optimization table \
         further down has the numbers.</p><ul>",
    );
    for c in &o.candidates {
        let _ = write!(
            h,
            "<li>{} sheaves{}: {}</li>",
            c.point.sheaves,
            c.point
                .drum
                .as_ref()
                .map(|d| format!(" ({})", esc(d)))
                .unwrap_or_default(),
            esc(&verdict(c))
        );
    }
    h.push_str("</ul></section>");
}

/// LC1, LC2, the operability overview, the uncompensated reference and the solver statistics
/// of the chosen design.
fn load_case_sections(h: &mut String, s: &Study, c: &Chosen) {
    let heave_dir = s.plots.join("heave/plots");
    let landing_dir = s.plots.join("landing/plots");
    let _ = write!(
        h,
        "<section id=\"lc1\"><h2>Load case 1: position stabilization under heave</h2><p>{}, gains K_θ = {:.3} 1/s, K_ω = {:.3}, T_i = {:.3} s. \
         Efficiency η = 1 − pp(x)/pp(z) over the last three heave periods.</p>",
        esc(&c.lc1.controller),
        c.lc1.gains.position_gain_1_s,
        c.lc1.gains.speed_loop_gain,
        c.lc1.gains.speed_integral_time_s
    );
    if let Some(t) = &c.lc1.start {
        // Issue 8: the start transient lies outside the evaluation window; say how large it is.
        let _ = write!(
            h,
            "<p>Start: the payload strays by up to {} from its reference before the evaluation window; it stays within ±10 mm from {}.</p>",
            t.start_deviation_m
                .clone()
                .map_or("–".into(), |d| display::in_unit(display::MM, d)),
            t.settling_time_s.clone().map_or_else(
                |why| format!("– ({})", esc(&why)),
                |s| display::quantity("settling_time_s", s)
            ),
        );
    }
    requirements(h, c.lc1);
    h.push_str("<div class=\"grid\">");
    figure(
        h,
        &heave_dir,
        "payload_position",
        "Payload with AHC and with the drum held (the uncompensated reference), rig heave (paper Fig 16).",
    );
    figure(
        h,
        &heave_dir,
        "payload_residual",
        "Remaining payload motion with AHC; the paper shows about ±10 mm.",
    );
    figure(
        h,
        &heave_dir,
        "wire_forces",
        "Wire force of every section (paper Fig 14).",
    );
    figure(h, &heave_dir, "drum_torque", "Drum torque (paper Fig 15).");
    figure(
        h,
        &heave_dir,
        "motor_speed",
        "Motor speed and its reference.",
    );
    figure(
        h,
        &heave_dir,
        "valve_stroke",
        "Relative valve stroke during LC1: spool and command.",
    );
    figure(
        h,
        &heave_dir,
        "pressures",
        "Motor chamber, load and supply pressures.",
    );
    h.push_str("</div></section>");

    h.push_str("<section id=\"lc2\"><h2>Load case 2: lowering 5 m onto the seabed</h2>");
    requirements(h, c.lc2);
    h.push_str("<div class=\"grid\">");
    figure(
        h,
        &landing_dir,
        "payload_position",
        "Lowering onto the seabed (paper Fig 17).",
    );
    figure(
        h,
        &landing_dir,
        "touchdown_zoom",
        "Touchdown, zoomed (paper Fig 18).",
    );
    figure(
        h,
        &landing_dir,
        "wire_forces",
        "Wire forces during LC2 (paper Fig 19).",
    );
    figure(
        h,
        &landing_dir,
        "drum_torque",
        "Drum torque during LC2 (paper Fig 20).",
    );
    figure(
        h,
        &landing_dir,
        "motor_speed",
        "Motor speed and reference (paper Fig 21).",
    );
    figure(
        h,
        &landing_dir,
        "valve_stroke",
        "Relative valve stroke (paper Fig 22).",
    );
    figure(h, &landing_dir, "seabed_force", "Seabed contact force.");
    figure(
        h,
        &landing_dir,
        "pressures",
        "Chamber pressures during LC2.",
    );
    h.push_str("</div></section>");
    if let Some(o) = s.operability {
        operability_section(h, s, o);
    }

    let r = c.reference;
    let _ = write!(
        h,
        "<section id=\"reference\"><h2>Uncompensated reference</h2><p>Drum held, same heave: payload peak-to-peak {}, η = {} — the payload \
         follows the rig, slightly amplified by the wire spring (1/(1 − (f/f_n)²)); wire force {} … {}.</p></section>",
        maybe("payload_peak_to_peak_m", r.window.payload_pp()),
        maybe("compensation_efficiency", r.window.efficiency()),
        display::quantity("min_wire_force_n", r.min_wire_force_n),
        display::quantity("max_wire_force_n", r.max_wire_force_n)
    );
    let st = &c.lc1.solver;
    let _ = write!(
        h,
        "<section id=\"solver\"><h2>Solver statistics</h2><p>LC1 with the sampled controller: {} steps, {} right-hand-side evaluations, {} Jacobians, {:.2} s wall, {:.0}× real time \
         ({}, rtol {}).</p></section>",
        st.solver.steps,
        st.solver.rhs_evaluations,
        st.solver.jacobian_evaluations,
        st.wall_time_s,
        st.real_time_factor,
        st.integrator.method.name(),
        display::scientific(st.integrator.rel_tol)
    );
}
