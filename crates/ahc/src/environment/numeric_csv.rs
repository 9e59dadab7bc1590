//! The small numeric CSV files the environment reads (RAO tables, motion records, scatter
//! diagrams): a header row, then rows of finite numbers; blank and `#` lines are skipped.

use crate::{Error, Result};

/// The header's names and the rows, each with as many finite numbers as the header has names;
/// `key` names the config key or flag in errors, which give the row and its text.
pub fn read(text: &str, key: &str) -> Result<(Vec<String>, Vec<Vec<f64>>)> {
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    let header: Vec<String> = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(|c| c.trim().to_string())
        .collect();
    let width = header.len();
    let rows = lines
        .enumerate()
        .map(|(n, line)| {
            line.split(',')
                .map(|c| c.trim().parse::<f64>())
                .collect::<std::result::Result<Vec<f64>, _>>()
                .ok()
                .filter(|v| v.len() == width && v.iter().all(|x| x.is_finite()))
                .ok_or_else(|| {
                    Error::invalid(
                        key,
                        format!("row {}: \"{line}\"", n + 1),
                        format!("{width} finite numbers per row, as the header names"),
                    )
                })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok((header, rows))
}

/// Refuse a header other than `expected`, naming both.
pub fn expect_header(header: &[String], expected: &[&str], key: &str) -> Result<()> {
    if header == expected {
        Ok(())
    } else {
        Err(Error::invalid(
            key,
            format!("header \"{}\"", header.join(",")),
            format!("a CSV with the header {}", expected.join(",")),
        ))
    }
}
