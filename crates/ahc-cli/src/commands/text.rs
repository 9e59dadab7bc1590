//! Terminal text shared by the commands: metrics that may be absent, requirement lines, solver
//! statistics.

use ahc::scenario::requirement::{Measured, Requirement};
use ahc_io::display;

/// `value unit`, or `– (reason)` when the metric could not be computed (docs/outputs.md §5).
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

/// One requirement: its name, pass/FAIL/saturated, the value against the limit in display
/// units, and the reason when there is one.
pub fn requirement_line(name: &str, r: &Requirement) -> String {
    let (value, limit) = display::requirement_values(name, r);
    let mut line = format!(
        "  {:<44}{:<18}{value} (limit {limit})",
        display::label(name),
        display::verdict(name, r)
    );
    if let Some(why) = r.reason.as_deref().filter(|_| !r.pass) {
        line.push_str(&format!(" — {why}"));
    }
    line
}

/// Solver work and speed of a run, after the method and, for an adaptive one, its tolerance.
pub fn solver_line(st: &ahc::sim::RunStats) -> String {
    let s = &st.solver;
    let m = st.integrator.method;
    let tolerance = if m.is_fixed() {
        String::new()
    } else {
        format!(" at rtol {}", display::scientific(st.integrator.rel_tol))
    };
    format!(
        "  solver: {}{tolerance}, {} steps ({} rejected), {} rhs, {} Jacobians, {} LU; {:.3} s wall, {:.0}x real time",
        m.name(),
        s.steps,
        s.rejected_steps,
        s.rhs_evaluations,
        s.jacobian_evaluations,
        s.lu_decompositions,
        st.wall_time_s,
        st.real_time_factor
    )
}
