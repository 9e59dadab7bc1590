//! `ahc operability` and the LC3 figures of `ahc simulate --scenario sea` as a user meets them
//! (docs/outputs.md §10, §7): exit codes, files, determinism across thread counts, and the
//! physics the grid must show (η_rms falls as Hs rises). Short records keep it fast.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ahc-op-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn ahc(args: &[&str], threads: Option<&str>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_ahc"));
    c.args(args);
    if let Some(n) = threads {
        c.env("RAYON_NUM_THREADS", n);
    }
    c.output().expect("run ahc")
}

fn json(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "{e}: stdout {}\nstderr {}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

fn exists(dir: &Path, files: &[&str]) {
    for f in files {
        assert!(dir.join(f).is_file(), "{} missing", dir.join(f).display());
    }
}

/// A 2 × 2 grid of 60 s records: exit 0 whatever the cells give, the same document with one
/// thread and with two (but the wall time), η_rms lower and the significant residual larger at
/// the higher Hs for each Tp, and every file written. (η_rms is a ratio: it falls with Hs where
/// the drive runs out of flow, here Hs 3 m at Tp 6 and 8 s; in the linear range, Hs 1 → 2 m at
/// Tp ≥ 8 s, it stays within 0.1 %.)
#[test]
fn a_small_grid_is_deterministic_and_shows_hs_hurting() {
    let root = temp_dir("grid");
    let run = |threads: &str| {
        let out = root.join(format!("t{threads}"));
        let o = ahc(
            &[
                "operability",
                "--hs",
                "1,3",
                "--tp",
                "6..8:2",
                "--duration",
                "60",
                "--json",
                "--out",
                out.to_str().unwrap(),
            ],
            Some(threads),
        );
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        (json(&o), out)
    };
    let (mut one, dir) = run("1");
    let (mut two, _) = run("2");
    for d in [&mut one, &mut two] {
        assert!(d["wall_time_s"].as_f64().unwrap() > 0.0);
        d.as_object_mut().unwrap().remove("wall_time_s");
    }
    assert_eq!(one, two, "thread count changed the result");
    assert_eq!(one["grid"]["hs_m"], serde_json::json!([1.0, 3.0]));
    assert_eq!(one["grid"]["tp_s"], serde_json::json!([6.0, 8.0]));
    assert_eq!(one["duration_s"], 60.0);
    assert_eq!(one["controller"], "continuous");
    let cells = one["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 4);
    let measured = |i: usize, key: &str| cells[i]["measured"][key].as_f64().unwrap();
    let eta = |i: usize| measured(i, "rms_efficiency");
    for tp in 0..2 {
        assert!(
            eta(2 + tp) < eta(tp),
            "η_rms at Hs 3 m not below 1 m, Tp index {tp}"
        );
        let res = |i| measured(i, "significant_residual_m");
        assert!(
            res(2 + tp) > res(tp),
            "residual at Hs 3 m not above 1 m, Tp index {tp}"
        );
    }
    // The written document is the printed one.
    let mut file: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("operability.json")).unwrap())
            .unwrap();
    file.as_object_mut().unwrap().remove("wall_time_s");
    assert_eq!(file, one);
    exists(
        &dir,
        &[
            "operability.csv",
            "plots/operability_eta.svg",
            "plots/operability_eta.png",
            "manifest.json",
        ],
    );
    let csv = std::fs::read_to_string(dir.join("operability.csv")).unwrap();
    assert!(csv.starts_with("hs_m,tp_s,steepness,simulated,pass,rms_efficiency,"));
    assert_eq!(csv.lines().count(), 5);
    let svg = std::fs::read_to_string(dir.join("plots/operability_eta.svg")).unwrap();
    assert!(svg.contains("@font-face") && svg.contains("peak period Tp"));
    assert!(
        svg.contains(&format!("{:.1}", 100.0 * eta(0))),
        "cell label"
    );
    let manifest: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["command"], "operability");
    assert!(manifest["seeds"]["sea.seed"].is_u64());
}

