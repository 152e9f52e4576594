#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! The `qsd` binary's handling of what it is given: the core's resolution rule, the help the
//! schema writes, and bad input (exit 2, one line on stderr naming the field).

mod common;
use common::*;
use serde_json::Value;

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
