//! `timeseries.csv` (DESIGN.md "Outputs"): one row per output sample, SI units in the header.

use ahc::plant::{HydraulicSample, Sample};
use anyhow::Result;

type Column<'a> = (String, Box<dyn Fn(&Sample) -> f64 + 'a>);

fn hydraulic(name: &str, f: fn(&HydraulicSample) -> f64) -> Column<'static> {
    (
        name.to_string(),
        Box::new(move |s: &Sample| s.hydraulic.as_ref().map_or(0.0, f)),
    )
}

/// CSV text of `samples`; `payload_ref` gives the reference position at each time.
pub fn timeseries_csv<'a>(
    samples: &[Sample],
    payload_ref: impl Fn(f64) -> f64 + 'a,
) -> Result<Vec<u8>> {
    let sections = samples.first().map_or(0, |s| s.wire_force.len());
    let mut columns: Vec<Column<'a>> = vec![
        ("t_s".into(), Box::new(|s: &Sample| s.t)),
        ("heave_m".into(), Box::new(|s: &Sample| s.heave)),
        ("payload_m".into(), Box::new(|s: &Sample| s.payload)),
        (
            "payload_ref_m".into(),
            Box::new(move |s: &Sample| payload_ref(s.t)),
        ),
        (
            "payload_velocity_m_s".into(),
            Box::new(|s: &Sample| s.payload_velocity),
        ),
    ];
    for j in 0..sections {
        columns.push((
            format!("wire_force_{j}_n"),
            Box::new(move |s: &Sample| s.wire_force[j]),
        ));
    }
    columns.push((
        "drum_torque_nm".into(),
        Box::new(|s: &Sample| s.drum_torque),
    ));
    columns.push((
        "seabed_force_n".into(),
        Box::new(|s: &Sample| s.seabed_force),
    ));
    columns.push(("slip_margin".into(), Box::new(|s: &Sample| s.slip_margin)));
    if samples.first().is_some_and(|s| s.hydraulic.is_some()) {
        columns.extend([
            hydraulic("motor_speed_rad_s", |h| h.motor_speed),
            hydraulic("motor_torque_nm", |h| h.motor_torque),
            hydraulic("pressure_a_pa", |h| h.pressure_a),
            hydraulic("pressure_b_pa", |h| h.pressure_b),
            hydraulic("supply_pressure_pa", |h| h.supply_pressure),
            hydraulic("valve_command", |h| h.valve_command),
            hydraulic("valve_stroke", |h| h.valve_stroke),
            hydraulic("flow_a_m3_s", |h| h.flow_a),
            hydraulic("flow_b_m3_s", |h| h.flow_b),
            hydraulic("hpu_flow_m3_s", |h| h.hpu_flow),
            hydraulic("hpu_power_w", |h| h.hpu_power),
            hydraulic("relief_flow_m3_s", |h| h.relief_flow),
            hydraulic("cavitating", |h| f64::from(u8::from(h.cavitating))),
        ]);
    }
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(columns.iter().map(|(name, _)| name))?;
    for s in samples {
        w.write_record(columns.iter().map(|(_, f)| f(s).to_string()))?;
    }
    w.into_inner().map_err(|e| anyhow::anyhow!("csv: {e}"))
}
