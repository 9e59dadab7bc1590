//! `ahc optimize --families` and the compensator's bad input (docs/model.md §15): exit codes
//! and the side-by-side document.

mod shared;

use serde_json::Value;
use shared::{ahc, temp_dir};

/// Bad input exits 2 naming key, value and range: an unknown family or one twice, a stroke shorter than the
/// design heave, a gas exponent outside [1, 1.4], a payload the largest catalogue cylinder
/// cannot carry.
#[test]
fn bad_compensator_input_exits_2_naming_key_value_and_range() {
    let out = temp_dir("bad");
    let out = out.to_str().unwrap();
    let cases: [(&[&str], &[&str]); 5] = [
        (
            &["optimize", "--families", "active,foo", "--out", out],
            &["--families", "\"foo\"", "active, passive, semi-active"],
        ),
        (
            &[
                "optimize",
                "--families",
                "passive,active,passive",
                "--out",
                out,
            ],
            &["--families", "\"passive\" twice", "each at most once"],
        ),
        (
            &[
                "simulate",
                "--scenario",
                "heave",
                "--set",
                "compensator.kind=\"passive\"",
                "--set",
                "compensator.stroke_m=1.5",
                "--out",
                out,
            ],
            &["compensator.stroke_m", "1.5", ">= the design heave"],
        ),
        (
            &[
                "simulate",
                "--scenario",
                "heave",
                "--set",
                "compensator.gas_exponent=1.6",
                "--out",
                out,
            ],
            &["compensator.gas_exponent", "1.6", "1 <= value <= 1.4"],
        ),
        (
            &[
                "simulate",
                "--scenario",
                "heave",
                "--sheaves",
                "13",
                "--set",
                "compensator.kind=\"passive\"",
                "--set",
                "payload.mass_kg=900000",
                "--set",
                "wire.min_breaking_load_n=1e8",
                "--set",
                "rig.drive=\"config\"",
                "--out",
                out,
            ],
            &["payload.mass_kg", "900000", "largest cylinder"],
        ),
    ];
    for (args, needles) in cases {
        let o = ahc(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{n}` missing from {err}");
        }
    }
}

/// Two families on 7 sheaves: the active one passes and wins, the passive one is cheaper over
/// its life and fails LC1; families.json holds both with their life-cycle costs, and
/// families.html names both, marks the winner, says why the passive one fails and shows the
/// efficiency figure; the last line names the page.
#[test]
fn families_json_and_page_put_the_families_side_by_side() {
    let out = temp_dir("two");
    let o = ahc(&[
        "optimize",
        "--families",
        "active,passive",
        "--sheaves",
        "7",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let doc: Value =
        serde_json::from_slice(&std::fs::read(out.join("families.json")).unwrap()).unwrap();
    let c = doc["candidates"].as_array().unwrap();
    assert_eq!(c.len(), 2);
    assert_eq!(
        (c[0]["family"].as_str(), c[1]["family"].as_str()),
        (Some("active"), Some("passive"))
    );
    assert_eq!(doc["best"], 0);
    let total = |i: usize| c[i]["life_cycle"]["total"].as_f64().unwrap();
    assert!(total(1) < total(0));
    assert_eq!(c[1]["feasible"], false);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("life-cycle cost") && stdout.contains("LC1 peak [kW]"),
        "{stdout}"
    );
    let page = out.join("families.html");
    let last = stdout.lines().last().unwrap_or_default();
    assert!(last.ends_with(&page.display().to_string()), "{last}");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.starts_with("<!doctype html>") && html.trim_end().ends_with("</html>"));
    for needle in [
        "<th>active ★</th>",
        "<th>passive</th>",
        "Winner: active, 7 sheaves",
        "<b>passive, 7 sheaves</b>: LC1 compensation efficiency",
        "life-cycle cost",
        "LC1 peak [kW]",
        "compensator.spring_period_s",
        "cost.discount_rate",
        "<img src=\"plots/families_efficiency.svg\"",
        "ca. 85 % when the heave is above ~4 m",
        "<img src=\"plots/families_efficiency_band.svg\"",
        "LC1 η [%] at heave period",
    ] {
        assert!(
            html.contains(needle),
            "`{needle}` missing from families.html"
        );
    }
    assert!(out.join("plots/families_efficiency.svg").is_file());
    assert!(out.join("plots/families_efficiency_band.svg").is_file());
    let band = doc["efficiency_by_period"]["points"].as_array().unwrap();
    assert_eq!(band.len(), 2 * ahc::design::families::PERIODS_S.len());
    for tag in ["table", "figure", "ul", "p"] {
        let opened =
            html.matches(&format!("<{tag}>")).count() + html.matches(&format!("<{tag} ")).count();
        assert_eq!(
            opened,
            html.matches(&format!("</{tag}>")).count(),
            "<{tag}> balanced"
        );
    }
    assert!(!html.contains("NaN") && !html.contains("src=\"http"));
}
