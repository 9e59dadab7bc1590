//! `ahc merge DIR...`: the shards of one sweep (`--shard K/N`) joined into the directory one
//! machine would have written — the same document, byte for byte apart from its wall time —
//! with a manifest that names the shards it came from.

mod inputs;
mod operability;
mod optimize;

use crate::output::{RunDir, write_json};
use crate::{BadInput, RequirementFailed};
use anyhow::Result;
use inputs::ShardDir;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

pub fn run(dirs: &[PathBuf], out: &Path, json: bool) -> Result<()> {
    refuse_out_among(dirs, out)?;
    let dir = RunDir::prepare(out)?;
    let mut shards = dirs
        .iter()
        .map(|d| inputs::read(d))
        .collect::<Result<Vec<_>>>()?;
    shards.sort_by_key(|s| s.shard.index);
    inputs::check_one_split(&shards)?;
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
        other => return Err(BadInput::message(format!("cannot merge `{other}`")).into()),
    };
    let file = inputs::document_file(&command).unwrap_or_default();
    dir.commit(merged_manifest(&shards))?;
    if json {
        crate::failure::print_json(&document)?;
    } else {
        println!(
            "merged {} shards of `{command}`; wrote {}",
            shards.len(),
            out.join(file).display()
        );
    }
    if passed {
        Ok(())
    } else {
        Err(RequirementFailed("no candidate passes every requirement".into()).into())
    }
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
        return Err(BadInput::value(
            "--out",
            out.display(),
            "a directory that is not one of the shards being merged",
        )
        .into());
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
