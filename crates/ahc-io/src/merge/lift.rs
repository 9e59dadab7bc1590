//! Merging `lift --shard` directories: their documents read back into the library's
//! `LiftRun`, joined by `pipeline::merge_lifts` (phases in index order), and written with the
//! files a single run writes (document, CSV, figures, page).

use super::shards::{ShardDir, read_back, wall_time};
use crate::lift::write_lift;
use crate::{Result, timed_document};
use ahc::pipeline::{LiftRun, merge_lifts};
use serde_json::Value;
use std::path::Path;

/// Write the single run's files into `dir`; returns its document (`wall_time_s` the sum of the
/// shards').
pub fn merge(shards: &[ShardDir], dir: &Path) -> Result<Value> {
    let whole = merge_lifts(read_back::<LiftRun>(shards, "lift.json")?)?;
    let wall = wall_time(shards);
    write_lift(dir, &whole, Some(wall))?;
    timed_document(&whole, Some(wall))
}
