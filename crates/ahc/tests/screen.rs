//! The frequency-domain screen of a lift plan (docs/seas.md §11) against the time domain: for
//! the paper's rig in load case 3 and for a lift station at 1,000 m, the predicted standard
//! deviations match those of a 10-minute record wherever the valve stays clear of its end stops,
//! and where it saturates the prediction says so and is far off.

use ahc::design::catalog::Catalog;
use ahc::design::screen::{self, Prediction, Recorded, Screen};
use ahc::params::{ControlMode, Params};
use ahc::pipeline::{self, Scenario};
use ahc::scenario::load_case::{self, LoadCase};

/// Record after the run-in [s]: ten minutes, a few hundred zero crossings of every channel.
const RECORD_S: f64 = 600.0;

/// LC3 of `p` at `hs` (its Tp) with a record of [`RECORD_S`], and the screen's prediction for it.
fn compare(screen: &Screen, p: &Params, sheaves: u32, hs: f64) -> (Recorded, Prediction) {
    let mut q = p.clone();
    q.sea.significant_wave_height_m = hs;
    let record = screen::record(&q, sheaves, Some(RECORD_S)).unwrap();
    (record, screen.predict(&q, RECORD_S).unwrap())
}

/// Predicted and recorded σ of channel `name` within `tolerance` of the recorded.
fn within(name: &str, prediction: &Prediction, record: &Recorded, tolerance: f64) {
    let predicted = prediction.channel(name).unwrap().sigma;
    let measured = record.channel(name).unwrap().sigma;
    let error = predicted / measured - 1.0;
    assert!(
        error.abs() < tolerance,
        "{name}: predicted σ {predicted:.4e}, time domain {measured:.4e} ({:+.1} %)",
        100.0 * error
    );
}

fn max_stroke(record: &Recorded) -> f64 {
    record.channel("valve_stroke").unwrap().max_abs
}

/// Source: the independent check of issue 32 (residual RMS within 2–5 % below full stroke,
/// 25× off where saturated) and docs/seas.md §11's table. The paper's rig, 7 sheaves, the
/// continuous controller, JONSWAP Tp 8 s: at Hs 1.5 m (the valve below 70 % of its stroke)
/// the predicted σ of the residual and of the valve stroke are within 10 % of a 10-minute
/// record's, and the prediction is not flagged; at Hs 3 m the valve saturates in the record,
/// the prediction is flagged, and the record's residual is more than 5 times the prediction.
/// The record's residual σ is LC3's `significant_residual_m / 4`.
#[test]
fn lc3_matches_the_time_domain_below_full_stroke_and_flags_saturation() {
    let mut p = pipeline::drive(&Params::default(), &Catalog::embedded(), 7)
        .unwrap()
        .0;
    p.controller.mode = ControlMode::Continuous;
    let screen = screen::measure(&p, 7, LoadCase::Sea).unwrap();
    let (linear, prediction) = compare(&screen, &p, 7, 1.5);
    assert!(max_stroke(&linear) < 0.7, "{}", max_stroke(&linear));
    assert_eq!(linear.saturation_time_s, 0.0);
    assert!(!prediction.saturating);
    within("residual_m", &prediction, &linear, 0.1);
    within("valve_stroke", &prediction, &linear, 0.1);
    // The record's residual is LC3's own: `significant_residual_m` is its 4σ.
    let mut q = p.clone();
    q.sea.significant_wave_height_m = 1.5;
    let lc3 = load_case::summary(&q, 7, LoadCase::Sea, Some(RECORD_S)).unwrap();
    let four_sigma = 4.0 * linear.channel("residual_m").unwrap().sigma;
    assert_eq!(four_sigma, lc3.sea.unwrap().significant_residual_m);
    let (saturated, prediction) = compare(&screen, &p, 7, 3.0);
    assert!(saturated.saturation_time_s > 0.0);
    assert!(prediction.saturating);
    let name = "residual_m";
    let ratio = saturated.channel(name).unwrap().sigma / prediction.channel(name).unwrap().sigma;
    assert!(ratio > 5.0, "saturated residual over prediction {ratio}");
    // The Hs where the flag turns lies between the two.
    let hs = screen.saturation_hs(&p, RECORD_S).unwrap();
    assert!((1.5..3.0).contains(&hs), "{hs}");
}

/// Source: as above, for the lift line (docs/seas.md §11: its drag makes the response depend
/// on the level of motion, which the speed levels follow to within 6–9 %). A station at 1,000 m
/// on the 3-sheave rig of `ahc lift`'s default sea (JONSWAP Hs 2.5 m, Tp 8 s, the drive sized
/// for it, the sampled controller): the residual, valve stroke and payload-end tension σ are
/// within 10 % of a 10-minute record's, the valve far from its stops; the waves' own motion at
/// the payload's depth is negligible.
#[test]
fn a_station_at_1000_m_matches_the_time_domain() {
    let mut p = Params::default();
    p.lift.station_depth_m = 1000.0;
    let run = pipeline::simulate(
        &p,
        &Catalog::embedded(),
        Scenario::Station,
        3,
        Some(1.0),
        None,
    )
    .unwrap();
    let q = run.params;
    assert!(q.line.length_m > 1000.0);
    let screen = screen::measure(&q, 3, LoadCase::Sea).unwrap();
    assert!(screen.line_period_s.is_some());
    let (record, prediction) = compare(&screen, &q, 3, 2.5);
    assert!(max_stroke(&record) < 0.7, "{}", max_stroke(&record));
    assert!(!prediction.saturating);
    assert!(prediction.water_motion_share < 1e-6);
    for name in ["residual_m", "valve_stroke", "payload_tension_n"] {
        within(name, &prediction, &record, 0.1);
    }
}
