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

/// Source: docs/model.md §15.3. The semi-active crown is locked while load case 2 lowers: from
/// the lowering's start the lock valve closes in 0.5 s and the stroke stops within its 0.05 s
/// time constant, so the drum alone lowers and lands the payload, and the 7-sheave design
/// passes every LC2 requirement as the active one does, landing at the same creep speed
/// within 1 cm/s. Unlocked, the crown's gas springs stroke as the lowering changes the load and
/// again when the seabed takes it, and the drum that follows them fails LC2.
#[test]
fn the_semi_active_crown_is_locked_for_the_landing() {
    use ahc::scenario::load_case::{self, LoadCase};
    let sized = |kind, lock| {
        let mut p = Params::default();
        p.compensator.kind = kind;
        p.compensator.lock_for_landing = lock;
        p.controller.mode = ControlMode::Continuous;
        ahc::pipeline::drive(&p, &Catalog::embedded(), 7).unwrap().0
    };
    let landing = |p: &Params| load_case::run(p, 7, LoadCase::Landing, None).unwrap();
    let (_, active) = landing(&sized(CompensatorKind::Active, true));
    let semi = sized(CompensatorKind::SemiActive, true);
    let (rec, locked) = landing(&semi);
    let failed = |s: &load_case::Summary| s.requirements.failures();
    assert!(failed(&active).is_empty(), "{:?}", failed(&active));
    assert!(failed(&locked).is_empty(), "{:?}", failed(&locked));
    let start = semi.lowering.start_s;
    let late = (rec.samples.iter())
        .filter(|s| s.t > start + 0.5 + 10.0 * 0.05)
        .map(|s| s.compensator.unwrap().stroke_speed.abs())
        .fold(0.0, f64::max);
    assert!(late < 1e-4, "the locked stroke moves at {late} m/s");
    let speed = |s: &load_case::Summary| {
        s.landing
            .as_ref()
            .unwrap()
            .landing_speed_m_s
            .clone()
            .unwrap()
    };
    assert!((speed(&locked) - speed(&active)).abs() < 0.01);
    let (_, unlocked) = landing(&sized(CompensatorKind::SemiActive, false));
    assert!(!failed(&unlocked).is_empty());
}

/// Source: docs/model.md §15.5. A semi-active drum sized for and compensating a share γ of
/// the rig's heave leaves the rest to the gas springs, but below the seals' breakaway (about
/// 0.4 m of residual at the defaults) they do not stroke: the payload moves with the crown
/// by what the drum leaves out, so LC1's η follows the share (within 2 points at γ = 0.6 and
/// 0.8), while the drive sized for the share needs less flow than the full one.
#[test]
fn a_semi_active_drum_with_a_share_leaves_the_crown_to_its_seals() {
    use ahc::scenario::load_case::{self, LoadCase};
    let catalog = Catalog::embedded();
    let sized = |share: f64| {
        let mut p = Params::default();
        p.compensator.kind = CompensatorKind::SemiActive;
        p.compensator.drum_share = share;
        p.controller.mode = ControlMode::Continuous;
        ahc::pipeline::drive(&p, &catalog, 7).unwrap()
    };
    let (_, full) = sized(1.0);
    let full_flow = full.unwrap().valves.required_flow_l_min;
    for share in [0.6, 0.8] {
        let (p, sizing) = sized(share);
        let flow = sizing.unwrap().valves.required_flow_l_min;
        assert!(
            flow < full_flow,
            "{share}: {flow} l/min against {full_flow}"
        );
        let (_, s) = load_case::run(&p, 7, LoadCase::Heave, None).unwrap();
        let eta = s.window.compensation_efficiency.clone().unwrap();
        eprintln!("drum share {share}: η {eta:.4}, {flow:.0} l/min against {full_flow:.0}");
        assert!((eta - share).abs() < 0.02, "{share}: η {eta}");
    }
}

/// Source: the undamped two-mass response of docs/model.md §15.5. Without seals and orifice, a
/// semi-active drum that compensates a share γ = 0.6 of the rig's heave under a crown of mass
/// `M_cr` riding the gas springs leaves the payload `((1 − γ) + r² γ M_cr/M)/(r² − 1)` of the
/// heave, `r = T_s/T_w`: the crown's inertia, shaken by the drum's share, costs more than the
/// springs save. After 1,000 s (the start's slow swing has died down to a few millimetres) LC1's
/// η is within 1 point of that (84.9 % against 85.0 %), and below the passive spring's
/// `1 − 1/(r² − 1)`.
#[test]
fn a_drum_with_a_share_shakes_the_crown_on_its_springs() {
    use ahc::plant::Plant;
    use ahc::scenario::load_case::{self, LoadCase};
    let mut p = Params::default();
    p.compensator.kind = CompensatorKind::SemiActive;
    p.compensator.drum_share = 0.6;
    p.compensator.seal_friction_share = 0.0;
    p.compensator.orifice_drop_bar = 0.0;
    p.controller.mode = ControlMode::Continuous;
    p.load_cases.heave_duration_s = 1000.0;
    let (p, _) = ahc::pipeline::drive(&p, &Catalog::embedded(), 7).unwrap();
    let plant = Plant::hydraulic(&p, 7).unwrap();
    let crown = plant.rig.compensator.as_ref().unwrap().mass;
    let moving = plant.rig.crown_duty(crown).moving_mass;
    let r2 = (p.compensator.spring_period_s * p.heave.frequency_hz).powi(2);
    let g = p.compensator.drum_share;
    let theory = 1.0 - ((1.0 - g) + r2 * g * crown / moving) / (r2 - 1.0);
    let s = load_case::summary(&p, 7, LoadCase::Heave, None).unwrap();
    let eta = s.window.compensation_efficiency.clone().unwrap();
    eprintln!("η {eta:.4} against the two-mass {theory:.4} (M_cr {crown:.0} of {moving:.0} kg)");
    assert!((eta - theory).abs() < 0.01, "{eta} against {theory}");
    assert!(eta < 1.0 - 1.0 / (r2 - 1.0));
}
