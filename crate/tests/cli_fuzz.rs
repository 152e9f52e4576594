#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! A net under the command line: random argument vectors built from the real flag names of
//! every subcommand and hostile values (negative, huge, NaN, empty, unicode, repeated flags,
//! lists of 1000 items). Whatever the input, `qsd` must answer 0 or 2 (with one line on stderr
//! naming what it refused), never panic (101), die of a signal or hang.
//!
//! Every case passes `--runs` and `--episodes` from small or refused values (a repeat of either
//! is refused by the parser), and no value in the pools is a large valid count, so each case
//! trains at most a few thousand short episodes.

use proptest::prelude::*;
use proptest::test_runner::Config as ProptestConfig;
use std::path::{Path, PathBuf};

mod common;

const COMMANDS: [&str; 6] = ["train", "sweep", "compare", "optimum", "figures", "nope"];

/// Every flag of every subcommand (and one that none has).
const FLAGS: [&str; 27] = [
    "--preset",
    "--grid",
    "--objects",
    "--algorithm",
    "--distance",
    "--start",
    "--alpha",
    "--gamma",
    "--epsilon",
    "--epsilon-decay",
    "--epsilon-min",
    "--max-steps",
    "--episodes",
    "--runs",
    "--scale",
    "--seed",
    "--reward-clean",
    "--reward-object",
    "--reward-repeat",
    "--threads",
    "--format",
    "--scales",
    "--algorithms",
    "--out",
    "--help",
    "--version",
    "--bogus",
];

/// Refused values for `--runs` and `--episodes`.
const COUNTS: [&str; 10] = [
    "0",
    "-1",
    "-0",
    "1.5",
    "NaN",
    "",
    "4294967296",
    "99999999999999999999999",
    "٣",
    "2000000",
];

/// Hostile values for any flag. No large valid count: `--max-steps` takes at most 256 here.
fn values() -> Vec<String> {
    let mut v: Vec<String> = [
        "-1",
        "0",
        "-0",
        "1",
        "2",
        "0.5",
        "0.1",
        "1e308",
        "-1e308",
        "1e-320",
        "NaN",
        "nan",
        "inf",
        "-inf",
        "",
        " ",
        "9223372036854775808",
        "-9223372036854775809",
        "18446744073709551616",
        "340282366920938463463374607431768211456",
        "3x3",
        "4x4",
        "2x2",
        "1x1",
        "4x5",
        "0x0",
        "100x100",
        "3x",
        "٣",
        "é",
        "🦀",
        "\u{202e}",
        "none",
        ",",
        ",,,",
        "q",
        "qsd,sarsa",
        "aware",
        "shaped,aware,q",
        "paper-3x3",
        "paper-4x4",
        "euclidean",
        "paper-literal",
        "metres",
        "joint",
        "time",
        "table",
        "json",
        "csv",
        "0,4,8",
        "4,4",
        "1,2,3",
        "--runs",
        "-",
        "=",
        "256",
        "257",
    ]
    .map(String::from)
    .to_vec();
    let list =
        |item: &dyn Fn(usize) -> String, n: usize| (0..n).map(item).collect::<Vec<_>>().join(",");
    v.push(list(&|_| "0.1".to_string(), 1000));
    v.push(list(&|i| i.to_string(), 1000));
    v.push(list(&|i| (i as f64 * 0.5).to_string(), 64));
    v.push(list(&|_| "q".to_string(), 1000));
    v.push("x".repeat(10_000));
    v
}

