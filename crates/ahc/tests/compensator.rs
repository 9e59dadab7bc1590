//! Physics checks of the passive compensator at the crown (docs/model.md §15.1–15.2), each
//! against an analytic result or a balance the model must close.

use ahc::environment::RigMotion;
use ahc::params::{CompensatorKind, Params};
use ahc::plant::{DrumDrive, Inputs, Plant};
use ahc::sim::Method;
use std::f64::consts::PI;

mod shared;
use shared::integrate;

/// The passive family on the paper's rig, drum held.
fn passive() -> Params {
    let mut p = Params::default();
    p.compensator.kind = CompensatorKind::Passive;
    p
}

/// Without wire damping, bearing friction, drag, seal friction or orifice.
fn lossless(mut p: Params) -> Params {
    p.wire.damping_time_s = 0.0;
    p.sheave.bearing_friction = 0.0;
    p.payload.drag_coefficient = 0.0;
    p.compensator.seal_friction_share = 0.0;
    p.compensator.orifice_drop_bar = 0.0;
    p.solver.method = Method::Dopri5;
    p.solver.rel_tol = 1e-10;
    p.solver.abs_tol = 1e-12;
    p
}

/// Source: docs/model.md §15.2. At rest the gas at mid-stroke carries the crown's load
/// exactly: every acceleration of the equilibrium vanishes (to 1e-9 g), the stroke sits at
/// S/2, and the gas force equals the falls' upper-end tensions plus the crown's weight.
#[test]
fn the_gas_at_mid_stroke_carries_the_static_load() {
    for n in [3, 7, 13] {
        let mut p = passive();
        p.heave.amplitude_m = 0.0;
        let plant = Plant::new(&p, n, DrumDrive::Held).unwrap();
        let c = plant.rig.compensator.as_ref().unwrap();
        let i = plant.compensator_index().unwrap();
        let y = plant.equilibrium();
        assert_eq!(y[i], 0.5 * p.compensator.stroke_m);
        let duty = plant.rig.crown_duty(c.mass);
        let g = p.environment.gravity_m_s2;
        let statics: Vec<f64> = plant.rig.static_spring_forces().unwrap();
        let carried = plant.rig.crown_pull(&statics) + c.mass * g;
        assert!((carried - duty.load).abs() < 1e-9 * duty.load);
        assert!((c.spring_force(y[i]) - duty.load).abs() < 1e-9 * duty.load);
        let mut dy = vec![0.0; plant.dim()];
        plant.equations(0.0, &y, &Inputs::default(), &mut dy);
        let worst = dy.iter().fold(0.0_f64, |w, a| w.max(a.abs()));
        assert!(worst < 1e-9 * g, "n = {n}: largest rate {worst:e}");
    }
}

/// Source: the polytropic law, `k = n_c n p A_c² / V` at mid-stroke. The crown's stiffness from
/// the plant's own equations (a 1 mm stroke either side, the wire and payload held in place)
/// equals it to 1e-6.
#[test]
fn small_motion_stiffness_is_n_p_a_squared_over_v() {
    let mut p = passive();
    p.heave.amplitude_m = 0.0;
    p.compensator.cylinders = 3;
    let plant = Plant::new(&p, 5, DrumDrive::Held).unwrap();
    let c = plant.rig.compensator.as_ref().unwrap();
    let i = plant.compensator_index().unwrap();
    let m = plant.dim();
    let accel = |dy_c: f64| {
        let mut y = plant.equilibrium();
        y[i] += dy_c;
        // The payload follows the crown, so the falls keep their length.
        y[plant.payload_index()] -= dy_c;
        let mut dy = vec![0.0; m];
        plant.equations(0.0, &y, &Inputs::default(), &mut dy);
        dy[m / 2 + i]
    };
    let h = 1e-3;
    let k = -c.mass * (accel(h) - accel(-h)) / (2.0 * h);
    let mid = 0.5 * c.stroke;
    let v = c.gas_volume - c.area * mid;
    let expected = c.cylinders * c.exponent * c.gas_pressure(mid) * c.area * c.area / v;
    assert!((k - expected).abs() < 1e-6 * expected, "{k} vs {expected}");
    assert!((c.stiffness(mid) - expected).abs() < 1e-12 * expected);
}

