//! The pipelines every front end runs (docs/architecture.md §3): one scenario on the drive
//! `rig.drive` selects, statics, sizing, tuning, design sweeps (whole or one shard), the
//! compensation families side by side, operability grids, and the paper's whole study. The CLI
//! writes their results to files, the Python module hands them over as dicts and arrays;
//! neither computes physics.

use crate::design::catalog::Catalog;
use crate::design::drive::DriveUsed;
use crate::design::operability::{self as operability_grid, Grid, Operability, Scatter};
use crate::design::optimize::{
    DesignPoint, Optimization, ShardSweep, evaluate_shard, grid_points, optimize, sheave_points,
};
use crate::design::shard::Shard;
use crate::design::sizing::{HydraulicSizing, drive_params, duty_params, size};
use crate::design::statics::{StaticDesign, static_design};
use crate::design::tune::{Tuned, tune as tune_gains};
use crate::mechanics::Rig;
use crate::mechanics::line::fundamental_period;
use crate::params::{ControlMode, DriveSource, Feedback, Params};
use crate::plant::Sample;
use crate::scenario::drive_step::{self, CommandProfile};
use crate::scenario::lift::Phase;
use crate::scenario::load_case::{self, LoadCase};
use crate::scenario::sea::{SeaSpectra, SpectrumRecord};
use crate::scenario::sink::{Discard, Keep, Sink, Tee};
use crate::scenario::static_hold;
use crate::sim::{check_kept, check_streamed, output_rows};
use crate::{Error, Result};
use serde::Serialize;

mod families;
mod lift_merge;
mod plan;
pub use families::{FamiliesRun, families};
pub use lift_merge::merge_lifts;
pub use plan::{PlanRun, merge_plans, plan, plan_phase_params};

/// Longest simulated time of one run [s] (5.6 h; a run whose samples are all kept records at
/// most [`crate::sim::MAX_SAMPLES`], so past 1e4 s it needs a longer
/// `solver.output_interval_s`; a streamed run at most [`crate::sim::MAX_STREAMED_SAMPLES`],
/// every 2 ms over 2e4 s).
pub const MAX_DURATION_S: f64 = 2e4;
/// Default simulated time of static-hold [s]: 3 heave periods to settle + 3 evaluated, margin.
pub const STATIC_HOLD_DURATION_S: f64 = 100.0;
/// Default simulated time of drive-step [s]: the four steps of [`CommandProfile::step`] + 3 s.
pub const DRIVE_STEP_DURATION_S: f64 = 8.0;
/// Default valve command of drive-step's steps.
pub const DRIVE_STEP_COMMAND: f64 = 0.5;

/// The reference experiments one can simulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scenario {
    /// Drum held, rig heaving: the uncompensated reference.
    StaticHold,
    /// Open-loop valve steps on the hydraulic drive in still water.
    DriveStep,
    /// Load case 1: hold the submerged payload still under heave.
    Heave,
    /// Load case 2: lower the payload onto the seabed and keep compensating.
    Landing,
    /// Load case 3: hold the payload in the configured (irregular) sea (docs/seas.md §7).
    Sea,
    /// Load case 4: lower the payload on a lift line from in air through the splash zone
    /// (docs/model.md §13.3).
    Splash,
    /// Load case 3 on the lift line that hangs the payload at `lift.station_depth_m`
    /// (docs/model.md §13.3).
    Station,
}

impl Scenario {
    pub const ALL: [Scenario; 7] = [
        Scenario::StaticHold,
        Scenario::DriveStep,
        Scenario::Heave,
        Scenario::Landing,
        Scenario::Sea,
        Scenario::Splash,
        Scenario::Station,
    ];

    /// The name the CLI and Python use (`static-hold`, `drive-step`, `heave`, `landing`, …).
    pub fn name(self) -> &'static str {
        match self {
            Scenario::StaticHold => "static-hold",
            Scenario::DriveStep => "drive-step",
            Scenario::Heave => "heave",
            Scenario::Landing => "landing",
            Scenario::Sea => "sea",
            Scenario::Splash => "splash",
            Scenario::Station => "station",
        }
    }

    /// The lift phase a scenario on the lift line stands for.
    fn phase(self, p: &Params) -> Option<Phase> {
        match self {
            Scenario::Splash => Some(Phase::Splash),
            Scenario::Station => Some(Phase::Station {
                depth_m: p.lift.station_depth_m,
            }),
            _ => None,
        }
    }

    /// The scenario called `name`, or bad input listing the names.
    pub fn from_name(name: &str) -> Result<Scenario> {
        Scenario::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| {
                Error::invalid(
                    "scenario",
                    format!("\"{name}\""),
                    "one of static-hold, drive-step, heave, landing, sea, splash, station",
                )
            })
    }
}

