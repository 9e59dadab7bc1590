//! `manifest.json` of a run directory (docs/outputs.md §9): what made these files — the ahc
//! version, the command line, the resolved config (every key, after the config and the sets),
//! the catalogue entries used, the seeds; [`crate::RunDir::commit`] adds the output hashes.

use crate::{Result, Sources};
use ahc::design::catalog::Catalog;
use ahc::design::optimize::Candidate;
use ahc::design::shard::Shard;
use ahc::design::sizing::HydraulicSizing;
use ahc::params::Params;
use ahc::pipeline::{Scenario, ScenarioRun};
use serde_json::{Value, json};

/// The manifest of a run of `command` on `params` from `sources`; `catalogue_used` names the
/// catalogue entries the run used (a sizing, the candidates' sizings), `null`-free.
pub fn manifest(command: &str, sources: &Sources, params: &Params, catalogue_used: Value) -> Value {
    json!({
        "ahc_version": env!("CARGO_PKG_VERSION"),
        "command": command,
        "command_line": std::env::args_os()
            .map(|a| a.to_string_lossy().into_owned())
            .collect::<Vec<_>>(),
        "config_file": sources.config.as_ref().map_or("(embedded default)".into(), |c| c.origin()),
        "set": sources.sets,
        "config": params,
        "catalogue": {
            "source": sources.catalog.as_ref().map_or("(embedded)".into(), |p| p.display().to_string()),
            "used": catalogue_used,
        },
        "seeds": { "sensors.seed": params.sensors.seed, "sea.seed": params.sea.seed },
    })
}

/// The catalogue entries a sized drive uses, by list.
pub fn sizing_entries(s: &HydraulicSizing) -> Value {
    json!(s.entries())
}

/// The manifest of one simulated scenario: [`manifest`] with the catalogue entries it used
/// and `drive`, the drive it ran ([`ahc::design::drive::DriveUsed`]), when it has one.
pub fn scenario_manifest(
    command: &str,
    sources: &Sources,
    params: &Params,
    run: &ScenarioRun,
) -> Value {
    let mut m = manifest(command, sources, params, entries_used(run));
    if let Some(drive) = &run.drive {
        m["drive"] = json!(drive);
    }
    m
}

/// The catalogue entries a simulated run used.
pub fn entries_used(run: &ScenarioRun) -> Value {
    entries_used_by(run.sizing.as_ref(), run.scenario != Scenario::StaticHold)
}

/// The catalogue entries of a run on `sizing` (`None`: the config's drive keys, or no drive when
/// not `driven`).
pub fn entries_used_by(sizing: Option<&HydraulicSizing>, driven: bool) -> Value {
    match (sizing, driven) {
        (Some(s), _) => sizing_entries(s),
        (None, false) => json!({ "none": "the drum is held" }),
        (None, true) => json!({ "none": "rig.drive = \"config\": the config's drive keys" }),
    }
}

/// The catalogue entries every sized candidate uses, keyed by candidate.
pub fn candidates_entries<'a>(candidates: impl IntoIterator<Item = &'a Candidate>) -> Value {
    candidates
        .into_iter()
        .filter_map(|c| {
            let key = format!(
                "{} sheaves{}{}",
                c.point.sheaves,
                c.point
                    .drum
                    .as_ref()
                    .map(|d| format!(", {d}"))
                    .unwrap_or_default(),
                c.point
                    .gear_ratio
                    .map(|r| format!(", i_g {r}"))
                    .unwrap_or_default()
            );
            Some((key, sizing_entries(c.sizing.as_ref()?)))
        })
        .collect::<serde_json::Map<_, _>>()
        .into()
}

/// The `shard` entry of a shard's manifest: which shard of how many points, and the sha256 of
/// the whole resolved catalogue (shards must have searched the same one; `used` lists only
/// their own candidates' entries).
pub fn shard_manifest(shard: Shard, points: usize, catalog: &Catalog) -> Result<Value> {
    Ok(json!({
        "index": shard.index,
        "count": shard.count,
        "points": points,
        "catalogue_sha256": crate::sha256(&serde_json::to_vec(catalog)?),
    }))
}
