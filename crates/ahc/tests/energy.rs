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
/// the oil's stored energy change plus the heat in valves, relief, leakage and motor plus the
/// shaft power, to 1e-3 of the power that passed (trapezoids on 1 ms samples; the pressures
/// stay above the cavitation zone, where the oil's energy is exact). The reported heat is
/// never negative, and the summary's means are those of the samples.
#[test]
fn the_circuits_energy_balance_closes_over_every_interval() {
    for kind in [CompensatorKind::Active, CompensatorKind::SemiActive] {
        let mut p = Params::default();
        p.compensator.kind = kind;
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
        eprintln!("{kind:?}: {e:?}");
    }
}
