//! Atomic file output: write a sibling temporary file, then rename it over the target, so an
//! interrupted or failed run never leaves a half-written file behind.

use crate::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Write `bytes` to `path` (its directory created first) whole, or leave `path` as it was.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(Error::io("create", dir))?;
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(Error::io("write", path))
}

/// Pretty JSON of `value` (checked by [`checked_json`]), written atomically.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<()> {
    let mut text = serde_json::to_string_pretty(&checked_json(value)?)?;
    text.push('\n');
    write_atomic(path, text.as_bytes())
}

/// A result as the document a run writes (`lift.json`, `plan.json`, `operability.json`): the
/// library's value plus `wall_time_s` when given, the only field that differs between two runs
/// of the same inputs.
pub fn timed_document(
    value: &impl serde::Serialize,
    wall_time_s: Option<f64>,
) -> Result<serde_json::Value> {
    let mut v = serde_json::to_value(value)?;
    if let Some(w) = wall_time_s {
        v["wall_time_s"] = serde_json::json!(w);
    }
    Ok(v)
}

/// `value` as JSON, refused when it holds a bare `null`: every `null` must have a `reason` or a
/// `<key>_reason` string next to it (docs/outputs.md §5; serde writes `inf` and `NaN` as `null`, so this
/// also catches a non-finite number that slipped through).
pub fn checked_json(value: &impl serde::Serialize) -> Result<serde_json::Value> {
    let v = serde_json::to_value(value)?;
    if let Some(path) = bare_null(&v, "") {
        return Err(Error::Internal(format!(
            "`{path}` was not computed and no reason was given"
        )));
    }
    Ok(v)
}

/// The path of the first `null` without a reason next to it: `<key>_reason`, or for a
/// requirement's `value` its `reason`.
fn bare_null(v: &serde_json::Value, path: &str) -> Option<String> {
    use serde_json::Value;
    match v {
        Value::Object(map) => map.iter().find_map(|(k, x)| {
            let here = format!("{path}.{k}");
            let explained = map.contains_key(&format!("{k}_reason"))
                || (k == "value" && map.get("reason").is_some_and(Value::is_string));
            match x {
                Value::Null if !explained => Some(here),
                _ => bare_null(x, &here),
            }
        }),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, x)| bare_null(x, &format!("{path}[{i}]"))),
        _ => None,
    }
}
