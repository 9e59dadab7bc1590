//! Sizing the passive compensator from the catalogue (docs/model.md §15.2): the cheapest
//! cylinder whose bore carries the crown's load within its rating over the stroke, and the
//! cheapest set of gas bottles holding the gas volume the spring period asks for.

use super::catalog::{Catalog, CylinderEntry, VesselEntry};
use crate::mechanics::Rig;
use crate::params::{CompensatorKind, Params};
use crate::{Error, Result};
use serde::Serialize;

/// The catalogue compensator of one design (SI but pressures in bar and volumes in litres, as
/// the catalogue lists them).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompensatorSizing {
    pub cylinder: String,
    pub cylinders: u32,
    pub bore_mm: f64,
    /// Smallest bore that keeps the full-stroke gas pressure within the rating [mm].
    pub required_bore_mm: f64,
    pub stroke_m: f64,
    /// What the crown carries at rest [N].
    pub load_n: f64,
    pub precharge_bar: f64,
    pub mid_stroke_pressure_bar: f64,
    pub full_stroke_pressure_bar: f64,
    /// Gas of all cylinders at full extension [l].
    pub gas_volume_l: f64,
    pub bottle: String,
    pub bottles: u32,
    pub natural_period_s: f64,
    /// Cylinders and bottles, in the paper's cost units.
    pub cost: f64,
}

/// A cylinder's cost at `stroke`.
pub fn cylinder_cost(c: &CylinderEntry, stroke: f64) -> f64 {
    c.cost + c.cost_per_m_stroke * stroke
}

/// The catalogue compensator of `p` for `sheaves`, `None` for the active family. Errors when no
/// cylinder carries the load within its rating (naming the payload and the catalogue's largest
/// bore) or no bottle is rated for the pressure.
pub fn size_compensator(
    p: &Params,
    catalog: &Catalog,
    sheaves: u32,
) -> Result<Option<CompensatorSizing>> {
    if p.compensator.kind == CompensatorKind::Active {
        return Ok(None);
    }
    let mut continuous = p.clone();
    continuous.compensator.bore_m = 0.0;
    let rig = Rig::new(&continuous, sheaves)?;
    let ideal = rig.compensator.as_ref().expect("a passive family has one");
    let c = &p.compensator;
    let required_bore = (4.0 * ideal.area / std::f64::consts::PI).sqrt();
    let fits = |e: &&CylinderEntry| {
        e.bore_mm * 1e-3 >= required_bore
            && e.rated_pressure_bar >= c.pressure_rating_bar
            && e.max_stroke_m >= c.stroke_m
    };
    let Some(cylinder) = catalog
        .cylinder
        .iter()
        .filter(fits)
        .min_by(|a, b| cylinder_cost(a, c.stroke_m).total_cmp(&cylinder_cost(b, c.stroke_m)))
    else {
        let largest = catalog
            .cylinder
            .iter()
            .max_by(|a, b| a.bore_mm.total_cmp(&b.bore_mm))
            .expect("the catalogue has cylinders (validated)");
        return Err(Error::invalid(
            "payload.mass_kg",
            p.payload.mass_kg,
            format!(
                "a load the catalogue's largest cylinder carries: the crown needs {n} × {req:.0} mm \
                 at compensator.pressure_rating_bar = {rating} bar over a {stroke} m stroke, the \
                 largest is {name} ({bore} mm, {rated} bar, {max} m); use more compensator.cylinders \
                 or a catalogue with larger bores",
                n = c.cylinders,
                req = required_bore * 1e3,
                rating = c.pressure_rating_bar,
                stroke = c.stroke_m,
                name = largest.name,
                bore = largest.bore_mm,
                rated = largest.rated_pressure_bar,
                max = largest.max_stroke_m,
            ),
        ));
    };
    let mut chosen = p.clone();
    chosen.compensator.bore_m = cylinder.bore_mm * 1e-3;
    let rig = Rig::new(&chosen, sheaves)?;
    let comp = rig.compensator.as_ref().expect("a passive family has one");
    let gas_l = comp.gas_volume * comp.cylinders * 1e3;
    let bottles = |b: &VesselEntry| (gas_l / b.volume_l).ceil().max(1.0);
    let Some(bottle) = catalog
        .gas_bottle
        .iter()
        .filter(|b| b.rated_pressure_bar >= c.pressure_rating_bar)
        .min_by(|a, b| (bottles(a) * a.cost).total_cmp(&(bottles(b) * b.cost)))
    else {
        return Err(Error::invalid(
            "compensator.pressure_rating_bar",
            c.pressure_rating_bar,
            "at most the catalogue's highest gas-bottle rating",
        ));
    };
    let n_bottles = bottles(bottle);
    let duty = rig.crown_duty(comp.mass);
    Ok(Some(CompensatorSizing {
        cylinder: cylinder.name.clone(),
        cylinders: c.cylinders,
        bore_mm: cylinder.bore_mm,
        required_bore_mm: required_bore * 1e3,
        stroke_m: c.stroke_m,
        load_n: duty.load,
        precharge_bar: comp.precharge / 1e5,
        mid_stroke_pressure_bar: comp.gas_pressure(comp.rest_stroke()) / 1e5,
        full_stroke_pressure_bar: comp.gas_pressure(comp.stroke) / 1e5,
        gas_volume_l: gas_l,
        bottle: bottle.name.clone(),
        bottles: n_bottles as u32,
        natural_period_s: comp.natural_period(duty.moving_mass),
        cost: f64::from(c.cylinders) * cylinder_cost(cylinder, c.stroke_m)
            + n_bottles * bottle.cost,
    }))
}

