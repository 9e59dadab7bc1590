//! The three families sized, simulated and costed over their life (docs/model.md §15.6).

use ahc::design::catalog::Catalog;
use ahc::design::cost::life_cycle;
use ahc::design::families::optimize_families;
use ahc::params::{CompensatorKind, ControlMode, Params};

/// Source: docs/model.md §15.6. On 7 sheaves the passive family is cheaper to build and to
/// run but fails LC1's 95 % (the gas spring leaves an eighth of the heave at best), so the
/// active family wins; every candidate's life-cycle cost is its components plus its LC1 HPU
/// power's discounted energy, and the verdicts say why each lost.
#[test]
fn the_cheapest_family_that_passes_wins() {
    let p = Params::default();
    let kinds = [CompensatorKind::Active, CompensatorKind::Passive];
    let o = optimize_families(
        &p,
        &Catalog::embedded(),
        &[7],
        &kinds,
        ControlMode::Continuous,
        &|| {},
    );
    assert_eq!(o.candidates.len(), 2);
    let (active, passive) = (&o.candidates[0], &o.candidates[1]);
    assert_eq!((active.family, passive.family), (kinds[0], kinds[1]));
    for c in &o.candidates {
        let l = c.life_cycle.unwrap();
        let power = c.candidate.lc1.as_ref().unwrap().hpu_mean_power_w.unwrap();
        let cost = c.candidate.cost.as_ref().unwrap().total;
        assert_eq!(l, life_cycle(&p.cost, cost, power));
    }
    let (la, lp) = (active.life_cycle.unwrap(), passive.life_cycle.unwrap());
    eprintln!("active {la:?}\npassive {lp:?}");
    assert!(lp.components < la.components && lp.energy < la.energy);
    assert!(active.candidate.feasible && !passive.candidate.feasible);
    assert_eq!(o.best, Some(0));
    assert!(
        passive
            .candidate
            .verdict
            .contains("lc1.compensation_efficiency"),
        "{}",
        passive.candidate.verdict
    );
}
