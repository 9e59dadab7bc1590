//! `timeseries.parquet` (docs/outputs.md §4.2): the columns of `timeseries.csv` in Parquet,
//! the time as a double and every signal as a 32-bit float, written one row group at a time as
//! the run produces the samples, so the memory held is one group whatever the run's length.
//!
//! A float keeps 7 significant digits, finer than the integrator's tolerances resolve; the
//! digits past them are the integration's noise, which no codec compresses.

use crate::timeseries::finite;
use crate::{Error, Result};
use ahc::plant::Sample;
use ahc::scenario::timeseries::{Column, columns};
use parquet::basic::{Compression, Encoding, Repetition, Type as Physical, ZstdLevel};
use parquet::data_type::{DoubleType, FloatType};
use parquet::file::properties::{WriterProperties, WriterVersion};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use std::io::Write;
use std::sync::Arc;

/// Rows of one row group: 40 columns of 65,536 values hold 21 MB until they are written.
const GROUP_ROWS: usize = 1 << 16;

/// zstd's default level: the higher ones shrink the floats' streams little for their time.
const ZSTD_LEVEL: i32 = 3;

/// A Parquet file of the run's columns being written.
pub struct ParquetRows<W: Write + Send> {
    out: Option<W>,
    writer: Option<SerializedFileWriter<W>>,
    columns: Vec<Column>,
    /// The rows of the group being filled, by column.
    group: Vec<Vec<f64>>,
}

impl<W: Write + Send> ParquetRows<W> {
    pub fn new(out: W) -> Self {
        ParquetRows {
            out: Some(out),
            writer: None,
            columns: Vec::new(),
            group: Vec::new(),
        }
    }

    /// The schema from `first`'s shape (required columns named as the CSV's: the first, time, a
    /// double, the others floats), byte stream split (each byte of the values in its own
    /// stream, which zstd compresses well for smooth signals) and no dictionary.
    fn start(&mut self, first: &[Sample]) -> Result<()> {
        let Some(out) = self.out.take() else {
            return Ok(());
        };
        self.columns = columns(first);
        let fields = (self.columns.iter().enumerate())
            .map(|(i, c)| {
                let physical = if i == 0 {
                    Physical::DOUBLE
                } else {
                    Physical::FLOAT
                };
                Type::primitive_type_builder(&c.name, physical)
                    .with_repetition(Repetition::REQUIRED)
                    .build()
                    .map(Arc::new)
            })
            .collect::<parquet::errors::Result<Vec<_>>>()
            .map_err(render)?;
        let schema = Type::group_type_builder("timeseries")
            .with_fields(fields)
            .build()
            .map_err(render)?;
        let props = WriterProperties::builder()
            .set_writer_version(WriterVersion::PARQUET_1_0)
            .set_compression(Compression::ZSTD(
                ZstdLevel::try_new(ZSTD_LEVEL).map_err(render)?,
            ))
            .set_dictionary_enabled(false)
            .set_encoding(Encoding::BYTE_STREAM_SPLIT)
            .set_created_by(format!("ahc {}", env!("CARGO_PKG_VERSION")))
            .build();
        self.writer = Some(
            SerializedFileWriter::new(out, Arc::new(schema), Arc::new(props)).map_err(render)?,
        );
        self.group = vec![Vec::with_capacity(GROUP_ROWS); self.columns.len()];
        Ok(())
    }

    /// One row; a full group is written out.
    pub fn push(&mut self, s: &Sample) -> Result<()> {
        self.start(std::slice::from_ref(s))?;
        for (c, values) in self.columns.iter().zip(&mut self.group) {
            values.push(finite(c, s)?);
        }
        if self.group.first().is_some_and(|v| v.len() >= GROUP_ROWS) {
            self.flush()?;
        }
        Ok(())
    }

