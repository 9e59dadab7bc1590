//! A lift plan (docs/plan.md): each phase's responses over many seeds of a sea state, their
//! most probable maxima from a Gumbel fit, the criteria judged on them, and by bisection on Hs
//! the largest sea state every criterion allows (OPLIM), with the forecast limit
//! OPWF = α·OPLIM and the share of a scatter diagram's year the lift may start.

use super::operability::{MAX_STEEPNESS, Scatter, cell_params};
use super::shard::Shard;
use crate::environment::motion::spectrum;
use crate::extremes::{Extremes, MIN_MAXIMA, Settings};
use crate::params::{Amplitudes, Params};
use crate::scenario::criteria::{Criteria, Judged, ResponseStats, Responses, StaticTensions};
use crate::scenario::lift::Phase;
use crate::scenario::load_case::{self, LoadCase, Setup};
use crate::scenario::requirement::Measured;
use crate::scenario::sink::{Discard, Sink};
use crate::{Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// One phase of a lift plan.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "phase", rename_all = "kebab-case")]
pub enum PlanPhase {
    /// Load case 3 on the configured rig (the paper's, without a lift line).
    Sea,
    /// A phase of the subsea lift on its lift line (docs/model.md §13.3).
    InAir,
    Splash,
    Station {
        depth_m: f64,
    },
    Landing,
}

impl PlanPhase {
    /// `sea`, `in-air`, `splash`, `station` (at `lift.station_depth_m`), `station:D` (D m
    /// deep) or `landing`; `key` names the input in errors.
    pub fn parse(text: &str, p: &Params, key: &str) -> Result<PlanPhase> {
        let t = text.trim();
        let phase = match t {
            "sea" => PlanPhase::Sea,
            "in-air" => PlanPhase::InAir,
            "splash" => PlanPhase::Splash,
            "station" => PlanPhase::Station {
                depth_m: p.lift.station_depth_m,
            },
            "landing" => PlanPhase::Landing,
            _ => match t.strip_prefix("station:").map(str::parse::<f64>) {
                Some(Ok(depth_m)) if depth_m > 0.0 && depth_m < p.environment.water_depth_m => {
                    PlanPhase::Station { depth_m }
                }
                Some(Ok(_)) => {
                    return Err(Error::invalid(
                        key,
                        format!("\"{t}\""),
                        format!(
                            "a station below the water and above the seabed: 0 < depth < \
                             environment.water_depth_m = {} m",
                            p.environment.water_depth_m
                        ),
                    ));
                }
                _ => {
                    return Err(Error::invalid(
                        key,
                        format!("\"{t}\""),
                        "sea, in-air, splash, station, station:DEPTH_M or landing",
                    ));
                }
            },
        };
        Ok(phase)
    }

    /// The lift phase it runs, `None` for load case 3 on the rig.
    pub fn lift_phase(self) -> Option<Phase> {
        match self {
            PlanPhase::Sea => None,
            PlanPhase::InAir => Some(Phase::InAir),
            PlanPhase::Splash => Some(Phase::Splash),
            PlanPhase::Station { depth_m } => Some(Phase::Station { depth_m }),
            PlanPhase::Landing => Some(Phase::Landing),
        }
    }

    /// The load case it runs.
    pub fn load_case(self) -> LoadCase {
        match self {
            PlanPhase::Sea | PlanPhase::InAir | PlanPhase::Station { .. } => LoadCase::Sea,
            PlanPhase::Splash => LoadCase::Splash,
            PlanPhase::Landing => LoadCase::Landing,
        }
    }

    /// Whether the phase holds still in the sea: its maxima are over the reference period;
    /// the splash and the landing are over their own run (docs/plan.md §2).
    pub fn stationary(self) -> bool {
        self.load_case() == LoadCase::Sea
    }

    /// A short name: `sea`, `splash`, `station 1000 m`, `landing`.
    pub fn label(self) -> String {
        match self.lift_phase() {
            None => "sea".into(),
            Some(phase) => phase.label(),
        }
    }
}

/// The phases a plan runs unless told otherwise: the subsea lift's own (docs/plan.md §4).
pub const DEFAULT_PHASES: &str = "splash,station,landing";
/// The peak periods a plan runs unless told otherwise [s], as a list.
pub const DEFAULT_TP_S: &str = "6,8,10";

/// What a front end's arguments set over the config of a plan, each value with the name the
/// front end gives it (`--seeds` or `seeds`), checked by its config key's rule.
#[derive(Debug, Clone, Copy, Default)]
pub struct Overrides<'a> {
    pub seeds: Option<(u32, &'a str)>,
    pub reference_period_s: Option<(f64, &'a str)>,
    pub planned_duration_h: Option<(f64, &'a str)>,
    /// The sampled controller; otherwise its continuous equivalent, as sweeps run.
    pub sampled: bool,
    pub screen: Option<bool>,
    /// Stop a sea state's seeds once its verdict is decided (`plan.early_stop`).
    pub early_stop: Option<bool>,
}

impl Overrides<'_> {
    /// `p` with the arguments set; bad input names the argument and its key's range.
    pub fn apply(&self, p: &mut Params) -> Result<()> {
        if let Some((n, name)) = self.seeds {
            Params::check_as("plan.seeds", name, &i64::from(n).into())?;
            p.plan.seeds = n;
        }
        if let Some((d, name)) = self.reference_period_s {
            Params::check_as("load_cases.reference_period_s", name, &d.into())?;
            p.load_cases.reference_period_s = d;
        }
        if let Some((h, name)) = self.planned_duration_h {
            Params::check_as("plan.planned_duration_h", name, &h.into())?;
            p.plan.planned_duration_h = h;
        }
        p.controller.mode = crate::params::ControlMode::sampled_if(self.sampled);
        if let Some(on) = self.screen {
            p.plan.screen = on;
        }
        if let Some(on) = self.early_stop {
            p.plan.early_stop = on;
        }
        Ok(())
    }
}

/// How many seeds, over how long, and how their maxima are fitted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SweepSettings {
    pub seeds: u32,
    /// First seed; seed `k` of the sweep is `first_seed + k`.
    pub first_seed: u64,
    /// Each stationary record's length after the run-in [s].
    pub reference_period_s: f64,
    pub quantile: f64,
    pub confidence: f64,
    pub resamples: u32,
    /// Seeds run in batches, stopping once the verdict is decided (`plan.early_stop`).
    #[serde(default)]
    pub early_stop: bool,
}

impl SweepSettings {
    /// The settings `p` gives (`[plan]`, `load_cases.reference_period_s`, `sea.seed`).
    pub fn of(p: &Params) -> SweepSettings {
        SweepSettings {
            seeds: p.plan.seeds,
            first_seed: p.sea.seed,
            reference_period_s: p.load_cases.reference_period_s,
            quantile: p.plan.quantile,
            confidence: p.plan.confidence,
            resamples: p.plan.resamples,
            early_stop: p.plan.early_stop,
        }
    }

    fn extremes(&self) -> Settings {
        Settings {
            quantile: self.quantile,
            level: self.confidence,
            resamples: self.resamples as usize,
            seed: self.first_seed,
        }
    }

    /// How many seeds have run after each batch: every seed at once, or with `early_stop`
    /// [`BATCH_SEEDS`] more a time up to `seeds` (docs/plan.md §2).
    pub fn batches(&self) -> Vec<u64> {
        let all = u64::from(self.seeds);
        match self.early_stop {
            false => vec![all],
            true => (1..)
                .map(|b| (b * BATCH_SEEDS).min(all))
                .take(all.div_ceil(BATCH_SEEDS) as usize)
                .collect(),
        }
    }

    /// The intervals an early stop is decided on (docs/plan.md §2): the confidence left out,
    /// `1 − level`, shared among the looks at the seeds (Bonferroni), so that stopping at any
    /// of them is wrong no more often than one interval at `confidence` is.
    pub fn stopping_level(&self) -> f64 {
        1.0 - (1.0 - self.confidence) / self.batches().len().max(1) as f64
    }

    fn stopping(&self) -> Settings {
        Settings {
            level: self.stopping_level(),
            ..self.extremes()
        }
    }
}

/// Seeds per batch of an early-stopping sweep: the fewest a Gumbel fit takes.
pub const BATCH_SEEDS: u64 = MIN_MAXIMA as u64;

/// Which seed's record of which sea state of which phase (docs/plan.md §2, `--records`).
#[derive(Debug, Clone, PartialEq)]
pub struct RecordKey {
    pub label: String,
    pub tp_s: f64,
    pub hs_m: f64,
    pub seed: u64,
}

/// Where a plan's seeds write their full records when asked (`--records`): each streamed
/// as it runs, so memory stays flat however long the reference period.
pub trait Records: Sync {
    /// Run `run` with the sink of `key`'s record, and close the record after it.
    fn record(
        &self,
        key: &RecordKey,
        run: &mut dyn FnMut(&mut dyn Sink) -> Result<load_case::Summary>,
    ) -> Result<load_case::Summary>;
}

/// What a plan reports as it runs: each finished seed run, and each seed's record when asked.
#[derive(Clone, Copy)]
pub struct Hooks<'a> {
    pub progress: &'a (dyn Fn() + Sync),
    pub records: Option<&'a dyn Records>,
}

