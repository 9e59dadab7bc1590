//! The integration loop: step, sample the dense output on a fixed output grid, time the run.

use super::Method;
use super::{OdeSystem, SolverStats, Stepper};
use crate::Result;
use std::time::Instant;

/// The integrator of a run as its statistics report it: the method (`auto` resolved,
/// [`Solver::resolved`](super::Solver::resolved)) and the tolerances the adaptive
/// methods held (the fixed-step ones take the configured values but step at
/// `solver.fixed_step_s`).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Integrator {
    pub method: Method,
    pub rel_tol: f64,
    pub abs_tol: f64,
}

/// Work and speed of one run.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunStats {
    #[serde(flatten)]
    pub integrator: Integrator,
    #[serde(flatten)]
    pub solver: SolverStats,
    pub simulated_time_s: f64,
    pub wall_time_s: f64,
    /// Simulated seconds per wall-clock second.
    pub real_time_factor: f64,
}

/// Discrete inputs of a run: command breakpoints or a sampled controller. Between events the
/// system holds its inputs (zero-order hold); at each event the schedule sets them and the
/// stepper restarts warm.
pub trait Schedule<S: ?Sized> {
    /// Time of the first event strictly after `t` (`f64::INFINITY` when there is none).
    fn next_event(&self, t: f64) -> f64;
    /// Set the inputs `system` holds at event time `t` from the state `y`.
    fn apply(&mut self, t: f64, y: &[f64], system: &mut S);
}

/// Most output samples a run whose record is kept in memory may record, the one at its start
/// included: bounds the memory of the kept samples (≈ 0.5 GB) whatever
/// `solver.output_interval_s` and the duration are (docs/outputs.md §4.1).
pub const MAX_SAMPLES: f64 = 1e6;

/// Most output samples a run whose samples stream into a sink may record: its metrics' standard
/// deviations keep 8 bytes a sample each (docs/outputs.md §4.1), so this bounds what a streamed
/// run holds (≈ 160 MB) whatever the interval is; 2e4 s at 2 ms.
pub const MAX_STREAMED_SAMPLES: f64 = 1e7;

/// Refuse a run of `duration_s` every `interval_s` whose kept record would pass
/// [`MAX_SAMPLES`], naming the smallest interval for that duration.
pub fn check_kept(duration_s: f64, interval_s: f64) -> Result<()> {
    check_rows(duration_s, interval_s, MAX_SAMPLES)
}

/// Refuse a streamed run of `duration_s` every `interval_s` that would pass
/// [`MAX_STREAMED_SAMPLES`], naming the smallest interval for that duration.
pub fn check_streamed(duration_s: f64, interval_s: f64) -> Result<()> {
    check_rows(duration_s, interval_s, MAX_STREAMED_SAMPLES)
}

fn check_rows(duration_s: f64, interval_s: f64, most: f64) -> Result<()> {
    if output_rows(duration_s, interval_s) > most {
        return Err(crate::Error::invalid(
            "solver.output_interval_s",
            interval_s,
            format!(
                ">= {:.3e} s for this {:.0} s run (at most {most:.0} samples)",
                duration_s / (most - 1.0),
                duration_s
            ),
        ));
    }
    Ok(())
}

/// Samples a run of `duration_s` records every `interval_s`: the start, every whole interval,
/// and the end when it falls between two.
pub fn output_rows(duration_s: f64, interval_s: f64) -> f64 {
    (duration_s / interval_s * (1.0 - 1e-12)).ceil() + 1.0
}

/// The output grid of a run, its step budget and the integrator it reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Time between recorded samples [s].
    pub interval_s: f64,
    /// Most steps the run may take before it stops (a stiff system under an explicit method
    /// would otherwise run for hours).
    pub max_steps: u64,
    pub integrator: Integrator,
}

impl Output {
    /// Samples a run of `duration_s` records (capped at [`MAX_SAMPLES`], which `run` refuses
    /// beyond): the capacity to reserve for them.
    pub fn samples(&self, duration_s: f64) -> usize {
        output_rows(duration_s, self.interval_s).min(MAX_SAMPLES) as usize
    }

    /// A sample every `interval_s`, no step budget (tests of the integrators, which report
    /// no integrator: `auto` at zero tolerances).
    pub fn every(interval_s: f64) -> Self {
        Output {
            interval_s,
            max_steps: u64::MAX,
            integrator: Integrator::default(),
        }
    }
}

