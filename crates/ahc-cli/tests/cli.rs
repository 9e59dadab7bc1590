//! The `ahc` binary as a user drives it: exit codes, messages, files (docs/outputs.md).

use std::path::PathBuf;
use std::process::{Command, Output};

fn ahc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ahc"))
        .args(args)
        .output()
        .expect("run ahc")
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ahc-cli-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run `args` with a config file holding `toml` and `--out` in a fresh directory `name`.
fn ahc_with_config(name: &str, toml: &str, args: &[&str]) -> Output {
    let dir = temp_dir(name);
    let cfg = dir.join("config.toml");
    std::fs::write(&cfg, toml).unwrap();
    let out = dir.join("run");
    let mut all = args.to_vec();
    all.extend([
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    ahc(&all)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Each invalid config is a different mistake; each must exit 2, name the key (and, for
/// ranges, the allowed values) and never panic.
#[test]
fn invalid_configs_exit_2_and_name_the_key() {
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "negative mass",
            "[payload]\nmass_kg = -5.0\n",
            &["payload.mass_kg", "-5", "1 <= value"],
        ),
        (
            "even sheaves",
            "[rig]\nsheaves = 4\n",
            &["rig.sheaves", "4", "odd integer"],
        ),
        (
            "zero modulus",
            "[wire]\nmodulus_pa = 0.0\n",
            &["wire.modulus_pa", "1000000000 <= value"],
        ),
        (
            "misspelled key",
            "[payload]\nmas_kg = 1.0\n",
            &["payload.mas_kg", "did you mean `payload.mass_kg`"],
        ),
        (
            "unknown section",
            "[payloud]\nmass_kg = 1.0\n",
            &["payloud", "did you mean `payload`"],
        ),
        (
            "wrong type",
            "[payload]\nmass_kg = \"heavy\"\n",
            &["payload.mass_kg", "expected float", "found string"],
        ),
        (
            "bool as number",
            "[sheave]\nlocked = 1\n",
            &["sheave.locked", "expected boolean"],
        ),
        (
            "bad method",
            "[solver]\nmethod = \"euler\"\n",
            &["solver.method", "sdirk3"],
        ),
        (
            "bore wider than sheave",
            "[sheave]\nbore_diameter_m = 0.6\n",
            &["sheave.bore_diameter_m", "outer_diameter_m"],
        ),
        (
            "floating payload",
            "[payload]\nvolume_m3 = 20.0\n",
            &["payload.volume_m3", "sink"],
        ),
        (
            "friction above 1",
            "[sheave]\nbearing_friction = 1.5\n",
            &["sheave.bearing_friction", "1.5"],
        ),
        (
            "positive seabed",
            "[seabed]\nposition_m = 3.0\n",
            &["seabed.position_m", "<= 0"],
        ),
        ("syntax", "[payload\nmass_kg = 1\n", &["not valid TOML"]),
        (
            "sheaves too many",
            "[rig]\nsheaves = 101\n",
            &["rig.sheaves", "3..=41"],
        ),
    ];
    let dir = temp_dir("bad");
    for (name, text, needles) in cases {
        let path = dir.join(format!("{}.toml", name.replace(' ', "_")));
        std::fs::write(&path, text).unwrap();
        for cmd in [
            &["static"][..],
            &["simulate", "--scenario", "static-hold", "--duration", "1"][..],
        ] {
            let mut args = cmd.to_vec();
            let out = dir.join("run");
            args.extend([
                "--config",
                path.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ]);
            if cmd[0] == "static" {
                args.truncate(args.len() - 2);
            }
            let o = ahc(&args);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{name}: {err}");
            assert!(!err.contains("panicked"), "{name}: {err}");
            for n in *needles {
                assert!(err.contains(n), "{name}: `{n}` missing in: {err}");
            }
        }
    }
}

#[test]
fn bad_flags_exit_2() {
    for args in [
        &["static", "--sheaves", "4"][..],
        &["static", "--sheaves", "3..12"],
        &["simulate", "--scenario", "static-hold", "--sheaves", "3,5"],
        &["simulate", "--scenario", "static-hold", "--duration", "-1"],
        &["simulate", "--scenario", "nonsense"],
        &["static", "--config", "/nonexistent/ahc.toml"],
    ] {
        let o = ahc(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
}

/// `--json` prints exactly one JSON document with the keys for every configuration.
#[test]
fn static_json_has_every_configuration() {
    let o = ahc(&["static", "--sheaves", "3..13", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON document");
    let configs = doc["configurations"].as_array().unwrap();
    assert_eq!(configs.len(), 6);
    for (c, n) in configs.iter().zip([3, 5, 7, 9, 11, 13]) {
        assert_eq!(c["sheaves"], n);
        assert_eq!(c["falls"], n - 1);
        for key in [
            "fall_tension_n",
            "lead_tension_n",
            "drum_torque_nm",
            "slip_limit_n",
            "slip_margin",
            "d_over_d",
            "wire_safety_factor",
        ] {
            assert!(c[key].as_f64().is_some_and(f64::is_finite), "{key} of {n}");
        }
    }
}

/// `init` writes a config that loads back to the same results as no config at all.
#[test]
fn init_round_trips_through_static() {
    let dir = temp_dir("init");
    let file = dir.join("ahc.toml");
    assert!(ahc(&["init", file.to_str().unwrap()]).status.success());
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("# payload mass m_pl [kg]"));
    assert_eq!(
        ahc(&["init", file.to_str().unwrap()]).status.code(),
        Some(2),
        "refuses to overwrite"
    );
    let with = ahc(&["static", "--json", "--config", file.to_str().unwrap()]);
    let without = ahc(&["static", "--json"]);
    assert_eq!(with.stdout, without.stdout);
}

/// static-hold writes the CSV (docs/outputs.md columns, `t_s` first, no NaN) and the summary.
#[test]
fn static_hold_writes_csv_and_summary() {
    let dir = temp_dir("hold");
    let o = ahc(&[
        "simulate",
        "--scenario",
        "static-hold",
        "--sheaves",
        "3",
        "--duration",
        "20",
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[0], "t_s");
    for col in [
        "heave_m",
        "payload_m",
        "payload_ref_m",
        "wire_tension_top_0_n",
        "wire_tension_top_3_n",
        "wire_spring_force_0_n",
        "drum_torque_nm",
        "seabed_force_n",
    ] {
        assert!(header.contains(&col), "{col}");
    }
    assert_eq!(csv.lines().count(), 1 + 2001, "header + 20 s at 10 ms");
    assert!(!csv.to_lowercase().contains("nan") && !csv.contains("inf"));
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(file, summary);
    for key in [
        "steps",
        "rhs_evaluations",
        "wall_time_s",
        "real_time_factor",
    ] {
        assert!(summary["solver"][key].is_number(), "{key}");
    }
    assert_eq!(summary["wire_tension_n"].as_array().unwrap().len(), 4);
    assert_eq!(summary["requirements"]["min_tension_ratio"]["pass"], true);
}

/// `size --json`: one document with the keys; the drive is sized for the real duty
/// (heave + lowering) and reports the paper's heave-only flow next to it.
#[test]
fn size_json_has_the_sizing_chain() {
    let o = ahc(&["size", "--sheaves", "3,7", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let c = &doc["configurations"][0];
    assert_eq!(c["sheaves"], 3);
    for path in [
        &["drum_speed_rpm"][..],
        &["gearbox", "ratio"],
        &["motor", "displacement_min_per_motor_cm3"],
        &["motor", "displacement_per_motor_cm3"],
        &["valves", "count"],
        &["valves", "nominal_flow_per_valve_l_min"],
        &["valves", "total_required_flow_l_min"],
        &["hpu", "pressure_bar"],
        &["hpu", "total_flow_l_min"],
    ] {
        let v = path.iter().fold(c, |v, k| &v[*k]);
        assert!(v.as_f64().is_some_and(f64::is_finite), "{path:?}");
    }
    // Flow ∝ speed (eq 41): heave + lowering 0.628 + 1.0 m/s against the paper's 0.628 m/s.
    let ratio = c["valves"]["total_required_flow_l_min"].as_f64().unwrap()
        / c["valves"]["total_required_flow_heave_l_min"]
            .as_f64()
            .unwrap();
    assert!((ratio / (1.628_f64 / 0.628) - 1.0).abs() < 0.01, "{ratio}");
}

/// Bad catalogue files and bad hydraulic parameters exit 2 and name the key.
#[test]
fn bad_catalogue_and_hydraulics_exit_2() {
    let dir = temp_dir("catalog");
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "--catalog",
            "negative flow",
            "[[valve]]\nname = \"v\"\nnominal_flow_l_min = -1.0\nnominal_pressure_drop_bar = 70.0\nnatural_frequency_hz = 40.0\ndamping_ratio = 0.7\ncost = 1.0\n",
            "valve[0].nominal_flow_l_min",
        ),
        (
            "--catalog",
            "efficiency above one",
            "[[motor]]\nname = \"m\"\ndisplacement_cm3 = 100.0\nmax_pressure_bar = 400.0\nmax_speed_rpm = 3000.0\nhydromechanical_efficiency = 1.2\nvolumetric_efficiency = 0.95\ninertia_kg_m2 = 0.01\ncost = 1.0\n",
            "motor[0].hydromechanical_efficiency",
        ),
        (
            "--catalog",
            "unknown list",
            "[[motors]]\nname = \"m\"\n",
            "motors",
        ),
        ("--catalog", "empty list", "hpu = []\n", "hpu"),
        (
            "--config",
            "zero displacement",
            "[motor]\ndisplacement_cm3 = 0.0\n",
            "motor.displacement_cm3",
        ),
        (
            "--config",
            "supply below tank",
            "[hpu]\nsupply_pressure_bar = 0.5\n",
            "hpu.supply_pressure_bar",
        ),
        (
            "--config",
            "no valves",
            "[valve]\ncount = 0\n",
            "valve.count",
        ),
        (
            "--config",
            "volumetric efficiency",
            "[motor]\nvolumetric_efficiency = 1.5\n",
            "motor.volumetric_efficiency",
        ),
        (
            "--config",
            "bulk modulus unit slip",
            "[motor]\nbulk_modulus_bar = -1e9\n",
            "motor.bulk_modulus_bar",
        ),
    ];
    for (flag, name, text, key) in cases {
        let path = dir.join(format!("{}.toml", name.replace(' ', "_")));
        std::fs::write(&path, text).unwrap();
        let o = ahc(&["size", "--sheaves", "3", flag, path.to_str().unwrap()]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(key), "{name}: `{key}` missing in: {err}");
        assert!(!err.contains("panicked"));
    }
}

/// drive-step writes the hydraulic columns; the hard step shows relief and cavitation acting.
#[test]
fn drive_step_csv_shows_pressures_relief_and_cavitation() {
    let dir = temp_dir("drive");
    let o = ahc(&[
        "simulate",
        "--scenario",
        "drive-step",
        "--sheaves",
        "3",
        "--command",
        "1",
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    let (relief, cav, pa) = (
        col("relief_flow_m3_s"),
        col("cavitating"),
        col("pressure_a_pa"),
    );
    for c in [
        "motor_speed_rad_s",
        "pressure_b_pa",
        "valve_command",
        "valve_stroke",
        "hpu_flow_m3_s",
        "flow_a_m3_s",
    ] {
        col(c);
    }
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert!(rows.iter().any(|r| r[relief] != 0.0), "relief never acts");
    assert!(rows.iter().any(|r| r[cav] == 1.0), "cavitation never acts");
    assert!(rows.iter().all(|r| r[pa] > 0.0 && r[pa].is_finite()));
}

/// Column `name` of a CSV file as numbers.
fn csv_columns(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// The metrics of docs/model.md §9.2 in `summary.json` are recomputed from `timeseries.csv` alone (LC1 and
/// LC2, 7 sheaves) and agree to round-off.
#[test]
fn load_case_metrics_are_recomputable_from_the_csv() {
    for scenario in ["heave", "landing"] {
        let dir = temp_dir(scenario);
        let o = ahc(&[
            "simulate",
            "--scenario",
            scenario,
            "--sheaves",
            "7",
            "--out",
            dir.to_str().unwrap(),
            "--json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let (header, rows) = csv_columns(&dir.join("timeseries.csv"));
        let col = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .unwrap_or_else(|| panic!("{name}"))
        };
        let get = |name: &str| -> Vec<f64> { rows.iter().map(|r| r[col(name)]).collect() };
        let (t, x, z) = (get("t_s"), get("payload_m"), get("heave_m"));
        let t0 = s["window_start_s"].as_f64().unwrap();
        let pp = |v: &[f64]| {
            let w: Vec<f64> = v
                .iter()
                .zip(&t)
                .filter(|(_, t)| **t >= t0 - 1e-9)
                .map(|(v, _)| *v)
                .collect();
            w.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                - w.iter().cloned().fold(f64::INFINITY, f64::min)
        };
        let eta = 1.0 - pp(&x) / pp(&z);
        let close = |a: f64, b: &serde_json::Value, what: &str| {
            let b = b.as_f64().unwrap_or_else(|| panic!("{what} missing"));
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                "{scenario} {what}: csv {a} vs summary {b}"
            );
        };
        close(
            eta,
            &s["compensation_efficiency"],
            "compensation_efficiency",
        );
        close(
            pp(&x),
            &s["payload_peak_to_peak_m"],
            "payload_peak_to_peak_m",
        );
        let wire_cols: Vec<usize> = header
            .iter()
            .enumerate()
            .filter(|(_, h)| h.starts_with("wire_tension_top_"))
            .map(|(i, _)| i)
            .collect();
        let max_wire = rows
            .iter()
            .flat_map(|r| wire_cols.iter().map(move |&i| r[i]))
            .fold(0.0, f64::max);
        let min_wire = rows
            .iter()
            .flat_map(|r| wire_cols.iter().map(move |&i| r[i]))
            .fold(f64::INFINITY, f64::min);
        close(max_wire, &s["max_wire_force_n"], "max_wire_force_n");
        close(min_wire, &s["min_wire_force_n"], "min_wire_force_n");
        close(
            get("valve_stroke")
                .iter()
                .map(|v| v.abs())
                .fold(0.0, f64::max),
            &s["max_valve_stroke"],
            "max_valve_stroke",
        );
        let (pa, pb) = (get("pressure_a_pa"), get("pressure_b_pa"));
        close(
            pa.iter()
                .zip(&pb)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max),
            &s["max_pressure_difference_pa"],
            "max_pressure_difference_pa",
        );
        close(
            get("drum_torque_nm")
                .iter()
                .map(|v| v.abs())
                .fold(0.0, f64::max),
            &s["max_drum_torque_nm"],
            "max_drum_torque_nm",
        );
        let seabed = get("seabed_force_n");
        close(
            seabed.iter().cloned().fold(0.0, f64::max),
            &s["peak_seabed_force_n"],
            "peak_seabed_force_n",
        );
        if scenario == "landing" {
            let first = seabed.iter().position(|f| *f > 0.0).expect("touches down");
            close(t[first] - 5.0, &s["lowering_time_s"], "lowering_time_s");
            // docs/model.md §9.2: the landed window opens 2 heave periods after first contact.
            close(t[first] + 20.0, &s["window_start_s"], "window_start_s");
            close(
                get("payload_velocity_m_s")[first].abs(),
                &s["landing_speed_m_s"],
                "landing_speed_m_s",
            );
        }
        assert!(
            s["requirements"]["min_tension_ratio"]["pass"]
                .as_bool()
                .unwrap()
        );
        assert!(
            dir.join("plots/payload_position.png").exists()
                && dir.join("plots/pressures.svg").exists()
        );
    }
}

/// A requirement that fails exits 1 (the run itself worked): LC2 with a 3 s lowering limit.
#[test]
fn failed_requirement_exits_1() {
    let o = ahc_with_config(
        "fail",
        "[load_cases]\nmax_lowering_time_s = 3.0\n",
        &["simulate", "--scenario", "landing", "--sheaves", "7"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("lowering_time_s"));
}

fn ahc_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_ahc"));
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run ahc")
}

/// Remove timing fields (the only ones allowed to differ between runs).
fn strip_timing(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            m.retain(|k, _| k != "wall_time_s" && k != "real_time_factor");
            m.values_mut().for_each(strip_timing);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_timing),
        _ => {}
    }
}

/// `best` is the cheapest feasible candidate, recomputed from the JSON, and every other
/// candidate says why it lost.
#[test]
fn optimize_best_is_the_cheapest_feasible_candidate() {
    let dir = temp_dir("opt");
    let o = ahc(&["optimize", "--json", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let cands = doc["candidates"].as_array().unwrap();
    assert_eq!(cands.len(), 6);
    let cheapest = cands
        .iter()
        .filter(|c| c["feasible"].as_bool().unwrap())
        .min_by(|a, b| {
            a["cost"]["total"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["cost"]["total"].as_f64().unwrap())
        })
        .expect("a feasible candidate");
    assert_eq!(&doc["best"], cheapest);
    for c in cands {
        let (m, h, t) = (
            c["cost"]["mechanical"].as_f64().unwrap(),
            c["cost"]["hydraulic"].as_f64().unwrap(),
            c["cost"]["total"].as_f64().unwrap(),
        );
        assert!((m + h - t).abs() < 1e-9);
        assert!(!c["verdict"].as_str().unwrap().is_empty());
        assert!(c["requirements"]["lc1.compensation_efficiency"]["pass"].is_boolean());
        assert!(c["requirements"]["lc2.landing_speed_m_s"]["pass"].is_boolean());
    }
}

/// Drives sized like the paper (heave only, no lowering speed) cannot lower the payload in
/// time: the optimizer rejects them, says which LC2 requirement failed by how much, and
/// exits 1 because no candidate passes.
#[test]
fn undersized_valves_are_rejected_with_the_reason() {
    let o = ahc_with_config(
        "undersized",
        "[sizing]\ninclude_lowering = false\n",
        &["optimize", "--json", "--sheaves", "7"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let c = &doc["candidates"][0];
    assert_eq!(c["feasible"], false);
    assert!(doc["best"].is_null() && doc["best_reason"].is_string());
    let verdict = c["verdict"].as_str().unwrap();
    assert!(
        verdict.starts_with("fails") && verdict.contains("lc2.") && verdict.contains("limit"),
        "{verdict}"
    );
}

/// Two runs, and runs on 1 and 2 threads, give byte-identical JSON apart from timing fields.
#[test]
fn optimize_is_deterministic_across_runs_and_threads() {
    let dir = temp_dir("det");
    let run = |threads: &str| {
        let o = ahc_env(
            &[
                "optimize",
                "--json",
                "--sheaves",
                "3,5,7",
                "--out",
                dir.to_str().unwrap(),
            ],
            &[("RAYON_NUM_THREADS", threads)],
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let mut v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        strip_timing(&mut v);
        serde_json::to_string(&v).unwrap()
    };
    let a = run("2");
    assert_eq!(a, run("2"));
    assert_eq!(a, run("1"));
}

/// The study writes a well-formed, self-contained report with every section and no NaN.
#[test]
fn study_report_is_complete() {
    let dir = temp_dir("study");
    let o = ahc(&["study", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.starts_with("<!doctype html>") && html.trim_end().ends_with("</html>"));
    for id in [
        "summary",
        "static",
        "sizing",
        "optimization",
        "lc1",
        "lc2",
        "reference",
        "model",
        "solver",
    ] {
        assert!(
            html.contains(&format!("<section id=\"{id}\">")),
            "section {id}"
        );
    }
    for tag in ["section", "table", "figure", "svg", "tr"] {
        assert_eq!(
            html.matches(&format!("<{tag}")).count(),
            html.matches(&format!("</{tag}>")).count(),
            "<{tag}> balanced"
        );
    }
    assert!(html.matches("<svg").count() >= 10, "figures inline");
    assert!(!html.contains("NaN"), "no NaN in the report");
    assert!(!html.contains("src=\"http") && !html.contains("href=\"http"));
    for f in [
        "static.json",
        "optimize.json",
        "heave/timeseries.csv",
        "landing/summary.json",
        "heave/plots/payload_position.png",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
}

/// docs/model.md §8.2: under `rig.drive = "sized"` a changed heave sizes another drive, and
/// `simulate` says which one it ran (stderr, `summary.json`, `--json`, the manifest) and that it
/// was sized for this run's heave, naming the default heave's drive.
#[test]
fn simulate_names_the_drive_it_ran() {
    let run = |name: &str, sets: &[&str]| {
        let dir = temp_dir(name);
        let out = dir.join("run");
        let mut args = vec!["simulate", "--scenario", "drive-step", "--json"];
        for s in sets {
            args.extend(["--set", s]);
        }
        args.extend(["--out", out.to_str().unwrap()]);
        let o = ahc(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let read = |f: &str| -> serde_json::Value {
            serde_json::from_str(&std::fs::read_to_string(out.join(f)).unwrap()).unwrap()
        };
        let printed: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let (summary, manifest) = (read("summary.json"), read("manifest.json"));
        assert_eq!(printed["drive"], summary["drive"]);
        assert_eq!(manifest["drive"], summary["drive"]);
        (stderr(&o), summary["drive"].clone())
    };
    let (line, drive) = run("drive-default", &[]);
    assert_eq!(drive["source"], "sized");
    assert_eq!(drive["sized_for"]["heave"], "[heave] 1 m at 0.1 Hz");
    assert_eq!(drive["sized_for"]["this_runs_heave"], false);
    for key in ["gear_ratio", "gearbox", "sheaves"] {
        assert!(drive.get(key).is_some(), "{key}: {drive}");
    }
    for part in ["valves", "motors", "hpus"] {
        assert!(drive[part]["name"].is_string() && drive[part]["count"].is_u64());
    }
    let valve = drive["valves"]["name"].as_str().unwrap();
    assert!(
        line.contains("drive: sized from the catalogue: ") && line.contains(valve),
        "{line}"
    );
    assert!(!line.contains("this run's heave"), "{line}");

    let (line, bigger) = run("drive-heave", &["heave.amplitude_m=1.5"]);
    let f = &bigger["sized_for"];
    assert_eq!(f["heave"], "[heave] 1.5 m at 0.1 Hz");
    assert_eq!(f["this_runs_heave"], true);
    assert_ne!(
        bigger["valves"], drive["valves"],
        "a larger heave needs more flow"
    );
    let other = f["default_heave_drive"].as_str().unwrap();
    assert!(other.contains(valve), "{other}");
    assert!(
        line.contains("this run's heave") && line.contains(other),
        "{line}"
    );

    let (line, config) = run("drive-config", &["rig.drive=\"config\""]);
    assert_eq!(config["source"], "config");
    assert!(config.get("sized_for").is_none() && config["valves"].get("name").is_none());
    assert_eq!(config["gear_ratio"], 23.2);
    assert!(line.contains("drive: rig.drive = \"config\""), "{line}");
}

/// `--format parquet` writes `timeseries.parquet` in place of the CSV (docs/outputs.md §4.2):
/// the manifest lists it with its digest, the summary is the CSV run's but for wall time, and
/// the file is a fraction of the CSV; a format it does not know is bad input naming the flag.
#[test]
fn simulate_writes_parquet_on_request() {
    let dir = temp_dir("parquet");
    let run = |format: &str| {
        let out = dir.join(format);
        let o = ahc(&[
            "simulate",
            "--scenario",
            "landing",
            "--quiet",
            "--format",
            format,
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{format}: {}", stderr(&o));
        let mut summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let solver = summary["solver"].as_object_mut().unwrap();
        solver.remove("wall_time_s");
        solver.remove("real_time_factor");
        (out, summary)
    };
    let (csv, csv_summary) = run("csv");
    let (parquet, parquet_summary) = run("parquet");
    assert_eq!(csv_summary, parquet_summary);
    assert!(!parquet.join("timeseries.csv").exists());
    let file = parquet.join("timeseries.parquet");
    let bytes = std::fs::read(&file).unwrap();
    assert_eq!(&bytes[..4], b"PAR1");
    assert_eq!(&bytes[bytes.len() - 4..], b"PAR1");
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(parquet.join("manifest.json")).unwrap()).unwrap();
    assert!(
        manifest["outputs"]["timeseries.parquet"]
            .as_str()
            .is_some_and(|h| h.starts_with("sha256:")),
        "{manifest}"
    );
    let csv_len = std::fs::metadata(csv.join("timeseries.csv")).unwrap().len();
    assert!(
        (bytes.len() as u64) * 5 <= csv_len,
        "{} B of Parquet against {csv_len} B of CSV",
        bytes.len()
    );
    let o = ahc(&["simulate", "--scenario", "landing", "--format", "arrow"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--format"), "{}", stderr(&o));
}
