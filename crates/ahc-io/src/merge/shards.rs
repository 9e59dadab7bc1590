//! The shard directories `ahc merge` reads, and the checks that they are one whole split of one
//! sweep: each directory an intact shard run (its document matches its manifest's hash), every
//! manifest naming the same inputs, every shard of the split there exactly once.

use crate::{Error, Result, sha256};
use ahc::design::shard::{Shard, check_complete};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// One shard's directory as it was written.
pub struct ShardDir {
    pub dir: PathBuf,
    pub manifest: Value,
    pub shard: Shard,
    /// The sweep's document (`optimize.json`, …), parsed.
    pub document: Value,
}

/// Every shard's document read back into the library's `T`; `file` names it in errors.
pub fn read_back<T: serde::de::DeserializeOwned>(
    shards: &[ShardDir],
    file: &str,
) -> Result<Vec<T>> {
    shards
        .iter()
        .map(|s| {
            serde_json::from_value::<T>(s.document.clone()).map_err(|e| {
                Error::Internal(format!(
                    "{}: {file} does not read back ({e})",
                    s.dir.display()
                ))
            })
        })
        .collect()
}

/// The shards' wall times summed: the merged run's.
pub fn wall_time(shards: &[ShardDir]) -> f64 {
    shards
        .iter()
        .filter_map(|s| s.document["wall_time_s"].as_f64())
        .sum()
}

/// The document a sharded command writes.
pub fn document_file(command: &str) -> Option<&'static str> {
    match command {
        "optimize" => Some("optimize.json"),
        "operability" => Some("operability.json"),
        "plan" => Some("plan.json"),
        "lift" => Some("lift.json"),
        _ => None,
    }
}

fn bad(dir: &Path, why: impl Into<String>) -> Error {
    Error::bad_value("DIR", dir.display(), why)
}

fn read_json(path: &Path, dir: &Path) -> Result<(Vec<u8>, Value)> {
    let bytes = std::fs::read(path).map_err(|e| {
        bad(
            dir,
            format!("a shard's directory ({}: {e})", path.display()),
        )
    })?;
    let value = serde_json::from_slice(&bytes).map_err(|e| {
        bad(
            dir,
            format!("a shard's directory ({}: {e})", path.display()),
        )
    })?;
    Ok((bytes, value))
}

/// Read one directory written by `ahc <sweep> --shard K/N`.
pub fn read(dir: &Path) -> Result<ShardDir> {
    let (_, manifest) = read_json(&dir.join("manifest.json"), dir)?;
    let shard = serde_json::from_value::<Shard>(manifest["shard"].clone()).map_err(|_| {
        bad(
            dir,
            "the directory of a shard (`--shard K/N`); its manifest names no shard",
        )
    })?;
    let command = manifest["command"].as_str().unwrap_or_default();
    let file = document_file(command).ok_or_else(|| {
        bad(
            dir,
            format!(
                "a shard of a sweep that merges (optimize, operability, plan, lift), not of `{command}`"
            ),
        )
    })?;
    let (bytes, document) = read_json(&dir.join(file), dir)?;
    if manifest["outputs"][file].as_str() != Some(sha256(&bytes).as_str()) {
        return Err(bad(
            dir,
            format!("a shard as written: {file} does not match the sha256 its manifest lists"),
        ));
    }
    Ok(ShardDir {
        dir: dir.to_path_buf(),
        manifest,
        shard,
        document,
    })
}

/// The arguments of a command line that decide a result: without the program, `--shard`,
/// `--out` (with their values) and `--json`.
fn deciding_args(command_line: &Value) -> Vec<String> {
    let args: Vec<&str> = command_line
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .skip(1)
        .collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < args.len() {
        let a = args[i];
        if a == "--shard" || a == "--out" {
            i += 2;
            continue;
        }
        if !(a.starts_with("--shard=") || a.starts_with("--out=") || a == "--json") {
            out.push(a.to_string());
        }
        i += 1;
    }
    out
}

/// The part of a shard's manifest every shard of one sweep shares.
fn inputs(manifest: &Value) -> Value {
    let mut m = manifest.clone();
    if let Value::Object(map) = &mut m {
        map.remove("outputs");
        map.insert(
            "command_line".into(),
            deciding_args(&manifest["command_line"]).into(),
        );
    }
    if let Some(c) = m["catalogue"].as_object_mut() {
        c.remove("used");
    }
    if let Some(s) = m["shard"].as_object_mut() {
        s.remove("index");
    }
    m
}

/// Dotted paths of the leaves where `a` and `b` differ (at most `limit`).
fn differences(a: &Value, b: &Value, path: &str, limit: usize, out: &mut Vec<String>) {
    if out.len() >= limit || a == b {
        return;
    }
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let here = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                let none = Value::Null;
                differences(
                    x.get(k).unwrap_or(&none),
                    y.get(k).unwrap_or(&none),
                    &here,
                    limit,
                    out,
                );
            }
        }
        _ => out.push(path.to_string()),
    }
}

/// Refuse shards of different inputs (naming where they differ) or a split with a shard
/// missing or given twice.
pub fn check_one_split(shards: &[ShardDir]) -> Result<()> {
    let first = &shards[0];
    let reference = inputs(&first.manifest);
    for s in &shards[1..] {
        let mut diff = Vec::new();
        differences(&reference, &inputs(&s.manifest), "", 8, &mut diff);
        if !diff.is_empty() {
            return Err(Error::bad_value(
                "DIR",
                format!(
                    "{} (differs from {} in {})",
                    s.dir.display(),
                    first.dir.display(),
                    diff.join(", ")
                ),
                "shards of one sweep: the same ahc version, command line (apart from --shard \
                 and --out), config, catalogue and seeds",
            ));
        }
    }
    let split: Vec<Shard> = shards.iter().map(|s| s.shard).collect();
    check_complete(&split)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn only_shard_out_and_json_leave_the_command_line() {
        let line = json!([
            "/bin/ahc",
            "optimize",
            "--shard",
            "1/3",
            "--out=x",
            "--json",
            "--sheaves",
            "3,5",
            "--out",
            "y",
            "--shard=2/3",
            "--space"
        ]);
        assert_eq!(
            deciding_args(&line),
            ["optimize", "--sheaves", "3,5", "--space"]
        );
    }

    #[test]
    fn differences_name_the_leaves() {
        let a = json!({"config": {"rig": {"sheaves": 7}, "heave": {"amplitude_m": 1.0}}, "v": 1});
        let b = json!({"config": {"rig": {"sheaves": 7}, "heave": {"amplitude_m": 2.0}}, "w": 1});
        let mut out = Vec::new();
        differences(&a, &b, "", 8, &mut out);
        assert_eq!(out, ["config.heave.amplitude_m", "v", "w"]);
    }
}
