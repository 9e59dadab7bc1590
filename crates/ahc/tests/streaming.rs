//! A streamed run (docs/outputs.md §4.1) against the in-memory run of the same inputs: the
//! same summary to the last bit, every sample handed to the sink, a thinned store that keeps
//! every k-th, and the online metrics equal to their batch formulas over the kept record.

use ahc::Result;
use ahc::design::catalog::Catalog;
use ahc::params::Params;
use ahc::pipeline::{self, Keeping, Scenario, ScenarioRun, Simulation, Summary};
use ahc::plant::Sample;
use ahc::scenario::load_case::LoadCase;
use ahc::scenario::sea::{residual, spectra};
use ahc::scenario::sink::Sink;

/// Every sample the run streams, kept by the test to compare.
#[derive(Default)]
struct Collect(Vec<Sample>);

impl Sink for Collect {
    fn push(&mut self, s: &Sample) -> Result<()> {
        self.0.push(s.clone());
        Ok(())
    }
}

/// The summary as JSON without the wall-clock fields: shortest round-trip digits, so equal
/// text is equal bits.
fn without_wall_time(s: &Summary) -> String {
    let mut v = serde_json::to_value(s).unwrap();
    let solver = v.get_mut("solver").and_then(|s| s.as_object_mut()).unwrap();
    solver.remove("wall_time_s");
    solver.remove("real_time_factor");
    serde_json::to_string(&v).unwrap()
}

fn bits(samples: &[Sample]) -> Vec<String> {
    samples.iter().map(|s| format!("{s:?}")).collect()
}

/// `(in memory, streamed, what the stream carried)` of one scenario.
fn both(p: &Params, what: Simulation, most: usize) -> (ScenarioRun, ScenarioRun, Vec<Sample>) {
    let catalog = Catalog::embedded();
    let kept = pipeline::simulate(
        p,
        &catalog,
        what.scenario,
        what.sheaves,
        what.duration_s,
        what.command,
    )
    .unwrap();
    let mut sink = Collect::default();
    let streamed =
        pipeline::simulate_into(p, &catalog, &what, &mut sink, Keeping::AtMost(most)).unwrap();
    (kept, streamed, sink.0)
}

/// Source: the definitions of docs/model.md §9 and docs/seas.md §7. For every scenario the
/// streamed run's summary is the in-memory run's bit for bit; its sink saw every sample the
/// in-memory run kept; its thinned store holds every k-th of them from the first.
#[test]
fn a_streamed_summary_is_the_in_memory_one_bit_for_bit() {
    let p = Params::default();
    for (scenario, duration_s) in [
        (Scenario::StaticHold, Some(40.0)),
        (Scenario::DriveStep, None),
        (Scenario::Heave, Some(60.0)),
        (Scenario::Landing, None),
        (Scenario::Sea, Some(200.0)),
    ] {
        let what = Simulation {
            scenario,
            sheaves: 7,
            duration_s,
            command: None,
        };
        let (kept, streamed, all) = both(&p, what, 300);
        let name = scenario.name();
        assert_eq!(
            without_wall_time(&kept.summary),
            without_wall_time(&streamed.summary),
            "{name}"
        );
        assert_eq!(kept.kept_every, 1, "{name}");
        assert_eq!(bits(&all), bits(&kept.samples), "{name}");
        let every = streamed.kept_every;
        assert!(
            every > 1 && streamed.samples.len() <= 300,
            "{name}: every {every}"
        );
        let thinned: Vec<Sample> = kept.samples.iter().step_by(every).cloned().collect();
        assert_eq!(bits(&streamed.samples), bits(&thinned), "{name}");
        assert_eq!(kept.spectra, streamed.spectra, "{name}");
        if scenario == Scenario::Heave {
            let (held, _) = kept.reference.as_ref().unwrap();
            let (thin, _) = streamed.reference.as_ref().unwrap();
            let thinned: Vec<Sample> = held.iter().step_by(every).cloned().collect();
            assert_eq!(
                bits(thin),
                bits(&thinned),
                "{name}: the drum-held reference"
            );
        }
    }
}

