//! Three-stage, third-order, L-stable, stiffly accurate SDIRK (Alexander 1977; Hairer & Wanner,
//! *Solving ODEs II*, §IV.6, Table 6.5's order-3 entry), `γ = 0.4358665…` the root of
//! `x³ − 3x² + 3x/2 − 1/6` in (1/6, 1/2):
//!
//! ```text
//! c = (γ, (1+γ)/2, 1),  a21 = (1−γ)/2,  a31 = b1 = −(6γ² − 16γ + 1)/4,
//! a32 = b2 = (6γ² − 20γ + 5)/4,  a33 = b3 = γ
//! ```
//!
//! Every stage is implicit with the same diagonal `γ`, so one LU of `I − γhJ` serves the step and
//! each stage damps stiff components; third order takes fewer steps than TR-BDF2's second at the
//! same tolerance (README "Integrator"). The error estimate is the difference to the
//! second-order solution that stages 1 and 2 give at `t + h`, `e = γh (F1 − 2F2 + F3)`, filtered
//! through `(I − γhJ)⁻¹` so stiff components do not inflate it. The Jacobian (finite
//! differences) is kept across steps until Newton says it no longer fits.

use super::iteration_matrix::{Factored, IterationMatrix};
use super::norm::{Tolerance, next_step, weighted_rms};
use super::{Knot, OdeSystem, SolverStats, Stepper, check_finite, hermite};
use crate::{Error, Result};

const GAMMA: f64 = 0.435_866_521_508_459;
const C2: f64 = (1.0 + GAMMA) / 2.0;
const A21: f64 = (1.0 - GAMMA) / 2.0;
const B1: f64 = -(6.0 * GAMMA * GAMMA - 16.0 * GAMMA + 1.0) / 4.0;
const B2: f64 = (6.0 * GAMMA * GAMMA - 20.0 * GAMMA + 5.0) / 4.0;
/// Newton stops when the scaled update, extrapolated by the contraction rate, is below this.
/// An accepted stage keeps that much of a tolerance unit of error, which no error estimate
/// sees: at 0.03, once the stage guesses below let most stages pass after one update, the
/// drum-held wire forces drifted 7.8e-5 W from a 1e-10 reference (the test allows 2e-5); at
/// 0.01 they stay within 2.8e-6 W. (Hairer's RADAU5 and SDIRK4 use about 1e-3 at rtol 1e-6.)
const NEWTON_TOL: f64 = 0.01;
const NEWTON_MAX_ITER: usize = 7;
/// Largest Newton contraction rate at which the Jacobian still counts as current.
const MAX_TRUSTED_RATE: f64 = 0.5;
/// A step whose Newton contracted slower than this is kept, but the Jacobian is refreshed
/// before the next one: a stale J costs every later stage two to five more iterations, a new
/// one `N + 1` right-hand sides once (README "Integrator").
const REFRESH_RATE: f64 = 0.3;

/// Adaptive or fixed-step SDIRK3 with a finite-difference Jacobian.
pub struct Sdirk3 {
    adaptive: bool,
    tol: Tolerance,
    max_step: f64,
    h: f64,
    t: f64,
    y: Vec<f64>,
    f: Vec<f64>,
    t_prev: f64,
    y_prev: Vec<f64>,
    f_prev: Vec<f64>,
    /// `f` (resp. `f_prev`) is the derivative before an input jump ([`Stepper::restart`]):
    /// good enough as a Newton guess, and re-evaluated only if an output falls inside the step.
    f_stale: bool,
    f_prev_stale: bool,
    /// Jacobian and the LU of `I − γhJ` for step `lu_h` (NaN: not factored).
    mat: IterationMatrix,
    jac_fresh: bool,
    jac_valid: bool,
    lu_h: f64,
    /// Largest Newton contraction rate of the step's stage solves.
    step_rate: f64,
    /// Contraction rate of the last stage solve (1 = unknown).
    last_rate: f64,
    stats: SolverStats,
    ys: [Vec<f64>; 3],
    fs: [Vec<f64>; 3],
    a: Vec<f64>,
    delta: Vec<f64>,
    /// Inverse error weights at the step's start: Newton's convergence norm.
    weights: Vec<f64>,
}

impl Sdirk3 {
    /// Error-controlled steps with relative/absolute tolerances, never longer than `max_step`.
    pub fn adaptive(rtol: f64, atol: f64, max_step: f64) -> Self {
        Self::new(true, rtol, atol, max_step, 1e-4)
    }

