//! One module per command; each turns parsed flags into library calls and output.

mod export_fmu;
mod init;
mod lift;
mod merge;
mod operability;
mod optimize;
pub mod plan;
mod serve;
pub mod simulate;
mod size;
mod slurm;
mod statics;
pub mod study;
mod text;
mod tune;

use crate::cli::{Cli, Command};
use anyhow::Result;

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Init { file, force } => init::run(file.as_deref(), force),
        Command::ExportFmu {
            common,
            sheaves,
            out,
        } => export_fmu::run(&common, &sheaves, &out),
        Command::Static { common, sheaves } => statics::run(&common, &sheaves),
        Command::Size { common, sheaves } => size::run(&common, &sheaves),
        Command::Simulate {
            common,
            sheaves,
            scenario,
            duration,
            command,
            format,
            out,
        } => simulate::run(
            &common,
            &sheaves,
            simulate::What {
                scenario,
                duration,
                command,
                format,
            },
            out.as_deref(),
        ),
        Command::Serve(args) => serve::run(&args),
        Command::Study {
            common,
            sheaves,
            out,
        } => study::run(&common, &sheaves, &out),
        Command::Optimize {
            common,
            sweep,
            out,
            shard,
            families: None,
        } => optimize::run(&common, &sweep, &out, shard.as_deref()),
        Command::Optimize {
            common,
            sweep,
            out,
            families: Some(list),
            ..
        } => optimize::run_families(&common, &sweep, &out, &list),
        Command::Merge { dirs, out, json } => merge::run(&dirs, &out, json),
        Command::Operability(args) => operability::run(&args),
        Command::Lift(args) => lift::run(&args),
        Command::Plan(args) => plan::run(&args),
        Command::Slurm { sweep } => slurm::run(&sweep),
        Command::Tune {
            common,
            sheaves,
            iterations,
        } => tune::run(&common, &sheaves, iterations),
    }
}
