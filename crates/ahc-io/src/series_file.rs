//! The time-series file of a run directory, written as the run produces the samples
//! (docs/outputs.md §4): `timeseries.csv`, or `timeseries.parquet` with `--format parquet`.

use crate::columnar::ParquetRows;
use crate::timeseries::CsvRows;
use crate::{Error, Result};
use ahc::plant::Sample;
use ahc::scenario::sink::Sink;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// How a run's time series is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Format {
    /// Text, one row per sample: readable anywhere, about 700 bytes a sample with 7 sheaves.
    #[default]
    Csv,
    /// Columnar Parquet, the time as doubles and the signals as floats, zstd-compressed: about
    /// an eighth of the CSV, read by pandas through pyarrow (docs/outputs.md §4.2).
    Parquet,
}

impl Format {
    /// The file the format is written to in a run directory.
    pub fn file_name(self) -> &'static str {
        match self {
            Format::Csv => "timeseries.csv",
            Format::Parquet => "timeseries.parquet",
        }
    }
}

enum Rows {
    Csv(CsvRows<BufWriter<File>>),
    Parquet(ParquetRows<BufWriter<File>>),
}

/// The time-series file being written, a [`Sink`] for the library's run.
pub struct SeriesFile {
    path: PathBuf,
    rows: Rows,
    /// Why writing stopped the run, when it did (the library only hears that it stopped).
    failed: Option<Error>,
}

impl SeriesFile {
    /// Create `dir/<format's file>`.
    pub fn create(dir: &Path, format: Format) -> Result<SeriesFile> {
        let path = dir.join(format.file_name());
        let file = File::create(&path).map_err(Error::io("create", &path))?;
        let out = BufWriter::with_capacity(1 << 20, file);
        let rows = match format {
            Format::Csv => Rows::Csv(CsvRows::new(out)),
            Format::Parquet => Rows::Parquet(ParquetRows::new(out)),
        };
        Ok(SeriesFile {
            path,
            rows,
            failed: None,
        })
    }

    /// The error that stopped the run, if writing did.
    pub fn take_failure(&mut self) -> Option<Error> {
        self.failed.take()
    }

    /// The rest written, flushed and synced to disk.
    pub fn finish(self) -> Result<()> {
        let out = match self.rows {
            Rows::Csv(r) => r.finish()?,
            Rows::Parquet(r) => r.finish()?,
        };
        let path = &self.path;
        let file = out
            .into_inner()
            .map_err(|e| Error::io("write", path)(e.into_error()))?;
        file.sync_all().map_err(Error::io("write", path))
    }
}

impl Sink for SeriesFile {
    fn push(&mut self, s: &Sample) -> ahc::Result<()> {
        let written = match &mut self.rows {
            Rows::Csv(r) => r.push(s),
            Rows::Parquet(r) => r.push(s),
        };
        match written {
            Ok(()) => Ok(()),
            Err(Error::Ahc(e)) => Err(e),
            Err(e) => {
                self.failed = Some(e);
                Err(ahc::Error::SolverFailed {
                    t: s.t,
                    reason: format!("{} could not be written", self.path.display()),
                })
            }
        }
    }
}
