//! Training on native threads: the runs of a `train` or of a whole sweep, spread over `threads`
//! workers with [`std::thread::scope`] (no dependency, no `unsafe`).
//!
//! The work is cut into units of a few runs of one scale factor each; workers take the next unit
//! from a shared [`AtomicUsize`] index (work stealing, so a slow unit never idles the others) and
//! each keeps one [`Partial`] per scale factor. The partials are merged with [`Partial::merge`],
//! whose sums are exact integers: the merge does not depend on order, so every report here is
//! bit-identical to the single-threaded [`Experiment::train`] and [`crate::study::sweep::Sweep`],
//! whatever the thread count (tested in `tests/parallel.rs`). Native only: wasm32 has no threads
//! (the page trains a slice at a time in a Web Worker instead).

use crate::config::Checked;
use crate::error::ConfigError;
use crate::run::experiment::{Experiment, Partial};
use crate::run::report::{SweepReport, TrainReport};
use crate::study::sweep::assemble;
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Most threads accepted (`--threads`): far beyond any machine this runs on, small enough that a
/// typo (`--threads 20000`) is refused rather than spawning thousands of threads.
pub const MAX_THREADS: usize = 256;

/// Memory a training may take in all: each worker holds one run's table and its own per-episode
/// sums, so a huge layout or a long sweep trained on many threads is given fewer workers (see
/// [`crate::run::budget`]) rather than exhausting memory.
pub use crate::run::budget::MEMORY_BUDGET;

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
/// and no more threads start than there are units of work or room in [`MEMORY_BUDGET`] (one
/// experiment within the config limits always fits one worker: see [`crate::run::budget`]).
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
    train_beside(exp, threads, 0, progress)
}

/// [`train_with_progress`] while the caller holds `held` bytes the budget must leave room for
/// (`compare`: the reports of every rule, [`crate::run::budget::reports_bytes`]).
pub fn train_beside(
    exp: &Experiment,
    threads: usize,
    held: u64,
    progress: impl Fn(u64, u64) + Sync,
) -> TrainReport {
    let exps = std::slice::from_ref(exp);
    let n = workers(exps, threads, held, "episodes").unwrap_or(1);
    let parts = run_all(exps, n, &progress);
    exp.report(&parts[0])
}

/// Trains `base` at every scale factor of `scales` on up to `threads` threads, calling
/// `progress(runs done, runs in the whole sweep)` as [`train_with_progress`] does. Equals the
/// report of a single-threaded [`crate::study::sweep::Sweep`] exactly; refuses bad scales as it does,
/// and a sweep whose sums and reports do not fit [`MEMORY_BUDGET`] even on one thread (before
/// any work, naming `scales`).
pub fn sweep(
    base: &Checked,
    scales: &[f64],
    threads: usize,
    progress: impl Fn(u64, u64) + Sync,
) -> Result<SweepReport, ConfigError> {
    let experiments = crate::study::sweep::experiments(base, scales)?;
    let n = workers(&experiments, threads, 0, "scales")?;
    let parts = run_all(&experiments, n, &progress);
    let reports = experiments
        .iter()
        .zip(&parts)
        .map(|(e, p)| e.report(p))
        .collect();
    Ok(assemble(base, reports))
}

/// Threads worth starting for `exps`: no more than asked (clamped into 1 to [`MAX_THREADS`]),
/// than there are units of work, or than [`MEMORY_BUDGET`] has room for; refused, naming
/// `field`, when not even one worker fits.
fn workers(
    exps: &[Experiment],
    threads: usize,
    held: u64,
    field: &'static str,
) -> Result<usize, ConfigError> {
    let threads = threads.clamp(1, MAX_THREADS);
    let units = units(exps, threads).len();
    crate::run::budget::workers(exps, threads.min(units), held, field)
}

/// The work units of `exps` for `threads` threads: a few runs of one experiment each.
fn units(exps: &[Experiment], threads: usize) -> Vec<(usize, Range<u64>)> {
    let mut units = Vec::new();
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
    units
}

