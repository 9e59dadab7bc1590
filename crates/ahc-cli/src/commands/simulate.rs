//! `ahc simulate --scenario …`: one run, its time series, summary and figures.

use crate::cli::{Common, Scenario};
use crate::config;
use crate::output::figures::{self, write_figures};
use crate::output::{timeseries_csv, write_atomic, write_json};
use crate::{BadInput, RequirementFailed};
use ahc::design::sizing::drive_params;
use ahc::params::Params;
use ahc::scenario::drive_step::{self, CommandProfile};
use ahc::scenario::load_case::{self, LoadCase};
use ahc::scenario::requirement::Requirement;
use ahc::scenario::static_hold;
use anyhow::Result;
use serde::Serialize;
use std::path::Path;

/// Default simulated time of static-hold [s]: 3 heave periods to settle + 3 evaluated, margin.
const DEFAULT_DURATION_S: f64 = 100.0;

/// Wire requirements of SPEC §6 for a static-hold run.
#[derive(Debug, Clone, Serialize)]
struct WireRequirements {
    /// Smallest wire force [N] must stay above 0 (never slack).
    pub min_wire_force_n: Requirement,
    /// Largest wire force [N] within MBL / safety factor.
    pub max_wire_force_n: Requirement,
    /// Eytelwein margin ≥ 1 at every sheave.
    pub min_slip_margin: Requirement,
}

impl WireRequirements {
    pub fn check(p: &Params, s: &static_hold::Summary) -> Self {
        WireRequirements {
            min_wire_force_n: Requirement::above(s.min_wire_force_n, 0.0),
            max_wire_force_n: Requirement::at_most(
                s.max_wire_force_n,
                p.wire.min_breaking_load_n / p.wire.design_safety_factor,
            ),
            min_slip_margin: Requirement::at_least(s.min_slip_margin, 1.0),
        }
    }

    /// Names of the failed requirements.
    pub fn failures(&self) -> Vec<String> {
        [
            ("min_wire_force_n", &self.min_wire_force_n),
            ("max_wire_force_n", &self.max_wire_force_n),
            ("min_slip_margin", &self.min_slip_margin),
        ]
        .into_iter()
        .filter(|(_, r)| !r.pass)
        .map(|(n, r)| format!("{n} = {:.4} (limit {:.4})", r.value, r.limit))
        .collect()
    }
}

#[derive(Serialize)]
struct StaticHoldFile<'a> {
    #[serde(flatten)]
    summary: &'a static_hold::Summary,
    requirements: &'a WireRequirements,
}

/// Run static-hold and write its files into `out`.
fn static_hold_files(
    params: &Params,
    sheaves: u32,
    duration_s: f64,
    out: &Path,
) -> Result<(static_hold::Summary, WireRequirements)> {
    let (rec, summary) = static_hold::run(params, sheaves, duration_s)?;
    let requirements = WireRequirements::check(params, &summary);
    write_atomic(&out.join("timeseries.csv"), &timeseries_csv(&rec.samples)?)?;
    write_figures(
        &out.join("plots"),
        figures::Run::StaticHold,
        params,
        &rec.samples,
        None,
    )?;
    write_json(
        &out.join("summary.json"),
        &StaticHoldFile {
            summary: &summary,
            requirements: &requirements,
        },
    )?;
    Ok((summary, requirements))
}

/// Run a load case on the drive `rig.drive` gives and write its files and figures into `out`.
pub fn load_case_files(
    params: &Params,
    sheaves: u32,
    case: LoadCase,
    duration_s: Option<f64>,
    out: &Path,
) -> Result<(load_case::Summary, Option<static_hold::Summary>)> {
    let (rec, summary, reference) =
        load_case::run_with_reference(params, sheaves, case, duration_s)?;
    write_atomic(&out.join("timeseries.csv"), &timeseries_csv(&rec.samples)?)?;
    write_json(&out.join("summary.json"), &summary)?;
    let run = match case {
        LoadCase::Heave => figures::Run::Heave,
        LoadCase::Landing => figures::Run::Landing {
            touchdown_s: summary.touchdown_time_s.unwrap_or(summary.duration_s / 2.0),
        },
    };
    write_figures(
        &out.join("plots"),
        run,
        params,
        &rec.samples,
        reference.as_ref().map(|(r, _)| r.samples.as_slice()),
    )?;
    Ok((summary, reference.map(|(_, s)| s)))
}

