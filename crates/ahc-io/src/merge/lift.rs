//! Merging `lift --shard` directories: their documents read back into the library's
//! `LiftRun`, joined by `pipeline::merge_lifts` (phases in index order), and written with the
//! files a single run writes (document, CSV, figures, page).

use super::shards::ShardDir;
use crate::lift::{document, write_lift};
use crate::{Error, Result};
use ahc::pipeline::{LiftRun, merge_lifts};
use serde_json::Value;
use std::path::Path;

/// Write the single run's files into `dir`; returns its document (`wall_time_s` the sum of the
/// shards').
pub fn merge(shards: &[ShardDir], dir: &Path) -> Result<Value> {
    let parts = shards
        .iter()
        .map(|s| {
            serde_json::from_value::<LiftRun>(s.document.clone()).map_err(|e| {
                Error::Internal(format!(
                    "{}: lift.json does not read back ({e})",
                    s.dir.display()
                ))
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let whole = merge_lifts(parts)?;
    let wall: f64 = shards
        .iter()
        .filter_map(|s| s.document["wall_time_s"].as_f64())
        .sum();
    write_lift(dir, &whole, Some(wall))?;
    document(&whole, Some(wall))
}
