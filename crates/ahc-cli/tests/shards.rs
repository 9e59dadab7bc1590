//! `--shard K/N` and `ahc merge` (docs/interfaces.md, "Cluster"): merged shards are the single
//! machine's result, and a merge of shards that do not make one split of one sweep is refused.

mod shared;

use shared::{
    OPERABILITY_FILES, ahc, assert_same_files, assert_single_machine_result, expect, path,
    read_json, small_grid, temp_dir,
};

/// 3 and 5 sheaves simulate and pass; 41 cannot be sized (a candidate that fails on its own).
const SHEAVES: &str = "3,41,5";

#[test]
fn merged_shards_equal_the_single_machine_run() {
    let d = temp_dir("equal");
    let whole = d.join("whole");
    let o = ahc(&["optimize", "--sheaves", SHEAVES, "--out", path(&whole)]);
    expect(&o, 0, &[]);
    let shard = |k: u32| {
        let out = d.join(format!("shard-{k}"));
        let spec = format!("{k}/2");
        let o = ahc(&[
            "optimize",
            "--sheaves",
            SHEAVES,
            "--shard",
            &spec,
            "--out",
            path(&out),
        ]);
        expect(&o, 0, &[]);
        out
    };
    let (s1, s2) = (shard(1), shard(2));
    let doc = read_json(&s2.join("optimize.json"));
    assert_eq!(doc["shard"], serde_json::json!({"index": 2, "count": 2}));
    assert_eq!(doc["points"], 3);
    assert_eq!(doc["candidates"][0]["index"], 1);
    assert!(
        doc["candidates"][0]["verdict"]
            .as_str()
            .unwrap()
            .starts_with("not sizable")
    );
    let merged = d.join("merged");
    let o = ahc(&["merge", path(&s2), path(&s1), "--out", path(&merged)]);
    expect(&o, 0, &[]);
    assert_single_machine_result(&whole, &merged, "optimize.json");
    let from = read_json(&merged.join("manifest.json"))["merged_from"].clone();
    assert_eq!(from[0]["shard"], "1/2");
    assert_eq!(from[1]["shard"], "2/2");
}

#[test]
fn merged_operability_shards_equal_the_single_machine_run() {
    let d = temp_dir("operability");
    let run = |out: &std::path::Path, shard: Option<&str>| {
        let mut args = vec!["operability".to_string()];
        args.extend(small_grid());
        args.extend(["--out".into(), path(out).into()]);
        args.extend(
            shard
                .map(|s| ["--shard".to_string(), s.into()])
                .into_iter()
                .flatten(),
        );
        expect(
            &ahc(&args.iter().map(String::as_str).collect::<Vec<_>>()),
            0,
            &[],
        );
    };
    let whole = d.join("whole");
    run(&whole, None);
    let shards: Vec<_> = (1..=3).map(|k| d.join(format!("s{k}"))).collect();
    for (k, s) in shards.iter().enumerate() {
        run(s, Some(&format!("{}/3", k + 1)));
    }
    let doc = read_json(&shards[0].join("operability.json"));
    assert_eq!(doc["shard"], serde_json::json!({"index": 1, "count": 3}));
    assert!(doc["operability_percent"].is_null());
    assert_eq!(doc["cells"].as_array().map(Vec::len), Some(2)); // cells 0 and 3
    let merged = d.join("merged");
    let mut args = vec!["merge"];
    args.extend(shards.iter().rev().map(|s| path(s)));
    args.extend(["--out", path(&merged)]);
    expect(&ahc(&args), 0, &[]);
    assert_single_machine_result(&whole, &merged, "operability.json");
    assert_same_files(&whole, &merged, &OPERABILITY_FILES);
    assert!(read_json(&merged.join("operability.json"))["operability_percent"].is_f64());
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn merge_refuses_what_is_not_one_split_of_one_sweep() {
    let d = temp_dir("refuse");
    // Nothing passes (exit 1 unsharded); shards leave that to the merge (exit 0).
    let run = |name: &str, extra: &[&str], code: i32| {
        let out = d.join(name);
        let mut args = vec!["optimize", "--sheaves", "39,41", "--out", path(&out)];
        args.extend(extra);
        expect(&ahc(&args), code, &[]);
        out
    };
    let s1 = run("s1", &["--shard", "1/2"], 0);
    let s2 = run("s2", &["--shard", "2/2"], 0);
    let other = run(
        "other",
        &["--shard", "2/2", "--set", "heave.amplitude_m=2"],
        0,
    );
    let whole = run("whole", &[], 1);
    let out = d.join("merged");
    let merge = |dirs: &[&std::path::Path]| {
        let mut args = vec!["merge".to_string()];
        args.extend(dirs.iter().map(|p| path(p).to_string()));
        args.extend(["--out".into(), path(&out).into()]);
        ahc(&args.iter().map(String::as_str).collect::<Vec<_>>())
    };
    expect(
        &merge(&[&s1, &other]),
        2,
        &["config.heave.amplitude_m", "set"],
    );
    expect(&merge(&[&s1]), 2, &["shards", "missing 2/2"]);
    expect(&merge(&[&s1, &s2, &s2]), 2, &["2/2", "exactly once"]);
    expect(&merge(&[&s1, &whole]), 2, &["names no shard"]);
    expect(&merge(&[&s1, &s2, &d.join("nothing")]), 2, &["nothing"]);
    let into_a_shard = ahc(&["merge", path(&s1), path(&s2), "--out", path(&s1)]);
    expect(&into_a_shard, 2, &["--out", "not one of the shards"]);
    expect(
        &ahc(&["optimize", "--shard", "3/2", "--out", path(&out)]),
        2,
        &["--shard", "3/2"],
    );
    std::fs::write(s2.join("optimize.json"), "{}\n").unwrap();
    expect(&merge(&[&s1, &s2]), 2, &["does not match the sha256"]);
    assert!(!out.exists(), "a refused merge writes nothing");
    std::fs::remove_dir_all(&d).unwrap();
}
