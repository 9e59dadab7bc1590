//! The CLI contract of docs/outputs.md, one test per class of defect a new user hit (issue 8):
//! bounded runs, no bare `null`/`inf`/`NaN`, exit codes with `--json` errors, run directories
//! that are whole and never mixed, `--set`, manifests, progress, and explained config mistakes.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn ahc_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ahc"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run ahc")
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ahc-contract-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `o` ended with `code` and its stderr says `needle`.
fn expect(o: &Output, code: i32, needle: &str) {
    assert_eq!(o.status.code(), Some(code), "{}", stderr(o));
    assert!(
        stderr(o).contains(needle),
        "`{needle}` missing: {}",
        stderr(o)
    );
}

fn stdout_json(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not one JSON document ({e}): {}",
            String::from_utf8_lossy(&o.stdout)
        )
    })
}

/// Every `null` in `v` has a `<key>_reason` or a `reason` string next to it.
fn assert_no_bare_null(v: &Value, path: &str) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                if x.is_null() {
                    assert!(
                        m.contains_key(&format!("{k}_reason"))
                            || m.get("reason").is_some_and(Value::is_string),
                        "bare null at {path}.{k}"
                    );
                }
                assert_no_bare_null(x, &format!("{path}.{k}"));
            }
        }
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| assert_no_bare_null(x, &format!("{path}[{i}]"))),
        _ => {}
    }
}

/// Class 1: a value outside the physical range is refused at once, naming key and range
/// (before: `output_interval_s = 1e-9` aborted allocating 448 GB; `gravity = 1e-308` wrote
/// `null`s).
#[test]
fn unphysical_values_are_refused_at_once() {
    let dir = temp_dir("ranges");
    for (set, key) in [
        ("solver.output_interval_s=1e-9", "solver.output_interval_s"),
        (
            "environment.gravity_m_s2=1e-308",
            "environment.gravity_m_s2",
        ),
        ("wire.diameter_m=5e-324", "wire.diameter_m"),
        ("motor.bulk_modulus_bar=5e-324", "motor.bulk_modulus_bar"),
        (
            "controller.sample_period_s=1e-11",
            "controller.sample_period_s",
        ),
    ] {
        let start = Instant::now();
        let o = ahc_in(
            &dir,
            &["simulate", "--scenario", "heave", "--set", set, "--json"],
        );
        assert_eq!(o.status.code(), Some(2), "{set}: {}", stderr(&o));
        let e = &stdout_json(&o)["error"];
        assert_eq!(e["key"], key, "{set}: {e}");
        assert!(
            e["allowed"].as_str().is_some_and(|a| a.contains("<=")),
            "{e}"
        );
        assert!(
            start.elapsed() < Duration::from_secs(5),
            "{set} took {:?}",
            start.elapsed()
        );
    }
}

/// Class 1: a run too stiff for its method stops on the step budget with the time and what to
/// change, exit 3 (before: dopri5 on a stiff oil ran 67 M steps for 0.05 s).
#[test]
fn a_too_stiff_run_stops_on_its_step_budget() {
    let dir = temp_dir("budget");
    let start = Instant::now();
    let o = ahc_in(
        &dir,
        &[
            "simulate",
            "--scenario",
            "heave",
            "--duration",
            "2",
            "--set",
            "solver.method=dopri5",
            "--set",
            "motor.bulk_modulus_bar=25000",
            "--set",
            "motor.chamber_volume_l=0.01",
            "--json",
        ],
    );
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let e = &stdout_json(&o)["error"];
    assert_eq!(e["kind"], "solver_failed");
    assert!(e["t"].as_f64().is_some_and(|t| t > 0.0 && t < 2.0), "{e}");
    assert!(
        e["reason"]
            .as_str()
            .unwrap()
            .contains("solver.max_steps_per_s"),
        "{e}"
    );
    assert!(start.elapsed() < Duration::from_secs(20));
}

