#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
#![cfg(unix)]
//! The `qsd` binary against the command-line defects of issue 20 (the second reliability
//! round), one test each, named after the defect: `--save-q` writes through the file system,
//! the memory budget bounds what is measured, `play --q` reads a bounded amount, messages quote
//! little and escape control characters, and `figures` writes a set a reader can check.

mod common;

use common::{qsd, qsd_in, Scratch};
use std::os::unix::fs::FileTypeExt;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const TRAIN: [&str; 5] = ["train", "--runs", "3", "--episodes", "30"];

/// `qsd TRAIN… more…`.
fn train(dir: &Path, more: &[&str]) -> std::process::Output {
    let args: Vec<&str> = TRAIN.iter().chain(more).copied().collect();
    qsd_in(Some(dir), &args)
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Asserts exit `code` and one stderr line starting `qsd: <start>`.
fn one_line(out: &std::process::Output, code: i32, start: &str) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(code), "stderr: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err:?}");
    assert!(err.starts_with(&format!("qsd: {start}")), "{err:?}");
    err
}

fn is_q_file(bytes: &[u8]) -> bool {
    let text = String::from_utf8_lossy(bytes);
    text.starts_with("{\n  \"format\": \"qsd-q-table\"") && text.ends_with("}\n")
}

/// Runs `qsd args` to completion and returns its exit status and peak resident memory in
/// bytes (wait4's rusage of that one child, so other tests' children do not count).
fn peak_memory(args: &[&str]) -> (std::process::ExitStatus, u64) {
    let child = Command::new(env!("CARGO_BIN_EXE_qsd"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn qsd");
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: a zeroed rusage is valid; wait4 fills it for our own child.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let got = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(got, pid, "wait4");
    std::mem::forget(child); // reaped above
    use std::os::unix::process::ExitStatusExt;
    let status = std::process::ExitStatus::from_raw(status);
    (status, usage.ru_maxrss as u64 * 1024)
}

#[test]
fn issue20_1_save_q_follows_a_symlink_and_writes_devices_fifos_and_stdout_directly() {
    let dir = Scratch::new("r2-through");
    let d = dir.path();
    std::fs::create_dir_all(d).unwrap();
    // A symlink: its target is replaced, the link stays a link.
    std::fs::write(d.join("target.json"), "old").unwrap();
    std::os::unix::fs::symlink("target.json", d.join("link.json")).unwrap();
    assert!(train(d, &["--save-q", "link.json"]).status.success());
    let link = std::fs::symlink_metadata(d.join("link.json")).unwrap();
    assert!(link.file_type().is_symlink());
    assert!(is_q_file(&std::fs::read(d.join("target.json")).unwrap()));
    // A device stays a device.
    assert!(train(d, &["--save-q", "/dev/null"]).status.success());
    let null = std::fs::metadata("/dev/null").unwrap();
    assert!(null.file_type().is_char_device(), "/dev/null replaced");
    // A FIFO is written through, to its reader.
    let fifo = d.join("pipe");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    assert!(train(d, &["--save-q", "pipe"]).status.success());
    assert!(is_q_file(&reader.join().unwrap()));
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
    // `-` and /dev/stdout: the table on stdout, then the report.
    for name in ["-", "/dev/stdout"] {
        let out = train(d, &["--save-q", name, "--format", "json"]);
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        let (q, report) = text.split_at(text.find("}\n{").unwrap() + 2);
        assert!(is_q_file(q.as_bytes()), "{name}");
        assert!(
            report.starts_with("{\n  \"config\""),
            "{name}: {report:.40}"
        );
    }
    assert_eq!(
        names(d),
        ["link.json", "pipe", "target.json"],
        "no temporaries"
    );
}

#[test]
fn issue20_1_concurrent_saves_to_one_path_never_collide() {
    let dir = Scratch::new("r2-concurrent");
    let d = dir.path().to_path_buf();
    std::fs::create_dir_all(&d).unwrap();
    let runs: Vec<_> = (0..24)
        .map(|_| {
            let d = d.clone();
            std::thread::spawn(move || train(&d, &["--save-q", "q.json"]))
        })
        .collect();
    for r in runs {
        let out = r.join().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert!(is_q_file(&std::fs::read(d.join("q.json")).unwrap()));
    assert_eq!(names(&d), ["q.json"], "no temporaries");
}

#[test]
fn issue20_1_a_side_file_that_fails_loses_no_report() {
    let dir = Scratch::new("r2-full");
    std::fs::create_dir_all(dir.path()).unwrap();
    let out = train(dir.path(), &["--save-q", "/dev/full", "--format", "json"]);
    one_line(&out, 1, "save-q: cannot write /dev/full: ");
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("the report");
    assert_eq!(report["config"]["runs"], 3);
}

#[test]
fn issue20_1_a_signal_leaves_no_temporary() {
    for signal in ["INT", "TERM", "HUP"] {
        let dir = Scratch::new(&format!("r2-signal-{signal}"));
        let d = dir.path();
        std::fs::create_dir_all(d).unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_qsd"))
            .args([
                "train",
                "--runs",
                "100000",
                "--episodes",
                "1000",
                "--threads",
                "1",
            ])
            .args(["--save-q", "q.json"])
            .current_dir(d)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        // The temporary is created before training starts.
        let start = Instant::now();
        while names(d).is_empty() {
            assert!(start.elapsed() < Duration::from_secs(30), "no temporary");
            std::thread::sleep(Duration::from_millis(10));
        }
        assert!(
            names(d)[0].starts_with(".q.json.qsd-partial-"),
            "{:?}",
            names(d)
        );
        let id = child.id().to_string();
        let killed = Command::new("kill").args(["-s", signal, &id]).status();
        assert!(killed.unwrap().success());
        let status = child.wait().unwrap();
        use std::os::unix::process::ExitStatusExt;
        assert!(
            status.signal().is_some(),
            "{signal}: ended by it, {status:?}"
        );
        assert_eq!(names(d), Vec::<String>::new(), "{signal}: temporary left");
    }
}

#[test]
fn issue20_2_the_budget_bounds_the_measured_peak_and_output_is_streamed() {
    // Four scales of 20 000 episodes on 16 workers: the sums dominate (16 MB a worker).
    let args = [
        "sweep",
        "--episodes",
        "20000",
        "--runs",
        "16",
        "--max-steps",
        "1",
        "--threads",
        "16",
        "--scales",
        "0,0.1,0.2,0.3",
    ];
    let (status, peak) = peak_memory(&args);
    assert!(status.success());
    let mut c = qsd::config::presets::Preset::Paper3x3.config();
    (c.episodes, c.runs, c.max_steps) = (20_000, 16, 1);
    let base = c.check().unwrap();
    let exps = qsd::study::sweep::experiments(&base, &[0.0, 0.1, 0.2, 0.3]).unwrap();
    let estimate = qsd::run::budget::bytes_needed(&exps, 16);
    // The binary itself, its stacks and allocator slack: a few tens of MB.
    let slack = 48 << 20;
    assert!(
        peak <= estimate + slack,
        "peak {peak} over the estimate {estimate}"
    );
    // 64 scales x 4000 episodes of JSON is ~60 MB of text; it is streamed, never held.
    let scales: Vec<String> = (0..64)
        .map(|i| format!("{}", f64::from(i) / 100.0))
        .collect();
    let scales = scales.join(",");
    let sweep = |format: &'static str| {
        let args = [
            "sweep",
            "--episodes",
            "4000",
            "--runs",
            "2",
            "--max-steps",
            "1",
        ];
        let more = ["--threads", "1", "--scales", &scales, "--format", format];
        let all: Vec<&str> = args.iter().chain(&more).copied().collect();
        peak_memory(&all)
    };
    let (table, json) = (sweep("table"), sweep("json"));
    assert!(table.0.success() && json.0.success());
    assert!(
        json.1 < table.1 + (16 << 20),
        "json {} against table {}: the text is held",
        json.1,
        table.1
    );
}

#[test]
fn issue20_3_play_reads_a_bounded_amount() {
    let start = Instant::now();
    let (status, peak) = peak_memory(&["play", "--q", "/dev/zero"]);
    assert_eq!(status.code(), Some(2));
    assert!(peak < 400 << 20, "read {peak} bytes of /dev/zero");
    let out = qsd(&["play", "--q", "/dev/zero"]);
    one_line(&out, 2, "q: the file is larger than 256 MiB");
    // A large regular file is refused by its size, unread.
    let dir = Scratch::new("r2-large");
    std::fs::create_dir_all(dir.path()).unwrap();
    let big = dir.path().join("big.json");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(1 << 40)
        .unwrap();
    let out = qsd(&["play", "--q", big.to_str().unwrap()]);
    one_line(&out, 2, "q: the file is larger than 256 MiB");
    // `effect` reads two results the same way.
    let (status, peak) = peak_memory(&["effect", "/dev/zero", "/dev/zero"]);
    assert_eq!(status.code(), Some(2));
    assert!(peak < 200 << 20, "read {peak} bytes of /dev/zero");
    let out = qsd(&["effect", big.to_str().unwrap(), "/dev/zero"]);
    one_line(&out, 2, "a: the file is larger than 64 MiB");
    assert!(start.elapsed() < Duration::from_secs(30));
}

#[test]
fn issue20_8_the_error_line_quotes_at_most_80_characters() {
    let long = "x".repeat(100_000);
    for args in [
        vec!["train", "--grid", long.as_str()],
        vec!["train", "--preset", long.as_str()],
        vec!["compare", "--algorithms", long.as_str()],
        vec!["train", long.as_str()],
    ] {
        let out = qsd(&args);
        let err = one_line(&out, 2, "");
        assert!(err.len() < 400, "{} bytes: {:.200}", err.len(), err);
        assert!(err.contains("(100000 characters)"), "{err:.300}");
    }
    let dir = Scratch::new("r2-long");
    std::fs::create_dir_all(dir.path()).unwrap();
    let file = dir.path().join("long.json");
    std::fs::write(
        &file,
        format!("{{\"format\": \"{}\"}}", "f".repeat(10_000_000)),
    )
    .unwrap();
    let err = one_line(&qsd(&["play", "--q", file.to_str().unwrap()]), 2, "q: ");
    assert!(err.len() < 400, "{} bytes", err.len());
}

#[test]
fn issue20_10_figures_are_one_set_marked_by_its_manifest() {
    let dir = Scratch::new("r2-figures");
    let out = dir.path().join("out");
    let run = |grid: &str| {
        let args = ["figures", "--grid", grid, "--runs", "2", "--episodes", "20"];
        let more = ["--scales", "0,0.1", "--out", out.to_str().unwrap()];
        let all: Vec<&str> = args.iter().chain(&more).copied().collect();
        qsd(&all)
    };
    assert!(run("3x3").status.success());
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("figures.json")).unwrap()).unwrap();
    let set = manifest["set"].as_str().unwrap().to_string();
    assert_eq!(manifest["grid"], "3x3");
    for f in manifest["files"].as_array().unwrap() {
        let svg = std::fs::read_to_string(out.join(f.as_str().unwrap())).unwrap();
        assert!(svg.starts_with("<svg"), "{f}");
        assert!(svg.contains(&format!("<!-- qsd figures set {set} ")), "{f}");
    }
    // A set that cannot be finished (success.svg cannot be replaced) leaves no manifest
    // beside a mix of old and new files, and no temporary.
    std::fs::remove_file(out.join("success.svg")).unwrap();
    std::fs::create_dir_all(out.join("success.svg/blocked")).unwrap();
    let failed = run("4x4");
    one_line(&failed, 1, "out: cannot write figures to ");
    let left = names(&out);
    assert!(!left.contains(&"figures.json".to_string()), "{left:?}");
    assert!(left.iter().all(|n| !n.contains("qsd-partial")), "{left:?}");
}

