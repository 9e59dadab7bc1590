//! The rig's surroundings (docs/seas.md; SPEC §11): the paper's sinusoid, irregular seas from
//! wave spectra through a vessel's RAOs, measured records, or motion set from outside.

pub mod design;
pub mod heave;
pub mod motion;
pub mod numeric_csv;
pub mod record;
pub mod spectrum;
pub mod table;
pub mod vessel;
pub mod waves;

pub use motion::{MotionSample, RigMotion};

use crate::params::{Params, SeaKind};
use crate::{Error, Result};
use record::MotionRecord;
use std::sync::Arc;
use vessel::Rao;

/// The parsed data files a config names.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LoadedFiles {
    /// `sea.file`, when `sea.kind = "time-series"`.
    pub record: Option<Arc<MotionRecord>>,
    /// `vessel.rao`, when it names a CSV file.
    pub rao: Option<Arc<Rao>>,
}

/// `vessel.rao` values that name shipped tables rather than files.
pub const NAMED_RAOS: [&str; 2] = ["unit", "example-supply"];

/// Read and parse the files `p` names with the front end's `read` (which resolves a path
/// relative to the config file); errors name the key and the file.
pub fn load_files(p: &mut Params, read: impl Fn(&str) -> std::io::Result<String>) -> Result<()> {
    let text = |key: &str, path: &str| {
        read(path).map_err(|e| {
            Error::invalid(key, format!("\"{path}\""), format!("a readable file ({e})"))
        })
    };
    p.files.record = match p.sea.kind {
        SeaKind::TimeSeries => Some(Arc::new(MotionRecord::from_csv(
            &text("sea.file", &p.sea.file)?,
            "sea.file",
        )?)),
        _ => None,
    };
    p.files.rao = if NAMED_RAOS.contains(&p.vessel.rao.as_str()) {
        None
    } else {
        Some(Arc::new(Rao::from_csv(
            &text("vessel.rao", &p.vessel.rao)?,
            "vessel.rao",
        )?))
    };
    Ok(())
}
