//! `ahc size`: the hydraulic sizing chain of paper §4.1 for each configuration.

use crate::RequirementFailed;
use crate::cli::{Common, SheaveList};
use crate::terminal::Table;
use ahc::design::sizing::{HydraulicSizing, SizingOutcome};
use ahc::params::Params;
use ahc_io::display::grouped;
use ahc_io::{lists, load};
use anyhow::Result;
use serde_json::json;

pub fn run(common: &Common, sheaves: &SheaveList) -> Result<()> {
    let params = load::config(&common.sources())?;
    let catalog = load::catalog(&common.sources())?;
    let sheaves = lists::sheave_list(sheaves.sheaves.as_deref())?;
    let results = ahc::pipeline::sizings(&params, &catalog, &sheaves);
    if common.json {
        let configs: Vec<_> = results
            .iter()
            .map(|(n, r)| SizingOutcome::of(*n, r))
            .collect();
        crate::failure::print_json(&json!({ "configurations": configs }))?;
    } else {
        print!("{}", render(&results, &params));
    }
    // A command that finds nothing to do has failed (docs/outputs.md §3: exit 1).
    let not_sized: Vec<String> = results
        .iter()
        .filter_map(|(n, r)| r.as_ref().err().map(|e| format!("{n} sheaves: {e}")))
        .collect();
    if not_sized.is_empty() {
        Ok(())
    } else {
        Err(RequirementFailed(format!(
            "not sizable from the catalogue: {}",
            not_sized.join("; ")
        ))
        .into())
    }
}

fn render(results: &[(u32, Result<HydraulicSizing, ahc::Error>)], params: &Params) -> String {
    let mut t = Table::default();
    let sized: Vec<&HydraulicSizing> = results
        .iter()
        .filter_map(|(_, r)| r.as_ref().ok())
        .collect();
    let col =
        |f: &dyn Fn(&HydraulicSizing) -> String| sized.iter().map(|s| f(s)).collect::<Vec<_>>();
    t.row("sheaves", col(&|s| s.sheaves.to_string()));
    t.row(
        "duty: heave + lowering [m/s]",
        col(&|s| {
            format!(
                "{:.3}+{:.2}",
                s.duty.heave_speed_m_s, s.duty.lowering_speed_m_s
            )
        }),
    );
    t.row(
        "drum speed [rpm]",
        col(&|s| format!("{:.0}", s.duty.drum_speed_rpm)),
    );
    t.row(
        "  heave only (paper eq 35)",
        col(&|s| format!("{:.0}", s.duty.drum_speed_heave_rpm)),
    );
    t.row(
        "drum torque static [N m]",
        col(&|s| grouped(s.drum_torque_static_nm)),
    );
    t.row(
        "  with acceleration [N m]",
        col(&|s| grouped(s.drum_torque_nm)),
    );
    t.row("gearbox", col(&|s| s.gearbox.name.clone()));
    t.row("  ratio i_g", col(&|s| format!("{}", s.gearbox.ratio)));
    t.row(
        "  f_h required/rated [k rpm h]",
        col(&|s| {
            format!(
                "{:.0}/{:.0}",
                s.gearbox.duration_factor_required_rpm_h / 1e3,
                s.gearbox.duration_factor_rpm_h / 1e3
            )
        }),
    );
    t.row(
        "motor D_min [cm³] (eq 40)",
        col(&|s| format!("{:.0}", s.motor.displacement_min_cm3)),
    );
    t.row(
        "  motors × chosen [cm³]",
        col(&|s| format!("{} × {:.0}", s.motor.count, s.motor.displacement_cm3)),
    );
    t.row(
        "  speed / max [rpm]",
        col(&|s| format!("{:.0}/{:.0}", s.motor.speed_rpm, s.motor.max_speed_rpm)),
    );
    t.row(
        "  working Δp [bar]",
        col(&|s| format!("{:.0}", s.motor.working_pressure_bar)),
    );
    t.row(
        "flow required [l/min] (eq 41)",
        col(&|s| format!("{:.0}", s.valves.required_flow_l_min)),
    );
    t.row(
        "  heave only [l/min]",
        col(&|s| format!("{:.0}", s.valves.required_flow_heave_l_min)),
    );
    t.row(
        "servo valves",
        col(&|s| format!("{} × {:.0}", s.valves.count, s.valves.nominal_flow_l_min)),
    );
    t.row(
        "HPUs [bar, l/min]",
        col(&|s| {
            format!(
                "{} × {:.0}/{:.0}",
                s.hpu.count,
                s.hpu.pressure_bar,
                s.hpu.flow_l_min / f64::from(s.hpu.count)
            )
        }),
    );
    t.row(
        "  required pressure [bar]",
        col(&|s| format!("{:.0}", s.hpu.required_pressure_bar)),
    );
    if sized.iter().any(|s| s.hpu.accumulator.is_some()) {
        t.row(
            "  accumulators [l] (deficit)",
            col(&|s| {
                s.hpu.accumulator.as_ref().map_or("–".into(), |a| {
                    format!(
                        "{} × {:.0} ({:.2})",
                        a.count,
                        a.volume_l / f64::from(a.count),
                        a.deficit_l
                    )
                })
            }),
        );
    }
    t.row(
        "installed power [kW]",
        col(&|s| format!("{:.0}", s.installed_power_kw)),
    );
    t.row(
        "hydraulic cost",
        col(&|s| format!("{:.2}", s.hydraulic_cost)),
    );
    let mut out = String::from(
        "Hydraulic sizing (paper §4.1, eqs 34–41), cheapest catalogue combination per configuration\n",
    );
    if !sized.is_empty() {
        out.push_str(&t.render());
    }
    for (n, r) in results {
        if let Err(e) = r {
            out.push_str(&format!(
                "{n} sheaves: not sizable from the catalogue: {e}\n"
            ));
        }
    }
    let z = &params.sizing;
    if z.design_hs_m > 0.0 {
        // The duty comes from the sea state, so the paper's comparison does not apply.
        out.push_str(&format!(
            "Heave duty from the design sea state Hs {} m, Tp {} s: the expected largest crane-tip \
             speed and acceleration in {:.1} h (docs/seas.md §8). Set sizing.design_hs_m = 0 to \
             size for the [heave] sinusoid.\n",
            z.design_hs_m,
            z.design_tp_s,
            z.design_duration_s / 3600.0
        ));
    } else {
        out.push_str(
            "Paper Table 2 (3 sheaves, heave-only duty, static torque 12,880 N m): i_g 23.2, 250 cm³, 2 × 200 l/min, 2 × 260 bar.\n\
             Set sizing.include_lowering = false and sizing.include_acceleration = false to size like the paper.\n",
        );
    }
    out
}
