//! `ahc lift` and `simulate --scenario splash|station` as a user meets them (docs/outputs.md
//! §11, docs/model.md §13.3): the files, the JSON document, the phase table, and bad input
//! named by its flag. Short records keep it fast.

mod shared;

use shared::{ahc, expect, path, read_json, temp_dir};

/// A short lift writes every file it promises; `lift.csv` has one row per phase and feedback
/// with the columns of docs/outputs.md §11, and `--json` prints the document it wrote.
#[test]
fn a_lift_writes_its_files_and_prints_its_table() {
    let dir = temp_dir("lift");
    let out = dir.join("lift");
    let o = ahc(&[
        "lift",
        "--sheaves",
        "3",
        "--depths",
        "200",
        "--duration",
        "10",
        "--out",
        path(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", shared::stderr(&o));
    let table = String::from_utf8_lossy(&o.stdout);
    for phase in ["in-air", "splash", "station 200 m", "landing"] {
        assert!(table.contains(phase), "{phase} missing: {table}");
    }
    for f in [
        "lift.json",
        "lift.csv",
        "lift.html",
        "manifest.json",
        "plots/lift_period.svg",
        "plots/lift_amplification.png",
        "plots/lift_tension.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let doc = read_json(&out.join("lift.json"));
    assert_eq!(doc["phases"].as_array().unwrap().len(), 5);
    assert_eq!(doc["phases"][3]["feedback"], "payload");
    let csv = std::fs::read_to_string(out.join("lift.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("phase,feedback,line_length_m,elements,natural_period_s"));
    assert!(header.ends_with("contact_speed_m_s,pass,failing"));
    assert_eq!(lines.count(), 5);
    assert!(!csv.contains("-0.0,"), "negative zero in {csv}");
}

/// Bad input: a station at the seabed, a station list that is not numbers, a record of zero
/// seconds — each exits 2 naming the flag before any work.
#[test]
fn bad_lift_flags_are_named() {
    let dir = temp_dir("lift-bad");
    let out = dir.join("lift");
    let o = ahc(&["lift", "--depths", "3000", "--out", path(&out)]);
    expect(&o, 2, &["--depths", "environment.water_depth_m"]);
    let o = ahc(&["lift", "--depths", "deep", "--out", path(&out)]);
    expect(&o, 2, &["--depths"]);
    let o = ahc(&["lift", "--duration", "0", "--out", path(&out)]);
    expect(&o, 2, &["--duration"]);
    assert!(!out.exists(), "bad input wrote {}", out.display());
}

/// `simulate --scenario station` holds the payload on the line for its depth and reports the
/// line's metrics; `splash` lowers it through the surface.
#[test]
fn station_and_splash_simulate_on_the_lift_line() {
    let dir = temp_dir("station");
    for (scenario, extra) in [
        (
            "station",
            ["lift.station_depth_m=300", "load_cases.sea_duration_s=30"],
        ),
        (
            "splash",
            ["lift.splash_speed_m_s=1", "load_cases.sea_settling_s=10"],
        ),
    ] {
        let out = dir.join(scenario);
        let o = ahc(&[
            "simulate",
            "--scenario",
            scenario,
            "--sheaves",
            "3",
            "--set",
            extra[0],
            "--set",
            extra[1],
            "--out",
            path(&out),
        ]);
        assert!(
            matches!(o.status.code(), Some(0 | 1)),
            "{}",
            shared::stderr(&o)
        );
        let s = read_json(&out.join("summary.json"));
        assert!(s["line"]["payload_tension_n"]["min"].as_f64().unwrap() > 0.0);
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(text.contains("lift line"), "{text}");
    }
}
