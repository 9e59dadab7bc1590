//! The recorded time series as named columns, SI units in the names (docs/outputs.md §4): the
//! one table `timeseries.csv` and the Python module's arrays are made from.

use crate::plant::{ControlSample, HydraulicSample, Sample};

/// A column: its name and how to read it from one sample.
pub type Column = (String, Box<dyn Fn(&Sample) -> f64>);

fn column(name: &str, f: impl Fn(&Sample) -> f64 + 'static) -> Column {
    (name.to_string(), Box::new(f))
}

fn hydraulic(name: &str, f: fn(&HydraulicSample) -> f64) -> Column {
    column(name, move |s| s.hydraulic.as_ref().map_or(0.0, f))
}

fn control(name: &str, f: fn(&ControlSample) -> f64) -> Column {
    column(name, move |s| s.control.as_ref().map_or(0.0, f))
}

/// The columns of `samples`: mechanics always, hydraulics and controller signals when present.
pub fn columns(samples: &[Sample]) -> Vec<Column> {
    let sections = samples.first().map_or(0, |s| s.wire_force.len());
    let mut columns = vec![
        column("t_s", |s| s.t),
        column("heave_m", |s| s.heave),
        column("payload_m", |s| s.payload),
        control("payload_ref_m", |c| c.payload_ref),
        column("payload_velocity_m_s", |s| s.payload_velocity),
    ];
    // SPEC §6a: the tension at a section's upper end is the wire force; the mid-section
    // spring force keeps a name that says what it is.
    for j in 0..sections {
        columns.push(column(&format!("wire_tension_top_{j}_n"), move |s| {
            s.wire_tension[j]
        }));
    }
    for j in 0..sections {
        columns.push(column(&format!("wire_spring_force_{j}_n"), move |s| {
            s.wire_force[j]
        }));
    }
    columns.push(column("drum_torque_nm", |s| s.drum_torque));
    columns.push(column("seabed_force_n", |s| s.seabed_force));
    columns.push(column("slip_margin", |s| s.slip_margin));
    if samples.first().is_some_and(|s| s.hydraulic.is_some()) {
        columns.extend([
            hydraulic("motor_speed_rad_s", |h| h.motor_speed),
            hydraulic("total_motor_torque_nm", |h| h.motor_torque),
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
    if samples.first().is_some_and(|s| s.control.is_some()) {
        columns.extend([
            control("motor_angle_rad", |c| c.motor_angle),
            control("motor_angle_ref_rad", |c| c.motor_angle_ref),
            control("motor_speed_ref_rad_s", |c| c.motor_speed_ref),
        ]);
    }
    columns
}
