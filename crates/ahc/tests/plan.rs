//! A plan's seeds stopped early (docs/plan.md §2): a sea state whose verdict the first batch
//! decides runs no more seeds, gives the verdict the whole sweep gives, and its seeds are the
//! whole sweep's first ones, to the bit.

use ahc::design::catalog::Catalog;
use ahc::design::plan::{BATCH_SEEDS, Evaluation, Hooks, PlanPhase, SweepSettings};
use ahc::extremes::{Extremes, Settings};
use ahc::params::Params;
use ahc::pipeline::plan;

/// Seeds of the sweeps at most: two batches.
const SEEDS: u32 = 10;

/// Load case 3 on 7 sheaves at Tp 8 s over 150 s records: the sea states `hs_m`, with
/// [`SEEDS`] at most, stopped early or not.
fn sweep(early_stop: bool, hs_m: &[f64]) -> Vec<Evaluation> {
    let mut p = Params::default();
    p.plan.seeds = SEEDS;
    p.plan.early_stop = early_stop;
    p.load_cases.reference_period_s = 150.0;
    let run = plan(
        &p,
        &Catalog::embedded(),
        7,
        &[PlanPhase::Sea],
        &[8.0],
        Some(hs_m),
        None,
        None,
        None,
        Hooks::progress(&|| {}),
    )
    .unwrap();
    run.plan
        .cells
        .into_iter()
        .flat_map(|c| c.evaluations)
        .collect()
}

/// The rule the sweep stopped by, checked from its seeds' maxima alone: at the Bonferroni level
/// every criterion passes at its interval's upper end, or (failing) the dynamic amplification
/// fails at the lower end.
fn decided_by_the_first_batch(e: &Evaluation, settings: &SweepSettings) -> bool {
    let stopping = Settings {
        quantile: settings.quantile,
        level: 1.0 - (1.0 - settings.confidence) / (u64::from(SEEDS) / BATCH_SEEDS) as f64,
        resamples: settings.resamples as usize,
        seed: settings.first_seed,
    };
    let daf = Extremes::of(&e.extremes.dynamic_amplification.maxima, stopping).unwrap();
    let limit = Params::default().criteria.design_daf;
    match e.pass {
        true => daf.mpm.high <= limit,
        false => daf.mpm.low > limit,
    }
}

#[test]
fn a_sea_state_the_first_batch_decides_runs_no_more_seeds() {
    // 0.5 m passes and 4.5 m fails the design DAF 1.3 by far (docs/plan.md §2: OPLIM 2.6 m there).
    let hs = [0.5, 4.5];
    let early = sweep(true, &hs);
    let whole = sweep(false, &hs);
    let mut p = Params::default();
    p.plan.early_stop = true;
    let settings = SweepSettings::of(&p);
    assert_eq!(settings.batches(), vec![5, 10, 15, 20]);
    assert!((settings.stopping_level() - 0.975).abs() < 1e-12);
    p.plan.seeds = 12;
    assert_eq!(SweepSettings::of(&p).batches(), vec![5, 10, 12]);
    p.plan.seeds = SEEDS;
    let settings = SweepSettings::of(&p);
    for (e, w) in early.iter().zip(&whole) {
        assert_eq!(e.seeds.len(), BATCH_SEEDS as usize, "Hs {}", e.hs_m);
        assert_eq!(w.seeds.len(), SEEDS as usize);
        assert_eq!(e.pass, w.pass, "Hs {}: the same verdict", e.hs_m);
        assert_eq!(
            e.seeds[..],
            w.seeds[..BATCH_SEEDS as usize],
            "the same first seeds"
        );
        assert!(decided_by_the_first_batch(e, &settings), "Hs {}", e.hs_m);
        assert!(e.criteria.statistic.contains("stopped after 5 of 10 seeds"));
    }
    assert!(early[0].pass && !early[1].pass);
    assert_eq!(
        early[1].criteria.failures().len(),
        whole[1].criteria.failures().len(),
        "the same criteria fail"
    );
}