/// The summary of one run, whichever scenario it was (written as the scenario's own document).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Summary {
    StaticHold(static_hold::Summary),
    DriveStep(drive_step::Summary),
    LoadCase(Box<load_case::Summary>),
}

impl Summary {
    /// The failed requirements (drive-step has none: it only looks).
    pub fn failures(&self) -> Vec<String> {
        match self {
            Summary::StaticHold(s) => s.requirements.failures(),
            Summary::DriveStep(_) => vec![],
            Summary::LoadCase(s) => s.requirements.failures(),
        }
    }
}

/// One simulated scenario: what was run, on which drive, and what it gave.
#[derive(Debug, Clone)]
pub struct ScenarioRun {
    pub scenario: Scenario,
    pub sheaves: u32,
    /// The parameters the run used (with the sized drive put in when `rig.drive = "sized"`).
    pub params: Params,
    /// The catalogue drive of `rig.drive = "sized"`, if the scenario has a drive.
    pub sizing: Option<HydraulicSizing>,
    /// The drive the run simulated and what it was sized for, if the scenario has a drive.
    pub drive: Option<DriveUsed>,
    /// The drive-step amplitude, when the scenario is drive-step.
    pub command: Option<f64>,
    /// The kept samples: all of them, or every [`ScenarioRun::kept_every`]-th of a long
    /// streamed run.
    pub samples: Vec<Sample>,
    /// How many recorded samples each kept one stands for (1: the whole record).
    pub kept_every: usize,
    pub summary: Summary,
    /// LC1's uncompensated reference run (drum held) and its summary, for contrast.
    pub reference: Option<(Vec<Sample>, static_hold::Summary)>,
    /// LC3's realized and target crane-tip heave spectra, from every sample of the record.
    pub spectra: Option<SeaSpectra>,
}

/// What a run keeps of its samples besides streaming them into a sink.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keeping {
    /// Every sample (arrays, reports): at most [`crate::sim::MAX_SAMPLES`] of them.
    All,
    /// At most this many, every k-th of a longer run (figures): memory bounded whatever the
    /// duration.
    AtMost(usize),
}

impl Keeping {
    /// The store for a run of `duration_s` recorded every `interval_s`, or the cap it passes.
    fn store(self, duration_s: f64, interval_s: f64) -> Result<Keep> {
        let n = output_rows(duration_s, interval_s) as usize;
        match self {
            Keeping::All => {
                check_kept(duration_s, interval_s)?;
                Ok(Keep::all(n))
            }
            Keeping::AtMost(most) => {
                check_streamed(duration_s, interval_s)?;
                Ok(Keep::at_most(most, n))
            }
        }
    }
}

/// `duration_s` checked: positive, finite, at most [`MAX_DURATION_S`] (front ends may check
/// it before they start a progress display; every pipeline checks it again).
pub fn checked_duration(duration_s: Option<f64>) -> Result<Option<f64>> {
    match duration_s {
        Some(d) if !(d.is_finite() && d > 0.0 && d <= MAX_DURATION_S) => Err(Error::invalid(
            "duration",
            d,
            format!("0 < duration <= {MAX_DURATION_S} s"),
        )),
        d => Ok(d),
    }
}

/// The drive `rig.drive` selects for `sheaves`, with the sizing when it comes from the catalogue.
pub fn drive(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
) -> Result<(Params, Option<HydraulicSizing>)> {
    let sizing = match params.rig.drive {
        DriveSource::Sized => Some(size(&duty_params(params), catalog, sheaves)?),
        DriveSource::Config => None,
    };
    Ok((drive_params(params, catalog, sheaves)?, sizing))
}

/// Simulate `scenario` for `sheaves` (defaults: [`STATIC_HOLD_DURATION_S`],
/// [`DRIVE_STEP_DURATION_S`], the load cases' config durations; `command` only for drive-step,
/// default [`DRIVE_STEP_COMMAND`]), every sample kept.
pub fn simulate(
    params: &Params,
    catalog: &Catalog,
    scenario: Scenario,
    sheaves: u32,
    duration_s: Option<f64>,
    command: Option<f64>,
) -> Result<ScenarioRun> {
    let what = Simulation {
        scenario,
        sheaves,
        duration_s,
        command,
    };
    simulate_into(params, catalog, &what, &mut Discard, Keeping::All)
}

