//! Merging `operability --shard` directories: their documents read back into the library's
//! `Operability`, joined by `operability::merge` (cells in index order, one percent formula),
//! and written with the files a single run writes (document, CSV, heat map).

use super::shards::{ShardDir, read_back, wall_time};
use crate::operability::write_operability;
use crate::{Result, timed_document};
use ahc::design::operability::{Operability, merge as join};
use serde_json::Value;
use std::path::Path;

/// Write the single run's files into `dir`; returns its document (`wall_time_s` the sum of the
/// shards').
pub fn merge(shards: &[ShardDir], dir: &Path) -> Result<Value> {
    let whole = join(read_back::<Operability>(shards, "operability.json")?)?;
    let wall = wall_time(shards);
    write_operability(dir, &whole, Some(wall))?;
    timed_document(&whole, Some(wall))
}
