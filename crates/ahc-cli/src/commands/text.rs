//! Terminal text shared by the commands: metrics that may be absent, requirement lines, solver
//! statistics.

use ahc::scenario::requirement::{Measured, Requirement};

/// `value unit`, or `– (reason)` when the metric could not be computed (SPEC §6a).
pub fn measured(m: &Measured, scale: f64, digits: usize, unit: &str) -> String {
    match m {
        Ok(v) => format!("{:.digits$}{unit}", v * scale),
        Err(why) => format!("– ({why})"),
    }
}

/// A number or `–`.
pub fn maybe(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".to_string(), |v| format!("{v:.digits$}"))
}

/// One requirement: pass/FAIL, the value against the limit in display units, or the reason.
pub fn requirement_line(name: &str, r: &Requirement) -> String {
    let verdict = if r.pass { "pass" } else { "FAIL" };
    let (scale, unit, digits) = display_unit(name);
    let value = r.value.map_or("–".to_string(), |v| {
        format!("{:.digits$}{unit}", v * scale)
    });
    let limit = format!("{:.digits$}{unit}", r.limit * scale);
    let mut line = format!("  {name:<34}{verdict} (value {value}, limit {limit})");
    if let Some(why) = &r.reason {
        line.push_str(&format!(": {why}"));
    }
    line
}

/// Scale, unit and digits a key is shown in: bar, kN, %, s, m/s.
fn display_unit(key: &str) -> (f64, &'static str, usize) {
    if key.ends_with("_pa") {
        (1e-5, " bar", 1)
    } else if key.ends_with("_nm") {
        (1e-3, " kN m", 2)
    } else if key.ends_with("_n") {
        (1e-3, " kN", 2)
    } else if key.ends_with("_m_s") {
        (1.0, " m/s", 3)
    } else if key.ends_with("_s") {
        (1.0, " s", 2)
    } else if key.contains("efficiency") || key.contains("stroke") || key.contains("ratio") {
        (100.0, " %", 1)
    } else {
        (1.0, "", 3)
    }
}

/// Solver work and speed of a run.
pub fn solver_line(st: &ahc::sim::RunStats) -> String {
    let s = &st.solver;
    format!(
        "  solver: {} steps ({} rejected), {} rhs, {} Jacobians, {} LU; {:.3} s wall, {:.0}x real time",
        s.steps,
        s.rejected_steps,
        s.rhs_evaluations,
        s.jacobian_evaluations,
        s.lu_decompositions,
        st.wall_time_s,
        st.real_time_factor
    )
}
