//! `documentation/index.html` of the FMU and the variable table of docs/interfaces.md, both
//! from the variable table, generated rather than copied so that they cannot drift apart.

use crate::model_description::{escape, value_text};
use crate::variables::{Causality, NOT_PARAMETERS, RENAMED_OUTPUTS, Role, Table, Type};

/// The rows every rendering shows: name, causality, type, unit, start, range, description.
fn rows(table: &Table) -> Vec<[String; 7]> {
    table
        .variables
        .iter()
        .filter(|v| !matches!(v.role, Role::State(_) | Role::Derivative(_)))
        .map(|v| {
            let causality = match v.causality {
                Causality::Parameter => "parameter",
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Local => "constant",
            };
            let ty = match v.ty {
                Type::Real => "Real",
                Type::Integer => "Integer",
                Type::Boolean => "Boolean",
                Type::String => "String",
            };
            let range = match (v.min, v.max) {
                (Some(a), Some(b)) => format!("{a} … {b}"),
                _ => String::new(),
            };
            [
                v.name.clone(),
                causality.into(),
                ty.into(),
                v.unit.unwrap_or("").into(),
                v.start.as_ref().map(value_text).unwrap_or_default(),
                range,
                v.description.clone(),
            ]
        })
        .collect()
}

const HEADER: [&str; 7] = [
    "name",
    "causality",
    "type",
    "unit",
    "start",
    "range",
    "description",
];

/// The Markdown table of docs/interfaces.md §3 (inputs, outputs, FMU switches: the variables
/// that do not come from config keys; the config keys are the parameters `ahc init` lists).
pub fn markdown(table: &Table) -> String {
    let mut out = format!("| {} |\n|{}\n", HEADER.join(" | "), "---|".repeat(7));
    for r in rows(table) {
        let is_key = table
            .variables
            .iter()
            .any(|v| v.name == r[0] && matches!(v.role, Role::Key(_)));
        if is_key {
            continue;
        }
        let r: Vec<String> = r.iter().map(|c| c.replace('|', "\\|")).collect();
        out.push_str(&format!("| `{}` | {} |\n", r[0], r[1..].join(" | ")));
    }
    out
}

/// `documentation/index.html`: every variable, the excluded config keys and why.
pub fn index_html(table: &Table) -> String {
    let mut body = String::new();
    for r in rows(table) {
        body.push_str("<tr>");
        for (i, c) in r.iter().enumerate() {
            if i == 0 {
                body.push_str(&format!("<td><code>{}</code></td>", escape(c)));
            } else {
                body.push_str(&format!("<td>{}</td>", escape(c)));
            }
        }
        body.push_str("</tr>\n");
    }
    let excluded: String = NOT_PARAMETERS
        .iter()
        .map(|(k, why)| format!("<li><code>{}</code>: {}</li>\n", escape(k), escape(why)))
        .collect();
    let renamed: String = RENAMED_OUTPUTS
        .iter()
        .map(|(c, o)| format!("<li><code>{c}</code> → <code>{o}</code></li>\n"))
        .collect();
    let head: String = HEADER.iter().map(|h| format!("<th>{h}</th>")).collect();
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>ahc FMU</title>
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}}</style>
</head><body>
<h1>ahc: active heave compensated draw-works, {sheaves} sheaves (FMI 2.0, ME and CS)</h1>
<p>The plant of <code>ahc</code> (drum, sheaves, elastic wire, submerged payload, seabed, valve-controlled
hydraulic drive) as one FMU. Co-Simulation runs the plant with ahc's own integrator and its sampled
cascade controller, restarted at every communication point; Model Exchange gives the derivatives
(plant plus the continuous cascade) to the importer's integrator.</p>
<ul>
<li><code>internal_controller = true</code> (default): the FMU's cascade P-PI holds the payload at the input
<code>payload_reference_m</code>. <code>false</code>: the input <code>valve_command</code> (−1 … 1) drives the valve.</li>
<li><code>external_heave = true</code>: the rig heave comes from the inputs <code>heave_m</code>,
<code>heave_velocity_m_s</code>, <code>heave_accel_m_s2</code> (for example from a vessel FMU); otherwise from the
config's <code>[heave]</code>/<code>[sea]</code>/<code>[vessel]</code>.</li>
<li>The model starts at time 0 in the compensated steady state (the FMU shifts the experiment's start time to 0).</li>
<li>Parameters are the config keys of <code>ahc init</code> (same names, units and ranges); their start values
are the exported configuration (<code>resources/config.toml</code>). A value outside its range is refused with
fmi2Error and a log message naming the variable and the range.</li>
</ul>
<h2>Variables</h2>
<p>Both interfaces also have {states} continuous states <code>state.*</code> and their derivatives
<code>der(state.*)</code>: Model Exchange integrates them, Co-Simulation reports them at the
communication point reached.</p>
<table><tr>{head}</tr>
{body}</table>
<h2>Config keys that are not parameters</h2>
<ul>
{excluded}<li>files (<code>sea.file</code>, <code>vessel.rao</code>): the FMU reads no file but its own resources</li>
</ul>
<h2>Outputs renamed from the time-series columns</h2>
<ul>
{renamed}</ul>
<p>The model: docs/model.md of <code>ahc</code> {version}.</p>
</body></html>
"#,
        sheaves = table.sheaves,
        states = table.states,
        version = env!("CARGO_PKG_VERSION"),
    )
}
