//! The frequency-domain screen of a lift plan (docs/seas.md §11): the closed loop's frequency
//! response from the rig's heave at the crane tip to each response channel, measured once per
//! design and phase by stepped sines, predicts every channel's standard deviation, zero
//! up-crossing period and Rayleigh most probable maximum for any spectral sea state in
//! milliseconds. The prediction is linear: where it shows the valve reaching full stroke it is
//! flagged [`Prediction::saturating`], and such a sea state must go to the time domain.
//!
//! ```no_run
//! use ahc::design::{catalog::Catalog, screen};
//! use ahc::params::Params;
//! use ahc::scenario::load_case::LoadCase;
//! let p = ahc::pipeline::drive(&Params::default(), &Catalog::embedded(), 7)?.0;
//! let screen = screen::measure(&p, 7, LoadCase::Sea)?;
//! let mut sea = p.clone();
//! sea.sea.significant_wave_height_m = 2.0;
//! let prediction = screen.predict(&sea, 10_800.0)?;
//! let residual = prediction.channel("residual_m").expect("always measured");
//! println!("σ {} m, MPM {} m", residual.sigma, residual.mpm);
//! # Ok::<(), ahc::Error>(())
//! ```

use crate::control::trajectory::Reference;
use crate::environment::{self, RigMotion, motion};
use crate::extremes::{rayleigh_mpm, zero_crossing_period};
use crate::params::{Params, SeaKind};
use crate::plant::{Plant, Sample};
use crate::scenario::closed_loop;
use crate::scenario::load_case::{LoadCase, Setup};
use crate::scenario::online::{Deviation, Extent};
use crate::scenario::sea::{SATURATED_STROKE, residual};
use crate::scenario::sink::{Discard, Sink};
use crate::{Error, Result};
use serde::Serialize;
use std::f64::consts::PI;

/// Heave speed amplitudes `V = A ω` the sines are run at, one set of frequencies each [m/s]
/// (docs/seas.md §11): the sheaves' Coulomb friction and the drive's direction-dependent
/// losses make the response depend on the level of motion, so the screen is measured at four
/// levels, from a calm sea's to one past the paper's design speed, and a sea state is
/// predicted on the level of its own crane-tip speed ([`equivalent_speed`]).
pub const SINE_SPEEDS_M_S: [f64; 4] = [0.1, 0.3, 0.9, 1.8];

/// A sine whose valve stroke peaks above this has left the linear range: on a level above the
/// first, its response is replaced by the level below's ([`Screen::saturated`]).
pub const SINE_MAX_STROKE: f64 = 0.9;

/// The quantile of the valve stroke's largest value over the reference period at which a
/// prediction counts as [`Prediction::saturating`]: the most probable maximum is exceeded in
/// `1 − 1/e` ≈ 63 % of records, no margin for a flag that decides what is trusted.
pub const SATURATION_QUANTILE: f64 = 0.9;

/// Largest heave amplitude of a stepped sine [m] (the slowest sine at the fastest level asks
/// 4.5 m).
pub const SINE_AMPLITUDE_M: f64 = 5.0;

/// The default band of the stepped sines [rad/s] (docs/seas.md §11): it holds all but a few
/// per mille of the crane-tip energy of seas with peak periods from 5 to 16 s.
pub const BAND_RAD_S: (f64, f64) = (0.2, 6.0);

/// Stepped sines spaced evenly in `ln ω` over [`BAND_RAD_S`].
pub const BAND_POINTS: usize = 24;

/// Extra sines around the lift line's fundamental (±20 %), where the response peaks.
pub const LINE_POINTS: usize = 7;

/// Run-in of every sine before the fit: at least this long [s] …
const SETTLE_S: f64 = 40.0;
/// … and at least this many periods.
const SETTLE_PERIODS: f64 = 3.0;
/// Periods the amplitude and phase are fitted over.
const FIT_PERIODS: f64 = 4.0;
/// Fewest output samples a period of the fastest sine asks.
const SAMPLES_PER_PERIOD: f64 = 8.0;

/// Points of the spectral integrals of [`Screen::predict`], spread evenly over the band
/// `0.2 ω_p … 12 ω_p` of [`crate::environment::spectrum::Spectrum::cumulative`].
const PREDICT_POINTS: usize = 4000;

/// A response channel: what it reads from a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Channel {
    Residual,
    ValveStroke,
    ValveFlow,
    MotorSpeed,
    LeadTension,
    TopTension,
    PayloadTension,
}

impl Channel {
    /// The channels of a rig: with a lift line also its tensions at the hook and the payload.
    fn of(line: bool) -> Vec<Channel> {
        let mut all = vec![
            Channel::Residual,
            Channel::ValveStroke,
            Channel::ValveFlow,
            Channel::MotorSpeed,
            Channel::LeadTension,
        ];
        if line {
            all.extend([Channel::TopTension, Channel::PayloadTension]);
        }
        all
    }

    fn name(self) -> &'static str {
        match self {
            Channel::Residual => "residual_m",
            Channel::ValveStroke => "valve_stroke",
            Channel::ValveFlow => "valve_flow_m3_s",
            Channel::MotorSpeed => "motor_speed_rad_s",
            Channel::LeadTension => "lead_tension_n",
            Channel::TopTension => "top_tension_n",
            Channel::PayloadTension => "payload_tension_n",
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Channel::Residual => "m",
            Channel::ValveStroke => "-",
            Channel::ValveFlow => "m³/s",
            Channel::MotorSpeed => "rad/s",
            Channel::LeadTension | Channel::TopTension | Channel::PayloadTension => "N",
        }
    }

    fn meaning(self) -> &'static str {
        match self {
            Channel::Residual => "payload position minus its reference x − x_ref",
            Channel::ValveStroke => "effective spool stroke (±1 at the end stops)",
            Channel::ValveFlow => "valve flow to motor port A",
            Channel::MotorSpeed => "motor speed",
            Channel::LeadTension => "lead-line tension at the drum (section 0)",
            Channel::TopTension => "lift-line tension at the hook",
            Channel::PayloadTension => "lift-line tension at the payload",
        }
    }

    /// The channel's value in `s`; `None` when the sample lacks it (no drive, no line).
    fn read(self, s: &Sample) -> Option<f64> {
        let h = s.hydraulic.as_ref();
        match self {
            Channel::Residual => Some(residual(s)),
            Channel::ValveStroke => h.map(|h| h.valve_stroke),
            Channel::ValveFlow => h.map(|h| h.flow_a),
            Channel::MotorSpeed => h.map(|h| h.motor_speed),
            Channel::LeadTension => s.wire_tension.first().copied(),
            Channel::TopTension => s.line.map(|l| l.top_tension),
            Channel::PayloadTension => s.line.map(|l| l.payload_tension),
        }
    }
}

