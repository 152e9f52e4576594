#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! Integration tests of the `qsd` binary: its JSON/CSV vocabulary, its defaults, its
//! reproducibility, its figures and its commands (bad input: `cli_input.rs`).
//!
//! Every run is small (`--runs 20` or fewer) so the whole file takes a few seconds in debug.

mod common;
use common::*;
use serde_json::Value;

#[test]
fn train_json_has_every_key_and_the_3x3_defaults() {
    let v = json(&["train", "--runs", "20", "--format", "json"]);
    keys_present(
        &v,
        "report",
        &[
            "config",
            "total_steps",
            "curves",
            "curves_stderr",
            "greedy",
            "table",
        ],
    );
    keys_present(&v["config"], "config", &CONFIG);
    let c = &v["config"];
    assert_eq!(c["preset"], "paper-3x3");
    assert_eq!(c["grid"], "3x3");
    assert_eq!(c["objects"], serde_json::json!([4]));
    assert_eq!(c["algorithm"], "qsd");
    assert_eq!(c["alpha"], 0.3);
    assert_eq!(c["gamma"], 0.9);
    assert_eq!(c["epsilon"], 0.14);
    assert_eq!(c["max_steps"], 10);
    assert_eq!(c["episodes"], 100);
    assert_eq!(c["runs"], 20);
    assert_eq!(c["scale"], 0.0);
    check_result(&v, 100, "train");
    // The JSON is exactly the library's report: it round-trips into `TrainReport` (whose
    // `Config` denies unknown fields) and its config is the preset's, runs overridden.
    let report: qsd::TrainReport = serde_json::from_value(v).expect("a TrainReport");
    let mut want = qsd::config::presets::Preset::Paper3x3.config();
    want.runs = 20;
    assert_eq!(report.config, want);
}

#[test]
fn train_curves_have_one_entry_per_episode() {
    let v = json(&[
        "train",
        "--runs",
        "5",
        "--episodes",
        "37",
        "--format",
        "json",
    ]);
    assert_eq!(v["config"]["episodes"], 37);
    check_result(&v, 37, "train --episodes 37");
}

#[test]
fn preset_paper_4x4_sets_its_layout_and_step_limit() {
    let v = json(&[
        "train",
        "--preset",
        "paper-4x4",
        "--runs",
        "5",
        "--format",
        "json",
    ]);
    let c = &v["config"];
    assert_eq!(c["preset"], "paper-4x4");
    assert_eq!(c["grid"], "4x4");
    assert_eq!(c["max_steps"], 13);
    assert_eq!(c["objects"], serde_json::json!([5, 6, 9, 10]));
    check_result(&v, 100, "train --preset paper-4x4");
}

#[test]
fn an_explicit_flag_overrides_the_preset() {
    let v = json(&[
        "train",
        "--preset",
        "paper-4x4",
        "--max-steps",
        "20",
        "--alpha",
        "0.5",
        "--runs",
        "5",
        "--format",
        "json",
    ]);
    let c = &v["config"];
    assert_eq!(c["max_steps"], 20);
    assert_eq!(c["alpha"], 0.5);
    // Everything not given still comes from the preset.
    assert_eq!(c["objects"], serde_json::json!([5, 6, 9, 10]));
    assert_eq!(c["gamma"], 0.9);
}

#[test]
fn the_same_command_twice_prints_identical_bytes() {
    for format in ["json", "csv", "table"] {
        let args = [
            "train", "--runs", "20", "--scale", "0.1", "--format", format,
        ];
        assert_eq!(
            ok(&args),
            ok(&args),
            "--format {format} is not reproducible"
        );
    }
    let sweep = [
        "sweep", "--runs", "10", "--scales", "0,0.2", "--format", "json",
    ];
    assert_eq!(ok(&sweep), ok(&sweep), "sweep is not reproducible");
}

#[test]
fn a_different_seed_gives_different_curves() {
    let a = json(&["train", "--runs", "20", "--seed", "1", "--format", "json"]);
    let b = json(&["train", "--runs", "20", "--seed", "2", "--format", "json"]);
    assert_eq!(b["config"]["seed"], 2);
    assert_ne!(a["curves"], b["curves"], "seed does not reach the runs");
}

