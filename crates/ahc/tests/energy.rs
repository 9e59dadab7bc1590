//! Energy of the load cases (docs/model.md §15.4): the hydraulic circuit's balance closes over
//! every interval, and the summary reports the HPU's power and the heat.

use ahc::design::catalog::Catalog;
use ahc::params::{CompensatorKind, Params};
use ahc::plant::{Plant, Sample};
use ahc::scenario::load_case::{self, LoadCase};

/// `(t, input, output)` running integrals (trapezoids) of the circuit's power in and out:
/// in `P_HPU + p_T (Q_pump − Q_T)`, out the heat and the shaft power; and `E_oil`.
fn integrals(plant: &Plant, samples: &[Sample], tank: f64) -> Vec<(f64, f64, f64, f64)> {
    let powers = |s: &Sample| {
        let h = s.hydraulic.as_ref().unwrap();
        let w = &h.power;
        let input = h.hpu_power + tank * (h.hpu_flow - w.tank_flow);
        let out = w.valve_heat + w.relief_heat + w.leakage_heat + w.motor_loss + w.shaft_power;
        (input, out, plant.oil_energy(h))
    };
    let mut acc = vec![];
    let (mut i, mut o) = (0.0, 0.0);
    let mut last: Option<(f64, f64, f64)> = None;
    for s in samples {
        let (pi, po, e) = powers(s);
        if let Some((t0, pi0, po0)) = last {
            i += 0.5 * (s.t - t0) * (pi + pi0);
            o += 0.5 * (s.t - t0) * (po + po0);
        }
        last = Some((s.t, pi, po));
        acc.push((s.t, i, o, e));
    }
    acc
}

