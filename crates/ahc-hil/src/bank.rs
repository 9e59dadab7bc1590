//! The register bank the Modbus connections and the plant thread share: holding registers and
//! coils written by clients, input registers and discrete inputs published by the plant. Every
//! request is checked here against the map ([`crate::map`]); a bad one gets the Modbus exception
//! and changes nothing.

use crate::map::{self, Binding, Command, Entry, Setpoint, Table};
use crate::snapshot::Snapshot;
use std::sync::{Mutex, MutexGuard};
use tokio_modbus::ExceptionCode;

/// Largest counts one request may carry (Modbus application protocol 1.1b3, §6).
pub const MAX_READ_REGISTERS: u16 = 125;
pub const MAX_WRITE_REGISTERS: u16 = 123;
pub const MAX_READ_BITS: u16 = 2000;
pub const MAX_WRITE_BITS: u16 = 1968;

/// What the plant takes from the clients at the start of a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    pub valve_command: f64,
    pub payload_reference_m: f64,
    /// `(z, ż, z̈)` written by the clients (used with external heave only).
    pub heave: [f64; 3],
    pub enable: bool,
    /// Writes of the valve command so far (the watchdog watches it change).
    pub command_writes: u64,
    /// Writes of 1 to the reset coil so far.
    pub reset_requests: u64,
}

struct Inner {
    holding: Vec<u16>,
    input: Vec<u16>,
    discrete: Vec<bool>,
    inputs: Inputs,
}

/// The shared bank.
pub struct Bank {
    inner: Mutex<Inner>,
    external_heave: bool,
}

fn check_count(count: u16, max: u16) -> Result<(), ExceptionCode> {
    if (1..=max).contains(&count) {
        Ok(())
    } else {
        Err(ExceptionCode::IllegalDataValue)
    }
}

/// `addr .. addr + count` inside a table of `size`.
fn span(addr: u16, count: u16, size: u16) -> Result<std::ops::Range<usize>, ExceptionCode> {
    let end = usize::from(addr) + usize::from(count);
    if end <= usize::from(size) {
        Ok(usize::from(addr)..end)
    } else {
        Err(ExceptionCode::IllegalDataAddress)
    }
}

impl Bank {
    /// An empty bank; the heave registers accept writes only with `external_heave`.
    pub fn new(external_heave: bool) -> Bank {
        Bank {
            inner: Mutex::new(Inner {
                holding: vec![0; usize::from(map::size(Table::HoldingRegister))],
                input: vec![0; usize::from(map::size(Table::InputRegister))],
                discrete: vec![false; usize::from(map::size(Table::DiscreteInput))],
                inputs: Inputs::default(),
            }),
            external_heave,
        }
    }

    /// The lock; a client thread that panicked while holding it cannot poison the plant.
    fn lock(&self) -> MutexGuard<'_, Inner> {
        self.inner.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Read `count` holding or input registers from `addr`.
    pub fn read_registers(
        &self,
        table: Table,
        addr: u16,
        count: u16,
    ) -> Result<Vec<u16>, ExceptionCode> {
        check_count(count, MAX_READ_REGISTERS)?;
        let range = span(addr, count, map::size(table))?;
        let inner = self.lock();
        match table {
            Table::HoldingRegister => Ok(inner.holding[range].to_vec()),
            Table::InputRegister => Ok(inner.input[range].to_vec()),
            Table::Coil | Table::DiscreteInput => Err(ExceptionCode::IllegalFunction),
        }
    }

    /// Read `count` coils or discrete inputs from `addr`.
    pub fn read_bits(
        &self,
        table: Table,
        addr: u16,
        count: u16,
    ) -> Result<Vec<bool>, ExceptionCode> {
        check_count(count, MAX_READ_BITS)?;
        let range = span(addr, count, map::size(table))?;
        let inner = self.lock();
        match table {
            // The reset coil always reads 0: it acts on the write.
            Table::Coil => Ok([inner.inputs.enable, false][range].to_vec()),
            Table::DiscreteInput => Ok(inner.discrete[range].to_vec()),
            Table::InputRegister | Table::HoldingRegister => Err(ExceptionCode::IllegalFunction),
        }
    }

