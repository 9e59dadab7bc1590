//! `ahc`: static dimensioning, simulation and reports for active heave compensated draw-works.
//! Exit codes (docs/outputs.md): 0 ok, 1 a requirement failed, 2 bad input, 3 the solver failed.

use ahc_cli::{cli, commands, failure};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    restore_default_sigpipe();
    // `--json` must shape the output even when the flags themselves are wrong.
    let json = std::env::args_os().any(|a| a == "--json");
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        Err(e) => {
            if !e.use_stderr() {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            if json {
                println!("{}", failure::error_json(&failure::clap_error(&e).into()));
            }
            let _ = e.print();
            return ExitCode::from(2);
        }
    };
    match commands::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if json && !failure::printed() {
                println!("{}", failure::error_json(&e));
            }
            ExitCode::from(failure::exit_code(&e))
        }
    }
}

/// A reader that closes the pipe early (`ahc static --json | head -c 10`) ends `ahc` quietly, as
/// it ends `cat`: Rust ignores SIGPIPE by default, so the next print would panic instead.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first in main, before any other thread exists; SIG_DFL is a valid handler.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
