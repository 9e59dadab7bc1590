//! `ahc slurm optimize|operability --submit` on a real Slurm (`.ci/slurm-up` starts a
//! single-node one on loopback): the array of shards and the merge that waits for it give the
//! local run's result.
//! Skipped, saying why, where no Slurm answers; `AHC_REQUIRE_SLURM=1` (set by `.ci/run`) makes
//! that a failure instead.

mod shared;

use shared::{
    OPERABILITY_FILES, ahc, assert_same_files, assert_single_machine_result, expect, path,
    read_json, small_grid, temp_dir,
};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// Why no Slurm can take jobs here, if none can.
fn no_slurm() -> Option<String> {
    match Command::new("sinfo").args(["-h", "-o", "%a"]).output() {
        Err(e) => Some(format!("sinfo not found ({e})")),
        Ok(o) if !o.status.success() => Some(format!(
            "sinfo failed: {}",
            String::from_utf8_lossy(&o.stderr).trim()
        )),
        Ok(o) if !String::from_utf8_lossy(&o.stdout).contains("up") => {
            Some("no partition is up".into())
        }
        Ok(_) => None,
    }
}

/// `ahc slurm <sweep> --shards 3 --submit` into `cluster`; returns the job ids.
fn submit(cluster: &Path, sweep: &[String]) -> serde_json::Value {
    let mut args = vec!["slurm".to_string(), sweep[0].clone()];
    args.extend(
        [
            "--shards",
            "3",
            "--out",
            path(cluster),
            "--time",
            "10",
            "--submit",
            "--json",
        ]
        .map(String::from),
    );
    args.extend(sweep[1..].iter().cloned());
    let o = ahc(&args.iter().map(String::as_str).collect::<Vec<_>>());
    expect(&o, 0, &[]);
    let jobs = serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["jobs"].clone();
    assert!(jobs["array"].is_u64() && jobs["merge"].is_u64(), "{jobs}");
    jobs
}

/// Wait (at most 300 s) until the merge job has written `cluster/merged`.
fn wait_for_merge(cluster: &Path, jobs: &serde_json::Value, start: Instant) -> PathBuf {
    let merged = cluster.join("merged");
    while !merged.join("manifest.json").exists() {
        if start.elapsed() > Duration::from_secs(300) {
            let logs: Vec<String> = std::fs::read_dir(cluster.join("logs"))
                .unwrap()
                .filter_map(|e| std::fs::read_to_string(e.ok()?.path()).ok())
                .collect();
            panic!(
                "no merged result after 300 s (jobs {jobs}); logs:\n{}",
                logs.join("\n")
            );
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    eprintln!(
        "{}: array and merge done {:.1} s after submission",
        cluster.display(),
        start.elapsed().as_secs_f64()
    );
    merged
}

#[test]
fn slurm_arrays_and_their_merges_give_the_local_results() {
    if let Some(why) = no_slurm() {
        assert!(
            std::env::var_os("AHC_REQUIRE_SLURM").is_none(),
            "AHC_REQUIRE_SLURM is set but {why}"
        );
        eprintln!("skipped: {why} (.ci/slurm-up starts a single-node Slurm)");
        return;
    }
    let d = temp_dir("slurm");
    let optimize: Vec<String> = ["optimize", "--sheaves", "3,5,7"]
        .map(String::from)
        .to_vec();
    let mut operability = vec!["operability".to_string()];
    operability.extend(small_grid());
    let start = Instant::now();
    let submitted: Vec<_> = [&optimize, &operability]
        .iter()
        .map(|sweep| {
            let cluster = d.join(format!("cluster-{}", sweep[0]));
            let jobs = submit(&cluster, sweep);
            (cluster, jobs)
        })
        .collect();
    // The local runs while the cluster works.
    for sweep in [&optimize, &operability] {
        let mut args = sweep.clone();
        args.extend([
            "--out".into(),
            path(&d.join(format!("whole-{}", sweep[0]))).into(),
        ]);
        expect(
            &ahc(&args.iter().map(String::as_str).collect::<Vec<_>>()),
            0,
            &[],
        );
    }
    for (cluster, jobs) in &submitted {
        let merged = wait_for_merge(cluster, jobs, start);
        let sweep = cluster
            .file_name()
            .unwrap()
            .to_str()
            .unwrap()
            .trim_start_matches("cluster-");
        let whole = d.join(format!("whole-{sweep}"));
        assert_single_machine_result(&whole, &merged, &format!("{sweep}.json"));
        if sweep == "operability" {
            assert_same_files(&whole, &merged, &OPERABILITY_FILES);
        }
        let shards = read_json(&merged.join("manifest.json"))["merged_from"].clone();
        assert_eq!(shards.as_array().map(Vec::len), Some(3));
    }
    std::fs::remove_dir_all(&d).unwrap();
}
