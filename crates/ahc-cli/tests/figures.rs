//! Figures and report as a reader meets them: every run writes its plots, titles name the run,
//! what went wrong is marked, numbers are in display units, and the SVGs carry their font.

use std::path::{Path, PathBuf};
use std::process::Command;

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ahc-fig-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run `ahc ARGS --out DIR` in a fresh directory and return it (the exit code is not checked:
/// a run that fails a requirement still writes its figures).
fn run(name: &str, args: &[&str]) -> PathBuf {
    let dir = temp_dir(name);
    let out = Command::new(env!("CARGO_BIN_EXE_ahc"))
        .args(args)
        .args(["--out", dir.to_str().unwrap()])
        .output()
        .expect("run ahc");
    assert!(
        out.status.code().is_some_and(|c| c <= 1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The text of every `<text>` element of an SVG.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// Ticks and labels read cleanly: no "-0", no "47000.0".
fn assert_clean_text(svg: &str, what: &str) {
    for t in texts(svg) {
        assert!(t != "-0", "{what}: tick \"-0\"");
        assert!(!t.ends_with(".0"), "{what}: needless decimal in {t:?}");
    }
}

fn assert_embedded_font(svg: &str, what: &str) {
    assert!(
        svg.contains("@font-face") && svg.contains("base64,"),
        "{what}: SVG without its font"
    );
}

#[test]
fn static_hold_writes_its_figures() {
    let dir = run(
        "static-hold",
        &["simulate", "--scenario", "static-hold", "--duration", "30"],
    );
    for name in ["payload_position", "wire_forces", "drum_torque"] {
        for ext in ["svg", "png"] {
            let f = dir.join("plots").join(format!("{name}.{ext}"));
            assert!(f.is_file(), "missing {}", f.display());
        }
    }
    let wires = read(&dir.join("plots/wire_forces.svg"));
    assert!(wires.contains("Static hold"), "title names the run");
    assert!(wires.contains("force [kN]"), "wire forces in kN");
    assert_embedded_font(&wires, "wire_forces");
    assert_clean_text(&wires, "static-hold wire_forces");
}

#[test]
fn drive_step_figures_name_the_run_and_mark_what_went_wrong() {
    let dir = run("drive-step", &["simulate", "--scenario", "drive-step"]);
    let plots = dir.join("plots");
    assert!(
        !plots.join("payload_residual.svg").exists(),
        "no LC1 ±10 mm band on a drive step"
    );
    let pressures = read(&plots.join("pressures.svg"));
    for want in ["Drive step", "relief ±280 bar", "relief open", "cavitating"] {
        assert!(pressures.contains(want), "pressures lack {want:?}");
    }
    assert!(!pressures.contains("with AHC") && !pressures.contains("AHC on"));
    let wires = read(&plots.join("wire_forces.svg"));
    for want in ["slack (0 kN)", "a section slack"] {
        assert!(wires.contains(want), "wire forces lack {want:?}");
    }
    for name in ["pressures", "wire_forces", "valve_stroke", "motor_speed"] {
        let svg = read(&plots.join(format!("{name}.svg")));
        assert_clean_text(&svg, name);
        assert_embedded_font(&svg, name);
    }
}

#[test]
fn report_speaks_in_display_units_and_says_what_it_was_computed_from() {
    let dir = run("study", &["study"]);
    let html = read(&dir.join("report.html"));
    assert!(html.contains(&format!("ahc {}", env!("CARGO_PKG_VERSION"))));
    assert!(
        !html.contains("max_pressure_difference_pa<"),
        "raw key as a name"
    );
    assert!(html.contains("load pressure |p_A − p_B| (below relief)"));
    assert!(html.contains(" bar</td>") && html.contains(" kN</td>") && html.contains(" %</td>"));
    assert!(html.contains("paper mech.") && html.contains("paper hydr."));
    assert!(html.contains("<section id=\"inputs\">") && html.contains("motor.relief_pressure_bar"));
    assert!(html.contains("LC1 heave, AHC on: relative valve stroke"));
    assert!(html.contains("overflow-x:auto"), "wide tables scroll");
    // The font travels once in the page head, not once per inline figure.
    assert_eq!(html.matches("@font-face").count(), 1);
}

/// LC2's figures mark first contact (the summary's touchdown time) and the seabed force its
/// limit; LC1's drum-held payload lies wide and pale under the rig heave, which stays on top.
#[test]
fn load_case_figures_mark_contact_and_limits_and_keep_the_heave_visible() {
    let dir = run("landing", &["simulate", "--scenario", "landing"]);
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.join("summary.json"))).unwrap();
    let touchdown = summary["touchdown_time_s"].as_f64().expect("a touchdown");
    let contact = format!("first contact {touchdown:.2} s");
    let zoom = read(&dir.join("plots/touchdown_zoom.svg"));
    assert!(zoom.contains(&contact), "touchdown zoom lacks {contact:?}");
    let force = read(&dir.join("plots/seabed_force.svg"));
    let limit = summary["requirements"]["peak_seabed_force_n"]["limit"]
        .as_f64()
        .unwrap();
    // (SVG text escapes the apostrophe of "payload's".)
    let want = format!("submerged weight {:.2} kN", limit / 1e3);
    assert!(force.contains(&want), "seabed force lacks {want:?}");
    assert!(force.contains(&contact));

    let dir = run("heave", &["simulate", "--scenario", "heave"]);
    let pos = read(&dir.join("plots/payload_position.svg"));
    // The drum-held payload (wide, pale red) is drawn before the heave's dark line.
    let held = pos
        .find("opacity=\"0.35\" stroke=\"#D62728\" stroke-width=\"7\"")
        .expect("the drum-held payload wide and pale");
    let heave = pos
        .find("opacity=\"1\" stroke=\"#3C3C3C\" stroke-width=\"2\"")
        .expect("the rig heave as a dark line");
    assert!(
        held < heave,
        "the heave is drawn under the drum-held payload"
    );
}