/// One scenario to simulate: what [`simulate`] takes besides the design.
#[derive(Debug, Clone, Copy)]
pub struct Simulation {
    pub scenario: Scenario,
    pub sheaves: u32,
    pub duration_s: Option<f64>,
    pub command: Option<f64>,
}

/// [`simulate`] with every sample streamed into `sink` as the run produces it (a front end's
/// time-series writer) and only what `keeping` asks kept in the result.
pub fn simulate_into(
    params: &Params,
    catalog: &Catalog,
    what: &Simulation,
    sink: &mut dyn Sink,
    keeping: Keeping,
) -> Result<ScenarioRun> {
    let Simulation {
        scenario,
        sheaves,
        duration_s,
        command,
    } = *what;
    Params::check_sheaves("sheaves", sheaves)?;
    let duration_s = checked_duration(duration_s)?;
    let u = command.unwrap_or(DRIVE_STEP_COMMAND);
    if !(-1.0..=1.0).contains(&u) {
        return Err(Error::invalid("command", u, "-1 <= command <= 1"));
    }
    let interval = params.solver.output_interval_s;
    let run = |params: Params, sizing, drive, keep: Keep, summary| ScenarioRun {
        scenario,
        sheaves,
        params,
        sizing,
        drive,
        command: (scenario == Scenario::DriveStep).then_some(u),
        kept_every: keep.every(),
        samples: keep.samples,
        summary,
        reference: None,
        spectra: None,
    };
    Ok(match scenario {
        Scenario::StaticHold => {
            let duration = duration_s.unwrap_or(STATIC_HOLD_DURATION_S);
            let mut keep = keeping.store(duration, interval)?;
            let s = static_hold::run_into(params, sheaves, duration, &mut Tee(&mut keep, sink))?;
            run(params.clone(), None, None, keep, Summary::StaticHold(s))
        }
        Scenario::DriveStep => {
            let (drive, sizing) = drive(params, catalog, sheaves)?;
            let used = DriveUsed::of(params, catalog, sheaves, &drive, sizing.as_ref())?;
            let duration = duration_s.unwrap_or(DRIVE_STEP_DURATION_S);
            let mut keep = keeping.store(duration, interval)?;
            let profile = CommandProfile::step(u);
            let s = drive_step::run_into(
                &drive,
                sheaves,
                duration,
                &profile,
                &mut Tee(&mut keep, sink),
            )?;
            run(drive, sizing, Some(used), keep, Summary::DriveStep(s))
        }
        Scenario::Heave | Scenario::Landing | Scenario::Sea => {
            let (drive, sizing) = drive(params, catalog, sheaves)?;
            let used = DriveUsed::of(params, catalog, sheaves, &drive, sizing.as_ref())?;
            let on = OnDrive {
                params: drive,
                sizing,
                used,
            };
            load_case_run(on, sheaves, scenario, duration_s, sink, keeping)?
        }
        Scenario::Splash | Scenario::Station => {
            let phase = scenario
                .phase(params)
                .expect("a lift scenario has its phase");
            let on_line = sized_for_lift_sea(phase.params(params)?, params);
            let (drive, sizing) = drive(&on_line, catalog, sheaves)?;
            let used = DriveUsed::of(&on_line, catalog, sheaves, &drive, sizing.as_ref())?;
            let on = OnDrive {
                params: drive,
                sizing,
                used,
            };
            load_case_run(on, sheaves, scenario, duration_s, sink, keeping)?
        }
    })
}

/// Simulated seconds [`simulate`] integrates for `scenario`: its run, and for LC1 the drum-held
/// reference of the same length, what a front end's watch counts to
/// ([`crate::watch::simulated`]).
pub fn simulated_seconds(params: &Params, scenario: Scenario, duration_s: Option<f64>) -> f64 {
    let lc = &params.load_cases;
    match scenario {
        Scenario::StaticHold => duration_s.unwrap_or(STATIC_HOLD_DURATION_S),
        Scenario::DriveStep => duration_s.unwrap_or(DRIVE_STEP_DURATION_S),
        Scenario::Heave => 2.0 * duration_s.unwrap_or(lc.heave_duration_s),
        Scenario::Landing => duration_s.unwrap_or(lc.landing_duration_s),
        Scenario::Sea | Scenario::Station => {
            lc.sea_settling_s + duration_s.unwrap_or(lc.sea_duration_s)
        }
        // The descent at its cruising speed: its ramps add a little.
        Scenario::Splash => duration_s.unwrap_or(
            lc.sea_settling_s
                + (2.0 * params.lift.clearance_m + params.payload.height_m)
                    / params.lift.splash_speed_m_s
                + load_case::SPLASH_AFTER_S,
        ),
    }
}