/// Upward zero crossings of `x − x̄`, interpolated.
fn crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    (1..x.len())
        .filter(|&i| x[i - 1] - mean < 0.0 && x[i] - mean >= 0.0)
        .map(|i| {
            let (a, b) = (x[i - 1] - mean, x[i] - mean);
            t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a)
        })
        .collect()
}

/// Source: docs/model.md §15.2, `T = 2π sqrt(M_eff / k)`. Lossless, in still water, the load
/// set moving at 5 cm/s with the crown swings on the gas spring at the exact lower mode of
/// crown and payload on gas and wire within 1 %, and, where the gas is under 1 % of the
/// wire's stiffness (the default 30 s), at the designed period within 1 %. At 5 s the wire in
/// series is a tenth of the gas spring's compliance and lengthens the period by 5 %.
#[test]
fn the_load_swings_at_the_designed_period() {
    for period in [5.0, 30.0] {
        let mut p = lossless(passive());
        p.heave.amplitude_m = 0.0;
        p.compensator.spring_period_s = period;
        let plant = Plant::new(&p, 3, DrumDrive::Held).unwrap();
        let c = plant.rig.compensator.as_ref().unwrap();
        let duty = plant.rig.crown_duty(c.mass);
        let expected = 2.0 * PI * (duty.moving_mass / c.stiffness(c.rest_stroke())).sqrt();
        assert!((expected - period).abs() < 1e-9 * period);
        let (m, i) = (plant.dim() / 2, plant.compensator_index().unwrap());
        let mut y0 = plant.equilibrium();
        let v = 0.05;
        y0[m + i] = -v;
        y0[m + plant.payload_index()] = v;
        let (mut t, mut x) = (vec![], vec![]);
        integrate(&p, &plant, &y0, 4.2 * period, period / 500.0, |ti, y| {
            t.push(ti);
            x.push(y[plant.payload_index()]);
        });
        let ups = crossings(&t, &x);
        let measured = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
        // The exact lower mode of crown (on the gas) and payload (on the wire, stiffness
        // m_c / τ², Rig::payload_compliance_s2).
        let (m1, m2) = (c.mass, plant.rig.payload_mass);
        let (kg, kw) = (
            c.stiffness(c.rest_stroke()),
            m2 / plant.rig.payload_compliance_s2(),
        );
        let (a, b) = (m1 * m2, m1 * kw + m2 * (kg + kw));
        let omega2 = (b - (b * b - 4.0 * a * kg * kw).sqrt()) / (2.0 * a);
        let two_mass = 2.0 * PI / omega2.sqrt();
        eprintln!("designed {period} s, two-mass {two_mass:.4} s, measured {measured:.4} s");
        assert!(ups.len() >= 4);
        assert!(
            (measured - two_mass).abs() < 0.01 * two_mass,
            "two-mass {two_mass} s, swings at {measured} s"
        );
        if kg < 0.01 * kw {
            assert!(
                (measured - period).abs() < 0.01 * period,
                "designed {period} s, swings at {measured} s"
            );
        }
    }
}

/// Energy over a run: `E` with the crown's motion absolute, the rig's work through the
/// cylinders `∫ F_cyl ż dt` and the heat in orifices and seals `∫ F_loss ẏ_c dt` (trapezoids).
struct Balance {
    change: f64,
    rig_work: f64,
    heat: f64,
    scale: f64,
}

