//! What goes into the `.fmu` archive besides the binary (FMI 2.0 §2.1 layout), made from one
//! resolved configuration. `ahc export-fmu` zips it with the shared library.

use crate::documentation::index_html;
use crate::model_description::{MODEL_IDENTIFIER, model_description};
use crate::resources::{CONFIG_FILE, guid};
use crate::variables::Table;
use ahc::environment::NAMED_RAOS;
use ahc::params::{DriveSource, Params, SeaKind, to_commented_toml};
use ahc::{Error, Result};

/// Path of the binary inside the archive for this platform.
pub fn binary_path() -> String {
    format!("binaries/linux64/{MODEL_IDENTIFIER}.so")
}

/// The archive's text files and what describes them.
pub struct Contents {
    pub guid: String,
    pub sheaves: u32,
    pub variables: usize,
    pub states: usize,
    /// `(path in the archive, bytes)`: model description, documentation, resources.
    pub files: Vec<(String, Vec<u8>)>,
}

/// Refuse what the FMU cannot run: it reads no files but its own resources.
fn check_exportable(p: &Params) -> Result<()> {
    if p.sea.kind == SeaKind::TimeSeries {
        return Err(Error::invalid(
            "sea.kind",
            "\"time-series\"",
            "sinusoid, pierson-moskowitz or jonswap (the FMU reads no record; feed one through external_heave)",
        ));
    }
    let spectral = matches!(p.sea.kind, SeaKind::PiersonMoskowitz | SeaKind::Jonswap);
    if spectral && !NAMED_RAOS.contains(&p.vessel.rao.as_str()) {
        return Err(Error::invalid(
            "vessel.rao",
            format!("\"{}\"", p.vessel.rao),
            format!(
                "one of {} (the FMU reads no RAO file)",
                NAMED_RAOS.join(", ")
            ),
        ));
    }
    Ok(())
}

/// The files of the FMU of `drive` (parameters with the drive already chosen, e.g. by
/// [`ahc::pipeline::drive`]) for `sheaves`: its config is fixed to that drive and count.
pub fn contents(drive: &Params, sheaves: u32) -> Result<Contents> {
    Params::check_sheaves("sheaves", sheaves)?;
    let mut p = drive.clone();
    p.rig.sheaves = sheaves;
    p.rig.drive = DriveSource::Config;
    check_exportable(&p)?;
    let config = to_commented_toml(&p);
    // What the FMU will read back must be what was exported.
    let resolved = ahc::params::from_toml_str(&config)?;
    let table = Table::new(&resolved)?;
    let guid = guid(&config);
    let stop = resolved.load_cases.heave_duration_s;
    let files = vec![
        (
            "modelDescription.xml".to_string(),
            model_description(&table, &guid, stop).into_bytes(),
        ),
        (
            "documentation/index.html".to_string(),
            index_html(&table).into_bytes(),
        ),
        (format!("resources/{CONFIG_FILE}"), config.into_bytes()),
    ];
    Ok(Contents {
        guid,
        sheaves,
        variables: table.variables.len(),
        states: table.states,
        files,
    })
}
