//! The config keys' part of the Python stubs (`crates/ahc-py/python/ahc/__init__.pyi`), made
//! from the library's schema so the stubs can never name a key the library does not have: a
//! `TypedDict` per section for `config=` dicts, one for the whole config, and a `Literal` of
//! every dotted key for `set=`, each key with its meaning, unit and allowed values in a comment.
//! A test compares the committed stubs with [`config_stub`].

use ahc::params::SCHEMA;
use ahc::schema::{KeyDoc, Rule};
use std::fmt::Write;

/// The Python type of a key's values.
fn python_type(rule: &Rule) -> String {
    match rule {
        Rule::Real { .. } => "float".into(),
        Rule::OddInt { .. } | Rule::Int { .. } => "int".into(),
        Rule::Bool => "bool".into(),
        Rule::Choice(names) => {
            let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
            format!("Literal[{}]", quoted.join(", "))
        }
        Rule::Text => "str".into(),
    }
}

/// `load_cases` → `LoadCasesConfig`.
fn class_name(section: &str) -> String {
    let camel: String = section
        .split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_uppercase().chain(c).collect::<String>())
                .unwrap_or_default()
        })
        .collect();
    format!("{camel}Config")
}

/// What a key means and allows, as one comment line.
fn comment(doc: &KeyDoc) -> String {
    format!("# {}; {}", doc.meaning, doc.rule.allowed())
}

/// The sections of the schema in file order, each with its keys.
fn sections() -> Vec<(&'static str, Vec<&'static KeyDoc>)> {
    let mut out: Vec<(&str, Vec<&KeyDoc>)> = Vec::new();
    for doc in SCHEMA {
        let section = doc.key.split_once('.').map_or(doc.key, |(s, _)| s);
        match out.last_mut() {
            Some((s, keys)) if *s == section => keys.push(doc),
            _ => out.push((section, vec![doc])),
        }
    }
    out
}

/// The generated stub text: section TypedDicts, `ConfigDict` and `ConfigKey`.
pub fn config_stub() -> String {
    let mut s = String::new();
    let sections = sections();
    for (section, keys) in &sections {
        let _ = writeln!(s, "class {}(TypedDict, total=False):", class_name(section));
        let _ = writeln!(s, "    \"\"\"Keys of `[{section}]`.\"\"\"\n");
        for doc in keys {
            let name = doc.key.split_once('.').map_or(doc.key, |(_, k)| k);
            let _ = writeln!(s, "    {}", comment(doc));
            let _ = writeln!(s, "    {name}: {}", python_type(&doc.rule));
        }
        s.push('\n');
    }
    s.push_str("class ConfigDict(TypedDict, total=False):\n");
    s.push_str(
        "    \"\"\"A config as a dict of sections; keys left out keep the defaults.\"\"\"\n\n",
    );
    for (section, _) in &sections {
        let _ = writeln!(s, "    {section}: {}", class_name(section));
    }
    s.push_str("\nConfigKey = Literal[\n");
    for doc in SCHEMA {
        let _ = writeln!(s, "    {}", comment(doc));
        let _ = writeln!(s, "    \"{}\",", doc.key);
    }
    s.push_str("]\n\"\"\"Every dotted config key, as `set=` and `--set` take them.\"\"\"\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_types_follow_the_schema() {
        assert_eq!(class_name("load_cases"), "LoadCasesConfig");
        assert_eq!(
            python_type(&Rule::Choice(&["a", "b"])),
            "Literal[\"a\", \"b\"]"
        );
        let stub = config_stub();
        assert!(stub.contains("class RigConfig(TypedDict, total=False):"));
        assert!(stub.contains("    sheaves: int\n"));
        assert!(stub.contains("    \"payload.mass_kg\",\n"));
        assert_eq!(stub.matches("\",\n").count(), SCHEMA.len());
    }
}