/// Source: docs/seas.md §7 and docs/model.md §9, the batch formulas over the whole record. The
/// online accumulators give what the two-pass formulas give over the kept record, bit for bit,
/// and the streamed Welch spectrum is the one of the kept heave.
#[test]
fn online_sea_metrics_are_their_batch_formulas() {
    let p = Params::default();
    let what = Simulation {
        scenario: Scenario::Sea,
        sheaves: 7,
        duration_s: Some(300.0),
        command: None,
    };
    let (kept, streamed, _) = both(&p, what, 5000);
    let Summary::LoadCase(s) = &streamed.summary else {
        panic!("LC3 is a load case");
    };
    let sea = s.sea.as_ref().unwrap();
    let start = p.load_cases.sea_settling_s;
    let record: Vec<&Sample> = (kept.samples.iter())
        .filter(|s| s.t >= start - 1e-9)
        .collect();
    let n = record.len() as f64;
    let std = |v: Vec<f64>| {
        let mean = v.iter().sum::<f64>() / n;
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt()
    };
    let residuals: Vec<f64> = record.iter().map(|s| residual(s)).collect();
    let heave: Vec<f64> = record.iter().map(|s| s.heave).collect();
    assert_eq!(sea.significant_residual_m, 4.0 * std(residuals.clone()));
    assert_eq!(sea.heave_significant_m, 4.0 * std(heave.clone()));
    let max_residual = residuals.iter().map(|r| r.abs()).fold(0.0, f64::max);
    assert_eq!(sea.max_residual_m, max_residual);
    let rms = (residuals.iter().map(|r| r.powi(2)).sum::<f64>() / n).sqrt();
    assert_eq!(sea.rms_efficiency, Ok(1.0 - rms / std(heave)));
    let h = || record.iter().filter_map(|s| s.hydraulic.as_ref());
    let stroke = h().map(|h| h.valve_stroke.abs()).fold(0.0, f64::max);
    assert_eq!(s.max_valve_stroke, stroke);
    let dp = h().map(|h| (h.pressure_a - h.pressure_b).abs());
    assert_eq!(s.max_pressure_difference_pa, dp.fold(0.0, f64::max));
    let lead = record.iter().map(|s| s.wire_tension[0]);
    let range = lead.clone().fold(f64::MIN, f64::max) - lead.fold(f64::MAX, f64::min);
    assert_eq!(sea.lead_tension_range_n, range);
    let batch = spectra(&kept.params, &kept.samples, start).unwrap();
    assert_eq!(streamed.spectra.as_ref(), Some(&batch));
}

/// Source: docs/outputs.md §2. A run that keeps every sample is refused past 1,000,000 with
/// the interval it needs; a streamed one of the same length keeps a bounded store and runs.
#[test]
fn only_a_kept_record_is_capped() {
    let mut p = Params::default();
    p.solver.output_interval_s = 1.5e-4;
    let catalog = Catalog::embedded();
    let e = pipeline::simulate(&p, &catalog, Scenario::StaticHold, 7, Some(150.3), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("solver.output_interval_s"), "{e}");
    let what = Simulation {
        scenario: Scenario::StaticHold,
        sheaves: 7,
        duration_s: Some(150.3),
        command: None,
    };
    let mut count = Count(0);
    let run = pipeline::simulate_into(&p, &catalog, &what, &mut count, Keeping::AtMost(1000));
    let run = run.unwrap();
    let rows = ahc::sim::output_rows(150.3, 1.5e-4);
    assert!(rows > ahc::sim::MAX_SAMPLES);
    assert_eq!(count.0 as f64, rows);
    assert!(run.samples.len() <= 1000);
}

/// Source: docs/outputs.md §4.1. A streamed run past 10,000,000 samples is refused before it
/// starts, naming the interval it needs, for the scenarios that stream and for a summary alone.
#[test]
fn a_streamed_record_is_capped_at_ten_million_samples() {
    let mut p = Params::default();
    p.solver.output_interval_s = 1e-3;
    let catalog = Catalog::embedded();
    for scenario in [Scenario::StaticHold, Scenario::Sea] {
        let what = Simulation {
            scenario,
            sheaves: 7,
            duration_s: Some(15_000.0),
            command: None,
        };
        let run = pipeline::simulate_into(&p, &catalog, &what, &mut Count(0), Keeping::AtMost(10));
        let Err(e) = run else {
            panic!("{}: a streamed run of 1.5e7 samples ran", scenario.name());
        };
        let e = e.to_string();
        assert!(
            e.contains("solver.output_interval_s") && e.contains("10000000 samples"),
            "{e}"
        );
    }
    let e = ahc::scenario::load_case::summary(&p, 7, LoadCase::Sea, Some(15_000.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("solver.output_interval_s"), "{e}");
}

struct Count(usize);

impl Sink for Count {
    fn push(&mut self, _: &Sample) -> Result<()> {
        self.0 += 1;
        Ok(())
    }
}