pub fn run(
    common: &Common,
    scenario: Scenario,
    duration: Option<f64>,
    command: Option<f64>,
    out: &Path,
) -> Result<()> {
    let params = config::load(common.config.as_deref())?;
    let sheaves = config::single_sheave(common.sheaves.as_deref(), &params)?;
    if let Some(d) = duration.filter(|d| !(d.is_finite() && *d > 0.0 && *d <= 1e6)) {
        return Err(BadInput(format!(
            "invalid value for `--duration`: {d} (allowed: 0 < S <= 1e6 s)"
        ))
        .into());
    }
    let failed = match scenario {
        Scenario::StaticHold => {
            let (summary, req) = static_hold_files(
                &params,
                sheaves,
                duration.unwrap_or(DEFAULT_DURATION_S),
                out,
            )?;
            if common.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&StaticHoldFile {
                        summary: &summary,
                        requirements: &req
                    })?
                );
            } else {
                print_static_hold(&summary, &req);
            }
            req.failures()
        }
        Scenario::DriveStep => {
            let u = command.unwrap_or(0.5);
            if !(-1.0..=1.0).contains(&u) {
                return Err(BadInput(format!(
                    "invalid value for `--command`: {u} (allowed: -1 <= U <= 1)"
                ))
                .into());
            }
            let drive = drive_params(
                &params,
                &config::load_catalog(common.catalog.as_deref())?,
                sheaves,
            )?;
            let (rec, summary) = drive_step::run(
                &drive,
                sheaves,
                duration.unwrap_or(8.0),
                &CommandProfile::step(u),
            )?;
            write_atomic(&out.join("timeseries.csv"), &timeseries_csv(&rec.samples)?)?;
            write_json(&out.join("summary.json"), &summary)?;
            write_figures(
                &out.join("plots"),
                figures::Run::DriveStep { command: u },
                &drive,
                &rec.samples,
                None,
            )?;
            if common.json {
                println!("{}", serde_json::to_string_pretty(&summary)?);
            } else {
                print_drive_step(&summary);
            }
            vec![]
        }
        Scenario::Heave | Scenario::Landing => {
            let case = if scenario == Scenario::Heave {
                LoadCase::Heave
            } else {
                LoadCase::Landing
            };
            let drive = drive_params(
                &params,
                &config::load_catalog(common.catalog.as_deref())?,
                sheaves,
            )?;
            let (summary, _) = load_case_files(&drive, sheaves, case, duration, out)?;
            if common.json {
                println!("{}", serde_json::to_string_pretty(&summary)?);
            } else {
                print_load_case(&summary);
            }
            summary.requirements.failures()
        }
    };
    eprintln!(
        "wrote {}/timeseries.csv and {}/summary.json",
        out.display(),
        out.display()
    );
    if failed.is_empty() {
        Ok(())
    } else {
        Err(RequirementFailed(failed.join("; ")).into())
    }
}

fn print_solver(st: &ahc::sim::RunStats) {
    let s = &st.solver;
    println!(
        "  solver: {} steps ({} rejected), {} rhs, {} Jacobians, {} LU; {:.3} s wall, {:.0}x real time",
        s.steps,
        s.rejected_steps,
        s.rhs_evaluations,
        s.jacobian_evaluations,
        s.lu_decompositions,
        st.wall_time_s,
        st.real_time_factor
    );
}

fn print_requirement(name: &str, r: &Requirement) {
    println!(
        "  {:<34}{} (value {:.4}, limit {:.4})",
        name,
        if r.pass { "pass" } else { "FAIL" },
        r.value,
        r.limit
    );
}