impl<'a> Hooks<'a> {
    /// Progress only, no records.
    pub fn progress(progress: &'a (dyn Fn() + Sync)) -> Self {
        Hooks {
            progress,
            records: None,
        }
    }
}

/// One seed's run: its responses' statistics, the landing's contact speed and the load case's
/// own failed requirements (reported, not judged by the plan).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeedRun {
    pub seed: u64,
    pub responses: Responses,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_speed_m_s: Option<f64>,
    pub requirement_failures: Vec<String>,
    pub steps: u64,
}

/// One response over the seeds: every seed's maximum, their Gumbel fit and the mean of the
/// one-record Rayleigh estimates beside it (docs/plan.md §2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseExtremes {
    pub maxima: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extremes: Option<Extremes>,
    /// Why there is no fit (maxima all equal, too few, not finite).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rayleigh_mpm: Option<f64>,
}

impl ResponseExtremes {
    fn of(maxima: Vec<f64>, rayleigh: Vec<Option<f64>>, settings: Settings) -> Self {
        let rayleigh: Option<Vec<f64>> = rayleigh.into_iter().collect();
        let (extremes, reason) = match Extremes::of(&maxima, settings) {
            Ok(e) => (Some(e), None),
            Err(e) => (None, Some(e.to_string())),
        };
        ResponseExtremes {
            extremes,
            reason,
            rayleigh_mpm: rayleigh
                .filter(|r| !r.is_empty())
                .map(|r| r.iter().sum::<f64>() / r.len() as f64),
            maxima,
        }
    }

