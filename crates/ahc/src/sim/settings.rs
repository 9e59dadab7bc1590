//! The integrator settings, `[solver]` of the config (docs/solver.md §2, §3, §7): which method,
//! at which tolerances, with which output grid and step budget.

use super::{Integrator, Output};
use crate::schema::{choice, closed, section};

choice! {
    /// Integration method (docs/solver.md §2.1).
    pub enum Method {
        /// The default: the BDF at a tenth of the tolerances for runs under the continuous
        /// controller, SDIRK3 for every other run ([`Solver::resolved`]).
        Auto = "auto",
        /// Adaptive SDIRK3 (L-stable, implicit, third order): for the stiff plant with inputs
        /// that jump (the sampled controller, commands, events).
        Sdirk3 = "sdirk3",
        /// Adaptive ESDIRK4(3)6L[2]SA (L-stable, implicit, fourth order): a quarter of SDIRK3's
        /// steps, but not less work at the same accuracy on this plant (docs/solver.md §2.4).
        Esdirk4 = "esdirk4",
        /// Adaptive variable-order NDF/BDF 1–5 (implicit, one stage a step): for the continuous
        /// controller; it restarts at order one at every input jump (docs/solver.md §2.5).
        Bdf = "bdf",
        /// Adaptive Dormand–Prince 5(4) (explicit): only for non-stiff variants (damping off).
        Dopri5 = "dopri5",
        /// SDIRK3 at a fixed step (`fixed_step_s`), taken in halves where Newton cannot take it
        /// whole (docs/solver.md §6.6).
        Sdirk3Fixed = "sdirk3-fixed",
        /// Linearly implicit ROS2 at a fixed step (`fixed_step_s`): for real-time use (no Newton
        /// iteration, so no convergence failure; docs/solver.md §6).
        RosenbrockFixed = "rosenbrock-fixed",
    }
}

// Written out: the enum comes from `choice!`, which derives no `Default`.
#[allow(clippy::derivable_impls)]
impl Default for Method {
    fn default() -> Self {
        Method::Auto
    }
}

impl Method {
    /// Whether the method steps at `solver.fixed_step_s`.
    pub fn is_fixed(self) -> bool {
        matches!(self, Method::Sdirk3Fixed | Method::RosenbrockFixed)
    }
}

/// Share of `rel_tol` and `abs_tol` the BDF runs at under `auto`: its error estimate is looser
/// than SDIRK3's, and at a tenth of the tolerances its payload error meets the same 1e-6 m
/// target SDIRK3's does at the tolerances (docs/solver.md §2.2, §8.2).
pub const AUTO_BDF_TOLERANCE_SHARE: f64 = 0.1;

/// Smallest `solver.rel_tol` (the schema's bound, and the floor `auto` scales down to).
pub const MIN_REL_TOL: f64 = 1e-12;
/// Smallest `solver.abs_tol`.
pub const MIN_ABS_TOL: f64 = 1e-14;

/// Fewest steps a run's budget allows, whatever its duration: a short run has room for its
/// start (docs/solver.md §7.1).
pub const MIN_STEP_BUDGET: f64 = 1e4;

section! {
    /// Integrator settings (docs/solver.md).
    pub struct Solver in "solver" {
        method: Method = Method::Auto, Method::RULE, "integrator: auto (bdf at a tenth of rel_tol and abs_tol under the continuous controller: controller.mode = continuous, and the sweeps of optimize, operability, tune and study; sdirk3 otherwise), sdirk3 (adaptive implicit), esdirk4 (adaptive implicit, fourth order), bdf (adaptive implicit, variable order 1-5, one stage a step: continuous controller; its tolerances as given), dopri5 (adaptive explicit, non-stiff only), rosenbrock-fixed (fixed step, linearly implicit: real time), sdirk3-fixed (fixed step, implicit)", "docs/solver.md §2";
        rel_tol: f64 = 1e-6, closed(MIN_REL_TOL, 1e-2), "relative tolerance of the adaptive methods [-]; `auto` runs the bdf at a tenth of it", "docs/solver.md §8: 1e-6 meets the accuracy target";
        abs_tol: f64 = 1e-6, closed(MIN_ABS_TOL, 1e-2), "absolute tolerance (m, m/s) [-]; `auto` runs the bdf at a tenth of it", "docs/solver.md §3";
        max_step_s: f64 = 0.1, closed(1e-5, 10.0), "largest step the adaptive methods may take [s]", "resolves the 0.1 Hz heave";
        fixed_step_s: f64 = 1e-3, closed(1e-6, 0.01), "step of sdirk3-fixed and rosenbrock-fixed [s]", "1 kHz controller period";
        output_interval_s: f64 = 0.01, closed(1e-4, 10.0), "time between recorded samples [s]", "100 Hz output";
        max_steps_per_s: f64 = 20_000.0, closed(100.0, 1e7), "step budget per simulated second, at least 10,000 steps a run: a run that needs more stops with the time and what to change (bounds the wall time of a too stiff system under an explicit method) [1/s]", "assumed: 20× the sampled controller's 1 kHz";
    }
}

