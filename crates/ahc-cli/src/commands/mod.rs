//! One module per command; each turns parsed flags into library calls and output.

mod init;
mod optimize;
mod simulate;
mod size;
mod statics;
mod study;
mod tune;

use crate::cli::{Cli, Command};
use anyhow::Result;

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Init { file, force } => init::run(file.as_deref(), force),
        Command::Static { common } => statics::run(&common),
        Command::Size { common } => size::run(&common),
        Command::Simulate {
            common,
            scenario,
            duration,
            command,
            out,
        } => simulate::run(&common, scenario, duration, command, &out),
        Command::Study { common, out } => study::run(&common, &out),
        Command::Optimize {
            common,
            out,
            space,
            sampled,
        } => optimize::run(&common, &out, space, sampled),
        Command::Tune { common, iterations } => tune::run(&common, iterations),
    }
}

/// Format a number with thousands grouping for tables (`43,211`).
pub fn grouped(v: f64) -> String {
    let s = format!("{:.0}", v.abs());
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    if v < -0.5 { format!("-{out}") } else { out }
}