/// A load case on an already chosen drive (`used` describes it), its samples into `sink`, what
/// `keeping` asks kept.
fn load_case_run(
    on: OnDrive,
    sheaves: u32,
    scenario: Scenario,
    duration_s: Option<f64>,
    sink: &mut dyn Sink,
    keeping: Keeping,
) -> Result<ScenarioRun> {
    let case = match scenario {
        Scenario::Landing => LoadCase::Landing,
        Scenario::Sea | Scenario::Station => LoadCase::Sea,
        Scenario::Splash => LoadCase::Splash,
        _ => LoadCase::Heave,
    };
    let OnDrive {
        params: drive,
        sizing,
        used,
    } = on;
    let setup = load_case::Setup::new(&drive, sheaves, case, duration_s)?;
    let interval = drive.solver.output_interval_s;
    let mut keep = keeping.store(setup.duration_s, interval)?;
    let mut held = match case {
        LoadCase::Heave => keeping.store(setup.duration_s, interval)?,
        _ => Keep::all(0),
    };
    let mut spectrum = (case == LoadCase::Sea)
        .then(|| SpectrumRecord::new(&drive, drive.load_cases.sea_settling_s));
    let (s, reference) = match &mut spectrum {
        Some(spectrum) => setup.run(&mut Tee(&mut Tee(&mut keep, spectrum), sink), &mut held)?,
        None => setup.run(&mut Tee(&mut keep, sink), &mut held)?,
    };
    let spectra = match &spectrum {
        // The spectrum the figures show is the configured sea's, as the front ends name it.
        Some(r) => Some(r.finish(&drive)?),
        None => None,
    };
    Ok(ScenarioRun {
        scenario,
        sheaves,
        params: drive,
        sizing,
        drive: Some(used),
        command: None,
        kept_every: keep.every(),
        samples: keep.samples,
        summary: Summary::LoadCase(Box::new(s)),
        reference: reference.map(|s| (held.samples, s)),
        spectra,
    })
}

/// The parameters a run simulates with its drive put in, the catalogue sizing it came from
/// (`rig.drive = "sized"`), and the drive as a run reports it.
#[derive(Debug, Clone)]
struct OnDrive {
    params: Params,
    sizing: Option<HydraulicSizing>,
    used: DriveUsed,
}

/// The chosen design's load cases with the sampled controller.
#[derive(Debug, Clone)]
pub struct Chosen {
    /// Index of the chosen candidate in [`StudyResult::optimization`].
    pub candidate: usize,
    pub lc1: ScenarioRun,
    pub lc2: ScenarioRun,
}

impl Chosen {
    /// LC1's summary.
    pub fn lc1(&self) -> &load_case::Summary {
        load_case_summary(&self.lc1)
    }
    /// LC2's summary.
    pub fn lc2(&self) -> &load_case::Summary {
        load_case_summary(&self.lc2)
    }
    /// LC1's drum-held reference summary.
    pub fn reference(&self) -> &static_hold::Summary {
        &self
            .lc1
            .reference
            .as_ref()
            .expect("LC1 runs with its reference")
            .1
    }
    /// The failed requirements of both runs, `lc1.` / `lc2.` in front.
    pub fn failures(&self) -> Vec<String> {
        [("lc1", self.lc1()), ("lc2", self.lc2())]
            .into_iter()
            .flat_map(|(case, s)| {
                s.requirements
                    .failures()
                    .into_iter()
                    .map(move |f| format!("{case}.{f}"))
            })
            .collect()
    }
}

fn load_case_summary(run: &ScenarioRun) -> &load_case::Summary {
    match &run.summary {
        Summary::LoadCase(s) => s,
        _ => unreachable!("Chosen holds load-case runs only"),
    }
}

/// The paper's whole study as data: static designs, sizings, the optimization and, when a
/// candidate passes, its LC1 and LC2 with the sampled controller.
#[derive(Debug, Clone)]
pub struct StudyResult {
    pub statics: Vec<StaticDesign>,
    pub sizings: Vec<(u32, Result<HydraulicSizing>)>,
    pub optimization: Optimization,
    pub chosen: Option<Chosen>,
    /// Operability of the chosen design on [`STUDY_OPERABILITY_GRID`] (short records: an
    /// overview, not a certification; `ahc operability` runs the full 20 min cells).
    pub operability: Option<Result<Operability>>,
}