    /// The most probable maximum; when every seed gave the same maximum (a response pinned at
    /// a bound) that value, else why there is none.
    pub fn mpm(&self) -> Measured {
        self.mpm_at(|e| e.mpm.value)
    }

    /// `pick` of the fit's estimate of the most probable maximum (its value or an end of its
    /// interval), or [`ResponseExtremes::mpm`]'s pinned value or reason without a fit.
    fn mpm_at(&self, pick: impl Fn(&Extremes) -> f64) -> Measured {
        if let Some(e) = &self.extremes {
            return Ok(pick(e));
        }
        match self.maxima.first() {
            Some(&m) if self.maxima.iter().all(|x| *x == m) => Ok(m),
            _ => Err(self.reason.clone().unwrap_or_else(|| "no maxima".into())),
        }
    }
}

/// Every judged response over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepExtremes {
    pub slack_share: ResponseExtremes,
    pub dynamic_amplification: ResponseExtremes,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hook_tension_n: Option<ResponseExtremes>,
    pub wire_tension_n: ResponseExtremes,
    pub payload_excursion_m: ResponseExtremes,
    pub valve_stroke: ResponseExtremes,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_speed_m_s: Option<ResponseExtremes>,
    /// Snap events summed over the seeds.
    pub snap_events: usize,
}

/// One sea state of one phase over the seeds, judged on the most probable maxima.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    pub hs_m: f64,
    pub tp_s: f64,
    pub pass: bool,
    pub criteria: Criteria,
    pub extremes: SweepExtremes,
    pub seeds: Vec<SeedRun>,
}

impl SweepExtremes {
    /// The seeds' extremes of every judged response, fitted with `settings`, and the phase's
    /// static tensions (every record of a phase has the same).
    fn of(runs: &[SeedRun], case: LoadCase, settings: Settings) -> Result<(Self, StaticTensions)> {
        let fit = |pick: &dyn Fn(&Responses) -> &ResponseStats| {
            ResponseExtremes::of(
                runs.iter().map(|r| pick(&r.responses).max).collect(),
                runs.iter()
                    .map(|r| pick(&r.responses).rayleigh_mpm)
                    .collect(),
                settings,
            )
        };
        let statics = (runs.first().map(|r| r.responses.statics))
            .ok_or_else(|| Error::invalid("seeds", 0, format!(">= {MIN_MAXIMA} seeds")))?;
        let line = statics.static_hook_tension_n.is_some();
        let contact = (case == LoadCase::Landing).then(|| {
            let speeds: Option<Vec<f64>> = runs.iter().map(|r| r.contact_speed_m_s).collect();
            match speeds {
                Some(v) => ResponseExtremes::of(v, vec![], settings),
                None => ResponseExtremes {
                    maxima: vec![],
                    extremes: None,
                    reason: Some("a seed's payload never touched the seabed".into()),
                    rayleigh_mpm: None,
                },
            }
        });
        let extremes = SweepExtremes {
            slack_share: fit(&|r| &r.slack_share),
            dynamic_amplification: fit(&|r| &r.dynamic_amplification),
            hook_tension_n: line.then(|| fit(&|r| r.hook_tension_n.as_ref().expect("a line"))),
            wire_tension_n: fit(&|r| &r.wire_tension_n),
            payload_excursion_m: fit(&|r| &r.payload_excursion_m),
            valve_stroke: fit(&|r| &r.valve_stroke),
            contact_speed_m_s: contact,
            snap_events: runs.iter().map(|r| r.responses.snap_events).sum(),
        };
        Ok((extremes, statics))
    }

    /// What the criteria judge: `at` of each judged response's extremes, and the snap events.
    fn judged(&self, at: impl Fn(&ResponseExtremes) -> Measured) -> Judged {
        Judged {
            slack_share: at(&self.slack_share),
            dynamic_amplification: at(&self.dynamic_amplification),
            hook_tension_n: self.hook_tension_n.as_ref().map(&at),
            wire_tension_n: at(&self.wire_tension_n),
            snap_events: (self.hook_tension_n.is_some()).then_some(self.snap_events as f64),
            contact_speed_m_s: self.contact_speed_m_s.as_ref().map(&at),
        }
    }
}

/// Whether more seeds can still change the verdict on `runs` (docs/plan.md §2): not once every
/// criterion passes at the upper end of its most probable maximum's interval, nor once one
/// fails, on a value, at the lower end (every criterion is an upper limit).
fn decided(q: &Params, case: LoadCase, runs: &[SeedRun], settings: Settings) -> Result<bool> {
    let (extremes, statics) = SweepExtremes::of(runs, case, settings)?;
    let judge = |end: fn(&Extremes) -> f64| {
        Criteria::judge(q, &extremes.judged(|r| r.mpm_at(end)), statics, "")
    };
    if judge(|e| e.mpm.high).failures().is_empty() {
        return Ok(true);
    }
    let low = judge(|e| e.mpm.low);
    Ok(low
        .entries()
        .iter()
        .any(|(_, r)| !r.pass && r.value.is_some()))
}