fn balance(p: &Params, sheaves: u32, t_end: f64) -> Balance {
    let plant = Plant::new(p, sheaves, DrumDrive::Held).unwrap();
    let c = plant.rig.compensator.clone().unwrap();
    let (m, i) = (plant.dim() / 2, plant.compensator_index().unwrap());
    let mut motion = RigMotion::from_params(p).unwrap();
    let y0 = plant.initial_state(motion.at(0.0));
    let energy = |y: &[f64], zd: f64| {
        let (_, rate) = plant.crown_offset(y);
        plant.mechanical_energy(y) + 0.5 * c.mass * ((zd + rate).powi(2) - rate * rate)
    };
    let powers = |y: &[f64], zd: f64| {
        let (stroke, rate) = (y[i], y[m + i]);
        let losses = c.losses(rate).total();
        let cylinder = c.spring_force(stroke) + c.stop_force(stroke) + losses;
        (cylinder * zd, losses * rate)
    };
    let e0 = energy(&y0, motion.at(0.0).zd);
    let (mut last, mut work, mut heat, mut e_end, mut scale) =
        (None, 0.0_f64, 0.0_f64, e0, 0.0_f64);
    // The wire's fast modes ripple the power: trapezoids of 0.25 ms hold its integral to
    // 1e-7 where 1 ms left 3.5e-6.
    let mut rig = RigMotion::from_params(p).unwrap();
    integrate(p, &plant, &y0, t_end, 2.5e-4, |t, y| {
        let zd = rig.at(t).zd;
        let (pin, loss) = powers(y, zd);
        if let Some((t0, pin0, loss0)) = last {
            let dt: f64 = t - t0;
            work += 0.5 * dt * (pin + pin0);
            heat += 0.5 * dt * (loss + loss0);
        }
        scale = scale.max(work.abs());
        last = Some((t, pin, loss));
        e_end = energy(y, zd);
    });
    Balance {
        change: e_end - e0,
        rig_work: work,
        heat,
        scale,
    }
}

/// Source: energy conservation (docs/model.md §15.1). Lossless, under the paper's heave
/// (1 m, 10 s), over one heave period the energy change equals the rig's work through the
/// cylinders to 1e-6 of the work exchanged (DOPRI5 at 1e-10; trapezoids of 0.25 ms).
#[test]
fn without_losses_the_compensator_conserves_energy_over_a_heave_period() {
    let p = lossless(passive());
    for n in [3, 7] {
        let b = balance(&p, n, 10.0);
        let error = (b.change - b.rig_work).abs() / b.scale;
        eprintln!(
            "n = {n}: ΔE {:.1} J, rig work {:.1} J, heat {:.2e} J, error {error:.1e}",
            b.change, b.rig_work, b.heat
        );
        assert_eq!(b.heat, 0.0);
        assert!(b.scale > 1e4, "the heave exchanges {} J", b.scale);
        assert!(error < 1e-6, "n = {n}: balance off by {error:e}");
    }
}

/// Source: the work of the resisting forces, `∫ F ẏ_c dt` (docs/model.md §15.1). With the
/// orifice and the seal friction on (the wire still lossless) over three heave periods, the
/// rig's work less the energy change is the heat, to 1e-5 of the heat, and the heat is a
/// visible share of the work exchanged.
#[test]
fn with_losses_the_heat_is_the_integral_of_force_times_speed() {
    let mut p = lossless(passive());
    p.compensator.seal_friction_share = 0.02;
    p.compensator.orifice_drop_bar = 5.0;
    // The seals' tanh is steep: an implicit method steps it.
    p.solver.method = Method::Esdirk4;
    p.solver.rel_tol = 1e-9;
    p.solver.abs_tol = 1e-11;
    let b = balance(&p, 3, 30.0);
    let heat = b.rig_work - b.change;
    eprintln!(
        "heat {:.1} J from the forces, {heat:.1} J from the balance, work exchanged {:.0} J",
        b.heat, b.scale
    );
    assert!(b.heat > 1e-3 * b.scale, "heat {} J", b.heat);
    assert!((heat - b.heat).abs() < 1e-5 * b.heat);
}

/// Bad input (docs/model.md §15.2): a stroke shorter than the design heave and a gas exponent
/// outside [1, 1.4] are refused naming key, value and range.
#[test]
fn bad_compensator_input_names_key_value_and_range() {
    let short = ahc::params::from_toml_str("[compensator]\nkind = \"passive\"\nstroke_m = 1.5\n");
    let e = short.unwrap_err().to_string();
    assert!(
        e.contains("compensator.stroke_m") && e.contains("1.5") && e.contains(">= "),
        "{e}"
    );
    let gas = ahc::params::from_toml_str("[compensator]\ngas_exponent = 1.6\n");
    let e = gas.unwrap_err().to_string();
    assert!(
        e.contains("compensator.gas_exponent")
            && e.contains("1.6")
            && e.contains("1 <= value <= 1.4"),
        "{e}"
    );
}

/// A family sweep of [`ahc::design::families`]: efficiency against amplitude or period.
type Sweep = fn(
    &Params,
    &ahc::design::catalog::Catalog,
    u32,
    &[CompensatorKind],
    &[f64],
) -> Vec<ahc::design::families::FamilyPoint>;

