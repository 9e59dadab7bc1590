//! 100 s of `static-hold` (drum held, 1 m / 0.1 Hz heave) at the shipped tolerances.
//! Run: `cargo bench -p ahc`. Each run also prints the real-time factor and solver counters.

use ahc::params::Params;
use ahc::scenario::static_hold;

fn main() {
    for n in [3, 13] {
        let (_, s) = static_hold::run(&Params::default(), n, 100.0).expect("static-hold runs");
        let st = s.solver.solver;
        eprintln!(
            "static-hold n={n}: {:.0}x real time, {} steps ({} rejected), {} rhs, {} Jacobians, {} LU",
            s.solver.real_time_factor,
            st.steps,
            st.rejected_steps,
            st.rhs_evaluations,
            st.jacobian_evaluations,
            st.lu_decompositions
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
