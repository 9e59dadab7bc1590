//! What the shard, merge and Slurm tests share: running ahc, fresh directories, and the check
//! that a merged directory is the single machine's result.

#![allow(dead_code)] // each test binary uses its own part

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn ahc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ahc"))
        .args(args)
        .output()
        .expect("run ahc")
}

pub fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ahc-shards-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `o` exited with `code`; its stderr names every one of `needles`.
pub fn expect(o: &Output, code: i32, needles: &[&str]) {
    assert_eq!(o.status.code(), Some(code), "{}", stderr(o));
    for n in needles {
        assert!(stderr(o).contains(n), "`{n}` missing: {}", stderr(o));
    }
}

pub fn read_json(p: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
}

/// The text of `file` with every `wall_time_s` value and the `real_time_factor` from it
/// replaced by 0.
fn without_wall_times(file: &Path) -> String {
    let text = std::fs::read_to_string(file).unwrap();
    text.lines()
        .map(|l| {
            for key in ["\"wall_time_s\": ", "\"real_time_factor\": "] {
                if let Some(at) = l.find(key) {
                    let rest = &l[at + key.len()..];
                    let comma = if rest.ends_with(',') { "," } else { "" };
                    return format!("{}{key}0{comma}", &l[..at]);
                }
            }
            l.to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// `merged` holds the single machine's `file` byte for byte apart from wall times, and its
/// manifest the same inputs (ahc version, command, config, set, catalogue and its entries, seeds).
pub fn assert_single_machine_result(whole: &Path, merged: &Path, file: &str) {
    assert_eq!(
        without_wall_times(&whole.join(file)),
        without_wall_times(&merged.join(file)),
        "{file} of {} differs from {}",
        merged.display(),
        whole.display()
    );
    let (a, b) = (
        read_json(&whole.join("manifest.json")),
        read_json(&merged.join("manifest.json")),
    );
    for key in [
        "ahc_version",
        "command",
        "config",
        "config_file",
        "set",
        "catalogue",
        "seeds",
    ] {
        assert_eq!(a[key], b[key], "manifest {key}");
    }
    assert!(b["shard"].is_null());
    assert!(b["outputs"][file].is_string());
}

/// The sea-state grid of the operability tests: 4 cells, one too steep to run (Hs 3 m at
/// Tp 4 s), 30 s records, weighted by the example scatter diagram.
pub fn small_grid() -> Vec<String> {
    let scatter = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/seas/example-scatter.csv"
    );
    [
        "--hs",
        "1,3",
        "--tp",
        "4,9",
        "--duration",
        "30",
        "--scatter",
        scatter,
    ]
    .map(String::from)
    .to_vec()
}

/// `files` of `merged` equal those of `whole` byte for byte.
pub fn assert_same_files(whole: &Path, merged: &Path, files: &[&str]) {
    for f in files {
        assert!(
            std::fs::read(whole.join(f)).unwrap() == std::fs::read(merged.join(f)).unwrap(),
            "{f} of {} differs from {}",
            merged.display(),
            whole.display()
        );
    }
}

/// The files of an operability run besides its document.
pub const OPERABILITY_FILES: [&str; 3] = [
    "operability.csv",
    "plots/operability_eta.svg",
    "plots/operability_eta.png",
];
