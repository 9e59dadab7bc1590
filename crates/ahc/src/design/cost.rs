//! Dimensionless cost model (paper §6.2, Table 4; docs/model.md §8.3) with explicit component counts:
//! mechanical = travelling block + n sheaves + wire (length × cost per metre) + drum; hydraulic =
//! gearbox + motors + servo valves + HPUs (+ their accumulators, and the passive and semi-active
//! families' compensator). Unit costs come from the catalogues (their files say
//! how each was scaled from the paper's Table 1/2 values).

use super::catalog::Catalog;
use super::sizing::HydraulicSizing;
use crate::mechanics::Reeving;
use crate::params::Params;
use serde::Serialize;

/// One line of the bill of materials.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Item {
    pub component: String,
    pub name: String,
    pub count: f64,
    pub unit_cost: f64,
    pub cost: f64,
}

/// Cost of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cost {
    pub mechanical: f64,
    pub hydraulic: f64,
    pub total: f64,
    pub items: Vec<Item>,
}

/// The bill's components of the passive compensator (docs/model.md §15.2): counted in
/// `hydraulic`, shown apart where the families are compared.
pub const COMPENSATOR_COMPONENTS: [&str; 2] = ["compensator cylinder", "gas bottle"];

impl Cost {
    /// The passive compensator's share of `hydraulic`: its cylinders and gas bottles (0 for the
    /// active family).
    pub fn compensator(&self) -> f64 {
        (self.items.iter())
            .filter(|i| COMPENSATOR_COMPONENTS.contains(&i.component.as_str()))
            .map(|i| i.cost)
            .sum()
    }
}

/// Entry of `list` whose `key` is nearest to `target`.
fn nearest<T>(list: &[T], target: f64, key: impl Fn(&T) -> f64) -> Option<&T> {
    list.iter()
        .min_by(|a, b| (key(a) - target).abs().total_cmp(&(key(b) - target).abs()))
}

/// Bill of materials of the design `p` with `sheaves` sheaves and the sized drive `drive`.
pub fn cost(p: &Params, catalog: &Catalog, sheaves: u32, drive: &HydraulicSizing) -> Cost {
    let r = Reeving::new(sheaves as usize);
    let mut items = Vec::new();
    let add = |items: &mut Vec<Item>, component: &str, name: &str, count: f64, unit_cost: f64| {
        items.push(Item {
            component: component.into(),
            name: name.into(),
            count,
            unit_cost,
            cost: count * unit_cost,
        });
    };
    if let Some(b) = catalog
        .block
        .iter()
        .find(|b| b.sheaves as usize == r.travelling_sheaves())
        .or(catalog.block.last())
    {
        add(&mut items, "travelling block", &b.name, 1.0, b.cost);
    }
    if let Some(s) = nearest(&catalog.sheave, p.sheave.outer_diameter_m * 1e3, |s| {
        s.diameter_mm
    }) {
        add(&mut items, "sheave", &s.name, f64::from(sheaves), s.cost);
    }
    if let Some(w) = nearest(&catalog.rope, p.wire.diameter_m * 1e3, |w| w.diameter_mm) {
        let length = 2.0 * p.wire.lead_length_m + r.falls() as f64 * p.wire.fall_length_m;
        add(&mut items, "wire rope [m]", &w.name, length, w.cost_per_m);
    }
    if let Some(d) = nearest(&catalog.drum, p.drum.diameter_m * 1e3, |d| d.diameter_mm) {
        add(&mut items, "active drum", &d.name, 1.0, d.cost);
    }
    let mechanical: f64 = items.iter().map(|i| i.cost).sum();
    // The sizing prices each bank as count × unit; the bill shows both.
    let banks = [
        ("gearbox", &drive.gearbox.name, 1, drive.gearbox.cost),
        (
            "hydraulic motor",
            &drive.motor.name,
            drive.motor.count,
            drive.motor.cost,
        ),
        (
            "servo valve",
            &drive.valves.name,
            drive.valves.count,
            drive.valves.cost,
        ),
        ("HPU", &drive.hpu.name, drive.hpu.count, drive.hpu.cost),
    ];
    for (component, name, count, bank_cost) in banks {
        let count = f64::from(count);
        add(&mut items, component, name, count, bank_cost / count);
    }
    if let Some(a) = &drive.hpu.accumulator {
        let count = f64::from(a.count);
        add(&mut items, "accumulator", &a.name, count, a.cost / count);
    }
    // The passive compensator's parts (docs/model.md §15.2); none for the active family.
    if let Ok(Some(c)) = super::compensator::size_compensator(p, catalog, sheaves) {
        let bottles = f64::from(c.bottles);
        let cylinders = f64::from(c.cylinders);
        let bottle_cost = catalog
            .gas_bottle
            .iter()
            .find(|b| b.name == c.bottle)
            .map_or(0.0, |b| b.cost);
        let cylinder_cost = (c.cost - bottles * bottle_cost) / cylinders;
        let [cylinder, bottle] = COMPENSATOR_COMPONENTS;
        add(&mut items, cylinder, &c.cylinder, cylinders, cylinder_cost);
        add(&mut items, bottle, &c.bottle, bottles, bottle_cost);
    }
    let total: f64 = items.iter().map(|i| i.cost).sum();
    Cost {
        mechanical,
        hydraulic: total - mechanical,
        total,
        items,
    }
}

