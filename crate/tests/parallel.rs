#![cfg(not(target_arch = "wasm32"))]
//! Parallel training equals single-threaded training exactly: same report structs (`==`), for
//! any thread count, any run count (divisible by the chunk size or not, fewer runs than
//! threads), on both paper grids and under a kinematic distance model.

use qsd::config::presets::Preset;
use qsd::study::parallel;
use qsd::study::sweep::Sweep;
use qsd::task::distance::DistanceModel;
use qsd::{Checked, Experiment};
use std::sync::Mutex;

const THREADS: [usize; 4] = [1, 2, 3, 7];

/// A small configuration: `runs` runs of 20 episodes.
fn checked(preset: Preset, runs: u32, distance: DistanceModel) -> Checked {
    let mut c = preset.config();
    c.runs = runs;
    c.episodes = 20;
    c.scale = 0.1;
    c.distance = distance;
    c.check().unwrap()
}

/// The single-threaded sweep, a slice at a time, as the page computes it.
fn sliced_sweep(base: &Checked, scales: &[f64]) -> qsd::SweepReport {
    let mut sweep = Sweep::new(base, scales).unwrap();
    while !sweep.advance_runs(3) {}
    sweep.report().unwrap()
}

#[test]
fn parallel_train_equals_single_threaded_for_every_thread_count() {
    // 1 and 2: fewer runs than most thread counts; 13 and 61: not divisible by any chunk size.
    for (preset, runs) in [
        (Preset::Paper3x3, 1),
        (Preset::Paper3x3, 2),
        (Preset::Paper3x3, 13),
        (Preset::Paper3x3, 61),
        (Preset::Paper4x4, 9),
    ] {
        let exp = Experiment::new(checked(preset, runs, DistanceModel::Euclidean));
        let alone = exp.train();
        for threads in THREADS {
            assert_eq!(
                parallel::train(&exp, threads),
                alone,
                "{preset:?} runs {runs} threads {threads}"
            );
        }
    }
}

#[test]
fn parallel_train_equals_single_threaded_under_kinematic_costs() {
    for distance in [
        DistanceModel::Metres,
        DistanceModel::Joint,
        DistanceModel::Time,
    ] {
        let exp = Experiment::new(checked(Preset::Paper3x3, 11, distance));
        let alone = exp.train();
        assert_eq!(alone.config.distance, distance);
        for threads in THREADS {
            assert_eq!(
                parallel::train(&exp, threads),
                alone,
                "{distance:?} {threads}"
            );
        }
    }
}

#[test]
fn parallel_sweep_equals_single_threaded_for_every_thread_count() {
    let scales = [0.0, 0.05, 0.1, 0.2];
    for (preset, runs) in [
        (Preset::Paper3x3, 2),
        (Preset::Paper3x3, 23),
        (Preset::Paper4x4, 5),
    ] {
        let base = checked(preset, runs, DistanceModel::Euclidean);
        let alone = sliced_sweep(&base, &scales);
        for threads in THREADS {
            let report = parallel::sweep(&base, &scales, threads, |_, _| {}).unwrap();
            assert_eq!(report, alone, "{preset:?} runs {runs} threads {threads}");
        }
    }
}

#[test]
fn progress_is_monotonic_and_ends_at_the_total() {
    let base = checked(Preset::Paper3x3, 17, DistanceModel::Euclidean);
    let seen = Mutex::new(Vec::new());
    parallel::sweep(&base, &[0.0, 0.1, 0.3], 3, |done, total| {
        seen.lock().unwrap().push((done, total));
    })
    .unwrap();
    let seen = seen.into_inner().unwrap();
    assert!(seen.windows(2).all(|w| w[0].0 < w[1].0), "{seen:?}");
    assert!(seen.iter().all(|&(_, total)| total == 51));
    assert_eq!(seen.last(), Some(&(51, 51)));
}

#[test]
fn bad_scales_are_refused_as_the_sequential_sweep_refuses_them() {
    let base = checked(Preset::Paper3x3, 3, DistanceModel::Euclidean);
    let too_many = vec![0.1; qsd::config::schema::MAX_SCALES + 1];
    for scales in [&[][..], &[0.1, -1.0][..], &[f64::NAN][..], &too_many[..]] {
        let want = Sweep::new(&base, scales).unwrap_err();
        let got = parallel::sweep(&base, scales, 2, |_, _| {}).unwrap_err();
        assert_eq!(got, want);
        assert_eq!(got.field(), "scales");
    }
}
