//! Every file of the paper's study (the library's [`ahc::pipeline::study`]): `static.json`,
//! `optimize.json`, `heave/`, `landing/`, `operability/`, `report.html` and the manifest, in
//! one run directory. `ahc study` and Python's `ahc.study(out=...)` write the same files.

use crate::manifest::{candidates_entries, manifest};
use crate::operability::write_operability;
use crate::report::{Chosen, Study, report};
use crate::scenario_files::write_scenario;
use crate::{Result, RunDir, Sources, write_atomic, write_json};
use ahc::design::optimize::Document;
use ahc::params::Params;
use ahc::pipeline::StudyResult;
use serde_json::json;

/// Write every file of `result` into `dir` and move the directory into place with its
/// manifest; `sources` and `params` are the inputs it ran on.
pub fn write_study(
    dir: RunDir,
    result: &StudyResult,
    params: &Params,
    sources: &Sources,
    wall_time_s: f64,
) -> Result<()> {
    let out = dir.path();
    let opt = &result.optimization;
    write_json(
        &out.join("static.json"),
        &json!({ "configurations": &result.statics }),
    )?;
    write_json(&out.join("optimize.json"), &Document::of(opt, wall_time_s))?;
    if let Some(c) = &result.chosen {
        write_scenario(&out.join("heave"), &c.lc1)?;
        write_scenario(&out.join("landing"), &c.lc2)?;
    }
    if let Some(Ok(o)) = &result.operability {
        write_operability(&out.join("operability"), o, None)?;
    }
    let study = Study {
        params,
        statics: &result.statics,
        sizings: &result.sizings,
        optimization: opt,
        chosen: result.chosen.as_ref().map(|c| Chosen {
            best: &opt.candidates[c.candidate],
            params: &c.lc1.params,
            lc1: c.lc1(),
            lc2: c.lc2(),
            reference: c.reference(),
        }),
        operability: result.operability.as_ref(),
        plots: out,
        wall_time_s,
    };
    write_atomic(&out.join("report.html"), report(&study)?.as_bytes())?;
    dir.commit(manifest(
        "study",
        sources,
        params,
        candidates_entries(&opt.candidates),
    ))
}
