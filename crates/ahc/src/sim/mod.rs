//! Integrators behind one small interface, and the loop that drives them with decimated output.
//!
//! The plant only implements [`OdeSystem`]; it never knows which method integrates it.

mod band;
mod bdf;
mod coloring;
mod dirk;
mod dopri5;
mod driver;
mod iteration_matrix;
mod lu;
mod norm;
mod rosenbrock;
mod settings;
mod tableau;
mod vector_pass;

pub use bdf::Bdf;
pub use dirk::Dirk;
pub use dopri5::Dopri5;
pub use driver::{
    Integrator, MAX_SAMPLES, MAX_STREAMED_SAMPLES, NoEvents, Output, RunStats, Schedule,
    check_kept, check_streamed, output_rows, run,
};
pub use rosenbrock::Ros2;
pub use settings::{
    AUTO_BDF_TOLERANCE_SHARE, MIN_ABS_TOL, MIN_REL_TOL, MIN_STEP_BUDGET, Method, Solver,
};
pub use tableau::{ESDIRK4, SDIRK3, Tableau};

use crate::Result;
use vector_pass::vector_pass;

/// A first-order system `ẏ = f(t, y)`. The evaluations take `&mut self` so that a system
/// may keep what it computed for the last `t` (an input source's sample: the implicit methods
/// evaluate many states at one stage time) as plain data it owns.
pub trait OdeSystem {
    /// Length of the state vector.
    fn dim(&self) -> usize;
    /// Write `f(t, y)` into `dy`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);
    /// The `f` whose finite-difference Jacobian builds the implicit methods' iteration matrix:
    /// `f` itself unless the system has a stop whose other side is stiff, which it may extend
    /// (the iteration matrix only steers Newton, and any matrix keeps a W-method's order).
    fn jacobian_rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs(t, y, dy);
    }
    /// Put a state that a linearly implicit step carried out of the system's domain back on its
    /// boundary (e.g. a pressure below the vapour pressure, which the exact flow never crosses).
    fn project(&self, _y: &mut [f64]) {}
    /// Tolerance multiplier of component `i` (1 = the configured tolerances).
    fn tolerance_scale(&self, _i: usize) -> f64 {
        1.0
    }
    /// `m` if the first `m` states are positions whose derivatives are exactly the next `m`
    /// states (`ẏ_i = y_{m+i}`): implicit methods then factor a matrix of `N − m` rows only.
    fn second_order(&self) -> usize {
        0
    }
    /// [`rhs`](Self::rhs), also telling whether a one-sided link of the system (a wire
    /// section) is slack at `(t, y)` and may snatch taut within the next step: the fixed-step
    /// method (`rosenbrock-fixed`) then starts that step refined. The adaptive methods find the
    /// snatch by their error control and call `rhs`.
    fn rhs_and_slack(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        self.rhs(t, y, dy);
        false
    }
    /// Whether state `i` is slaved at a step of `step_s`: a fast, overdamped speed that relaxes
    /// to what its neighbours impose within the step, so an error the step makes in it dies
    /// out instead of carrying on. The fixed-step method leaves such states out of the error
    /// test that splits a step ([`Ros2`]); the adaptive methods hold every state to its
    /// tolerance.
    fn slaved(&self, _i: usize, _step_s: f64) -> bool {
        false
    }
}

/// Counters every method reports (the same names as in `summary.json`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SolverStats {
    pub steps: u64,
    pub rejected_steps: u64,
    pub rhs_evaluations: u64,
    pub jacobian_evaluations: u64,
    pub lu_decompositions: u64,
    pub newton_iterations: u64,
}

/// One integration method. The caller owns the loop: it asks for one step at a time and may
/// change the system's inputs between steps (then it calls [`Stepper::restart`]).
pub trait Stepper {
    /// Start at `(t0, y0)`.
    fn init(&mut self, sys: &mut dyn OdeSystem, t0: f64, y0: &[f64]);
    /// Take one accepted step that does not pass `t_stop`.
    fn step(&mut self, sys: &mut dyn OdeSystem, t_stop: f64) -> Result<()>;
    /// Time reached.
    fn t(&self) -> f64;
    /// State reached.
    fn y(&self) -> &[f64];
    /// State at `t` within the last step (dense output), before the caller changes the
    /// system's inputs (a method may evaluate `f` for it).
    fn interpolate(&mut self, sys: &mut dyn OdeSystem, t: f64, out: &mut [f64]);
    /// The system's inputs jumped at the current time: `f` is no longer current, but step size
    /// and Jacobian are kept (a warm restart, not a cold one).
    fn restart(&mut self, sys: &mut dyn OdeSystem);
    /// Work counters so far.
    fn stats(&self) -> SolverStats;
    /// Everything the stepper carries from one step to the next (step size, history,
    /// Jacobian and its factorizations, counters), to resume it exactly.
    fn save(&self) -> StepperState;
}

/// A stepper as [`Stepper::save`] left it: [`StepperState::resume`] continues it bit for bit,
/// in this process or, through serde, in another one.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct StepperState(Saved);

#[derive(Clone, serde::Serialize, serde::Deserialize)]
enum Saved {
    Dirk(Box<Dirk>),
    Bdf(Box<Bdf>),
    Ros2(Box<Ros2>),
    Dopri5(Box<Dopri5>),
}