#[test]
fn sweep_json_has_one_result_per_scale_in_order() {
    let scales = [0.0, 0.3, 0.05, 0.1];
    let v = json(&[
        "sweep",
        "--runs",
        "10",
        "--episodes",
        "30",
        "--scales",
        "0,0.3,0.05,0.1",
        "--format",
        "json",
    ]);
    keys_present(&v, "sweep", &SWEEP);
    keys_present(&v["config"], "sweep.config", &CONFIG);
    let results = v["results"].as_array().expect("results array");
    assert_eq!(results.len(), scales.len());
    for (i, (r, &s)) in results.iter().zip(&scales).enumerate() {
        assert_eq!(r["scale"].as_f64(), Some(s), "results[{i}].scale");
        check_result(r, 30, &format!("results[{i}]"));
        keys_present(r, &format!("results[{i}]"), &SCALE_RESULT);
        keys_present(
            &r["normalised"],
            &format!("results[{i}].normalised"),
            &["total_distance", "min_distance", "episode_count"],
        );
        for k in ["total_distance", "min_distance", "episode_count"] {
            let x = r["normalised"][k].as_f64().expect("a number");
            assert!((0.0..=1.0).contains(&x), "normalised.{k} = {x}");
        }
    }
    let optimum = v["optimum_scale"].as_f64().expect("optimum_scale number");
    assert!(scales.contains(&optimum), "optimum {optimum} not swept");
}

#[test]
fn sweep_defaults_to_the_papers_scales() {
    let got = |preset: &str| -> Vec<f64> {
        let v = json(&[
            "sweep",
            "--preset",
            preset,
            "--runs",
            "2",
            "--episodes",
            "5",
            "--format",
            "json",
        ]);
        v["results"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["scale"].as_f64().unwrap())
            .collect()
    };
    assert_eq!(got("paper-3x3"), [0.0, 0.04, 0.08, 0.1, 0.15, 0.2, 0.24]);
    assert_eq!(got("paper-4x4"), [0.0, 0.04, 0.06, 0.08, 0.1, 0.12]);
}

#[test]
fn csv_has_the_header_and_one_row_per_episode() {
    let header = "episode,success_rate,clean_success_rate,mean_reward,mean_steps,\
mean_episode_distance,mean_step_distance,success_rate_stderr,clean_success_rate_stderr,\
mean_reward_stderr,mean_steps_stderr,mean_episode_distance_stderr,mean_step_distance_stderr";
    let text = ok(&[
        "train",
        "--runs",
        "10",
        "--episodes",
        "25",
        "--format",
        "csv",
    ]);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], header);
    assert_eq!(lines.len(), 1 + 25, "{text}");
    for (i, line) in lines[1..].iter().enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 13, "row {i}: {line}");
        assert_eq!(fields[0], (i + 1).to_string(), "episode column");
        for f in &fields[1..] {
            let x: f64 = f.parse().unwrap_or_else(|_| panic!("{f:?} in {line}"));
            assert!(x.is_finite(), "{line}");
        }
    }
    // A sweep's CSV prefixes every row with its scale.
    let text = ok(&[
        "sweep",
        "--runs",
        "4",
        "--episodes",
        "6",
        "--scales",
        "0,0.1",
        "--format",
        "csv",
    ]);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], format!("scale,{header}"));
    assert_eq!(lines.len(), 1 + 2 * 6, "{text}");
    assert!(lines[1].starts_with("0,1,") && lines[7].starts_with("0.1,1,"));
}

#[test]
fn table_format_prints_the_row_and_exits_0() {
    let text = ok(&["train", "--runs", "5"]);
    assert!(
        text.contains("max success") && text.contains("greedy policy"),
        "{text}"
    );
    let text = ok(&["sweep", "--runs", "3", "--scales", "0,0.2"]);
    assert!(text.contains("optimum s ="), "{text}");
}