/// The closed loop's frequency response of one design and phase, from the rig's vertical
/// motion at the crane tip (the hook base) to each response channel (docs/seas.md §11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Screen {
    pub sheaves: u32,
    /// The stepped sines' frequencies, increasing [rad/s].
    pub omega_rad_s: Vec<f64>,
    /// The speed levels `V` the sines ran at, increasing [m/s].
    pub speeds_m_s: Vec<f64>,
    /// Heave amplitude of each sine, `[level][frequency]` [m].
    pub heave_amplitude_m: Vec<Vec<f64>>,
    /// The sine's valve stroke peaked above [`SINE_MAX_STROKE`], `[level][frequency]`: above
    /// the first level its response is the level below's.
    pub saturated: Vec<Vec<bool>>,
    pub channels: Vec<ChannelResponse>,
    /// Depth of the payload's centre below the mean water level with a lift line [m]
    /// (the waves' own motion there is not in the response: [`Prediction::water_motion_share`]).
    pub payload_depth_m: Option<f64>,
    /// The lift line's fundamental period with the hook held, with a lift line [s].
    pub line_period_s: Option<f64>,
    /// Simulated seconds of all sines together.
    pub simulated_s: f64,
}

/// One channel's response to heave: `H(ω)` per metre of crane-tip heave.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelResponse {
    pub name: &'static str,
    /// The channel's unit (its gain's is this per metre of heave).
    pub unit: &'static str,
    pub meaning: &'static str,
    /// `|H(ω)|` at each of [`Screen::omega_rad_s`], `[level][frequency]` [unit/m].
    pub gain: Vec<Vec<f64>>,
    /// `arg H(ω)`: the channel's phase ahead of the heave's [rad], in (−π, π].
    pub phase_rad: Vec<Vec<f64>>,
    /// RMS of what the fitted sine leaves of the channel, over the sine's RMS: harmonics,
    /// noise and the run-in's remains (small for a linear response).
    pub distortion: Vec<Vec<f64>>,
    /// The channel's mean in the hold (the static tension, the valve's offset) [unit].
    pub mean: f64,
}

/// The stepped sines of a measurement: frequencies and amplitudes (docs/seas.md §11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sines {
    /// Frequencies, increasing, each one `heave.frequency_hz` allows [rad/s].
    pub omega_rad_s: Vec<f64>,
    /// Heave speed amplitudes `V = A ω`, one set of sines each, increasing [m/s] …
    pub speeds_m_s: Vec<f64>,
    /// … with the amplitude at most this [m].
    pub max_amplitude_m: f64,
}

impl Sines {
    /// The default sines: [`BAND_POINTS`] spaced evenly in `ln ω` over [`BAND_RAD_S`], with
    /// [`LINE_POINTS`] more over ±20 % of the line's fundamental `2π / line_period_s` when it
    /// lies in the band; at the speeds [`SINE_SPEEDS_M_S`], amplitude at most
    /// [`SINE_AMPLITUDE_M`].
    pub fn new(line_period_s: Option<f64>) -> Sines {
        let (lo, hi) = BAND_RAD_S;
        let ratio = (hi / lo).ln() / (BAND_POINTS - 1) as f64;
        let mut omega: Vec<f64> = (0..BAND_POINTS)
            .map(|i| lo * (ratio * i as f64).exp())
            .collect();
        if let Some(period) = line_period_s {
            let wn = 2.0 * PI / period;
            if (lo..=hi).contains(&wn) {
                omega.extend(
                    (0..LINE_POINTS)
                        .map(|i| wn * (0.8 + 0.4 * i as f64 / (LINE_POINTS - 1) as f64)),
                );
            }
        }
        omega.sort_by(f64::total_cmp);
        omega.dedup_by(|a, b| (*a / *b - 1.0).abs() < 1e-3);
        Sines {
            omega_rad_s: omega,
            speeds_m_s: SINE_SPEEDS_M_S.to_vec(),
            max_amplitude_m: SINE_AMPLITUDE_M,
        }
    }

    /// Heave amplitude of the sine at `omega` on level `speed`: `speed / ω`, at most
    /// `max_amplitude_m` [m].
    pub fn amplitude(&self, speed: f64, omega: f64) -> f64 {
        (speed / omega).min(self.max_amplitude_m)
    }

    /// At least two frequencies, increasing, each within `heave.frequency_hz`'s range;
    /// increasing positive speeds; an amplitude within `heave.amplitude_m`'s.
    fn check(&self) -> Result<()> {
        let omega = &self.omega_rad_s;
        let (lo, hi) = (2.0 * PI * 0.01, 2.0 * PI * 2.0);
        let allowed = format!(
            "at least two increasing frequencies within heave.frequency_hz's {lo:.4}…{hi:.3} rad/s"
        );
        if omega.len() < 2 {
            return Err(Error::invalid("omega_rad_s", omega.len(), allowed));
        }
        for (i, w) in omega.iter().enumerate() {
            let rising = i == 0 || *w > omega[i - 1];
            if !(w.is_finite() && (lo..=hi).contains(w) && rising) {
                return Err(Error::invalid(format!("omega_rad_s[{i}]"), w, allowed));
            }
        }
        let v = &self.speeds_m_s;
        for (i, speed) in v.iter().enumerate() {
            let rising = i == 0 || *speed > v[i - 1];
            if !(*speed > 0.0 && speed.is_finite() && rising) {
                return Err(Error::invalid(
                    format!("speeds_m_s[{i}]"),
                    speed,
                    "increasing speeds > 0 m/s, at least one",
                ));
            }
        }
        if v.is_empty() {
            return Err(Error::invalid("speeds_m_s", "[]", "at least one speed"));
        }
        let a = self.max_amplitude_m;
        Params::check_as(
            "heave.amplitude_m",
            "max_amplitude_m",
            &toml::Value::Float(a),
        )?;
        if a <= 0.0 {
            return Err(Error::invalid("max_amplitude_m", a, "> 0"));
        }
        Ok(())
    }
}