#[test]
fn issue20_12_names_from_a_file_are_escaped_before_printing() {
    let dir = Scratch::new("r2-escape");
    let d = dir.path();
    std::fs::create_dir_all(d).unwrap();
    assert!(train(d, &["--save-q", "q.json"]).status.success());
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("q.json")).unwrap()).unwrap();
    let evil = "\u{1b}]0;PWNED\u{7}\u{1b}[2J";
    type Edit = fn(&mut serde_json::Value, &str);
    let edits: [Edit; 3] = [
        |v: &mut serde_json::Value, evil: &str| v["config"][evil] = 1.into(),
        |v: &mut serde_json::Value, evil: &str| v["config"]["algorithm"] = evil.into(),
        |v: &mut serde_json::Value, evil: &str| v[evil] = 1.into(),
    ];
    for edit in edits {
        let mut file = v.clone();
        edit(&mut file, evil);
        std::fs::write(d.join("evil.json"), file.to_string()).unwrap();
        let out = qsd_in(Some(d), &["play", "--q", "evil.json"]);
        let err = one_line(&out, 2, "q: ");
        assert!(!err.contains(['\u{1b}', '\u{7}']), "{err:?}");
        assert!(err.contains("\\u{1b}]0;PWNED\\u{7}"), "{err:?}");
    }
}

