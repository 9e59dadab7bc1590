//! `ahc study`: every stage the tool has, on one config, with one self-contained HTML report.

use super::grouped;
use super::simulate::{DEFAULT_DURATION_S, WireRequirements, static_hold_files};
use super::statics::designs;
use crate::cli::Common;
use crate::config;
use crate::output::{write_atomic, write_json};
use ahc::design::paper;
use ahc::design::statics::StaticDesign;
use ahc::scenario::static_hold::Summary;
use anyhow::Result;
use std::fmt::Write;
use std::path::Path;

pub fn run(common: &Common, out: &Path) -> Result<()> {
    let params = config::load(common.config.as_deref())?;
    let sheaves = config::sheave_list(common.sheaves.as_deref())?;
    let statics = designs(&params, &sheaves)?;
    write_json(
        &out.join("static.json"),
        &serde_json::json!({ "configurations": &statics }),
    )?;
    let mut runs = Vec::new();
    for n in &sheaves {
        eprintln!("static-hold, {n} sheaves …");
        let (summary, req, _) = static_hold_files(
            &params,
            *n,
            DEFAULT_DURATION_S,
            &out.join(format!("static-hold-n{n}")),
        )?;
        runs.push((summary, req));
    }
    let html = report(&statics, &runs);
    write_atomic(&out.join("report.html"), html.as_bytes())?;
    if common.json {
        let doc = serde_json::json!({
            "static": { "configurations": &statics },
            "static_hold": runs.iter().map(|(s, r)| serde_json::json!({ "summary": s, "requirements": r })).collect::<Vec<_>>(),
            "report": out.join("report.html"),
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        print!("{}", super::statics::render(&statics));
        println!("\nUncompensated reference (drum held, 1 m / 0.1 Hz heave, last 3 periods):");
        for (s, _) in &runs {
            println!(
                "  {:>2} sheaves: payload p-p {:.3} m, η = {:+.3}, wire {:.0}..{:.0} N, {:.0}x real time",
                s.sheaves,
                s.payload_peak_to_peak_m,
                s.compensation_efficiency,
                s.min_wire_force_n,
                s.max_wire_force_n,
                s.solver.real_time_factor
            );
        }
        println!("\nwrote {}", out.join("report.html").display());
    }
    Ok(())
}

fn cell(s: impl AsRef<str>) -> String {
    let esc = s
        .as_ref()
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    format!("<td>{esc}</td>")
}

fn report(statics: &[StaticDesign], runs: &[(Summary, WireRequirements)]) -> String {
    let mut h = String::from(
        "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>ahc study</title>\
         <style>body{font-family:system-ui,sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem;color:#222}\
         table{border-collapse:collapse;margin:1rem 0}td,th{border:1px solid #ccc;padding:.3rem .6rem;text-align:right}\
         th:first-child,td:first-child{text-align:left}tr.paper td{color:#666;font-style:italic}.fail{color:#b00;font-weight:bold}</style>\
         </head><body><h1>Active heave compensation study</h1>\
         <p>Hoisting-rig draw-works of the paper (SPEC.md): static dimensioning and the uncompensated reference runs. \
         Our numbers stand next to the paper's; italic rows are the paper's.</p>",
    );
    h.push_str("<h2 id=\"static\">Static dimensioning (paper §3.1, Table 3)</h2><table><tr><th>sheaves</th>");
    for d in statics {
        let _ = write!(h, "<th>{}</th>", d.sheaves);
    }
    h.push_str("</tr>");
    let mut row = |label: &str, class: &str, cells: Vec<String>| {
        let _ = write!(
            h,
            "<tr class=\"{class}\">{}{}</tr>",
            cell(label),
            cells.concat()
        );
    };
    let ours = |f: &dyn Fn(&StaticDesign) -> String| {
        statics.iter().map(|d| cell(f(d))).collect::<Vec<_>>()
    };
    let theirs = |f: &dyn Fn(&paper::Table3) -> f64| {
        statics
            .iter()
            .map(|d| cell(paper::table3(d.sheaves).map_or("–".into(), |p| grouped(f(&p)))))
            .collect::<Vec<_>>()
    };
    row("fall force W [N]", "", ours(&|d| grouped(d.fall_tension_n)));
    row(
        "paper static [N]",
        "paper",
        theirs(&|p| p.static_wire_force_n),
    );
    row(
        "paper simulated [N]",
        "paper",
        theirs(&|p| p.simulated_wire_force_n),
    );
    row(
        "lead line at drum [N]",
        "",
        ours(&|d| grouped(d.lead_tension_n)),
    );
    row(
        "drum torque [N m]",
        "",
        ours(&|d| grouped(d.drum_torque_nm)),
    );
    row(
        "paper static [N m]",
        "paper",
        theirs(&|p| p.static_drum_torque_nm),
    );
    row(
        "paper simulated [N m]",
        "paper",
        theirs(&|p| p.simulated_drum_torque_nm),
    );
    row("slip limit [N]", "", ours(&|d| grouped(d.slip_limit_n)));
    row(
        "paper slippage force [N]",
        "paper",
        theirs(&|p| p.slippage_wire_force_n),
    );
    row(
        "slip margin",
        "",
        ours(&|d| format!("{:.3}", d.slip_margin)),
    );
    row(
        "D_sh/D_w",
        "",
        ours(&|d| {
            format!(
                "{:.1}{}",
                d.d_over_d,
                if d.d_over_d_ok { "" } else { " (< required)" }
            )
        }),
    );
    row(
        "wire safety factor",
        "",
        ours(&|d| format!("{:.2}", d.wire_safety_factor)),
    );
    h.push_str(
        "</table><p>Why the numbers differ: the paper's static calculation treats the wire as massless and adds a factor; \
         ours carries the half-falls in the payload, the wire weight and its buoyancy (SPEC §3), which lands between the \
         paper's static and simulated wire forces. The paper's simulated values are read after its own slack transient \
         (paper §6.1); our runs start in equilibrium.</p>",
    );
    h.push_str(
        "<h2 id=\"reference\">Uncompensated reference (drum held)</h2>\
         <table><tr><th>sheaves</th><th>payload p-p [m]</th><th>η</th><th>min wire [N]</th><th>max wire [N]</th>\
         <th>min slip margin</th><th>requirements</th><th>steps</th><th>real-time factor</th></tr>",
    );
    for (s, r) in runs {
        let failed = r.failures();
        let verdict = if failed.is_empty() {
            "pass".to_string()
        } else {
            format!("<span class=\"fail\">{}</span>", failed.join(", "))
        };
        let _ = write!(
            h,
            "<tr>{}{}{}{}{}{}<td>{verdict}</td>{}{}</tr>",
            cell(s.sheaves.to_string()),
            cell(format!("{:.3}", s.payload_peak_to_peak_m)),
            cell(format!("{:+.3}", s.compensation_efficiency)),
            cell(grouped(s.min_wire_force_n)),
            cell(grouped(s.max_wire_force_n)),
            cell(format!("{:.3}", s.min_slip_margin)),
            cell(s.solver.solver.steps.to_string()),
            cell(format!("{:.0}×", s.solver.real_time_factor)),
        );
    }
    h.push_str(
        "</table><p>Without compensation the payload follows the heave, slightly amplified by the wire spring \
         (η &lt; 0). The compensated load cases follow once the hydraulic drive and controller are in.</p></body></html>\n",
    );
    h
}
