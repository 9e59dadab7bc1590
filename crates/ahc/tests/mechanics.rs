//! Physics checks of the mechanical model (docs/model.md §2–4), each against an analytic result.

use ahc::design::statics::static_design;
use ahc::environment::RigMotion;
use ahc::params::Params;
use ahc::plant::{DrumDrive, Plant};
use ahc::scenario::simulate;
use ahc::sim::Method;
use std::f64::consts::PI;

mod shared;
use shared::integrate;

/// The rig motion `p` configures.
fn motion(p: &Params) -> RigMotion {
    RigMotion::from_params(p).unwrap()
}

fn still_water() -> Params {
    let mut p = Params::default();
    p.heave.amplitude_m = 0.0;
    p
}

/// Model without losses: wire damping, bearing friction and drag off.
fn lossless() -> Params {
    let mut p = still_water();
    p.wire.damping_time_s = 0.0;
    p.sheave.bearing_friction = 0.0;
    p.payload.drag_coefficient = 0.0;
    p
}

fn offset_start(plant: &Plant, dx: f64) -> Vec<f64> {
    let mut y = plant.equilibrium();
    y[plant.payload_index()] += dx;
    y
}

/// Frequency [Hz] from the mean spacing of upward zero crossings of `x − mean(x)`.
fn frequency(t: &[f64], x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let ups: Vec<f64> = (1..x.len())
        .filter(|&i| x[i - 1] - mean < 0.0 && x[i] - mean >= 0.0)
        .map(|i| {
            let (a, b) = (x[i - 1] - mean, x[i] - mean);
            t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a)
        })
        .collect();
    assert!(ups.len() > 5, "too few oscillations");
    (ups.len() - 1) as f64 / (ups[ups.len() - 1] - ups[0])
}

/// Source: static equilibrium (paper §3.1). Started 5 cm off equilibrium in still water, the
/// run settles; its mean fall force over the last 10 s equals the static table's within 0.5 %,
/// and at the end the payload and every sheave are in force balance (residual < 0.1 % of the
/// fall force).
#[test]
fn settled_run_matches_static_table() {
    for n in [3, 7] {
        let p = still_water();
        let plant = Plant::new(&p, n, DrumDrive::Held).unwrap();
        let rec = simulate(
            &plant,
            &mut motion(&p),
            &offset_start(&plant, 0.05),
            &p.solver,
            40.0,
        )
        .unwrap();
        let table = static_design(&p, n).unwrap();
        let falls = 1..n as usize;
        let window: Vec<_> = rec.samples.iter().filter(|s| s.t >= 30.0).collect();
        let mean = window
            .iter()
            .map(|s| falls.clone().map(|j| s.wire_force[j]).sum::<f64>() / falls.len() as f64)
            .sum::<f64>()
            / window.len() as f64;
        let dev = mean / table.fall_tension_n - 1.0;
        eprintln!(
            "n = {n}: settled mean fall force {mean:.1} N vs static {:.1} N ({dev:+.2e})",
            table.fall_tension_n
        );
        assert!(
            dev.abs() < 5e-3,
            "n = {n}: mean fall {mean} vs static {} ({dev:+.2e})",
            table.fall_tension_n
        );

        let last = rec.samples.last().unwrap();
        let rig = &plant.rig;
        let pull: f64 = falls.clone().map(|j| last.wire_force[j]).sum();
        let payload_residual = pull - rig.submerged_weight();
        assert!(
            payload_residual.abs() < 1e-3 * table.fall_tension_n,
            "n = {n}: payload residual {payload_residual} N"
        );
        for j in 1..=n as usize {
            let (l, r) = if rig.reeving.is_crown(j) {
                (
                    rig.upper_tension(j - 1, last.wire_force[j - 1]),
                    rig.upper_tension(j, last.wire_force[j]),
                )
            } else {
                (last.wire_force[j - 1], last.wire_force[j])
            };
            assert!(
                (l - r).abs() < 1e-3 * table.fall_tension_n,
                "n = {n}, sheave {j}: {l} vs {r}"
            );
        }
    }
}