/// A run without discrete inputs.
pub struct NoEvents;

impl<S: ?Sized> Schedule<S> for NoEvents {
    fn next_event(&self, _t: f64) -> f64 {
        f64::INFINITY
    }
    fn apply(&mut self, _t: f64, _y: &[f64], _system: &mut S) {}
}

/// Integrate from `(t0, y0)` to `t_end`, calling `observe(t, y, system, schedule)` every
/// `output.interval_s` (and at `t_end`) with the inputs held at `t`; stops with the time and
/// reason when the step budget runs out.
/// Steps end exactly on the schedule's events, where it sets the inputs. `observe` may stop
/// the run with an error (e.g. a divergence check).
#[allow(clippy::too_many_arguments)]
pub fn run<S: OdeSystem, E: Schedule<S>>(
    sys: &mut S,
    stepper: &mut dyn Stepper,
    schedule: &mut E,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    output: Output,
    mut observe: impl FnMut(f64, &[f64], &mut S, &E) -> Result<()>,
) -> Result<RunStats> {
    let dt_out = output.interval_s;
    let start = Instant::now();
    schedule.apply(t0, y0, sys);
    stepper.init(sys, t0, y0);
    observe(t0, y0, sys, schedule)?;
    let mut buf = vec![0.0; y0.len()];
    let mut k = 1u64;
    let next = |k: u64| (t0 + k as f64 * dt_out).min(t_end);
    let mut event = schedule.next_event(t0);
    // Counted here, not read from `stepper.stats()`: that call copied every counter once a
    // step.
    let mut steps = 0u64;
    while stepper.t() < t_end {
        stepper.step(sys, t_end.min(event))?;
        steps += 1;
        if steps >= output.max_steps {
            return Err(crate::Error::SolverFailed {
                t: stepper.t(),
                reason: format!(
                    "step budget of {steps} steps used up after {:.4} s of {:.1} s simulated \
                     (solver.max_steps_per_s) by {} at rel_tol {:e}: the system is too stiff \
                     or too fast for this method and tolerance — {}loosen solver.rel_tol, or \
                     raise solver.max_steps_per_s",
                    stepper.t() - t0,
                    t_end - t0,
                    output.integrator.method.name(),
                    output.integrator.rel_tol,
                    if output.integrator.method == Method::Dopri5 {
                        "use an implicit solver.method (\"auto\", \"sdirk3\"), "
                    } else {
                        ""
                    }
                ),
            });
        }
        while k as f64 * dt_out <= (t_end - t0) * (1.0 + 1e-12) && next(k) <= stepper.t() + 1e-12 {
            stepper.interpolate(sys, next(k), &mut buf);
            observe(next(k), &buf, sys, schedule)?;
            crate::watch::reached(next(k), next(k) - t0)?;
            k += 1;
        }
        if stepper.t() >= event {
            schedule.apply(stepper.t(), stepper.y(), sys);
            stepper.restart(sys);
            event = schedule.next_event(stepper.t());
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let simulated = t_end - t0;
    crate::watch::finished(simulated);
    Ok(RunStats {
        integrator: output.integrator,
        solver: stepper.stats(),
        simulated_time_s: simulated,
        wall_time_s: wall,
        // A clock tick (1 ns) at least, so a tiny run reports a large but finite factor.
        real_time_factor: simulated / wall.max(1e-9),
    })
}

#[cfg(test)]
mod tests {
    use super::super::{Bdf, Dirk, Dopri5, ESDIRK4, Ros2, SDIRK3};
    use super::*;

    /// Source: counting the grid. A run records its start, every whole interval and its end:
    /// 1e4 s at 10 ms is 1,000,001 samples, one past the cap of a kept record, and is refused
    /// for one; one interval shorter is exactly the cap. A streamed run records them all.
    #[test]
    fn the_sample_cap_counts_every_row() {
        assert_eq!(output_rows(1.0, 0.25), 5.0);
        assert_eq!(output_rows(1.1, 0.25), 6.0);
        assert_eq!(output_rows(1e4, 0.01), MAX_SAMPLES + 1.0);
        let mut stepper = Dopri5::new(1e-6, 1e-9, 10.0);
        let run_for = |t_end: f64, stepper: &mut Dopri5| {
            let mut rows = 0u64;
            run(
                &mut Decay,
                stepper,
                &mut NoEvents,
                0.0,
                &[1.0],
                t_end,
                Output::every(0.01),
                |_, _, _, _| {
                    rows += 1;
                    Ok(())
                },
            )
            .map(|_| rows)
        };
        assert!(check_kept(1e4, 0.01).is_err());
        assert!(check_kept(1e4 - 0.01, 0.01).is_ok());
        assert_eq!(
            run_for(1e4 - 0.01, &mut stepper).unwrap(),
            MAX_SAMPLES as u64
        );
        assert_eq!(run_for(1e4, &mut stepper).unwrap(), MAX_SAMPLES as u64 + 1);
    }

    /// `ẏ = λ (y − cos t) − sin t` has the solution `y = cos t` for any λ; with λ = −1e4 it is
    /// stiff (Hairer–Wanner II, the Prothero–Robinson test).
    struct ProtheroRobinson;
    impl OdeSystem for ProtheroRobinson {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = -1e4 * (y[0] - t.cos()) - t.sin();
        }
    }

    /// Undamped oscillator `ẍ = −ω² x`, ω = 2π: exact solution `cos ωt`.
    #[derive(Clone, Copy)]
    struct Oscillator;
    impl OdeSystem for Oscillator {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            let w = 2.0 * std::f64::consts::PI;
            dy[0] = y[1];
            dy[1] = -w * w * y[0];
        }
    }

    /// The oscillator declaring its second-order structure (`ẋ = v`).
    struct ReducedOscillator;
    impl OdeSystem for ReducedOscillator {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            Oscillator.rhs(t, y, dy);
        }
        fn second_order(&self) -> usize {
            1
        }
    }

    /// `ẏ = −y`: exact solution `e^{−t}`.
    #[derive(Clone, Copy)]
    struct Decay;
    impl OdeSystem for Decay {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = -y[0];
        }
    }

    /// The oscillator beside a second one of twice its frequency, their second-order structure
    /// declared: four states.
    #[derive(Clone, Copy)]
    struct TwoOscillators;
    impl OdeSystem for TwoOscillators {
        fn dim(&self) -> usize {
            4
        }
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            let (mut first, mut second) = ([0.0; 2], [0.0; 2]);
            Oscillator.rhs(t, &[y[0], y[2]], &mut first);
            Oscillator.rhs(t, &[y[1], y[3]], &mut second);
            (dy[0], dy[1], dy[2], dy[3]) = (first[0], second[0], first[1], 4.0 * second[1]);
        }
        fn second_order(&self) -> usize {
            2
        }
    }

    /// `ẏ = u` with the input `u` held by a schedule that flips its sign every 0.1 s: the exact
    /// solution is a zigzag, linear between the flips.
    struct HeldInput(f64);
    impl OdeSystem for HeldInput {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&mut self, _t: f64, _y: &[f64], dy: &mut [f64]) {
            dy[0] = self.0;
        }
    }
    struct Flip;
    impl Schedule<HeldInput> for Flip {
        fn next_event(&self, t: f64) -> f64 {
            ((t / 0.1 + 1e-9).floor() + 1.0) * 0.1
        }
        fn apply(&mut self, t: f64, _y: &[f64], system: &mut HeldInput) {
            let k = (t / 0.1 + 1e-9).floor() as i64;
            system.0 = if k % 2 == 0 { 1.0 } else { -1.0 };
        }
    }

    /// Source: exact solution. Outputs inside a step after an input jump interpolate with the
    /// derivative under the new input (SDIRK3 evaluates it lazily): with the one from before
    /// the jump, an output 0.03 s into a 0.1 s segment would be off by ≈ 0.03.
    #[test]
    fn outputs_after_an_input_jump_use_the_new_derivative() {
        let mut sys = HeldInput(1.0);
        let exact = |t: f64| {
            let (k, r) = ((t / 0.1 + 1e-9).floor(), t - 0.1 * (t / 0.1 + 1e-9).floor());
            let start = if (k as i64) % 2 == 0 { 0.0 } else { 0.1 };
            start + if (k as i64) % 2 == 0 { r } else { -r }
        };
        for mut stepper in [
            Box::new(Dirk::adaptive(&SDIRK3, 1e-8, 1e-10, 1.0)) as Box<dyn Stepper>,
            Box::new(Dirk::fixed(&SDIRK3, 0.05)),
            Box::new(Dirk::adaptive(&ESDIRK4, 1e-8, 1e-10, 1.0)),
            // A restart drops the BDF's history, so it steps from the jump with the new input.
            Box::new(Bdf::adaptive(1e-8, 1e-10, 1.0)),
        ] {
            let mut worst: f64 = 0.0;
            run(
                &mut sys,
                stepper.as_mut(),
                &mut Flip,
                0.0,
                &[0.0],
                1.0,
                Output::every(0.03),
                |t, y, _, _| {
                    worst = worst.max((y[0] - exact(t)).abs());
                    Ok(())
                },
            )
            .unwrap();
            assert!(worst < 1e-9, "largest output error {worst:e}");
        }
    }

    fn max_error(
        mut sys: impl OdeSystem,
        st: &mut dyn Stepper,
        y0: &[f64],
        t_end: f64,
        exact: impl Fn(f64) -> f64,
    ) -> f64 {
        let mut worst: f64 = 0.0;
        run(
            &mut sys,
            st,
            &mut NoEvents,
            0.0,
            y0,
            t_end,
            Output::every(0.01),
            |t, y, _, _| {
                worst = worst.max((y[0] - exact(t)).abs());
                Ok(())
            },
        )
        .unwrap();
        worst
    }

    /// Source: exact solution; the adaptive stiff methods meet their tolerance on a stiff problem
    /// in far fewer steps than the stability limit of an explicit method (h < 2.8e-4) allows.
    /// Output between steps is cubic Hermite (the BDF's: its interpolating polynomial): its
    /// error is ≈ h⁴/384 (2.6e-7 at h = 0.1 s).
    #[test]
    fn implicit_methods_solve_stiff_prothero_robinson() {
        for (name, mut st) in [
            (
                SDIRK3.name,
                Box::new(Dirk::adaptive(&SDIRK3, 1e-6, 1e-9, 0.1)) as Box<dyn Stepper>,
            ),
            (
                ESDIRK4.name,
                Box::new(Dirk::adaptive(&ESDIRK4, 1e-6, 1e-9, 0.1)),
            ),
            ("BDF", Box::new(Bdf::adaptive(1e-6, 1e-9, 0.1))),
        ] {
            let e = max_error(ProtheroRobinson, st.as_mut(), &[1.0], 10.0, f64::cos);
            assert!(e < 1e-5, "{name}: error {e}");
            let steps = st.stats().steps;
            assert!(steps < 2000, "{name}: steps {steps}");
        }
    }

    /// Source: exact solution; error shrinks with the tolerance (convergence, not luck).
    #[test]
    fn adaptive_methods_converge_on_the_oscillator() {
        let exact = |t: f64| (2.0 * std::f64::consts::PI * t).cos();
        for (loose, tight) in [
            (
                max_error(
                    Oscillator,
                    &mut Dirk::adaptive(&SDIRK3, 1e-4, 1e-7, 0.1),
                    &[1.0, 0.0],
                    10.0,
                    exact,
                ),
                max_error(
                    Oscillator,
                    &mut Dirk::adaptive(&SDIRK3, 1e-7, 1e-10, 0.1),
                    &[1.0, 0.0],
                    10.0,
                    exact,
                ),
            ),
            (
                max_error(
                    Oscillator,
                    &mut Dopri5::new(1e-4, 1e-7, 0.1),
                    &[1.0, 0.0],
                    10.0,
                    exact,
                ),
                max_error(
                    Oscillator,
                    &mut Dopri5::new(1e-9, 1e-12, 0.1),
                    &[1.0, 0.0],
                    10.0,
                    exact,
                ),
            ),
            (
                max_error(
                    ReducedOscillator,
                    &mut Bdf::adaptive(1e-4, 1e-7, 0.1),
                    &[1.0, 0.0],
                    10.0,
                    exact,
                ),
                max_error(
                    ReducedOscillator,
                    &mut Bdf::adaptive(1e-7, 1e-10, 0.1),
                    &[1.0, 0.0],
                    10.0,
                    exact,
                ),
            ),
        ] {
            // Error per step is controlled, so the global error after 10 periods is
            // roughly steps × tolerance: ∝ tol^(2/3) for SDIRK3's 2nd-order estimate, ∝ tol^(4/5)
            // for DOPRI5, ∝ tol^(k/(k+1)) for the BDF at order k (the BDF on the reduced
            // system, so its Schur-complement solve is the one checked).
            assert!(tight < 1e-3, "tight {tight}");
            assert!(tight < loose / 30.0, "loose {loose} tight {tight}");
        }
    }

    /// The reduced (Schur-complement) Newton solve gives the same solution as the full one at
    /// the same steps, up to the rounding of the two solves steering Newton differently: the
    /// error moves by less than 1e-6 of itself; a wrong reduction moves it by its size. (Fixed
    /// steps: with adaptive ones a rounding-level difference can flip a step-size decision and
    /// the two runs then take different, equally valid steps.)
    #[test]
    fn second_order_reduction_changes_nothing() {
        let exact = |t: f64| (2.0 * std::f64::consts::PI * t).cos();
        let full = max_error(
            Oscillator,
            &mut Dirk::fixed(&SDIRK3, 1e-3),
            &[1.0, 0.0],
            5.0,
            exact,
        );
        let reduced = max_error(
            ReducedOscillator,
            &mut Dirk::fixed(&SDIRK3, 1e-3),
            &[1.0, 0.0],
            5.0,
            exact,
        );
        assert!(full > 1e-9, "a fixed step has an error to compare: {full}");
        assert!((full - reduced).abs() < 1e-6 * full, "{full} vs {reduced}");
    }

    /// Source: ROS2 is second order (Verwer et al. 1999, for any `W`): halving h divides the
    /// error by 4 (observed 2 ± 0.3), with no step split (the embedded error stays below its
    /// limit at these steps). For 1, 2 and 4 states: the stepper pads its vectors with zeros to
    /// whole chunks of four, so that is a padding of 3, 2 and none (the plant's odd dimensions
    /// leave 1 or 3), and the system and the caller still see exactly their states.
    #[test]
    fn rosenbrock_is_second_order_whatever_its_padding() {
        fn order(
            sys: impl OdeSystem + Copy,
            y0: &[f64],
            h: f64,
            exact: fn(f64) -> f64,
        ) -> (f64, f64, f64) {
            let error = |h: f64| {
                let mut stepper = Ros2::fixed(h);
                let error = max_error(sys, &mut stepper, y0, 2.0, exact);
                assert_eq!(stepper.y().len(), sys.dim());
                assert_eq!(stepper.stats().rejected_steps, 0, "{} states", sys.dim());
                error
            };
            let (e1, e2) = (error(h), error(h / 2.0));
            ((e1 / e2).log2(), e1, e2)
        }
        let cosine = |t: f64| (2.0 * std::f64::consts::PI * t).cos();
        for ((observed, e1, e2), states) in [
            (order(Decay, &[1.0], 2e-3, |t| (-t).exp()), 1),
            (order(Oscillator, &[1.0, 0.0], 2e-4, cosine), 2),
            (
                order(TwoOscillators, &[1.0, 1.0, 0.0, 0.0], 2e-4, cosine),
                4,
            ),
        ] {
            assert!(
                (observed - 2.0).abs() < 0.3,
                "{states} states: observed order {observed} ({e1} → {e2})"
            );
        }
    }

    /// Source: the methods' orders at a fixed step — halving h divides the error by 2^p
    /// (observed order 3 ± 0.3 for SDIRK3, 4 ± 0.3 for ESDIRK4). Output lies on the steps, so
    /// the cubic Hermite output adds nothing.
    #[test]
    fn fixed_step_methods_have_their_order() {
        let exact = |t: f64| (2.0 * std::f64::consts::PI * t).cos();
        for (tableau, order, h) in [(&SDIRK3, 3.0, 1e-3), (&ESDIRK4, 4.0, 1e-2)] {
            let error = |h: f64| {
                max_error(
                    Oscillator,
                    &mut Dirk::fixed(tableau, h),
                    &[1.0, 0.0],
                    2.0,
                    exact,
                )
            };
            let (e1, e2) = (error(h), error(h / 2.0));
            let observed = (e1 / e2).log2();
            assert!(
                (observed - order).abs() < 0.3,
                "{}: observed order {observed} ({e1} → {e2})",
                tableau.name
            );
        }
    }
}
