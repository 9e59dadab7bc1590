//! The register map: one table from which the server decodes and encodes every value, and
//! `ahc serve --print-register-map` prints (docs/interfaces.md, "HIL"). Addresses are 0-based
//! protocol addresses; each table's entries are contiguous from 0.

use crate::codec::Encoding;
use crate::snapshot::Snapshot;
use serde::Serialize;

/// The four Modbus data tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Table {
    /// Read/write bits: commands to the plant.
    Coil,
    /// Read-only bits: plant state.
    DiscreteInput,
    /// Read-only registers: sensor signals and server figures.
    InputRegister,
    /// Read/write registers: the controller's outputs to the plant.
    HoldingRegister,
}

impl Table {
    /// Who writes the table.
    pub const fn direction(self) -> &'static str {
        match self {
            Table::Coil | Table::HoldingRegister => "to plant (read/write)",
            Table::DiscreteInput | Table::InputRegister => "from plant (read only)",
        }
    }
}

/// What the plant reads from a holding register.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Setpoint {
    ValveCommand,
    PayloadReference,
    HeavePosition,
    HeaveVelocity,
    HeaveAcceleration,
}

/// What a coil does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    Enable,
    Reset,
}

/// Where an entry's value comes from or goes to.
#[derive(Clone, Copy)]
pub enum Binding {
    Read(fn(&Snapshot) -> f64),
    Setpoint(Setpoint),
    Command(Command),
}

/// One register-map entry.
#[derive(Clone, Copy)]
pub struct Entry {
    pub name: &'static str,
    pub table: Table,
    pub address: u16,
    pub encoding: Encoding,
    pub unit: &'static str,
    pub description: &'static str,
    pub binding: Binding,
}

impl Entry {
    /// Addresses one past the entry.
    pub const fn end(&self) -> u16 {
        self.address + self.encoding.width()
    }
}

const fn e(
    table: Table,
    address: u16,
    name: &'static str,
    encoding: Encoding,
    unit: &'static str,
    description: &'static str,
    binding: Binding,
) -> Entry {
    Entry {
        name,
        table,
        address,
        encoding,
        unit,
        description,
        binding,
    }
}

use Binding::{Command as C, Read as R, Setpoint as S};
use Encoding::{Bit, Float32 as F32, Uint16 as U16, Uint32 as U32};
use Table::{Coil, DiscreteInput as Di, HoldingRegister as Hr, InputRegister as Ir};

