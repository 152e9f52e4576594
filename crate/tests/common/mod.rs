//! Shared by the `qsd` binary's integration tests: running it with a timeout, and the JSON
//! vocabulary every report must have.
#![allow(dead_code)] // each test crate uses its own part of this

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// No invocation here may take longer than this (a hang is a failure, not a stuck CI job).
pub const TIMEOUT: Duration = Duration::from_secs(60);

/// Runs `qsd args…` with a timeout; returns its output.
pub fn qsd(args: &[&str]) -> Output {
    qsd_in(None, args)
}

/// Runs `qsd args…` in `dir` (or here) with a timeout; returns its output.
pub fn qsd_in<A: AsRef<std::ffi::OsStr> + std::fmt::Debug>(
    dir: Option<&Path>,
    args: &[A],
) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_qsd"));
    if let Some(dir) = dir {
        command.current_dir(dir);
    }
    let mut child = command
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
pub fn ok(args: &[&str]) -> String {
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
pub fn json(args: &[&str]) -> Value {
    let text = ok(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("qsd {args:?}: bad JSON ({e}): {text}"))
}

pub fn keys_present(v: &Value, what: &str, keys: &[&str]) {
    let obj = v
        .as_object()
        .unwrap_or_else(|| panic!("{what} is not an object: {v}"));
    for k in keys {
        assert!(obj.contains_key(*k), "{what} lacks key {k:?}: {v}");
    }
}

/// The keys of `curves` and, the same, of `curves_stderr`.
pub const CURVES: [&str; 6] = [
    "success_rate",
    "clean_success_rate",
    "mean_reward",
    "mean_steps",
    "mean_episode_distance",
    "mean_step_distance",
];
pub const GREEDY: [&str; 9] = [
    "success_rate",
    "mean_steps",
    "mean_distance",
    "sequence",
    "sequence_distance",
    "terminated",
    "optimal_tour_length",
    "gap",
    "tours",
];
pub const TOURS: [&str; 6] = [
    "runs",
    "mean_length",
    "min_length",
    "max_length",
    "gap_bin_width",
    "gap_histogram",
];
/// The keys of a sweep report.
pub const SWEEP: [&str; 7] = [
    "config",
    "results",
    "optimum_scale",
    "balanced_scale",
    "optimum_at_edge",
    "balanced_at_edge",
    "pareto_front",
];
/// The keys of one sweep result (a train result's, less `config`, plus these).
pub const SCALE_RESULT: [&str; 3] = ["scale", "normalised", "paper"];
pub const TABLE: [&str; 5] = [
    "max_success_rate",
    "success_episode_count",
    "total_distance",
    "min_distance",
    "distance_episode_count",
];
pub const CONFIG: [&str; 20] = [
    "preset",
    "grid",
    "objects",
    "algorithm",
    "distance",
    "start",
    "success",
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

/// Checks `curves`, `curves_stderr`, `greedy` and `table` of a train report or a sweep result.
pub fn check_result(r: &Value, episodes: usize, what: &str) {
    keys_present(
        r,
        what,
        &["total_steps", "curves", "curves_stderr", "greedy", "table"],
    );
    check_stderr(
        &r["curves_stderr"],
        episodes,
        &format!("{what}.curves_stderr"),
    );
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
    let tours = &r["greedy"]["tours"];
    keys_present(tours, &format!("{what}.greedy.tours"), &TOURS);
    // The histogram counts exactly the runs whose greedy policy cleans the table.
    let counted: u64 = tours["gap_histogram"]
        .as_array()
        .unwrap_or_else(|| panic!("{what}.greedy.tours.gap_histogram is not an array"))
        .iter()
        .map(|n| n.as_u64().unwrap())
        .sum();
    assert_eq!(Some(counted), tours["runs"].as_u64(), "{what}.greedy.tours");
    keys_present(&r["table"], &format!("{what}.table"), &TABLE);
}

/// Checks a `curves_stderr`: the keys of `curves`, one entry per episode, each a standard error
/// (a finite number ≥ 0) or `null` (an episode fewer than two runs reached).
pub fn check_stderr(se: &Value, episodes: usize, what: &str) {
    keys_present(se, what, &CURVES);
    assert_eq!(
        se.as_object().unwrap().len(),
        CURVES.len(),
        "{what}: extra keys"
    );
    for k in CURVES {
        let arr = se[k]
            .as_array()
            .unwrap_or_else(|| panic!("{what}.{k} is not an array"));
        assert_eq!(arr.len(), episodes, "{what}.{k} length");
        let fine = |x: &Value| x.is_null() || x.as_f64().is_some_and(|x| x.is_finite() && x >= 0.0);
        assert!(arr.iter().all(fine), "{what}.{k}: {arr:?}");
    }
}

/// A fresh, unique scratch directory, removed when dropped.
pub struct Scratch(PathBuf);

impl Scratch {
    pub fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("qsd-cli-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        Scratch(dir)
    }

    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
