//! `report.html` as its reader meets it: every value comes from the runs it describes (the
//! Inputs table against the study's manifest and the chosen design's own files), and the page
//! reads at 600, 1200 and 1920 px — by its layout rules, and, where Chromium is installed
//! (`AHC_REQUIRE_CHROMIUM=1` makes it required, as in CI), as Chromium renders it.

use ahc::design::catalog::Catalog;
use ahc_io::plots;
use ahc_io::report::layout;
use serde_json::Value;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// Smallest figure text a reader gets [CSS px].
const MIN_TEXT_PX: f64 = 11.0;
/// The widths the report is checked at [px].
const WIDTHS: [u32; 3] = [600, 1200, 1920];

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
    let at = html
        .find("<section id=\"inputs\">")
        .expect("an Inputs section");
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
        other => serde_json::from_str::<Value>(cell).ok().as_ref() == Some(other),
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
    assert_eq!(
        json(&dir.join("landing/summary.json"))["sheaves"].as_u64(),
        Some(n)
    );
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

/// The font size every `<text>` of the report's inline SVGs is drawn at [px of the canvas]:
/// plotters writes `font-size` as the pixel size / 1.24 (see plots::font_css).
fn svg_text_px(html: &str) -> Vec<u32> {
    html.split("font-size=\"")
        .skip(1)
        .map(|s| {
            let size: f64 = s[..s.find('"').unwrap()].parse().unwrap();
            (size * 1.24).round() as u32
        })
        .collect()
}

/// The page's rules keep it readable: a viewport meta, figures one per row until two fit at the
/// width whose smallest text still reads at 11 px, wide tables in their own scroll box.
#[test]
fn layout_rules_keep_the_report_readable() {
    let html = read(&study().join("report.html"));
    assert!(
        html.contains("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">")
    );
    assert!(html.contains(".grid{display:grid;grid-template-columns:minmax(0,1fr)"));
    assert!(html.contains(&format!(
        "@media (min-width:{}rem){{.grid{{grid-template-columns:repeat(2,minmax(0,1fr))}}}}",
        layout::TWO_COLUMNS_REM
    )));
    assert!(html.contains(&format!("min-width:{}rem", layout::FIGURE_MIN_REM)));
    // Every table sits in its scroll box.
    assert_eq!(
        html.matches("<table>").count(),
        html.matches("<div class=\"scroll\"><table>").count()
    );

    let smallest = svg_text_px(&html).into_iter().min().expect("figure text");
    assert!(
        smallest >= plots::LABEL_PX - 1,
        "smallest figure text {smallest} px"
    );
    let canvas = f64::from(plots::SIZE.0);
    // At any common width, not only the three checked by Chromium.
    for w in (320..=2560).step_by(8) {
        let shown = layout::figure_px(f64::from(w));
        let em = plots::em_of(smallest) * shown / canvas;
        assert!(
            em >= MIN_TEXT_PX,
            "at {w} px a figure is {shown:.0} px wide: its {smallest} px text reads at {em:.1} px"
        );
    }
    // The one-per-row figure of a 600 px screen fits it: no sideways scroll there.
    assert!(layout::figure_px(600.0) <= 600.0 - 2.0 * layout::NARROW_PAD_REM * 16.0 + 0.01);
}

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|b| {
            Command::new(b)
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
        })
}

/// What Chromium measures of the page at `width`: page scroll width and window width, the
/// sizing table's scroll width and box width, and the smallest figure text as displayed
/// (font-size × the SVG's display scale, before the font's size-adjust) [CSS px].
fn measure(browser: &str, page: &Path, width: u32) -> [f64; 5] {
    let script = "<script>(function(){\
        var min=1e9;document.querySelectorAll('figure svg').forEach(function(s){\
        var k=s.getBoundingClientRect().width/s.viewBox.baseVal.width;\
        s.querySelectorAll('text').forEach(function(t){\
        min=Math.min(min,parseFloat(getComputedStyle(t).fontSize)*k);});});\
        var z=document.querySelector('#sizing .scroll');\
        document.body.setAttribute('data-measured',[document.documentElement.scrollWidth,\
        window.innerWidth,z.scrollWidth,z.clientWidth,min].join(' '));})()</script></body>";
    let probe = page.with_file_name(format!("probe-{width}.html"));
    std::fs::write(&probe, read(page).replace("</body>", script)).unwrap();
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            &format!("--window-size={width},1200"),
            "--dump-dom",
        ])
        .arg(format!("file://{}", probe.display()))
        .output()
        .expect("run chromium");
    let dom = String::from_utf8_lossy(&out.stdout);
    let at = dom
        .find("data-measured=\"")
        .unwrap_or_else(|| panic!("no measurement: {}", String::from_utf8_lossy(&out.stderr)))
        + 15;
    let v: Vec<f64> = dom[at..at + dom[at..].find('"').unwrap()]
        .split(' ')
        .map(|x| x.parse().unwrap())
        .collect();
    [v[0], v[1], v[2], v[3], v[4]]
}

/// As Chromium renders it: no page-wide sideways scroll, the sizing table whole from 1200 px
/// on, and figure text ≥ 11 px, at 600, 1200 and 1920 px.
#[test]
fn chromium_renders_the_report_readable_at_three_widths() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("AHC_REQUIRE_CHROMIUM").is_none(),
            "AHC_REQUIRE_CHROMIUM is set but no chromium runs"
        );
        eprintln!("skipped: no chromium on PATH");
        return;
    };
    let page = study().join("report.html");
    let html = read(&page);
    // The size-adjust of the figures' font (plots::font_css) scales its glyphs.
    let adjust: f64 = {
        let at = html.find("size-adjust:").unwrap() + 12;
        html[at..at + html[at..].find('%').unwrap()]
            .parse::<f64>()
            .unwrap()
    } / 100.0;
    for w in WIDTHS {
        let [page_w, window_w, table_w, box_w, text] = measure(browser, &page, w);
        assert!(
            page_w <= window_w,
            "{w} px: the page scrolls sideways ({page_w} > {window_w})"
        );
        if w >= 1200 {
            assert!(
                table_w <= box_w,
                "{w} px: the sizing table is cut ({table_w} > {box_w})"
            );
        }
        assert!(
            text * adjust >= MIN_TEXT_PX,
            "{w} px: figure text at {:.1} px",
            text * adjust
        );
    }
}
