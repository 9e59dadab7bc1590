//! `ahc simulate --scenario …`: one run, its time series and its summary.

use crate::RequirementFailed;
use crate::cli::{Common, Scenario};
use crate::config;
use crate::output::{timeseries_csv, write_atomic, write_json};
use ahc::params::Params;
use ahc::scenario::drive_step::{self, CommandProfile};
use ahc::scenario::static_hold;
use anyhow::Result;
use serde::Serialize;
use std::path::Path;

/// Default simulated time [s]: 3 heave periods to settle + 3 evaluated, with margin.
pub const DEFAULT_DURATION_S: f64 = 100.0;

/// A requirement as DESIGN.md writes it: `{"limit", "value", "pass"}`.
#[derive(Debug, Clone, Serialize)]
pub struct Requirement {
    pub limit: f64,
    pub value: f64,
    pub pass: bool,
}

impl Requirement {
    pub fn at_most(value: f64, limit: f64) -> Self {
        Requirement {
            limit,
            value,
            pass: value <= limit,
        }
    }
    pub fn at_least(value: f64, limit: f64) -> Self {
        Requirement {
            limit,
            value,
            pass: value >= limit,
        }
    }
}

/// Wire requirements of SPEC §6 for a static-hold run.
#[derive(Debug, Clone, Serialize)]
pub struct WireRequirements {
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
            min_wire_force_n: Requirement {
                limit: 0.0,
                value: s.min_wire_force_n,
                pass: s.min_wire_force_n > 0.0,
            },
            max_wire_force_n: Requirement::at_most(
                s.max_wire_force_n,
                p.wire.min_breaking_load_n / p.wire.design_safety_factor,
            ),
            min_slip_margin: Requirement::at_least(s.min_slip_margin, 1.0),
        }
    }

    /// Names of the failed requirements.
    pub fn failures(&self) -> Vec<&'static str> {
        [
            ("min_wire_force_n", &self.min_wire_force_n),
            ("max_wire_force_n", &self.max_wire_force_n),
            ("min_slip_margin", &self.min_slip_margin),
        ]
        .into_iter()
        .filter(|(_, r)| !r.pass)
        .map(|(n, _)| n)
        .collect()
    }
}

#[derive(Serialize)]
struct SummaryFile<'a> {
    #[serde(flatten)]
    summary: &'a static_hold::Summary,
    requirements: &'a WireRequirements,
}

/// Run static-hold and write its files into `out`.
pub fn static_hold_files(
    params: &Params,
    sheaves: u32,
    duration_s: f64,
    out: &Path,
) -> Result<(static_hold::Summary, WireRequirements)> {
    let (rec, summary) = static_hold::run(params, sheaves, duration_s)?;
    let requirements = WireRequirements::check(params, &summary);
    write_atomic(
        &out.join("timeseries.csv"),
        &timeseries_csv(&rec.samples, |_| 0.0)?,
    )?;
    write_json(
        &out.join("summary.json"),
        &SummaryFile {
            summary: &summary,
            requirements: &requirements,
        },
    )?;
    Ok((summary, requirements))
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
    let default_duration = if scenario == Scenario::DriveStep {
        8.0
    } else {
        DEFAULT_DURATION_S
    };
    let duration_s = duration.unwrap_or(default_duration);
    if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= 1e6) {
        return Err(crate::BadInput(format!(
            "invalid value for `--duration`: {duration_s} (allowed: 0 < S <= 1e6 s)"
        ))
        .into());
    }
    match scenario {
        Scenario::StaticHold => {
            let (summary, req) = static_hold_files(&params, sheaves, duration_s, out)?;
            if common.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&SummaryFile {
                        summary: &summary,
                        requirements: &req
                    })?
                );
            } else {
                print_summary(&summary, &req);
            }
            eprintln!(
                "wrote {}/timeseries.csv and {}/summary.json",
                out.display(),
                out.display()
            );
            let failed = req.failures();
            if !failed.is_empty() {
                return Err(RequirementFailed(failed.join(", ")).into());
            }
        }
        Scenario::DriveStep => {
            let u = command.unwrap_or(0.5);
            if !(-1.0..=1.0).contains(&u) {
                return Err(crate::BadInput(format!(
                    "invalid value for `--command`: {u} (allowed: -1 <= U <= 1)"
                ))
                .into());
            }
            let (rec, summary) =
                drive_step::run(&params, sheaves, duration_s, &CommandProfile::step(u))?;
            write_atomic(
                &out.join("timeseries.csv"),
                &timeseries_csv(&rec.samples, |_| 0.0)?,
            )?;
            write_json(&out.join("summary.json"), &summary)?;
            if common.json {
                println!("{}", serde_json::to_string_pretty(&summary)?);
            } else {
                print_drive_summary(&summary);
            }
            eprintln!(
                "wrote {}/timeseries.csv and {}/summary.json",
                out.display(),
                out.display()
            );
        }
    }
    Ok(())
}

fn print_drive_summary(s: &drive_step::Summary) {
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
    let st = &s.solver;
    println!(
        "  solver: {} steps ({} rejected), {} rhs, {} Jacobians, {} LU; {:.3} s wall, {:.0}x real time",
        st.solver.steps,
        st.solver.rejected_steps,
        st.solver.rhs_evaluations,
        st.solver.jacobian_evaluations,
        st.solver.lu_decompositions,
        st.wall_time_s,
        st.real_time_factor
    );
}

fn print_summary(s: &static_hold::Summary, req: &WireRequirements) {
    let st = &s.solver;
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
    for (name, r) in [
        ("never slack", &req.min_wire_force_n),
        ("within MBL/SF", &req.max_wire_force_n),
        ("no slip", &req.min_slip_margin),
    ] {
        println!(
            "  requirement {:<14}{} (value {:.3}, limit {:.3})",
            name,
            if r.pass { "pass" } else { "FAIL" },
            r.value,
            r.limit
        );
    }
    println!(
        "  solver: {} steps ({} rejected), {} rhs, {} Jacobians, {} LU; {:.3} s wall, {:.0}x real time",
        st.solver.steps,
        st.solver.rejected_steps,
        st.solver.rhs_evaluations,
        st.solver.jacobian_evaluations,
        st.solver.lu_decompositions,
        st.wall_time_s,
        st.real_time_factor
    );
}