/// The study's operability overview: Hs 1…4 m × Tp 6…12 s (16 cells) of
/// [`STUDY_OPERABILITY_DURATION_S`] each, after the configured settling.
pub fn study_operability_grid() -> Grid {
    Grid {
        hs_m: vec![1.0, 2.0, 3.0, 4.0],
        tp_s: vec![6.0, 8.0, 10.0, 12.0],
    }
}

/// Record of every cell of the study's operability overview [s].
pub const STUDY_OPERABILITY_DURATION_S: f64 = 120.0;

/// What [`operability`] refuses before it runs a cell, for front ends to check before they start
/// a progress display or write a batch script: the record's `duration_s` and what
/// [`operability_grid::check`] refuses.
pub fn check_operability(
    params: &Params,
    sheaves: u32,
    grid: &Grid,
    duration_s: Option<f64>,
) -> Result<()> {
    checked_duration(duration_s)?;
    operability_grid::check(params, sheaves, grid)
}

/// What an operability run covers besides the design: the sea states, each cell's record after
/// settling (default `load_cases.sea_duration_s`), the controller mode, the scatter diagram that
/// weights the passing cells, and the shard of a split run (every cell without one).
#[derive(Debug, Clone, Copy)]
pub struct OperabilityRun<'a> {
    pub grid: &'a Grid,
    pub duration_s: Option<f64>,
    pub mode: ControlMode,
    pub scatter: Option<&'a Scatter>,
    pub shard: Option<Shard>,
}

/// Operability of design `sheaves` on the drive `rig.drive` selects (docs/seas.md §9): every cell of
/// `run` an LC3 run (`progress` is called once per finished cell).
pub fn operability(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    run: &OperabilityRun,
    progress: &(dyn Fn() + Sync),
) -> Result<Operability> {
    Params::check_sheaves("sheaves", sheaves)?;
    checked_duration(run.duration_s)?;
    let (drive, _) = drive(params, catalog, sheaves)?;
    operability_on(&drive, sheaves, run, progress)
}

/// [`operability`] on `drive`, the drive [`drive`] chose for `sheaves`: a front end that records
/// the drive, or shows progress only once the inputs are known to be good, chooses it first.
pub fn operability_on(
    drive: &Params,
    sheaves: u32,
    run: &OperabilityRun,
    progress: &(dyn Fn() + Sync),
) -> Result<Operability> {
    Params::check_sheaves("sheaves", sheaves)?;
    let duration_s = checked_duration(run.duration_s)?.unwrap_or(drive.load_cases.sea_duration_s);
    operability_grid::operability(
        drive,
        sheaves,
        run.grid,
        duration_s,
        run.mode,
        run.scatter,
        run.shard,
        progress,
    )
}

impl StudyResult {
    /// Everything that failed: each chosen run's requirements, or that no candidate passes.
    pub fn failures(&self) -> Vec<String> {
        match &self.chosen {
            Some(c) => c.failures(),
            None => vec!["no candidate passes every requirement".into()],
        }
    }
}

/// Static dimensioning of every count (paper §3.1).
pub fn statics(params: &Params, sheaves: &[u32]) -> Result<Vec<StaticDesign>> {
    sheaves.iter().map(|&n| static_design(params, n)).collect()
}

/// Hydraulic sizing of every count (paper §4.1), each with its own outcome, for the duty the
/// family's drum has ([`duty_params`]), as the simulations size it.
pub fn sizings(
    params: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
) -> Vec<(u32, Result<HydraulicSizing>)> {
    let duty = duty_params(params);
    sheaves
        .iter()
        .map(|&n| (n, size(&duty, catalog, n)))
        .collect()
}

/// The design sweep over `sheaves` (with `space`, × every catalogue drum × gear ratio);
/// `progress` is called once per finished candidate.
pub fn design_sweep(
    params: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
    space: bool,
    mode: ControlMode,
    progress: &(dyn Fn() + Sync),
) -> Optimization {
    optimize(
        params,
        catalog,
        &design_points(sheaves, space, catalog),
        mode,
        progress,
    )
}

/// The points of a sweep: sheave counts, or with `space` × catalogue drums × gear ratios.
pub fn design_points(sheaves: &[u32], space: bool, catalog: &Catalog) -> Vec<DesignPoint> {
    if space {
        grid_points(sheaves, catalog)
    } else {
        sheave_points(sheaves)
    }
}

