//! Component catalogues (`data/catalog/*.toml`, embedded): ratings and dimensionless costs of
//! the parts the sizing chooses from. A user file may replace any list (`[[motor]]`, …).

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearboxEntry {
    pub name: String,
    pub ratio: f64,
    pub nominal_torque_nm: f64,
    pub duration_factor_rpm_h: f64,
    pub max_input_speed_rpm: f64,
    pub efficiency: f64,
    pub input_inertia_kg_m2: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorEntry {
    pub name: String,
    pub displacement_cm3: f64,
    pub max_pressure_bar: f64,
    pub max_speed_rpm: f64,
    pub hydromechanical_efficiency: f64,
    pub volumetric_efficiency: f64,
    pub inertia_kg_m2: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ValveEntry {
    pub name: String,
    pub nominal_flow_l_min: f64,
    pub nominal_pressure_drop_bar: f64,
    pub natural_frequency_hz: f64,
    pub damping_ratio: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HpuEntry {
    pub name: String,
    pub pressure_bar: f64,
    pub flow_l_min: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RopeEntry {
    pub name: String,
    pub diameter_mm: f64,
    pub mass_per_length_kg_m: f64,
    pub metallic_area_mm2: f64,
    pub min_breaking_load_kn: f64,
    pub cost_per_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SheaveEntry {
    pub name: String,
    pub diameter_mm: f64,
    pub bore_mm: f64,
    pub mass_kg: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrumEntry {
    pub name: String,
    pub diameter_mm: f64,
    pub width_mm: f64,
    pub end_disk_diameter_mm: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlockEntry {
    pub name: String,
    pub sheaves: u32,
    pub mass_kg: f64,
    pub cost: f64,
}

/// A compensator cylinder (docs/model.md §15.2): its bore, rating, longest stroke and the cost
/// of one at stroke `S`, `cost + cost_per_m_stroke · S`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CylinderEntry {
    pub name: String,
    pub bore_mm: f64,
    pub rated_pressure_bar: f64,
    pub max_stroke_m: f64,
    pub cost: f64,
    pub cost_per_m_stroke: f64,
}

/// A gas vessel: a bottle of a compensator's gas volume (docs/model.md §15.2) or an HPU's
/// accumulator (docs/model.md §6.1), its volume at pre-charge.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VesselEntry {
    pub name: String,
    pub volume_l: f64,
    pub rated_pressure_bar: f64,
    pub cost: f64,
}

/// Every list the sizing and the cost model choose from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Catalog {
    pub gearbox: Vec<GearboxEntry>,
    pub motor: Vec<MotorEntry>,
    pub valve: Vec<ValveEntry>,
    pub hpu: Vec<HpuEntry>,
    pub rope: Vec<RopeEntry>,
    pub sheave: Vec<SheaveEntry>,
    pub drum: Vec<DrumEntry>,
    pub block: Vec<BlockEntry>,
    pub cylinder: Vec<CylinderEntry>,
    pub gas_bottle: Vec<VesselEntry>,
    pub accumulator: Vec<VesselEntry>,
}

/// A user file: any subset of the lists; the ones it has replace the embedded ones.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Partial {
    gearbox: Option<Vec<GearboxEntry>>,
    motor: Option<Vec<MotorEntry>>,
    valve: Option<Vec<ValveEntry>>,
    hpu: Option<Vec<HpuEntry>>,
    rope: Option<Vec<RopeEntry>>,
    sheave: Option<Vec<SheaveEntry>>,
    drum: Option<Vec<DrumEntry>>,
    block: Option<Vec<BlockEntry>>,
    cylinder: Option<Vec<CylinderEntry>>,
    gas_bottle: Option<Vec<VesselEntry>>,
    accumulator: Option<Vec<VesselEntry>>,
}

const EMBEDDED: [&str; 9] = [
    include_str!("../../../../data/catalog/blocks.toml"),
    include_str!("../../../../data/catalog/gearboxes.toml"),
    include_str!("../../../../data/catalog/motors.toml"),
    include_str!("../../../../data/catalog/valves.toml"),
    include_str!("../../../../data/catalog/hpus.toml"),
    include_str!("../../../../data/catalog/ropes.toml"),
    include_str!("../../../../data/catalog/sheaves.toml"),
    include_str!("../../../../data/catalog/drums.toml"),
    include_str!("../../../../data/catalog/compensators.toml"),
];

/// Parse a catalogue file: TOML syntax first, then the lists' schema, so each error says which.
fn parse(text: &str) -> Result<Partial> {
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| Error::Syntax {
        file: "catalogue".into(),
        message: e.message().to_string() + &crate::params::position(text, e.span()),
    })?;
    Partial::deserialize(table).map_err(|e| Error::Schema {
        file: "catalogue".into(),
        message: e.message().to_string(),
    })
}

impl Catalog {
    /// The embedded catalogue (`data/catalog`).
    pub fn embedded() -> Catalog {
        let mut c = Catalog {
            gearbox: vec![],
            motor: vec![],
            valve: vec![],
            hpu: vec![],
            rope: vec![],
            sheave: vec![],
            drum: vec![],
            block: vec![],
            cylinder: vec![],
            gas_bottle: vec![],
            accumulator: vec![],
        };
        for text in EMBEDDED {
            let part = parse(text).expect("embedded catalogue parses (tested)");
            c.merge(part);
        }
        c
    }

    /// The embedded catalogue with the lists of a user file replacing its own, validated.
    pub fn with_overrides(text: &str) -> Result<Catalog> {
        let mut c = Catalog::embedded();
        c.merge(parse(text)?);
        c.validate()?;
        Ok(c)
    }

    fn merge(&mut self, p: Partial) {
        fn put<T>(dst: &mut Vec<T>, src: Option<Vec<T>>) {
            if let Some(v) = src {
                *dst = v;
            }
        }
        put(&mut self.gearbox, p.gearbox);
        put(&mut self.motor, p.motor);
        put(&mut self.valve, p.valve);
        put(&mut self.hpu, p.hpu);
        put(&mut self.rope, p.rope);
        put(&mut self.sheave, p.sheave);
        put(&mut self.drum, p.drum);
        put(&mut self.block, p.block);
        put(&mut self.cylinder, p.cylinder);
        put(&mut self.gas_bottle, p.gas_bottle);
        put(&mut self.accumulator, p.accumulator);
    }

    /// Names identify entries in reports, manifests and `--space` design points: two entries of
    /// one list with the same name would be ambiguous.
    fn check_unique_names(&self) -> Result<()> {
        fn unique<'a>(list: &str, names: impl Iterator<Item = &'a String>) -> Result<()> {
            let mut seen = std::collections::BTreeSet::new();
            for (i, n) in names.enumerate() {
                if !seen.insert(n) {
                    return Err(Error::invalid(
                        format!("{list}[{i}].name"),
                        format!("\"{n}\""),
                        format!("a name no other {list} entry has"),
                    ));
                }
            }
            Ok(())
        }
        unique("gearbox", self.gearbox.iter().map(|e| &e.name))?;
        unique("motor", self.motor.iter().map(|e| &e.name))?;
        unique("valve", self.valve.iter().map(|e| &e.name))?;
        unique("hpu", self.hpu.iter().map(|e| &e.name))?;
        unique("rope", self.rope.iter().map(|e| &e.name))?;
        unique("sheave", self.sheave.iter().map(|e| &e.name))?;
        unique("drum", self.drum.iter().map(|e| &e.name))?;
        unique("block", self.block.iter().map(|e| &e.name))?;
        unique("cylinder", self.cylinder.iter().map(|e| &e.name))?;
        unique("gas_bottle", self.gas_bottle.iter().map(|e| &e.name))?;
        unique("accumulator", self.accumulator.iter().map(|e| &e.name))
    }

    /// Every rating positive and finite, efficiencies in (0, 1], every list non-empty; errors
    /// name the entry and field, e.g. `motor[2].displacement_cm3`.
    pub fn validate(&self) -> Result<()> {
        fn positive(list: &str, i: usize, field: &str, v: f64) -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(format!("{list}[{i}].{field}"), v, "> 0"))
            }
        }
        fn fraction(list: &str, i: usize, field: &str, v: f64) -> Result<()> {
            if v > 0.0 && v <= 1.0 {
                Ok(())
            } else {
                Err(Error::invalid(
                    format!("{list}[{i}].{field}"),
                    v,
                    "0 < value <= 1",
                ))
            }
        }
        let lists = [
            ("gearbox", self.gearbox.len()),
            ("motor", self.motor.len()),
            ("valve", self.valve.len()),
            ("hpu", self.hpu.len()),
            ("rope", self.rope.len()),
            ("sheave", self.sheave.len()),
            ("drum", self.drum.len()),
            ("block", self.block.len()),
            ("cylinder", self.cylinder.len()),
            ("gas_bottle", self.gas_bottle.len()),
            ("accumulator", self.accumulator.len()),
        ];
        for (name, len) in lists {
            if len == 0 {
                return Err(Error::invalid(name, "[]", "at least one entry"));
            }
        }
        self.check_unique_names()?;
        for (i, g) in self.gearbox.iter().enumerate() {
            for (f, v) in [
                ("ratio", g.ratio),
                ("nominal_torque_nm", g.nominal_torque_nm),
                ("duration_factor_rpm_h", g.duration_factor_rpm_h),
                ("max_input_speed_rpm", g.max_input_speed_rpm),
                ("cost", g.cost),
            ] {
                positive("gearbox", i, f, v)?;
            }
            fraction("gearbox", i, "efficiency", g.efficiency)?;
        }
        for (i, m) in self.motor.iter().enumerate() {
            for (f, v) in [
                ("displacement_cm3", m.displacement_cm3),
                ("max_pressure_bar", m.max_pressure_bar),
                ("max_speed_rpm", m.max_speed_rpm),
                ("inertia_kg_m2", m.inertia_kg_m2),
                ("cost", m.cost),
            ] {
                positive("motor", i, f, v)?;
            }
            fraction(
                "motor",
                i,
                "hydromechanical_efficiency",
                m.hydromechanical_efficiency,
            )?;
            fraction("motor", i, "volumetric_efficiency", m.volumetric_efficiency)?;
        }
        for (i, v) in self.valve.iter().enumerate() {
            for (f, x) in [
                ("nominal_flow_l_min", v.nominal_flow_l_min),
                ("nominal_pressure_drop_bar", v.nominal_pressure_drop_bar),
                ("natural_frequency_hz", v.natural_frequency_hz),
                ("damping_ratio", v.damping_ratio),
                ("cost", v.cost),
            ] {
                positive("valve", i, f, x)?;
            }
        }
        for (i, h) in self.hpu.iter().enumerate() {
            for (f, x) in [
                ("pressure_bar", h.pressure_bar),
                ("flow_l_min", h.flow_l_min),
                ("cost", h.cost),
            ] {
                positive("hpu", i, f, x)?;
            }
        }
        for (i, r) in self.rope.iter().enumerate() {
            for (f, x) in [
                ("diameter_mm", r.diameter_mm),
                ("mass_per_length_kg_m", r.mass_per_length_kg_m),
                ("metallic_area_mm2", r.metallic_area_mm2),
                ("min_breaking_load_kn", r.min_breaking_load_kn),
                ("cost_per_m", r.cost_per_m),
            ] {
                positive("rope", i, f, x)?;
            }
        }
        for (i, s) in self.sheave.iter().enumerate() {
            for (f, x) in [
                ("diameter_mm", s.diameter_mm),
                ("bore_mm", s.bore_mm),
                ("mass_kg", s.mass_kg),
                ("cost", s.cost),
            ] {
                positive("sheave", i, f, x)?;
            }
            if s.bore_mm >= s.diameter_mm {
                return Err(Error::invalid(
                    format!("sheave[{i}].bore_mm"),
                    s.bore_mm,
                    format!("< diameter_mm = {}", s.diameter_mm),
                ));
            }
        }
        for (i, d) in self.drum.iter().enumerate() {
            for (f, x) in [
                ("diameter_mm", d.diameter_mm),
                ("width_mm", d.width_mm),
                ("end_disk_diameter_mm", d.end_disk_diameter_mm),
                ("cost", d.cost),
            ] {
                positive("drum", i, f, x)?;
            }
        }
        for (i, b) in self.block.iter().enumerate() {
            positive("block", i, "cost", b.cost)?;
            positive("block", i, "mass_kg", b.mass_kg)?;
        }
        for (i, c) in self.cylinder.iter().enumerate() {
            for (f, x) in [
                ("bore_mm", c.bore_mm),
                ("rated_pressure_bar", c.rated_pressure_bar),
                ("max_stroke_m", c.max_stroke_m),
                ("cost", c.cost),
            ] {
                positive("cylinder", i, f, x)?;
            }
            if !(c.cost_per_m_stroke.is_finite() && c.cost_per_m_stroke >= 0.0) {
                return Err(Error::invalid(
                    format!("cylinder[{i}].cost_per_m_stroke"),
                    c.cost_per_m_stroke,
                    ">= 0",
                ));
            }
        }
        for (list, vessels) in [
            ("gas_bottle", &self.gas_bottle),
            ("accumulator", &self.accumulator),
        ] {
            for (i, b) in vessels.iter().enumerate() {
                for (f, x) in [
                    ("volume_l", b.volume_l),
                    ("rated_pressure_bar", b.rated_pressure_bar),
                    ("cost", b.cost),
                ] {
                    positive(list, i, f, x)?;
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded files parse, validate, and hold the paper's components at the paper's costs
    /// (Table 1 and 2: gearbox 5.77, motor 2.5, valve 10.0, HPU 12.0, sheave 0.47, drum 1.45).
    #[test]
    fn embedded_catalogue_has_the_papers_components() {
        let c = Catalog::embedded();
        c.validate().unwrap();
        let gb = c
            .gearbox
            .iter()
            .find(|g| g.ratio == 23.2 && g.nominal_torque_nm == 14_000.0)
            .unwrap();
        assert_eq!(gb.cost, 5.77);
        assert_eq!(
            c.motor
                .iter()
                .find(|m| m.displacement_cm3 == 250.0)
                .unwrap()
                .cost,
            2.5
        );
        assert_eq!(
            c.valve
                .iter()
                .find(|v| v.nominal_flow_l_min == 200.0)
                .unwrap()
                .cost,
            10.0
        );
        assert_eq!(
            c.hpu
                .iter()
                .find(|h| h.pressure_bar == 260.0 && h.flow_l_min == 200.0)
                .unwrap()
                .cost,
            12.0
        );
        assert_eq!(
            c.sheave
                .iter()
                .find(|s| s.diameter_mm == 525.0)
                .unwrap()
                .cost,
            0.47
        );
        assert_eq!(
            c.drum.iter().find(|d| d.diameter_mm == 440.0).unwrap().cost,
            1.45
        );
    }

    #[test]
    fn user_lists_replace_and_are_validated() {
        let c = Catalog::with_overrides(
            "[[hpu]]\nname = \"x\"\npressure_bar = 300.0\nflow_l_min = 500.0\ncost = 9.0\n",
        )
        .unwrap();
        assert_eq!(c.hpu.len(), 1);
        assert!(c.motor.len() > 5, "other lists stay");
        let e = Catalog::with_overrides(
            "[[hpu]]\nname = \"x\"\npressure_bar = -3.0\nflow_l_min = 500.0\ncost = 9.0\n",
        )
        .unwrap_err();
        assert!(e.to_string().contains("hpu[0].pressure_bar"), "{e}");
        let e = Catalog::with_overrides("[[motr]]\nname = \"x\"\n").unwrap_err();
        assert!(e.to_string().contains("motr"), "{e}");
    }
}