    /// Write holding registers from `addr`: whole entries only (a float32 is written in one
    /// request), finite values, the heave registers only with external heave.
    pub fn write_registers(&self, addr: u16, words: &[u16]) -> Result<(), ExceptionCode> {
        let count = u16::try_from(words.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
        check_count(count, MAX_WRITE_REGISTERS)?;
        let range = span(addr, count, map::size(Table::HoldingRegister))?;
        let covered: Vec<&Entry> = map::entries(Table::HoldingRegister)
            .filter(|e| usize::from(e.address) < range.end && usize::from(e.end()) > range.start)
            .collect();
        let whole = covered
            .iter()
            .all(|e| usize::from(e.address) >= range.start && usize::from(e.end()) <= range.end);
        if !whole {
            return Err(ExceptionCode::IllegalDataAddress);
        }
        let mut values = Vec::with_capacity(covered.len());
        for e in &covered {
            let Binding::Setpoint(sp) = e.binding else {
                return Err(ExceptionCode::IllegalDataAddress);
            };
            let heave = !matches!(sp, Setpoint::ValveCommand | Setpoint::PayloadReference);
            if heave && !self.external_heave {
                return Err(ExceptionCode::IllegalDataAddress);
            }
            let at = usize::from(e.address) - range.start;
            let v = e
                .encoding
                .decode(&words[at..at + usize::from(e.encoding.width())]);
            if !v.is_finite() {
                return Err(ExceptionCode::IllegalDataValue);
            }
            values.push((sp, v));
        }
        let mut inner = self.lock();
        inner.holding[range].copy_from_slice(words);
        let inputs = &mut inner.inputs;
        for (sp, v) in values {
            match sp {
                Setpoint::ValveCommand => {
                    inputs.valve_command = v;
                    inputs.command_writes += 1;
                }
                Setpoint::PayloadReference => inputs.payload_reference_m = v,
                Setpoint::HeavePosition => inputs.heave[0] = v,
                Setpoint::HeaveVelocity => inputs.heave[1] = v,
                Setpoint::HeaveAcceleration => inputs.heave[2] = v,
            }
        }
        Ok(())
    }

    /// Write coils from `addr`.
    pub fn write_coils(&self, addr: u16, bits: &[bool]) -> Result<(), ExceptionCode> {
        let count = u16::try_from(bits.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
        check_count(count, MAX_WRITE_BITS)?;
        let range = span(addr, count, map::size(Table::Coil))?;
        let mut inner = self.lock();
        for (e, &on) in map::entries(Table::Coil)
            .filter(|e| range.contains(&usize::from(e.address)))
            .zip(bits)
        {
            match e.binding {
                Binding::Command(Command::Enable) => inner.inputs.enable = on,
                Binding::Command(Command::Reset) if on => inner.inputs.reset_requests += 1,
                _ => {}
            }
        }
        Ok(())
    }

    /// The clients' latest inputs.
    pub fn inputs(&self) -> Inputs {
        self.lock().inputs
    }

    /// Publish the plant's step: encode every input register and discrete input.
    pub fn publish(&self, s: &Snapshot) {
        let mut input = vec![0u16; usize::from(map::size(Table::InputRegister))];
        let mut discrete = vec![false; usize::from(map::size(Table::DiscreteInput))];
        for e in map::MAP {
            let Binding::Read(get) = e.binding else {
                continue;
            };
            let (a, b) = (usize::from(e.address), usize::from(e.end()));
            match e.table {
                Table::InputRegister => e.encoding.encode(get(s), &mut input[a..b]),
                Table::DiscreteInput => discrete[a] = get(s) != 0.0,
                Table::Coil | Table::HoldingRegister => {}
            }
        }
        let mut inner = self.lock();
        inner.input = input;
        inner.discrete = discrete;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codec::Encoding;

    fn f32_words(v: f64) -> [u16; 2] {
        let mut w = [0; 2];
        Encoding::Float32.encode(v, &mut w);
        w
    }

    #[test]
    fn a_valve_command_write_counts_and_decodes() {
        let b = Bank::new(false);
        b.write_registers(0, &f32_words(0.25)).unwrap();
        let i = b.inputs();
        assert_eq!((i.valve_command, i.command_writes), (0.25, 1));
        assert_eq!(
            b.read_registers(Table::HoldingRegister, 0, 2).unwrap(),
            f32_words(0.25)
        );
    }

    #[test]
    fn bad_requests_get_exceptions_and_change_nothing() {
        let b = Bank::new(false);
        use ExceptionCode::*;
        // Half a float, past the end, a heave register without external heave, NaN, counts.
        assert_eq!(b.write_registers(1, &[0, 0]), Err(IllegalDataAddress));
        assert_eq!(b.write_registers(0, &[0x3F80]), Err(IllegalDataAddress));
        assert_eq!(b.write_registers(9, &[0, 0]), Err(IllegalDataAddress));
        assert_eq!(
            b.write_registers(4, &f32_words(1.0)),
            Err(IllegalDataAddress)
        );
        assert_eq!(b.write_registers(0, &[0x7FC0, 0]), Err(IllegalDataValue));
        assert_eq!(b.write_registers(0, &[]), Err(IllegalDataValue));
        assert_eq!(
            b.read_registers(Table::InputRegister, 0, 126),
            Err(IllegalDataValue)
        );
        assert_eq!(
            b.read_registers(Table::InputRegister, 0, 0),
            Err(IllegalDataValue)
        );
        assert_eq!(
            b.read_registers(Table::InputRegister, 65_535, 2),
            Err(IllegalDataAddress)
        );
        assert_eq!(b.read_bits(Table::Coil, 1, 2), Err(IllegalDataAddress));
        assert_eq!(b.write_coils(2, &[true]), Err(IllegalDataAddress));
        assert_eq!(b.inputs(), Inputs::default());
    }

    #[test]
    fn heave_registers_with_external_heave() {
        let b = Bank::new(true);
        let mut words = Vec::new();
        for v in [0.5, -0.1, 0.02] {
            words.extend(f32_words(v));
        }
        b.write_registers(4, &words).unwrap();
        let h = b.inputs().heave;
        assert!(
            (h[0] - 0.5).abs() < 1e-7 && (h[1] + 0.1).abs() < 1e-7 && (h[2] - 0.02).abs() < 1e-7
        );
    }

    #[test]
    fn coils_enable_and_reset() {
        let b = Bank::new(false);
        b.write_coils(0, &[true, true]).unwrap();
        b.write_coils(1, &[true]).unwrap();
        b.write_coils(1, &[false]).unwrap();
        let i = b.inputs();
        assert!(i.enable);
        assert_eq!(i.reset_requests, 2);
        assert_eq!(b.read_bits(Table::Coil, 0, 2).unwrap(), vec![true, false]);
    }
}
