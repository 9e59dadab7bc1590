//! The fixed-step real-time integrator against the adaptive reference (README "Integrator").

use ahc::design::catalog::Catalog;
use ahc::params::{Method, Params};
use ahc::pipeline::{self, Scenario, Summary};

/// Compensation efficiency of a run, where the scenario has one (drive-step runs in still water).
fn efficiency(s: &Summary) -> Option<f64> {
    match s {
        Summary::StaticHold(s) => s.window.efficiency(),
        Summary::LoadCase(s) => s.window.efficiency(),
        Summary::DriveStep(_) => None,
    }
}

/// Source: the adaptive SDIRK3 at the default tolerances (its payload is within 1e-6 m of a
/// 1e-10 reference, `mechanics.rs`). `rosenbrock-fixed` at a 1 ms step, with the default
/// sampled 1 kHz controller, runs static-hold, drive-step, LC1 and LC2 for every sheave count
/// 3..13 and stays within 1 mm of the reference payload at every output sample and within 1 % of
/// its efficiency.
#[test]
fn rosenbrock_at_1_ms_matches_the_adaptive_reference() {
    let catalog = Catalog::embedded();
    let adaptive = Params::default();
    let mut fixed = adaptive.clone();
    fixed.solver.method = Method::RosenbrockFixed;
    fixed.solver.fixed_step_s = 1e-3;
    let mut failures: Vec<String> = Vec::new();
    for n in (3..=13).step_by(2) {
        for scenario in [
            Scenario::StaticHold,
            Scenario::DriveStep,
            Scenario::Heave,
            Scenario::Landing,
        ] {
            let run = |p: &Params| {
                pipeline::simulate(p, &catalog, scenario, n, None, None).unwrap_or_else(|e| {
                    panic!("{} n = {n}, {:?}: {e}", scenario.name(), p.solver.method)
                })
            };
            let (reference, got) = (run(&adaptive), run(&fixed));
            assert_eq!(reference.samples.len(), got.samples.len());
            let payload = reference
                .samples
                .iter()
                .zip(&got.samples)
                .map(|(a, b)| (a.payload - b.payload).abs())
                .fold(0.0, f64::max);
            let eta = (efficiency(&reference.summary), efficiency(&got.summary));
            eprintln!(
                "{} n = {n}: payload within {payload:.2e} m, η {eta:?}",
                scenario.name()
            );
            if payload >= 1e-3 {
                failures.push(format!("{} n = {n}: {payload:.2e} m", scenario.name()));
            }
            if let (Some(a), Some(b)) = eta
                && (a - b).abs() > 0.01 * a.abs()
            {
                failures.push(format!("{} n = {n}: η {b} vs {a}", scenario.name()));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
