//! Config files and the `--sheaves` flag, turned into validated library inputs.

use crate::BadInput;
use crate::cli::Common;
use ahc::design::catalog::Catalog;
use ahc::params::Params;
use anyhow::{Context, Result};
use std::path::Path;

/// The embedded default overlaid with `--config` and then every `--set` (DESIGN: "Every
/// command takes `--set KEY=VALUE`, after `--config`").
pub fn load(common: &Common) -> Result<Params> {
    let text = common
        .config
        .as_deref()
        .map(|p| read_text(p, "config"))
        .transpose()?;
    let sets = common
        .set
        .iter()
        .map(|kv| match kv.split_once('=') {
            Some((k, v)) if !k.trim().is_empty() => {
                Ok((k.trim().to_string(), v.trim().to_string()))
            }
            _ => Err(BadInput::value(
                "--set",
                kv,
                "KEY=VALUE, e.g. heave.amplitude_m=2",
            )),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let base = common
        .config
        .as_deref()
        .and_then(Path::parent)
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let params = ahc::params::from_sources(text.as_deref(), &sets).and_then(|mut p| {
        ahc::environment::load_files(&mut p, |name| std::fs::read_to_string(base.join(name)))?;
        Ok(p)
    });
    match (&common.config, sets.is_empty()) {
        (Some(path), _) => {
            params.with_context(|| format!("in config {} (or --set)", path.display()))
        }
        (None, false) => params.context("in --set"),
        (None, true) => Ok(params?),
    }
}

/// A text file, or bad input naming the path and, for invalid UTF-8, where it breaks.
fn read_text(path: &Path, what: &str) -> Result<String> {
    let bytes = std::fs::read(path)
        .map_err(|e| BadInput::message(format!("cannot read {what} {}: {e}", path.display())))?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(&e.as_bytes()[..at]).into_owned();
        BadInput::message(format!(
            "{what} {} is not UTF-8 text: invalid byte at offset {at}{}",
            path.display(),
            ahc::params::position(&text, Some(at..at))
        ))
        .into()
    })
}

/// The embedded catalogue, or it with the lists of `path` replacing its own.
pub fn load_catalog(path: Option<&Path>) -> Result<Catalog> {
    let Some(path) = path else {
        return Ok(Catalog::embedded());
    };
    let text = read_text(path, "catalogue")?;
    Catalog::with_overrides(&text).with_context(|| format!("in catalogue {}", path.display()))
}

/// Parse `7`, `3,5,7` or `3..13` (odd counts only), each checked like `rig.sheaves`.
pub fn parse_sheaves(spec: &str) -> Result<Vec<u32>> {
    let bad = |why: &str| {
        BadInput::value(
            "--sheaves",
            format!("\"{spec}\" ({why})"),
            "odd counts 3..41: one (7), a list (3,5,7) or a range (3..13)",
        )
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
    if (1..counts.len()).any(|i| counts[..i].contains(&counts[i])) {
        return Err(bad("a count appears twice").into());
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
            _ => Err(BadInput::value(
                "--sheaves",
                format!("\"{s}\""),
                "one odd sheave count 3..41 (this command runs one configuration)",
            )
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
        for bad in ["4", "3..12", "x", "", "13..3", "1", "-3", "3,3,5"] {
            assert!(parse_sheaves(bad).is_err(), "{bad}");
        }
    }
}
