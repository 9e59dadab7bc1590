//! The shards of one sweep (`--shard K/N`) joined into the directory one machine would have
//! written — the same document, byte for byte apart from its wall time — with a manifest that
//! names the shards it came from.

mod lift;
mod operability;
mod optimize;
mod plan;
mod shards;

use crate::{Error, Result, RunDir, write_json};
use serde_json::{Value, json};
use shards::ShardDir;
use std::path::{Path, PathBuf};

/// A merged sweep, written: the command the shards ran, the document it wrote (`file`), how many
/// shards it joined, and whether a candidate passes (an operability grid always does: its
/// failing cells are the result).
pub struct Merged {
    pub command: String,
    pub file: &'static str,
    pub shards: usize,
    pub document: Value,
    pub passed: bool,
}

/// Join the shard directories `dirs` (in any order) into `out`, written whole or not at all;
/// refuses shards of different inputs or an incomplete split.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Merged> {
    refuse_out_among(dirs, out)?;
    let dir = RunDir::prepare(out)?;
    let mut shards = dirs
        .iter()
        .map(|d| shards::read(d))
        .collect::<Result<Vec<_>>>()?;
    shards.sort_by_key(|s| s.shard.index);
    shards::check_one_split(&shards)?;
    let command = shards[0].manifest["command"]
        .as_str()
        .unwrap_or_default()
        .to_string();
    let (document, passed) = match command.as_str() {
        "optimize" => {
            let (doc, passed) = optimize::merge(&shards)?;
            write_json(&dir.path().join("optimize.json"), &doc)?;
            (doc, passed)
        }
        "operability" => (operability::merge(&shards, dir.path())?, true),
        // A phase that allows no sea state is a result, as a failing operability cell is.
        "plan" => (plan::merge(&shards, dir.path())?, true),
        // Failing phases are the result of a lift, as they are of a single run.
        "lift" => (lift::merge(&shards, dir.path())?, true),
        other => return Err(Error::bad_message(format!("cannot merge `{other}`"))),
    };
    let file = shards::document_file(&command).unwrap_or_default();
    dir.commit(merged_manifest(&shards))?;
    Ok(Merged {
        command,
        file,
        shards: shards.len(),
        document,
        passed,
    })
}

/// `--out` must not be one of the shards: the merge would replace what it reads.
fn refuse_out_among(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let Ok(target) = out.canonicalize() else {
        return Ok(());
    };
    if dirs
        .iter()
        .any(|d| d.canonicalize().ok().as_ref() == Some(&target))
    {
        return Err(Error::bad_value(
            "--out",
            out.display(),
            "a directory that is not one of the shards being merged",
        ));
    }
    Ok(())
}

/// The first shard's manifest as the single machine's: no `shard`, the catalogue entries of
/// every shard, this command line, and `merged_from` (each shard's directory and command line).
fn merged_manifest(shards: &[ShardDir]) -> Value {
    let mut m = shards[0].manifest.clone();
    let mut used = serde_json::Map::new();
    for s in shards {
        if let Some(u) = s.manifest["catalogue"]["used"].as_object() {
            used.extend(u.clone());
        }
    }
    m["catalogue"]["used"] = used.into();
    m["command_line"] = std::env::args_os()
        .map(|a| a.to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .into();
    m["merged_from"] = shards
        .iter()
        .map(|s| {
            json!({
                "dir": s.dir.display().to_string(),
                "shard": format!("{}/{}", s.shard.index, s.shard.count),
                "command_line": s.manifest["command_line"],
            })
        })
        .collect::<Vec<_>>()
        .into();
    if let Some(map) = m.as_object_mut() {
        map.remove("shard");
        map.remove("outputs");
    }
    m
}