/// How many candidates a sweep evaluates (with `shard`, that shard's share): what a progress
/// display counts to.
pub fn design_sweep_len(
    sheaves: &[u32],
    space: bool,
    catalog: &Catalog,
    shard: Option<Shard>,
) -> usize {
    Shard::indices(shard, design_points(sheaves, space, catalog).len()).len()
}

/// Shard `shard` of the design sweep [`design_sweep`] runs: its candidates, evaluated but not
/// ranked (`progress` is called once per finished candidate).
pub fn design_shard(
    params: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
    space: bool,
    mode: ControlMode,
    shard: Shard,
    progress: &(dyn Fn() + Sync),
) -> ShardSweep {
    let points = design_points(sheaves, space, catalog);
    evaluate_shard(params, catalog, &points, mode, shard, progress)
}

/// The cascade gains of design `sheaves` on the drive `rig.drive` selects, tuned for LC1 over
/// `load_cases.heave_duration_s` with up to `iterations` simplex steps; `started` is called once
/// the drive is chosen, before the first LC1 run (a long search can say that it runs).
pub fn tune(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    iterations: u64,
    started: &dyn Fn(),
) -> Result<Tuned> {
    let drive = drive_params(params, catalog, sheaves)?;
    started();
    tune_gains(
        &drive,
        sheaves,
        iterations,
        params.load_cases.heave_duration_s,
    )
}

/// Run the study for `sheaves` (`progress` is called once per finished candidate).
pub fn study(
    params: &Params,
    catalog: &Catalog,
    sheaves: &[u32],
    progress: &(dyn Fn() + Sync),
) -> Result<StudyResult> {
    let statics = statics(params, sheaves)?;
    let sizings = sizings(params, catalog, sheaves);
    let optimization = design_sweep(
        params,
        catalog,
        sheaves,
        false,
        ControlMode::Continuous,
        progress,
    );
    let chosen = match optimization.best {
        Some(i) => Some(chosen_runs(params, catalog, &optimization, i)?),
        None => None,
    };
    // On the chosen run's own drive (a catalogue drum or gear ratio of a space search included).
    let operability = chosen.as_ref().map(|c| {
        operability_grid::operability(
            &c.lc1.params,
            c.lc1.sheaves,
            &study_operability_grid(),
            STUDY_OPERABILITY_DURATION_S,
            ControlMode::Continuous,
            None,
            None,
            &|| {},
        )
    });
    Ok(StudyResult {
        statics,
        sizings,
        optimization,
        chosen,
        operability,
    })
}

/// LC1 and LC2 of candidate `i` with the sampled controller of `params`.
fn chosen_runs(params: &Params, catalog: &Catalog, o: &Optimization, i: usize) -> Result<Chosen> {
    let best = &o.candidates[i];
    let sizing = best.sizing.clone().ok_or_else(|| {
        Error::invalid(
            "catalogue",
            "(none)",
            "a sized drive for the best candidate",
        )
    })?;
    let drive = sizing.apply(params, catalog);
    let n = best.point.sheaves;
    let used = DriveUsed::of(params, catalog, n, &drive, Some(&sizing))?;
    let on = OnDrive {
        params: drive,
        sizing: Some(sizing),
        used,
    };
    let lc1 = load_case_run(
        on.clone(),
        n,
        Scenario::Heave,
        None,
        &mut Discard,
        Keeping::All,
    )?;
    let lc2 = load_case_run(on, n, Scenario::Landing, None, &mut Discard, Keeping::All)?;
    Ok(Chosen {
        candidate: i,
        lc1,
        lc2,
    })
}

/// One phase of a subsea lift and its run (docs/model.md §13.3).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct PhaseRun {
    #[serde(flatten)]
    pub phase: Phase,
    pub label: String,
    pub feedback: Feedback,
    /// The lift line: its unstretched length and element count.
    pub line_length_m: f64,
    pub elements: usize,
    /// The line's fundamental axial period with the hook held: the bar with an end mass
    /// (analytic) and the lumped model's own.
    pub natural_period_s: f64,
    pub lumped_period_s: f64,
    pub summary: load_case::Summary,
}

/// A subsea lift on one design: every phase on the drive sized for the heaviest.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct LiftRun {
    pub sheaves: u32,
    pub depths_m: Vec<f64>,
    /// The drive's sizing (for the phase that loads it most), when `rig.drive = "sized"`.
    pub sizing: Option<HydraulicSizing>,
    pub phases: Vec<PhaseRun>,
    /// The line's fundamental period (bar with an end mass) from the shortest phase's line to
    /// the deepest's.
    pub period_curve: Vec<PeriodPoint>,
    /// The periods holding the central 90 % of the lift's sea's energy, and its peak period [s]
    /// (docs/model.md §13.3).
    pub wave_band_s: (f64, f64),
    pub peak_period_s: f64,
    /// The shard of the phases this run holds (`phases` in index order), `None` for the
    /// whole lift.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
}