/// The sea state `hs_m`, `tp_s` laid over a phase's parameters `phase_params` (with its lift
/// line and drive), run for `settings.seeds` seeds in parallel with random amplitudes, each
/// seed's maxima fitted and the criteria judged on their most probable maxima
/// (docs/plan.md §2); with `settings.early_stop` in batches, until the verdict is decided.
/// `hooks.progress` is called once per finished seed; with `hooks.records` each seed's record
/// is streamed there.
pub fn evaluate(
    phase_params: &Params,
    sheaves: u32,
    phase: PlanPhase,
    hs_m: f64,
    tp_s: f64,
    settings: &SweepSettings,
    hooks: Hooks<'_>,
) -> Result<Evaluation> {
    let mut q = cell_params(phase_params, hs_m, tp_s, settings.reference_period_s);
    q.sea.amplitudes = Amplitudes::Random;
    let case = phase.load_case();
    let seed_run = |k: u64| -> Result<SeedRun> {
        let mut p = q.clone();
        p.sea.seed = settings.first_seed + k;
        let run = |sink: &mut dyn Sink| {
            Ok(Setup::new(&p, sheaves, case, None)?
                .run(sink, &mut Discard)?
                .0)
        };
        let s = match hooks.records {
            None => run(&mut Discard)?,
            Some(records) => {
                let key = RecordKey {
                    label: phase.label(),
                    tp_s,
                    hs_m,
                    seed: p.sea.seed,
                };
                records.record(&key, &mut |sink| run(sink))?
            }
        };
        (hooks.progress)();
        Ok(SeedRun {
            seed: p.sea.seed,
            contact_speed_m_s: s.landing_speed(),
            requirement_failures: s.requirements.failures(),
            steps: s.solver.solver.steps,
            responses: s.responses,
        })
    };
    let mut runs: Vec<SeedRun> = Vec::new();
    for upto in settings.batches() {
        let batch = (runs.len() as u64..upto)
            .into_par_iter()
            .map(seed_run)
            .collect::<Result<Vec<_>>>()?;
        runs.extend(batch);
        if upto < u64::from(settings.seeds) && decided(&q, case, &runs, settings.stopping())? {
            break;
        }
    }
    let (extremes, statics) = SweepExtremes::of(&runs, case, settings.extremes())?;
    let over = if phase.stationary() {
        format!("{} s", settings.reference_period_s)
    } else {
        "the phase's run".into()
    };
    let mut statistic = format!(
        "most probable maximum (Gumbel mode) of {} seeds' maxima over {over}",
        runs.len()
    );
    if runs.len() < settings.seeds as usize {
        statistic += &format!(
            "; stopped after {} of {} seeds, every verdict decided by the {} % intervals",
            runs.len(),
            settings.seeds,
            (1e5 * settings.stopping_level()).round() / 1e3
        );
    }
    let criteria = Criteria::judge(
        &q,
        &extremes.judged(ResponseExtremes::mpm),
        statics,
        statistic,
    );
    Ok(Evaluation {
        hs_m,
        tp_s,
        pass: criteria.failures().is_empty(),
        criteria,
        extremes,
        seeds: runs,
    })
}

/// The reference period against the sea's zero-crossing period (docs/plan.md §2): at least
/// [`crate::extremes::MIN_PERIODS`] of them, or the extremes are a guess.
pub fn check_reference_period(p: &Params, tp_s: f64) -> Result<()> {
    let mut q = crate::environment::irregular(p);
    q.sea.peak_period_s = tp_s;
    let s = spectrum(&q).expect("an irregular sea has a spectrum");
    let tz = crate::extremes::zero_crossing_period(s.moment(0), s.moment(2))?;
    let least = crate::extremes::MIN_PERIODS * tz;
    if p.load_cases.reference_period_s < least {
        return Err(Error::invalid(
            "load_cases.reference_period_s",
            p.load_cases.reference_period_s,
            format!(
                ">= {} zero-crossing periods of the sea at Tp {tp_s} s ({least:.0} s for Tz \
                 {tz:.2} s): fewer peaks make the maxima a guess",
                crate::extremes::MIN_PERIODS
            ),
        ));
    }
    Ok(())
}

/// The largest Hs the bisection tries at `tp_s`: `plan.hs_max_m`, and no steeper than waves
/// that break (docs/plan.md §3), on the plan's Hs grid.
pub fn hs_ceiling(p: &Params, tp_s: f64) -> f64 {
    let breaking =
        MAX_STEEPNESS * p.environment.gravity_m_s2 * tp_s * tp_s / (2.0 * std::f64::consts::PI);
    let r = p.plan.resolution_m;
    (p.plan.hs_max_m.min(breaking) / r + 1e-9).floor() * r
}

