//! `ahc simulate --scenario …`: one run, its time series, summary, figures and manifest.

use super::text::{measured, requirement_line, solver_line};
use crate::cli::{Common, OneSheave, Scenario};
use crate::config;
use crate::output::figures::{self, write_figures};
use crate::output::manifest::manifest;
use crate::output::{RunDir, timeseries_csv, write_atomic, write_json};
use crate::{BadInput, RequirementFailed};
use ahc::design::catalog::Catalog;
use ahc::design::sizing::{drive_params, size};
use ahc::params::{DriveSource, Params};
use ahc::plant::Sample;
use ahc::scenario::drive_step::{self, CommandProfile};
use ahc::scenario::load_case::{self, LoadCase};
use ahc::scenario::static_hold;
use anyhow::Result;
use clap::ValueEnum;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// Default simulated time of static-hold [s]: 3 heave periods to settle + 3 evaluated, margin.
const DEFAULT_DURATION_S: f64 = 100.0;
/// Default simulated time of drive-step [s]: the four steps of [`CommandProfile::step`] + 3 s.
const DRIVE_STEP_DURATION_S: f64 = 8.0;
/// Longest `--duration` [s]: bounded time and memory (5.6 h; past 1e4 s the 1,000,000-sample
/// cap asks for a longer `solver.output_interval_s`).
const MAX_DURATION_S: f64 = 2e4;

/// The simulation's drive: `rig.drive` sized from the catalogue (with the entries it used) or
/// the config's.
pub fn drive(params: &Params, catalog: &Catalog, sheaves: u32) -> Result<(Params, Value)> {
    let used = match params.rig.drive {
        DriveSource::Sized => {
            crate::output::manifest::sizing_entries(&size(params, catalog, sheaves)?)
        }
        DriveSource::Config => json!("none: rig.drive = \"config\""),
    };
    Ok((drive_params(params, catalog, sheaves)?, used))
}

/// The time series and summary of one run, and its figures under `plots/`.
fn write_run(dir: &Path, samples: &[Sample], summary: &impl serde::Serialize) -> Result<()> {
    write_atomic(&dir.join("timeseries.csv"), &timeseries_csv(samples)?)?;
    write_json(&dir.join("summary.json"), summary)
}

/// Run a load case on `drive` and write its files and figures into `dir`.
pub fn load_case_files(
    drive: &Params,
    sheaves: u32,
    case: LoadCase,
    duration_s: Option<f64>,
    dir: &Path,
) -> Result<(load_case::Summary, Option<static_hold::Summary>)> {
    let (rec, summary, reference) =
        load_case::run_with_reference(drive, sheaves, case, duration_s)?;
    write_run(dir, &rec.samples, &summary)?;
    let run = match case {
        LoadCase::Heave => figures::Run::Heave,
        LoadCase::Landing => figures::Run::Landing {
            touchdown_s: summary
                .landing
                .as_ref()
                .and_then(|l| l.touchdown_time_s.clone().ok())
                .unwrap_or(summary.duration_s / 2.0),
        },
    };
    write_figures(
        &dir.join("plots"),
        run,
        drive,
        &rec.samples,
        reference.as_ref().map(|(r, _)| r.samples.as_slice()),
    )?;
    Ok((summary, reference.map(|(_, s)| s)))
}

/// `--duration` checked: positive, finite, at most [`MAX_DURATION_S`].
fn checked_duration(duration: Option<f64>) -> Result<Option<f64>> {
    match duration {
        Some(d) if !(d.is_finite() && d > 0.0 && d <= MAX_DURATION_S) => {
            Err(BadInput::value("--duration", d, format!("0 < S <= {MAX_DURATION_S} s")).into())
        }
        d => Ok(d),
    }
}