/// Source: linear vibration theory. Lossless, drum held, 1 cm offset:
/// - sheaves locked: each fall is its own spring, `f = √(n_f k_fall / m_c)/2π`;
/// - sheaves free: the reeved wire is one spring of length `L = 2 L_o + n_f L_i` that the
///   payload stretches `n_f` times, `f = √(n_f² E A / (L m_c))/2π` (the sheaves' inertia is
///   0.1 % of the payload's, inside the 1 % tolerance).
#[test]
fn free_oscillation_matches_analytic_frequency() {
    for (n, locked) in [(3, true), (7, true), (3, false), (7, false)] {
        let mut p = lossless();
        p.sheave.locked = locked;
        let plant = Plant::new(&p, n, DrumDrive::Held).unwrap();
        let rec = simulate(
            &plant,
            &mut motion(&p),
            &offset_start(&plant, 0.01),
            &p.solver,
            20.0,
        )
        .unwrap();
        let t: Vec<f64> = rec.samples.iter().map(|s| s.t).collect();
        let x: Vec<f64> = rec.samples.iter().map(|s| s.payload).collect();
        let f = frequency(&t, &x);
        let n_f = (n - 1) as f64;
        let ea = p.wire.modulus_pa * p.wire.metallic_area_m2;
        let stiffness = if locked {
            n_f * ea / p.wire.fall_length_m
        } else {
            n_f * n_f * ea / (2.0 * p.wire.lead_length_m + n_f * p.wire.fall_length_m)
        };
        let expected = (stiffness / plant.rig.payload_mass).sqrt() / (2.0 * PI);
        let dev = f / expected - 1.0;
        eprintln!(
            "n = {n}, locked = {locked}: {f:.5} Hz vs analytic {expected:.5} Hz ({dev:+.2e})"
        );
        assert!(
            dev.abs() < 0.01,
            "n = {n}, locked = {locked}: {f:.4} Hz vs {expected:.4} Hz ({dev:+.2e})"
        );
    }
}

/// Source: energy conservation. Lossless and without heave the model is conservative; over
/// 100 s the total mechanical energy (kinetic + wire strain + gravity/buoyancy and wire weight
/// potential) drifts by less than 1e-6 of the excitation energy `E(0) − E(equilibrium)`
/// (a test of the integrator: DOPRI5 at 1e-10).
#[test]
fn lossless_model_conserves_energy() {
    let mut p = lossless();
    p.solver.method = Method::Dopri5;
    p.solver.rel_tol = 1e-11;
    p.solver.abs_tol = 1e-13;
    for n in [3, 7] {
        let plant = Plant::new(&p, n, DrumDrive::Held).unwrap();
        let y0 = offset_start(&plant, 0.02);
        let e_eq = plant.mechanical_energy(&plant.equilibrium());
        let e0 = plant.mechanical_energy(&y0);
        let excitation = e0 - e_eq;
        assert!(excitation > 1.0, "excitation {excitation} J");
        let mut worst: f64 = 0.0;
        integrate(&p, &plant, &y0, 100.0, 0.05, |_, y| {
            worst = worst.max((plant.mechanical_energy(y) - e0).abs());
        });
        eprintln!(
            "n = {n}: energy drift {:.2e} of the {excitation:.1} J excitation",
            worst / excitation
        );
        assert!(
            worst / excitation < 1e-6,
            "n = {n}: drift {:.2e} of {excitation:.1} J",
            worst / excitation
        );
    }
}

/// Source: one-sided wire law (docs/model.md §2–4). Lifted 1.5 m above equilibrium (three times the falls'
/// static stretch), the payload falls freely: the falls go slack with exactly zero force, never
/// negative, and carry load again once it is caught.
#[test]
fn slack_falls_carry_nothing_and_recover() {
    let p = still_water();
    let plant = Plant::new(&p, 3, DrumDrive::Held).unwrap();
    let rec = simulate(
        &plant,
        &mut motion(&p),
        &offset_start(&plant, 1.5),
        &p.solver,
        10.0,
    )
    .unwrap();
    let fall = |s: &ahc::plant::Sample| s.wire_force[1];
    assert!(
        rec.samples
            .iter()
            .all(|s| s.wire_force.iter().all(|w| *w >= 0.0))
    );
    let first_slack = rec
        .samples
        .iter()
        .position(|s| fall(s) == 0.0)
        .expect("fall never went slack");
    let recovered = rec.samples[first_slack..]
        .iter()
        .position(|s| fall(s) > 1e4);
    assert!(recovered.is_some(), "fall never took load again");
    let slack_time =
        rec.samples.iter().filter(|s| fall(s) == 0.0).count() as f64 * p.solver.output_interval_s;
    assert!(slack_time > 0.1, "slack for only {slack_time} s");
}

