#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! `qsd effect A.json B.json`: the effect of B against A, checked against a computation of
//! its own from the two exported JSON texts (not the core's code), on two real trainings.

mod common;
use common::*;
use serde_json::Value;

/// Trains paper-3x3 at `scale` (100 runs, seed 1) into `dir/name`; returns the path.
fn train(dir: &Scratch, name: &str, scale: &str) -> String {
    let path = dir.path().join(name);
    let text = ok(&[
        "train",
        "--preset",
        "paper-3x3",
        "--scale",
        scale,
        "--runs",
        "100",
        "--seed",
        "1",
        "--format",
        "json",
    ]);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

/// A window mean and the bound on its standard error, from the JSON alone: the mean of the
/// episodes' means, and the mean of their standard errors (× √(n/(n−1)) for a success rate,
/// whose stored error is the binomial √(p(1−p)/n)).
fn window(r: &Value, curve: &str, first: usize, last: usize) -> (f64, f64) {
    let values = |key: &str| -> Vec<f64> {
        r[key][curve].as_array().unwrap()[first - 1..last]
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let k = (last + 1 - first) as f64;
    let n = r["config"]["runs"].as_f64().unwrap();
    let rescale = if curve.contains("success") {
        (n / (n - 1.0)).sqrt()
    } else {
        1.0
    };
    let mean = values("curves").iter().sum::<f64>() / k;
    let se = values("curves_stderr").iter().sum::<f64>() / k * rescale;
    (mean, se)
}

/// One decimal with the real minus sign.
fn one(v: f64) -> String {
    let t = format!("{v:.1}");
    if t == "-0.0" {
        "0.0".into()
    } else {
        t.replace('-', "−")
    }
}

fn signed(v: f64) -> String {
    let t = one(v);
    if t.starts_with('−') || t == "0.0" {
        t
    } else {
        format!("+{t}")
    }
}

#[test]
fn the_sentence_matches_an_independent_computation_from_two_real_runs() {
    let dir = Scratch::new("effect");
    std::fs::create_dir_all(dir.path()).unwrap();
    let (a, b) = (train(&dir, "a.json", "0"), train(&dir, "b.json", "0.2"));
    let effect = json(&["effect", &a, &b, "--format", "json"]);
    let read =
        |p: &str| -> Value { serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap() };
    let (ra, rb) = (read(&a), read(&b));

    // Episodes 51–100 of 100.
    assert_eq!(effect["window"]["first"], 51);
    assert_eq!(effect["window"]["last"], 100);
    let near = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
    let num = |v: &Value| v.as_f64().unwrap();

    // Distance per step, relative to A by the delta method.
    let (da, sa) = window(&ra, "mean_step_distance", 51, 100);
    let (db, sb) = window(&rb, "mean_step_distance", 51, 100);
    let rel = 100.0 * (db - da) / da;
    let rel_se = 100.0 * (sb * sb + (db / da).powi(2) * sa * sa).sqrt() / da;
    let d = &effect["step_distance"];
    assert!(near(num(&d["a"]), da) && near(num(&d["b"]), db));
    assert!(near(num(&d["se_a"]), sa) && near(num(&d["se_b"]), sb));
    assert!(near(num(&d["relative_percent"]), rel));
    assert!(near(num(&d["relative_ci95"][0]), rel - 1.96 * rel_se));
    assert!(near(num(&d["relative_ci95"][1]), rel + 1.96 * rel_se));
    let half = 1.96 * (sa * sa + sb * sb).sqrt();
    assert!(near(num(&d["ci95"][0]), db - da - half));

    // Success in points; the two as independent samples.
    let (pa, qa) = window(&ra, "success_rate", 51, 100);
    let (pb, qb) = window(&rb, "success_rate", 51, 100);
    let points = 100.0 * (pb - pa);
    let half = 100.0 * 1.96 * (qa * qa + qb * qb).sqrt();
    let s = &effect["success"];
    assert_eq!(s["curve"], "success_rate");
    assert!(near(num(&s["difference"]), pb - pa));

    let want = format!(
        "s = 0.20 vs s = 0.00, episodes 51–100: distance per step {}% (95% CI {} to {}%), success {} points (95% CI {} to {})",
        signed(rel),
        one(rel - 1.96 * rel_se),
        one(rel + 1.96 * rel_se),
        signed(points),
        one(points - half),
        one(points + half)
    );
    assert_eq!(effect["sentence"], want.as_str());
    // s = 0.2 moves less per step and succeeds less often than Q-learning, beyond noise.
    assert!(rel + 1.96 * rel_se < 0.0 && points + half < 0.0, "{want}");

    // The table format is the sentence (and no notes: only s differs).
    assert_eq!(ok(&["effect", &a, &b]), format!("{want}\n"));
    // The reward's numbers too.
    let (wa, _) = window(&ra, "mean_reward", 51, 100);
    assert!(near(num(&effect["reward"]["a"]), wa));
}

#[test]
fn bad_files_are_refused_naming_the_argument() {
    let dir = Scratch::new("effect-bad");
    std::fs::create_dir_all(dir.path()).unwrap();
    let good = train(&dir, "a.json", "0.1");
    let junk = dir.path().join("junk.json");
    std::fs::write(&junk, "{\"config\": 3}").unwrap();
    let junk = junk.to_str().unwrap();
    let missing = dir.path().join("missing.json");
    let missing = missing.to_str().unwrap();
    let cases: [(&[&str], &str); 3] = [
        (&["effect", missing, &good], "qsd: a: cannot read "),
        (
            &["effect", &good, junk],
            "qsd: b: not a train result (qsd train --format json): ",
        ),
        (&["effect", &good, &good, "--format", "csv"], "qsd: format"),
    ];
    for (args, start) in cases {
        let out = qsd(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.starts_with(start) && err.lines().count() == 1,
            "{args:?}: {err}"
        );
        assert!(out.stdout.is_empty());
    }
}
