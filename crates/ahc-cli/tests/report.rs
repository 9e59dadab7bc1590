//! `report.html` as its reader meets it: every value comes from the runs it describes (the
//! Inputs table against the study's manifest and the chosen design's own files).

use ahc::design::catalog::Catalog;
use serde_json::Value;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// One study (the default config and sheave counts) for every test of this file.
fn study() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("ahc-report-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = Command::new(env!("CARGO_BIN_EXE_ahc"))
            .args(["study", "--quiet", "--out", dir.to_str().unwrap()])
            .output()
            .expect("run ahc");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        dir
    })
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&read(path)).unwrap()
}

/// A row of the Inputs table: its class and its value and meaning cells.
struct Row {
    class: String,
    value: String,
    meaning: String,
}

/// The Inputs table by key.
fn inputs(html: &str) -> HashMap<String, Row> {
    let at = html.find("<section id=\"inputs\">").expect("an Inputs section");
    let section = &html[at..];
    let section = &section[..section.find("</section>").unwrap()];
    section
        .split("<tr class=\"")
        .skip(1)
        .map(|row| {
            let class = row[..row.find('"').unwrap()].to_string();
            let cells: Vec<&str> = row
                .split("<td>")
                .skip(1)
                .map(|c| &c[..c.find("</td>").unwrap()])
                .collect();
            assert_eq!(cells.len(), 3, "key, value, meaning: {row}");
            (
                cells[0].to_string(),
                Row {
                    class,
                    value: cells[1].to_string(),
                    meaning: cells[2].to_string(),
                },
            )
        })
        .collect()
}

fn number(row: &Row) -> f64 {
    row.value
        .parse()
        .unwrap_or_else(|_| panic!("not a number: {}", row.value))
}

/// The config value of `key` (`section.name`) in a manifest as the Inputs table writes it.
fn config_value(manifest: &Value, key: &str) -> Value {
    let (section, name) = key.split_once('.').unwrap();
    manifest["config"][section][name].clone()
}

fn same(cell: &str, v: &Value) -> bool {
    match v {
        Value::String(s) => cell == s,
        Value::Number(n) => cell.parse::<f64>().ok() == n.as_f64(),
        other => cell == other.to_string(),
    }
}

/// The Inputs table shows the chosen design's runs: its sheave count and the catalogue drive
/// the manifest records for it (gearbox, motors, valves, HPUs), the gains its LC1 derived, and
/// for every value that differs from the manifest's config the config's value beside it.
#[test]
fn inputs_are_the_chosen_designs_runs() {
    let dir = study();
    let html = read(&dir.join("report.html"));
    let rows = inputs(&html);
    let manifest = json(&dir.join("manifest.json"));
    let best = &json(&dir.join("optimize.json"))["best"];
    let n = best["sheaves"].as_u64().expect("a chosen design");
    let used = &manifest["catalogue"]["used"][format!("{n} sheaves")];
    let catalog = Catalog::embedded();
    let name = |v: &Value| v.as_str().unwrap().to_string();
    let gearbox = catalog
        .gearbox
        .iter()
        .find(|g| g.name == name(&used["gearbox"]))
        .expect("the manifest's gearbox");
    let motor = catalog
        .motor
        .iter()
        .find(|m| m.name == name(&used["motor"]["name"]))
        .expect("the manifest's motor");
    let valve = catalog
        .valve
        .iter()
        .find(|v| v.name == name(&used["valve"]["name"]))
        .expect("the manifest's valve");
    let count = |v: &Value| v["count"].as_u64().unwrap() as f64;

    assert_eq!(number(&rows["rig.sheaves"]), n as f64);
    assert_eq!(number(&rows["gearbox.ratio"]), gearbox.ratio);
    assert_eq!(number(&rows["motor.count"]), count(&used["motor"]));
    assert_eq!(
        number(&rows["motor.displacement_cm3"]),
        motor.displacement_cm3
    );
    assert_eq!(number(&rows["valve.count"]), count(&used["valve"]));
    assert_eq!(
        number(&rows["valve.nominal_flow_l_min"]),
        valve.nominal_flow_l_min
    );
    assert_eq!(number(&rows["hpu.count"]), count(&used["hpu"]));

    // The chosen design's own run directories agree.
    let lc1 = json(&dir.join("heave/summary.json"));
    assert_eq!(lc1["sheaves"].as_u64(), Some(n));
    assert_eq!(json(&dir.join("landing/summary.json"))["sheaves"].as_u64(), Some(n));
    let derived = [
        "position_gain_1_s",
        "speed_loop_gain",
        "speed_integral_time_s",
    ];
    for g in derived {
        let row = &rows[&format!("controller.{g}")];
        let want = lc1["gains"][g].as_f64().unwrap();
        assert!(
            (number(row) - want).abs() <= 1e-3 * want.abs(),
            "controller.{g}: {} in the table, {want} in LC1",
            row.value
        );
        assert_eq!(row.class, "changed", "controller.{g} is marked derived");
    }

    // Every value that is not the config's says so and names the config's.
    let mut changed = 0;
    for (key, row) in &rows {
        if derived.iter().any(|g| *key == format!("controller.{g}")) {
            continue;
        }
        let config = config_value(&manifest, key);
        if same(&row.value, &config) {
            assert_eq!(row.class, "", "{key} equals the config but is marked");
        } else {
            changed += 1;
            assert_eq!(row.class, "changed", "{key} differs from the config");
            let shown = config.as_str().map_or(config.to_string(), str::to_string);
            assert!(
                row.meaning.ends_with(&format!("(config: {shown})"))
                    || row.meaning.ends_with(&format!("(config: {shown}.0)")),
                "{key}: {} lacks the config's {shown}",
                row.meaning
            );
        }
    }
    // The default config's rig.sheaves (7) and Table 2 drive are not the chosen design's.
    assert!(changed >= 6, "{changed} values differ from the config");
}
