//! The phases of a subsea lift (docs/model.md §13.3) as `ahc lift` and `simulate --scenario
//! station|splash` run them: one drive for every phase, every phase on the line that puts the
//! payload where it starts, and the line's discretization converged.

use ahc::design::catalog::Catalog;
use ahc::params::{Feedback, Params};
use ahc::pipeline::{self, Scenario, Summary};
use ahc::scenario::lift::Phase;
use ahc::scenario::load_case;

fn station(p: &Params, depth_m: f64, elements: u32, record_s: f64) -> load_case::Summary {
    let mut q = p.clone();
    q.lift.station_depth_m = depth_m;
    q.line.elements = elements;
    let run = pipeline::simulate(
        &q,
        &Catalog::embedded(),
        Scenario::Station,
        3,
        Some(record_s),
        None,
    )
    .unwrap();
    match run.summary {
        Summary::LoadCase(s) => *s,
        other => panic!("a station is a load case: {other:?}"),
    }
}

/// Source: convergence in the element count (the basis of `line.max_element_length_m`'s
/// default, docs/model.md §13.1). A station at 2,000 m with the default 40 elements and with
/// 80: the payload's significant motion, its tension range and η_rms change by less than 1 %.
#[test]
fn a_station_at_2000_m_is_converged_at_the_default_element_count() {
    let p = Params::default();
    let k = station(&p, 2000.0, 0, 120.0);
    let k2 = station(&p, 2000.0, 80, 120.0);
    let (l, l2) = (k.line.as_ref().unwrap(), k2.line.as_ref().unwrap());
    let range =
        |l: &ahc::scenario::lift::LineMetrics| l.payload_tension_n.max - l.payload_tension_n.min;
    let eta = |s: &load_case::Summary| s.sea.as_ref().unwrap().rms_efficiency.clone().unwrap();
    for (name, a, b) in [
        (
            "payload significant motion",
            l.payload_significant_m,
            l2.payload_significant_m,
        ),
        ("payload tension range", range(l), range(l2)),
        ("η_rms", eta(&k), eta(&k2)),
    ] {
        let change = (a / b - 1.0).abs();
        assert!(change < 0.01, "{name}: {a} (K) vs {b} (2K): {change:.4}");
    }
}

/// A station hangs the payload at its depth: the line solved for it rests the payload's
/// bottom at `−lift.station_depth_m` (docs/model.md §13.3), and the run reports the line.
#[test]
fn a_station_hangs_the_payload_at_its_depth() {
    let mut p = Params::default();
    p.lift.station_depth_m = 500.0;
    let q = Phase::Station { depth_m: 500.0 }.params(&p).unwrap();
    let lift = ahc::mechanics::Lift::new(&q).unwrap().unwrap();
    let bottom = lift.rest[lift.nodes()] - lift.payload.height;
    assert!((bottom + 500.0).abs() < 1e-6, "bottom at {bottom} m");
    let s = station(&p, 500.0, 0, 20.0);
    assert!(s.line.is_some());
}

/// `ahc lift`'s run: in air, splash, each station with both feedbacks, landing — all on one
/// drive sized for the lift's sea; the lumped model's period equals the bar formula's within
/// 1 % wherever the line has 3 elements or more (docs/model.md §13.1), the period curve rises
/// with the length, and the sea's band holds its peak period.
#[test]
fn a_lift_runs_every_phase_on_one_drive() {
    let p = Params::default();
    let run = pipeline::lift(&p, &Catalog::embedded(), 3, &[100.0], Some(20.0), &|| {}).unwrap();
    let kinds: Vec<(Phase, Feedback)> = run.phases.iter().map(|r| (r.phase, r.feedback)).collect();
    assert_eq!(
        kinds,
        vec![
            (Phase::InAir, Feedback::Hook),
            (Phase::Splash, Feedback::Hook),
            (Phase::Station { depth_m: 100.0 }, Feedback::Hook),
            (Phase::Station { depth_m: 100.0 }, Feedback::Payload),
            (Phase::Landing, Feedback::Hook),
        ]
    );
    // Sized for the sea: the sinusoid's 0.63 m/s would not be the duty.
    let sizing = run.sizing.as_ref().unwrap();
    assert!(sizing.duty.heave_speed_m_s > 1.0, "{:?}", sizing.duty);
    for r in &run.phases {
        assert!(r.summary.line.is_some(), "{}", r.label);
        if r.elements >= 3 {
            let e = (r.lumped_period_s / r.natural_period_s - 1.0).abs();
            assert!(e < 0.01, "{}: {e}", r.label);
        }
    }
    assert!(
        run.period_curve
            .windows(2)
            .all(|w| w[1].natural_period_s > w[0].natural_period_s)
    );
    let (lo, hi) = run.wave_band_s;
    assert!(
        lo < run.peak_period_s && run.peak_period_s < hi,
        "{lo}..{hi}"
    );
}

/// Bad input: a station at or below the seabed names `depths` and the allowed range; payload
/// feedback without an acoustic sensor names `sensors.acoustic_update_s`.
#[test]
fn a_station_below_the_seabed_or_payload_feedback_without_a_sensor_is_refused() {
    let p = Params::default();
    let e = pipeline::lift(&p, &Catalog::embedded(), 3, &[3000.0], None, &|| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("depths") && e.contains("water_depth_m"), "{e}");
    let mut q = Params::default();
    q.sensors.acoustic_update_s = 0.0;
    let e = pipeline::lift(&q, &Catalog::embedded(), 3, &[100.0], None, &|| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("sensors.acoustic_update_s"), "{e}");
}
