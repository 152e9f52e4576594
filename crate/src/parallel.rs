//! Training on native threads: the runs of a `train` or of a whole sweep, spread over `threads`
//! workers with [`std::thread::scope`] (no dependency, no `unsafe`).
//!
//! The work is cut into units of a few runs of one scale factor each; workers take the next unit
//! from a shared [`AtomicUsize`] index (work stealing, so a slow unit never idles the others) and
//! each keeps one [`Partial`] per scale factor. The partials are merged with [`Partial::merge`],
//! whose sums are exact integers: the merge does not depend on order, so every report here is
//! bit-identical to the single-threaded [`Experiment::train`] and [`crate::sweep::Sweep`],
//! whatever the thread count (tested in `tests/parallel.rs`). Native only: wasm32 has no threads
//! (the page trains a slice at a time in a Web Worker instead).

use crate::config::Checked;
use crate::error::ConfigError;
use crate::experiment::{Experiment, Partial};
use crate::report::{SweepReport, TrainReport};
use crate::sweep::assemble;
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Most threads accepted (`--threads`): far beyond any machine this runs on, small enough that a
/// typo (`--threads 20000`) is refused rather than spawning thousands of threads.
pub const MAX_THREADS: usize = 256;

/// Memory the workers' Q-tables may take together. Each worker holds one run's table at a time,
/// so a huge layout trained on many threads is given fewer workers rather than exhausting memory.
pub const MEMORY_BUDGET: u64 = 2 << 30;

/// The default thread count: every core the OS offers (1 if it cannot tell), at most
/// [`MAX_THREADS`].
pub fn default_threads() -> usize {
    std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .min(MAX_THREADS)
}

/// Validates a thread count given by a user: 1 to [`MAX_THREADS`].
pub fn check_threads(threads: i64) -> Result<usize, ConfigError> {
    usize::try_from(threads)
        .ok()
        .filter(|t| (1..=MAX_THREADS).contains(t))
        .ok_or_else(|| ConfigError::range("threads", "[1, 256]", threads))
}

/// Runs per work unit: about four units per thread and scale factor so work stealing can even
/// out uneven runs, but at most a fiftieth of the runs so a progress bar moves smoothly.
pub fn chunk_runs(runs: u64, threads: usize) -> u64 {
    let pieces = (threads as u64).saturating_mul(4).max(50);
    (runs / pieces).max(1)
}

/// Trains every run of `exp` on up to `threads` threads; equals [`Experiment::train`] exactly.
/// `threads` is clamped into 1 to [`MAX_THREADS`] (validate user input with [`check_threads`]),
/// and no more threads start than there are units of work or room in [`MEMORY_BUDGET`].
pub fn train(exp: &Experiment, threads: usize) -> TrainReport {
    train_with_progress(exp, threads, |_, _| {})
}

/// [`train`], calling `progress(runs done, runs)` after each unit of work. Calls are serialised
/// and `runs done` never decreases, so `progress` may drive a terminal bar directly.
pub fn train_with_progress(
    exp: &Experiment,
    threads: usize,
    progress: impl Fn(u64, u64) + Sync,
) -> TrainReport {
    let parts = run_all(std::slice::from_ref(exp), threads, &progress);
    exp.report(&parts[0])
}

/// Trains `base` at every scale factor of `scales` on up to `threads` threads, calling
/// `progress(runs done, runs in the whole sweep)` as [`train_with_progress`] does. Equals the
/// report of a single-threaded [`crate::sweep::Sweep`] exactly; refuses bad scales as it does.
pub fn sweep(
    base: &Checked,
    scales: &[f64],
    threads: usize,
    progress: impl Fn(u64, u64) + Sync,
) -> Result<SweepReport, ConfigError> {
    let experiments = crate::sweep::experiments(base, scales)?;
    let parts = run_all(&experiments, threads, &progress);
    let reports = experiments
        .iter()
        .zip(&parts)
        .map(|(e, p)| e.report(p))
        .collect();
    Ok(assemble(base.config().clone(), reports))
}