/// Measure the screen of one design and phase with the default sines ([`Sines::new`]):
/// `params` is the phase's parameter set exactly as the time-domain run uses it (the drive
/// already sized, e.g. by `pipeline::drive`; with a lift line `line.length_m > 0` from
/// `scenario::lift::Phase::params`), `case` the stationary hold [`LoadCase::Sea`] — the only
/// case whose reference does not move. The sea keys are not used: each sine replaces the sea
/// (docs/seas.md §11).
pub fn measure(params: &Params, sheaves: u32, case: LoadCase) -> Result<Screen> {
    Params::check_sheaves("sheaves", sheaves)?;
    let plant = Plant::hydraulic(params, sheaves)?;
    let line_period = plant.rig.lift.as_ref().map(|l| l.lumped_period());
    measure_with(params, sheaves, case, &Sines::new(line_period))
}

/// [`measure`] with the sines `sines`, run in parallel (rayon).
pub fn measure_with(
    params: &Params,
    sheaves: u32,
    case: LoadCase,
    sines: &Sines,
) -> Result<Screen> {
    use rayon::prelude::*;
    if case != LoadCase::Sea {
        return Err(Error::invalid(
            "case",
            format!("{case:?}"),
            "Sea: the screen measures the stationary hold",
        ));
    }
    Params::check_sheaves("sheaves", sheaves)?;
    sines.check()?;
    let plant = Plant::hydraulic(params, sheaves)?;
    let channels = Channel::of(plant.rig.lift.is_some());
    let omega = &sines.omega_rad_s;
    let runs: Vec<(f64, f64)> = (sines.speeds_m_s.iter())
        .flat_map(|v| omega.iter().map(move |w| (*v, *w)))
        .collect();
    let fits = runs
        .par_iter()
        .map(|&(v, w)| sine(params, sheaves, w, sines.amplitude(v, w), &channels))
        .collect::<Result<Vec<_>>>()?;
    let valve = 1
        + (channels.iter())
            .position(|c| *c == Channel::ValveStroke)
            .expect("every rig has a valve channel");
    let saturated: Vec<Vec<bool>> = (fits.chunks(omega.len()))
        .map(|l| l.iter().map(|f| f.peak(valve) > SINE_MAX_STROKE).collect())
        .collect();
    // Level by level, a saturated sine's fit is the one below's (that may be one below it).
    let mut levels: Vec<Vec<&SineFit>> = Vec::with_capacity(saturated.len());
    for (l, chunk) in fits.chunks(omega.len()).enumerate() {
        let level = (chunk.iter().enumerate())
            .map(|(i, f)| {
                if l > 0 && saturated[l][i] {
                    levels[l - 1][i]
                } else {
                    f
                }
            })
            .collect();
        levels.push(level);
    }
    let responses = channels
        .iter()
        .enumerate()
        .map(|(c, channel)| {
            let k = c + 1;
            let each = |f: &dyn Fn(&SineFit) -> f64| -> Vec<Vec<f64>> {
                levels
                    .iter()
                    .map(|l| l.iter().map(|x| f(x)).collect())
                    .collect()
            };
            ChannelResponse {
                name: channel.name(),
                unit: channel.unit(),
                meaning: channel.meaning(),
                gain: each(&|f| f.response(k).0),
                phase_rad: each(&|f| f.response(k).1),
                distortion: each(&|f| f.distortion(k)),
                mean: fits.iter().map(|f| f.mean(k)).sum::<f64>() / fits.len() as f64,
            }
        })
        .collect();
    let lift = plant.rig.lift.as_ref();
    Ok(Screen {
        sheaves,
        omega_rad_s: omega.clone(),
        speeds_m_s: sines.speeds_m_s.clone(),
        heave_amplitude_m: (sines.speeds_m_s.iter())
            .map(|v| omega.iter().map(|w| sines.amplitude(*v, *w)).collect())
            .collect(),
        saturated,
        channels: responses,
        payload_depth_m: lift.map(|_| plant.payload_depth()),
        line_period_s: lift.map(|l| l.lumped_period()),
        simulated_s: fits.iter().map(|f| f.duration_s).sum(),
    })
}

/// The stepped sine at `omega`: the hold under `z = A sin ωt` from the compensated rest state,
/// run in, then every channel fitted (docs/seas.md §11).
fn sine(
    p: &Params,
    sheaves: u32,
    omega: f64,
    amplitude_m: f64,
    channels: &[Channel],
) -> Result<SineFit> {
    let mut q = p.clone();
    q.sea.kind = SeaKind::Sinusoid;
    q.heave.frequency_hz = omega / (2.0 * PI);
    q.heave.amplitude_m = amplitude_m;
    let plant = Plant::hydraulic(&q, sheaves)?;
    let mut motion = RigMotion::from_params(&q)?;
    let period = 2.0 * PI / omega;
    let from_s = SETTLE_S.max(SETTLE_PERIODS * period);
    let duration_s = from_s + FIT_PERIODS * period;
    let mut fit = SineFit::new(omega, from_s, duration_s, channels.to_vec());
    let y0 = plant.steady_state(motion.at(0.0), 0.0);
    let hold = Reference::hold();
    closed_loop::run_into(&q, &plant, &mut motion, &hold, &y0, duration_s, &mut fit)?;
    // Eight samples a period keep the fit far from aliasing (and its Gram matrix regular).
    if (fit.samples as f64) < SAMPLES_PER_PERIOD * FIT_PERIODS {
        return Err(Error::invalid(
            "solver.output_interval_s",
            q.solver.output_interval_s,
            format!("at most 1/{SAMPLES_PER_PERIOD} of the period of {omega:.3} rad/s"),
        ));
    }
    fit.solve();
    Ok(fit)
}

