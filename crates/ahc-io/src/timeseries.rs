//! `timeseries.csv` (docs/outputs.md §4): one row per output sample, the library's columns,
//! written row by row as the run produces them or from kept samples.

use crate::Result;
use ahc::plant::Sample;
use ahc::scenario::timeseries::{Column, columns};
use std::io::Write;

/// A number of any CSV file ahc writes: shortest round-trip digits, always as a float (`0.0`,
/// not `0`: pandas would make an all-zero column int64), and a zero without a sign (`-0.0` is
/// rounding noise: a residual of −1e-320 or a product with a negative zero, not a direction).
pub fn csv_number(v: f64) -> String {
    if v == 0.0 {
        "0.0".into()
    } else {
        format!("{v:?}")
    }
}

/// A CSV cell of `timeseries.csv`; `None` for a non-finite value, which never goes into an
/// output.
fn float(v: f64) -> Option<String> {
    v.is_finite().then(|| csv_number(v))
}

/// The value of column `c` in `s`, or the library's error naming the column when it is not a
/// number (no output holds one).
pub fn finite(c: &Column, s: &Sample) -> ahc::Result<f64> {
    let v = c.of(s);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ahc::Error::SolverFailed {
            t: s.t,
            reason: format!("`{}` is not a number ({v})", c.name),
        })
    }
}

/// CSV rows into `W`: the header from the first sample's shape, then one row a sample.
pub struct CsvRows<W: Write> {
    writer: csv::Writer<W>,
    columns: Option<Vec<Column>>,
}

impl<W: Write> CsvRows<W> {
    pub fn new(out: W) -> Self {
        CsvRows {
            writer: csv::Writer::from_writer(out),
            columns: None,
        }
    }

    /// The columns made from `first`, and the header written, on the first call.
    fn start(&mut self, first: &[Sample]) -> Result<()> {
        if self.columns.is_none() {
            let columns = columns(first);
            self.writer.write_record(columns.iter().map(|c| &c.name))?;
            self.columns = Some(columns);
        }
        Ok(())
    }

    /// One row.
    pub fn push(&mut self, s: &Sample) -> Result<()> {
        self.start(std::slice::from_ref(s))?;
        let columns = self.columns.as_deref().unwrap_or_default();
        let mut row = Vec::with_capacity(columns.len());
        for c in columns {
            row.push(float(finite(c, s)?).unwrap_or_default());
        }
        self.writer.write_record(&row)?;
        Ok(())
    }

    /// The writer, flushed, with the header written even when no sample came.
    pub fn finish(mut self) -> Result<W> {
        self.start(&[])?;
        self.writer
            .into_inner()
            .map_err(|e| crate::Error::Render(format!("csv: {e}")))
    }
}

/// CSV text of `samples`.
pub fn timeseries_csv(samples: &[Sample]) -> Result<Vec<u8>> {
    let mut rows = CsvRows::new(Vec::new());
    for s in samples {
        rows.push(s)?;
    }
    rows.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: docs/outputs.md §4: shortest round-trip digits, always a float, no sign on zero.
    #[test]
    fn numbers_are_floats_without_a_negative_zero() {
        assert_eq!(csv_number(-0.0), "0.0");
        assert_eq!(csv_number(0.0), "0.0");
        assert_eq!(csv_number(2.0), "2.0");
        assert_eq!(csv_number(-1e-320), "-1e-320");
        assert_eq!(csv_number(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(float(f64::NAN), None);
    }
}