/// The most seed runs a plan of `cells` phase × Tp cells makes (for a progress display): the
/// listed sea states, or the search's most, `2⌈log₂ K⌉ + 1` for the largest grid `K`.
pub fn seed_runs_at_most(p: &Params, cells: usize, tp_s: &[f64], hs_m: Option<&[f64]>) -> usize {
    let per_cell = match hs_m {
        Some(list) => list.len(),
        None => {
            let top = (tp_s.iter())
                .map(|t| hs_ceiling(p, *t) / p.plan.resolution_m)
                .fold(1.0, f64::max);
            2 * top.log2().ceil() as usize + 1
        }
    };
    cells * per_cell * p.plan.seeds as usize
}

/// One phase at one peak period: the allowable Hs and how the bisection found it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    pub index: usize,
    #[serde(flatten)]
    pub phase: PlanPhase,
    pub label: String,
    pub tp_s: f64,
    /// OPLIM: the largest Hs of the grid at which every criterion holds (0: none does) [m].
    pub oplim_hs_m: f64,
    /// Whether OPLIM is the top of what was run (the phase may allow more).
    pub at_ceiling: bool,
    /// The grid's top at this Tp: `plan.hs_max_m`, or the breaking-wave limit [m].
    pub ceiling_hs_m: f64,
    /// The criteria that fail one step above OPLIM (at the lowest Hs when OPLIM is 0).
    pub governing: Vec<String>,
    /// OPWF = α·OPLIM, when an α table is given [m].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub opwf_hs_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
    /// The screen's estimates the search started from, when there was a screen.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub screen: Option<ScreenEstimate>,
    /// Every sea state run, in the order the bisection ran them.
    pub evaluations: Vec<Evaluation>,
}

/// What the frequency-domain screen says of a cell (docs/plan.md §3): the Hs at which the
/// first criterion's predicted most probable maximum reaches its limit, and the Hs at which the
/// valve saturates, above which the linear prediction is not trusted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ScreenEstimate {
    pub criteria_hs_m: f64,
    pub saturation_hs_m: f64,
}

impl ScreenEstimate {
    /// The sea states the search runs first: below saturation the estimate and the grid step
    /// above it (two runs when it is right); past saturation, where the screen is not trusted,
    /// the saturation Hs and the estimate, a bracket for the bisection.
    fn probes(&self, resolution_m: f64) -> [f64; 2] {
        match self.criteria_hs_m <= self.saturation_hs_m {
            true => [self.criteria_hs_m, self.criteria_hs_m + resolution_m],
            false => [self.saturation_hs_m, self.criteria_hs_m],
        }
    }
}

/// The search on the Hs grid `k · resolution` (k = 1 … ceiling) for OPLIM, the largest Hs up
/// to which every grid point passes (docs/plan.md §3). It runs the screen's probes first, if
/// any, and when they all fail steps down from the first in steps that double until one
/// passes; while no sea state has failed it climbs from the last pass in steps that double
/// (1, 2, 4 … grid points; from the bottom without a screen); then it halves the interval
/// between the last pass and the first failure. Climbing from below, a phase that passes again
/// above a failing band (a drive so saturated that it stops moving) is not taken for allowable
/// there.
pub fn bisect<E>(
    ceiling_m: f64,
    resolution_m: f64,
    screen: Option<ScreenEstimate>,
    mut run: impl FnMut(f64) -> Result<E>,
    pass: impl Fn(&E) -> bool,
) -> Result<(f64, Vec<E>)> {
    let top = ((ceiling_m / resolution_m + 1e-9).floor() as i64).max(1);
    let hs = |k: i64| (k as f64 * resolution_m * 1e6).round() / 1e6;
    let index = |h: f64| ((h / resolution_m + 1e-9).floor() as i64).clamp(1, top);
    let (mut lo, mut hi) = (0_i64, top + 1);
    let mut evaluations = Vec::new();
    let mut probe = |k: i64, lo: &mut i64, hi: &mut i64| -> Result<()> {
        let e = run(hs(k))?;
        if pass(&e) {
            *lo = k;
        } else {
            *hi = k;
        }
        evaluations.push(e);
        Ok(())
    };
    let first = screen.map(|s| s.probes(resolution_m).map(index));
    for k in first.into_iter().flatten() {
        if k > lo && k < hi {
            probe(k, &mut lo, &mut hi)?;
        }
    }
    // A first probe that failed at once: down from it in steps that double, its neighbour
    // first, until one passes.
    if first.is_some() {
        let mut step = 1;
        while lo == 0 && hi > 1 {
            probe((hi - step).max(1), &mut lo, &mut hi)?;
            step *= 2;
        }
    }
    let mut step = 1;
    while hi == top + 1 && lo < top {
        probe((lo + step).min(top), &mut lo, &mut hi)?;
        step *= 2;
    }
    while hi - lo > 1 {
        probe((lo + hi) / 2, &mut lo, &mut hi)?;
    }
    Ok((hs(lo), evaluations))
}

