//! `timeseries.csv` (docs/outputs.md §4): one row per output sample, the library's columns.

use crate::Result;
use ahc::plant::Sample;
use ahc::scenario::timeseries::columns;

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

/// CSV text of `samples`.
pub fn timeseries_csv(samples: &[Sample]) -> Result<Vec<u8>> {
    let columns = columns(samples);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(columns.iter().map(|c| &c.name))?;
    for s in samples {
        let mut row = Vec::with_capacity(columns.len());
        for c in &columns {
            row.push(float(c.of(s)).ok_or_else(|| ahc::Error::SolverFailed {
                t: s.t,
                reason: format!("`{}` is not a number ({})", c.name, c.of(s)),
            })?);
        }
        w.write_record(&row)?;
    }
    Ok(w.into_inner()?)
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
