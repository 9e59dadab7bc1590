//! Helpers the library's integration tests share.

use ahc::environment::RigMotion;
use ahc::params::Params;
use ahc::plant::Plant;

/// `plant` from `y0` to `t_end` under `p`'s solver and rig motion, the valve shut, `visit`ing
/// `(t, y)` every `every` s.
pub fn integrate(
    p: &Params,
    plant: &Plant,
    y0: &[f64],
    t_end: f64,
    every: f64,
    mut visit: impl FnMut(f64, &[f64]),
) {
    let mut motion = RigMotion::from_params(p).unwrap();
    let mut driven = ahc::plant::Driven {
        plant,
        valve_command: 0.0,
        motion: &mut motion,
    };
    ahc::sim::run(
        &mut driven,
        ahc::sim::stepper(&p.solver).as_mut(),
        &mut ahc::sim::NoEvents,
        0.0,
        y0,
        t_end,
        ahc::sim::Output::every(every),
        |t, y, _, _| {
            visit(t, y);
            Ok(())
        },
    )
    .unwrap();
}
