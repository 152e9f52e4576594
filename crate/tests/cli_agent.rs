//! A learned agent saved and loaded: `qsd train --save-q FILE [--run R]` and `qsd play --q FILE`.

mod common;

use common::{json, ok, qsd, Scratch};
use serde_json::Value;
use std::path::Path;

const TRAIN: [&str; 6] = ["train", "--preset", "paper-3x3", "--scale", "0.1", "--runs"];

/// `qsd args…` must fail with exit 2 and one line starting with `want`.
fn refused(args: &[&str], want: &str) {
    let out = qsd(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "qsd {args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "qsd {args:?}: {err}");
    assert!(
        err.starts_with(want),
        "qsd {args:?}: {err:?} does not start with {want:?}"
    );
    assert!(out.stdout.is_empty(), "qsd {args:?} printed something");
}

fn save(dir: &Path, name: &str, extra: &[&str]) -> (String, String) {
    let file = dir.join(name);
    let path = file.to_str().unwrap().to_string();
    let mut args: Vec<&str> = TRAIN.to_vec();
    args.extend(["20", "--format", "json", "--save-q", &path]);
    args.extend(extra);
    let report = ok(&args);
    (path, report)
}

#[test]
fn save_then_play_round_trips_the_run() {
    let scratch = Scratch::new("agent-round-trip");
    std::fs::create_dir_all(scratch.path()).unwrap();
    let (path, report) = save(scratch.path(), "run3.json", &["--run", "3"]);
    // The report is the one train prints without --save-q, byte for byte.
    let mut plain: Vec<&str> = TRAIN.to_vec();
    plain.extend(["20", "--format", "json"]);
    assert_eq!(report, ok(&plain));
    // The file is the core's for run 3, byte for byte (what the page saves).
    let text = std::fs::read_to_string(&path).unwrap();
    let mut c = qsd::config::presets::Preset::Paper3x3.config();
    (c.scale, c.runs) = (0.1, 20);
    let mut insp = qsd::inspect::Inspector::new(c.check().unwrap(), 3).unwrap();
    insp.finish();
    assert_eq!(text, insp.q_file().to_text());
    let file: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        (file["format"].as_str(), file["run"].as_u64()),
        (Some("qsd-q-table"), Some(3))
    );
    assert_eq!(file["config"]["scale"].as_f64(), Some(0.1));
    // Played back: the loaded table's greedy tour, the same each time.
    let played = json(&["play", "--q", &path, "--format", "json"]);
    assert_eq!(played, json(&["play", "--q", &path, "--format", "json"]));
    let loaded = qsd::inspect::qfile::parse(&text).unwrap();
    let tour = loaded.greedy_tour();
    let seq: Vec<u64> = tour.sequence.iter().map(|&g| g as u64).collect();
    let got: Vec<u64> = played["tour"]["sequence"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g.as_u64().unwrap())
        .collect();
    assert_eq!(got, seq);
    assert_eq!(played["run"].as_u64(), Some(3));
    assert_eq!(played["optimal_tour_length"].as_f64(), Some(7.0));
    assert_eq!(
        played["tour"]["terminated"].as_bool(),
        Some(tour.terminated)
    );
    let table = ok(&["play", "--q", &path]);
    assert!(
        table.contains("run 3 of grid 3x3") && table.contains("greedy tour ["),
        "{table}"
    );
    assert!(table.contains("shortest tour 7.000"), "{table}");
}

#[test]
fn run_zero_is_the_default_and_aware_rows_carry_the_arm() {
    let scratch = Scratch::new("agent-aware");
    std::fs::create_dir_all(scratch.path()).unwrap();
    let (path, _) = save(scratch.path(), "aware.json", &["--algorithm", "aware"]);
    let file: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(file["run"].as_u64(), Some(0));
    let rows = file["rows"].as_array().unwrap();
    assert!(rows
        .iter()
        .all(|r| r["arm"].is_u64() || r["arm"] == "start"));
    assert!(rows.iter().all(|r| r["state"].as_str().unwrap().len() == 9));
    let played = json(&["play", "--q", &path, "--format", "json"]);
    assert_eq!(played["config"]["algorithm"], "aware");
}

#[test]
fn bad_files_are_refused_with_what_differs() {
    let scratch = Scratch::new("agent-bad");
    std::fs::create_dir_all(scratch.path()).unwrap();
    let (path, report) = save(scratch.path(), "good.json", &[]);
    let write = |name: &str, text: &str| {
        let p = scratch.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    // A train report is JSON, but not one of our Q-table files.
    let report_file = write("report.json", &report);
    refused(
        &["play", "--q", &report_file],
        "qsd: q: not a Q-SD Lab Q-table file",
    );
    let broken = write("broken.json", "{\"format\": \"qsd-q-table\", ");
    refused(&["play", "--q", &broken], "qsd: q: not JSON");
    // One of ours, edited so that it no longer fits its layout.
    let good = std::fs::read_to_string(&path).unwrap();
    let mut v: Value = serde_json::from_str(&good).unwrap();
    v["rows"][0]["state"] = "0000-000".into();
    let short = write("short.json", &v.to_string());
    refused(
        &["play", "--q", &short],
        "qsd: q: rows[0].state: \"0000-000\" has 8 characters; the 3x3 grid needs one per cell (9)",
    );
    v["rows"][0]["state"] = "0000-0000".into();
    v["config"]["objects"] = serde_json::json!([3]);
    let moved = write("moved.json", &v.to_string());
    refused(
        &["play", "--q", &moved],
        "qsd: q: rows[0].state: \"0000-0000\": G4 holds an object in this layout",
    );
    let missing = scratch.path().join("absent.json");
    refused(
        &["play", "--q", missing.to_str().unwrap()],
        "qsd: q: cannot read",
    );
    refused(
        &["play", "--q", &path, "--format", "csv"],
        "qsd: format: invalid value \"csv\"",
    );
}

#[test]
fn bad_save_flags_are_refused_before_training() {
    let scratch = Scratch::new("agent-flags");
    std::fs::create_dir_all(scratch.path()).unwrap();
    let file = scratch.path().join("q.json");
    let file = file.to_str().unwrap();
    let mut args: Vec<&str> = TRAIN.to_vec();
    args.extend(["20", "--save-q", file, "--run", "20"]);
    refused(
        &args,
        "qsd: run: must be a run 0 to 19 of the 20 runs, got 20",
    );
    args.pop();
    args.push("-1");
    refused(&args, "qsd: run: must be a run 0 to 19, got \"-1\"");
    refused(
        &["train", "--run", "2"],
        "qsd: run: chooses the run --save-q writes",
    );
    let nowhere = scratch.path().join("no/such/dir/q.json");
    refused(
        &["train", "--save-q", nowhere.to_str().unwrap()],
        "qsd: save-q: cannot write",
    );
    refused(
        &["train", "--save-q", scratch.path().to_str().unwrap()],
        "qsd: save-q: cannot write",
    );
    assert!(!Path::new(file).exists());
}