/// Least squares of `y ≈ a sin ωt + b cos ωt + c + d τ` (`τ` the time from the window's middle
/// over its length: a slow drift left by the run-in) of the heave and every channel, over the
/// samples from `from_s` on (docs/seas.md §11): one Gram matrix, a right-hand side per signal.
/// Signal 0 is the heave, signal `c + 1` channel `c`.
struct SineFit {
    omega: f64,
    from_s: f64,
    duration_s: f64,
    channels: Vec<Channel>,
    gram: [[f64; 4]; 4],
    rhs: Vec<[f64; 4]>,
    squares: Vec<f64>,
    samples: usize,
    /// Coefficients `[a, b, c, d]` per signal, once solved.
    solved: Vec<[f64; 4]>,
}

impl SineFit {
    fn new(omega: f64, from_s: f64, duration_s: f64, channels: Vec<Channel>) -> SineFit {
        let n = channels.len() + 1;
        SineFit {
            omega,
            from_s,
            duration_s,
            channels,
            gram: [[0.0; 4]; 4],
            rhs: vec![[0.0; 4]; n],
            squares: vec![0.0; n],
            samples: 0,
            solved: Vec::new(),
        }
    }

    fn basis(&self, t: f64) -> [f64; 4] {
        let (s, c) = (self.omega * t).sin_cos();
        let mid = 0.5 * (self.from_s + self.duration_s);
        [s, c, 1.0, (t - mid) / (self.duration_s - self.from_s)]
    }

    /// The coefficients of every signal (the normal equations by Cholesky: the Gram matrix
    /// of four independent functions over ≥ 32 samples is positive definite).
    fn solve(&mut self) {
        let g = &self.gram;
        let mut l = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..=i {
                let s = g[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
                l[i][j] = if i == j { s.sqrt() } else { s / l[j][j] };
            }
        }
        self.solved = (self.rhs.iter())
            .map(|r| {
                let mut y = [0.0; 4];
                for i in 0..4 {
                    y[i] = (r[i] - (0..i).map(|k| l[i][k] * y[k]).sum::<f64>()) / l[i][i];
                }
                let mut x = [0.0; 4];
                for i in (0..4).rev() {
                    x[i] = (y[i] - (i + 1..4).map(|k| l[k][i] * x[k]).sum::<f64>()) / l[i][i];
                }
                x
            })
            .collect();
    }

    /// `(|Y/Z|, arg(Y/Z))` of signal `k` against the heave (signal 0), phasors `a + i b`.
    fn response(&self, k: usize) -> (f64, f64) {
        let ([ya, yb, ..], [za, zb, ..]) = (self.solved[k], self.solved[0]);
        let gain = ya.hypot(yb) / za.hypot(zb);
        let phase = yb.atan2(ya) - zb.atan2(za);
        (gain, (phase + PI).rem_euclid(2.0 * PI) - PI)
    }

    /// Misfit RMS of signal `k` over its fitted sine's RMS.
    fn distortion(&self, k: usize) -> f64 {
        let x = self.solved[k];
        let fitted: f64 = (0..4).map(|i| x[i] * self.rhs[k][i]).sum();
        let misfit = ((self.squares[k] - fitted) / self.samples as f64)
            .max(0.0)
            .sqrt();
        let sine = x[0].hypot(x[1]) / 2f64.sqrt();
        if sine > 0.0 { misfit / sine } else { 0.0 }
    }

    /// The largest `|mean| + amplitude` of signal `k`'s fitted sine.
    fn peak(&self, k: usize) -> f64 {
        let [a, b, c, _] = self.solved[k];
        c.abs() + a.hypot(b)
    }

    /// The fitted mean of signal `k` at the window's middle.
    fn mean(&self, k: usize) -> f64 {
        self.solved[k][2]
    }
}

impl Sink for SineFit {
    fn push(&mut self, s: &Sample) -> Result<()> {
        if s.t < self.from_s - 1e-9 {
            return Ok(());
        }
        let phi = self.basis(s.t);
        for i in 0..4 {
            for j in 0..4 {
                self.gram[i][j] += phi[i] * phi[j];
            }
        }
        let mut add = |k: usize, y: f64| {
            for i in 0..4 {
                self.rhs[k][i] += phi[i] * y;
            }
            self.squares[k] += y * y;
        };
        add(0, s.heave);
        for (c, channel) in self.channels.iter().enumerate() {
            let y = channel.read(s).ok_or_else(|| {
                Error::invalid(
                    "drive",
                    "a sample without the channel",
                    format!("a hydraulic drive that records {}", channel.name()),
                )
            })?;
            add(c + 1, y);
        }
        self.samples += 1;
        Ok(())
    }
}

/// The speed amplitude `V` of the sine whose friction is the Gaussian crane-tip speed's of
/// standard deviation `sigma_v` (docs/seas.md §11): a relay (Coulomb) force `F` has the
/// describing function `4F/(πV)` under a sine of amplitude `V` and `√(2/π) F/σ` under Gaussian
/// motion of standard deviation `σ` (Gelb & Vander Velde, *Multiple-Input Describing
/// Functions and Nonlinear System Design*, 1968); they agree at `V = √(8/π) σ ≈ 1.60 σ`.
pub fn equivalent_speed(sigma_v: f64) -> f64 {
    (8.0 / PI).sqrt() * sigma_v
}

/// The period over which the most probable maximum is the [`SATURATION_QUANTILE`] quantile of
/// the maximum over `reference_period_s` ([`ChannelPrediction::quantile`]).
fn quantile_period(reference_period_s: f64) -> f64 {
    reference_period_s / -SATURATION_QUANTILE.ln()
}

