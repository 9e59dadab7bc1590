//! Merging `plan --shard` directories: their documents read back into the library's
//! `PlanRun`, joined by `pipeline::merge_plans` (cells in index order, the scatter share from
//! them), and written with the files a single run writes.

use super::shards::ShardDir;
use crate::plan::{document, write_plan};
use crate::{Error, Result};
use ahc::pipeline::{PlanRun, merge_plans};
use serde_json::Value;
use std::path::Path;

/// Write the single run's files into `dir`; returns its document (`wall_time_s` the sum of the
/// shards').
pub fn merge(shards: &[ShardDir], dir: &Path) -> Result<Value> {
    let parts = shards
        .iter()
        .map(|s| {
            serde_json::from_value::<PlanRun>(s.document.clone()).map_err(|e| {
                Error::Internal(format!(
                    "{}: plan.json does not read back ({e})",
                    s.dir.display()
                ))
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let whole = merge_plans(parts)?;
    let wall: f64 = shards
        .iter()
        .filter_map(|s| s.document["wall_time_s"].as_f64())
        .sum();
    write_plan(dir, &whole, Some(wall))?;
    document(&whole, Some(wall))
}
