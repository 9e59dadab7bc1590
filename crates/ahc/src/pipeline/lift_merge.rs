//! The shards of one subsea lift (`ahc lift --shard K/N`, docs/interfaces.md) joined into the
//! whole: shard K/N holds the phases `i` with `i mod N = K − 1` in index order, so the whole's
//! phases are theirs interleaved back; drive, period curve and sea band every shard computes
//! alike (docs/model.md §13.3).

use super::{LiftRun, lift_phase_count};
use crate::design::shard::{Shard, check_complete};
use crate::{Error, Result};

/// The shards of one lift joined into the run one machine would have made.
pub fn merge_lifts(parts: Vec<LiftRun>) -> Result<LiftRun> {
    let shards = parts
        .iter()
        .map(|p| {
            p.shard
                .ok_or_else(|| Error::invalid("shards", "a whole lift", "shards of one lift"))
        })
        .collect::<Result<Vec<Shard>>>()?;
    check_complete(&shards)?;
    let first = &parts[0];
    let total = lift_phase_count(&first.depths_m);
    let key = |r: &LiftRun| {
        (
            r.sheaves,
            r.depths_m.clone(),
            r.sizing.clone(),
            r.period_curve.clone(),
            r.wave_band_s,
            r.peak_period_s,
        )
    };
    let mut slots = vec![None; total];
    for p in &parts {
        let shard = p.shard.expect("checked above");
        let indices = Shard::indices(Some(shard), total);
        if key(p) != key(first) || indices.len() != p.phases.len() {
            return Err(Error::invalid(
                "shards",
                format!("shard {}/{}", shard.index, shard.count),
                "shards of one lift: the same design, sea, depths and drive, each with its \
                 share of the phases",
            ));
        }
        for (i, phase) in indices.into_iter().zip(&p.phases) {
            slots[i] = Some(phase.clone());
        }
    }
    let mut whole = first.clone();
    whole.phases = slots
        .into_iter()
        .map(|p| p.expect("a complete split fills every phase"))
        .collect();
    whole.shard = None;
    Ok(whole)
}
