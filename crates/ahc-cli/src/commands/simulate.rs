//! `ahc simulate --scenario …`: one run, its time series, summary, figures and manifest.

use super::text::{measured, requirement_line, solver_line};
use crate::RequirementFailed;
use crate::cli::{Common, Format, OneSheave, Scenario};
use crate::terminal::progress::{Progress, Show};
use ahc::design::drive::DriveUsed;
use ahc::pipeline::{self, Keeping, Simulation, Summary};
use ahc::scenario::drive_step;
use ahc::scenario::load_case::{self, LoadCase};
use ahc::scenario::static_hold;
use ahc::watch;
use ahc_io::manifest::scenario_manifest;
use ahc_io::scenario_files::{summary_document, write_results};
use ahc_io::series_file::{self, SeriesFile};
use ahc_io::{RunDir, lists, load};
use anyhow::Result;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The library's scenario of a `--scenario` value.
fn scenario_of(s: Scenario) -> pipeline::Scenario {
    match s {
        Scenario::StaticHold => pipeline::Scenario::StaticHold,
        Scenario::DriveStep => pipeline::Scenario::DriveStep,
        Scenario::Heave => pipeline::Scenario::Heave,
        Scenario::Landing => pipeline::Scenario::Landing,
        Scenario::Sea => pipeline::Scenario::Sea,
        Scenario::Splash => pipeline::Scenario::Splash,
        Scenario::Station => pipeline::Scenario::Station,
    }
}

/// Most samples a run keeps for its figures: a longer run's are drawn from every k-th sample,
/// so its memory stays bounded whatever its length (docs/outputs.md §4.1). The default LC3
/// record (1,260 s at 10 ms) is kept whole.
const FIGURE_SAMPLES: usize = 150_000;

/// What `simulate` runs and how it writes the time series.
pub struct What {
    pub scenario: Scenario,
    pub duration: Option<f64>,
    pub command: Option<f64>,
    pub format: Format,
}

pub fn run(common: &Common, sheaves: &OneSheave, what: What, out: Option<&Path>) -> Result<()> {
    let (duration, command) = (what.duration, what.command);
    let sources = common.sources();
    let params = load::config(&sources)?;
    let sheaves = lists::single_sheave(sheaves.sheaves.as_deref(), &params)?;
    let catalog = load::catalog(&sources)?;
    let scenario = scenario_of(what.scenario);
    let name = scenario.name();
    let out = out.map_or_else(|| PathBuf::from("out").join(name), Path::to_path_buf);
    let dir = RunDir::prepare(&out)?;
    let format = match what.format {
        Format::Csv => series_file::Format::Csv,
        Format::Parquet => series_file::Format::Parquet,
    };
    let mut series = SeriesFile::create(dir.path(), format)?;
    let simulation = Simulation {
        scenario,
        sheaves,
        duration_s: duration,
        command,
    };
    let keeping = Keeping::AtMost(FIGURE_SAMPLES);
    let total = pipeline::simulated_seconds(&params, scenario, duration);
    let show = Show::AfterASecond.unless(common.quiet);
    let progress = Arc::new(Progress::start(
        show,
        &format!("simulate {name}"),
        total.ceil() as u64,
        "s simulated",
    ));
    let run = watch::simulated(progress.clone(), total, || {
        pipeline::simulate_into(&params, &catalog, &simulation, &mut series, keeping)
    });
    progress.finish();
    let run = match run {
        Ok(run) => run,
        Err(e) => {
            return Err(match series.take_failure() {
                Some(failure) => failure.into(),
                None => flag_names(e, duration, command),
            });
        }
    };
    if let Some(drive) = &run.drive {
        eprintln!("{}", drive_line(drive));
    }
    series.finish()?;
    write_results(dir.path(), &run)?;
    if !common.json {
        match &run.summary {
            Summary::StaticHold(s) => print_static_hold(s),
            Summary::DriveStep(s) => print_drive_step(s),
            Summary::LoadCase(s) => print_load_case(s, &run),
        }
    }
    let target = dir.target().to_path_buf();
    dir.commit(scenario_manifest(
        &format!("simulate --scenario {name}"),
        &sources,
        &params,
        &run,
    ))?;
    if common.json {
        crate::failure::print_json(&summary_document(&run)?)?;
    }
    eprintln!(
        "wrote {}/ ({}, summary.json, plots/, manifest.json)",
        target.display(),
        format.file_name()
    );
    let failed = run.summary.failures();
    if failed.is_empty() {
        Ok(())
    } else {
        Err(RequirementFailed(failed.join("; ")).into())
    }
}

/// The drive a run simulated, in one line for stderr: its components, what it was sized for,
/// and, when that was this run's own `[heave]`, that another heave sizes another drive.
pub(super) fn drive_line(d: &DriveUsed) -> String {
    let Some(f) = &d.sized_for else {
        return format!(
            "drive: rig.drive = \"config\", the config's keys: {}",
            d.components()
        );
    };
    let mut line = format!(
        "drive: sized from the catalogue: {}; for {} ({:.3} m/s heave + {} m/s lowering)",
        d.components(),
        f.heave,
        f.heave_speed_m_s,
        f.lowering_speed_m_s
    );
    if f.this_runs_heave {
        line.push_str(
            ", this run's heave, not the default 1 m at 0.1 Hz: another [heave] sizes another \
             drive (and derives its gains), rig.drive = \"config\" keeps one",
        );
        match &f.default_heave_drive {
            Some(other) => line.push_str(&format!("; the default heave's drive: {other}")),
            None => line.push_str("; here the default heave's drive is the same"),
        }
    }
    line
}

