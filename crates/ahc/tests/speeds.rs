//! Measured speeds live in docs/perf.md, each with the machine and the date; the README and the
//! other pages state none as a fact that would hold on any host (a wall time, "N× real time",
//! "in a few seconds"), they link there. This test fails on such a phrase outside perf.md and
//! the changelog (whose entries are dated and give ratios between builds run in turn).

use std::fs;
use std::path::Path;

/// Phrases that state a speed or a duration of work as if it held anywhere.
fn speed_claims(line: &str) -> Vec<String> {
    let lower = line.to_lowercase();
    let mut found = Vec::new();
    for phrase in [
        "s wall",
        "ms wall",
        "few seconds",
        "within seconds",
        "in seconds",
        "few minutes",
        "times faster",
        "times slower",
        "x real time",
        "× real time",
        "x faster",
        "× faster",
        "x slower",
        "× slower",
    ] {
        let mut rest = lower.as_str();
        while let Some(at) = rest.find(phrase) {
            let before = rest[..at].trim_end();
            // A number right before the phrase, or a vague amount of time.
            let numbered = before.ends_with(|c: char| c.is_ascii_digit())
                || before.ends_with('–')
                || phrase.contains("second")
                || phrase.contains("minute");
            // "K times faster than real time" is `--speed K`'s definition, not a measurement.
            if numbered && !(phrase == "times faster" && before.ends_with(" k")) {
                found.push(phrase.to_string());
            }
            rest = &rest[at + phrase.len()..];
        }
    }
    found
}

#[test]
fn speeds_are_stated_in_perf_md_only() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut pages = vec![root.join("README.md")];
    for entry in fs::read_dir(root.join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") && !path.ends_with("perf.md") {
            pages.push(path);
        }
    }
    let mut offending = Vec::new();
    for page in &pages {
        let text = fs::read_to_string(page).unwrap();
        for (n, line) in text.lines().enumerate() {
            for claim in speed_claims(line) {
                offending.push(format!("{}:{}: `{claim}`: {line}", page.display(), n + 1));
            }
        }
    }
    assert!(
        offending.is_empty(),
        "speeds outside docs/perf.md (state them there, with machine and date, and link):\n{}",
        offending.join("\n")
    );
}

/// The scan finds what it must and leaves the definitions alone.
#[test]
fn the_scan_tells_claims_from_definitions() {
    assert_eq!(speed_claims("Study in 6.75 s wall"), ["s wall"]);
    assert_eq!(speed_claims("runs at 44× real time"), ["× real time"]);
    assert_eq!(
        speed_claims("with one command in a few seconds"),
        ["few seconds"]
    );
    assert_eq!(
        speed_claims("2–3 times faster than before"),
        ["times faster"]
    );
    assert!(speed_claims("paces the ticks K times faster than real time").is_empty());
    assert!(speed_claims("the drum turns faster and the drive needs more flow").is_empty());
    assert!(speed_claims("sheave counts × drums × gear ratios").is_empty());
}