    /// Write the rows held as one row group.
    fn flush(&mut self) -> Result<()> {
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        if self.group.first().is_none_or(|v| v.is_empty()) {
            return Ok(());
        }
        let mut rows = writer.next_row_group().map_err(render)?;
        for (i, values) in self.group.iter_mut().enumerate() {
            let mut column = rows
                .next_column()
                .map_err(render)?
                .ok_or_else(|| Error::Internal("a Parquet column short of the schema".into()))?;
            if i == 0 {
                column.typed::<DoubleType>().write_batch(values, None, None)
            } else {
                let floats: Vec<f32> = values.iter().map(|v| *v as f32).collect();
                column.typed::<FloatType>().write_batch(&floats, None, None)
            }
            .map_err(render)?;
            column.close().map_err(render)?;
            values.clear();
        }
        rows.close().map_err(render)?;
        Ok(())
    }

    /// The last group and the footer written; the writer handed back.
    pub fn finish(mut self) -> Result<W> {
        self.start(&[])?;
        self.flush()?;
        let writer = self
            .writer
            .take()
            .ok_or_else(|| Error::Internal("a Parquet writer finished twice".into()))?;
        writer.into_inner().map_err(render)
    }
}

/// The Parquet writer's error by its message.
fn render(e: parquet::errors::ParquetError) -> Error {
    Error::Render(format!("parquet: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::timeseries::timeseries_csv;
    use ahc::design::catalog::Catalog;
    use ahc::params::Params;
    use ahc::pipeline::{Scenario, simulate};
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::Field;

    /// Source: docs/outputs.md §4.2. A run's samples written as Parquet, over two row groups, read
    /// back with the crate's reader: the CSV's header as column names in its order, `t_s` a
    /// double to the last bit, every other column the sample's value as a float.
    #[test]
    fn parquet_round_trips_the_csv_columns() {
        let p = Params::default();
        let run = simulate(
            &p,
            &Catalog::embedded(),
            Scenario::Heave,
            7,
            Some(20.0),
            None,
        )
        .unwrap();
        // Enough rows for a second row group: the run's samples again, later.
        let mut samples = run.samples.clone();
        while samples.len() <= GROUP_ROWS {
            let shift = samples.last().unwrap().t + 0.01;
            samples.extend(run.samples.iter().map(|s| {
                let mut s = s.clone();
                s.t += shift;
                s
            }));
        }
        let path = std::env::temp_dir().join(format!("ahc-parquet-{}.parquet", std::process::id()));
        let mut rows = ParquetRows::new(std::fs::File::create(&path).unwrap());
        for s in &samples {
            rows.push(s).unwrap();
        }
        rows.finish().unwrap().sync_all().unwrap();

        let reader = SerializedFileReader::new(std::fs::File::open(&path).unwrap()).unwrap();
        assert_eq!(reader.metadata().num_row_groups(), 2);
        let csv = timeseries_csv(&run.samples).unwrap();
        let header: Vec<String> = String::from_utf8(csv)
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .split(',')
            .map(str::to_string)
            .collect();
        let schema = reader.metadata().file_metadata().schema_descr();
        let names: Vec<String> = schema
            .columns()
            .iter()
            .map(|c| c.name().to_string())
            .collect();
        assert_eq!(names, header);
        let columns = columns(&samples);
        let mut n = 0;
        for (row, s) in reader.get_row_iter(None).unwrap().zip(&samples) {
            let row = row.unwrap();
            for ((name, field), c) in row.get_column_iter().zip(&columns) {
                assert_eq!(name, &c.name);
                match field {
                    Field::Double(v) => {
                        assert_eq!(c.name, "t_s");
                        assert_eq!(v.to_bits(), s.t.to_bits());
                    }
                    Field::Float(v) => {
                        assert_eq!(v.to_bits(), (c.of(s) as f32).to_bits(), "{name}")
                    }
                    other => panic!("{name}: {other:?}"),
                }
            }
            n += 1;
        }
        assert_eq!(n, samples.len());
        std::fs::remove_file(&path).unwrap();
    }
}
