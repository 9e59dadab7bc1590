//! `ahc plan` as a user meets it (docs/plan.md, docs/outputs.md §12): the files of a seed
//! sweep and what they must agree on, shards merged into the single machine's plan byte for
//! byte, and bad input refused with exit 2 naming the flag or key. Short records (120 s) and
//! the fewest seeds a Gumbel fit takes (5) keep it fast; the paper's rig (load case 3, no
//! lift line) is the cheapest phase.

mod shared;

use ahc::extremes::Gumbel;
use shared::{
    ahc, assert_same_files, assert_single_machine_result, expect, path, read_json, temp_dir,
};

/// A quick seed sweep of load case 3 at `hs` and the peak periods `tp`.
fn sweep(hs: &str, tp: &str) -> Vec<String> {
    [
        "plan",
        "--sheaves",
        "7",
        "--phases",
        "sea",
        "--tp",
        tp,
        "--hs",
        hs,
        "--seeds",
        "5",
        "--duration",
        "120",
    ]
    .map(String::from)
    .to_vec()
}

fn run(args: &[String], out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let mut a: Vec<&str> = args.iter().map(String::as_str).collect();
    a.extend(["--out", path(out)]);
    a.extend(extra);
    ahc(&a)
}

/// Every file is written; each sea state has 5 seeds with their own maxima; every criterion's
/// value is the Gumbel mode of the seeds' maxima in seeds.csv (the same fit refitted here);
/// OPLIM is the largest Hs below the first failing one.
#[test]
fn a_seed_sweep_writes_every_seeds_maxima_and_judges_their_mode() {
    let d = temp_dir("plan-files");
    let out = d.join("p");
    expect(&run(&sweep("0.5,1.5", "8"), &out, &["--json"]), 0, &[]);
    for f in [
        "plan.json",
        "plan.csv",
        "seeds.csv",
        "plan.html",
        "plots/plan_oplim.svg",
        "plots/plan_oplim.png",
        "manifest.json",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let doc = read_json(&out.join("plan.json"));
    let cell = &doc["cells"][0];
    let evaluations = cell["evaluations"].as_array().unwrap();
    assert_eq!(evaluations.len(), 2);
    let text = std::fs::read_to_string(out.join("seeds.csv")).unwrap();
    let mut rows = csv::Reader::from_reader(text.as_bytes());
    let header = rows.headers().unwrap().clone();
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let records: Vec<csv::StringRecord> = rows.records().map(Result::unwrap).collect();
    assert_eq!(records.len(), 10, "5 seeds at each of 2 sea states");
    let mut first_fail = None;
    for e in evaluations {
        let hs = e["hs_m"].as_f64().unwrap();
        let seeds: Vec<u64> = e["seeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["seed"].as_u64().unwrap())
            .collect();
        assert_eq!(seeds, [1, 2, 3, 4, 5]);
        let maxima: Vec<f64> = records
            .iter()
            .filter(|r| r[column("hs_m")].parse::<f64>().unwrap() == hs)
            .map(|r| r[column("dynamic_amplification")].parse().unwrap())
            .collect();
        assert_eq!(maxima.len(), 5);
        assert!(
            maxima.iter().any(|m| *m != maxima[0]),
            "random amplitudes differ"
        );
        let mode = Gumbel::fit(&maxima).unwrap().mode();
        let judged = e["criteria"]["dynamic_amplification"]["value"]
            .as_f64()
            .unwrap();
        assert!((judged - mode).abs() <= 1e-12 * mode, "{judged} vs {mode}");
        assert!(
            e["criteria"]["statistic"]
                .as_str()
                .unwrap()
                .contains("5 seeds' maxima over 120 s")
        );
        let pass = e["pass"].as_bool().unwrap();
        if !pass && first_fail.is_none() {
            first_fail = Some(hs);
        }
    }
    let oplim = cell["oplim_hs_m"].as_f64().unwrap();
    match first_fail {
        None => assert_eq!(oplim, 1.5),
        Some(0.5) => assert_eq!(oplim, 0.0),
        Some(_) => assert_eq!(oplim, 0.5),
    }
    let csv_text = std::fs::read_to_string(out.join("plan.csv")).unwrap();
    assert!(csv_text.starts_with("phase,tp_s,oplim_hs_m,"), "{csv_text}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// Two shards of a 2-Tp plan merge into the single machine's plan.json, plan.csv, seeds.csv,
/// figure and page, byte for byte (wall times aside).
#[test]
fn plan_shards_merge_into_the_single_machine_plan() {
    let d = temp_dir("plan-shards");
    let args = sweep("1", "6,9");
    let whole = d.join("whole");
    expect(&run(&args, &whole, &[]), 0, &[]);
    let shards: Vec<_> = (1..=2).map(|k| d.join(format!("s{k}"))).collect();
    for (k, s) in shards.iter().enumerate() {
        expect(
            &run(&args, s, &["--shard", &format!("{}/2", k + 1)]),
            0,
            &[],
        );
    }
    let merged = d.join("merged");
    expect(
        &ahc(&[
            "merge",
            path(&shards[1]),
            path(&shards[0]),
            "--out",
            path(&merged),
        ]),
        0,
        &[],
    );
    assert_single_machine_result(&whole, &merged, "plan.json");
    assert_same_files(
        &whole,
        &merged,
        &["plan.csv", "seeds.csv", "plan.html", "plots/plan_oplim.svg"],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// Bad input exits 2 naming the flag or key and the reason, and writes no directory: a
/// reference period shorter than 10 zero-crossing periods, fewer than 5 seeds, an α table that
/// does not cover the planned duration, an unknown phase, a station below the seabed, a peak
/// period out of range.
#[test]
fn bad_plans_exit_2_naming_the_key() {
    let d = temp_dir("plan-bad");
    let out = d.join("never");
    let alpha = d.join("alpha.csv");
    std::fs::write(
        &alpha,
        "planned_duration_h,hs_m,alpha\n12,1,0.8\n12,4,0.9\n",
    )
    .unwrap();
    let alpha = path(&alpha).to_string();
    let plan = |extra: &[&str]| {
        let mut a = vec!["plan", "--sheaves", "7", "--out", path(&out)];
        if !extra.contains(&"--phases") {
            a.extend(["--phases", "sea"]);
        }
        a.extend(extra);
        ahc(&a)
    };
    for (extra, needles) in [
        (
            &["--tp", "12", "--duration", "70"][..],
            &["load_cases.reference_period_s", "zero-crossing"][..],
        ),
        (&["--seeds", "3"], &["--seeds", "3"]),
        (
            &["--alpha", &alpha, "--planned-hours", "24"],
            &["plan.planned_duration_h", "12 h"],
        ),
        (&["--phases", "deck"], &["--phases", "deck"]),
        (
            &["--phases", "station:5000"],
            &["--phases", "5000", "seabed"],
        ),
        (&["--tp", "1"], &["--tp"]),
    ] {
        expect(&plan(extra), 2, needles);
    }
    assert!(!out.exists(), "bad input writes no directory");
    std::fs::remove_dir_all(&d).unwrap();
}

/// `--records` streams every seed's record without changing the plan, and each record gives
/// back its seed's maximum: the largest `|payload_m − payload_ref_m|` after the run-in equals
/// the seed's `payload_excursion_m` in seeds.csv, exactly.
#[test]
fn records_hold_every_seeds_series_and_give_back_its_maximum() {
    let d = temp_dir("plan-records");
    let args = sweep("1", "8");
    let (with, without) = (d.join("with"), d.join("without"));
    expect(&run(&args, &with, &["--records"]), 0, &[]);
    expect(&run(&args, &without, &[]), 0, &[]);
    assert_single_machine_result(&without, &with, "plan.json");
    let seeds = std::fs::read_to_string(with.join("seeds.csv")).unwrap();
    let mut rows = csv::Reader::from_reader(seeds.as_bytes());
    let header = rows.headers().unwrap().clone();
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    for r in rows.records().map(Result::unwrap) {
        let seed = &r[at("seed")];
        let file = with.join(format!("records/sea/tp-8/hs-1/seed-{seed}/timeseries.csv"));
        let text = std::fs::read_to_string(&file).unwrap();
        let mut series = csv::Reader::from_reader(text.as_bytes());
        let h = series.headers().unwrap().clone();
        let col = |name: &str| h.iter().position(|c| c == name).unwrap();
        let (t, x, x_ref) = (col("t_s"), col("payload_m"), col("payload_ref_m"));
        let largest = series
            .records()
            .map(Result::unwrap)
            .filter(|s| s[t].parse::<f64>().unwrap() >= 60.0 - 1e-9)
            .map(|s| (s[x].parse::<f64>().unwrap() - s[x_ref].parse::<f64>().unwrap()).abs())
            .fold(0.0, f64::max);
        let expected: f64 = r[at("payload_excursion_m")].parse().unwrap();
        assert_eq!(largest, expected, "seed {seed}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}