impl CompensatorSizing {
    /// `p` with this compensator's bore put in.
    pub fn apply(&self, p: &Params) -> Params {
        let mut q = p.clone();
        q.compensator.bore_m = self.bore_mm * 1e-3;
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn passive() -> Params {
        let mut p = Params::default();
        p.compensator.kind = CompensatorKind::Passive;
        p
    }

    /// Source: docs/model.md §15.2. The chosen bore is the catalogue's next above the
    /// required one; with it the full-stroke pressure stays within the rating, the mid-stroke
    /// gas carries the load, and the period is the stated one.
    #[test]
    fn the_catalogue_compensator_carries_the_load_within_its_rating() {
        let p = passive();
        let cat = Catalog::embedded();
        for n in [3, 7, 13] {
            let s = size_compensator(&p, &cat, n).unwrap().unwrap();
            assert!(s.bore_mm >= s.required_bore_mm);
            let next_smaller = cat
                .cylinder
                .iter()
                .filter(|c| c.bore_mm < s.bore_mm)
                .map(|c| c.bore_mm)
                .fold(0.0, f64::max);
            assert!(next_smaller < s.required_bore_mm, "n = {n}: {s:?}");
            assert!(s.full_stroke_pressure_bar <= p.compensator.pressure_rating_bar);
            let area = 0.25 * std::f64::consts::PI * (s.bore_mm * 1e-3).powi(2);
            let carried = f64::from(s.cylinders)
                * area
                * (s.mid_stroke_pressure_bar * 1e5 - crate::mechanics::compensator::AMBIENT_PA);
            assert!((carried - s.load_n).abs() < 1e-9 * s.load_n);
            assert!((s.natural_period_s - p.compensator.spring_period_s).abs() < 1e-9);
            let bottle = cat.gas_bottle.iter().find(|b| b.name == s.bottle).unwrap();
            let held = f64::from(s.bottles) * bottle.volume_l;
            assert!(held >= s.gas_volume_l && held - bottle.volume_l < s.gas_volume_l);
            eprintln!("n = {n}: {s:?}");
        }
        assert!(
            size_compensator(&Params::default(), &cat, 7)
                .unwrap()
                .is_none()
        );
    }

    /// Bad input: a payload the largest catalogue cylinder cannot carry is refused, naming
    /// the payload, its value and what the catalogue offers.
    #[test]
    fn a_payload_too_heavy_for_the_catalogue_is_refused() {
        let mut p = passive();
        p.payload.mass_kg = 900_000.0;
        p.wire.min_breaking_load_n = 1e8;
        let e = size_compensator(&p, &Catalog::embedded(), 13)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("payload.mass_kg") && e.contains("900000") && e.contains("CYL-320"),
            "{e}"
        );
    }
}
