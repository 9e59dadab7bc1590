//! The sweep's flags as the arguments every shard gets again: parsed flags turned back into a
//! command line, with file paths made absolute (a batch job may start elsewhere).

use crate::cli::{Common, LiftSweep, OperabilitySweep, OptimizeSweep, PlanSweep};
use anyhow::{Context, Result};
use std::path::Path;

fn absolute(p: &Path) -> Result<String> {
    Ok(std::path::absolute(p)
        .with_context(|| format!("cannot make {} absolute", p.display()))?
        .display()
        .to_string())
}

/// `--config`, `--set`, `--catalog` (not `--json`: the shards write files).
pub fn common(c: &Common) -> Result<Vec<String>> {
    let mut args = Vec::new();
    if let Some(p) = &c.config {
        args.extend(["--config".to_string(), absolute(p)?]);
    }
    for s in &c.set {
        args.extend(["--set".to_string(), s.clone()]);
    }
    if let Some(p) = &c.catalog {
        args.extend(["--catalog".to_string(), absolute(p)?]);
    }
    Ok(args)
}

/// `--sheaves`, `--space`, `--sampled`.
pub fn optimize(s: &OptimizeSweep) -> Vec<String> {
    let mut args = Vec::new();
    if let Some(n) = &s.sheaves.sheaves {
        args.extend(["--sheaves".to_string(), n.clone()]);
    }
    for (on, flag) in [(s.space, "--space"), (s.sampled, "--sampled")] {
        if on {
            args.push(flag.to_string());
        }
    }
    args
}

/// `--sheaves`, `--hs`, `--tp`, `--scatter`, `--duration`, `--sampled`.
pub fn operability(s: &OperabilitySweep) -> Result<Vec<String>> {
    let mut args = Vec::new();
    for (flag, value) in [
        ("--sheaves", &s.sheaves.sheaves),
        ("--hs", &s.hs),
        ("--tp", &s.tp),
    ] {
        if let Some(v) = value {
            args.extend([flag.to_string(), v.clone()]);
        }
    }
    if let Some(p) = &s.scatter {
        args.extend(["--scatter".to_string(), absolute(p)?]);
    }
    if let Some(d) = s.duration {
        // `{:?}` is the shortest text that reads back to the same number.
        args.extend(["--duration".to_string(), format!("{d:?}")]);
    }
    if s.sampled {
        args.push("--sampled".into());
    }
    Ok(args)
}

/// `--sheaves`, `--phases`, `--tp`, `--hs`, `--seeds`, `--duration`, `--alpha`,
/// `--planned-hours`, `--scatter`, `--sampled`, `--no-screen`, `--early-stop`, `--records`,
/// `--format`.
pub fn plan(s: &PlanSweep) -> Result<Vec<String>> {
    let mut args = vec![
        "--phases".to_string(),
        s.phases.clone(),
        "--tp".to_string(),
        s.tp.clone(),
    ];
    for (flag, value) in [("--sheaves", &s.sheaves.sheaves), ("--hs", &s.hs)] {
        if let Some(v) = value {
            args.extend([flag.to_string(), v.clone()]);
        }
    }
    if let Some(n) = s.seeds {
        args.extend(["--seeds".to_string(), n.to_string()]);
    }
    for (flag, value) in [
        ("--duration", s.duration),
        ("--planned-hours", s.planned_hours),
    ] {
        if let Some(v) = value {
            args.extend([flag.to_string(), format!("{v:?}")]);
        }
    }
    for (flag, path) in [("--alpha", &s.alpha), ("--scatter", &s.scatter)] {
        if let Some(p) = path {
            args.extend([flag.to_string(), absolute(p)?]);
        }
    }
    for (on, flag) in [
        (s.sampled, "--sampled"),
        (s.no_screen, "--no-screen"),
        (s.early_stop, "--early-stop"),
        (s.records, "--records"),
    ] {
        if on {
            args.push(flag.to_string());
        }
    }
    if s.format != crate::cli::Format::Csv {
        args.extend(["--format".to_string(), "parquet".to_string()]);
    }
    Ok(args)
}

