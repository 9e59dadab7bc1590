//! `ahc slurm optimize|operability|plan|lift …`: a sweep as a Slurm job array of shards and a merge job that waits
//! for it (docs/interfaces.md, "Cluster"). Writes the scripts into `--out` (a run directory
//! with its manifest); `--submit` submits them with sbatch.

mod pass;
mod script;
mod submit;

use crate::cli::{Common, SlurmFlags, SlurmSweep};
use ahc_io::Error;
use ahc_io::manifest::manifest;
use ahc_io::{RunDir, write_atomic};
use anyhow::{Context, Result};
use script::{ARRAY, Job, LOGS, MERGE, MERGED, SUBMIT};
use serde_json::json;

pub fn run(sweep: &SlurmSweep) -> Result<()> {
    match sweep {
        SlurmSweep::Optimize {
            common,
            sweep,
            slurm,
        } => {
            // The shards' inputs are checked here, before anything is written or submitted.
            let inputs = super::optimize::Inputs::of(common, sweep)?;
            let mut args = pass::common(common)?;
            args.extend(pass::optimize(sweep));
            write(
                common,
                &inputs.params,
                "optimize",
                args,
                inputs.candidates(None),
                slurm,
            )
        }
        SlurmSweep::Operability {
            common,
            sweep,
            slurm,
        } => {
            let inputs = super::operability::Inputs::of(common, sweep)?;
            let mut args = pass::common(common)?;
            args.extend(pass::operability(sweep)?);
            write(
                common,
                &inputs.params,
                "operability",
                args,
                inputs.cells(),
                slurm,
            )
        }
        SlurmSweep::Plan {
            common,
            sweep,
            slurm,
        } => {
            let inputs = super::plan::Inputs::of(common, sweep)?;
            let mut args = pass::common(common)?;
            args.extend(pass::plan(sweep)?);
            write(common, &inputs.params, "plan", args, inputs.cells(), slurm)
        }
        SlurmSweep::Lift {
            common,
            sweep,
            slurm,
        } => {
            let inputs = super::lift::Inputs::of(common, sweep)?;
            let mut args = pass::common(common)?;
            args.extend(pass::lift(sweep));
            write(common, &inputs.params, "lift", args, inputs.phases(), slurm)
        }
    }
}

/// Check the Slurm flags, write the scripts, and submit them when asked.
fn write(
    common: &Common,
    params: &ahc::params::Params,
    sweep: &str,
    args: Vec<String>,
    points: usize,
    slurm: &SlurmFlags,
) -> Result<()> {
    check(slurm, points)?;
    let dir = RunDir::prepare(&slurm.out)?;
    let job = Job {
        exe: std::env::current_exe().context("cannot find the ahc binary's path")?,
        sweep: sweep.into(),
        args,
        shards: slurm.shards,
        dir: std::path::absolute(&slurm.out)?,
        partition: slurm.partition.clone(),
        time: slurm.time.clone(),
        cpus_per_task: slurm.cpus_per_task,
    };
    std::fs::create_dir_all(dir.path().join(LOGS))?;
    for (name, text) in [
        (ARRAY, job.array()),
        (MERGE, job.merge()),
        (SUBMIT, job.submit()),
    ] {
        let file = dir.path().join(name);
        write_atomic(&file, text.as_bytes())?;
        executable(&file)?;
    }
    let mut m = manifest(
        &format!("slurm {sweep}"),
        &common.sources(),
        params,
        json!({}),
    );
    m["slurm"] = json!({
        "shards": slurm.shards,
        "points": points,
        "partition": slurm.partition.as_deref().unwrap_or("(the cluster's default)"),
        "time": slurm.time.as_deref().unwrap_or("(the partition's default)"),
        "cpus_per_task": slurm.cpus_per_task,
    });
    dir.commit(m)?;
    let jobs = if slurm.submit {
        Some(submit::submit(&job.dir.join(ARRAY), &job.dir.join(MERGE))?)
    } else {
        None
    };
    report(&job, jobs, common.json)
}

fn report(job: &Job, jobs: Option<(u64, u64)>, json: bool) -> Result<()> {
    let at = |name: &str| job.dir.join(name).display().to_string();
    if json {
        let mut doc = json!({
            "dir": job.dir.display().to_string(),
            "shards": job.shards,
            "scripts": { "array": at(ARRAY), "merge": at(MERGE), "submit": at(SUBMIT) },
            "merged": at(MERGED),
        });
        if let Some((array, merge)) = jobs {
            doc["jobs"] = json!({ "array": array, "merge": merge });
        }
        return crate::failure::print_json(&doc);
    }
    match jobs {
        Some((array, merge)) => println!(
            "submitted array job {array} ({} shards) and merge job {merge} (afterok:{array}); \
             the result goes to {}",
            job.shards,
            at(MERGED)
        ),
        None => println!(
            "wrote {}, {} and {}; submit with {}",
            at(ARRAY),
            at(MERGE),
            at(SUBMIT),
            at(SUBMIT)
        ),
    }
    Ok(())
}

/// The scripts run as programs.
fn executable(file: &std::path::Path) -> Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(file, std::fs::Permissions::from_mode(0o755))?;
    }
    let _ = file;
    Ok(())
}

/// The flags sbatch reads from `#SBATCH` lines word by word: no whitespace, a time sbatch
/// takes, no more shards than points.
fn check(slurm: &SlurmFlags, points: usize) -> Result<()> {
    if slurm.shards as usize > points {
        return Err(Error::bad_value(
            "--shards",
            slurm.shards,
            format!("1..={points} (the sweep has {points} points)"),
        )
        .into());
    }
    let out = slurm.out.display().to_string();
    if out.chars().any(|c| c.is_whitespace() || c == '%') {
        return Err(Error::bad_value(
            "--out",
            format!("\"{out}\""),
            "a path without whitespace or % (sbatch reads it from #SBATCH lines)",
        )
        .into());
    }
    if let Some(p) = &slurm.partition {
        let ok = !p.is_empty()
            && p.chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.,".contains(c));
        if !ok {
            return Err(Error::bad_value(
                "--partition",
                format!("\"{p}\""),
                "partition names: letters, digits, - _ . (a comma between several)",
            )
            .into());
        }
    }
    if let Some(t) = &slurm.time
        && !slurm_time(t)
    {
        return Err(Error::bad_value(
            "--time",
            format!("\"{t}\""),
            "a Slurm time: M, M:S, H:M:S, D-H, D-H:M or D-H:M:S (e.g. 30, 2:00:00, 1-12)",
        )
        .into());
    }
    Ok(())
}

/// Whether `t` is one of sbatch's time forms (minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S).
fn slurm_time(t: &str) -> bool {
    let numbers = |s: &str| {
        let parts: Vec<&str> = s.split(':').collect();
        parts
            .iter()
            .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_digit()))
            .then_some(parts.len())
    };
    match t.split_once('-') {
        Some((days, rest)) => numbers(days) == Some(1) && matches!(numbers(rest), Some(1..=3)),
        None => matches!(numbers(t), Some(1..=3)),
    }
}

#[cfg(test)]
mod tests {
    use super::slurm_time;

    #[test]
    fn times_in_the_forms_sbatch_takes() {
        for ok in ["30", "30:00", "2:00:00", "1-12", "1-12:30", "1-12:30:00"] {
            assert!(slurm_time(ok), "{ok}");
        }
        for bad in ["", "1h", "1-", "-5", "1:2:3:4", "1-2-3", "a:b", "1-1:2:3:4"] {
            assert!(!slurm_time(bad), "{bad}");
        }
    }
}