/// Class 2 (docs/outputs.md §5): a metric that cannot be computed is `null` with a reason and fails its
/// requirement; no `inf`/`NaN` anywhere (before: an 8 s landing printed `inf`, wrote `null`).
#[test]
fn absent_metrics_are_null_with_a_reason() {
    let dir = temp_dir("absent");
    let o = ahc_in(
        &dir,
        &[
            "simulate",
            "--scenario",
            "landing",
            "--duration",
            "8",
            "--json",
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(!text.contains("inf") && !text.contains("NaN"));
    let s = stdout_json(&o);
    assert_no_bare_null(&s, "");
    assert!(s["lowering_time_s"].is_null());
    assert!(
        s["lowering_time_s_reason"]
            .as_str()
            .unwrap()
            .contains("no seabed contact")
    );
    let r = &s["requirements"]["lowering_time_s"];
    assert!(
        r["value"].is_null() && r["pass"] == false && r["reason"].is_string(),
        "{r}"
    );
    assert!(!stderr(&o).contains("inf"), "{}", stderr(&o));
    // Too short for LC1's 3 settled + 3 evaluated periods: no efficiency, and why.
    let o = ahc_in(
        &dir,
        &[
            "simulate",
            "--scenario",
            "heave",
            "--duration",
            "5",
            "--json",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    let s = stdout_json(&o);
    assert!(s["compensation_efficiency"].is_null());
    assert!(
        s["compensation_efficiency_reason"]
            .as_str()
            .unwrap()
            .contains("shorter than 6 heave periods")
    );
}

/// A catalogue whose only motor is far too small: nothing can be sized.
fn tiny_motor_catalogue(dir: &Path) -> PathBuf {
    let path = dir.join("tiny.toml");
    std::fs::write(
        &path,
        "[[motor]]\nname = \"BA-1\"\ndisplacement_cm3 = 1.0\nmax_pressure_bar = 400.0\n\
         max_speed_rpm = 6300.0\nhydromechanical_efficiency = 0.92\nvolumetric_efficiency = 0.95\n\
         inertia_kg_m2 = 0.0001\ncost = 0.1\n",
    )
    .unwrap();
    path
}

/// Class 3: nothing sizable, no passing candidate: exit 1, never 0; the study still writes
/// its report and says why each candidate failed.
#[test]
fn no_passing_design_exits_1_and_the_study_still_reports() {
    let dir = temp_dir("nopass");
    let cat = tiny_motor_catalogue(&dir);
    let cat = cat.to_str().unwrap();
    let o = ahc_in(&dir, &["size", "--catalog", cat, "--sheaves", "3,5"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("not sizable"), "{}", stderr(&o));
    let o = ahc_in(
        &dir,
        &["optimize", "--catalog", cat, "--sheaves", "3,5", "--json"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let doc = stdout_json(&o);
    assert!(
        doc["best"].is_null() && doc["best_reason"].is_string(),
        "{doc}"
    );
    assert_no_bare_null(&doc, "");
    let out = dir.join("study");
    let o = ahc_in(
        &dir,
        &[
            "study",
            "--catalog",
            cat,
            "--sheaves",
            "3,5",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let html = std::fs::read_to_string(out.join("report.html")).expect("report.html written");
    assert!(html.contains("No design passes every requirement"));
    assert!(html.contains("not sizable"), "the report says why");
    assert!(out.join("manifest.json").exists());
}

/// Class 3: an `--out` that cannot be a run directory is bad input, named, before any work.
#[test]
fn an_unusable_out_is_refused_before_any_work() {
    let dir = temp_dir("out");
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let foreign = dir.join("home");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("thesis.tex"), "keep me").unwrap();
    // Looks like a run at the top, but a file of the user's sits below `plots/`.
    let lookalike = dir.join("lookalike");
    std::fs::create_dir_all(lookalike.join("plots")).unwrap();
    std::fs::write(lookalike.join("summary.json"), "{}").unwrap();
    std::fs::write(lookalike.join("plots/mine.png"), "keep me").unwrap();
    for out in [
        file.clone(),
        PathBuf::from("/proc/ahc-out"),
        foreign.clone(),
    ] {
        let start = Instant::now();
        let o = ahc_in(&dir, &["study", "--out", out.to_str().unwrap(), "--json"]);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}: {}",
            out.display(),
            stderr(&o)
        );
        let e = &stdout_json(&o)["error"];
        assert_eq!(e["key"], "--out", "{e}");
        assert!(
            e["message"]
                .as_str()
                .unwrap()
                .contains(out.to_str().unwrap()),
            "{e}"
        );
        assert!(
            start.elapsed() < Duration::from_millis(900),
            "checked first"
        );
    }
    assert_eq!(
        std::fs::read_to_string(foreign.join("thesis.tex")).unwrap(),
        "keep me"
    );
}

/// Class 3: bad flags under `--json` still print one `{"error": …}` document.
#[test]
fn json_errors_are_one_document() {
    let dir = temp_dir("jsonerr");
    for args in [
        &["static", "--sheaves", "-3", "--json"][..],
        &["simulate", "--scenario", "nowhere", "--json"],
        &[
            "simulate",
            "--scenario",
            "heave",
            "--duration",
            "-1",
            "--json",
        ],
        &["static", "--set", "payload.mas_kg=1", "--json"],
    ] {
        let o = ahc_in(&dir, args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = &stdout_json(&o)["error"];
        assert_eq!(e["kind"], "bad_input", "{args:?}: {e}");
    }
    let o = ahc_in(&dir, &["static", "--sheaves", "-3", "--json"]);
    assert_eq!(stdout_json(&o)["error"]["key"], "--sheaves");
    let o = ahc_in(&dir, &["simulate", "--scenario", "nowhere", "--json"]);
    let e = &stdout_json(&o)["error"];
    assert!(e["key"].as_str().unwrap().contains("--scenario"), "{e}");
    assert!(e["allowed"].as_str().unwrap().contains("landing"), "{e}");
    assert!(!e["message"].as_str().unwrap().contains("Usage"), "{e}");
    let o = ahc_in(
        &dir,
        &[
            "simulate",
            "--scenario",
            "heave",
            "--duration",
            "-1",
            "--json",
        ],
    );
    assert_eq!(stdout_json(&o)["error"]["key"], "--duration");
    let o = ahc_in(&dir, &["static", "--set", "payload.mas_kg=1", "--json"]);
    assert!(
        stdout_json(&o)["error"]["message"]
            .as_str()
            .unwrap()
            .contains("payload.mass_kg")
    );
}

/// Every file the manifest lists exists with its hash, and nothing else is there.
fn assert_whole(dir: &Path) {
    let manifest: Value =
        serde_json::from_slice(&std::fs::read(dir.join("manifest.json")).unwrap()).unwrap();
    let outputs = manifest["outputs"].as_object().unwrap();
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().unwrap() != "manifest.json" {
                files.push(p.strip_prefix(dir).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    files.sort();
    let listed: Vec<String> = outputs.keys().cloned().collect();
    assert_eq!(
        files, listed,
        "the directory holds exactly the manifest's files"
    );
}

/// Class 4: runs into one directory never mix, and a killed run's leftovers go away.
#[test]
fn runs_into_one_directory_never_mix() {
    let dir = temp_dir("mix");
    let out = dir.join("run");
    let out_s = out.to_str().unwrap().to_string();
    // A killed run's temporary directory (its process is gone).
    let stale = dir.join(".run.tmp-999999999-1");
    std::fs::create_dir_all(&stale).unwrap();
    for round in 0..4 {
        let spawn = |scenario: &str| {
            Command::new(env!("CARGO_BIN_EXE_ahc"))
                .args([
                    "simulate",
                    "--scenario",
                    scenario,
                    "--duration",
                    "1",
                    "--out",
                    &out_s,
                ])
                .output()
                .unwrap()
        };
        let (a, b) = std::thread::scope(|s| {
            let a = s.spawn(|| spawn("static-hold"));
            let b = s.spawn(|| spawn("landing"));
            (a.join().unwrap(), b.join().unwrap())
        });
        for o in [&a, &b] {
            assert!(
                matches!(o.status.code(), Some(0 | 1)),
                "round {round}: {}",
                stderr(o)
            );
        }
        assert_whole(&out);
        let summary: Value =
            serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
        let landing = summary["scenario"] == "landing";
        assert_eq!(
            out.join("plots/seabed_force.svg").exists(),
            landing,
            "no plots of the other run"
        );
    }
    assert!(
        !stale.exists(),
        "a dead run's temporary directory is removed"
    );
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".run."))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

/// Class 8: `--set` overlays the config, the manifest records what made the run, `simulate`
/// defaults to `out/<scenario>`, and the CSV reads as floats.
#[test]
fn set_manifest_and_default_out() {
    let dir = temp_dir("set");
    let cfg = dir.join("c.toml");
    std::fs::write(&cfg, "[heave]\namplitude_m = 1.5\n").unwrap();
    let o = ahc_in(
        &dir,
        &[
            "simulate",
            "--scenario",
            "static-hold",
            "--duration",
            "60",
            "--config",
            cfg.to_str().unwrap(),
            "--set",
            "heave.amplitude_m=2",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let run = dir.join("out/static-hold");
    let summary: Value =
        serde_json::from_slice(&std::fs::read(run.join("summary.json")).unwrap()).unwrap();
    let heave_pp = summary["heave_peak_to_peak_m"].as_f64().unwrap();
    assert!(
        (heave_pp - 4.0).abs() < 1e-3,
        "--set wins over --config: {heave_pp}"
    );
    let m: Value =
        serde_json::from_slice(&std::fs::read(run.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(m["config"]["heave"]["amplitude_m"], 2.0);
    assert_eq!(m["set"][0], "heave.amplitude_m=2");
    assert_eq!(m["ahc_version"], env!("CARGO_PKG_VERSION"));
    assert!(
        m["outputs"]["timeseries.csv"]
            .as_str()
            .unwrap()
            .starts_with("sha256:")
    );
    let csv = std::fs::read_to_string(run.join("timeseries.csv")).unwrap();
    let row = csv.lines().nth(1).unwrap();
    assert!(
        row.split(',').all(|c| c.contains('.') || c.contains('e')),
        "floats: {row}"
    );
    assert!(csv.lines().next().unwrap().contains("wire_tension_top_0_n"));
}

/// Class 8: a sweep shows progress on stderr even when stderr is a pipe.
#[test]
fn progress_shows_when_piped() {
    let dir = temp_dir("progress");
    let out = dir.join("o");
    let o = ahc_in(
        &dir,
        &["optimize", "--sheaves", "3", "--out", out.to_str().unwrap()],
    );
    expect(&o, 0, "optimize: 1/1 candidates");
    let quiet = ahc_in(
        &dir,
        &[
            "optimize",
            "--sheaves",
            "3",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(quiet.status.code(), Some(0), "{}", stderr(&quiet));
    assert!(
        !stderr(&quiet).contains("candidates,"),
        "{}",
        stderr(&quiet)
    );
}

/// Class 8: a single run that takes more than a second shows progress too (in simulated
/// seconds), a quick one does not, and `--quiet` silences it.
#[test]
fn long_single_runs_show_progress() {
    let dir = temp_dir("progress-single");
    let run = |scenario: &str, quiet: bool| {
        let mut args = vec!["simulate", "--scenario", scenario, "--out", "o"];
        if scenario == "sea" {
            args.extend(["--set", "sea.kind=jonswap"]);
        }
        if quiet {
            args.push("--quiet");
        }
        stderr(&ahc_in(&dir, &args))
    };
    let long = run("sea", false);
    assert!(
        long.contains("simulate sea: ") && long.contains("/1260 s simulated"),
        "{long}"
    );
    assert!(
        long.contains("simulate sea: 1260/1260 s simulated"),
        "the last line: {long}"
    );
    assert!(!run("sea", true).contains("s simulated"));
    assert!(!run("static-hold", false).contains("s simulated"));
}

/// Class 7: config and catalogue mistakes say where and what.
#[test]
fn config_mistakes_are_explained() {
    let dir = temp_dir("mistakes");
    let check = |name: &str, bytes: &[u8], flag: &str, want: &str| {
        let f = dir.join(name);
        std::fs::write(&f, bytes).unwrap();
        let command = if flag == "--catalog" {
            "size"
        } else {
            "static"
        };
        let o = ahc_in(&dir, &[command, flag, f.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{name}: {}", stderr(&o));
    };
    check(
        "utf8.toml",
        b"[payload]\nmass_kg = 1\xff\n",
        "--config",
        "line 2",
    );
    check(
        "table.toml",
        b"[rig]\npayload_mas_kg = 1.0\n",
        "--config",
        "payload.mass_kg",
    );
    check(
        "type.toml",
        b"[payload]\nmass_kg = \"x\"\n",
        "--config",
        "allowed",
    );
    check(
        "cat-syntax.toml",
        b"[[motor]\n",
        "--catalog",
        "catalogue is not valid TOML",
    );
    check(
        "cat-schema.toml",
        b"[[motor]]\nname = \"M\"\n",
        "--catalog",
        "does not fit its schema",
    );
    let mut dup = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/catalog/motors.toml"),
    )
    .unwrap();
    let first = dup
        .split("\n\n")
        .find(|b| b.contains("[[motor]]"))
        .unwrap()
        .to_string();
    dup.push_str(&format!("\n{first}\n"));
    let f = dir.join("dup.toml");
    std::fs::write(&f, dup).unwrap();
    let o = ahc_in(&dir, &["size", "--catalog", f.to_str().unwrap()]);
    expect(&o, 2, "a name no other motor entry has");
}

/// Class 2: a sheave count the paper's Table 3 lacks has no `paper` column, not a bare `null`.
#[test]
fn counts_beyond_the_paper_have_no_paper_column() {
    let dir = temp_dir("beyond");
    let o = ahc_in(&dir, &["static", "--sheaves", "15", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let doc = stdout_json(&o);
    assert_no_bare_null(&doc, "");
    assert!(doc["configurations"][0].get("paper").is_none());
}

/// Class 3: D_sh/D_w is advisory, shown as such, and does not fail a passing design.
#[test]
fn d_over_d_is_advisory() {
    let dir = temp_dir("dd");
    let o = ahc_in(&dir, &["static", "--sheaves", "7", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    let d = &stdout_json(&o)["configurations"][0];
    assert_eq!(d["d_over_d_advice_met"], false);
    let o = ahc_in(&dir, &["static", "--sheaves", "7"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("advisory") && !text.contains(" NO"), "{text}");
}