/// `--sheaves`, `--depths`, `--duration`.
pub fn lift(s: &LiftSweep) -> Vec<String> {
    let mut args = vec!["--depths".to_string(), s.depths.clone()];
    if let Some(n) = &s.sheaves.sheaves {
        args.extend(["--sheaves".to_string(), n.clone()]);
    }
    if let Some(d) = s.duration {
        args.extend(["--duration".to_string(), format!("{d:?}")]);
    }
    args
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Cli, Command};
    use clap::Parser;

    /// Every flag survives the trip: parse, turn back into arguments, parse again.
    #[test]
    fn optimize_flags_round_trip() {
        let given = [
            "ahc",
            "optimize",
            "--config",
            "/c.toml",
            "--set",
            "heave.amplitude_m=2",
            "--set",
            "rig.sheaves=5",
            "--catalog",
            "/k.toml",
            "--sheaves",
            "3..7",
            "--space",
            "--sampled",
        ];
        let parse = |args: &[String]| match Cli::try_parse_from(args).unwrap().command {
            Command::Optimize { common, sweep, .. } => (common, sweep),
            _ => unreachable!(),
        };
        let (common, sweep) = parse(&given.map(String::from));
        let mut again = vec!["ahc".to_string(), "optimize".to_string()];
        again.extend(super::common(&common).unwrap());
        again.extend(optimize(&sweep));
        assert_eq!(parse(&again), (common, sweep));
    }

    #[test]
    fn operability_flags_round_trip() {
        let given = [
            "ahc",
            "operability",
            "--set",
            "sea.seed=3",
            "--sheaves",
            "5",
            "--hs",
            "1,2",
            "--tp",
            "6..10:2",
            "--scatter",
            "/s.csv",
            "--duration",
            "0.1",
            "--sampled",
        ];
        let parse = |args: &[String]| match Cli::try_parse_from(args).unwrap().command {
            Command::Operability(a) => (a.common, a.sweep),
            _ => unreachable!(),
        };
        let (common, sweep) = parse(&given.map(String::from));
        let mut again = vec!["ahc".to_string(), "operability".to_string()];
        again.extend(super::common(&common).unwrap());
        again.extend(operability(&sweep).unwrap());
        assert_eq!(parse(&again), (common, sweep));
    }

    #[test]
    fn plan_flags_round_trip() {
        let given = [
            "ahc",
            "plan",
            "--sheaves",
            "3",
            "--phases",
            "splash,station:2000",
            "--tp",
            "6..10:2",
            "--hs",
            "1,2",
            "--seeds",
            "7",
            "--duration",
            "600.5",
            "--alpha",
            "/a.csv",
            "--planned-hours",
            "12",
            "--scatter",
            "/s.csv",
            "--sampled",
            "--no-screen",
            "--early-stop",
            "--records",
            "--format",
            "parquet",
        ];
        let parse = |args: &[String]| match Cli::try_parse_from(args).unwrap().command {
            Command::Plan(a) => (a.common, a.sweep),
            _ => unreachable!(),
        };
        let (common, sweep) = parse(&given.map(String::from));
        let mut again = vec!["ahc".to_string(), "plan".to_string()];
        again.extend(super::common(&common).unwrap());
        again.extend(plan(&sweep).unwrap());
        assert_eq!(parse(&again), (common, sweep));
    }

    #[test]
    fn lift_flags_round_trip() {
        let given = [
            "ahc",
            "lift",
            "--config",
            "/c.toml",
            "--set",
            "sea.seed=3",
            "--sheaves",
            "3",
            "--depths",
            "100..300:100",
            "--duration",
            "60.5",
        ];
        let parse = |args: &[String]| match Cli::try_parse_from(args).unwrap().command {
            Command::Lift(a) => (a.common, a.sweep),
            _ => unreachable!(),
        };
        let (common, sweep) = parse(&given.map(String::from));
        let mut again = vec!["ahc".to_string(), "lift".to_string()];
        again.extend(super::common(&common).unwrap());
        again.extend(lift(&sweep));
        assert_eq!(parse(&again), (common, sweep));
    }
}