/// Components and the HPU's energy over the service life (docs/model.md §15.6), in the cost
/// model's units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LifeCycle {
    pub components: f64,
    /// The energy of one year at the mean HPU power.
    pub energy_per_year: f64,
    /// Its present value over the service life.
    pub energy: f64,
    pub total: f64,
}

/// The present value of one unit a year for `years` years at `rate`,
/// `(1 − (1 + r)^−Y) / r` (`Y` at `r = 0`); a part year counts pro rata.
pub fn annuity_factor(years: f64, rate: f64) -> f64 {
    if rate == 0.0 {
        years
    } else {
        (1.0 - (1.0 + rate).powf(-years)) / rate
    }
}

/// Life-cycle cost of a design whose components cost `components` and whose HPU draws
/// `mean_power_w` on average while it works (docs/model.md §15.6).
pub fn life_cycle(
    c: &crate::params::LifeCycleCost,
    components: f64,
    mean_power_w: f64,
) -> LifeCycle {
    let energy_per_year = mean_power_w / 1e3 * c.operating_hours_per_year * c.energy_price_per_kwh;
    let energy = energy_per_year * annuity_factor(c.years, c.discount_rate);
    LifeCycle {
        components,
        energy_per_year,
        energy,
        total: components + energy,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::sizing::size;

    /// Counts are explicit: two valves cost two valves; the hydraulic cost equals the sizing's.
    #[test]
    fn counts_multiply_unit_costs() {
        let (p, c) = (Params::default(), Catalog::embedded());
        let s = size(&p, &c, 5).unwrap();
        let bill = cost(&p, &c, 5, &s);
        for i in &bill.items {
            assert!((i.cost - i.count * i.unit_cost).abs() < 1e-12);
        }
        assert!((bill.hydraulic - s.hydraulic_cost).abs() < 1e-9);
        let sheaves = bill.items.iter().find(|i| i.component == "sheave").unwrap();
        assert_eq!((sheaves.count, sheaves.unit_cost), (5.0, 0.47));
        assert!((bill.total - bill.mechanical - bill.hydraulic).abs() < 1e-12);
    }

    /// Source: docs/model.md §15.2. The passive family's bill adds its catalogue cylinders and
    /// bottles, at the sizing's cost; the active family's has none.
    #[test]
    fn the_passive_bill_has_the_compensators_parts() {
        let c = Catalog::embedded();
        let mut p = Params::default();
        let s = size(&p, &c, 7).unwrap();
        let active = cost(&p, &c, 7, &s);
        p.compensator.kind = crate::params::CompensatorKind::Passive;
        let passive = cost(&p, &c, 7, &s);
        let sizing = crate::design::compensator::size_compensator(&p, &c, 7)
            .unwrap()
            .unwrap();
        assert!((passive.total - active.total - sizing.cost).abs() < 1e-12);
        assert!(!active.items.iter().any(|i| i.component == "gas bottle"));
        let bottles = passive
            .items
            .iter()
            .find(|i| i.component == "gas bottle")
            .unwrap();
        assert_eq!(bottles.count, f64::from(sizing.bottles));
    }

    /// Source: the annuity of a level payment (any finance text). Against the sum of the
    /// discounted years, 1e-12; at r = 0 the plain sum; the life-cycle energy is kW × h × price
    /// × factor.
    #[test]
    fn life_cycle_energy_is_the_discounted_sum_of_the_years() {
        let summed: f64 = (1..=20).map(|t| 1.08_f64.powi(-t)).sum();
        assert!((annuity_factor(20.0, 0.08) - summed).abs() < 1e-12);
        assert_eq!(annuity_factor(20.0, 0.0), 20.0);
        let c = crate::params::LifeCycleCost::default();
        let l = life_cycle(&c, 30.0, 100e3);
        let per_year = 100.0 * c.operating_hours_per_year * c.energy_price_per_kwh;
        assert!((l.energy_per_year - per_year).abs() < 1e-12);
        assert!((l.energy - per_year * summed).abs() < 1e-9);
        assert_eq!(l.total, 30.0 + l.energy);
    }
}