/// `f` at `x` of the values `f(j)` at the increasing abscissae `at[j]`, linear in `ln x`;
/// `f` of the nearest end outside them.
fn interpolate(at: &[f64], x: f64, f: impl Fn(usize) -> f64) -> f64 {
    let j = at.partition_point(|a| *a < x);
    if j == 0 {
        return f(0);
    }
    if j == at.len() {
        return f(j - 1);
    }
    let share = (x / at[j - 1]).ln() / (at[j] / at[j - 1]).ln();
    let (f0, f1) = (f(j - 1), f(j));
    f0 + share * (f1 - f0)
}

/// The screen's prediction for one sea state (docs/seas.md §11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Prediction {
    pub hs_m: f64,
    pub tp_s: f64,
    pub reference_period_s: f64,
    /// The speed level the gains are taken at: [`equivalent_speed`] of the crane tip's speed
    /// standard deviation `√m2` (held at the measured levels' ends outside them) [m/s].
    pub equivalent_speed_m_s: f64,
    pub channels: Vec<ChannelPrediction>,
    /// The valve stroke's mean plus its [`SATURATION_QUANTILE`] quantile of the largest value
    /// over the reference period reaches full stroke ([`SATURATED_STROKE`]): the drive leaves
    /// the linear range, and the prediction must not be trusted.
    pub saturating: bool,
    /// Share of the crane-tip heave's variance outside the measured frequencies, where the
    /// gains are held at the band's end values.
    pub unmeasured_share: f64,
    /// The waves' own vertical motion at the payload's depth over the surface's, at the peak
    /// frequency, `e^{−k_p d}` (`k_p = ω_p²/g`; 0 without a lift line): the screen leaves it
    /// out, so it holds where this is small (deep stations), not in the splash zone.
    pub water_motion_share: f64,
}

/// One channel's statistics in a sea state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelPrediction {
    pub name: &'static str,
    pub unit: &'static str,
    /// Standard deviation `σ = √m0` of the response [unit].
    pub sigma: f64,
    /// Zero up-crossing period `2π √(m0/m2)` [s].
    pub tz_s: f64,
    /// Rayleigh most probable maximum of the deviation from the mean, `σ √(2 ln(T/Tz))`
    /// [unit].
    pub mpm: f64,
    /// The [`SATURATION_QUANTILE`] quantile `q` of that maximum, `σ √(2 ln(T/(Tz (−ln q))))`:
    /// the largest of `N` Rayleigh peaks stays below `x` with probability
    /// `exp(−N e^{−x²/2σ²})` (docs/seas.md §10), the MPM over the period `T/(−ln q)` [unit].
    pub quantile: f64,
    /// The channel's mean in the hold ([`ChannelResponse::mean`]) [unit].
    pub mean: f64,
}

impl Prediction {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&ChannelPrediction> {
        self.channels.iter().find(|c| c.name == name)
    }
}

impl Screen {
    /// The response called `name`.
    pub fn channel(&self, name: &str) -> Option<&ChannelResponse> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// The prediction for the sea state of `sea_params` (its spectrum, JONSWAP for
    /// `sea.kind = "sinusoid"` as in LC3; through the vessel RAO to the crane tip) over
    /// `reference_period_s` (docs/seas.md §11): per channel `m0 = ∫ |H|² S_tip dω` and
    /// `m2 = ∫ ω² |H|² S_tip dω`, σ, `Tz` ([`zero_crossing_period`]) and the Rayleigh MPM
    /// ([`rayleigh_mpm`], which refuses `T` shorter than 10 `Tz`); `saturating` when the valve's
    /// mean plus its MPM reaches full stroke.
    pub fn predict(&self, sea_params: &Params, reference_period_s: f64) -> Result<Prediction> {
        let sea = environment::irregular(sea_params);
        for (key, value) in [
            (
                "sea.significant_wave_height_m",
                sea.sea.significant_wave_height_m,
            ),
            ("sea.peak_period_s", sea.sea.peak_period_s),
        ] {
            Params::check_as(key, key, &toml::Value::Float(value))?;
        }
        self.prediction(&sea, reference_period_s)
    }

