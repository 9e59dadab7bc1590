//! Run a plant from an initial state, every output sample into a sink or kept.

use super::sink::{Keep, Sink};
use crate::environment::RigMotion;
use crate::params::Solver;
use crate::plant::{Driven, Plant, Sample};
use crate::sim::{self, NoEvents, RunStats, Schedule};
use crate::{Error, Result};

/// Payload excursion beyond which a run is declared diverging [m].
const DIVERGENCE_LIMIT_M: f64 = 1e3;

/// Stop a run whose payload left ±1 km (or stopped being a number), with the time and reason.
pub(crate) fn check_divergence(s: &Sample) -> Result<()> {
    if s.payload.abs() <= DIVERGENCE_LIMIT_M {
        return Ok(());
    }
    Err(Error::SolverFailed {
        t: s.t,
        reason: format!("payload at {:.1} m: simulation diverges", s.payload),
    })
}

/// Samples of one run and the solver's work.
#[derive(Debug, Clone)]
pub struct Recording {
    pub samples: Vec<Sample>,
    pub stats: RunStats,
}

/// Integrate `plant` in the rig motion `motion` from `y0` for `duration_s` with the configured
/// solver and the valve closed, recording at the configured output interval. Stops with the
/// time and reason if the payload runs away.
pub fn simulate(
    plant: &Plant,
    motion: &mut RigMotion,
    y0: &[f64],
    settings: &Solver,
    duration_s: f64,
) -> Result<Recording> {
    simulate_with(plant, motion, y0, settings, duration_s, &mut NoEvents)
}

/// [`simulate`] with discrete inputs (command breakpoints) that the schedule sets.
pub fn simulate_with(
    plant: &Plant,
    motion: &mut RigMotion,
    y0: &[f64],
    settings: &Solver,
    duration_s: f64,
    schedule: &mut impl for<'a> Schedule<Driven<'a>>,
) -> Result<Recording> {
    check_duration(duration_s)?;
    sim::check_kept(duration_s, settings.output_interval_s)?;
    let mut keep = Keep::all(settings.output(duration_s).samples(duration_s));
    let stats = simulate_into(plant, motion, y0, settings, duration_s, schedule, &mut keep)?;
    Ok(Recording {
        samples: keep.samples,
        stats,
    })
}

/// A run's length: finite and positive.
fn check_duration(duration_s: f64) -> Result<()> {
    if !(duration_s.is_finite() && duration_s > 0.0) {
        return Err(Error::invalid("duration", duration_s, "> 0 s"));
    }
    Ok(())
}

/// [`simulate_with`] with every output sample handed to `sink` as it is produced, none kept.
pub fn simulate_into(
    plant: &Plant,
    motion: &mut RigMotion,
    y0: &[f64],
    settings: &Solver,
    duration_s: f64,
    schedule: &mut impl for<'a> Schedule<Driven<'a>>,
    sink: &mut dyn Sink,
) -> Result<RunStats> {
    check_duration(duration_s)?;
    let settings = settings.resolved(false);
    let mut stepper = sim::stepper(&settings);
    let output = settings.output(duration_s);
    let mut driven = Driven {
        plant,
        valve_command: 0.0,
        motion,
    };
    sim::run(
        &mut driven,
        stepper.as_mut(),
        schedule,
        0.0,
        y0,
        duration_s,
        output,
        |t, y, driven, _| {
            let s = driven.sample(t, y);
            check_divergence(&s)?;
            sink.push(&s)
        },
    )
}