/// Every sea state of `hs_m` run, lowest first; the allowable Hs is the largest below the
/// first that fails (0 when the lowest fails).
pub fn scan<E>(
    hs_m: &[f64],
    mut run: impl FnMut(f64) -> Result<E>,
    pass: impl Fn(&E) -> bool,
) -> Result<(f64, Vec<E>)> {
    let mut sorted = hs_m.to_vec();
    sorted.sort_by(f64::total_cmp);
    let evaluations = sorted
        .iter()
        .map(|&hs| run(hs))
        .collect::<Result<Vec<_>>>()?;
    let passing = evaluations.iter().take_while(|e| pass(e)).count();
    let oplim = passing.checked_sub(1).map_or(0.0, |i| sorted[i]);
    Ok((oplim, evaluations))
}

/// A lift plan: every phase's OPLIM (and OPWF) at every peak period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LiftPlan {
    pub sheaves: u32,
    pub phases: Vec<PlanPhase>,
    pub tp_s: Vec<f64>,
    /// The sea states run instead of a bisection, when given [m].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hs_m: Option<Vec<f64>>,
    pub settings: SweepSettings,
    pub resolution_m: f64,
    pub hs_max_m: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planned_duration_h: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    pub cells: Vec<Cell>,
    /// The scatter diagram the workable share is taken over, when given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scatter: Option<Scatter>,
    /// The share of the scatter diagram's probability in which every phase is allowed
    /// (by OPWF with an α table, else OPLIM) [%]; whole plans only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub workable_percent: Option<f64>,
}

/// An α table (docs/plan.md §3): α by the planned operation's duration class and Hs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlphaTable {
    /// `(planned_duration_h, hs_m, alpha)` rows, sorted by duration, then Hs.
    pub rows: Vec<(f64, f64, f64)>,
}