    /// Steps of exactly `h` (the last one may be shorter to hit a stop time).
    pub fn fixed(h: f64) -> Self {
        // Tolerances only scale the Newton convergence test here.
        Self::new(false, 1e-6, 1e-6, h, h)
    }

    fn new(adaptive: bool, rtol: f64, atol: f64, max_step: f64, h: f64) -> Self {
        Sdirk3 {
            adaptive,
            tol: Tolerance::new(rtol, atol),
            max_step,
            h,
            t: 0.0,
            y: Vec::new(),
            f: Vec::new(),
            t_prev: 0.0,
            y_prev: Vec::new(),
            f_prev: Vec::new(),
            f_stale: false,
            f_prev_stale: false,
            mat: IterationMatrix::default(),
            jac_fresh: false,
            jac_valid: false,
            lu_h: f64::NAN,
            step_rate: 0.0,
            last_rate: 1.0,
            stats: SolverStats::default(),
            ys: Default::default(),
            fs: Default::default(),
            a: Vec::new(),
            delta: Vec::new(),
            weights: Vec::new(),
        }
    }

    fn eval(&mut self, sys: &dyn OdeSystem, t: f64, y: &[f64], dy: &mut [f64]) {
        self.stats.rhs_evaluations += 1;
        sys.rhs(t, y, dy);
    }

    /// Finite-difference Jacobian at the current point ([`IterationMatrix::update`]).
    fn update_jacobian(&mut self, sys: &dyn OdeSystem) {
        self.stats.rhs_evaluations += self.mat.update(sys, self.t, &self.y);
        self.stats.jacobian_evaluations += 1;
        self.jac_fresh = true;
        self.jac_valid = true;
        self.last_rate = 1.0;
    }

    /// Factor the iteration matrix `I − γhJ` (reduced over the position rows).
    fn factor(&mut self, h: f64) {
        if self.mat.factor(GAMMA * h) == Factored::New {
            self.stats.lu_decompositions += 1;
        }
        self.lu_h = h;
    }

    /// Overwrite `v` with `(I − γhJ)⁻¹ v`.
    fn solve_in_place(&mut self, v: &mut [f64]) -> bool {
        self.mat.solve(v)
    }

    /// Solve `Y = a + γ h f(ts, Y)` for stage `k` by simplified Newton from the guess in
    /// `ys[k]`; on success `fs[k]` holds the stage derivative `(Y − a)/(γ h)`.
    fn newton(&mut self, sys: &dyn OdeSystem, ts: f64, h: f64, k: usize) -> bool {
        let n = self.y.len();
        let mut ys = std::mem::take(&mut self.ys[k]);
        let mut fs = std::mem::take(&mut self.fs[k]);
        let mut delta = std::mem::take(&mut self.delta);
        // The first update may only pass with the contraction rate of the previous solve when
        // that one contracted fast (a current J); otherwise a second iteration measures it, so
        // an update that is small only because a stale, too-stiff matrix shrank it cannot pass.
        let (mut prev, mut ok) = (f64::INFINITY, false);
        let mut rate = if self.last_rate <= 0.1 {
            self.last_rate.max(0.01)
        } else {
            1.0
        };
        for it in 0..NEWTON_MAX_ITER {
            self.stats.newton_iterations += 1;
            self.eval(sys, ts, &ys, &mut fs);
            for i in 0..n {
                delta[i] = self.a[i] + GAMMA * h * fs[i] - ys[i];
            }
            if !self.solve_in_place(&mut delta) {
                break;
            }
            for i in 0..n {
                ys[i] += delta[i];
            }
            let norm = weighted_rms(&delta, &self.weights);
            if !norm.is_finite() {
                break;
            }
            if norm <= 1e-12 {
                rate = if it == 0 { 0.0 } else { rate };
                ok = true;
                break;
            }
            if it > 0 {
                rate = norm / prev;
                if rate >= 0.9 {
                    break;
                }
            }
            if rate < 1.0 && norm * rate / (1.0 - rate) <= NEWTON_TOL {
                ok = true;
                break;
            }
            prev = norm;
        }
        self.step_rate = self.step_rate.max(if ok { rate } else { 1.0 });
        self.last_rate = if ok { rate } else { 1.0 };
        if ok {
            for i in 0..n {
                fs[i] = (ys[i] - self.a[i]) / (GAMMA * h);
            }
        }
        self.ys[k] = ys;
        self.fs[k] = fs;
        self.delta = delta;
        ok
    }