/// Source: forced vibration of a spring-mass system, `X/Z = 1/(1 − (f/f_n)²)` with the free-sheave
/// `f_n` above. Drum held, 1 m / 0.1 Hz heave, full model with losses: payload peak-to-peak over
/// the last 3 periods ≈ heave peak-to-peak × amplification, within 2 %.
#[test]
fn uncompensated_heave_is_quasi_static_amplification() {
    for n in [3, 7, 13] {
        let p = Params::default();
        let (_, summary) = ahc::scenario::static_hold::run(&p, n, 100.0).unwrap();
        let plant = Plant::new(&p, n, DrumDrive::Held).unwrap();
        let n_f = (n - 1) as f64;
        let ea = p.wire.modulus_pa * p.wire.metallic_area_m2;
        let k = n_f * n_f * ea / (2.0 * p.wire.lead_length_m + n_f * p.wire.fall_length_m);
        let f_n = (k / plant.rig.payload_mass).sqrt() / (2.0 * PI);
        let amplification = 1.0 / (1.0 - (p.heave.frequency_hz / f_n).powi(2));
        let ratio = summary.window.payload_pp().unwrap() / summary.window.heave_pp().unwrap();
        eprintln!("n = {n}: amplification {ratio:.4} vs 1/(1 − (f/f_n)²) = {amplification:.4}");
        assert!(
            (ratio / amplification - 1.0).abs() < 0.02,
            "n = {n}: {ratio:.4} vs {amplification:.4}"
        );
        assert!(
            summary.window.efficiency().unwrap() < 0.0,
            "uncompensated: η = {}",
            summary.window.efficiency().unwrap()
        );
        assert!((summary.window.heave_pp().unwrap() - 2.0).abs() < 1e-3);
    }
}

/// Source: a tight-tolerance reference run (SDIRK3 at 1e-10, 10 ms max step). At the shipped
/// default tolerances the payload stays within 2e-6 m of it (1e-6 of the 2 m stroke) and every
/// wire force within 2e-5 of the static fall force (the damper term c·δ̇ amplifies velocity errors).
#[test]
fn default_tolerance_matches_tight_reference() {
    for n in [3, 13] {
        let p = Params::default();
        let mut tight = p.clone();
        tight.solver.rel_tol = 1e-10;
        tight.solver.abs_tol = 1e-12;
        tight.solver.max_step_s = 0.01;
        // A 1e-10 reference takes ≈ 32,000 steps per simulated second: above the default
        // budget, which is for users' runs, not for references.
        tight.solver.max_steps_per_s = 1e6;
        let (run, _) = ahc::scenario::static_hold::run(&p, n, 100.0).unwrap();
        let (reference, _) = ahc::scenario::static_hold::run(&tight, n, 100.0).unwrap();
        let w = static_design(&p, n).unwrap().fall_tension_n;
        let (mut ex, mut ew): (f64, f64) = (0.0, 0.0);
        for (a, b) in run.samples.iter().zip(&reference.samples) {
            ex = ex.max((a.payload - b.payload).abs());
            for (fa, fb) in a.wire_force.iter().zip(&b.wire_force) {
                ew = ew.max((fa - fb).abs());
            }
        }
        eprintln!(
            "n = {n}: payload error {ex:.2e} m, wire force error {:.2e} of W",
            ew / w
        );
        assert!(ex < 2e-6, "n = {n}: payload error {ex:.2e} m");
        assert!(
            ew / w < 2e-5,
            "n = {n}: wire force error {:.2e} of W",
            ew / w
        );
    }
}

/// Source: docs/model.md §9.2 — a section's wire force is its largest tension, at the upper end:
/// `W_j + w_j/2`. Drum held, 3 sheaves: every recorded tension is the spring force plus half
/// the section's apparent weight, and the reported maximum (≈ 47.7 kN) is that tension, not the
/// mid-section spring force (≈ 46.6 kN, 2.5 % low).
#[test]
fn wire_force_metrics_use_the_upper_end_tension() {
    let p = Params::default();
    let (rec, s) = ahc::scenario::static_hold::run(&p, 3, 30.0).unwrap();
    let plant = Plant::new(&p, 3, DrumDrive::Held).unwrap();
    let mut max_spring: f64 = 0.0;
    for x in &rec.samples {
        for (j, (t, w)) in x.wire_tension.iter().zip(&x.wire_force).enumerate() {
            assert!((t - w - plant.rig.half_weight[j]).abs() < 1e-9 * t.abs().max(1.0));
            max_spring = max_spring.max(*w);
        }
    }
    let max_tension = rec
        .samples
        .iter()
        .flat_map(|x| x.wire_tension.iter().copied())
        .fold(0.0, f64::max);
    eprintln!(
        "3 sheaves, drum held: max tension {:.0} N, max spring force {max_spring:.0} N",
        s.max_wire_force_n
    );
    assert_eq!(s.max_wire_force_n, max_tension);
    // The spring force alone under-reports the largest tension by about 2.4 %.
    assert!(s.max_wire_force_n / max_spring - 1.0 > 0.02);
    assert!(s.min_tension_ratio > 0.9 && s.min_tension_ratio < 1.0);
}