/// Every entry, by table and address.
#[rustfmt::skip]
pub const MAP: &[Entry] = &[
    e(Hr, 0, "valve_command", F32, "-", "servo valve command u, clamped to -1..1 (needs the enable coil; every write feeds the watchdog)", S(Setpoint::ValveCommand)),
    e(Hr, 2, "payload_reference_m", F32, "m", "the payload position the outside controller holds, relative to the start (recorded; the summary's η needs it constant)", S(Setpoint::PayloadReference)),
    e(Hr, 4, "heave_m", F32, "m", "rig heave position, positive up (only with --external-heave)", S(Setpoint::HeavePosition)),
    e(Hr, 6, "heave_velocity_m_s", F32, "m/s", "rig heave velocity (only with --external-heave)", S(Setpoint::HeaveVelocity)),
    e(Hr, 8, "heave_accel_m_s2", F32, "m/s²", "rig heave acceleration (only with --external-heave)", S(Setpoint::HeaveAcceleration)),
    e(Coil, 0, "enable", Bit, "-", "1: the valve follows valve_command and the watchdog is armed; 0: valve command 0", C(Command::Enable)),
    e(Coil, 1, "reset", Bit, "-", "write 1 to clear a latched watchdog fault (reads back 0)", C(Command::Reset)),
    e(Di, 0, "watchdog_tripped", Bit, "-", "no valve command within hil.watchdog_ms while enabled: valve at 0 until reset", R(|s| f64::from(u8::from(s.flags.watchdog_tripped)))),
    e(Di, 1, "cavitating", Bit, "-", "a motor chamber is in the cavitation zone", R(|s| f64::from(u8::from(s.flags.cavitating)))),
    e(Di, 2, "saturated", Bit, "-", "the valve spool is at an end stop (|stroke| >= 0.999)", R(|s| f64::from(u8::from(s.flags.saturated)))),
    e(Di, 3, "slack_wire", Bit, "-", "a wire section is below 10 % of its static tension", R(|s| f64::from(u8::from(s.flags.slack_wire)))),
    e(Ir, 0, "time_s", F32, "s", "simulated time", R(|s| s.sample.t)),
    e(Ir, 2, "step_count", U32, "-", "plant steps taken", R(|s| s.steps as f64)),
    e(Ir, 4, "payload_m", F32, "m", "payload position, positive up, from the start", R(|s| s.sample.payload)),
    e(Ir, 6, "payload_velocity_m_s", F32, "m/s", "payload velocity", R(|s| s.sample.payload_velocity)),
    e(Ir, 8, "motor_angle_rad", F32, "rad", "motor encoder angle", R(|s| s.readings.motor_angle)),
    e(Ir, 10, "motor_speed_rad_s", F32, "rad/s", "motor encoder speed", R(|s| s.readings.motor_speed)),
    e(Ir, 12, "mru_heave_m", F32, "m", "MRU heave position", R(|s| s.readings.heave)),
    e(Ir, 14, "mru_heave_velocity_m_s", F32, "m/s", "MRU heave velocity", R(|s| s.readings.heave_velocity)),
    e(Ir, 16, "pressure_a_pa", F32, "Pa", "motor chamber A pressure", R(|s| s.readings.pressure_a)),
    e(Ir, 18, "pressure_b_pa", F32, "Pa", "motor chamber B pressure", R(|s| s.readings.pressure_b)),
    e(Ir, 20, "supply_pressure_pa", F32, "Pa", "HPU supply line pressure", R(|s| s.hyd(|h| h.supply_pressure))),
    e(Ir, 22, "drum_torque_nm", F32, "N m", "wire torque on the drum", R(|s| s.sample.drum_torque)),
    e(Ir, 24, "lead_line_tension_n", F32, "N", "lead line tension at the drum", R(|s| s.sample.wire_tension.first().copied().unwrap_or(0.0))),
    e(Ir, 26, "min_wire_tension_n", F32, "N", "smallest upper-end tension over the wire sections", R(|s| s.tension_range().0)),
    e(Ir, 28, "max_wire_tension_n", F32, "N", "largest upper-end tension over the wire sections", R(|s| s.tension_range().1)),
    e(Ir, 30, "seabed_force_n", F32, "N", "seabed contact force", R(|s| s.sample.seabed_force)),
    e(Ir, 32, "valve_command_applied", F32, "-", "the valve command the plant applies (0 when disabled or tripped)", R(|s| s.applied_command)),
    e(Ir, 34, "valve_stroke", F32, "-", "valve spool stroke, -1..1", R(|s| s.hyd(|h| h.valve_stroke))),
    e(Ir, 36, "lateness_last_us", F32, "µs", "how late the last step started against its deadline", R(|s| s.lateness.last_us)),
    e(Ir, 38, "lateness_p50_us", F32, "µs", "median step lateness so far", R(|s| s.lateness.p50_us)),
    e(Ir, 40, "lateness_p99_us", F32, "µs", "99th percentile step lateness so far", R(|s| s.lateness.p99_us)),
    e(Ir, 42, "lateness_max_us", F32, "µs", "largest step lateness so far", R(|s| s.lateness.max_us)),
    e(Ir, 44, "overruns", U32, "-", "steps that started more than one step late", R(|s| s.lateness.overruns as f64)),
    e(Ir, 46, "watchdog_trips", U32, "-", "watchdog trips so far", R(|s| s.watchdog_trips as f64)),
    e(Ir, 48, "fault_flags", U16, "bits", "bit 0 watchdog_tripped, 1 cavitating, 2 saturated, 3 slack_wire, 4 enabled", R(|s| f64::from(s.flags.bits()))),
    e(Ir, 49, "step_s", F32, "s", "plant step (simulated time per step)", R(|s| s.step_s)),
    e(Ir, 51, "watchdog_ms", F32, "ms", "watchdog timeout (hil.watchdog_ms)", R(|s| s.watchdog_ms)),
    e(Ir, 53, "ratio_rad_m", F32, "rad/m", "cascade constant G = i_g n_f / r_drum: motor angle per metre of payload", R(|s| s.model.ratio_rad_m)),
    e(Ir, 55, "displacement_m3_rad", F32, "m³/rad", "motor displacement D (all motors)", R(|s| s.model.displacement_m3_rad)),
    e(Ir, 57, "valve_gain", F32, "m³/s/√Pa", "n_sv K_v of the servo valves", R(|s| s.model.valve_gain)),
    e(Ir, 59, "tank_pressure_pa", F32, "Pa", "tank pressure p_T", R(|s| s.model.tank_pressure_pa)),
    e(Ir, 61, "leakage_speed_rad_s_pa", F32, "rad/s/Pa", "C_i / D: motor speed per pascal of load pressure through internal leakage", R(|s| s.model.leakage_speed_rad_s_pa)),
    e(Ir, 63, "position_gain_1_s", F32, "1/s", "the config's cascade outer gain K_θ", R(|s| s.gains.position_gain_1_s)),
    e(Ir, 65, "speed_loop_gain", F32, "-", "the config's inner PI gain K_ω", R(|s| s.gains.speed_loop_gain)),
    e(Ir, 67, "speed_integral_time_s", F32, "s", "the config's inner PI integral time T_i", R(|s| s.gains.speed_integral_time_s)),
    e(Ir, 69, "anti_windup_time_s", F32, "s", "the config's anti-windup time constant T_t", R(|s| s.gains.anti_windup_time_s)),
    e(Ir, 71, "supply_set_pressure_pa", F32, "Pa", "HPU set pressure p_s of the feed-forward", R(|s| s.model.supply_pressure_pa)),
];