fn print_static_hold(s: &static_hold::Summary, req: &WireRequirements) {
    println!(
        "{} — {} sheaves, {:.0} s (drum held: the uncompensated reference)",
        s.scenario, s.sheaves, s.duration_s
    );
    println!(
        "  heave peak-to-peak        {:.4} m",
        s.heave_peak_to_peak_m
    );
    println!(
        "  payload peak-to-peak      {:.4} m (last 3 periods from {:.0} s)",
        s.payload_peak_to_peak_m, s.window_start_s
    );
    println!(
        "  compensation efficiency   {:.4}",
        s.compensation_efficiency
    );
    println!(
        "  wire force min / max      {:.0} / {:.0} N",
        s.min_wire_force_n, s.max_wire_force_n
    );
    println!(
        "  max drum torque           {:.0} N m",
        s.max_drum_torque_nm
    );
    println!("  min slip margin           {:.3}", s.min_slip_margin);
    print_requirement("never slack", &req.min_wire_force_n);
    print_requirement("wire within MBL/SF", &req.max_wire_force_n);
    print_requirement("no slip", &req.min_slip_margin);
    print_solver(&s.solver);
}

fn print_drive_step(s: &drive_step::Summary) {
    let bar = |p: f64| p / 1e5;
    let lpm = |q: f64| q * 60_000.0;
    println!(
        "{} — {} sheaves, {:.1} s, valve steps {:?}",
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
        "  supply pressure           {:.1} .. {:.1} bar",
        bar(s.supply_pressure_pa.min),
        bar(s.supply_pressure_pa.max)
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
        "  wire force min / max      {:.0} / {:.0} N",
        s.min_wire_force_n, s.max_wire_force_n
    );
    print_solver(&s.solver);
}

fn print_load_case(s: &load_case::Summary) {
    let name = match s.scenario {
        LoadCase::Heave => "heave (LC1)",
        LoadCase::Landing => "landing (LC2)",
    };
    println!(
        "{name} — {} sheaves, {:.0} s, {}",
        s.sheaves, s.duration_s, s.controller
    );
    let g = &s.gains;
    println!(
        "  gains: K_θ {:.3} 1/s, K_ω {:.3}, T_i {:.4} s",
        g.position_gain_1_s, g.speed_loop_gain, g.speed_integral_time_s
    );
    println!(
        "  payload peak-to-peak      {:.4} m over the last 3 periods (heave {:.3} m)",
        s.payload_peak_to_peak_m, s.heave_peak_to_peak_m
    );
    if let Some(u) = &s.uncompensated {
        println!(
            "  drum held (reference)     {:.4} m, η = {:.4}",
            u.payload_peak_to_peak_m, u.compensation_efficiency
        );
    }
    println!(
        "  compensation efficiency   {:.4}",
        s.compensation_efficiency
    );
    if let (Some(t), Some(v)) = (s.lowering_time_s, s.landing_speed_m_s) {
        println!(
            "  lowering time             {t:.2} s, landing speed {v:.3} m/s, peak seabed force {:.0} N",
            s.peak_seabed_force_n
        );
    }
    println!(
        "  wire force min / max      {:.0} / {:.0} N, min slip margin {:.3}",
        s.min_wire_force_n, s.max_wire_force_n, s.min_slip_margin
    );
    println!(
        "  max drum torque           {:.0} N m, max |Δp| {:.1} bar, max stroke {:.1} %",
        s.max_drum_torque_nm,
        s.max_pressure_difference_pa / 1e5,
        100.0 * s.max_valve_stroke
    );
    let r = &s.requirements;
    for (n, req) in [
        ("compensation efficiency", r.compensation_efficiency),
        ("lowering time [s]", r.lowering_time_s),
        ("landing speed [m/s]", r.landing_speed_m_s),
        ("peak seabed force [N]", r.peak_seabed_force_n),
        ("never slack [N]", Some(r.min_wire_force_n)),
        ("wire within MBL/SF [N]", Some(r.max_wire_force_n)),
        ("no slip", Some(r.min_slip_margin)),
        ("valve stroke", Some(r.max_valve_stroke)),
        (
            "load pressure below relief [Pa]",
            Some(r.max_pressure_difference_pa),
        ),
        ("no cavitation [s]", Some(r.cavitation_time_s)),
    ] {
        if let Some(req) = req {
            print_requirement(n, &req);
        }
    }
    print_solver(&s.solver);
}
