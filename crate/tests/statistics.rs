#![cfg(not(target_arch = "wasm32"))]
//! Seeded statistical band tests: the calibrated presets reproduce the paper's headline numbers
//! (Tables III/IV) and Q-SD's qualitative effect (success falls and distance shrinks as `s` grows).
//!
//! Every experiment is deterministic (seed 1, 300 runs), so these tests never flake; the bands
//! are wide because the generator, the hot loop or the presets may change (re-calibration,
//! performance work) and shift the numbers by sampling noise. With 300 runs the standard error
//! of a success rate near 0.9 is about 0.017 (near 0.6: 0.028).
//!
//! Measured when the bands were chosen (release build, `qsd sweep --runs 300`, seeds 1 to 5),
//! with the first calibration (ε = 0.1 on 3x3). With today's 3x3 preset (ε = 0.14) seed 1 gives
//! 0.880 at s = 0, 0.587 at s = 0.24, and last-20 distances 13.24 (s = 0) and 13.06 (s = 0.1):
//! still well inside every band.
//!
//! | quantity                               | seed 1 | seeds 1–5     | paper | random policy |
//! |----------------------------------------|--------|---------------|-------|---------------|
//! | 3x3 max success, s = 0                 | 0.897  | 0.887–0.907   | 0.86  | 0.033         |
//! | 3x3 max success, s = 0.24              | 0.677  | 0.633–0.677   |       |               |
//! | 4x4 max success, s = 0                 | 0.610  | 0.593–0.613   | 0.58  | 0.003         |
//! | 3x3 last-20 episode distance, s = 0    | 13.06  | 13.01–13.14   |       |               |
//! | 3x3 last-20 episode distance, s = 0.1  | 12.92  | 12.86–12.95   |       |               |
//!
//! ("random policy": `--epsilon 1`, i.e. no learning at all.) With ε = 0.1 a *perfect* greedy
//! policy still explores, which caps the success rate at about 0.987 on 3x3 (≤ 2 wasted steps
//! of 10) and 0.82 on 4x4 (≤ 1 of 13), by simulation.

use qsd::presets::Preset;
use qsd::{Experiment, TrainReport};
use std::sync::OnceLock;

const RUNS: u32 = 300;
const SEED: u64 = 1;

/// Trains `preset` at scale `s` with [`RUNS`] runs and seed [`SEED`].
fn train(preset: Preset, s: f64) -> TrainReport {
    let mut c = preset.config();
    c.runs = RUNS;
    c.seed = SEED;
    c.scale = s;
    Experiment::new(c.check().expect("preset is valid")).train()
}

/// `paper-3x3` at s = 0, trained once and shared by the tests that need it.
fn paper_3x3_s0() -> &'static TrainReport {
    static REPORT: OnceLock<TrainReport> = OnceLock::new();
    REPORT.get_or_init(|| train(Preset::Paper3x3, 0.0))
}

/// The mean episode distance averaged over the last `n` episodes (the learned behaviour).
fn late_distance(r: &TrainReport, n: usize) -> f64 {
    let d = &r.curves.mean_episode_distance;
    d[d.len() - n..].iter().sum::<f64>() / n as f64
}

/// Table III, s = 0: the paper reports 86 %. Band [0.80, 0.95]: around the paper's value, wide
/// enough for re-calibration and sampling noise (±3 standard errors is ±0.05), below the
/// ε-exploration ceiling (≈ 0.99) and far above a policy that learns nothing (0.03). A learner
/// that never updates Q, or updates the wrong cell, fails it.
#[test]
fn paper_3x3_q_learning_success_is_near_the_papers_86_percent() {
    let max = paper_3x3_s0().table.max_success_rate;
    eprintln!("paper-3x3 s = 0: max success rate {max:.3} (paper 0.86)");
    assert!(
        (0.80..=0.95).contains(&max),
        "paper-3x3 s = 0: max success rate {max:.3} outside [0.80, 0.95] (paper: 0.86)"
    );
}

/// Table IV, s = 0: the paper reports 58 %. Band [0.48, 0.68]: ±0.10 around the paper (a
/// standard error is 0.028 at 300 runs), below the exploration ceiling (≈ 0.82) and far above
/// no learning (0.003).
#[test]
fn paper_4x4_q_learning_success_is_near_the_papers_58_percent() {
    let max = train(Preset::Paper4x4, 0.0).table.max_success_rate;
    eprintln!("paper-4x4 s = 0: max success rate {max:.3} (paper 0.58)");
    assert!(
        (0.48..=0.68).contains(&max),
        "paper-4x4 s = 0: max success rate {max:.3} outside [0.48, 0.68] (paper: 0.58)"
    );
}

/// Tables III: success falls as s grows. Measured fall from s = 0 to s = 0.24 is 0.22 to 0.27;
/// requiring at least 0.10 leaves room for re-calibration, while an update rule that ignores s
/// (fall 0) fails it.
#[test]
fn paper_3x3_success_falls_by_at_least_10_points_at_s_0_24() {
    let at0 = paper_3x3_s0().table.max_success_rate;
    let at024 = train(Preset::Paper3x3, 0.24).table.max_success_rate;
    eprintln!("paper-3x3 max success rate: s = 0 {at0:.3}, s = 0.24 {at024:.3}");
    assert!(
        at0 - at024 >= 0.10,
        "paper-3x3 max success: s = 0 {at0:.3}, s = 0.24 {at024:.3}: fall {:.3} < 0.10",
        at0 - at024
    );
}

/// Q-SD moves less: over the last 20 episodes (what was learned, not the early exploration) the
/// mean episode distance at s = 0.1 is below Q-learning's (measured 12.92 vs 13.06; lower on
/// every seed tried). Both runs draw from the same per-run generators, so the comparison is
/// paired and the small gap is systematic, not noise. An update rule that ignores s (equal
/// distances) or adds the penalty with the wrong sign (longer moves) fails it.
#[test]
fn paper_3x3_qsd_moves_less_than_q_learning_late_in_training() {
    let q = late_distance(paper_3x3_s0(), 20);
    let qsd = late_distance(&train(Preset::Paper3x3, 0.1), 20);
    eprintln!("paper-3x3 last-20 episode distance: s = 0 {q:.3}, s = 0.1 {qsd:.3}");
    assert!(
        qsd < q,
        "paper-3x3 mean episode distance over the last 20 episodes: s = 0.1 {qsd:.3} is not below s = 0 {q:.3}"
    );
}
