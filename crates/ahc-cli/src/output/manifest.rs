//! `manifest.json` of a run directory (DESIGN, "Outputs"): what made these files — the ahc
//! version, the command line, the resolved config (every key, after `--config` and `--set`),
//! the catalogue entries used, the seeds; [`super::RunDir::commit`] adds the output hashes.

use crate::cli::Common;
use ahc::design::catalog::Catalog;
use ahc::design::shard::Shard;
use ahc::params::Params;
use serde_json::{Value, json};

/// The manifest of a run of `command` on `params`; `catalogue_used` names the catalogue entries
/// the run used (a sizing, the candidates' sizings), `null`-free.
pub fn manifest(command: &str, common: &Common, params: &Params, catalogue_used: Value) -> Value {
    json!({
        "ahc_version": env!("CARGO_PKG_VERSION"),
        "command": command,
        "command_line": std::env::args_os()
            .map(|a| a.to_string_lossy().into_owned())
            .collect::<Vec<_>>(),
        "config_file": common.config.as_ref().map_or("(embedded default)".into(), |p| p.display().to_string()),
        "set": common.set,
        "config": params,
        "catalogue": {
            "source": common.catalog.as_ref().map_or("(embedded)".into(), |p| p.display().to_string()),
            "used": catalogue_used,
        },
        "seeds": { "sensors.seed": params.sensors.seed, "sea.seed": params.sea.seed },
    })
}

/// The catalogue entries a sized drive uses, by list.
pub fn sizing_entries(s: &ahc::design::sizing::HydraulicSizing) -> Value {
    json!(s.entries())
}

/// The `shard` entry of a shard's manifest: which shard of how many points, and the sha256 of
/// the whole resolved catalogue (shards must have searched the same one; `used` lists only
/// their own candidates' entries).
pub fn shard_manifest(shard: Shard, points: usize, catalog: &Catalog) -> anyhow::Result<Value> {
    Ok(json!({
        "index": shard.index,
        "count": shard.count,
        "points": points,
        "catalogue_sha256": super::sha256(&serde_json::to_vec(catalog)?),
    }))
}
