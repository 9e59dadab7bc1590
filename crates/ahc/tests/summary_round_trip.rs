//! A load case's summary and a lift's run read back from the JSON they write (what `ahc merge`
//! does with a `lift --shard` directory, docs/interfaces.md): equal values, the same bytes.

use ahc::design::catalog::Catalog;
use ahc::params::Params;
use ahc::pipeline::{self, LiftRun, Scenario, Summary};
use ahc::scenario::load_case;
use ahc::scenario::metrics::WindowMetrics;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// `value` written, read back, and written again: the same value and the same bytes.
fn round_trip<T: Serialize + DeserializeOwned + PartialEq + std::fmt::Debug>(
    what: &str,
    value: &T,
) {
    let text = serde_json::to_string(value).unwrap();
    let back: T = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{what}: {e}\n{text}"));
    assert_eq!(&back, value, "{what}");
    assert_eq!(serde_json::to_string(&back).unwrap(), text, "{what}");
    // As `ahc merge` reads it: through a parsed document.
    let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(&serde_json::from_value::<T>(doc).unwrap(), value, "{what}");
}

fn load_case(scenario: Scenario, duration_s: f64) -> load_case::Summary {
    let p = Params::default();
    let run = pipeline::simulate(
        &p,
        &Catalog::embedded(),
        scenario,
        p.rig.sheaves,
        Some(duration_s),
        None,
    )
    .unwrap();
    match run.summary {
        Summary::LoadCase(s) => *s,
        other => panic!("{scenario:?} is a load case: {other:?}"),
    }
}

#[test]
fn lc1_lc2_and_lc3_summaries_read_back() {
    let lc1 = load_case(Scenario::Heave, 30.0);
    assert!(lc1.uncompensated.is_some() && lc1.start.is_some());
    round_trip("LC1", &lc1);
    let lc2 = load_case(Scenario::Landing, 40.0);
    assert!(lc2.landing.is_some());
    round_trip("LC2", &lc2);
    let lc3 = load_case(Scenario::Sea, 10.0);
    assert!(lc3.sea.is_some());
    round_trip("LC3", &lc3);
}

#[test]
fn a_lift_run_and_its_phase_summaries_read_back() {
    let p = Params::default();
    let run = pipeline::lift(&p, &Catalog::embedded(), 3, &[100.0], Some(5.0), &|| {}).unwrap();
    for phase in &run.phases {
        assert!(phase.summary.line.is_some());
        round_trip(&phase.label, &phase.summary);
    }
    round_trip::<LiftRun>("lift", &run);
}

/// A metric that could not be computed reads back as its reason; the other keys of the map
/// a flattened struct is handed are skipped, and a missing metric is an error.
#[test]
fn absent_metrics_read_back_with_their_reasons() {
    let text = r#"{"window_start_s": null, "window_start_s_reason": "no window",
        "heave_peak_to_peak_m": 2.5, "payload_peak_to_peak_m": 0.1,
        "compensation_efficiency": null, "compensation_efficiency_reason": "none",
        "other": {"nested": [1, "x", null]}, "other_reason": "kept apart"}"#;
    let w: WindowMetrics = serde_json::from_str(text).unwrap();
    assert_eq!(w.window_start_s, Err("no window".to_string()));
    assert_eq!(w.heave_peak_to_peak_m, Ok(2.5));
    assert_eq!(w.compensation_efficiency, Err("none".to_string()));
    round_trip("window", &w);
    let missing = r#"{"window_start_s": 1.0, "heave_peak_to_peak_m": 2.5,
        "payload_peak_to_peak_m": 0.1}"#;
    let e = serde_json::from_str::<WindowMetrics>(missing).unwrap_err();
    assert!(e.to_string().contains("compensation_efficiency"), "{e}");
}
