//! Every citation of the project's own docs in the code names a section that exists: a
//! `docs/<page>.md §n` (or `§n.m`, a range `§n–m`, a list `§n, §m`) needs the page and a heading
//! numbered so (`## n.` or `### n.m`), so a reader who follows it lands where the code says.

use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    files_with(dir, &["rs"], out);
}

/// Files under `dir` whose extension is one of `extensions`, build output left out.
fn files_with(dir: &Path, extensions: &[&str], out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "target") {
                files_with(&path, extensions, out);
            }
        } else if path
            .extension()
            .is_some_and(|e| extensions.iter().any(|x| e == *x))
        {
            out.push(path);
        }
    }
}

/// The code cites only what a user has: no design notes kept outside the repository (the
/// project's specification or design document, by section or by name), in the Rust, Python
/// and stub files of every crate.
#[test]
fn no_citation_names_a_document_outside_the_repository() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = Vec::new();
    files_with(&root.join("crates"), &["rs", "py", "pyi"], &mut files);
    // Spelled in parts so that this file does not cite them itself.
    let (spec, design) = (["SP", "EC"].concat(), ["DES", "IGN"].concat());
    let cited = [
        format!("{spec} §"),
        format!("{spec}.md"),
        format!("{design}.md"),
        format!("{design} §"),
        format!("{design}:"),
        format!("{design}, "),
    ];
    let outside: Vec<String> = files
        .iter()
        .flat_map(|f| {
            let text = fs::read_to_string(f).unwrap();
            text.lines()
                .enumerate()
                .filter(|(_, l)| cited.iter().any(|c| l.contains(c.as_str())))
                .map(|(i, l)| format!("{}:{}: {}", f.display(), i + 1, l.trim()))
                .collect::<Vec<_>>()
        })
        .collect();
    assert!(
        outside.is_empty(),
        "citations of documents outside the repository:\n{}",
        outside.join("\n")
    );
}

/// `(page, sections)` of every citation in `text`: the sections after `docs/<page>.md`, each
/// as written (`9`, `9.2`), a range giving both ends.
fn citations(text: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("docs/") {
        rest = &rest[at + "docs/".len()..];
        let page: String = rest
            .chars()
            .take_while(|c| c.is_ascii_lowercase() || *c == '_')
            .collect();
        let Some(after) = rest[page.len()..].strip_prefix(".md") else {
            continue;
        };
        let mut sections = Vec::new();
        let mut tail = after;
        // "§9", then optionally "–10", then further ", §11" items.
        while let Some(s) = tail.strip_prefix(" §").or_else(|| tail.strip_prefix(", §")) {
            let number: String = s
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let number = number.trim_end_matches('.').to_string();
            if number.is_empty() {
                break;
            }
            tail = &s[number.len()..];
            sections.push(number);
            if let Some(r) = tail.strip_prefix('–') {
                let end: String = r.chars().take_while(|c| c.is_ascii_digit()).collect();
                tail = &r[end.len()..];
                sections.push(end);
            }
        }
        out.push((page, sections));
    }
    out
}

/// Whether `doc` has a heading numbered `section` (`## 9. …`, `### 9.2 …`).
fn has_heading(doc: &str, section: &str) -> bool {
    doc.lines().any(|l| {
        let title = l.trim_start_matches('#');
        l.starts_with('#')
            && (title.trim_start().starts_with(&format!("{section}. "))
                || title.trim_start().starts_with(&format!("{section} ")))
    })
}

/// Source: the docs themselves. Every `docs/….md` the code of every crate cites exists, and
/// every section number it gives is a heading there.
#[test]
fn every_docs_citation_names_a_real_section() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = Vec::new();
    rust_files(&root.join("crates"), &mut files);
    let mut broken = Vec::new();
    let mut checked = 0;
    for file in &files {
        let text = fs::read_to_string(file).unwrap();
        for (page, sections) in citations(&text) {
            let path = root.join("docs").join(format!("{page}.md"));
            let Ok(doc) = fs::read_to_string(&path) else {
                broken.push(format!("{}: docs/{page}.md does not exist", file.display()));
                continue;
            };
            for section in sections {
                checked += 1;
                if !has_heading(&doc, &section) {
                    broken.push(format!("{}: docs/{page}.md §{section}", file.display()));
                }
            }
        }
    }
    assert!(checked > 100, "only {checked} section citations found");
    assert!(
        broken.is_empty(),
        "citations without their section:\n{}",
        broken.join("\n")
    );
}

/// The parser reads pages, sections, ranges and lists, and a heading matches by its number.
#[test]
fn citations_and_headings_are_read_as_written() {
    let text =
        "(docs/model.md §9.2; docs/seas.md) and docs/model.md §2–4, §7. docs/solver.md §6.5)";
    let got = citations(text);
    assert_eq!(got[0], ("model".into(), vec!["9.2".to_string()]));
    assert_eq!(got[1], ("seas".into(), vec![]));
    assert_eq!(got[2].1, ["2", "4", "7"]);
    assert_eq!(got[3].1, ["6.5"]);
    let doc = "# T\n## 9. Load cases\n### 9.2 Metrics, exactly\n";
    assert!(has_heading(doc, "9") && has_heading(doc, "9.2") && !has_heading(doc, "9.3"));
}