    /// [`Screen::predict`] of an irregular `sea` whose keys are not checked against their
    /// ranges (the Hs search may step past them).
    fn prediction(&self, sea: &Params, reference_period_s: f64) -> Result<Prediction> {
        let spectrum = motion::spectrum(sea).ok_or_else(|| {
            Error::invalid(
                "sea.kind",
                sea.sea.kind.name(),
                "a spectral sea (jonswap or pierson-moskowitz) for the screen",
            )
        })?;
        let wp = 2.0 * PI / spectrum.peak_period_s();
        let (lo, hi) = (0.2 * wp, 12.0 * wp);
        let dw = (hi - lo) / (PREDICT_POINTS - 1) as f64;
        let omega: Vec<f64> = (0..PREDICT_POINTS).map(|i| lo + i as f64 * dw).collect();
        let tip = motion::crane_tip_spectrum(sea, &omega).expect("a spectral sea")?;
        let trapezoid = |f: &dyn Fn(usize) -> f64| -> f64 {
            (1..omega.len()).map(|i| 0.5 * (f(i - 1) + f(i)) * dw).sum()
        };
        let tip_m0 = trapezoid(&|i| tip[i]);
        if !(tip_m0 > 0.0 && tip_m0.is_finite()) {
            return Err(Error::invalid(
                "vessel.rao",
                &sea.vessel.rao,
                "a vessel whose crane tip heaves in the sea state",
            ));
        }
        let speed = equivalent_speed(trapezoid(&|i| omega[i].powi(2) * tip[i]).sqrt());
        let (w_lo, w_hi) = (
            self.omega_rad_s[0],
            self.omega_rad_s[self.omega_rad_s.len() - 1],
        );
        let outside = trapezoid(&|i| {
            let w = omega[i];
            if (w_lo..=w_hi).contains(&w) {
                0.0
            } else {
                tip[i]
            }
        });
        let channels = (self.channels.iter())
            .map(|c| {
                let g2: Vec<f64> = (omega.iter())
                    .map(|w| self.gain_at(c, speed, *w).powi(2))
                    .collect();
                let m0 = trapezoid(&|i| g2[i] * tip[i]);
                let m2 = trapezoid(&|i| omega[i].powi(2) * g2[i] * tip[i]);
                let sigma = m0.sqrt();
                let tz_s = zero_crossing_period(m0, m2)?;
                Ok(ChannelPrediction {
                    name: c.name,
                    unit: c.unit,
                    sigma,
                    tz_s,
                    mpm: rayleigh_mpm(sigma, reference_period_s, tz_s)?,
                    quantile: rayleigh_mpm(sigma, quantile_period(reference_period_s), tz_s)?,
                    mean: c.mean,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let saturating = channels
            .iter()
            .find(|c| c.name == Channel::ValveStroke.name())
            .is_some_and(|v| v.mean.abs() + v.quantile >= SATURATED_STROKE);
        let water_motion_share = match self.payload_depth_m {
            Some(d) if d > 0.0 => (-wp * wp / sea.environment.gravity_m_s2 * d).exp(),
            _ => 0.0,
        };
        Ok(Prediction {
            hs_m: spectrum.hs_m(),
            tp_s: spectrum.peak_period_s(),
            reference_period_s,
            equivalent_speed_m_s: speed,
            channels,
            saturating,
            unmeasured_share: outside / tip_m0,
            water_motion_share,
        })
    }

    /// `|H(ω)|` of `c` at the speed level `speed` [m/s] and frequency `w` [rad/s]: linear in
    /// `ln |H|` against `ln ω` between the measured frequencies and against `ln V` between the
    /// measured levels; held at the end values outside them (docs/seas.md §11).
    pub fn gain_at(&self, c: &ChannelResponse, speed: f64, w: f64) -> f64 {
        let ln_gain = |level: usize| -> f64 {
            let (x, y) = (&self.omega_rad_s, &c.gain[level]);
            interpolate(x, w, |j| y[j].max(f64::MIN_POSITIVE).ln())
        };
        interpolate(&self.speeds_m_s, speed, ln_gain).exp()
    }

    /// The significant wave height at which channel `channel`'s predicted MPM over
    /// `reference_period_s` reaches `limit` (a deviation from its mean, in its unit), at the
    /// peak period and other sea keys of `sea_params` (docs/seas.md §11). On one speed level
    /// with a fixed spectral shape σ ∝ Hs, and the first step `Hs · limit / MPM(Hs)` is exact;
    /// the level follows the sea's speed and JONSWAP with `sea.gamma = 0` takes DNV-RP-C205's γ
    /// from Hs, so secant steps on `ln MPM` against `ln Hs` follow until the MPM is `limit`
    /// within 1e-9 of it. The result may lie outside `sea.significant_wave_height_m`'s range:
    /// a bracket, not a sea state.
    pub fn hs_at(
        &self,
        sea_params: &Params,
        channel: &str,
        limit: f64,
        reference_period_s: f64,
    ) -> Result<f64> {
        if self.channel(channel).is_none() {
            let names: Vec<&str> = self.channels.iter().map(|c| c.name).collect();
            return Err(Error::invalid("channel", channel, names.join(", ")));
        }
        if !(limit > 0.0 && limit.is_finite()) {
            return Err(Error::invalid("limit", limit, "> 0 and finite"));
        }
        let mut sea = environment::irregular(sea_params);
        self.predict(&sea, reference_period_s)?;
        let mut miss = |ln_hs: f64| -> Result<f64> {
            sea.sea.significant_wave_height_m = ln_hs.exp();
            let p = self.prediction(&sea, reference_period_s)?;
            let mpm = p.channel(channel).expect("checked above").mpm;
            if mpm.is_nan() || mpm <= 0.0 {
                return Err(Error::invalid(
                    "channel",
                    channel,
                    "a channel that responds to heave (its predicted MPM is 0)",
                ));
            }
            Ok((mpm / limit).ln())
        };
        // Secant steps on ln MPM against ln Hs, from the linear step (slope 1).
        let mut x0 = sea_params.sea.significant_wave_height_m.ln();
        let mut f0 = miss(x0)?;
        let mut x1 = x0 - f0;
        const STEPS: usize = 50;
        for _ in 0..STEPS {
            let f1 = miss(x1)?;
            if f1.abs() < 1e-9 {
                return Ok(x1.exp());
            }
            if f1 == f0 {
                break;
            }
            let x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
            (x0, f0, x1) = (x1, f1, x2);
        }
        Err(Error::invalid(
            "limit",
            limit,
            format!("a limit the {channel} MPM reaches, found within {STEPS} secant steps"),
        ))
    }

    /// The significant wave height at which the prediction turns [`Prediction::saturating`]
    /// (the valve's mean plus its [`SATURATION_QUANTILE`] quantile reaches full stroke), at the
    /// peak period of `sea_params`: above it the screen is not to be trusted.
    pub fn saturation_hs(&self, sea_params: &Params, reference_period_s: f64) -> Result<f64> {
        let name = Channel::ValveStroke.name();
        let mean = self.channel(name).expect("always measured").mean;
        let period = quantile_period(reference_period_s);
        self.hs_at(sea_params, name, SATURATED_STROKE - mean.abs(), period)
    }
}

/// One LC3 record of a sea state, per screen channel: what [`Screen::predict`] predicts, as the
/// time domain gives it (docs/seas.md §11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Recorded {
    pub channels: Vec<RecordedChannel>,
    /// Time with the valve at its stops over the record [s].
    pub saturation_time_s: f64,
}

/// One channel over a record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordedChannel {
    pub name: &'static str,
    pub unit: &'static str,
    pub mean: f64,
    /// Standard deviation [unit].
    pub sigma: f64,
    /// Largest deviation from the mean, either way [unit].
    pub max_deviation: f64,
    /// Largest magnitude (the valve: its largest stroke) [unit].
    pub max_abs: f64,
}

impl Recorded {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&RecordedChannel> {
        self.channels.iter().find(|c| c.name == name)
    }
}

/// Every screen channel's values after the run-in.
struct ChannelRecord {
    from_s: f64,
    channels: Vec<Channel>,
    deviation: Vec<Deviation>,
    extent: Vec<Extent>,
}

impl Sink for ChannelRecord {
    fn push(&mut self, s: &Sample) -> Result<()> {
        if s.t < self.from_s - 1e-9 {
            return Ok(());
        }
        for (c, channel) in self.channels.iter().enumerate() {
            let y = channel.read(s).unwrap_or(0.0);
            self.deviation[c].push(y);
            self.extent[c].push(y);
        }
        Ok(())
    }
}

/// The time domain's answer for the sea state of `params` (its drive, its sea): one LC3 record
/// ([`LoadCase::Sea`]) of `record_s` after the run-in (default `load_cases.sea_duration_s`),
/// per channel of the screen its mean, σ and largest deviation, the values streamed and none
/// kept but the channels' (docs/seas.md §11). A check of the screen at a cell that matters.
pub fn record(params: &Params, sheaves: u32, record_s: Option<f64>) -> Result<Recorded> {
    let setup = Setup::new(params, sheaves, LoadCase::Sea, record_s)?;
    let p = setup.params();
    let from_s = p.load_cases.sea_settling_s;
    let expected = setup.samples();
    let channels = Channel::of(p.line.length_m > 0.0);
    let mut sink = ChannelRecord {
        from_s,
        deviation: vec![Deviation::with_capacity(expected); channels.len()],
        extent: vec![Extent::default(); channels.len()],
        channels,
    };
    let (summary, _) = setup.run(&mut sink, &mut Discard)?;
    let channels = (sink.channels.iter().enumerate())
        .map(|(c, channel)| {
            let (mean, sigma) = sink.deviation[c].mean_std();
            let range = sink.extent[c].range();
            RecordedChannel {
                name: channel.name(),
                unit: channel.unit(),
                mean,
                sigma,
                max_deviation: (range.max - mean).max(mean - range.min),
                max_abs: range.max.abs().max(range.min.abs()),
            }
        })
        .collect();
    Ok(Recorded {
        channels,
        saturation_time_s: summary.sea.map_or(0.0, |s| s.saturation_time_s),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::spectrum::Spectrum;

    /// A screen whose every channel has the gain `gain` at every frequency and level.
    fn flat(gain: f64) -> Screen {
        let omega = Sines::new(None).omega_rad_s;
        let speeds = SINE_SPEEDS_M_S.to_vec();
        let grid = |v: f64| vec![vec![v; omega.len()]; speeds.len()];
        let channels = Channel::of(false)
            .into_iter()
            .map(|c| ChannelResponse {
                name: c.name(),
                unit: c.unit(),
                meaning: c.meaning(),
                gain: grid(gain),
                phase_rad: grid(0.0),
                distortion: grid(0.0),
                mean: 0.0,
            })
            .collect();
        Screen {
            sheaves: 7,
            heave_amplitude_m: grid(0.1),
            saturated: vec![vec![false; omega.len()]; speeds.len()],
            omega_rad_s: omega,
            speeds_m_s: speeds,
            channels,
            payload_depth_m: None,
            line_period_s: None,
            simulated_s: 0.0,
        }
    }

    fn sea(hs: f64, tp: f64, kind: SeaKind, gamma: f64) -> Params {
        let mut p = Params::default();
        p.sea.kind = kind;
        p.sea.significant_wave_height_m = hs;
        p.sea.peak_period_s = tp;
        p.sea.gamma = gamma;
        p
    }

    /// Source: the definition of Hm0 (`m0 = Hs²/16`, docs/seas.md §1). Through a flat gain `g`
    /// (unit RAO) a channel's σ is `g Hs/4` within 0.5 % (the integral's band holds all but
    /// ≈ 1e-5 of `m0`; the spectra themselves are normalized to 1e-4), its Tz is the heave's,
    /// its MPM `σ √(2 ln(T/Tz))`; and the Hs at which the MPM reaches a limit is the one at
    /// which the prediction gives it, for PM and for JONSWAP with DNV's γ(Hs, Tp).
    #[test]
    fn a_flat_gain_gives_gain_times_hs_over_4() {
        let g = 0.37;
        let screen = flat(g);
        for (kind, gamma) in [(SeaKind::PiersonMoskowitz, 0.0), (SeaKind::Jonswap, 3.3)] {
            for (hs, tp) in [(1.0, 8.0), (2.5, 10.0)] {
                let p = screen.predict(&sea(hs, tp, kind, gamma), 10_800.0).unwrap();
                let heave = flat(1.0)
                    .predict(&sea(hs, tp, kind, gamma), 10_800.0)
                    .unwrap();
                for c in &p.channels {
                    let r = c.sigma / (g * hs / 4.0);
                    assert!(
                        (r - 1.0).abs() < 5e-3,
                        "{kind:?} Hs {hs}: {} σ ratio {r}",
                        c.name
                    );
                    assert!((c.tz_s / heave.channels[0].tz_s - 1.0).abs() < 1e-12);
                    let mpm = c.sigma * (2.0 * (10_800.0 / c.tz_s).ln()).sqrt();
                    assert!((c.mpm / mpm - 1.0).abs() < 1e-12);
                    assert!(c.quantile > c.mpm);
                }
                assert_eq!(p.unmeasured_share, heave.unmeasured_share);
                assert!(p.unmeasured_share < 1e-2, "{}", p.unmeasured_share);
            }
        }
        // The Hs search lands on the limit, with a γ that follows Hs too.
        let p = sea(1.0, 8.0, SeaKind::Jonswap, 0.0);
        let hs = screen.hs_at(&p, "residual_m", 0.5, 10_800.0).unwrap();
        let mut q = p.clone();
        q.sea.significant_wave_height_m = hs;
        let mpm = screen.predict(&q, 10_800.0).unwrap().channels[0].mpm;
        assert!((mpm / 0.5 - 1.0).abs() < 1e-8, "Hs {hs}: MPM {mpm}");
        // The Tz of a PM spectrum: 2π √(m0/m2), here against the spectrum's own m0 at Tp 8 s,
        // Tz/Tp ≈ 0.71 (DNV-RP-C205 §3.5.5: Tz = 0.7104 Tp for PM).
        let pm = flat(1.0)
            .predict(&sea(2.0, 8.0, SeaKind::PiersonMoskowitz, 0.0), 10_800.0)
            .unwrap();
        let tz = pm.channels[0].tz_s / 8.0;
        assert!((tz - 0.7104).abs() < 0.01, "Tz/Tp {tz}");
        let m0 = Spectrum::PiersonMoskowitz {
            hs_m: 2.0,
            tp_s: 8.0,
        }
        .m0();
        assert!((pm.channels[0].sigma / m0.sqrt() - 1.0).abs() < 5e-3);
    }

    /// A prediction's valve flag: the valve's mean plus its 90 % quantile at full stroke.
    #[test]
    fn the_valve_flag_and_its_hs_agree() {
        let screen = flat(0.4);
        let p = sea(1.0, 8.0, SeaKind::Jonswap, 3.3);
        let hs = screen.saturation_hs(&p, 10_800.0).unwrap();
        for (h, saturating) in [(0.98 * hs, false), (1.02 * hs, true)] {
            let mut q = p.clone();
            q.sea.significant_wave_height_m = h;
            assert_eq!(screen.predict(&q, 10_800.0).unwrap().saturating, saturating);
        }
    }

    /// Bad input is an error naming the key, never a panic or NaN.
    #[test]
    fn bad_input_names_its_key() {
        let key = |e: Error| match e {
            Error::InvalidParameter { key, .. } => key,
            other => panic!("{other:?}"),
        };
        let screen = flat(1.0);
        let p = sea(1.0, 8.0, SeaKind::Jonswap, 0.0);
        let mut record = p.clone();
        record.sea.kind = SeaKind::TimeSeries;
        assert_eq!(
            key(screen.predict(&record, 10_800.0).unwrap_err()),
            "sea.kind"
        );
        let mut negative = p.clone();
        negative.sea.significant_wave_height_m = -1.0;
        let e = screen.predict(&negative, 10_800.0).unwrap_err();
        assert_eq!(key(e), "sea.significant_wave_height_m");
        let e = screen.predict(&p, 10.0).unwrap_err();
        assert_eq!(key(e), "reference_period_s");
        let e = screen.hs_at(&p, "nothing", 1.0, 10_800.0).unwrap_err();
        assert_eq!(key(e), "channel");
        for limit in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = screen.hs_at(&p, "residual_m", limit, 10_800.0).unwrap_err();
            assert_eq!(key(e), "limit");
        }
        let e = measure(&Params::default(), 7, LoadCase::Heave).unwrap_err();
        assert_eq!(key(e), "case");
        let e = measure(&Params::default(), 0, LoadCase::Sea).unwrap_err();
        assert_eq!(key(e), "sheaves");
        let mut sines = Sines::new(None);
        sines.omega_rad_s.swap(0, 1);
        let e = measure_with(&Params::default(), 7, LoadCase::Sea, &sines).unwrap_err();
        assert_eq!(key(e), "omega_rad_s[1]");
        sines.omega_rad_s = vec![1.0, 20.0];
        let e = measure_with(&Params::default(), 7, LoadCase::Sea, &sines).unwrap_err();
        assert_eq!(key(e), "omega_rad_s[1]");
        let mut sines = Sines::new(None);
        sines.speeds_m_s = vec![0.3, 0.1];
        let e = measure_with(&Params::default(), 7, LoadCase::Sea, &sines).unwrap_err();
        assert_eq!(key(e), "speeds_m_s[1]");
        sines.speeds_m_s = vec![];
        let e = measure_with(&Params::default(), 7, LoadCase::Sea, &sines).unwrap_err();
        assert_eq!(key(e), "speeds_m_s");
        let mut sines = Sines::new(None);
        sines.max_amplitude_m = 0.0;
        let e = measure_with(&Params::default(), 7, LoadCase::Sea, &sines).unwrap_err();
        assert_eq!(key(e), "max_amplitude_m");
        // Samples too sparse for the fastest sine.
        let mut coarse = Params::default();
        coarse.solver.output_interval_s = 0.5;
        let sines = Sines {
            omega_rad_s: vec![0.5, 6.0],
            speeds_m_s: vec![0.1],
            max_amplitude_m: 1.0,
        };
        let e = measure_with(&coarse, 7, LoadCase::Sea, &sines).unwrap_err();
        assert_eq!(key(e), "solver.output_interval_s");
    }

    /// The fit recovers a known response: heave `A sin ωt`, residual `B sin(ωt + φ) + c + d t`
    /// plus its second harmonic `h sin 2ωt`, sampled every 10 ms over 4 periods: gain `B/A`
    /// to 1e-3 of it, phase `φ` to 1e-3 rad, mean `c` at the window's middle to 1e-5, and the
    /// distortion `h/B` (the harmonic is what the sine leaves) to 1 % of it.
    #[test]
    fn the_fit_recovers_gain_phase_mean_and_distortion() {
        let (w, a, b, phi, c, d, h) = (0.7, 0.4, 0.03, -2.1, 0.5, 1e-3, 0.006);
        let period = 2.0 * PI / w;
        let (from, to) = (10.0, 10.0 + 4.0 * period);
        let mut fit = SineFit::new(w, from, to, vec![Channel::Residual]);
        let drift = |t: f64| c + d * (t - 0.5 * (from + to));
        let mut t = 0.0;
        while t <= to + 1e-9 {
            let mut s = crate::scenario::sink::tests::at(t);
            s.heave = a * (w * t).sin();
            s.payload = b * (w * t + phi).sin() + drift(t) + h * (2.0 * w * t).sin();
            fit.push(&s).unwrap();
            t += 0.01;
        }
        fit.solve();
        let (gain, phase) = fit.response(1);
        assert!((gain - b / a).abs() < 1e-3 * b / a, "{gain}");
        assert!((phase - phi).abs() < 1e-3, "{phase}");
        assert!((fit.mean(1) - c).abs() < 1e-5, "{}", fit.mean(1));
        assert!(
            (fit.distortion(1) - h / b).abs() < 1e-2 * h / b,
            "{}",
            fit.distortion(1)
        );
    }
}