#[test]
fn issue20_17_assorted_wording() {
    let out = qsd(&["reproduce", "--distance", "joint"]);
    one_line(
        &out,
        2,
        "distance: reproduce compares with the paper's tables",
    );
    let table = qsd(&["train", "--runs", "2", "--episodes", "5"]);
    let table = String::from_utf8(table.stdout).unwrap();
    assert!(table.contains("algorithm qsd "), "{table}");
    // 8x8 with 18 free cells: the limit for 64 cells is 17, said exactly.
    let objects: Vec<String> = (0..46).map(|g| g.to_string()).collect();
    let out = qsd(&["train", "--grid", "8x8", "--objects", &objects.join(",")]);
    let err = one_line(&out, 2, "grid: a 8x8 grid with 18 free cells");
    assert!(err.contains("at most 17 free cells"), "{err}");
    assert!(!err.contains("about"), "{err}");
    // The old temporary name taken by a directory does not matter; a place where no
    // temporary can be made is refused before training, naming FILE and the temporary.
    let dir = Scratch::new("r2-partial");
    let d = dir.path();
    std::fs::create_dir_all(d.join("q.json.qsd-partial")).unwrap();
    assert!(train(d, &["--save-q", "q.json"]).status.success());
    assert!(is_q_file(&std::fs::read(d.join("q.json")).unwrap()));
    std::fs::write(d.join("file"), "x").unwrap();
    let out = train(d, &["--save-q", "file/q.json"]);
    let err = one_line(&out, 2, "save-q: cannot write file/q.json: ");
    assert!(
        err.contains("temporary file file/.q.json.qsd-partial-"),
        "{err}"
    );
}