#[test]
fn figures_writes_four_non_empty_svgs() {
    let scratch = Scratch::new("figures");
    // A directory that does not exist yet, two levels deep: it is created.
    let out = scratch.path().join("nested").join("figs");
    let out_text = out.to_str().expect("UTF-8 temp path");
    let stdout = ok(&[
        "figures",
        "--runs",
        "5",
        "--episodes",
        "20",
        "--scales",
        "0,0.1,0.24",
        "--out",
        out_text,
    ]);
    for name in [
        "reward.svg",
        "success.svg",
        "distance.svg",
        "normalised.svg",
    ] {
        let path = out.join(name);
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{} not written: {e}", path.display()));
        assert!(!text.is_empty(), "{name} is empty");
        let head = text.trim_start();
        assert!(
            head.starts_with("<svg") || head.starts_with("<?xml"),
            "{name} does not start like an SVG: {:?}",
            &head[..head.len().min(80)]
        );
        assert!(
            text.contains("<path") || text.contains("<polyline"),
            "{name} draws no line"
        );
        assert!(
            stdout.contains(name),
            "stdout does not list {name}: {stdout}"
        );
    }
}

#[test]
fn a_custom_layout_trains() {
    let v = json(&[
        "train",
        "--grid",
        "2x3",
        "--objects",
        "1",
        "--runs",
        "10",
        "--format",
        "json",
    ]);
    assert_eq!(v["config"]["grid"], "2x3");
    assert_eq!(v["config"]["objects"], serde_json::json!([1]));
    assert_eq!(v["config"]["preset"], Value::Null, "2x3 is no paper preset");
    check_result(&v, 100, "2x3");
    // A grid without --objects has no objects unless it is a paper grid.
    let v = json(&["train", "--grid", "2x2", "--runs", "3", "--format", "json"]);
    assert_eq!(v["config"]["objects"], serde_json::json!([]));
}

#[test]
fn q_learning_ignores_scale_and_equals_qsd_at_scale_0() {
    let run = |algorithm: &str, scale: &str| {
        json(&[
            "train",
            "--runs",
            "20",
            "--algorithm",
            algorithm,
            "--scale",
            scale,
            "--format",
            "json",
        ])
    };
    let q = run("q", "0.5");
    let qsd0 = run("qsd", "0");
    assert_eq!(q["curves"], qsd0["curves"]);
    assert_eq!(q["greedy"], qsd0["greedy"]);
    assert_eq!(q["table"], qsd0["table"]);
    // …and the scale does matter to Q-SD (otherwise the equality above proves nothing).
    let qsd_half = run("qsd", "0.5");
    assert_ne!(qsd_half["curves"], qsd0["curves"]);
}

#[test]
fn sweep_on_one_or_two_threads_prints_identical_bytes() {
    let run = |threads: &str| {
        ok(&[
            "sweep",
            "--runs",
            "13",
            "--episodes",
            "20",
            "--scales",
            "0,0.05,0.1",
            "--threads",
            threads,
            "--format",
            "json",
        ])
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    assert_eq!(one, run("3"));
    // And a train on two threads prints what one prints.
    let train = |threads: &str| {
        ok(&[
            "train",
            "--runs",
            "7",
            "--threads",
            threads,
            "--format",
            "csv",
        ])
    };
    assert_eq!(train("1"), train("2"));
}

#[test]
fn compare_prints_one_result_per_algorithm_in_order() {
    let v = json(&[
        "compare",
        "--runs",
        "5",
        "--episodes",
        "20",
        "--scale",
        "0.1",
        "--algorithms",
        "aware,q,sarsa",
        "--format",
        "json",
    ]);
    keys_present(&v, "compare", &["config", "results"]);
    let names: Vec<&str> = v["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["algorithm"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["aware", "q", "sarsa"]);
    for r in v["results"].as_array().unwrap() {
        check_result(r, 20, "compare");
    }
    // Each result is the single training of that algorithm.
    let alone = json(&[
        "train",
        "--runs",
        "5",
        "--episodes",
        "20",
        "--scale",
        "0.1",
        "--algorithm",
        "sarsa",
        "--format",
        "json",
    ]);
    assert_eq!(v["results"][2]["curves"], alone["curves"]);
}
