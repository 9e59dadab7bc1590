//! The lift line and the payload at depth (docs/model.md §13) against analytic results: statics,
//! the axial natural frequency of a line with an end mass, energy, flotation.

// Index loops mirror the matrix algebra of the eigenvalue check.
#![allow(clippy::needless_range_loop)]

use ahc::mechanics::hydro::{PayloadHydro, Water};
use ahc::mechanics::{Lift, Rig};
use ahc::params::Params;
use ahc::plant::{Inputs, Plant};
use ahc::sim::{self, NoEvents, OdeSystem, Output};

/// The example of docs/model.md §13.1: a 100 t payload with 50 t of added mass on a 76 mm rope
/// (μ = 25 kg/m, EA = 2.7e8 N) of `length_m`, `elements` of them (0: the default length).
fn deep(length_m: f64, elements: u32) -> Params {
    let mut p = Params::default();
    p.payload.mass_kg = 100e3;
    p.payload.volume_m3 = 12.5;
    p.payload.added_mass_coefficient = 50e3 / (p.environment.water_density_kg_m3 * 12.5);
    p.payload.height_m = 2.5;
    p.line.length_m = length_m;
    p.line.elements = elements;
    p.line.diameter_m = 0.076;
    p.line.mass_per_length_kg_m = 25.0;
    p.line.axial_stiffness_n = 2.7e8;
    p.environment.water_depth_m = length_m + 500.0;
    p
}

/// No losses, everything under water: the hook 100 m down.
fn lossless(mut p: Params) -> Params {
    p.line.damping_time_s = 0.0;
    p.line.tangential_drag_coefficient = 0.0;
    p.payload.drag_coefficient = 0.0;
    p.environment.hook_height_m = -100.0;
    p
}

fn lift(p: &Params) -> Lift {
    Lift::new(p).unwrap().expect("a line")
}

/// Source: static equilibrium. Entirely under water, every element carries exactly the wet
/// weight below it: the payload's `M g − ρ g V` and `K − i + ½` elements of `(μ − ρ A) g ℓ`
/// (to 1e-12 relative), and the rest elevations step down by `ℓ + T/k`. With the hook in air,
/// the whole plant at its rest state — drum, sheaves, block, nodes, payload — is in force
/// balance: every acceleration within 1e-9 m/s².
#[test]
fn every_element_carries_the_wet_weight_below_it() {
    let p = lossless(deep(1000.0, 20));
    let l = lift(&p);
    let wet_element = l.line.element_weight - l.line.element_buoyancy;
    let payload = l.payload.submerged_weight(1.0);
    for i in 1..=20 {
        let below = payload + (20.0 - i as f64 + 0.5) * wet_element;
        let t = l.static_tension[i - 1];
        assert!(
            (t / below - 1.0).abs() < 1e-12,
            "element {i}: {t} vs {below}"
        );
        let step = l.rest[i - 1] - l.rest[i];
        let expected = l.line.element_length + t / l.line.stiffness;
        assert!((step - expected).abs() < 1e-9, "element {i}");
    }
    let mut in_air = deep(1000.0, 20);
    in_air.environment.hook_height_m = 10.0;
    let plant = Plant::hydraulic(&in_air, 7).unwrap();
    let y = plant.equilibrium();
    let mut dy = vec![0.0; y.len()];
    let inputs = Inputs::default();
    plant.equations(0.0, &y, &inputs, &mut dy);
    let worst = dy[plant.dim() / 2..plant.hydraulic_index().unwrap()]
        .iter()
        .fold(0.0f64, |w, a| w.max(a.abs()));
    assert!(worst < 1e-9, "largest acceleration at rest {worst:e}");
    assert_eq!(plant.payload_index(), plant.hook_index() + 20);
}

/// The root of `(βL) tan(βL) = μL / M_eff` in `(0, π/2)` by bisection, as `ω` [rad/s].
fn exact_frequency(length_m: f64, mu: f64, ea: f64, m_eff: f64) -> f64 {
    let ratio = mu * length_m / m_eff;
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2 - 1e-12);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid * mid.tan() < ratio {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo / (length_m * (mu / ea).sqrt())
}