/// A point of [`LiftRun::period_curve`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct PeriodPoint {
    pub line_length_m: f64,
    pub natural_period_s: f64,
}

/// Points of [`LiftRun::period_curve`].
const PERIOD_CURVE_POINTS: usize = 60;

/// The periods between which the central 90 % of `spectrum`'s energy lies, shortest first
/// (docs/model.md §13.3).
fn wave_band(spectrum: &crate::environment::spectrum::Spectrum) -> (f64, f64) {
    let (omega, energy) = spectrum.cumulative();
    let m0 = *energy.last().unwrap_or(&0.0);
    let at = |share: f64| {
        let i = energy.partition_point(|e| *e < share * m0);
        omega[i.min(omega.len() - 1)]
    };
    let period = |w: f64| 2.0 * std::f64::consts::PI / w;
    (period(at(0.95)), period(at(0.05)))
}

impl LiftRun {
    /// Every phase's failed requirements, labelled.
    pub fn failures(&self) -> Vec<String> {
        self.phases
            .iter()
            .flat_map(|p| {
                let label = format!("{} ({:?} feedback)", p.label, p.feedback);
                p.summary
                    .requirements
                    .failures()
                    .into_iter()
                    .map(move |f| format!("{label}: {f}"))
            })
            .collect()
    }
}

/// `q` to be sized for the lift's sea when no design sea is set (docs/model.md §13.3): a lift
/// runs in `params`'s irregular sea (the sinusoid read as JONSWAP), not the paper's sinusoid.
fn sized_for_lift_sea(mut q: Params, params: &Params) -> Params {
    let spectral = matches!(
        crate::environment::irregular(params).sea.kind,
        crate::params::SeaKind::Jonswap | crate::params::SeaKind::PiersonMoskowitz
    );
    if q.sizing.design_hs_m == 0.0 && spectral {
        q.sizing.design_hs_m = params.sea.significant_wave_height_m;
        q.sizing.design_tp_s = params.sea.peak_period_s;
    }
    q
}

/// The drive of a lift whose phases run on `phase_params`: the one the heaviest phase needs
/// in the lift's sea (docs/model.md §13.3), with its sizing when it comes from the catalogue.
fn lift_drive(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    phase_params: &[Params],
) -> Result<(Params, Option<HydraulicSizing>)> {
    let heaviest = phase_params
        .iter()
        .map(|q| Ok((Rig::new(q, sheaves)?.suspended_load(), q)))
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, q)| q.clone())
        .expect("a lift has phases");
    drive(&sized_for_lift_sea(heaviest, params), catalog, sheaves)
}

/// `q` on `drive`'s gearbox, motors, valves and HPU, taken as configured.
fn on_drive(q: &Params, drive: &Params) -> Params {
    let mut q = q.clone();
    (q.gearbox, q.motor, q.valve, q.hpu) = (
        drive.gearbox.clone(),
        drive.motor.clone(),
        drive.valve.clone(),
        drive.hpu.clone(),
    );
    q.rig.drive = DriveSource::Config;
    q
}

/// A subsea lift (docs/model.md §13.3): in air, through the splash zone, at every station of
/// `depths` (bottom depth below the mean water level) — with both feedbacks there, the hook's
/// and the payload's, to compare them — and landing on the seabed, each phase on the lift
/// line that puts the payload where it starts, all on the drive the heaviest phase needs.
/// Stations hold for `duration_s` of record after the run-in (default
/// `load_cases.sea_duration_s`). Phases run in parallel; `progress` is called once per
/// finished phase.
pub fn lift(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    depths: &[f64],
    duration_s: Option<f64>,
    progress: &(dyn Fn() + Sync),
) -> Result<LiftRun> {
    lift_shard(params, catalog, sheaves, depths, duration_s, None, progress)
}

/// The phases a lift on `depths` runs, in index order (in air, splash, each station with
/// the hook's and the payload's feedback, landing): the points `--shard` splits.
pub fn lift_phase_count(depths: &[f64]) -> usize {
    3 + 2 * depths.len()
}