/// Source: conservation of energy in the circuit (docs/model.md §15.4). Under the paper's
/// heave with the sized 7-sheave drive, over every 1 s of load case 1 the HPU's input equals
/// the oil's and the accumulators' stored energy change plus the heat in valves, relief,
/// leakage and motor plus the shaft power, to 1e-3 of the power that passed (trapezoids on 1 ms
/// samples; the pressures stay above the cavitation zone, where the oil's energy is exact). The
/// reported heat is never negative, the summary's means are those of the samples, and the oil's
/// heat is the hydraulic circuit's. The active drive runs with its pumps sized for the peak and
/// with pumps for the mean and accumulators (the paper's heave-only duty, where the
/// accumulators work: the supply falls by 38 bar).
#[test]
fn the_circuits_energy_balance_closes_over_every_interval() {
    for (kind, accumulator) in [
        (CompensatorKind::Active, false),
        (CompensatorKind::Active, true),
        (CompensatorKind::SemiActive, false),
    ] {
        let mut p = Params::default();
        p.compensator.kind = kind;
        p.sizing.hpu_accumulator = accumulator;
        p.sizing.include_lowering = !accumulator;
        p.solver.output_interval_s = 1e-3;
        let (p, _) = ahc::pipeline::drive(&p, &Catalog::embedded(), 7).unwrap();
        let plant = Plant::hydraulic(&p, 7).unwrap();
        let (rec, summary) = load_case::run(&p, 7, LoadCase::Heave, Some(20.0)).unwrap();
        let samples = &rec.samples;
        let zone = (p.motor.vapour_pressure_bar + 40.0 * p.motor.cavitation_zone_bar) * 1e5;
        let lowest = samples
            .iter()
            .map(|s| {
                let h = s.hydraulic.as_ref().unwrap();
                h.pressure_a.min(h.pressure_b).min(h.supply_pressure)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(lowest > zone, "{kind:?}: a pressure fell to {lowest} Pa");
        let supply_min = (samples.iter())
            .filter(|s| s.t > 5.0)
            .map(|s| s.hydraulic.as_ref().unwrap().supply_pressure)
            .fold(f64::INFINITY, f64::min);
        if accumulator {
            assert!(supply_min < 240e5, "the accumulators work: {supply_min} Pa");
        }
        for s in samples {
            let w = &s.hydraulic.as_ref().unwrap().power;
            for (what, v) in [
                ("valve", w.valve_heat),
                ("relief", w.relief_heat),
                ("leakage", w.leakage_heat),
                ("motor", w.motor_loss),
                ("gearbox", w.gearbox_loss),
            ] {
                assert!(v >= -1e-6, "{kind:?}: {what} heat {v} W at {} s", s.t);
            }
        }
        let acc = integrals(&plant, samples, p.hpu.tank_pressure_bar * 1e5);
        let mut worst: f64 = 0.0;
        for w in acc.chunks(1000).filter(|c| c.len() == 1000) {
            let (a, b) = (w[0], w[w.len() - 1]);
            let input = b.1 - a.1;
            let out = (b.2 - a.2) + (b.3 - a.3);
            let passed = input.abs().max(1.0);
            worst = worst.max((input - out).abs() / passed);
        }
        eprintln!("{kind:?}: worst 1 s balance error {worst:.2e} of the power passed");
        assert!(worst < 1e-3, "{kind:?}: {worst}");
        let e = summary.energy.unwrap();
        let from = e.from_s;
        let window: Vec<&Sample> = samples.iter().filter(|s| s.t >= from - 1e-9).collect();
        let mean = window
            .iter()
            .map(|s| s.hydraulic.as_ref().unwrap().hpu_power)
            .sum::<f64>()
            / window.len() as f64;
        assert!((e.hpu_mean_power_w - mean).abs() <= 1e-9 * mean.abs());
        assert!(e.hpu_peak_power_w >= e.hpu_mean_power_w);
        assert_eq!(e.compensator.is_some(), kind != CompensatorKind::Active);
        let oil = e.valve_heat_w + e.relief_heat_w + e.leakage_heat_w + e.motor_loss_w;
        assert!((e.oil_heat_w - oil).abs() <= 1e-9 * oil);
        let rise = 3600.0 * oil / (p.hpu.oil_mass_kg * p.hpu.oil_specific_heat_j_kg_k);
        assert!((e.oil_temperature_rise_k_per_h - rise).abs() <= 1e-9 * rise);
        assert_eq!(p.hpu.accumulator_volume_l > 0.0, accumulator);
        eprintln!("{kind:?}, accumulator {accumulator}: {e:?}");
    }
}

/// Source: the accumulator sizing of docs/model.md §8.2. On the paper's heave-only duty the
/// 7-sheave drive gets pumps for the mean flow (300 l/min for a 344 l/min peak) and
/// accumulators for the half-period deficit between the HPU's 260 bar and the 220 bar of motor
/// and valve drops. In load case 1 the supply stays inside that band (the bank is the next
/// catalogue size above the required gas volume, so it need not reach the bottom), the pumps
/// never give more than their flow, η still passes, and the peak power drawn falls below the
/// peak-sized drive's.
#[test]
fn pumps_for_the_mean_and_accumulators_hold_the_supply_in_its_band() {
    let run = |accumulator: bool| {
        let mut p = Params::default();
        p.sizing.hpu_accumulator = accumulator;
        p.sizing.include_lowering = false;
        let (p, sizing) = ahc::pipeline::drive(&p, &Catalog::embedded(), 7).unwrap();
        let (rec, summary) = load_case::run(&p, 7, LoadCase::Heave, None).unwrap();
        (p, sizing.unwrap(), rec, summary)
    };
    let (_, peak_sized, _, peak_summary) = run(false);
    assert!(peak_sized.hpu.accumulator.is_none());
    let (p, sized, rec, summary) = run(true);
    let a = sized.hpu.accumulator.as_ref().expect("accumulators sized");
    assert!(sized.hpu.flow_l_min < sized.hpu.required_flow_l_min);
    assert!(sized.hpu.flow_l_min >= 2.0 / std::f64::consts::PI * sized.hpu.required_flow_l_min);
    assert!(a.volume_l >= a.required_volume_l);
    let after_start = rec.samples.iter().filter(|s| s.t > 5.0);
    let (mut low, mut pump): (f64, f64) = (f64::INFINITY, 0.0);
    for s in after_start {
        let h = s.hydraulic.as_ref().unwrap();
        low = low.min(h.supply_pressure);
        pump = pump.max(h.hpu_flow);
    }
    eprintln!(
        "supply falls to {:.1} bar (band {}–{} bar), pumps at most {:.1} l/min of {}",
        low / 1e5,
        a.min_pressure_bar,
        a.max_pressure_bar,
        pump * 60_000.0,
        sized.hpu.flow_l_min
    );
    assert!(
        low >= a.min_pressure_bar * 1e5
            && low < 0.5 * (a.min_pressure_bar + a.max_pressure_bar) * 1e5
    );
    assert!(pump * 60_000.0 <= sized.hpu.flow_l_min * (1.0 + 1e-9));
    assert!(p.hpu.max_flow_l_min * f64::from(p.hpu.count) == sized.hpu.flow_l_min);
    let eta = summary.window.compensation_efficiency.clone().unwrap();
    assert!(eta >= 0.95, "{eta}");
    let (e, e_peak) = (summary.energy.unwrap(), peak_summary.energy.unwrap());
    assert!(
        e.hpu_peak_power_w < e_peak.hpu_peak_power_w,
        "{e:?} {e_peak:?}"
    );
}