/// Threads worth starting for `units` units of `exps`: no more than asked, than there is work,
/// or than [`MEMORY_BUDGET`] has room for (one Q-table per worker).
fn workers(exps: &[Experiment], threads: usize, units: usize) -> usize {
    let per_run = exps
        .iter()
        .map(|e| crate::agent::Agent::max_bytes(e.model(), e.checked().layout().states()))
        .max()
        .unwrap_or(1)
        .max(1);
    let by_memory = usize::try_from(MEMORY_BUDGET / per_run).unwrap_or(usize::MAX);
    threads
        .clamp(1, MAX_THREADS)
        .min(units)
        .min(by_memory)
        .max(1)
}

/// Trains every run of every experiment; one merged [`Partial`] per experiment, in order.
fn run_all(
    exps: &[Experiment],
    threads: usize,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Vec<Partial> {
    let threads = threads.clamp(1, MAX_THREADS);
    let mut units: Vec<(usize, Range<u64>)> = Vec::new();
    for (i, e) in exps.iter().enumerate() {
        let runs = u64::from(e.checked().config().runs);
        let chunk = chunk_runs(runs, threads);
        let mut start = 0;
        while start < runs {
            let end = (start + chunk).min(runs);
            units.push((i, start..end));
            start = end;
        }
    }
    let total: u64 = units.iter().map(|(_, r)| r.end - r.start).sum();
    let next = AtomicUsize::new(0);
    // Runs done, behind a lock so progress calls are serialised and never go backwards.
    let done = Mutex::new(0u64);
    let work = || {
        let mut mine: Vec<Option<Partial>> = vec![None; exps.len()];
        while let Some((e, range)) = units.get(next.fetch_add(1, Ordering::Relaxed)) {
            let part = exps[*e].run_range(range.clone());
            match &mut mine[*e] {
                Some(p) => p.merge(part),
                slot => *slot = Some(part),
            }
            // A poisoned lock only means another worker panicked; that panic is re-raised below.
            if let Ok(mut d) = done.lock() {
                *d += range.end - range.start;
                progress(*d, total);
            }
        }
        mine
    };
    let n = workers(exps, threads, units.len());
    let per_worker: Vec<Vec<Option<Partial>>> = if n == 1 {
        vec![work()] // no thread to start: the caller's thread does it all
    } else {
        std::thread::scope(|s| {
            let handles: Vec<_> = (0..n).map(|_| s.spawn(work)).collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
                .collect()
        })
    };
    let mut merged: Vec<Partial> = exps.iter().map(|e| e.run_range(0..0)).collect();
    for mine in per_worker {
        for (all, part) in merged.iter_mut().zip(mine) {
            if let Some(p) = part {
                all.merge(p);
            }
        }
    }
    merged
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_counts_outside_1_to_256_are_named() {
        assert_eq!(check_threads(1), Ok(1));
        assert_eq!(check_threads(256), Ok(256));
        for bad in [0, -1, 257, i64::MAX] {
            let e = check_threads(bad).unwrap_err();
            assert_eq!(e.field(), "threads");
            assert!(e
                .to_string()
                .starts_with("threads: must be in [1, 256], got"));
        }
        assert!((1..=MAX_THREADS).contains(&default_threads()));
    }

    #[test]
    fn workers_are_capped_by_work_and_memory() {
        let small = Experiment::new(crate::presets::Preset::Paper3x3.config().check().unwrap());
        assert_eq!(workers(std::slice::from_ref(&small), 0, 10), 1);
        assert_eq!(workers(std::slice::from_ref(&small), 7, 3), 3);
        assert_eq!(
            workers(std::slice::from_ref(&small), 1000, 1000),
            MAX_THREADS
        );
        // 18 free cells of 20: ~25 MB a table, so 2 GiB holds about 85 of them, not 256.
        let mut c = crate::presets::Preset::Paper3x3.config();
        c.grid = "4x5".to_string();
        c.objects = vec![0, 19];
        let big = Experiment::new(c.check().unwrap());
        let n = workers(std::slice::from_ref(&big), 256, 1000);
        assert!((80..=90).contains(&n), "{n}");
    }

    #[test]
    fn chunks_are_never_empty() {
        assert_eq!(chunk_runs(1, 7), 1);
        assert_eq!(chunk_runs(1000, 2), 20);
        assert_eq!(chunk_runs(10_000, 256), 9);
        assert_eq!(chunk_runs(5, usize::MAX), 1);
    }
}
