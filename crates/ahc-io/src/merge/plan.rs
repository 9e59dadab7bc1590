//! Merging `plan --shard` directories: their documents read back into the library's
//! `PlanRun`, joined by `pipeline::merge_plans` (cells in index order, the scatter share from
//! them), and written with the files a single run writes.

use super::shards::{ShardDir, read_back, wall_time};
use crate::plan::write_plan;
use crate::{Result, timed_document};
use ahc::pipeline::{PlanRun, merge_plans};
use serde_json::Value;
use std::path::Path;

/// Write the single run's files into `dir`; returns its document (`wall_time_s` the sum of the
/// shards').
pub fn merge(shards: &[ShardDir], dir: &Path) -> Result<Value> {
    let whole = merge_plans(read_back::<PlanRun>(shards, "plan.json")?)?;
    let wall = wall_time(shards);
    write_plan(dir, &whole, Some(wall))?;
    timed_document(&whole, Some(wall))
}
