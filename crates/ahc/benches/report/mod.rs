//! What a benchmark reports before divan times it: each case's real-time factor and solver
//! counters, printed, and — with `AHC_PERF_MD=docs/perf.md` — written as a table into that
//! page between the bench's markers, with the machine, the date and the commit, so that the
//! figures in the docs are always a bench's output (docs/perf.md).

// Each bench is a crate of its own and uses only some of these.
#![allow(dead_code)]

use ahc::sim::RunStats;
use std::fmt::Write;

/// One case's result: its name, the median real-time factor with its range, the counters.
pub struct Case {
    name: String,
    runs: usize,
    factors: [f64; 3],
    stats: RunStats,
}

/// Run a case `runs` times and print the median real-time factor with its range, and the
/// solver counters (the same every run). One run's factor moves by ±20 % on a shared 2-core
/// host, so the median of several is the figure to compare.
pub fn real_time_factor(name: &str, runs: usize, run: impl Fn() -> RunStats) -> Case {
    let stats: Vec<RunStats> = (0..runs.max(1)).map(|_| run()).collect();
    let mut factors: Vec<f64> = stats.iter().map(|s| s.real_time_factor).collect();
    factors.sort_by(f64::total_cmp);
    let case = Case {
        name: name.to_string(),
        runs: factors.len(),
        factors: [
            factors[0],
            factors[factors.len() / 2],
            factors[factors.len() - 1],
        ],
        stats: stats[0],
    };
    let st = case.stats.solver;
    eprintln!(
        "{name} ({}): {:.0}x real time (median of {}, {:.0}–{:.0}) over {:.0} s, {} steps \
         ({} rejected), {} rhs, {} Jacobians, {} LU",
        case.stats.integrator.method.name(),
        case.factors[1],
        case.runs,
        case.factors[0],
        case.factors[2],
        case.stats.simulated_time_s,
        st.steps,
        st.rejected_steps,
        st.rhs_evaluations,
        st.jacobian_evaluations,
        st.lu_decompositions
    );
    case
}

/// With `AHC_PERF_MD` set, replace the text between `<!-- bench:NAME -->` and
/// `<!-- /bench:NAME -->` in that file by the cases' table; without it, nothing.
pub fn write_perf_md(bench: &str, cases: &[Case]) {
    write_perf_table(bench, &table(cases));
}

/// With `AHC_PERF_MD` set, replace the text between the bench's markers by `table` (a bench
/// with columns of its own), under the machine line.
pub fn write_perf_table(bench: &str, table: &str) {
    let Ok(path) = std::env::var("AHC_PERF_MD") else {
        return;
    };
    // Cargo runs a bench in its crate's directory; a relative path means the workspace's.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
        .display()
        .to_string();
    let (open, close) = (
        format!("<!-- bench:{bench} -->"),
        format!("<!-- /bench:{bench} -->"),
    );
    let page = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let (Some(start), Some(end)) = (page.find(&open), page.find(&close)) else {
        panic!("{path} has no {open} … {close} markers");
    };
    let page = format!("{}{open}\n{table}{}", &page[..start], &page[end..]);
    std::fs::write(&path, page).unwrap_or_else(|e| panic!("{path}: {e}"));
    eprintln!("wrote the {bench} table into {path}");
}

fn table(cases: &[Case]) -> String {
    let mut s = format!("\n{}\n\n", machine());
    s.push_str(
        "| case | method | real-time factor: median (range) | simulated | steps | rejected | rhs | Jacobians | LU |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for c in cases {
        let st = c.stats.solver;
        let _ = writeln!(
            s,
            "| {} | `{}` | {:.0}× ({:.0}–{:.0}, {} run{}) | {:.0} s | {} | {} | {} | {} | {} |",
            c.name,
            c.stats.integrator.method.name(),
            c.factors[1],
            c.factors[0],
            c.factors[2],
            c.runs,
            if c.runs == 1 { "" } else { "s" },
            c.stats.simulated_time_s,
            st.steps,
            st.rejected_steps,
            st.rhs_evaluations,
            st.jacobian_evaluations,
            st.lu_decompositions
        );
    }
    s.push('\n');
    s
}

/// The machine, the date (UTC) and the commit the figures come from.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let command = |program: &str, args: &[&str]| {
        std::process::Command::new(program)
            .args(args)
            .output()
            .ok()
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .unwrap_or_default()
    };
    let date = command("date", &["-u", "+%Y-%m-%d %H:%M UTC"]);
    let commit = command("git", &["rev-parse", "--short", "HEAD"]);
    let load = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|l| l.split_whitespace().next().map(str::to_string))
        .unwrap_or_default();
    format!(
        "Generated by `cargo bench -p ahc` on {date}, commit `{commit}`: {cpu}, {cores} cores, \
         load average {load} at the end."
    )
}
