//! `ahc lift` and `simulate --scenario splash|station` as a user meets them (docs/outputs.md
//! §11, docs/model.md §13.3): the files, the JSON document, the phase table, and bad input
//! named by its flag. Short records keep it fast.

mod shared;

use shared::{
    ahc, assert_same_files, assert_single_machine_result, expect, path, read_json, temp_dir,
};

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

/// A cheap lift: two stations, a short record, seven phases.
fn lift_run(out: &std::path::Path, depths: &str, extra: &[&str]) -> std::process::Output {
    let mut a = vec![
        "lift",
        "--sheaves",
        "3",
        "--depths",
        depths,
        "--duration",
        "10",
        "--out",
        path(out),
    ];
    a.extend(extra);
    ahc(&a)
}

/// `lift --shard K/N` runs its share of the phases with the whole lift's drive, period curve
/// and sea band; `ahc merge` of the shards (in any order) writes the single machine's
/// lift.json (apart from wall times), lift.csv, lift.html and figures byte for byte.
#[test]
fn lift_shards_merge_into_the_single_machine_lift() {
    let d = temp_dir("lift-shards");
    let whole = d.join("whole");
    expect(&lift_run(&whole, "100,300", &[]), 0, &[]);
    let shards: Vec<_> = (1..=3).map(|k| d.join(format!("s{k}"))).collect();
    for (k, s) in shards.iter().enumerate() {
        expect(
            &lift_run(s, "100,300", &["--shard", &format!("{}/3", k + 1)]),
            0,
            &[],
        );
    }
    let first = read_json(&shards[0].join("lift.json"));
    assert_eq!(first["phases"].as_array().unwrap().len(), 3);
    assert_eq!(first["shard"]["index"], 1);
    let all = read_json(&whole.join("lift.json"));
    assert_eq!(first["period_curve"], all["period_curve"]);
    assert!(all["shard"].is_null());
    let merged = d.join("merged");
    expect(
        &ahc(&[
            "merge",
            path(&shards[2]),
            path(&shards[0]),
            path(&shards[1]),
            "--out",
            path(&merged),
        ]),
        0,
        &[],
    );
    assert_single_machine_result(&whole, &merged, "lift.json");
    assert_same_files(
        &whole,
        &merged,
        &[
            "lift.csv",
            "lift.html",
            "plots/lift_period.svg",
            "plots/lift_amplification.svg",
            "plots/lift_tension.svg",
        ],
    );
    // Shards of another lift do not merge with these, nor does a split with one missing.
    let other = d.join("other");
    expect(&lift_run(&other, "100,200", &["--shard", "2/3"]), 0, &[]);
    let o = ahc(&[
        "merge",
        path(&shards[0]),
        path(&other),
        path(&shards[2]),
        "--out",
        path(&d.join("mixed")),
    ]);
    expect(&o, 2, &["DIR", "command_line"]);
    let o = ahc(&[
        "merge",
        path(&shards[0]),
        path(&shards[2]),
        "--out",
        path(&d.join("part")),
    ]);
    expect(&o, 2, &["shards", "missing 2/3"]);
    std::fs::remove_dir_all(&d).unwrap();
}

/// `--shard` out of range exits 2 naming the flag, before any work.
#[test]
fn a_bad_lift_shard_is_named() {
    let d = temp_dir("lift-bad-shard");
    let out = d.join("never");
    for bad in ["3/2", "0/2", "x"] {
        expect(&lift_run(&out, "100", &["--shard", bad]), 2, &["--shard"]);
    }
    assert!(!out.exists(), "bad input wrote {}", out.display());
}