    /// The three implicit stages at step `h`; false when Newton failed.
    ///
    /// Each stage starts from a guess that is second order in `h`, so Newton starts closer
    /// (LC1 continuous, 7 sheaves: 17 % fewer iterations at the tighter Newton tolerance).
    /// Stage 1 solves
    /// `Y1 = y + γh f(Y1)`, that is `Y1 ≈ y + γh f + (γh)² J f`, and `J f ≈ ḟ` is taken from
    /// the slopes at both ends of the last step. The later stage derivatives are extrapolated
    /// linearly from the earlier ones (`F2` from `f` and `F1`, `F3` from `F1` and `F2`).
    fn stages(&mut self, sys: &dyn OdeSystem, h: f64) -> bool {
        let n = self.y.len();
        self.step_rate = 0.0;
        self.tol.inverse_weights(&self.y, &mut self.weights);
        let last = self.t - self.t_prev;
        let curvature = if last > 0.0 {
            (GAMMA * h) * (GAMMA * h) / last
        } else {
            0.0
        };
        for i in 0..n {
            self.a[i] = self.y[i];
            self.ys[0][i] =
                self.y[i] + GAMMA * h * self.f[i] + curvature * (self.f[i] - self.f_prev[i]);
        }
        if !self.newton(sys, self.t + GAMMA * h, h, 0) {
            return false;
        }
        // After an input jump `F1 − f` holds the jump, which must not be extrapolated.
        let lead_2 = if self.f_stale {
            0.0
        } else {
            (C2 - GAMMA) / GAMMA
        };
        for i in 0..n {
            self.a[i] = self.y[i] + A21 * h * self.fs[0][i];
            let f2 = self.fs[0][i] + lead_2 * (self.fs[0][i] - self.f[i]);
            self.ys[1][i] = self.a[i] + GAMMA * h * f2;
        }
        if !self.newton(sys, self.t + C2 * h, h, 1) {
            return false;
        }
        const LEAD_3: f64 = (1.0 - C2) / (C2 - GAMMA);
        for i in 0..n {
            self.a[i] = self.y[i] + h * (B1 * self.fs[0][i] + B2 * self.fs[1][i]);
            let f3 = self.fs[1][i] + LEAD_3 * (self.fs[1][i] - self.fs[0][i]);
            self.ys[2][i] = self.a[i] + GAMMA * h * f3;
        }
        self.newton(sys, self.t + h, h, 2)
    }

    /// Filtered local error estimate `(I − γhJ)⁻¹ γh (F1 − 2F2 + F3)` in the WRMS norm.
    fn error(&mut self, h: f64) -> f64 {
        let n = self.y.len();
        let mut e = std::mem::take(&mut self.delta);
        for i in 0..n {
            e[i] = GAMMA * h * (self.fs[0][i] - 2.0 * self.fs[1][i] + self.fs[2][i]);
        }
        let err = if self.solve_in_place(&mut e) {
            self.tol.wrms(&e, &self.y, &self.ys[2])
        } else {
            f64::INFINITY
        };
        self.delta = e;
        err
    }
}

impl Stepper for Sdirk3 {
    fn init(&mut self, sys: &dyn OdeSystem, t0: f64, y0: &[f64]) {
        let n = y0.len();
        self.tol.bind(sys);
        self.t = t0;
        self.y = y0.to_vec();
        let mut f = vec![0.0; n];
        self.eval(sys, t0, y0, &mut f);
        self.f = f;
        self.t_prev = t0;
        self.y_prev = self.y.clone();
        self.f_prev = self.f.clone();
        self.mat = IterationMatrix::new(n, sys.second_order().min(n / 2));
        self.jac_valid = false;
        self.ys = std::array::from_fn(|_| vec![0.0; n]);
        self.fs = std::array::from_fn(|_| vec![0.0; n]);
        self.a = vec![0.0; n];
        self.delta = vec![0.0; n];
        self.weights = vec![0.0; n];
    }

