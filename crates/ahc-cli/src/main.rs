//! `ahc`: static dimensioning, simulation and reports for active heave compensated draw-works.
//! Exit codes (DESIGN.md): 0 ok, 1 a requirement failed, 2 bad input, 3 the solver failed.

mod cli;
pub mod commands;
mod config;
mod output;

use clap::Parser;
use std::process::ExitCode;

/// The run worked but a requirement failed (exit code 1).
#[derive(Debug)]
pub struct RequirementFailed(pub String);

impl std::fmt::Display for RequirementFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "requirement failed: {}", self.0)
    }
}

impl std::error::Error for RequirementFailed {}

/// Bad flags or files (exit code 2).
#[derive(Debug)]
pub struct BadInput(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

fn exit_code(e: &anyhow::Error) -> u8 {
    if let Some(err) = e.downcast_ref::<ahc::Error>() {
        return match err {
            ahc::Error::SolverFailed { .. } => 3,
            _ => 2,
        };
    }
    if e.downcast_ref::<BadInput>().is_some() {
        return 2;
    }
    1
}

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match commands::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(exit_code(&e))
        }
    }
}