/// Lowest angular frequency of the line with the hook held: the Jacobian `A = ∂ü/∂u` of the
/// line's own equations at rest, by central differences, and the smallest eigenvalue of `−A`
/// by inverse iteration (the chain's `M⁻¹K`).
fn lumped_frequency(l: &Lift) -> f64 {
    let k = l.nodes();
    let accel = |u: &[f64]| {
        let mut a = vec![0.0; k];
        l.evaluate(0.0, (0.0, 0.0), (u, &vec![0.0; k]), None, &mut a);
        a
    };
    let h = 1e-4;
    let mut jac = vec![vec![0.0; k]; k];
    for j in 0..k {
        let (mut up, mut down) = (vec![0.0; k], vec![0.0; k]);
        up[j] = h;
        down[j] = -h;
        let (a, b) = (accel(&up), accel(&down));
        for i in 0..k {
            jac[i][j] = -(a[i] - b[i]) / (2.0 * h);
        }
    }
    // Inverse iteration on −A: solve (−A) x_{n+1} = x_n by Gaussian elimination.
    let solve = |b: &[f64]| {
        let mut m: Vec<Vec<f64>> = jac.to_vec();
        let mut x = b.to_vec();
        for c in 0..k {
            let p = (c..k)
                .max_by(|r, s| m[*r][c].abs().total_cmp(&m[*s][c].abs()))
                .unwrap();
            m.swap(c, p);
            x.swap(c, p);
            for r in c + 1..k {
                let f = m[r][c] / m[c][c];
                for q in c..k {
                    m[r][q] -= f * m[c][q];
                }
                x[r] -= f * x[c];
            }
        }
        for c in (0..k).rev() {
            let s: f64 = (c + 1..k).map(|q| m[c][q] * x[q]).sum();
            x[c] = (x[c] - s) / m[c][c];
        }
        x
    };
    let mut v = vec![1.0; k];
    let mut lambda = 0.0;
    for _ in 0..500 {
        let w = solve(&v);
        let norm = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        let next: Vec<f64> = w.iter().map(|x| x / norm).collect();
        let product: Vec<f64> = (0..k)
            .map(|i| (0..k).map(|j| jac[i][j] * next[j]).sum())
            .collect();
        lambda = next.iter().zip(&product).map(|(a, b)| a * b).sum();
        v = next;
    }
    lambda.sqrt()
}

/// Source: the axial vibration of a bar with an end mass (a line of mass μL and stiffness EA
/// carrying `M_eff = M + A33` at its end, the other end held): `(βL) tan(βL) = μL / M_eff`,
/// `β = ω √(μ/EA)`. The lumped line's fundamental frequency, from its own equations, is within
/// 1 % of the root with 10 elements and 0.1 % with 40, at 100, 1,000 and 3,000 m; its period
/// is about Rayleigh's `2π √((M_eff + μL/3) L / EA)`: 4.8 s at 1,000 m and 8.8 s at 3,000 m.
#[test]
fn the_lines_fundamental_frequency_is_the_end_mass_bars() {
    for length in [100.0, 1000.0, 3000.0] {
        let exact = exact_frequency(length, 25.0, 2.7e8, 150e3);
        for (elements, tolerance) in [(10, 0.01), (40, 0.001)] {
            let l = lift(&lossless(deep(length, elements)));
            let lumped = lumped_frequency(&l);
            // The model's own routine agrees with this check's dense one.
            let own = 2.0 * std::f64::consts::PI / l.lumped_period();
            assert!((own / lumped - 1.0).abs() < 1e-9, "{own} vs {lumped}");
            let error = lumped / exact - 1.0;
            eprintln!(
                "{length} m, {elements} elements: T = {:.4} s (exact {:.4} s, {error:+.2e})",
                2.0 * std::f64::consts::PI / lumped,
                2.0 * std::f64::consts::PI / exact
            );
            assert!(
                error.abs() < tolerance,
                "{length} m, {elements}: {error:+e}"
            );
        }
        let rayleigh =
            2.0 * std::f64::consts::PI * ((150e3 + 25.0 * length / 3.0) * length / 2.7e8).sqrt();
        let period = 2.0 * std::f64::consts::PI / exact;
        assert!(
            (period / rayleigh - 1.0).abs() < 0.01,
            "{length}: {period} vs {rayleigh}"
        );
    }
    let period = |l: f64| 2.0 * std::f64::consts::PI / exact_frequency(l, 25.0, 2.7e8, 150e3);
    assert!((period(1000.0) - 4.8).abs() < 0.05 && (period(3000.0) - 8.8).abs() < 0.1);
    let library = ahc::mechanics::line::fundamental_period(1000.0, 25.0, 2.7e8, 150e3);
    assert!((library / period(1000.0) - 1.0).abs() < 1e-9);
}

