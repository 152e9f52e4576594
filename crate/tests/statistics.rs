#![cfg(not(target_arch = "wasm32"))]
//! Seeded statistical band tests: the calibrated presets reproduce the paper's headline numbers
//! (Tables III/IV, read from `qsd::study::paper`) and Q-SD's qualitative effect (success falls and
//! distance shrinks as `s` grows), and the curves' standard errors describe the real spread of
//! a mean over runs (the 95% bands cover about 95% of the time).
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

use qsd::config::presets::Preset;
use qsd::run::metrics::Curves;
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

/// The paper's maximum success rate at `s = 0` (Table III or IV).
fn paper_success(preset: Preset) -> f64 {
    preset.published().row(0.0).unwrap().max_success_rate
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
    let (max, paper) = (
        paper_3x3_s0().table.max_success_rate,
        paper_success(Preset::Paper3x3),
    );
    assert_eq!(paper, 0.86);
    eprintln!("paper-3x3 s = 0: max success rate {max:.3} (paper {paper})");
    assert!(
        (0.80..=0.95).contains(&max),
        "paper-3x3 s = 0: max success rate {max:.3} outside [0.80, 0.95] (paper: {paper})"
    );
}

/// Table IV, s = 0: the paper reports 58 %. Band [0.48, 0.68]: ±0.10 around the paper (a
/// standard error is 0.028 at 300 runs), below the exploration ceiling (≈ 0.82) and far above
/// no learning (0.003).
#[test]
fn paper_4x4_q_learning_success_is_near_the_papers_58_percent() {
    let max = train(Preset::Paper4x4, 0.0).table.max_success_rate;
    let paper = paper_success(Preset::Paper4x4);
    eprintln!("paper-4x4 s = 0: max success rate {max:.3} (paper {paper})");
    assert!(
        (paper - 0.10..=paper + 0.10).contains(&max),
        "paper-4x4 s = 0: max success rate {max:.3} outside the paper's {paper} ± 0.10"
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

/// The curves of every metric with a band, by name.
fn metrics(c: &Curves) -> [(&'static str, &Vec<f64>); 5] {
    [
        ("success_rate", &c.success_rate),
        ("mean_reward", &c.mean_reward),
        ("mean_steps", &c.mean_steps),
        ("mean_episode_distance", &c.mean_episode_distance),
        ("mean_step_distance", &c.mean_step_distance),
    ]
}

/// The standard errors are honest: 1000 runs of paper-3x3 at s = 0.1 (seed 1) cut into 20
/// batches of 50 runs. For every metric, over episodes 11–100 (past the first few, where
/// success is near 0 and the binomial band of a batch without a success is empty):
/// - the spread of the 20 batch means matches the mean of their standard errors (ratio ≈ 1;
///   measured 0.96–1.00; a standard error off by `√n`, e.g. s instead of s/√n, gives 0.14);
/// - each batch's ±1.96·stderr band covers the mean of all 1000 runs about 95% of the time
///   (expected 95.6%, as the whole includes the batch; measured 93.8–95.3%).
///
/// And the merged batches equal the whole, standard errors included, bit for bit.
#[test]
fn standard_errors_match_the_spread_of_batch_means() {
    let mut c = Preset::Paper3x3.config();
    c.scale = 0.1;
    let exp = Experiment::new(c.check().unwrap());
    let batches: Vec<_> = (0..20u64)
        .map(|k| exp.run_range(50 * k..50 * (k + 1)))
        .collect();
    let mut merged = exp.run_range(0..0);
    batches.iter().for_each(|b| merged.merge(b.clone()));
    let whole = exp.train();
    assert_eq!(exp.report(&merged), whole);
    let reports: Vec<TrainReport> = batches.iter().map(|b| exp.report(b)).collect();
    for (m, (name, all)) in metrics(&whole.curves).into_iter().enumerate() {
        let (mut ratio_sum, mut covered, mut cases) = (0.0, 0, 0);
        for (e, &whole_mean) in all.iter().enumerate().skip(10) {
            let means: Vec<f64> = reports.iter().map(|r| metrics(&r.curves)[m].1[e]).collect();
            let errs: Vec<f64> = reports
                .iter()
                .map(|r| metrics(&r.curves_stderr)[m].1[e])
                .collect();
            let k = means.len() as f64;
            let centre = means.iter().sum::<f64>() / k;
            let spread =
                (means.iter().map(|x| (x - centre).powi(2)).sum::<f64>() / (k - 1.0)).sqrt();
            ratio_sum += spread / (errs.iter().sum::<f64>() / k);
            covered += means
                .iter()
                .zip(&errs)
                .filter(|(x, se)| (*x - whole_mean).abs() <= 1.96 * *se)
                .count();
            cases += means.len();
        }
        let ratio = ratio_sum / 90.0;
        let coverage = covered as f64 / cases as f64;
        eprintln!("{name}: spread / stderr {ratio:.3}, 95% band coverage {coverage:.3}");
        assert!(
            (0.85..=1.15).contains(&ratio),
            "{name}: spread / stderr = {ratio:.3}"
        );
        assert!(
            (0.92..=0.98).contains(&coverage),
            "{name}: coverage {coverage:.3}"
        );
    }
}
