#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! Integration tests of the `qsd` binary: its JSON/CSV vocabulary, its defaults, its
//! reproducibility and its refusal of bad input (exit 2, one line on stderr naming the field).
//!
//! Every run is small (`--runs 20` or fewer) so the whole file takes a few seconds in debug.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// No invocation here may take longer than this (a hang is a failure, not a stuck CI job).
const TIMEOUT: Duration = Duration::from_secs(60);

/// Runs `qsd args…` with a timeout; returns its output.
fn qsd(args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_qsd"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn qsd");
    // Drain the pipes on their own threads so a large output cannot block the child.
    let mut out_pipe = child.stdout.take().unwrap();
    let mut err_pipe = child.stderr.take().unwrap();
    let out_thread = std::thread::spawn(move || {
        let mut buf = Vec::new();
        std::io::Read::read_to_end(&mut out_pipe, &mut buf).unwrap();
        buf
    });
    let err_thread = std::thread::spawn(move || {
        let mut buf = Vec::new();
        std::io::Read::read_to_end(&mut err_pipe, &mut buf).unwrap();
        buf
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait qsd") {
            break status;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!("qsd {args:?} did not finish within {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Output {
        status,
        stdout: out_thread.join().unwrap(),
        stderr: err_thread.join().unwrap(),
    }
}

/// Runs `qsd args…`, asserts success and returns stdout as text.
fn ok(args: &[&str]) -> String {
    let out = qsd(args);
    assert!(
        out.status.success(),
        "qsd {args:?} failed with {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("stdout is UTF-8")
}

/// Runs `qsd args…` and parses its stdout as JSON.
fn json(args: &[&str]) -> Value {
    let text = ok(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("qsd {args:?}: bad JSON ({e}): {text}"))
}

fn keys_present(v: &Value, what: &str, keys: &[&str]) {
    let obj = v
        .as_object()
        .unwrap_or_else(|| panic!("{what} is not an object: {v}"));
    for k in keys {
        assert!(obj.contains_key(*k), "{what} lacks key {k:?}: {v}");
    }
}

const CURVES: [&str; 5] = [
    "success_rate",
    "mean_reward",
    "mean_steps",
    "mean_episode_distance",
    "mean_step_distance",
];
const GREEDY: [&str; 8] = [
    "success_rate",
    "mean_steps",
    "mean_distance",
    "sequence",
    "sequence_distance",
    "terminated",
    "optimal_tour_length",
    "gap",
];
const TABLE: [&str; 5] = [
    "max_success_rate",
    "success_episode_count",
    "total_distance",
    "min_distance",
    "distance_episode_count",
];
const CONFIG: [&str; 19] = [
    "preset",
    "grid",
    "objects",
    "algorithm",
    "distance",
    "start",
    "alpha",
    "gamma",
    "epsilon",
    "epsilon_decay",
    "epsilon_min",
    "max_steps",
    "episodes",
    "runs",
    "scale",
    "seed",
    "reward_clean",
    "reward_object",
    "reward_repeat",
];

/// Checks `curves`, `greedy` and `table` of a train report or a sweep result.
fn check_result(r: &Value, episodes: usize, what: &str) {
    keys_present(r, what, &["total_steps", "curves", "greedy", "table"]);
    assert!(r["total_steps"].as_u64().is_some_and(|n| n > 0), "{what}");
    keys_present(&r["curves"], &format!("{what}.curves"), &CURVES);
    for k in CURVES {
        let arr = r["curves"][k]
            .as_array()
            .unwrap_or_else(|| panic!("{what}.curves.{k} is not an array"));
        assert_eq!(arr.len(), episodes, "{what}.curves.{k} length");
        assert!(
            arr.iter().all(|x| x.as_f64().is_some_and(f64::is_finite)),
            "{what}.curves.{k} holds a non-number: {arr:?}"
        );
    }
    for x in r["curves"]["success_rate"].as_array().unwrap() {
        let x = x.as_f64().unwrap();
        assert!((0.0..=1.0).contains(&x), "{what}: success rate {x}");
    }
    keys_present(&r["greedy"], &format!("{what}.greedy"), &GREEDY);
    assert!(r["greedy"]["sequence"].is_array());
    assert!(r["greedy"]["terminated"].is_boolean());
    keys_present(&r["table"], &format!("{what}.table"), &TABLE);
}

#[test]
fn train_json_has_every_key_and_the_3x3_defaults() {
    let v = json(&["train", "--runs", "20", "--format", "json"]);
    keys_present(
        &v,
        "report",
        &["config", "total_steps", "curves", "greedy", "table"],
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
    let mut want = qsd::presets::Preset::Paper3x3.config();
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
    keys_present(&v, "sweep", &["config", "results", "optimum_scale"]);
    keys_present(&v["config"], "sweep.config", &CONFIG);
    let results = v["results"].as_array().expect("results array");
    assert_eq!(results.len(), scales.len());
    for (i, (r, &s)) in results.iter().zip(&scales).enumerate() {
        assert_eq!(r["scale"].as_f64(), Some(s), "results[{i}].scale");
        check_result(r, 30, &format!("results[{i}]"));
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
    let header =
        "episode,success_rate,mean_reward,mean_steps,mean_episode_distance,mean_step_distance";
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
        assert_eq!(fields.len(), 6, "row {i}: {line}");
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
        text.contains("max succ%") && text.contains("greedy policy"),
        "{text}"
    );
    let text = ok(&["sweep", "--runs", "3", "--scales", "0,0.2"]);
    assert!(text.contains("optimum s ="), "{text}");
}

/// A fresh, unique scratch directory, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("qsd-cli-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        Scratch(dir)
    }

    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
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
fn bad_input_exits_2_with_one_line_naming_the_field() {
    // (arguments, a word the message must contain). None of these may train: every one is
    // refused before the first run, so stdout stays empty.
    let cases: &[(&[&str], &str)] = &[
        (&["train", "--alpha", "0"], "alpha"),
        (&["train", "--alpha", "1.5"], "alpha"),
        (&["train", "--alpha", "nan"], "alpha"),
        (&["train", "--alpha", "abc"], "alpha"),
        (&["train", "--alpha", "inf"], "alpha"),
        (&["train", "--gamma", "2"], "gamma"),
        (&["train", "--epsilon", "-0.1"], "epsilon"),
        (&["train", "--epsilon-min", "0.5"], "epsilon-min"),
        (&["train", "--epsilon-decay", "0"], "epsilon-decay"),
        (&["train", "--runs", "0"], "runs"),
        (&["train", "--runs", "-1"], "runs"),
        (&["train", "--runs", "99999999999"], "runs"),
        (&["train", "--episodes", "0"], "episodes"),
        (&["train", "--max-steps", "0"], "max-steps"),
        (&["train", "--max-steps", "4294967296"], "max-steps"),
        (&["train", "--grid", "9x9"], "grid"),
        (&["train", "--grid", "abc"], "grid"),
        (&["train", "--grid", "0x3"], "grid"),
        (&["train", "--objects", "0,1,2,3,4,5,6,7,8"], "objects"),
        (&["train", "--objects", "12"], "objects"),
        (&["train", "--objects", "x"], "objects"),
        (&["train", "--start", "9"], "start"),
        (&["train", "--preset", "nope"], "preset"),
        (&["train", "--algorithm", "nope"], "algorithm"),
        (&["train", "--distance", "nope"], "distance"),
        (&["train", "--format", "nope"], "format"),
        (&["train", "--scale", "-1"], "scale"),
        (&["train", "--seed", "-5"], "seed"),
        (&["train", "--seed", "9007199254740992"], "seed"),
        (&["train", "--reward-clean", "1e9"], "reward-clean"),
        (&["sweep", "--scales", "0,x"], "scales"),
        (&["sweep", "--scales", "0,-1"], "scale"),
        (&["sweep", "--format", "nope"], "format"),
        (&["figures", "--scales", "0,x", "--out", "unused"], "scales"),
        // Negative values get their field's own message, not "unknown flag".
        (&["train", "--start", "-1"], "start"),
        (&["train", "--objects", "-1"], "objects"),
        (&["train", "--grid", "-3x3"], "grid"),
        (&["sweep", "--scales", "-1"], "scales"),
        // Numbers are decimal, as in JSON: no hexadecimal, no infinities.
        (&["train", "--alpha", "0x1"], "alpha"),
        (&["train", "--runs", "0x10"], "runs"),
        (&["train", "--runs", "2.5"], "runs"),
        (&["train", "--runs", "1", "--runs", "2"], "runs"),
        (&["sweep", "--scales", "0,5000"], "scales"),
        (&["optimum", "--format", "csv"], "format"),
    ];
    let mut failures = Vec::new();
    let mut check = |args: &[&str], field: &str| {
        let out = qsd(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let lines: Vec<&str> = stderr.lines().collect();
        let problem = if out.status.code() != Some(2) {
            Some(format!("exit {:?}", out.status.code()))
        } else if lines.len() != 1 || lines[0].trim().is_empty() {
            Some(format!("{} stderr lines", lines.len()))
        } else if !lines[0].contains(field) {
            Some(format!("message does not name {field:?}"))
        } else if !out.stdout.is_empty() {
            Some("printed to stdout".to_string())
        } else {
            None
        };
        if let Some(p) = problem {
            failures.push(format!("qsd {args:?}: {p}; stderr: {stderr:?}"));
        }
        stderr.into_owned()
    };
    for (args, field) in cases {
        check(args, field);
    }
    // The table too big for memory says how big it is (and so needs no training to refuse).
    let msg = check(&["train", "--grid", "5x5", "--objects", "none"], "grid");
    assert!(
        msg.contains("5x5") && msg.contains("GiB") && msg.contains("32 MiB"),
        "size not mentioned: {msg}"
    );
    // A range error gives the allowed range, in the documented form.
    let msg = check(&["train", "--alpha", "1.5"], "alpha");
    assert_eq!(msg.trim_end(), "qsd: alpha: must be in (0, 1], got 1.5");
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

/// The core's resolution rule: a paper grid however written picks its preset; a named preset
/// keeps its values on another grid, which brings the paper's objects.
#[test]
fn presets_and_grids_resolve_by_one_rule() {
    let config = |args: &[&str]| {
        let mut all = vec![
            "train",
            "--runs",
            "1",
            "--episodes",
            "1",
            "--format",
            "json",
        ];
        all.extend_from_slice(args);
        json(&all)["config"].clone()
    };
    let paper_4x4 = config(&["--preset", "paper-4x4"]);
    for grid in ["4x4", "4X4", "04x4", "4x04"] {
        assert_eq!(config(&["--grid", grid]), paper_4x4, "--grid {grid}");
    }
    let c = config(&["--preset", "paper-3x3", "--grid", "4x4"]);
    assert_eq!(
        (&c["preset"], &c["objects"]),
        (&Value::from("paper-3x3"), &serde_json::json!([5, 6, 9, 10]))
    );
    let c = config(&["--preset", "paper-4x4", "--grid", "3x3"]);
    assert_eq!(
        (&c["objects"], &c["max_steps"]),
        (&serde_json::json!([4]), &Value::from(13))
    );
    assert_eq!(config(&["--scale", "1e-1"])["scale"], 0.1);
    // -0 is a valid scale factor, not a flag.
    ok(&[
        "sweep",
        "--runs",
        "1",
        "--episodes",
        "1",
        "--scales",
        "-0,0.1",
    ]);
}

#[test]
fn help_lists_what_the_schema_allows() {
    let train = ok(&["train", "--help"]);
    for name in [
        "q, qsd, sarsa, expected-sarsa, shaped, aware",
        "paper-3x3, paper-4x4",
        "euclidean, paper-literal, metres, joint, time",
    ] {
        assert!(train.contains(name), "train --help lacks {name}");
    }
    let top = ok(&["--help"]);
    assert!(top.contains("How a configuration is resolved"));
    let optimum = ok(&["optimum", "--help"]);
    assert!(
        optimum.contains("table, json") && !optimum.contains("csv"),
        "{optimum}"
    );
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
fn optimum_reports_the_hand_checkable_shortest_tours() {
    // The paper's layouts: a ring of unit moves around the objects, first move free.
    for (grid, length, steps) in [("3x3", 7.0, 8), ("4x4", 11.0, 12)] {
        let v = json(&["optimum", "--grid", grid, "--format", "json"]);
        keys_present(
            &v,
            "optimum",
            &[
                "grid",
                "objects",
                "distance",
                "start",
                "optimal_tour_length",
                "tour",
                "optimal_steps",
            ],
        );
        assert_eq!(v["optimal_tour_length"], length, "{grid}");
        assert_eq!(v["optimal_steps"], steps, "{grid}");
        assert_eq!(v["tour"].as_array().unwrap().len(), steps, "{grid}");
    }
    // An arm that starts over the centre of an empty 3x3 pays one unit to reach the ring.
    let v = json(&[
        "optimum",
        "--grid",
        "3x3",
        "--objects",
        "none",
        "--start",
        "4",
        "--format",
        "json",
    ]);
    assert_eq!(v["optimal_tour_length"], 8.0);
}

#[test]
fn greedy_reports_its_gap_to_the_shortest_tour() {
    let v = json(&["train", "--runs", "5", "--format", "json"]);
    let g = &v["greedy"];
    assert_eq!(g["optimal_tour_length"], 7.0);
    let distance = g["sequence_distance"].as_f64().unwrap();
    match g["gap"].as_f64() {
        Some(gap) => assert!((gap - (distance / 7.0 - 1.0)).abs() < 1e-12 && gap >= 0.0),
        None => assert_eq!(g["terminated"], false),
    }
}

#[test]
fn optimum_in_metres_is_the_ring_times_the_cell_size() {
    let v = json(&[
        "optimum",
        "--grid",
        "3x3",
        "--distance",
        "metres",
        "--format",
        "json",
    ]);
    assert_eq!(v["distance"], "metres");
    assert_eq!(v["optimal_tour_length"], 1.75, "7 unit moves of 0.25 m");
    for distance in ["joint", "time"] {
        let v = json(&[
            "optimum",
            "--grid",
            "4x4",
            "--distance",
            distance,
            "--format",
            "json",
        ]);
        assert_eq!(v["distance"], distance);
        assert!(v["optimal_tour_length"].as_f64().is_some_and(|l| l > 0.0));
        assert_eq!(v["tour"].as_array().unwrap().len(), 12);
    }
}

#[test]
fn train_with_joint_costs_reports_joint_in_its_config() {
    let v = json(&[
        "train",
        "--distance",
        "joint",
        "--runs",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(v["config"]["distance"], "joint");
    check_result(&v, 100, "joint");
    // The reference line is in the same units: the joint-space shortest tour, not 7 cells.
    let optimum = json(&["optimum", "--distance", "joint", "--format", "json"]);
    assert_eq!(
        v["greedy"]["optimal_tour_length"],
        optimum["optimal_tour_length"]
    );
}

#[test]
fn every_distance_model_works_in_sweep_and_figures() {
    for distance in ["metres", "time"] {
        let v = json(&[
            "sweep",
            "--distance",
            distance,
            "--runs",
            "3",
            "--episodes",
            "10",
            "--scales",
            "0,0.1",
            "--format",
            "json",
        ]);
        assert_eq!(v["config"]["distance"], distance);
        assert_eq!(v["results"].as_array().unwrap().len(), 2);
    }
    let scratch = Scratch::new("figures-joint");
    let out = scratch.path().to_str().expect("UTF-8 temp path");
    let printed = ok(&[
        "figures",
        "--distance",
        "joint",
        "--runs",
        "3",
        "--episodes",
        "10",
        "--scales",
        "0,0.1",
        "--threads",
        "2",
        "--out",
        out,
    ]);
    assert_eq!(printed.lines().count(), 4, "{printed}");
}

#[test]
fn bad_distance_and_thread_counts_exit_2_naming_the_field() {
    let cases: &[(&[&str], &str)] = &[
        (&["train", "--distance", "meters"], "distance"),
        (&["optimum", "--distance", "radians"], "distance"),
        (&["train", "--threads", "0"], "threads"),
        (&["train", "--threads", "257"], "threads"),
        (&["train", "--threads", "-2"], "threads"),
        (&["train", "--threads", "abc"], "[1, 256]"),
        (&["sweep", "--threads"], "[1, 256]"),
        (&["sweep", "--threads", "0"], "threads"),
        (
            &["figures", "--threads", "1000", "--out", "unused"],
            "threads",
        ),
    ];
    for (args, field) in cases {
        let out = qsd(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "qsd {args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "qsd {args:?}: {stderr}");
        assert!(stderr.contains(field), "qsd {args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "qsd {args:?}");
    }
    let out = qsd(&["train", "--threads", "0"]);
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim_end(),
        "qsd: threads: must be in [1, 256], got 0"
    );
    let out = qsd(&["train", "--distance", "nope"]);
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(
        msg.contains("metres, joint, time"),
        "allowed names listed: {msg}"
    );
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

#[test]
fn compare_refuses_an_unknown_algorithm_in_one_line() {
    let out = qsd(&["compare", "--algorithms", "q,nope"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("qsd: algorithms: unknown \"nope\""),
        "{err}"
    );
}
