//! The files of one simulated scenario (docs/outputs.md §4–6): `timeseries.csv`,
//! `summary.json` and `plots/`, and for LC3 the sea's spectrum and residual figures. `ahc
//! simulate` and the study's load cases write the same files.

use crate::figures::{self, write_figures};
use crate::timeseries::timeseries_csv;
use crate::{Result, sea_figures, write_atomic, write_json};
use ahc::pipeline::{self, ScenarioRun, Summary};
use std::path::Path;

/// The document of `summary.json` (and of `simulate --json`, and Python's `Result.summary`):
/// the scenario's summary and, for a run with a drive, `drive`, the drive it ran.
pub fn summary_document(run: &ScenarioRun) -> Result<serde_json::Value> {
    let mut doc = serde_json::to_value(&run.summary)?;
    if let (Some(drive), Some(map)) = (&run.drive, doc.as_object_mut()) {
        map.insert("drive".into(), serde_json::to_value(drive)?);
    }
    Ok(doc)
}

/// `timeseries.csv`, `summary.json` and `plots/` of one run whose samples were all kept into
/// `dir`.
pub fn write_scenario(dir: &Path, run: &ScenarioRun) -> Result<()> {
    write_atomic(&dir.join("timeseries.csv"), &timeseries_csv(&run.samples)?)?;
    write_results(dir, run)
}

/// `summary.json` and `plots/` of one run into `dir`, its time series written already (as the
/// run produced it); the figures are drawn from the kept samples.
pub fn write_results(dir: &Path, run: &ScenarioRun) -> Result<()> {
    write_json(&dir.join("summary.json"), &summary_document(run)?)?;
    let sea = match &run.summary {
        Summary::LoadCase(s) if run.scenario == pipeline::Scenario::Sea => s.sea.as_ref(),
        _ => None,
    };
    let kind = match (&run.summary, run.scenario) {
        _ if let Some(m) = sea => sea_figures::run_kind(&run.params, &run.samples, m),
        (Summary::LoadCase(s), pipeline::Scenario::Landing) => figures::Run::Landing {
            touchdown_s: s
                .landing
                .as_ref()
                .and_then(|l| l.touchdown_time_s.clone().ok())
                .unwrap_or(s.duration_s / 2.0),
            seabed_limit_n: s.requirements.peak_seabed_force_n.as_ref().map(|r| r.limit),
        },
        (Summary::LoadCase(_), _) => figures::Run::Heave,
        (Summary::DriveStep(_), _) => figures::Run::DriveStep {
            command: run.command.unwrap_or(pipeline::DRIVE_STEP_COMMAND),
        },
        (Summary::StaticHold(_), _) => figures::Run::StaticHold,
    };
    write_figures(
        &dir.join("plots"),
        kind,
        &run.params,
        &run.samples,
        run.reference.as_ref().map(|(r, _)| r.as_slice()),
    )?;
    if let Some(m) = sea {
        let spectra = match &run.spectra {
            Some(s) => s.clone(),
            None => ahc::scenario::sea::spectra(&run.params, &run.samples, m.record_start_s)?,
        };
        sea_figures::write_sea_figures(dir, kind, &spectra, &run.samples, m)?;
    }
    Ok(())
}
