//! The input files a run reads, turned into validated library values: the config (the embedded
//! default overlaid with a file or TOML text, then every `KEY=VALUE` set, the data files it names
//! read relative to it, the scenario checks), the component catalogue, a wave scatter diagram.

use crate::sources::{Config, Sources};
use crate::{Error, Input, Result};
use ahc::design::catalog::Catalog;
use ahc::design::operability::Scatter;
use ahc::params::Params;
use std::path::Path;

/// The embedded default overlaid with the config and then every `--set KEY=VALUE`, in that
/// order (docs/outputs.md §2); a library error names the input it was found in.
pub fn config(sources: &Sources) -> Result<Params> {
    let text = match &sources.config {
        Some(Config::File(path)) => Some(read_text(path, "config", "--config")?),
        Some(Config::Text { toml, .. }) => Some(toml.clone()),
        None => None,
    };
    let sets = sources
        .sets
        .iter()
        .map(|kv| match kv.split_once('=') {
            Some((k, v)) if !k.trim().is_empty() => {
                Ok((k.trim().to_string(), v.trim().to_string()))
            }
            _ => Err(Error::bad_value(
                "--set",
                kv,
                "KEY=VALUE, e.g. heave.amplitude_m=2",
            )),
        })
        .collect::<Result<Vec<_>>>()?;
    let base = sources.data_dir();
    let params = ahc::params::from_sources(text.as_deref(), &sets).and_then(|mut p| {
        ahc::environment::load_files(&mut p, |name| std::fs::read_to_string(base.join(name)))?;
        ahc::scenario::check(&p)?;
        Ok(p)
    });
    let input = match (&sources.config, sets.is_empty()) {
        (Some(c), _) => Some(Input::Config(c.origin())),
        (None, false) => Some(Input::Sets),
        (None, true) => None,
    };
    params.map_err(|source| match input {
        Some(input) => Error::within(input, source),
        None => Error::Ahc(source),
    })
}

/// The embedded catalogue, or it with the lists of the sources' catalogue replacing its own.
pub fn catalog(sources: &Sources) -> Result<Catalog> {
    let Some(path) = sources.catalog.as_deref() else {
        return Ok(Catalog::embedded());
    };
    let text = read_text(path, "catalogue", "--catalog")?;
    Catalog::with_overrides(&text)
        .map_err(|source| Error::within(Input::Catalog(path.to_path_buf()), source))
}

/// The wave scatter diagram at `path`; `key` names it in errors (`--scatter`, `scatter`).
pub fn scatter(path: &Path, key: &str) -> Result<Scatter> {
    let text = read_text(path, "scatter diagram", key)?;
    Scatter::from_csv(&text, key)
        .map_err(|source| Error::within(Input::Scatter(path.to_path_buf()), source))
}

/// The α table of a lift plan (docs/plan.md §3): the file `given` names (with the argument's
/// name), else `plan.alpha_file` relative to the config, else none.
pub fn plan_alpha(
    sources: &Sources,
    params: &ahc::params::Params,
    given: Option<(&Path, &str)>,
) -> Result<Option<ahc::design::plan::AlphaTable>> {
    match (given, params.plan.alpha_file.as_str()) {
        (Some((path, key)), _) => alpha_table(path, key).map(Some),
        (None, "") => Ok(None),
        (None, file) => alpha_table(&sources.data_dir().join(file), "plan.alpha_file").map(Some),
    }
}

/// The α table of a lift plan (docs/plan.md §3) at `path`; `key` names the flag or config key.
fn alpha_table(path: &Path, key: &str) -> Result<ahc::design::plan::AlphaTable> {
    let text = read_text(path, "α table", key)?;
    ahc::design::plan::AlphaTable::from_csv(&text, key)
        .map_err(|source| Error::within(Input::Alpha(path.to_path_buf()), source))
}

/// The text of the file `key` names, or bad input naming the key, the path and, for invalid
/// UTF-8, the kind of file (`what`, as a syntax error names it) and where it breaks.
pub fn read_text(path: &Path, what: &'static str, key: &str) -> Result<String> {
    let refuse = |message: String, file| Error::BadInput {
        key: Some(key.to_string()),
        value: Some(path.display().to_string()),
        allowed: Some(format!("a readable UTF-8 {what} file")),
        message,
        file,
    };
    let bytes = std::fs::read(path).map_err(|e| {
        refuse(
            format!("cannot read {what} {} (`{key}`): {e}", path.display()),
            None,
        )
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(&e.as_bytes()[..at]).into_owned();
        refuse(
            format!(
                "{what} {} (`{key}`) is not UTF-8 text: invalid byte at offset {at}{}",
                path.display(),
                ahc::params::position(&text, Some(at..at))
            ),
            Some(what),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sets(sets: &[&str]) -> Sources {
        Sources {
            sets: sets.iter().map(|s| s.to_string()).collect(),
            ..Sources::default()
        }
    }

    /// A library error keeps the input it was found in as its own message and the library's
    /// as its cause; without any input there is nothing to name.
    #[test]
    fn library_errors_name_their_input() {
        let e = config(&sets(&["heave.amplitude_m=99"])).unwrap_err();
        assert!(
            matches!(
                &e,
                Error::In {
                    input: Input::Sets,
                    ..
                }
            ),
            "{e:?}"
        );
        assert!(
            e.chain()
                .starts_with("in --set: invalid value for `heave.amplitude_m`")
        );
        let text = Sources {
            config: Some(Config::Text {
                toml: "[heave]\namplitude_m = 99\n".into(),
                origin: "(text)".into(),
            }),
            ..Sources::default()
        };
        let e = config(&text).unwrap_err();
        assert_eq!(e.to_string(), "in config (text) (or --set)");
        assert_eq!(
            e.library().map(|l| l.to_string()),
            Some("invalid value for `heave.amplitude_m`: 99.0 (allowed: 0 <= value <= 20)".into())
        );
        assert!(config(&Sources::default()).is_ok());
    }

    /// A malformed set and an unreadable file are bad input naming the flag.
    #[test]
    fn unreadable_inputs_are_bad_input() {
        match config(&sets(&["heave.amplitude_m"])) {
            Err(Error::BadInput { key, .. }) => assert_eq!(key.as_deref(), Some("--set")),
            other => panic!("{other:?}"),
        }
        let missing = Sources {
            catalog: Some("/nonexistent/catalog.toml".into()),
            ..Sources::default()
        };
        match catalog(&missing) {
            Err(Error::BadInput { key, value, .. }) => {
                assert_eq!(key.as_deref(), Some("--catalog"));
                assert_eq!(value.as_deref(), Some("/nonexistent/catalog.toml"));
            }
            other => panic!("{other:?}"),
        }
    }
}
