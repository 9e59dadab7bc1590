//! `ahc export-fmu` (docs/interfaces.md §2): the archive it writes, and bad input as exit 2.

use std::process::Command;

fn ahc(args: &[&str]) -> (i32, serde_json::Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_ahc"))
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    let doc = serde_json::from_slice(&out.stdout).unwrap_or_else(|_| {
        panic!(
            "stdout: {}\nstderr: {}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )
    });
    (out.status.code().unwrap(), doc)
}

#[test]
fn export_writes_an_fmu_with_its_four_parts() {
    let dir = std::env::temp_dir().join(format!("ahc-export-{}", std::process::id()));
    let fmu = dir.join("rig.fmu");
    let path = fmu.to_str().unwrap();
    let (code, doc) = ahc(&["export-fmu", "--sheaves", "5", "--out", path]);
    assert_eq!(code, 0, "{doc}");
    assert_eq!(doc["sheaves"], 5);
    assert_eq!(doc["continuous_states"], 2 * (5 + 2) + 5 + 1);
    let bytes = std::fs::read(&fmu).unwrap();
    assert_eq!(&bytes[..2], b"PK");
    let text = String::from_utf8_lossy(&bytes);
    for part in [
        "modelDescription.xml",
        "binaries/linux64/ahc.so",
        "documentation/index.html",
        "resources/config.toml",
    ] {
        assert!(text.contains(part), "{part} missing");
    }
    // A second export replaces the first.
    assert_eq!(ahc(&["export-fmu", "--out", path]).0, 0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_exits_2_naming_key_value_and_range() {
    let (code, doc) = ahc(&[
        "export-fmu",
        "--set",
        "payload.mass_kg=1e9",
        "--out",
        "/tmp/never.fmu",
    ]);
    assert_eq!(code, 2);
    assert_eq!(doc["error"]["key"], "payload.mass_kg");
    assert_eq!(doc["error"]["allowed"], "1 <= value <= 1000000");
    let (code, doc) = ahc(&["export-fmu", "--out", "/tmp/ahc-model.zip"]);
    assert_eq!(code, 2);
    assert_eq!(doc["error"]["key"], "--out");
    let (code, doc) = ahc(&[
        "export-fmu",
        "--set",
        "sea.kind=\"time-series\"",
        "--set",
        "sea.file=\"x.csv\"",
        "--out",
        "/tmp/never.fmu",
    ]);
    assert_eq!(code, 2, "{doc}");
    assert!(!std::path::Path::new("/tmp/never.fmu").exists());
}