impl AlphaTable {
    /// Parse CSV `planned_duration_h,hs_m,alpha` (`#` lines are comments): each duration is a
    /// class's upper bound, α in (0, 1]. `key` names the input in errors.
    pub fn from_csv(text: &str, key: &str) -> Result<AlphaTable> {
        use crate::environment::numeric_csv;
        let (header, rows) = numeric_csv::read(text, key)?;
        numeric_csv::expect_header(&header, &["planned_duration_h", "hs_m", "alpha"], key)?;
        let mut out = Vec::with_capacity(rows.len());
        for (n, v) in rows.iter().enumerate() {
            let row = format!("{key} row {}", n + 1);
            let (d, hs, a) = (v[0], v[1], v[2]);
            if !(d.is_finite() && d > 0.0) {
                return Err(Error::invalid(
                    format!("{row} planned_duration_h"),
                    d,
                    "> 0 h",
                ));
            }
            if !(hs.is_finite() && hs >= 0.0) {
                return Err(Error::invalid(format!("{row} hs_m"), hs, ">= 0 m"));
            }
            if !(a.is_finite() && a > 0.0 && a <= 1.0) {
                return Err(Error::invalid(format!("{row} alpha"), a, "0 < alpha <= 1"));
            }
            out.push((d, hs, a));
        }
        if out.is_empty() {
            return Err(Error::invalid(key, "no rows", "at least one row"));
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        Ok(AlphaTable { rows: out })
    }

    /// α for an operation planned to last `planned_h` at `hs_m`: the shortest duration class
    /// that covers `planned_h`, linear in Hs between its rows and held beyond its ends.
    /// Refuses a duration longer than every class.
    pub fn alpha(&self, planned_h: f64, hs_m: f64) -> Result<f64> {
        let class = self
            .rows
            .iter()
            .map(|r| r.0)
            .find(|d| *d >= planned_h)
            .ok_or_else(|| {
                Error::invalid(
                    "plan.planned_duration_h",
                    planned_h,
                    format!(
                        "a planned duration the α table covers (its longest class is {} h)",
                        self.rows.last().map_or(0.0, |r| r.0)
                    ),
                )
            })?;
        let rows: Vec<(f64, f64)> = (self.rows.iter())
            .filter(|r| r.0 == class)
            .map(|r| (r.1, r.2))
            .collect();
        let i = rows.partition_point(|r| r.0 < hs_m);
        Ok(match i {
            0 => rows[0].1,
            i if i == rows.len() => rows[i - 1].1,
            i => {
                let ((h0, a0), (h1, a1)) = (rows[i - 1], rows[i]);
                a0 + (a1 - a0) * (hs_m - h0) / (h1 - h0)
            }
        })
    }
}

/// The allowable Hs of every cell, each cell's phase run on `phase_params[phase index]`,
/// the cells split by `shard`: by bisection, from the screen's estimate `guess` of a cell when
/// it has one, or over the sea states `hs_m` alone when given. `progress` is called once per
/// finished seed run.
#[allow(clippy::too_many_arguments)]
pub fn plan(
    p: &Params,
    sheaves: u32,
    phases: &[(PlanPhase, Params)],
    tp_s: &[f64],
    hs_m: Option<&[f64]>,
    alpha: Option<&AlphaTable>,
    shard: Option<Shard>,
    guess: &(dyn Fn(usize, f64) -> Option<ScreenEstimate> + Sync),
    hooks: Hooks<'_>,
) -> Result<LiftPlan> {
    let settings = SweepSettings::of(p);
    for &tp in tp_s {
        Params::check_as("sea.peak_period_s", "tp", &tp.into())?;
        if phases.iter().any(|(ph, _)| ph.stationary()) {
            check_reference_period(p, tp)?;
        }
    }
    if let Some(a) = alpha {
        a.alpha(p.plan.planned_duration_h, 0.0)?;
    }
    let points: Vec<(usize, f64)> = (0..phases.len())
        .flat_map(|i| tp_s.iter().map(move |t| (i, *t)))
        .collect();
    let cells = Shard::indices(shard, points.len())
        .par_iter()
        .map(|&index| {
            let (i, tp) = points[index];
            let (phase, q) = &phases[i];
            let run = |hs| evaluate(q, sheaves, *phase, hs, tp, &settings, hooks);
            let ceiling = hs_ceiling(p, tp);
            let (screen, (oplim, evaluations)) = match hs_m {
                Some(list) => (None, scan(list, run, |e| e.pass)?),
                None => {
                    let screen = guess(i, tp);
                    let found = bisect(ceiling, p.plan.resolution_m, screen, run, |e| e.pass)?;
                    (screen, found)
                }
            };
            let governing = evaluations
                .iter()
                .filter(|e| !e.pass && e.hs_m > oplim)
                .min_by(|a, b| a.hs_m.total_cmp(&b.hs_m))
                .map(|e| e.criteria.failures())
                .unwrap_or_default();
            let a = alpha
                .map(|t| t.alpha(p.plan.planned_duration_h, oplim))
                .transpose()?;
            Ok(Cell {
                index,
                phase: *phase,
                label: phase.label(),
                tp_s: tp,
                oplim_hs_m: oplim,
                at_ceiling: governing.is_empty(),
                ceiling_hs_m: ceiling,
                governing,
                opwf_hs_m: a.map(|a| a * oplim),
                alpha: a,
                screen,
                evaluations,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(LiftPlan {
        sheaves,
        phases: phases.iter().map(|(ph, _)| *ph).collect(),
        tp_s: tp_s.to_vec(),
        hs_m: hs_m.map(<[f64]>::to_vec),
        settings,
        resolution_m: p.plan.resolution_m,
        hs_max_m: p.plan.hs_max_m,
        planned_duration_h: alpha.map(|_| p.plan.planned_duration_h),
        shard,
        cells,
        scatter: None,
        workable_percent: None,
    })
}

/// The share of `scatter`'s probability in which every phase is allowed [%]: a sea state
/// (Hs, Tp) is workable when Hs is at most every phase's limit at Tp (OPWF where given, else
/// OPLIM), linear in Tp between the plan's peak periods; outside them it is not
/// (docs/plan.md §3).
pub fn workable_percent(cells: &[Cell], phases: &[PlanPhase], scatter: &Scatter) -> f64 {
    let limit = |phase: &PlanPhase, tp: f64| -> Option<f64> {
        let mut curve: Vec<(f64, f64)> = cells
            .iter()
            .filter(|c| c.phase == *phase)
            .map(|c| (c.tp_s, c.opwf_hs_m.unwrap_or(c.oplim_hs_m)))
            .collect();
        curve.sort_by(|a, b| a.0.total_cmp(&b.0));
        let i = curve.partition_point(|c| c.0 < tp);
        match i {
            _ if curve.is_empty() => None,
            i if i < curve.len() && (curve[i].0 - tp).abs() < 1e-9 => Some(curve[i].1),
            0 => None,
            i if i == curve.len() => None,
            i => {
                let ((t0, h0), (t1, h1)) = (curve[i - 1], curve[i]);
                Some(h0 + (h1 - h0) * (tp - t0) / (t1 - t0))
            }
        }
    };
    let mut workable = 0.0;
    for &(hs, tp, probability) in &scatter.cells {
        if phases
            .iter()
            .all(|ph| limit(ph, tp).is_some_and(|l| hs <= l + 1e-9))
        {
            workable += probability;
        }
    }
    100.0 * workable
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A phase that passes up to `limit`: every evaluation a pair (Hs, pass).
    fn until(limit: f64) -> impl FnMut(f64) -> Result<(f64, bool)> {
        move |hs| Ok((hs, hs <= limit + 1e-9))
    }

    /// The search finds the largest passing Hs of the 0.1 m grid, in at most 12 runs from the
    /// bottom and 2 from a right screen estimate; a bracket past saturation narrows it; OPLIM 0
    /// and the ceiling are results; a band that passes again above a failure is not allowable.
    #[test]
    fn the_search_finds_the_largest_passing_hs_of_the_grid() {
        let pass = |e: &(f64, bool)| e.1;
        let trusted = |h: f64| ScreenEstimate {
            criteria_hs_m: h,
            saturation_hs_m: 99.0,
        };
        for limit in [0.1, 0.7, 2.35, 3.0, 5.9] {
            let (oplim, runs) = bisect(6.0, 0.1, None, until(limit), pass).unwrap();
            let expected = (limit * 10.0 + 1e-9).floor() / 10.0;
            assert!((oplim - expected).abs() < 1e-9, "{limit}: {oplim}");
            assert!(runs.len() <= 12, "{limit}: {} runs", runs.len());
            for guess in [expected, expected + 0.1, 0.1, 5.0] {
                let (g, guessed) =
                    bisect(6.0, 0.1, Some(trusted(guess)), until(limit), pass).unwrap();
                assert!((g - expected).abs() < 1e-9, "{limit} from {guess}: {g}");
                if guess == expected || (guess - expected - 0.1).abs() < 1e-9 {
                    assert_eq!(guessed.len(), 2, "{limit} from {guess}: {guessed:?}");
                }
            }
            // Saturating 0.3 m below the limit, the estimate 0.6 m above it: a bracket of 9
            // grid steps, halved in 4 runs after its 2 ends.
            let past = ScreenEstimate {
                criteria_hs_m: expected + 0.6,
                saturation_hs_m: (expected - 0.3).max(0.1),
            };
            let (b, bracketed) = bisect(6.0, 0.1, Some(past), until(limit), pass).unwrap();
            assert!((b - expected).abs() < 1e-9, "{limit} bracketed: {b}");
            assert!(bracketed.len() <= 6, "{limit}: {bracketed:?}");
        }
        let (none, runs) = bisect(6.0, 0.1, None, until(0.0), pass).unwrap();
        assert_eq!((none, runs.len()), (0.0, 1));
        let (all, runs) = bisect(6.0, 0.1, None, until(99.0), pass).unwrap();
        assert_eq!(
            (all, runs.len()),
            (6.0, 6),
            "0.1, 0.3, 0.7, 1.5, 3.1, then 6.0"
        );
        // Passing below 2 m and again from 5 m: the limit is 2 m.
        let band = |hs: f64| Ok((hs, hs <= 2.0 + 1e-9 || hs >= 5.0 - 1e-9));
        assert_eq!(bisect(6.0, 0.1, None, band, pass).unwrap().0, 2.0);
    }

    /// Listed sea states: the largest below the first failure, lowest first.
    #[test]
    fn a_scan_stops_its_limit_at_the_first_failure() {
        let pass = |e: &(f64, bool)| e.1;
        let (oplim, runs) = scan(&[3.0, 1.0, 2.0], until(2.5), pass).unwrap();
        assert_eq!(oplim, 2.0);
        assert_eq!(
            runs.iter().map(|r| r.0).collect::<Vec<_>>(),
            [1.0, 2.0, 3.0]
        );
        assert_eq!(scan(&[1.0], until(0.5), pass).unwrap().0, 0.0);
    }

    /// α by the shortest duration class covering the plan, linear in Hs, held at the ends; a
    /// planned duration past every class is refused naming the key.
    #[test]
    fn the_alpha_table_reads_by_class_and_hs() {
        let t = AlphaTable::from_csv(
            "planned_duration_h,hs_m,alpha\n12,1,0.8\n12,4,0.9\n24,1,0.7\n24,4,0.8\n",
            "--alpha",
        )
        .unwrap();
        assert!((t.alpha(10.0, 2.5).unwrap() - 0.85).abs() < 1e-12);
        assert!((t.alpha(12.0, 0.5).unwrap() - 0.8).abs() < 1e-12);
        assert!((t.alpha(20.0, 9.0).unwrap() - 0.8).abs() < 1e-12);
        let e = t.alpha(30.0, 2.0).unwrap_err().to_string();
        assert!(
            e.contains("plan.planned_duration_h") && e.contains("24 h"),
            "{e}"
        );
        for bad in [
            "planned_duration_h,hs_m,alpha\n12,1,1.2\n",
            "planned_duration_h,hs_m,alpha\n0,1,0.8\n",
            "hs_m,alpha\n1,0.8\n",
            "planned_duration_h,hs_m,alpha\n",
        ] {
            assert!(AlphaTable::from_csv(bad, "--alpha").is_err(), "{bad}");
        }
    }

    fn cell(phase: PlanPhase, tp_s: f64, oplim_hs_m: f64) -> Cell {
        Cell {
            index: 0,
            phase,
            label: phase.label(),
            tp_s,
            oplim_hs_m,
            at_ceiling: false,
            ceiling_hs_m: 6.0,
            governing: vec![],
            opwf_hs_m: None,
            alpha: None,
            screen: None,
            evaluations: vec![],
        }
    }

    /// A sea state is workable under every phase's limit, linear in Tp between the plan's
    /// periods and not outside them.
    #[test]
    fn the_workable_share_takes_every_phase_and_interpolates_in_tp() {
        let (a, b) = (PlanPhase::Splash, PlanPhase::Landing);
        let cells = [
            cell(a, 6.0, 2.0),
            cell(a, 10.0, 3.0),
            cell(b, 6.0, 4.0),
            cell(b, 10.0, 1.0),
        ];
        let scatter = Scatter {
            cells: vec![
                (2.0, 6.0, 0.1),   // a 2.0, b 4.0: workable
                (2.0, 8.0, 0.2),   // a 2.5, b 2.5: workable
                (2.6, 8.0, 0.3),   // above both
                (1.0, 10.0, 0.15), // a 3.0, b 1.0: workable
                (1.0, 12.0, 0.25), // outside the plan's periods
            ],
        };
        let w = workable_percent(&cells, &[a, b], &scatter);
        assert!((w - 45.0).abs() < 1e-9, "{w}");
    }
}
