//! Benchmarks at the shipped tolerances: 100 s of `static-hold` (drum held, 1 m / 0.1 Hz heave)
//! and 100 s of the coupled hydro-mechanical plant under an open-loop valve command (±0.2 every
//! 5 s), for 3 and 13 sheaves. Run: `cargo bench -p ahc`. Before timing, each case prints its
//! real-time factor and solver counters, and the coupled plant is also run with explicit DOPRI5
//! to show why the implicit method is the default.

use ahc::params::{Method, Params};
use ahc::scenario::drive_step::{self, CommandProfile};
use ahc::scenario::static_hold;
use ahc::sim::RunStats;

fn report(name: &str, s: &RunStats) {
    let st = s.solver;
    eprintln!(
        "{name}: {:.0}x real time, {} steps ({} rejected), {} rhs, {} Jacobians, {} LU",
        s.real_time_factor,
        st.steps,
        st.rejected_steps,
        st.rhs_evaluations,
        st.jacobian_evaluations,
        st.lu_decompositions
    );
}

fn coupled(p: &Params, n: u32) -> drive_step::Summary {
    drive_step::run(p, n, 100.0, &CommandProfile::square(0.2, 5.0, 100.0))
        .expect("coupled plant runs")
        .1
}

fn main() {
    let p = Params::default();
    for n in [3, 13] {
        report(
            &format!("static-hold n={n}"),
            &static_hold::run(&p, n, 100.0)
                .expect("static-hold runs")
                .1
                .solver,
        );
        report(&format!("coupled n={n} sdirk3"), &coupled(&p, n).solver);
        let mut explicit = p.clone();
        explicit.solver.method = Method::Dopri5;
        report(
            &format!("coupled n={n} dopri5"),
            &coupled(&explicit, n).solver,
        );
    }
    divan::main();
}

#[divan::bench(args = [3, 13], sample_count = 20)]
fn static_hold_100s(n: u32) -> f64 {
    let (_, s) =
        static_hold::run(&Params::default(), divan::black_box(n), 100.0).expect("static-hold runs");
    s.payload_peak_to_peak_m
}

#[divan::bench(args = [3, 13], sample_count = 10)]
fn coupled_plant_100s(n: u32) -> f64 {
    coupled(&Params::default(), divan::black_box(n)).max_pressure_difference_pa
}