/// [`lift`], running only `shard`'s phases (all with `None`). Drive, period curve and wave
/// band come from every phase's parameters (no simulation), so every shard and the whole
/// lift agree on them and [`merge_lifts`] joins the shards into the whole.
pub fn lift_shard(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    depths: &[f64],
    duration_s: Option<f64>,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<LiftRun> {
    use rayon::prelude::*;
    Params::check_sheaves("sheaves", sheaves)?;
    let duration_s = checked_duration(duration_s)?;
    let sea = crate::environment::irregular(params);
    let spectrum = crate::environment::motion::spectrum(&sea).ok_or_else(|| {
        Error::invalid(
            "sea.kind",
            sea.sea.kind.name(),
            "a spectral sea for a lift (jonswap or pierson-moskowitz)",
        )
    })?;
    let mut runs: Vec<(Phase, Feedback)> = vec![(Phase::InAir, params.controller.feedback)];
    runs.push((Phase::Splash, params.controller.feedback));
    for &depth_m in depths {
        for feedback in [Feedback::Hook, Feedback::Payload] {
            runs.push((Phase::Station { depth_m }, feedback));
        }
    }
    runs.push((Phase::Landing, params.controller.feedback));
    let phase_params: Vec<Params> = runs
        .iter()
        .map(|(phase, feedback)| {
            // Every phase in the lift's sea, the landing too (docs/model.md §13.3).
            let mut q = phase.params(&crate::environment::irregular(params))?;
            q.controller.feedback = *feedback;
            if *feedback == Feedback::Payload {
                q.controller.mode = ControlMode::Sampled;
            }
            q.validate()?;
            Ok(q)
        })
        .collect::<Result<_>>()?;
    let (drive, sizing) = lift_drive(params, catalog, sheaves, &phase_params)?;
    let phases = Shard::indices(shard, runs.len())
        .into_par_iter()
        .map(|i| (&runs[i], &phase_params[i]))
        .map(|((phase, feedback), q)| {
            let q = on_drive(q, &drive);
            let case = match phase {
                Phase::InAir | Phase::Station { .. } => LoadCase::Sea,
                Phase::Splash => LoadCase::Splash,
                Phase::Landing => LoadCase::Landing,
            };
            let record = match phase {
                Phase::InAir | Phase::Station { .. } => duration_s,
                Phase::Splash | Phase::Landing => None,
            };
            let summary = load_case::summary(&q, sheaves, case, record)?;
            let rig = Rig::new(&q, sheaves)?;
            let lift = rig.lift.as_ref().expect("every phase has a line");
            let m_eff = lift.payload.mass + lift.payload.added_mass;
            let l = &q.line;
            progress();
            Ok(PhaseRun {
                phase: *phase,
                label: phase.label(),
                feedback: *feedback,
                line_length_m: l.length_m,
                elements: lift.nodes(),
                natural_period_s: fundamental_period(
                    l.length_m,
                    l.mass_per_length_kg_m,
                    l.axial_stiffness_n,
                    m_eff,
                ),
                lumped_period_s: lift.lumped_period(),
                summary,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    // Every phase's line, also those of other shards.
    let deepest = phase_params
        .iter()
        .map(|q| q.line.length_m)
        .fold(f64::NEG_INFINITY, f64::max);
    // The bar formula in closed form over the lengths: the payload's effective mass is the
    // submerged one of the deepest phase (docs/model.md §13.1).
    let l = &params.line;
    let m_eff = {
        let q = phase_params
            .iter()
            .max_by(|a, b| a.line.length_m.total_cmp(&b.line.length_m))
            .expect("a lift has phases");
        let lift = Rig::new(q, sheaves)?.lift.expect("every phase has a line");
        lift.payload.mass + lift.payload.added_mass
    };
    let shortest = phase_params
        .iter()
        .map(|q| q.line.length_m)
        .fold(f64::INFINITY, f64::min);
    let period_curve = (0..PERIOD_CURVE_POINTS)
        .map(|i| {
            let share = i as f64 / (PERIOD_CURVE_POINTS - 1) as f64;
            let length = shortest + share * (deepest - shortest);
            PeriodPoint {
                line_length_m: length,
                natural_period_s: fundamental_period(
                    length,
                    l.mass_per_length_kg_m,
                    l.axial_stiffness_n,
                    m_eff,
                ),
            }
        })
        .collect();
    Ok(LiftRun {
        sheaves,
        depths_m: depths.to_vec(),
        sizing,
        phases,
        period_curve,
        wave_band_s: wave_band(&spectrum),
        peak_period_s: spectrum.peak_period_s(),
        shard,
    })
}
