//! How a value sits in 16-bit Modbus registers: IEEE 754 float32 and uint32 in two registers,
//! high word first (big-endian word order, "ABCD"); uint16 and bits in one.

use serde::Serialize;

/// The type of one register-map entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Encoding {
    /// IEEE 754 single precision, two registers, high word first.
    Float32,
    /// Unsigned 32-bit integer, two registers, high word first.
    Uint32,
    /// Unsigned 16-bit integer (a bit field for the fault flags).
    Uint16,
    /// One coil or discrete input.
    Bit,
}

impl Encoding {
    /// Registers (or bits) the value takes.
    pub const fn width(self) -> u16 {
        match self {
            Encoding::Float32 | Encoding::Uint32 => 2,
            Encoding::Uint16 | Encoding::Bit => 1,
        }
    }

    /// Word order of a multi-register value, for the printed map.
    pub const fn word_order(self) -> Option<&'static str> {
        match self {
            Encoding::Float32 | Encoding::Uint32 => Some("high word first (big-endian, ABCD)"),
            Encoding::Uint16 | Encoding::Bit => None,
        }
    }

    /// `v` as registers (integers rounded and clamped to their range; a bit is `v != 0`).
    pub fn encode(self, v: f64, out: &mut [u16]) {
        match self {
            Encoding::Float32 => split((v as f32).to_bits(), out),
            Encoding::Uint32 => split(v.round().clamp(0.0, u32::MAX as f64) as u32, out),
            Encoding::Uint16 => out[0] = v.round().clamp(0.0, u16::MAX as f64) as u16,
            Encoding::Bit => out[0] = u16::from(v != 0.0),
        }
    }

    /// The value of `words` (as many as [`Encoding::width`]).
    pub fn decode(self, words: &[u16]) -> f64 {
        match self {
            Encoding::Float32 => f64::from(f32::from_bits(join(words))),
            Encoding::Uint32 => f64::from(join(words)),
            Encoding::Uint16 | Encoding::Bit => f64::from(words[0]),
        }
    }
}

fn split(bits: u32, out: &mut [u16]) {
    out[0] = (bits >> 16) as u16;
    out[1] = bits as u16;
}

fn join(words: &[u16]) -> u32 {
    (u32::from(words[0]) << 16) | u32::from(words[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float32_is_high_word_first() {
        let mut w = [0u16; 2];
        Encoding::Float32.encode(1.0, &mut w);
        assert_eq!(w, [0x3F80, 0x0000]);
        Encoding::Float32.encode(-0.25, &mut w);
        assert_eq!(Encoding::Float32.decode(&w), -0.25);
    }

    #[test]
    fn integers_round_and_clamp() {
        let mut w = [0u16; 2];
        Encoding::Uint32.encode(70_000.4, &mut w);
        assert_eq!(w, [1, 4_464]);
        assert_eq!(Encoding::Uint32.decode(&w), 70_000.0);
        Encoding::Uint32.encode(-5.0, &mut w);
        assert_eq!(w, [0, 0]);
        Encoding::Uint16.encode(1e9, &mut w);
        assert_eq!(w[0], u16::MAX);
    }
}
