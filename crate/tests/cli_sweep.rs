#![cfg(not(target_arch = "wasm32"))]
#![cfg(feature = "cli")]
//! The sweep's honest trade-off, the paper beside ours and the curves' bands, through the `qsd`
//! binary: the new JSON fields (`balanced_scale`, `optimum_at_edge`, `balanced_at_edge`,
//! `pareto_front`, each result's `paper`, `curves_stderr`), the table's columns and the CSV's
//! standard-error columns, and `--format tables-csv` against the JSON's rows. Small runs, so the
//! file takes a few seconds in debug.

mod common;
use common::*;
use serde_json::Value;

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The balanced rule re-derived from the JSON alone (`qsd sweep --help`'s RULES text).
fn balanced_from_json(v: &Value) -> f64 {
    let runs = num(&v["config"]["runs"]);
    let results = v["results"].as_array().unwrap();
    let success = |r: &Value| num(&r["table"]["max_success_rate"]);
    let reference = results
        .iter()
        .min_by(|a, b| num(&a["scale"]).total_cmp(&num(&b["scale"])))
        .unwrap();
    let p0 = success(reference);
    let score = |r: &Value| {
        let n = &r["normalised"];
        num(&n["total_distance"]) + num(&n["min_distance"]) + num(&n["episode_count"])
    };
    let kept = results.iter().filter(|r| {
        let p = success(r);
        let margin = (1.96 * ((p0 * (1.0 - p0) + p * (1.0 - p)) / runs).sqrt()).max(0.02);
        p >= p0 - margin
    });
    let best = kept
        .min_by(|a, b| {
            (score(a), num(&a["scale"]))
                .partial_cmp(&(score(b), num(&b["scale"])))
                .unwrap()
        })
        .unwrap();
    num(&best["scale"])
}

fn sweep(extra: &[&str]) -> Value {
    let mut args = vec![
        "sweep",
        "--runs",
        "20",
        "--episodes",
        "30",
        "--format",
        "json",
    ];
    args.extend(extra);
    json(&args)
}

#[test]
fn a_paper_sweep_carries_the_published_rows_and_both_picks() {
    let v = sweep(&["--preset", "paper-3x3", "--scales", "0,0.1,0.12,0.24"]);
    keys_present(&v, "sweep", &SWEEP);
    let results = v["results"].as_array().unwrap();
    // Table III / V as printed, as fractions and cell units; 0.12 is not in the paper's list.
    let paper = |i: usize| &results[i]["paper"];
    keys_present(paper(0), "paper", &TABLE);
    assert_eq!(num(&paper(0)["max_success_rate"]), 0.86);
    assert_eq!(paper(0)["success_episode_count"], 81);
    assert_eq!(num(&paper(1)["total_distance"]), 15.08);
    assert_eq!(paper(1)["distance_episode_count"], 22);
    assert!(paper(2).is_null(), "{}", paper(2));
    assert_eq!(num(&paper(3)["min_distance"]), 15.65);

    let scales = [0.0, 0.1, 0.12, 0.24];
    let optimum = num(&v["optimum_scale"]);
    let balanced = num(&v["balanced_scale"]);
    assert_eq!(balanced, balanced_from_json(&v));
    let edge = |s: f64| s == 0.0 || s == 0.24;
    assert_eq!(v["optimum_at_edge"], edge(optimum));
    assert_eq!(v["balanced_at_edge"], edge(balanced));
    let front: Vec<f64> = v["pareto_front"]
        .as_array()
        .unwrap()
        .iter()
        .map(num)
        .collect();
    assert!(!front.is_empty() && front.iter().all(|s| scales.contains(s)));
    // The largest success and the smallest total distance are always on the front.
    let best_of = |key: &str, max: bool| {
        let pick = results.iter().max_by(|a, b| {
            let (x, y) = (num(&a["table"][key]), num(&b["table"][key]));
            if max {
                x.total_cmp(&y)
            } else {
                y.total_cmp(&x)
            }
        });
        num(&pick.unwrap()["scale"])
    };
    assert!(
        front.contains(&best_of("max_success_rate", true)),
        "{front:?}"
    );
    assert!(
        front.contains(&best_of("total_distance", false)),
        "{front:?}"
    );
}

#[test]
fn other_layouts_and_units_have_no_paper_rows() {
    for extra in [
        &["--grid", "2x3", "--scales", "0,0.1"][..],
        &[
            "--preset",
            "paper-3x3",
            "--distance",
            "metres",
            "--scales",
            "0,0.1",
        ][..],
        &[
            "--preset",
            "paper-3x3",
            "--objects",
            "0",
            "--scales",
            "0,0.1",
        ][..],
    ] {
        let v = sweep(extra);
        for r in v["results"].as_array().unwrap() {
            assert!(r["paper"].is_null(), "{extra:?}: {}", r["paper"]);
        }
        assert_eq!(
            num(&v["balanced_scale"]),
            balanced_from_json(&v),
            "{extra:?}"
        );
    }
}

#[test]
fn the_table_sets_the_paper_beside_ours_with_named_columns_and_units() {
    let args = [
        "sweep",
        "--preset",
        "paper-3x3",
        "--runs",
        "20",
        "--episodes",
        "30",
    ];
    let text = ok(&args);
    let mut with_json = args.to_vec();
    with_json.extend(["--format", "json"]);
    let v = json(&with_json);
    for name in [
        "max success",
        "success ep.",
        "total distance",
        "min distance",
        "distance ep.",
        "(%)",
        "(episode)",
        "(cells)",
        "ours",
        "paper",
        "diff",
        "Tables III and V",
    ] {
        assert!(text.contains(name), "no {name:?} in\n{text}");
    }
    assert!(!text.to_lowercase().contains("episode count"), "{text}");
    // s = 0.10's distance row: ours, the paper's 15.08, and the difference.
    let r = &v["results"][3];
    assert_eq!(num(&r["scale"]), 0.1);
    let ours = num(&r["table"]["total_distance"]);
    let want = format!(
        "{ours:.2}{:>8}{:>8}",
        "15.08",
        format!("{:+.2}", ours - 15.08)
    );
    assert!(text.contains(&want), "no {want:?} in\n{text}");
    let optimum = num(&v["optimum_scale"]);
    let balanced = num(&v["balanced_scale"]);
    assert!(text.contains(&format!("optimum s = {optimum} (")), "{text}");
    assert!(
        text.contains(&format!("balanced s = {balanced} (")),
        "{text}"
    );
    assert!(text.contains("the paper chose s = 0.1 (Fig. 8)"), "{text}");
    let warnings = text.matches("warning: ").count();
    let edges = [&v["optimum_at_edge"], &v["balanced_at_edge"]];
    assert_eq!(
        warnings,
        edges.iter().filter(|e| e.as_bool() == Some(true)).count()
    );
    // Without the paper's layout: ours only, no paper columns.
    let text = ok(&["sweep", "--grid", "2x3", "--runs", "5", "--scales", "0,0.1"]);
    let paper_parts = ["ours", "published", "the paper chose"];
    assert!(paper_parts.iter().all(|p| !text.contains(p)), "{text}");
    assert!(text.contains("success ep."), "{text}");
}

#[test]
fn csv_standard_errors_are_the_jsons() {
    for runs in ["7", "1"] {
        let args = ["train", "--runs", runs, "--episodes", "5", "--scale", "0.1"];
        let mut csv_args = args.to_vec();
        csv_args.extend(["--format", "csv"]);
        let mut json_args = args.to_vec();
        json_args.extend(["--format", "json"]);
        let (csv, v) = (ok(&csv_args), json(&json_args));
        check_stderr(&v["curves_stderr"], 5, "curves_stderr");
        for (e, line) in csv.lines().skip(1).enumerate() {
            let cells: Vec<&str> = line.split(',').collect();
            for (k, key) in CURVES.iter().enumerate() {
                let want = &v["curves_stderr"][key][e];
                let cell = cells[1 + CURVES.len() + k];
                if runs == "1" {
                    assert!(
                        want.is_null() && cell.is_empty(),
                        "{key} {e}: {cell:?} {want}"
                    );
                } else {
                    // serde_json's default parser may miss the last bit; the texts are equal.
                    let (got, want) = (cell.parse::<f64>().unwrap(), num(want));
                    assert!(
                        (got - want).abs() <= 1e-15 * want.abs(),
                        "{key} {e}: {got} {want}"
                    );
                }
            }
        }
    }
}

#[test]
fn bands_are_the_same_bits_on_any_thread_count() {
    let run = |threads: &str| {
        json(&[
            "train",
            "--runs",
            "23",
            "--episodes",
            "20",
            "--threads",
            threads,
            "--format",
            "json",
        ])
    };
    let one = run("1");
    assert!(one["curves_stderr"]["mean_reward"][19]
        .as_f64()
        .is_some_and(|x| x > 0.0));
    for threads in ["2", "5"] {
        assert_eq!(
            run(threads)["curves_stderr"],
            one["curves_stderr"],
            "{threads} threads"
        );
    }
}

#[test]
fn figures_shade_one_band_per_scale_factor() {
    let dir = Scratch::new("bands");
    let out = dir.path().join("figs");
    let out_text = out.to_str().unwrap();
    let args = [
        "figures",
        "--runs",
        "6",
        "--episodes",
        "8",
        "--scales",
        "0,0.1,0.2",
    ];
    let mut with_out = args.to_vec();
    with_out.extend(["--out", out_text]);
    ok(&with_out);
    for (file, bands) in [
        ("reward.svg", 3),
        ("success.svg", 3),
        ("distance.svg", 3),
        ("normalised.svg", 0),
    ] {
        let svg = std::fs::read_to_string(out.join(file)).unwrap();
        assert_eq!(svg.matches("<polygon").count(), bands, "{file}");
    }
    let normalised = std::fs::read_to_string(out.join("normalised.svg")).unwrap();
    // Both picks named in Fig. 8's legend (a pick at the same s as another shares its row).
    assert!(
        normalised.contains("Fig. 8 rule") && normalised.contains("balanced (ours)"),
        "{normalised}"
    );
}

/// The columns of `sweep --format tables-csv` and where the sweep JSON holds each: ours in
/// `table`, Fig. 8's in `normalised`, the paper's in `paper` (Tables III–VI).
const TABLES_COLUMNS: [(&str, &str, &str); 14] = [
    ("s", "", "scale"),
    ("max_success", "table", "max_success_rate"),
    ("success_episode", "table", "success_episode_count"),
    ("total_distance", "table", "total_distance"),
    ("min_distance", "table", "min_distance"),
    ("distance_episode", "table", "distance_episode_count"),
    ("normalised_total_distance", "normalised", "total_distance"),
    ("normalised_min_distance", "normalised", "min_distance"),
    ("normalised_distance_episode", "normalised", "episode_count"),
    ("paper_max_success", "paper", "max_success_rate"),
    ("paper_success_episode", "paper", "success_episode_count"),
    ("paper_total_distance", "paper", "total_distance"),
    ("paper_min_distance", "paper", "min_distance"),
    ("paper_distance_episode", "paper", "distance_episode_count"),
];

#[test]
fn tables_csv_is_the_sweep_jsons_rows_beside_the_papers() {
    // 0.05: an s the paper did not try (its cells are empty); the order given is kept.
    let args = [
        "sweep",
        "--runs",
        "6",
        "--episodes",
        "20",
        "--scales",
        "0.1,0.05,0",
    ];
    let csv = ok(&[&args[..], &["--format", "tables-csv"]].concat());
    let v = json(&[&args[..], &["--format", "json"]].concat());
    let lines: Vec<&str> = csv.lines().collect();
    let names: Vec<&str> = TABLES_COLUMNS.iter().map(|c| c.0).collect();
    assert_eq!(lines[0], names.join(","));
    assert_eq!(lines.len(), 1 + 3, "{csv}");
    for (i, line) in lines[1..].iter().enumerate() {
        let r = &v["results"][i];
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), TABLES_COLUMNS.len(), "{line}");
        for ((name, group, key), cell) in TABLES_COLUMNS.iter().zip(&cells) {
            let want = if group.is_empty() {
                &r[key]
            } else {
                &r[group][key]
            };
            let got = (!cell.is_empty()).then(|| cell.parse::<f64>().unwrap());
            assert_eq!(got, want.as_f64(), "{name} of row {}: {line}", i + 1);
        }
    }
    assert!(
        lines[1].ends_with(",0.84,79,15.08,13.3,22"),
        "Tables III and V at s = 0.1"
    );
    assert!(lines[2].starts_with("0.05,") && lines[2].ends_with(",,,,,"));
}

#[test]
fn only_sweep_prints_tables_csv_and_the_refusal_is_one_line_before_any_work() {
    for command in ["train", "compare"] {
        let out = qsd(&[command, "--runs", "1000000", "--format", "tables-csv"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{command}: {err}");
        assert_eq!(
            err,
            "qsd: format: invalid value \"tables-csv\"; allowed: table, json, csv\n"
        );
        assert!(out.stdout.is_empty());
    }
}
