//! `ahc slurm optimize --submit` on a real Slurm (`.ci/slurm-up` starts a single-node one on
//! loopback): the array of shards and the merge that waits for it give the local run's result.
//! Skipped, saying why, where no Slurm answers; `AHC_REQUIRE_SLURM=1` (set by `.ci/run`) makes
//! that a failure instead.

mod shared;

use shared::{ahc, assert_single_machine_result, expect, path, read_json, temp_dir};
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

#[test]
fn a_slurm_array_and_its_merge_give_the_local_result() {
    if let Some(why) = no_slurm() {
        assert!(
            std::env::var_os("AHC_REQUIRE_SLURM").is_none(),
            "AHC_REQUIRE_SLURM is set but {why}"
        );
        eprintln!("skipped: {why} (.ci/slurm-up starts a single-node Slurm)");
        return;
    }
    let d = temp_dir("slurm");
    let whole = d.join("whole");
    expect(
        &ahc(&["optimize", "--sheaves", "3,5,7", "--out", path(&whole)]),
        0,
        &[],
    );
    let cluster = d.join("cluster");
    let o = ahc(&[
        "slurm",
        "optimize",
        "--shards",
        "3",
        "--out",
        path(&cluster),
        "--sheaves",
        "3,5,7",
        "--time",
        "10",
        "--submit",
        "--json",
    ]);
    expect(&o, 0, &[]);
    let jobs = serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["jobs"].clone();
    assert!(jobs["array"].is_u64() && jobs["merge"].is_u64(), "{jobs}");
    let merged = cluster.join("merged");
    let start = Instant::now();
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
        "array and merge done in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    assert_single_machine_result(&whole, &merged, "optimize.json");
    let shards = read_json(&merged.join("manifest.json"))["merged_from"].clone();
    assert_eq!(shards.as_array().map(Vec::len), Some(3));
    std::fs::remove_dir_all(&d).unwrap();
}