/// Source: springs in series — a payload force F puts F/n_f in every section, whose stretch
/// `Σ F L_j / (n_f² E A)` lowers the block: `τ² = m_c (n_f L_i + 2 L_o) / (n_f² E A)`, the
/// same stiffness the amplification test above uses.
#[test]
fn payload_compliance_is_the_series_spring() {
    let p = Params::default();
    for n in [3, 7, 13] {
        let rig = Plant::new(&p, n, DrumDrive::Held).unwrap().rig;
        let n_f = f64::from(n - 1);
        let ea = p.wire.modulus_pa * p.wire.metallic_area_m2;
        let k = n_f * n_f * ea / (2.0 * p.wire.lead_length_m + n_f * p.wire.fall_length_m);
        let want = rig.payload_mass / k;
        let got = rig.payload_compliance_s2();
        assert!((got / want - 1.0).abs() < 1e-12, "n = {n}: {got} vs {want}");
    }
}

/// Source: a sheave between two damped sections (docs/model.md §2–4): its tread position `u` relative to
/// theirs obeys `(I/r²) ü = −(k_l + k_r) u − (c_l + c_r) u̇`, overdamped at the default
/// (`I/r²` = 13.3 kg, `k = EA/L` = 87 kN/m for a fall, `c = τ_c k` with τ_c = 0.1 s): with its
/// neighbours held, a tread-speed kick `v₀` decays as `v₀ (λ₁e^{λ₁t} − λ₂e^{λ₂t})/(λ₁ − λ₂)`,
/// `λ₁ ≈ −1,303 /s`, `λ₂ ≈ −10.1 /s`, to 27 % after 1 ms. This is why the plant calls the tread
/// speeds slaved at a 1 ms step and the fixed step leaves them out of its error test
/// (`OdeSystem::slaved`): an error in them dies out within a step or two. Kicked by 1 cm/s at
/// rest (bearing friction off, so the damping alone acts), the middle sheave of seven loses its
/// speed relative to its neighbours at least as fast as the held case, to within 3 % of the
/// kick either way (its neighbours give way, so faster at first: 18 % after 1 ms), and is below
/// 2 % after 5 ms. The plant marks exactly the seven tread speeds at 1 ms, none without wire
/// damping or with sheaves ten times heavier (relaxation time 7.6 ms).
#[test]
fn a_sheaves_tread_speed_relaxes_at_its_damping_rate() {
    let mut p = still_water();
    p.sheave.bearing_friction = 0.0;
    p.solver.method = Method::Dopri5;
    p.solver.rel_tol = 1e-10;
    p.solver.abs_tol = 1e-12;
    let slaved = |p: &Params| {
        let plant = Plant::new(p, 7, DrumDrive::Held).unwrap();
        (0..plant.dim())
            .filter(|&i| plant.slaved(i, 1e-3))
            .collect::<Vec<_>>()
    };
    let plant = Plant::new(&p, 7, DrumDrive::Held).unwrap();
    let m = plant.second_order();
    assert_eq!(slaved(&p), (m + 1..=m + 7).collect::<Vec<_>>());
    let mut undamped = p.clone();
    undamped.wire.damping_time_s = 0.0;
    let mut heavy = p.clone();
    heavy.sheave.mass_kg *= 10.0;
    assert!(slaved(&undamped).is_empty() && slaved(&heavy).is_empty());

    // The middle sheave (4) hangs between falls 3 and 4, alike: roots of m s² + 2c s + 2k.
    let rig = &plant.rig;
    let (mass, k, c) = (rig.sheave_mass_equiv, rig.stiffness[4], rig.damping[4]);
    let (mid, spread) = (-c / mass, ((c / mass).powi(2) - 2.0 * k / mass).sqrt());
    let (l1, l2) = (mid - spread, mid + spread);
    let held = |t: f64| (l1 * (l1 * t).exp() - l2 * (l2 * t).exp()) / (l1 - l2);
    let middle = m + 4;
    let kick = 0.01;
    let mut y0 = plant.equilibrium();
    y0[middle] += kick;
    let mut relative = Vec::new();
    integrate(&p, &plant, &y0, 0.01, 2.5e-4, |t, y| {
        let neighbours = 0.5 * (y[middle - 1] + y[middle + 1]);
        relative.push((t, (y[middle] - neighbours) / kick));
    });
    let at = |t: f64| {
        relative
            .iter()
            .find(|(s, _)| (s - t).abs() < 1e-9)
            .unwrap()
            .1
    };
    eprintln!(
        "poles {l1:.1} / {l2:.2} /s; relative tread speed after 1 ms {:.3} (held {:.3}), 5 ms {:.4}",
        at(1e-3),
        held(1e-3),
        at(5e-3)
    );
    for &(t, got) in &relative {
        let bound = held(t);
        assert!(
            got <= bound.max(0.0) + 0.03 && got >= bound.min(0.0) - 0.03,
            "t = {t}: {got} vs {bound}"
        );
    }
    assert!(at(1e-3) < held(1e-3) && at(5e-3).abs() < 0.02);
}
