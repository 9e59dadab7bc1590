//! Gain tuning (`ahc tune`): Nelder–Mead (argmin) over the logarithms of the three cascade gains,
//! maximizing LC1 compensation efficiency subject to every LC1 requirement (actuator limits:
//! stroke, pressure, cavitation) and a stability margin: with all three gains doubled
//! (6 dB gain margin) the loop must still pass LC1.

use crate::control::cascade::{Cascade, Gains};
use crate::params::{ControlMode, GainSource, Params};
use crate::plant::Plant;
use crate::scenario::load_case::{self, LoadCase};
use crate::watch::{self, Watch};
use crate::{Error, Result};
use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Executor, KV, State};
use argmin::solver::neldermead::NelderMead;
use serde::Serialize;
use std::sync::Arc;

/// Result of a tuning run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tuned {
    pub sheaves: u32,
    pub derived: Gains,
    pub derived_efficiency: f64,
    pub tuned: Gains,
    pub tuned_efficiency: f64,
    /// LC1 efficiency with the tuned gains doubled (the 6 dB margin check).
    pub doubled_gain_efficiency: f64,
    /// LC1 runs the search took.
    pub evaluations: u64,
}

struct Problem<'a> {
    p: &'a Params,
    sheaves: u32,
    duration_s: f64,
    runs: &'a std::cell::Cell<u64>,
}

impl Problem<'_> {
    fn params_with(&self, g: &Gains) -> Params {
        let mut q = self.p.clone();
        q.controller.mode = ControlMode::Continuous;
        q.controller.gains = GainSource::Manual;
        q.controller.position_gain_1_s = g.position_gain_1_s;
        q.controller.speed_loop_gain = g.speed_loop_gain;
        q.controller.speed_integral_time_s = g.speed_integral_time_s;
        q
    }

    /// LC1 efficiency, and whether every requirement passed; a run that fails counts as the
    /// worst gains, one the caller stopped ends the search.
    fn evaluate(&self, g: &Gains) -> Result<(f64, bool)> {
        self.runs.set(self.runs.get() + 1);
        match load_case::summary(
            &self.params_with(g),
            self.sheaves,
            LoadCase::Heave,
            Some(self.duration_s),
        ) {
            Ok(s) => Ok((s.efficiency_or_zero(), s.passed())),
            Err(e @ Error::Stopped { .. }) => Err(e),
            Err(_) => Ok((f64::NEG_INFINITY, false)),
        }
    }

    fn gains(&self, x: &[f64]) -> Gains {
        Gains {
            position_gain_1_s: x[0].exp(),
            speed_loop_gain: x[1].exp(),
            speed_integral_time_s: x[2].exp(),
            anti_windup_time_s: self.p.controller.anti_windup_time_s,
        }
    }
}

fn doubled(g: &Gains) -> Gains {
    Gains {
        position_gain_1_s: 2.0 * g.position_gain_1_s,
        speed_loop_gain: 2.0 * g.speed_loop_gain,
        speed_integral_time_s: 0.5 * g.speed_integral_time_s,
        ..*g
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Self::Param) -> std::result::Result<f64, argmin::core::Error> {
        let g = self.gains(x);
        let (eta, ok) = self.evaluate(&g)?;
        if !ok || !eta.is_finite() {
            return Ok(10.0 - eta.max(-1.0));
        }
        let (eta2, ok2) = self.evaluate(&doubled(&g))?;
        Ok(if ok2 && eta2.is_finite() {
            -eta
        } else {
            5.0 - eta
        })
    }
}

/// Tells this thread's watch ([`crate::watch`]) the simplex steps done of `total`.
struct Iterations {
    watch: Arc<dyn Watch>,
    total: u64,
}

impl<I: State> Observe<I> for Iterations {
    fn observe_iter(
        &mut self,
        state: &I,
        _kv: &KV,
    ) -> std::result::Result<(), argmin::core::Error> {
        self.watch
            .advanced(state.get_iter() as f64, self.total as f64);
        Ok(())
    }
}

/// Tune the gains of `sheaves` sheaves starting from the derived ones (`iterations` simplex
/// steps, LC1 of `duration_s` in continuous mode). A watch of the calling thread is told the
/// simplex steps done, and its stop ends the search.
pub fn tune(p: &Params, sheaves: u32, iterations: u64, duration_s: f64) -> Result<Tuned> {
    match watch::current() {
        Some(w) => watch::watched(w.clone(), || {
            search(p, sheaves, iterations, duration_s, Some(w))
        }),
        None => search(p, sheaves, iterations, duration_s, None),
    }
}

fn search(
    p: &Params,
    sheaves: u32,
    iterations: u64,
    duration_s: f64,
    watch: Option<Arc<dyn Watch>>,
) -> Result<Tuned> {
    let plant = Plant::hydraulic(p, sheaves)?;
    let derived = Cascade::new(&plant, &p.controller)
        .ok_or_else(|| Error::invalid("drive", "not hydraulic", "the hydraulic drive"))?
        .model
        .derived_gains();
    let runs = std::cell::Cell::new(0);
    let problem = Problem {
        p,
        sheaves,
        duration_s,
        runs: &runs,
    };
    let x0 = vec![
        derived.position_gain_1_s.ln(),
        derived.speed_loop_gain.ln(),
        derived.speed_integral_time_s.ln(),
    ];
    let (derived_efficiency, _) = problem.evaluate(&derived)?;
    let simplex: Vec<Vec<f64>> = std::iter::once(x0.clone())
        .chain((0..3).map(|i| {
            let mut v = x0.clone();
            v[i] += 0.7;
            v
        }))
        .collect();
    let failed = |e: argmin::core::Error| match e.downcast::<Error>() {
        Ok(stopped @ Error::Stopped { .. }) => stopped,
        Ok(other) => Error::SolverFailed {
            t: 0.0,
            reason: format!("tuning: {other}"),
        },
        Err(e) => Error::SolverFailed {
            t: 0.0,
            reason: format!("tuning: {e}"),
        },
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-4)
        .map_err(failed)?;
    let mut executor = Executor::new(
        Problem {
            p,
            sheaves,
            duration_s,
            runs: &runs,
        },
        solver,
    )
    .configure(|s| s.max_iters(iterations));
    if let Some(watch) = watch {
        let steps = Iterations {
            watch,
            total: iterations,
        };
        executor = executor.add_observer(steps, ObserverMode::Always);
    }
    let result = executor.run().map_err(failed)?;
    let state = result.state();
    let best = state.get_best_param().cloned().unwrap_or(x0);
    let tuned = problem.gains(&best);
    let (tuned_efficiency, _) = problem.evaluate(&tuned)?;
    let (doubled_gain_efficiency, _) = problem.evaluate(&doubled(&tuned))?;
    Ok(Tuned {
        sheaves,
        derived,
        derived_efficiency,
        tuned,
        tuned_efficiency,
        doubled_gain_efficiency,
        evaluations: runs.get(),
    })
}
