//! The register map as data (`--print-register-map --json`) and as a text table.

use crate::codec::Encoding;
use crate::map::{MAP, Table};
use serde::Serialize;

/// One printed entry.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub name: &'static str,
    pub table: Table,
    pub address: u16,
    /// Registers (bits for coils and discrete inputs) the value takes.
    pub width: u16,
    #[serde(rename = "type")]
    pub encoding: Encoding,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub word_order: Option<&'static str>,
    /// Engineering value per raw value: 1 (floats carry SI values, integers count).
    pub scale: f64,
    pub unit: &'static str,
    pub direction: &'static str,
    pub description: &'static str,
}

/// The map as printed rows, in table and address order.
pub fn rows() -> Vec<Row> {
    MAP.iter()
        .map(|e| Row {
            name: e.name,
            table: e.table,
            address: e.address,
            width: e.encoding.width(),
            encoding: e.encoding,
            word_order: e.encoding.word_order(),
            scale: 1.0,
            unit: e.unit,
            direction: e.table.direction(),
            description: e.description,
        })
        .collect()
}

/// The map as an aligned text table, one block per data table.
pub fn text() -> String {
    let mut out = String::from(
        "Modbus TCP register map (0-based addresses; float32/uint32 take two registers, high word first; \
         unit id 0, 1 or 255)\n",
    );
    for table in [
        Table::HoldingRegister,
        Table::Coil,
        Table::InputRegister,
        Table::DiscreteInput,
    ] {
        out.push_str(&format!("\n{table:?} ({})\n", table.direction()));
        for r in rows().iter().filter(|r| r.table == table) {
            let ty = serde_json::to_value(r.encoding)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default();
            out.push_str(&format!(
                "  {:>3}  {:<7}  {:<24} {:<9} {}\n",
                r.address, ty, r.name, r.unit, r.description
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn text_names_every_entry() {
        let t = super::text();
        for e in crate::map::MAP {
            assert!(t.contains(e.name), "{}", e.name);
        }
    }
}