pub fn run(
    common: &Common,
    sheaves: &OneSheave,
    scenario: Scenario,
    duration: Option<f64>,
    command: Option<f64>,
    out: Option<&Path>,
) -> Result<()> {
    let params = config::load(common)?;
    let sheaves = config::single_sheave(sheaves.sheaves.as_deref(), &params)?;
    let duration = checked_duration(duration)?;
    let u = command.unwrap_or(0.5);
    if !(-1.0..=1.0).contains(&u) {
        return Err(BadInput::value("--command", u, "-1 <= U <= 1").into());
    }
    let catalog = config::load_catalog(common.catalog.as_deref())?;
    let name = scenario
        .to_possible_value()
        .map_or("run".to_string(), |v| v.get_name().to_string());
    let out = out.map_or_else(|| PathBuf::from("out").join(&name), Path::to_path_buf);
    let dir = RunDir::prepare(&out)?;
    let (doc, failures, used) = match scenario {
        Scenario::StaticHold => {
            let (rec, s) =
                static_hold::run(&params, sheaves, duration.unwrap_or(DEFAULT_DURATION_S))?;
            write_run(dir.path(), &rec.samples, &s)?;
            write_figures(
                &dir.path().join("plots"),
                figures::Run::StaticHold,
                &params,
                &rec.samples,
                None,
            )?;
            if !common.json {
                print_static_hold(&s);
            }
            (
                json!(s),
                s.requirements.failures(),
                json!("none: the drum is held"),
            )
        }
        Scenario::DriveStep => {
            let (drive, used) = drive(&params, &catalog, sheaves)?;
            let (rec, s) = drive_step::run(
                &drive,
                sheaves,
                duration.unwrap_or(DRIVE_STEP_DURATION_S),
                &CommandProfile::step(u),
            )?;
            write_run(dir.path(), &rec.samples, &s)?;
            write_figures(
                &dir.path().join("plots"),
                figures::Run::DriveStep { command: u },
                &drive,
                &rec.samples,
                None,
            )?;
            if !common.json {
                print_drive_step(&s);
            }
            (json!(s), vec![], used)
        }
        Scenario::Heave | Scenario::Landing => {
            let case = if scenario == Scenario::Heave {
                LoadCase::Heave
            } else {
                LoadCase::Landing
            };
            let (drive, used) = drive(&params, &catalog, sheaves)?;
            let (s, _) = load_case_files(&drive, sheaves, case, duration, dir.path())?;
            if !common.json {
                print_load_case(&s);
            }
            (json!(s), s.requirements.failures(), used)
        }
    };
    let target = dir.target().to_path_buf();
    dir.commit(manifest(
        &format!("simulate --scenario {name}"),
        common,
        &params,
        used,
    ))?;
    if common.json {
        crate::failure::print_json(&doc)?;
    }
    eprintln!(
        "wrote {}/ (timeseries.csv, summary.json, plots/, manifest.json)",
        target.display()
    );
    if failures.is_empty() {
        Ok(())
    } else {
        Err(RequirementFailed(failures.join("; ")).into())
    }
}

fn print_static_hold(s: &static_hold::Summary) {
    let w = &s.window;
    println!(
        "{} — {} sheaves, {:.0} s (drum held: the uncompensated reference)",
        s.scenario, s.sheaves, s.duration_s
    );
    println!(
        "  heave peak-to-peak        {}",
        measured(&w.heave_peak_to_peak_m, 1.0, 4, " m")
    );
    println!(
        "  payload peak-to-peak      {} (last 3 periods from {})",
        measured(&w.payload_peak_to_peak_m, 1.0, 4, " m"),
        measured(&w.window_start_s, 1.0, 0, " s")
    );
    println!(
        "  compensation efficiency   {}",
        measured(&w.compensation_efficiency, 100.0, 2, " %")
    );
    println!(
        "  wire tension min / max    {:.1} / {:.1} kN (upper ends)",
        s.min_wire_force_n / 1e3,
        s.max_wire_force_n / 1e3
    );
    println!(
        "  max drum torque           {:.2} kN m",
        s.max_drum_torque_nm / 1e3
    );
    println!("  min slip margin           {:.3}", s.min_slip_margin);
    for (n, r) in s.requirements.entries() {
        println!("{}", requirement_line(n, r));
    }
    println!("{}", solver_line(&s.solver));
}

