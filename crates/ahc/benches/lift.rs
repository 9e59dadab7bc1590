//! Lift-line benchmarks (run: `cargo bench -p ahc --bench lift`): a station at 2,000 m — load
//! case 3 on the lift line, a 20 min JONSWAP record (Hs 2.5 m, Tp 8 s) after 60 s of run-in, 3
//! sheaves, the continuous controller with the hook's feedback — with K = 10, 25, 50 and 100
//! elements, so that the cost per simulated second shows its growth in K (docs/solver.md: the
//! banded iteration matrix keeps it near linear). Before timing, each case prints its
//! real-time factor (the median of three runs) and solver counters.

use ahc::design::catalog::Catalog;
use ahc::params::{ControlMode, Params};
use ahc::pipeline::{self, Scenario, Summary};
use ahc::sim::RunStats;

mod report;
use report::{real_time_factor, write_perf_md};

fn station_2000(elements: u32) -> RunStats {
    let mut p = Params::default();
    p.controller.mode = ControlMode::Continuous;
    p.lift.station_depth_m = 2000.0;
    p.line.elements = elements;
    let run = pipeline::simulate(&p, &Catalog::embedded(), Scenario::Station, 3, None, None)
        .expect("the station runs");
    match run.summary {
        Summary::LoadCase(s) => s.solver,
        _ => unreachable!("a station is a load case"),
    }
}

fn main() {
    let cases: Vec<_> = [10, 25, 50, 100]
        .into_iter()
        .map(|k| real_time_factor(&format!("station 2000 m, K={k}"), 3, || station_2000(k)))
        .collect();
    write_perf_md("lift", &cases);
    divan::main();
}

#[divan::bench(sample_count = 3)]
fn station_2000m_k50() -> RunStats {
    station_2000(50)
}
