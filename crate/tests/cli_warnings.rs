#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! Settings that train but cannot succeed (`qsd::config::warnings`): the command trains as asked, exits
//! 0, says why on stderr (`warning: FIELD: MESSAGE`, one line each) and carries the same
//! warnings in its JSON, right after `config`.

mod common;
use common::*;
use serde_json::{json, Value};

/// The page's "Rows 3→4, then Columns 3→4": a 4×4 table, G5 its only object, 3×3's step limit.
const FOUR_BY_FOUR_G5: [&str; 8] = [
    "--preset",
    "paper-3x3",
    "--grid",
    "4x4",
    "--objects",
    "4",
    "--runs",
    "20",
];

const MAX_STEPS_10: &str = "max-steps 10 is below the 15 free cells: no episode can clean the table (raise it to at least 15)";

fn run(command: &str, more: &[&str]) -> (std::process::Output, Value, String) {
    let mut args = vec![command];
    args.extend_from_slice(&FOUR_BY_FOUR_G5);
    args.extend_from_slice(&["--episodes", "20", "--format", "json"]);
    args.extend_from_slice(more);
    let out = qsd(&args);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {:?}", out);
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    let value: Value = serde_json::from_str(&text).unwrap();
    (out, value, text)
}

fn stderr_lines(out: &std::process::Output) -> Vec<String> {
    String::from_utf8_lossy(&out.stderr)
        .lines()
        .map(str::to_owned)
        .collect()
}

/// `"warnings"` is the report's second key, right after `config`.
fn warnings_follow_config(text: &str) {
    let top: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("  \""))
        .filter_map(|l| l.split('"').next())
        .collect();
    assert_eq!(top[..2], ["config", "warnings"], "{top:?}");
}

#[test]
fn a_step_limit_below_the_free_cells_trains_warns_on_stderr_and_in_the_json() {
    let (out, report, text) = run("train", &[]);
    assert_eq!(
        stderr_lines(&out),
        vec![format!("warning: max-steps: {MAX_STEPS_10}")]
    );
    assert_eq!(
        report["warnings"],
        json!([{"field": "max-steps", "message": MAX_STEPS_10}])
    );
    warnings_follow_config(&text);
    // It trained as asked: every episode hit the step limit.
    assert!(report["curves"]["success_rate"]
        .as_array()
        .unwrap()
        .iter()
        .all(|p| p.as_f64() == Some(0.0)));
    // The table output says it on stderr too; stdout is the table as before.
    let table = qsd(&[
        "train",
        "--preset",
        "paper-3x3",
        "--grid",
        "4x4",
        "--objects",
        "4",
        "--runs",
        "5",
        "--episodes",
        "5",
    ]);
    assert_eq!(table.status.code(), Some(0));
    assert_eq!(
        stderr_lines(&table),
        vec![format!("warning: max-steps: {MAX_STEPS_10}")]
    );
    assert!(!String::from_utf8_lossy(&table.stdout).contains("warning"));
}

#[test]
fn sweeps_and_comparisons_carry_their_warnings() {
    let (out, sweep, text) = run("sweep", &["--scales", "0,0.1", "--algorithm", "q"]);
    let fields: Vec<&str> = sweep["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["field"].as_str().unwrap())
        .collect();
    assert_eq!(fields, ["max-steps", "algorithm"]);
    assert_eq!(stderr_lines(&out).len(), 2);
    assert!(stderr_lines(&out)[1]
        .starts_with("warning: algorithm: algorithm q (Eq. 1) has no distance term"));
    warnings_follow_config(&text);

    let (out, compare, text) = run("compare", &["--algorithms", "q,qsd", "--scale", "0.1"]);
    assert_eq!(
        compare["warnings"],
        json!([{"field": "max-steps", "message": MAX_STEPS_10}]),
        "q beside qsd is the comparison's point, not a warning"
    );
    assert_eq!(stderr_lines(&out).len(), 1);
    warnings_follow_config(&text);
}

#[test]
fn the_paper_presets_print_no_warning_and_an_empty_list() {
    let out = qsd(&[
        "train",
        "--preset",
        "paper-4x4",
        "--runs",
        "5",
        "--episodes",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("\n  \"warnings\": [],\n"), "{text}");
    warnings_follow_config(&text);
}

#[test]
fn a_bad_flag_is_still_one_line_with_no_warning_before_it() {
    let out = qsd(&[
        "train",
        "--preset",
        "paper-3x3",
        "--grid",
        "4x4",
        "--objects",
        "4",
        "--alpha",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr_lines(&out),
        vec!["qsd: alpha: must be in (0, 1], got 2".to_string()]
    );
}