    fn step(&mut self, sys: &dyn OdeSystem, t_stop: f64) -> Result<()> {
        let mut failures = 0;
        loop {
            let remaining = t_stop - self.t;
            if remaining <= 0.0 {
                return Err(Error::SolverFailed {
                    t: self.t,
                    reason: "step requested past the stop time".into(),
                });
            }
            let planned = self.h.min(self.max_step);
            let reaches_stop = super::reaches_stop(planned, self.t, t_stop);
            let h = if reaches_stop { remaining } else { planned };
            if h <= 1e-14 * self.t.abs().max(1.0) {
                return Err(Error::SolverFailed {
                    t: self.t,
                    reason: format!(
                        "step size underflow (h = {h:.3e} s): the model jumps or runs away here; \
                         check the controller gains and the inputs at this time"
                    ),
                });
            }
            if !self.jac_valid {
                self.update_jacobian(sys);
            }
            // The iteration matrix only steers Newton and filters the error estimate: one
            // within 0.1 % of the step serves (steps clipped to sample times differ by round-off).
            if self.mat.factored_for().is_none() || (h - self.lu_h).abs() > 1e-3 * h {
                self.factor(h);
            }
            let converged = self.stages(sys, h);
            // The error filter and Newton both lean on J: if Newton contracted slowly, J does not
            // describe this step (a sheave left the steep zone of its friction law, a wire went
            // slack), and a filter built from it could hide the error. Refresh J, then shrink.
            if !converged || self.step_rate > MAX_TRUSTED_RATE {
                if !self.jac_fresh {
                    self.jac_valid = false;
                    continue;
                }
                if !converged || (self.adaptive && self.step_rate > 2.0 * MAX_TRUSTED_RATE) {
                    failures += 1;
                    if failures > 40 || !self.adaptive {
                        return Err(Error::SolverFailed {
                            t: self.t,
                            reason: format!(
                                "Newton iteration does not converge (h = {h:.3e} s){}",
                                if self.adaptive {
                                    ": the model jumps or runs away here"
                                } else {
                                    ": lower solver.fixed_step_s or use solver.method = \"rosenbrock-fixed\" or \"sdirk3\""
                                }
                            ),
                        });
                    }
                    self.stats.rejected_steps += 1;
                    self.h = h * 0.25;
                    continue;
                }
            }
            let err = if self.adaptive { self.error(h) } else { 0.0 };
            if err > 1.0 {
                self.stats.rejected_steps += 1;
                self.h = next_step(h, err, 2.0);
                continue;
            }
            check_finite(self.t + h, &self.ys[2])?;
            self.t_prev = self.t;
            std::mem::swap(&mut self.y_prev, &mut self.y);
            std::mem::swap(&mut self.f_prev, &mut self.f);
            self.f_prev_stale = self.f_stale;
            self.f_stale = false;
            self.y.copy_from_slice(&self.ys[2]);
            self.f.copy_from_slice(&self.fs[2]);
            // Land on the stop exactly: `t + (t_stop − t)` can round one ulp short, and the next
            // step, one ulp long, would be refused as an underflow.
            self.t = if reaches_stop { t_stop } else { self.t + h };
            self.stats.steps += 1;
            if !self.jac_fresh && self.step_rate > REFRESH_RATE {
                self.jac_valid = false;
            }
            self.jac_fresh = false;
            if self.adaptive && h >= planned {
                // Keep the step (and so the LU) when it would grow only a little.
                let proposed = next_step(h, err, 2.0);
                self.h = if (0.9..1.5).contains(&(proposed / h)) {
                    h
                } else {
                    proposed
                };
            }
            return Ok(());
        }
    }

    fn t(&self) -> f64 {
        self.t
    }

    fn y(&self) -> &[f64] {
        &self.y
    }

    fn interpolate(&mut self, sys: &dyn OdeSystem, t: f64, out: &mut [f64]) {
        if t >= self.t {
            out.copy_from_slice(&self.y);
            return;
        }
        if self.f_prev_stale {
            // The step's inputs still hold: the caller interpolates before it changes them.
            sys.rhs(self.t_prev, &self.y_prev, &mut self.f_prev);
            self.stats.rhs_evaluations += 1;
            self.f_prev_stale = false;
        }
        let a = Knot {
            t: self.t_prev,
            y: &self.y_prev,
            f: &self.f_prev,
        };
        let b = Knot {
            t: self.t,
            y: &self.y,
            f: &self.f,
        };
        hermite(a, b, t, out);
    }

    /// Lazy: the next step's Newton starts from the derivative before the jump, and `f` at
    /// the jump is evaluated only if an output needs it (one right-hand side a sample saved).
    fn restart(&mut self, _sys: &dyn OdeSystem) {
        self.f_stale = true;
    }

    fn stats(&self) -> SolverStats {
        self.stats
    }
}