impl StepperState {
    /// The stepper again, where it was saved.
    pub fn resume(self) -> Box<dyn Stepper> {
        match self.0 {
            Saved::Dirk(s) => s,
            Saved::Bdf(s) => s,
            Saved::Ros2(s) => s,
            Saved::Dopri5(s) => s,
        }
    }
}

/// The stepper the settings ask for; `auto` is SDIRK3 here, as for every run but one under the
/// continuous controller, which passes [`Solver::resolved`] settings.
pub fn stepper(settings: &Solver) -> Box<dyn Stepper> {
    match settings.method {
        Method::Auto | Method::Sdirk3 => Box::new(Dirk::adaptive(
            &SDIRK3,
            settings.rel_tol,
            settings.abs_tol,
            settings.max_step_s,
        )),
        Method::Esdirk4 => Box::new(Dirk::adaptive(
            &ESDIRK4,
            settings.rel_tol,
            settings.abs_tol,
            settings.max_step_s,
        )),
        Method::Bdf => Box::new(Bdf::adaptive(
            settings.rel_tol,
            settings.abs_tol,
            settings.max_step_s,
        )),
        Method::Sdirk3Fixed => Box::new(Dirk::fixed(&SDIRK3, settings.fixed_step_s)),
        Method::RosenbrockFixed => Box::new(Ros2::fixed(settings.fixed_step_s)),
        Method::Dopri5 => Box::new(Dopri5::new(
            settings.rel_tol,
            settings.abs_tol,
            settings.max_step_s,
        )),
    }
}

/// An accepted point of a run: time, state and derivative.
pub(crate) struct Knot<'a> {
    pub t: f64,
    pub y: &'a [f64],
    pub f: &'a [f64],
}

/// Cubic Hermite interpolation between two accepted points, `θ = (t − t0)/h` (third order,
/// enough for output sampling of a method whose local error is controlled).
pub(crate) fn hermite(a: Knot, b: Knot, t: f64, out: &mut [f64]) {
    let h = b.t - a.t;
    if h <= 0.0 {
        out.copy_from_slice(b.y);
        return;
    }
    let s = ((t - a.t) / h).clamp(0.0, 1.0);
    let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
    let h10 = s * (1.0 - s) * (1.0 - s);
    let h01 = s * s * (3.0 - 2.0 * s);
    let h11 = s * s * (s - 1.0);
    for (i, o) in out.iter_mut().enumerate() {
        *o = h00 * a.y[i] + h * h10 * a.f[i] + h01 * b.y[i] + h * h11 * b.f[i];
    }
}

/// Whether a step of `planned` from `t` should end exactly on `t_stop` instead: when it would
/// reach it, or leave less than a billionth of the way or a few ulps of `t` before it (a step
/// that short would be refused as an underflow next; at t ≈ 1000 s one ulp is 2.3e-13 s).
pub(crate) fn reaches_stop(planned: f64, t: f64, t_stop: f64) -> bool {
    let remaining = t_stop - t;
    planned >= remaining * (1.0 - 1e-9) || remaining - planned <= 1e-13 * t.abs().max(1.0)
}

/// Stop with the time and the reason when the state is no longer a number. The test runs
/// over the whole state without stopping early, so it vectorizes; the search for the first
/// non-finite component, which cannot, runs only once the state has failed.
pub(crate) fn check_finite(t: f64, y: &[f64]) -> Result<()> {
    if all_finite(y) {
        return Ok(());
    }
    match y.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(crate::Error::SolverFailed {
            t,
            reason: format!("state component {i} became {}", y[i]),
        }),
        None => Ok(()),
    }
}

vector_pass! {
    /// Whether every component is finite ([`check_finite`]).
    fn all_finite(y: &[f64]) -> bool {
        y.iter().fold(true, |finite, v| finite & v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::{check_finite, reaches_stop};

    /// Source: the definition (IEEE 754: NaN and ±∞ are not finite). A finite state passes;
    /// otherwise the error names the time and the first bad component.
    #[test]
    fn a_state_that_is_no_longer_a_number_stops_the_run() {
        assert!(check_finite(1.0, &[0.0, -1e300, 5e-324]).is_ok());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let err = check_finite(2.5, &[0.0, 1.0, bad, f64::NAN]).unwrap_err();
            let text = err.to_string();
            assert!(
                text.contains("2.5") && text.contains(&format!("state component 2 became {bad}")),
                "{text}"
            );
        }
    }

    /// Found in a 20 min irregular-sea run: a step planned one ulp short of a controller sample
    /// at t ≈ 1138 s left a 2.3e-13 s step, refused as an underflow. Such a step now ends on the
    /// sample; ordinary steps do not.
    #[test]
    fn a_step_that_would_end_ulps_short_of_the_stop_ends_on_it() {
        let (t, stop) = (1_138.468_000_000_1, 1_138.469);
        let planned = (stop - t) - 2.0 * f64::EPSILON * stop;
        assert!(t + planned < stop && reaches_stop(planned, t, stop));
        assert!(!reaches_stop(0.5e-3, t, stop));
        assert!(reaches_stop(2e-3, t, stop));
    }
}