fn print_drive_step(s: &drive_step::Summary) {
    let bar = |p: f64| p / 1e5;
    let lpm = |q: f64| q * 60_000.0;
    println!(
        "{} — {} sheaves, {:.1} s, valve steps {:?} (open loop, still water)",
        s.scenario, s.sheaves, s.duration_s, s.profile.0
    );
    println!(
        "  payload                   {:.3} .. {:.3} m",
        s.payload_m.min, s.payload_m.max
    );
    println!(
        "  pressure A / B            {:.1} .. {:.1} / {:.1} .. {:.1} bar",
        bar(s.pressure_a_pa.min),
        bar(s.pressure_a_pa.max),
        bar(s.pressure_b_pa.min),
        bar(s.pressure_b_pa.max)
    );
    println!(
        "  max |p_A − p_B|           {:.1} bar (relief cracks at {:.0} bar; max relief flow {:.0} l/min)",
        bar(s.max_pressure_difference_pa),
        bar(s.relief_pressure_pa),
        lpm(s.max_relief_flow_m3_s)
    );
    println!(
        "  min chamber pressure      {:.2} bar (vapour {:.2} bar; {:.2} s in the cavitation zone)",
        bar(s.min_pressure_pa),
        bar(s.vapour_pressure_pa),
        s.cavitation_time_s
    );
    println!(
        "  max motor speed           {:.0} rpm",
        s.max_motor_speed_rad_s * 30.0 / std::f64::consts::PI
    );
    println!(
        "  max HPU flow / power      {:.0} l/min / {:.0} kW",
        lpm(s.max_hpu_flow_m3_s),
        s.max_hpu_power_w / 1e3
    );
    println!(
        "  wire tension min / max    {:.1} / {:.1} kN{}",
        s.min_wire_force_n / 1e3,
        s.max_wire_force_n / 1e3,
        if s.min_wire_force_n <= 0.0 {
            " — a wire went SLACK"
        } else {
            ""
        }
    );
    for flag in &s.flags {
        println!("  warning: {flag}");
    }
    println!("{}", solver_line(&s.solver));
}

fn print_load_case(s: &load_case::Summary) {
    let name = match s.scenario {
        LoadCase::Heave => "heave (LC1)",
        LoadCase::Landing => "landing (LC2)",
    };
    let w = &s.window;
    println!(
        "{name} — {} sheaves, {:.0} s, {}",
        s.sheaves, s.duration_s, s.controller
    );
    let g = &s.gains;
    println!(
        "  gains: K_θ {:.3} 1/s, K_ω {:.3}, T_i {:.4} s",
        g.position_gain_1_s, g.speed_loop_gain, g.speed_integral_time_s
    );
    match &w.window_start_s {
        Ok(t0) => println!(
            "  payload peak-to-peak      {} (heave {}; window from {t0:.1} s)",
            measured(&w.payload_peak_to_peak_m, 1e3, 1, " mm"),
            measured(&w.heave_peak_to_peak_m, 1.0, 3, " m"),
        ),
        Err(why) => println!("  evaluation window         none: {why}"),
    }
    if let Some(u) = &s.uncompensated {
        println!(
            "  drum held (reference)     {}, η = {}",
            measured(&u.payload_peak_to_peak_m, 1.0, 4, " m"),
            measured(&u.compensation_efficiency, 100.0, 2, " %")
        );
    }
    println!(
        "  compensation efficiency   {}",
        measured(&w.compensation_efficiency, 100.0, 2, " %")
    );
    if let Some(t) = &s.start {
        println!(
            "  start transient           {} before the window; within ±10 mm from {}",
            measured(&t.start_deviation_m, 1e3, 1, " mm"),
            measured(&t.settling_time_s, 1.0, 1, " s")
        );
    }
    if let Some(l) = &s.landing {
        println!(
            "  lowering time             {}, landing speed {}, lift-offs {}",
            measured(&l.lowering_time_s, 1.0, 2, " s"),
            measured(&l.landing_speed_m_s, 1.0, 3, " m/s"),
            measured(&l.lift_offs, 1.0, 0, "")
        );
        println!(
            "  peak seabed force         {:.1} kN",
            s.peak_seabed_force_n / 1e3
        );
    }
    println!(
        "  wire tension min / max    {:.1} / {:.1} kN, ≥ {:.0} % of static, min slip margin {:.3}",
        s.min_wire_force_n / 1e3,
        s.max_wire_force_n / 1e3,
        100.0 * s.min_tension_ratio,
        s.min_slip_margin
    );
    println!(
        "  max drum torque           {:.2} kN m, max |Δp| {:.1} bar, max stroke {:.1} %",
        s.max_drum_torque_nm / 1e3,
        s.max_pressure_difference_pa / 1e5,
        100.0 * s.max_valve_stroke
    );
    for (n, r) in s.requirements.entries() {
        println!("{}", requirement_line(n, r));
    }
    println!("{}", solver_line(&s.solver));
}