/// Bad lists, scatter files (unreadable, malformed, a cell twice), durations and a measured
/// record as the sea are bad input (exit 2) naming the flag or key, before any work.
#[test]
fn bad_grids_and_scatters_exit_2_naming_the_flag() {
    let root = temp_dir("bad");
    let bad_scatter = root.join("scatter.csv");
    std::fs::write(&bad_scatter, "hs,tp\n1,8\n").unwrap();
    let duplicate = root.join("duplicate.csv");
    std::fs::write(&duplicate, "hs_m,tp_s,probability\n1,8,0.5\n1,8,0.5\n").unwrap();
    let missing = root.join("missing.csv");
    let record = root.join("record.csv");
    std::fs::write(&record, "t_s,heave_m\n0,0\n0.1,0.1\n0.2,0.2\n").unwrap();
    let record_file = format!("sea.file={:?}", record.to_str().unwrap());
    let cases: [(&[&str], &str); 9] = [
        (&["--hs", "1,x"], "--hs"),
        (&["--hs", "25"], "--hs"),
        (&["--hs", "1..4"], "--hs"),
        (&["--tp", "1"], "--tp"),
        (&["--scatter", bad_scatter.to_str().unwrap()], "--scatter"),
        (&["--scatter", missing.to_str().unwrap()], "--scatter"),
        (
            &["--scatter", duplicate.to_str().unwrap()],
            "--scatter row 2",
        ),
        (&["--duration", "0"], "--duration"),
        // A measured record is one sea state: the grid refuses it instead of running JONSWAP.
        (
            &["--set", "sea.kind=\"time-series\"", "--set", &record_file],
            "sea.kind",
        ),
    ];
    for (args, flag) in cases {
        let out = root.join("out");
        let mut all = vec!["operability", "--json", "--out", out.to_str().unwrap()];
        all.extend(args);
        let o = ahc(&all, None);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = json(&o);
        assert_eq!(e["error"]["key"], flag, "{args:?}: {e}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(flag),
            "{args:?}: the message names {flag}"
        );
        assert!(!out.exists(), "{args:?}: wrote before checking");
    }
}

/// With a scatter diagram the document carries each cell's probability and the operability.
#[test]
fn a_scatter_gives_the_operability_in_percent() {
    let root = temp_dir("scatter");
    let scatter = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/seas/example-scatter.csv"
    );
    let out = root.join("out");
    let o = ahc(
        &[
            "operability",
            "--scatter",
            scatter,
            "--hs",
            "1",
            "--tp",
            "8",
            "--duration",
            "30",
            "--json",
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(0));
    let d = json(&o);
    let cell = &d["cells"][0];
    let p = cell["probability"].as_f64().unwrap();
    assert!((p - 0.1159).abs() < 1e-9, "{p}");
    let want = if cell["pass"].as_bool().unwrap() {
        100.0 * p
    } else {
        0.0
    };
    assert!((d["operability_percent"].as_f64().unwrap() - want).abs() < 1e-9);
}

/// LC3 writes its own figures and the spectrum next to the common ones.
#[test]
fn the_sea_scenario_writes_its_spectrum_and_histogram() {
    let dir = temp_dir("sea");
    let o = ahc(
        &[
            "simulate",
            "--scenario",
            "sea",
            "--set",
            "sea.kind=jonswap",
            "--duration",
            "200",
            "--out",
            dir.to_str().unwrap(),
        ],
        None,
    );
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let mut files = vec!["spectrum.csv".to_string()];
    for f in [
        "heave_spectrum",
        "residual_histogram",
        "payload_position",
        "payload_position_zoom",
        "payload_residual",
    ] {
        files.push(format!("plots/{f}.svg"));
        files.push(format!("plots/{f}.png"));
    }
    exists(&dir, &files.iter().map(String::as_str).collect::<Vec<_>>());
    let csv = std::fs::read_to_string(dir.join("spectrum.csv")).unwrap();
    assert!(csv.starts_with("omega_rad_s,realized_m2_s_rad,target_m2_s_rad\n"));
    assert!(csv.lines().count() > 100);
    let svg = std::fs::read_to_string(dir.join("plots/heave_spectrum.svg")).unwrap();
    assert!(
        svg.contains("LC3 sea, AHC on (JONSWAP Hs 2.5 m, Tp 8 s)"),
        "title"
    );
    let hist = std::fs::read_to_string(dir.join("plots/residual_histogram.svg")).unwrap();
    assert!(hist.contains("significant residual"));
    // The tail beyond 4σ, a few samples in a thousand, shows on a log axis.
    assert!(hist.contains("share of the record [%], log"));
}