/// `sweep` for the passive family on 7 sheaves: its LC1 efficiencies at `xs`.
fn passive_efficiency(sweep: Sweep, p: &Params, xs: &[f64]) -> Vec<f64> {
    let cat = ahc::design::catalog::Catalog::embedded();
    sweep(p, &cat, 7, &[CompensatorKind::Passive], xs)
        .iter()
        .map(|q| q.compensation_efficiency.clone().unwrap())
        .collect()
}

/// Source: docs/model.md §15.5, explained, not fitted. On the paper's 7-sheave rig under
/// its 10 s heave, the passive family without seal friction and orifice moves the payload by
/// the undamped gas spring's transmissibility, `1/((T/T_w)² − 1)` = 1/8 for the 30 s spring
/// (η = 87.5 % within 0.5 points, at 1 and 5 m). With the default seals and orifice η rises
/// with the amplitude, from nothing at 0.5 m, where the payload's inertia force
/// `M_eff A ω²` barely reaches the seals' breakaway force, to over 50 % at 2 m: the seals'
/// Coulomb force holds back a fixed force, a large share of small motions and a small one of
/// large motions.
#[test]
fn passive_efficiency_rises_with_the_heave_amplitude() {
    let run = |p: &Params, amplitudes: &[f64]| {
        passive_efficiency(
            ahc::design::families::efficiency_by_amplitude,
            p,
            amplitudes,
        )
    };
    let mut ideal = Params::default();
    ideal.compensator.seal_friction_share = 0.0;
    ideal.compensator.orifice_drop_bar = 0.0;
    let bound = 1.0 - 1.0 / ((30.0_f64 / 10.0).powi(2) - 1.0);
    let eta = run(&ideal, &[1.0, 5.0]);
    eprintln!("lossless passive η at 1, 5 m: {eta:?} (bound {bound})");
    assert!(eta.iter().all(|e| (e - bound).abs() < 0.005), "{eta:?}");
    let amplitudes = [0.5, 1.0, 2.0];
    let eta = run(&Params::default(), &amplitudes);
    eprintln!("passive η at {amplitudes:?} m: {eta:?}");
    assert!(eta[0].abs() < 0.05, "{eta:?}");
    assert!(eta.windows(2).all(|w| w[1] > w[0] + 0.1), "{eta:?}");
    assert!(eta[2] > 0.5 && eta[2] < bound, "{eta:?}");
}

/// Source: docs/model.md §15.5. Across the wave band at ±1 m, the lossless passive family
/// moves the payload by the gas spring's transmissibility at every period:
/// `η = 1 − 1/((T_s/T)² − 1)` within 1 point at 6 s (95.8 %) and 15 s (66.7 %). With the
/// default seals and orifice η falls as the period grows, and stays below that bound: the
/// payload's inertia force `M_eff A ω²` against the seals' fixed breakaway force shrinks with
/// the square of the frequency.
#[test]
fn passive_efficiency_falls_as_the_heave_period_nears_the_springs() {
    let run = |p: &Params, periods: &[f64]| {
        passive_efficiency(ahc::design::families::efficiency_by_period, p, periods)
    };
    let bound = |t: f64| 1.0 - 1.0 / ((30.0 / t).powi(2) - 1.0);
    let mut ideal = Params::default();
    ideal.compensator.seal_friction_share = 0.0;
    ideal.compensator.orifice_drop_bar = 0.0;
    let periods = [6.0, 15.0];
    let eta = run(&ideal, &periods);
    eprintln!("lossless passive η at {periods:?} s: {eta:?}");
    for (e, t) in eta.iter().zip(periods) {
        assert!(
            (e - bound(t)).abs() < 0.01,
            "{t} s: {e} against {}",
            bound(t)
        );
    }
    let periods = [5.0, 10.0, 15.0];
    let eta = run(&Params::default(), &periods);
    eprintln!("passive η at {periods:?} s: {eta:?}");
    assert!(eta.windows(2).all(|w| w[1] < w[0] - 0.1), "{eta:?}");
    assert!(
        eta.iter().zip(periods).all(|(e, t)| *e < bound(t)),
        "{eta:?}"
    );
}