/// Trains every run of every experiment on `n` workers (from [`workers`]); one merged
/// [`Partial`] per experiment, in order.
fn run_all(exps: &[Experiment], n: usize, progress: &(dyn Fn(u64, u64) + Sync)) -> Vec<Partial> {
    let units = units(exps, n);
    let total: u64 = units.iter().map(|(_, r)| r.end - r.start).sum();
    let next = AtomicUsize::new(0);
    // Runs done, behind a lock so progress calls are serialised and never go backwards.
    let done = Mutex::new(0u64);
    let work = || {
        let mut mine: Vec<Option<Partial>> = vec![None; exps.len()];
        while let Some((e, range)) = units.get(next.fetch_add(1, Ordering::Relaxed)) {
            // Straight into this worker's sums of the experiment: no second set per unit.
            let part = mine[*e].get_or_insert_with(|| exps[*e].run_range(0..0));
            exps[*e].run_range_into(part, range.clone());
            // A poisoned lock only means another worker panicked; that panic is re-raised below.
            if let Ok(mut d) = done.lock() {
                *d += range.end - range.start;
                progress(*d, total);
            }
        }
        mine
    };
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
    // Merged into the first worker's sums, each other worker's freed once added: no third set.
    let mut per_worker = per_worker.into_iter();
    let mut merged = per_worker.next().unwrap_or_default();
    for mine in per_worker {
        for (all, part) in merged.iter_mut().zip(mine) {
            match (all, part) {
                (Some(all), Some(p)) => all.merge(p),
                (all @ None, part) => *all = part,
                (Some(_), None) => {}
            }
        }
    }
    merged.resize_with(exps.len(), || None);
    merged
        .into_iter()
        .zip(exps)
        .map(|(p, e)| p.unwrap_or_else(|| e.run_range(0..0)))
        .collect()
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
        let small = Experiment::new(
            crate::config::presets::Preset::Paper3x3
                .config()
                .check()
                .unwrap(),
        );
        let one = std::slice::from_ref(&small);
        assert_eq!(workers(one, 0, 0, "runs"), Ok(1));
        assert_eq!(workers(one, 1000, 0, "runs"), Ok(MAX_THREADS));
        let mut c = crate::config::presets::Preset::Paper3x3.config();
        c.runs = 3;
        let three_runs = Experiment::new(c.check().unwrap());
        assert_eq!(
            workers(std::slice::from_ref(&three_runs), 7, 0, "runs"),
            Ok(3)
        );
        // 18 free cells of 20: ~25 MB a table, so 3 GiB holds about 128 of them, not 256.
        let mut c = crate::config::presets::Preset::Paper3x3.config();
        c.grid = "4x5".to_string();
        c.objects = vec![0, 19];
        let big = Experiment::new(c.check().unwrap());
        let n = workers(std::slice::from_ref(&big), 256, 0, "grid").unwrap();
        assert!((120..=135).contains(&n), "{n}");
    }

    #[test]
    fn a_long_sweep_on_many_threads_gets_few_workers() {
        // 64 scales x 100000 episodes: ~830 MB of sums per worker, so 256 threads would need
        // over 200 GiB; the budget allows a few workers instead.
        let mut c = crate::config::presets::Preset::Paper3x3.config();
        c.episodes = 100_000;
        c.runs = 256;
        c.max_steps = 1;
        let base = c.check().unwrap();
        let scales: Vec<f64> = (0..64).map(|i| f64::from(i) * 0.01).collect();
        let exps = crate::study::sweep::experiments(&base, &scales).unwrap();
        let n = workers(&exps, 256, 0, "scales").unwrap();
        assert!((1..=3).contains(&n), "{n}");
    }

    #[test]
    fn chunks_are_never_empty() {
        assert_eq!(chunk_runs(1, 7), 1);
        assert_eq!(chunk_runs(1000, 2), 20);
        assert_eq!(chunk_runs(10_000, 256), 9);
        assert_eq!(chunk_runs(5, usize::MAX), 1);
    }
}
