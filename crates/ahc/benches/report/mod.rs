//! What a benchmark prints before divan times it: the solver's real-time factor and counters.

use ahc::sim::RunStats;

/// Run a case `runs` times and print the median real-time factor with its range, and the
/// solver counters (the same every run). One run's factor moved by ±20 % on a shared 2-core
/// host, so the median of several is the figure to compare.
pub fn real_time_factor(name: &str, runs: usize, run: impl Fn() -> RunStats) {
    let stats: Vec<RunStats> = (0..runs.max(1)).map(|_| run()).collect();
    let mut factors: Vec<f64> = stats.iter().map(|s| s.real_time_factor).collect();
    factors.sort_by(f64::total_cmp);
    let s = &stats[0];
    let st = s.solver;
    eprintln!(
        "{name} ({}): {:.0}x real time (median of {}, {:.0}–{:.0}) over {:.0} s, {} steps \
         ({} rejected), {} rhs, {} Jacobians, {} LU",
        s.integrator.method.name(),
        factors[factors.len() / 2],
        factors.len(),
        factors[0],
        factors[factors.len() - 1],
        s.simulated_time_s,
        st.steps,
        st.rejected_steps,
        st.rhs_evaluations,
        st.jacobian_evaluations,
        st.lu_decompositions
    );
}