/// The line alone with the hook held, stepped like the plant.
struct HookHeld(Lift);

impl OdeSystem for HookHeld {
    fn dim(&self) -> usize {
        2 * self.0.nodes()
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let k = self.0.nodes();
        let (u, ud) = y.split_at(k);
        let (rates, accel) = dy.split_at_mut(k);
        self.0.evaluate(t, (0.0, 0.0), (u, ud), None, accel);
        rates.copy_from_slice(ud);
    }
}

/// Source: energy conservation. Without damping and drag, fully submerged in still water, the
/// line released 0.5 m above its rest state keeps its kinetic, strain and potential energy to
/// 1e-6 of the excitation over 60 s (DOPRI5 at 1e-10).
#[test]
fn a_lossless_line_keeps_its_energy() {
    let l = lift(&lossless(deep(1000.0, 10)));
    let k = l.nodes();
    let mut y = vec![0.0; 2 * k];
    for i in 0..k {
        y[i] = 0.5 * (i + 1) as f64 / k as f64;
    }
    let energy = |l: &Lift, y: &[f64]| l.energy(0.0, y.split_at(k));
    let (e0, rest) = (energy(&l, &y), energy(&l, &vec![0.0; 2 * k]));
    let excitation = e0 - rest;
    assert!(excitation > 1e3, "{excitation} J");
    let mut sys = HookHeld(l);
    let mut worst: f64 = 0.0;
    let mut stepper = sim::Dopri5::new(1e-10, 1e-12, 0.1);
    sim::run(
        &mut sys,
        &mut stepper,
        &mut NoEvents,
        0.0,
        &y,
        60.0,
        Output::every(0.05),
        |_, y, sys, _| {
            worst = worst.max((energy(&sys.0, y) - e0).abs());
            Ok(())
        },
    )
    .unwrap();
    eprintln!(
        "energy drift {:.2e} of the {excitation:.0} J excitation",
        worst / excitation
    );
    assert!(worst / excitation < 1e-6, "{:.2e}", worst / excitation);
}

/// Source: Archimedes. A payload lighter than the water it displaces, on a slack line, floats
/// where its buoyancy carries its weight, submerged share `M / (ρ V)`: there the net force is
/// zero (to 1e-12 of the weight); dropped from 1 m above the water, it oscillates about that
/// depth and, over its last 100 s of 400, averages within 1 % of it.
#[test]
fn a_buoyant_payload_floats_where_buoyancy_balances() {
    let mut p = Params::default();
    p.payload.mass_kg = 6e3;
    p.payload.volume_m3 = 10.0;
    p.payload.height_m = 2.0;
    p.payload.area_m2 = 5.0;
    let h = PayloadHydro::new(&p);
    let still = Water::default();
    let share = 6e3 / (1027.0 * 10.0);
    let floating_top = h.height * (1.0 - share);
    let at_rest = h.immersion(floating_top, 0.0, &still);
    let net = h.force(&at_rest, h.height - floating_top, 0.0, &still);
    assert!(net.abs() < 1e-12 * h.mass * h.g, "{net}");
    let (mut z, mut v) = (h.height + 1.0, 0.0);
    let dt = 1e-3;
    let mut late = Vec::new();
    for step in 0..400_000 {
        let im = h.immersion(z, v, &still);
        let a = h.force(&im, h.height - z, v, &still) / h.inertia(&im);
        v += a * dt;
        z += v * dt;
        if step >= 300_000 {
            late.push(h.immersion(z, 0.0, &still).submerged);
        }
    }
    let mean = late.iter().sum::<f64>() / late.len() as f64;
    assert!((mean / share - 1.0).abs() < 0.01, "{mean} vs {share}");
}

/// Bad input: a line so long that the payload would rest below the seabed names
/// `line.length_m` and the longest line that fits; a payload that floats names its volume.
#[test]
fn a_line_too_long_or_a_floating_payload_is_refused() {
    let mut p = deep(3000.0, 0);
    p.environment.water_depth_m = 2000.0;
    let e = Rig::new(&p, 7).unwrap_err().to_string();
    assert!(e.contains("line.length_m") && e.contains("at most"), "{e}");
    let mut floating = deep(1000.0, 0);
    floating.payload.volume_m3 = 200.0;
    let e = Rig::new(&floating, 7).unwrap_err().to_string();
    assert!(e.contains("payload.volume_m3"), "{e}");
}