/// The library names the run's `duration` and `command`; on the command line they are flags.
pub(super) fn flag_names(
    e: ahc::Error,
    duration: Option<f64>,
    command: Option<f64>,
) -> anyhow::Error {
    match e {
        ahc::Error::InvalidParameter {
            key,
            value,
            allowed,
        } if (key == "duration" && duration.is_some())
            || (key == "command" && command.is_some()) =>
        {
            ahc_io::Error::bad_value(&format!("--{key}"), value, allowed).into()
        }
        e => e.into(),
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
    let steps: Vec<String> = s
        .profile
        .0
        .iter()
        .map(|(t, u)| format!("{:+.0} % from {t} s", 100.0 * u))
        .collect();
    println!(
        "{} — {} sheaves, {:.1} s, open loop in still water; valve command {}",
        s.scenario,
        s.sheaves,
        s.duration_s,
        steps.join(", ")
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

/// The lift line's tensions, slack and snap events and motions (docs/model.md §13.3).
fn print_line(l: &ahc::scenario::lift::LineMetrics) {
    println!(
        "  line tension hook / payload {:.1} .. {:.1} / {:.1} .. {:.1} kN (static {:.1} / {:.1}), payload ≥ {:.0} % of static",
        l.top_tension_n.min / 1e3,
        l.top_tension_n.max / 1e3,
        l.payload_tension_n.min / 1e3,
        l.payload_tension_n.max / 1e3,
        l.static_top_tension_n / 1e3,
        l.static_payload_tension_n / 1e3,
        100.0 * l.min_payload_tension_ratio
    );
    println!(
        "  slack / snap events       {} / {} (largest snap {:.1} kN)",
        l.slack_events,
        l.snap_events,
        l.max_snap_tension_n / 1e3
    );
    println!(
        "  significant motion (4σ)   hook {:.1} mm, payload {:.1} mm: payload/hook {:.2}",
        l.hook_significant_m * 1e3,
        l.payload_significant_m * 1e3,
        l.payload_over_hook
    );
}

fn print_load_case(s: &load_case::Summary, run: &pipeline::ScenarioRun) {
    let name = match (run.scenario, s.scenario) {
        (pipeline::Scenario::Station, _) => format!(
            "station (LC3 at {} m)",
            ahc_io::display::tick(run.params.lift.station_depth_m)
        ),
        (_, LoadCase::Heave) => "heave (LC1)".into(),
        (_, LoadCase::Landing) => "landing (LC2)".into(),
        (_, LoadCase::Sea) => "sea (LC3)".into(),
        (_, LoadCase::Splash) => "splash (LC4)".into(),
    };
    let w = &s.window;
    println!(
        "{name} — {} sheaves, {:.0} s, {}",
        s.sheaves, s.duration_s, s.controller
    );
    let line = &run.params.line;
    if line.length_m > 0.0 {
        println!(
            "  lift line                 {:.1} m, {} feedback",
            line.length_m,
            run.params.controller.feedback.name()
        );
    }
    let g = &s.gains;
    println!(
        "  gains: K_θ {:.3} 1/s, K_ω {:.3}, T_i {:.4} s",
        g.position_gain_1_s, g.speed_loop_gain, g.speed_integral_time_s
    );
    // LC3 is judged on its whole record (the sea lines below); the last-periods window of LC1
    // and LC2 says nothing about an irregular sea.
    match &w.window_start_s {
        _ if s.sea.is_some() => {}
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
    if s.sea.is_none() {
        println!(
            "  compensation efficiency   {}",
            measured(&w.compensation_efficiency, 100.0, 2, " %")
        );
    }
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
    if let Some(m) = &s.sea {
        println!(
            "  sea state                 η_rms {} over the record from {:.0} s; crane-tip Hs {:.2} m (4σ)",
            measured(&m.rms_efficiency, 100.0, 2, " %"),
            m.record_start_s,
            m.heave_significant_m
        );
        println!(
            "  residual                  max {:.1} mm, significant (4σ) {:.1} mm; lead tension range {:.1} kN",
            m.max_residual_m * 1e3,
            m.significant_residual_m * 1e3,
            m.lead_tension_range_n / 1e3
        );
        println!(
            "  valve saturated           {:.2} s, cavitating {:.2} s; HPU mean {} / peak {}, {} per hour",
            m.saturation_time_s,
            m.cavitation_time_s,
            measured(&m.hpu_mean_power_w, 1e-3, 1, " kW"),
            measured(&m.hpu_peak_power_w, 1e-3, 1, " kW"),
            measured(&m.energy_per_hour_j, 1.0 / 3.6e6, 1, " kWh")
        );
    }
    if let Some(l) = &s.line {
        print_line(l);
    }
    if let Some(e) = &s.energy {
        println!(
            "  energy                    HPU mean {:.1} / peak {:.1} kW; {:.1} kW heats the oil, {:+.1} K/h against the cooler",
            e.hpu_mean_power_w / 1e3,
            e.hpu_peak_power_w / 1e3,
            e.oil_heat_w / 1e3,
            e.oil_temperature_rise_k_per_h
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