/// A fresh directory the cases run in (relative `--out` values land there).
fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("qsd-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `qsd args…` in `dir`; returns (exit code, stderr), failing on a hang.
fn run(dir: &Path, args: &[String]) -> (Option<i32>, String) {
    let out = common::qsd_in(Some(dir), args);
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The flags `command` takes (all of them for an unknown command).
fn own_flags(command: &str) -> Vec<&'static str> {
    let extra: &[&str] = match command {
        "train" => &["--threads", "--format"],
        "sweep" => &["--threads", "--scales", "--format"],
        "compare" => &["--algorithms", "--threads", "--format"],
        "optimum" => &["--format"],
        "figures" => &["--threads", "--scales", "--out"],
        _ => return FLAGS.to_vec(),
    };
    FLAGS[..19].iter().chain(extra).copied().collect()
}

/// Values `flag` accepts (the generator mixes them with [`values`] so that many cases get
/// past the parser and train). No large counts: `--max-steps` takes at most 50 here.
fn good(flag: &str) -> Vec<String> {
    let v: &[&str] = match flag {
        "--preset" => &["paper-3x3", "paper-4x4"],
        "--grid" => &["3x3", "4x4", "2x2", "1x1", "2x3", "4x5"],
        "--objects" => &["none", "4", "0,8", "0,4,8", "5,10"],
        "--algorithm" => &["q", "qsd", "sarsa", "expected-sarsa", "shaped", "aware"],
        "--distance" => &["euclidean", "paper-literal", "metres", "joint", "time"],
        "--start" => &["0", "4", "8", "15"],
        "--max-steps" => &["1", "2", "50"],
        "--episodes" | "--runs" => &["1", "2", "3"],
        "--seed" => &["0", "7", "9007199254740991"],
        "--threads" => &["1", "2", "256"],
        "--format" => &["table", "json", "csv"],
        "--scales" => &["0", "0,0.1", "0.1,0.1", "1000,0"],
        "--algorithms" => &["q", "q,qsd", "sarsa,aware,shaped", "expected-sarsa"],
        "--out" => &["figs", "a/b", "figs/../figs2"],
        _ => &["0", "0.1", "0.5", "1", "0.99", "1e-320", "2", "-1"],
    };
    let mut v: Vec<String> = v.iter().map(|s| s.to_string()).collect();
    if flag == "--scales" {
        v.push(
            (0..64)
                .map(|i| (f64::from(i) * 0.5).to_string())
                .collect::<Vec<_>>()
                .join(","),
        );
    }
    v
}

/// A flag of `command` (sometimes any flag, so other commands' flags and repeats occur) and a
/// value for it: one it accepts or a hostile one.
fn pair(command: &'static str) -> impl Strategy<Value = (String, String)> {
    prop_oneof![
        9 => prop::sample::select(own_flags(command)),
        1 => prop::sample::select(FLAGS.to_vec()),
    ]
    .prop_flat_map(|flag| {
        let value = prop_oneof![
            3 => prop::sample::select(good(flag)),
            2 => prop::sample::select(values()),
        ];
        (Just(flag.to_string()), value)
    })
}

/// A command line: a subcommand, `--runs` and `--episodes` (small, or refused), then up to
/// five flag-value pairs, and for `figures` usually a real `--out`.
fn argv() -> impl Strategy<Value = Vec<String>> {
    let count = || {
        prop_oneof![
            4 => prop::sample::select(vec!["1", "2", "3", "20"]),
            1 => prop::sample::select(COUNTS.to_vec()),
        ]
    };
    prop_oneof![9 => prop::sample::select(COMMANDS[..5].to_vec()), 1 => Just(COMMANDS[5])]
        .prop_flat_map(move |command| {
            (
                Just(command),
                count(),
                count(),
                prop::collection::vec(pair(command), 0..6),
                any::<bool>(),
            )
        })
        .prop_map(|(command, runs, episodes, pairs, out)| {
            let mut args = vec![command.to_string()];
            args.extend(["--runs", runs, "--episodes", episodes].map(String::from));
            for (flag, value) in pairs {
                args.push(flag);
                args.push(value);
            }
            if out && command == "figures" {
                args.extend(["--out".to_string(), "figs".to_string()]);
            }
            args
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_command_line_exits_0_or_2_without_a_panic(args in argv()) {
        let dir = scratch();
        let (code, stderr) = run(&dir, &args);
        let _ = std::fs::remove_dir_all(&dir);
        prop_assert!(
            code == Some(0) || code == Some(2),
            "qsd {:?} exited {:?}: {}", args, code, stderr
        );
        prop_assert!(!stderr.contains("panicked"), "qsd {:?}: {}", args, stderr);
        if code == Some(2) {
            prop_assert_eq!(stderr.lines().count(), 1, "qsd {:?}: {}", args, stderr);
            // `qsd: <field>: …`: the message names what it refused first.
            let field = stderr
                .strip_prefix("qsd: ")
                .and_then(|rest| rest.split_once(": "))
                .map(|(field, _)| field);
            let named = field.is_some_and(|f| {
                !f.is_empty() && f.chars().all(|c| c.is_ascii_lowercase() || c == '-')
            });
            prop_assert!(named, "qsd {:?}: {}", args, stderr);
        }
    }
}