impl Solver {
    /// The settings a run integrates with, `auto` replaced by the method it stands for: under
    /// the continuous controller (inputs smooth, no event) the one-stage BDF at
    /// [`AUTO_BDF_TOLERANCE_SHARE`] of the tolerances (not below their smallest allowed
    /// values), which does the work of SDIRK3 at the tolerances in about half the right-hand
    /// sides; elsewhere SDIRK3, since the BDF restarts at order one at every input jump
    /// (docs/solver.md §2.2).
    pub fn resolved(&self, continuous_controller: bool) -> Solver {
        let mut s = self.clone();
        match (s.method, continuous_controller) {
            (Method::Auto, true) => {
                s.method = Method::Bdf;
                s.rel_tol = (s.rel_tol * AUTO_BDF_TOLERANCE_SHARE).max(MIN_REL_TOL);
                s.abs_tol = (s.abs_tol * AUTO_BDF_TOLERANCE_SHARE).max(MIN_ABS_TOL);
            }
            (Method::Auto, false) => s.method = Method::Sdirk3,
            _ => {}
        }
        s
    }

    /// Output grid and step budget of a run of `duration_s` (at least [`MIN_STEP_BUDGET`]
    /// steps), reporting these settings as its integrator (pass [`Solver::resolved`] ones).
    pub fn output(&self, duration_s: f64) -> Output {
        Output {
            interval_s: self.output_interval_s,
            max_steps: (self.max_steps_per_s * duration_s).max(MIN_STEP_BUDGET) as u64,
            integrator: Integrator {
                method: self.method,
                rel_tol: self.rel_tol,
                abs_tol: self.abs_tol,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: docs/solver.md §2.1 and §7.1: the budget is `max_steps_per_s` per simulated
    /// second, never fewer than 10,000 steps a run, and the settings table says so.
    #[test]
    fn the_step_budget_has_its_documented_floor() {
        let lean = Solver {
            max_steps_per_s: 100.0,
            ..Solver::default()
        };
        assert_eq!(lean.output(1.0).max_steps, 10_000);
        assert_eq!(lean.output(1000.0).max_steps, 100_000);
        assert_eq!(
            Solver::default().output(0.1).max_steps,
            MIN_STEP_BUDGET as u64
        );
        let doc = include_str!("../../../../docs/solver.md");
        let row = doc
            .lines()
            .find(|l| l.starts_with("| `max_steps_per_s` |"))
            .expect("the settings table has a max_steps_per_s row");
        assert!(row.contains("at least 10,000 steps a run"), "{row}");
        assert!(doc.contains("max(solver.max_steps_per_s × duration, 10,000)"));
    }

    /// Source: the rule of `Solver::resolved` (docs/solver.md §2.2): `auto` is the BDF at a
    /// tenth of both tolerances under the continuous controller and SDIRK3 at them elsewhere; a
    /// method asked for by name keeps its tolerances; the scaled ones stop at the schema's
    /// smallest values.
    #[test]
    fn auto_resolves_by_controller_mode() {
        let auto = Solver::default();
        assert_eq!(auto.method, Method::Auto);
        let continuous = auto.resolved(true);
        assert_eq!(continuous.method, Method::Bdf);
        assert_eq!(continuous.rel_tol, auto.rel_tol * AUTO_BDF_TOLERANCE_SHARE);
        assert_eq!(continuous.abs_tol, auto.abs_tol * AUTO_BDF_TOLERANCE_SHARE);
        let other = auto.resolved(false);
        assert_eq!(
            (other.method, other.rel_tol, other.abs_tol),
            (Method::Sdirk3, auto.rel_tol, auto.abs_tol)
        );
        let named = Solver {
            method: Method::Bdf,
            ..auto.clone()
        };
        assert_eq!(named.resolved(true), named);
        assert_eq!(named.resolved(false), named);
        let tightest = Solver {
            rel_tol: MIN_REL_TOL,
            abs_tol: MIN_ABS_TOL,
            ..auto.clone()
        };
        let floor = tightest.resolved(true);
        assert_eq!((floor.rel_tol, floor.abs_tol), (MIN_REL_TOL, MIN_ABS_TOL));
    }

    /// Source: serde's spelling of each method is its schema name.
    #[test]
    fn method_names_are_the_config_spellings() {
        for m in Method::ALL {
            let spelled = toml::Value::try_from(m).unwrap();
            assert_eq!(spelled.as_str(), Some(m.name()));
        }
        assert_eq!(Method::NAMES.len(), Method::ALL.len());
    }
}
