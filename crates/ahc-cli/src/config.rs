//! Config files and the `--sheaves` flag, turned into validated library inputs.

use crate::BadInput;
use ahc::design::catalog::Catalog;
use ahc::params::Params;
use anyhow::{Context, Result};
use std::path::Path;

/// The embedded default, or the default overlaid with `path`.
pub fn load(path: Option<&Path>) -> Result<Params> {
    let Some(path) = path else {
        return Ok(Params::default());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| BadInput(format!("cannot read config {}: {e}", path.display())))?;
    ahc::params::from_toml_str(&text).with_context(|| format!("in config {}", path.display()))
}

/// The embedded catalogue, or it with the lists of `path` replacing its own.
pub fn load_catalog(path: Option<&Path>) -> Result<Catalog> {
    let Some(path) = path else {
        return Ok(Catalog::embedded());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| BadInput(format!("cannot read catalogue {}: {e}", path.display())))?;
    Catalog::with_overrides(&text).with_context(|| format!("in catalogue {}", path.display()))
}

/// Parse `7`, `3,5,7` or `3..13` (odd counts only), each checked like `rig.sheaves`.
pub fn parse_sheaves(spec: &str) -> Result<Vec<u32>> {
    let bad = |why: &str| {
        BadInput(format!(
            "invalid value for `--sheaves`: \"{spec}\" ({why}; e.g. 7, 3,5,7 or 3..13)"
        ))
    };
    let number = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|_| bad("not a whole number"))
    };
    let counts: Vec<u32> = if let Some((a, b)) = spec.split_once("..") {
        let (lo, hi) = (number(a)?, number(b.trim_start_matches('='))?);
        if lo > hi {
            return Err(bad("range start above its end").into());
        }
        if lo % 2 == 0 || hi % 2 == 0 {
            return Err(bad("range ends must be odd").into());
        }
        (lo..=hi).step_by(2).collect()
    } else {
        spec.split(',').map(number).collect::<Result<_, _>>()?
    };
    if counts.is_empty() {
        return Err(bad("no count").into());
    }
    for n in &counts {
        Params::check_sheaves("--sheaves", *n)?;
    }
    Ok(counts)
}

/// The counts a multi-configuration command runs: `--sheaves`, else the paper's six.
pub fn sheave_list(spec: Option<&str>) -> Result<Vec<u32>> {
    match spec {
        Some(s) => parse_sheaves(s),
        None => Ok(ahc::design::paper::SHEAVES.to_vec()),
    }
}

/// The one count a single-configuration command runs: `--sheaves`, else `rig.sheaves`.
pub fn single_sheave(spec: Option<&str>, params: &Params) -> Result<u32> {
    match spec {
        None => Ok(params.rig.sheaves),
        Some(s) => match parse_sheaves(s)?.as_slice() {
            [n] => Ok(*n),
            _ => Err(BadInput(format!(
                "invalid value for `--sheaves`: \"{s}\" (this command takes one sheave count)"
            ))
            .into()),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sheave_specs() {
        assert_eq!(parse_sheaves("7").unwrap(), vec![7]);
        assert_eq!(parse_sheaves("3, 5,7").unwrap(), vec![3, 5, 7]);
        assert_eq!(parse_sheaves("3..13").unwrap(), vec![3, 5, 7, 9, 11, 13]);
        for bad in ["4", "3..12", "x", "", "13..3", "1"] {
            assert!(parse_sheaves(bad).is_err(), "{bad}");
        }
    }
}
