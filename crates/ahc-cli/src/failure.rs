//! How a command fails: the exit codes of the CLI contract (docs/outputs.md) and the
//! `{"error": {...}}` document `--json` prints on stdout instead of the result.
//!
//! 0 ok, 1 a requirement failed (the run worked; also when no candidate of a sweep passes or
//! nothing is sizable), 2 bad input (config, flags, catalogue, an unwritable `--out`), 3 the
//! solver failed (with the time and the reason).

use serde_json::{Value, json};
use std::sync::atomic::{AtomicBool, Ordering};

/// The run worked but a requirement failed (exit code 1); its result was already printed.
#[derive(Debug, thiserror::Error)]
#[error("requirement failed: {0}")]
pub struct RequirementFailed(pub String);

/// A flag error of clap as bad input: its first line as the message, and the argument, the
/// value and the allowed values when clap knows them (for `--json`).
pub fn clap_error(e: &clap::Error) -> ahc_io::Error {
    use clap::error::{ContextKind, ContextValue};
    let text = |kind| match e.get(kind) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        Some(ContextValue::Strings(v)) => Some(v.join(", ")),
        _ => None,
    };
    let rendered = e.render().to_string();
    let first = rendered
        .lines()
        .next()
        .unwrap_or_default()
        .trim_start_matches("error: ")
        .to_string();
    ahc_io::Error::BadInput {
        message: first,
        key: text(ContextKind::InvalidArg),
        value: text(ContextKind::InvalidValue),
        allowed: text(ContextKind::ValidValue),
    }
}

/// The library's error behind `e`, whether a command met it directly or through ahc-io.
fn library(e: &anyhow::Error) -> Option<&ahc::Error> {
    e.downcast_ref::<ahc::Error>()
        .or_else(|| e.downcast_ref::<ahc_io::Error>()?.library())
}

/// The exit code of a failed command: 1 only for a failed requirement, 2 for bad input and for
/// outputs that cannot be written, 3 for the solver and for defects of ahc itself.
pub fn exit_code(e: &anyhow::Error) -> u8 {
    if e.downcast_ref::<RequirementFailed>().is_some() {
        return 1;
    }
    if let Some(err) = library(e) {
        return match err {
            ahc::Error::SolverFailed { .. } | ahc::Error::Stopped { .. } => 3,
            _ => 2,
        };
    }
    match e.downcast_ref::<ahc_io::Error>() {
        Some(ahc_io::Error::BadInput { .. } | ahc_io::Error::Io { .. }) => 2,
        // A figure or document that did not render, or a defect.
        Some(_) => 3,
        None if e.downcast_ref::<std::io::Error>().is_some() => 2,
        None => 3,
    }
}

/// `{"error": {kind, message, …}}` with the fields a script needs: key, value and allowed range
/// for bad input; time and reason for a solver failure.
pub fn error_json(e: &anyhow::Error) -> Value {
    let message = format!("{e:#}");
    let detail = match library(e) {
        Some(ahc::Error::InvalidParameter {
            key,
            value,
            allowed,
        }) => json!({ "kind": "bad_input", "key": key, "value": value, "allowed": allowed }),
        Some(ahc::Error::UnknownKey { key, suggestion }) => {
            json!({ "kind": "bad_input", "key": key, "suggestion": suggestion.clone().unwrap_or_default() })
        }
        Some(ahc::Error::WrongType {
            key,
            expected,
            found,
            allowed,
        }) => {
            json!({ "kind": "bad_input", "key": key, "value": found, "expected": expected, "allowed": allowed })
        }
        Some(ahc::Error::Syntax { file, .. } | ahc::Error::Schema { file, .. }) => {
            json!({ "kind": "bad_input", "file": file })
        }
        Some(ahc::Error::SolverFailed { t, reason }) => {
            json!({ "kind": "solver_failed", "t": t, "reason": reason })
        }
        Some(ahc::Error::Stopped { t }) => json!({ "kind": "stopped", "t": t }),
        None => match e.downcast_ref::<ahc_io::Error>() {
            Some(ahc_io::Error::BadInput {
                key,
                value,
                allowed,
                ..
            }) => {
                let mut v = json!({ "kind": "bad_input" });
                for (k, f) in [("key", key), ("value", value), ("allowed", allowed)] {
                    if let Some(f) = f {
                        v[k] = json!(f);
                    }
                }
                v
            }
            Some(ahc_io::Error::Io { .. }) => json!({ "kind": "io" }),
            _ if e.downcast_ref::<std::io::Error>().is_some() => json!({ "kind": "io" }),
            _ if e.downcast_ref::<RequirementFailed>().is_some() => {
                json!({ "kind": "requirement_failed" })
            }
            _ => json!({ "kind": "internal" }),
        },
    };
    let mut detail = detail;
    detail["message"] = json!(message);
    detail["exit_code"] = json!(exit_code(e));
    json!({ "error": detail })
}

/// Whether the command printed its JSON document already (then a failure prints no second one).
static PRINTED: AtomicBool = AtomicBool::new(false);

/// Print the command's one JSON document on stdout, after checking it holds no bare `null`.
pub fn print_json(value: &impl serde::Serialize) -> anyhow::Result<()> {
    let v = ahc_io::checked_json(value)?;
    println!("{}", serde_json::to_string_pretty(&v)?);
    PRINTED.store(true, Ordering::SeqCst);
    Ok(())
}

/// True once [`print_json`] ran.
pub fn printed() -> bool {
    PRINTED.load(Ordering::SeqCst)
}