/// The entries of `table`, in address order.
pub fn entries(table: Table) -> impl Iterator<Item = &'static Entry> {
    MAP.iter().filter(move |e| e.table == table)
}

/// Registers (or bits) `table` spans.
pub fn size(table: Table) -> u16 {
    entries(table).map(|e| e.end()).max().unwrap_or(0)
}

/// The entry named `name`.
pub fn by_name(name: &str) -> Option<&'static Entry> {
    MAP.iter().find(|e| e.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_table_is_contiguous_and_names_are_unique() {
        for t in [
            Table::Coil,
            Table::DiscreteInput,
            Table::InputRegister,
            Table::HoldingRegister,
        ] {
            let mut next = 0;
            for e in entries(t) {
                assert_eq!(e.address, next, "{} of {t:?}", e.name);
                next = e.end();
            }
        }
        for (i, a) in MAP.iter().enumerate() {
            assert!(MAP[..i].iter().all(|b| b.name != a.name), "{}", a.name);
        }
    }

    #[test]
    fn bindings_match_tables() {
        for e in MAP {
            let ok = matches!(
                (e.table, e.binding),
                (
                    Table::InputRegister | Table::DiscreteInput,
                    Binding::Read(_)
                ) | (Table::HoldingRegister, Binding::Setpoint(_))
                    | (Table::Coil, Binding::Command(_))
            );
            assert!(ok, "{}", e.name);
            assert_eq!(
                e.table == Table::Coil || e.table == Table::DiscreteInput,
                e.encoding == Encoding::Bit,
                "{}",
                e.name
            );
        }
    }
}
