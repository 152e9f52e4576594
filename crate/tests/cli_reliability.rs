#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! The `qsd` binary when its surroundings fail: stdout closed early (exit 0, nothing said) or
//! full (exit 1, one line), stderr full, an unusable `--out` (exit 2 before any training), and
//! lists too long to train. Never a panic (exit 101) or a hang.

use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// No invocation may take longer than this (a hang is a failure, not a stuck CI job).
const TIMEOUT: Duration = Duration::from_secs(60);

fn spawn(args: &[&str], stdout: Stdio, stderr: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_qsd"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .expect("spawn qsd")
}

/// Waits for `child`, killing it (and failing) after [`TIMEOUT`].
fn wait(mut child: Child, args: &[&str]) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait qsd") {
            return status;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!("qsd {args:?} did not finish within {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Runs `qsd args…` with stdout going to `stdout`; returns the exit status and stderr.
fn run_to(args: &[&str], stdout: Stdio) -> (ExitStatus, String) {
    let mut child = spawn(args, stdout, Stdio::piped());
    let mut err_pipe = child.stderr.take().unwrap();
    let err = std::thread::spawn(move || {
        let mut text = String::new();
        err_pipe.read_to_string(&mut text).unwrap();
        text
    });
    let status = wait(child, args);
    (status, err.join().unwrap())
}

fn dev_full() -> Stdio {
    Stdio::from(
        File::options()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full"),
    )
}

/// A fresh, empty scratch directory for this test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("qsd-reliability-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Asserts a refusal or I/O failure: `code`, and one line on stderr starting `qsd: <start>`.
fn one_line(status: ExitStatus, stderr: &str, code: i32, start: &str) {
    assert_eq!(status.code(), Some(code), "stderr: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "one line: {stderr:?}");
    assert!(
        stderr.starts_with(&format!("qsd: {start}")),
        "expected `qsd: {start}…`, got {stderr:?}"
    );
}

#[test]
fn a_reader_that_goes_away_early_ends_the_command_quietly() {
    // ~6000 CSV rows or ~5000 episodes of JSON: far more than a pipe buffers.
    let cases: [&[&str]; 3] = [
        &[
            "sweep",
            "--runs",
            "2",
            "--episodes",
            "3000",
            "--scales",
            "0,0.1",
            "--format",
            "csv",
        ],
        &[
            "train",
            "--runs",
            "2",
            "--episodes",
            "5000",
            "--format",
            "json",
        ],
        &[
            "compare",
            "--runs",
            "2",
            "--episodes",
            "3000",
            "--algorithms",
            "q,qsd",
            "--format",
            "csv",
        ],
    ];
    for args in cases {
        let mut child = spawn(args, Stdio::piped(), Stdio::piped());
        let mut out = child.stdout.take().unwrap();
        let mut first = [0u8; 10];
        out.read_exact(&mut first).unwrap();
        drop(out); // like `| head -c 10`
        let mut err_pipe = child.stderr.take().unwrap();
        let status = wait(child, args);
        let mut err = String::new();
        err_pipe.read_to_string(&mut err).unwrap();
        assert_eq!(status.code(), Some(0), "qsd {args:?}: {err}");
        assert_eq!(err, "", "qsd {args:?} says nothing");
    }
}

#[test]
fn a_full_stdout_is_one_line_and_exit_1() {
    let dir = scratch("full");
    let out = dir.join("figs");
    let out = out.to_str().unwrap();
    let cases: [&[&str]; 7] = [
        &["--help"],
        &["sweep", "--help"],
        &["train", "--runs", "3", "--format", "json"],
        &[
            "sweep", "--runs", "3", "--scales", "0,0.1", "--format", "csv",
        ],
        &["compare", "--runs", "3", "--algorithms", "q,sarsa"],
        &["optimum"],
        &["figures", "--runs", "3", "--scales", "0,0.1", "--out", out],
    ];
    for args in cases {
        let (status, err) = run_to(args, dev_full());
        one_line(status, &err, 1, "cannot write to stdout:");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_full_stderr_never_panics() {
    let child = spawn(&["train", "--alpha", "7"], Stdio::null(), dev_full());
    assert_eq!(wait(child, &[]).code(), Some(2));
    let child = spawn(&["train", "--nope"], Stdio::null(), dev_full());
    assert_eq!(wait(child, &[]).code(), Some(2));
}

#[test]
fn figures_refuses_an_unusable_out_before_training() {
    let dir = scratch("out");
    let file = dir.join("taken.svg");
    std::fs::write(&file, "not a directory").unwrap();
    let under_file = file.join("figs");
    // A run that would take hours: refused at once, or this test times out.
    let huge = ["--runs", "1000000", "--episodes", "100000"];
    for (out, start) in [(&file, "out: "), (&under_file, "out: ")] {
        let mut args = vec!["figures", "--out", out.to_str().unwrap()];
        args.extend(huge);
        let (status, err) = run_to(&args, Stdio::null());
        one_line(status, &err, 2, start);
        assert!(err.contains(out.to_str().unwrap()), "{err}");
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a directory");
    // Bad flags are reported before --out is touched: no directory is created.
    let fresh = dir.join("fresh");
    let (status, err) = run_to(
        &["figures", "--alpha", "7", "--out", fresh.to_str().unwrap()],
        Stdio::null(),
    );
    one_line(status, &err, 2, "alpha: ");
    assert!(!fresh.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn figures_are_whole_files_and_no_temporary_is_left() {
    let dir = scratch("whole");
    let out = dir.join("a/b");
    let args = [
        "figures",
        "--runs",
        "3",
        "--scales",
        "0,0.1",
        "--out",
        out.to_str().unwrap(),
    ];
    let (status, err) = run_to(&args, Stdio::null());
    assert!(status.success(), "{err}");
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "distance.svg",
            "figures.json",
            "normalised.svg",
            "reproduction.svg",
            "reward.svg",
            "success.svg"
        ]
    );
    for n in names.iter().filter(|n| n.ends_with(".svg")) {
        let svg = std::fs::read_to_string(Path::new(&out).join(n)).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{n}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_algorithm_list_longer_than_the_algorithms_is_refused() {
    let many = vec!["q"; 3000].join(",");
    for list in [many.as_str(), "q,qsd,q"] {
        let (status, err) = run_to(
            &["compare", "--runs", "2", "--algorithms", list],
            Stdio::null(),
        );
        one_line(status, &err, 2, "algorithms: \"q\" given twice");
    }
}

#[test]
fn a_thousand_scales_are_refused_naming_the_count() {
    let many = vec!["0.1"; 1000].join(",");
    let (status, err) = run_to(&["sweep", "--runs", "2", "--scales", &many], Stdio::null());
    one_line(
        status,
        &err,
        2,
        "scales: give 1 to 64 scale factors, got 1000",
    );
}

#[test]
fn a_huge_scale_factor_is_shown_briefly() {
    let (status, err) = run_to(
        &["sweep", "--runs", "2", "--scales", "0,1e308"],
        Stdio::null(),
    );
    one_line(
        status,
        &err,
        2,
        "scales: must be in [0, 1000] (each), got 1e308",
    );
    assert_eq!(
        err.trim_end(),
        "qsd: scales: must be in [0, 1000] (each), got 1e308"
    );
}
