//! What a run costs, estimated before any work starts: the memory of a parallel training (so
//! the thread count is capped, or the run refused, instead of aborting half-way) and a rough
//! time bound (so a long run can say so up front).
//!
//! Memory counts everything that grows with the input, at the sizes the types really have on
//! this target (not a guess that drifts when a field joins them):
//! - per worker, one run's Q-table and its own per-episode sums
//!   ([`crate::run::metrics::Totals::BYTES_PER_EPISODE`]) for every experiment it may touch (work
//!   stealing crosses experiments); a unit of work adds into them, so there is no second set;
//! - shared, the reports' curves and standard errors ([`CURVES_BYTES_PER_EPISODE`]); the merged
//!   sums are the first worker's, the others freed one by one as they are added in.
//!
//! The output is not counted because it is never held: the CLI streams JSON and CSV to stdout
//! as it renders them, and a figure draws a curve from at most [`crate::study::figures`]' 2000 points
//! whatever its length, so neither grows with the episodes.

use crate::error::ConfigError;
use crate::run::experiment::Experiment;
use crate::task::layout::human_bytes;

/// Memory one training may take in all (tables, per-episode sums, reports). 3 GiB: the largest
/// sweep the limits allow (64 scale factors × 100 000 episodes) needs about 1.9 GB on one
/// worker (1.28 GB of sums, 0.61 GB of curves).
pub const MEMORY_BUDGET: u64 = 3 << 30;

/// What the program takes besides the training's data: its code and libraries, the threads'
/// stacks and the allocator's own books (measured: about 10 MB at 256 threads). Kept out of
/// [`MEMORY_BUDGET`] before the workers are counted.
pub const PROCESS_BYTES: u64 = 16 << 20;

/// Bytes of one experiment's per-episode sums ([`crate::run::metrics::Totals`]): four `u64` and
/// six `i128` sums (and the sums of squares behind the standard errors), their 64-bit
/// companions, with this target's alignment.
pub const SUMS_BYTES_PER_EPISODE: u64 = crate::run::metrics::Totals::BYTES_PER_EPISODE;

/// Bytes of one experiment's averaged curves and their standard errors
/// ([`crate::run::metrics::Curves`], twice): one `f64` per curve and episode, each.
pub const CURVES_BYTES_PER_EPISODE: u64 = 2 * crate::run::metrics::CURVE_NAMES.len() as u64 * 8;

/// A conservative cost of one environment step on one thread, in nanoseconds: the README's
/// speed section measures 10–16 ns natively (Q and Q-SD); the rivals' dense loop is slower.
pub const NS_PER_STEP: u64 = 25;

/// What training `exps` together on `workers` workers needs, in bytes.
pub fn bytes_needed(exps: &[Experiment], workers: usize) -> u64 {
    let episodes = |e: &Experiment| u64::from(e.checked().config().episodes);
    let table = exps
        .iter()
        .map(|e| crate::run::agent::Agent::max_bytes(e.model(), e.checked().layout().states()))
        .max()
        .unwrap_or(0);
    let all_sums: u64 = exps
        .iter()
        .map(|e| episodes(e) * SUMS_BYTES_PER_EPISODE)
        .sum();
    let curves: u64 = exps
        .iter()
        .map(|e| episodes(e) * CURVES_BYTES_PER_EPISODE)
        .sum();
    let per_worker = table + all_sums;
    curves.saturating_add(per_worker.saturating_mul(workers as u64))
}

/// The most workers, at most `threads` (and at least 1), that train `exps` within `budget`
/// bytes; refused, naming `field` (the list that makes it big, e.g. `scales`) and the sizes,
/// when even one worker does not fit.
pub fn workers_within(
    exps: &[Experiment],
    threads: usize,
    budget: u64,
    field: &'static str,
) -> Result<usize, ConfigError> {
    let one = bytes_needed(exps, 1);
    if one > budget {
        let episodes = exps.first().map_or(0, |e| e.checked().config().episodes);
        return Err(ConfigError::TooLarge {
            field,
            bytes: one,
            limit: budget,
            reason: format!(
                "{} experiment(s) of {episodes} episodes need {} of memory even on one thread; the limit is {} (give fewer {field} or episodes)",
                exps.len(),
                human_bytes(one),
                human_bytes(budget)
            ),
        });
    }
    let extra = bytes_needed(exps, 2) - one;
    let fit = (budget - one).checked_div(extra).map_or(threads, |more| {
        usize::try_from(more + 1).unwrap_or(usize::MAX)
    });
    Ok(threads.min(fit).max(1))
}

/// [`workers_within`] the [`MEMORY_BUDGET`], less [`PROCESS_BYTES`] and `held`: what the
/// command already holds beside this training (e.g. `compare`'s reports of the rules before).
pub fn workers(
    exps: &[Experiment],
    threads: usize,
    held: u64,
    field: &'static str,
) -> Result<usize, ConfigError> {
    let budget = MEMORY_BUDGET.saturating_sub(PROCESS_BYTES.saturating_add(held));
    workers_within(exps, threads, budget, field)
}

/// What the reports of `experiments` experiments of `episodes` episodes hold: their curves.
pub fn reports_bytes(experiments: usize, episodes: u32) -> u64 {
    (experiments as u64)
        .saturating_mul(u64::from(episodes))
        .saturating_mul(CURVES_BYTES_PER_EPISODE)
}

/// An upper bound of the environment steps of `experiments` experiments of `runs` runs of
/// `episodes` episodes of at most `max_steps` steps (saturating).
pub fn steps_bound(runs: u32, episodes: u32, max_steps: u32, experiments: usize) -> u64 {
    u64::from(runs)
        .saturating_mul(u64::from(episodes))
        .saturating_mul(u64::from(max_steps))
        .saturating_mul(experiments as u64)
}

/// A conservative estimate of the seconds `steps` steps take on `threads` threads.
pub fn seconds(steps: u64, threads: usize) -> f64 {
    steps as f64 * NS_PER_STEP as f64 * 1e-9 / threads.max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    fn exps(episodes: u32, n: usize) -> Vec<Experiment> {
        let mut c = Preset::Paper3x3.config();
        c.episodes = episodes;
        let base = c.check().unwrap();
        (0..n)
            .map(|i| Experiment::new(base.with_scale(i as f64 * 0.01).unwrap()))
            .collect()
    }

    #[test]
    fn memory_counts_sums_per_worker_and_reports() {
        let e = exps(100_000, 64);
        let one = bytes_needed(&e, 1);
        let two = bytes_needed(&e, 2);
        // Each worker keeps its sums for each of the 64 scales; the curves are shared.
        assert!(two - one >= 64 * 100_000 * SUMS_BYTES_PER_EPISODE);
        assert!(one >= 64 * 100_000 * (SUMS_BYTES_PER_EPISODE + CURVES_BYTES_PER_EPISODE));
    }

    #[test]
    fn the_sizes_are_the_types_sizes() {
        // Natively: five u64 and six i128 (16-aligned) = 144 bytes, and 56 of 64-bit sums.
        #[cfg(target_arch = "x86_64")]
        assert_eq!(SUMS_BYTES_PER_EPISODE, 144 + 56);
        assert_eq!(CURVES_BYTES_PER_EPISODE, 12 * 8);
    }

    #[test]
    fn the_largest_sweep_fits_one_worker() {
        assert!(
            bytes_needed(&exps(100_000, crate::config::schema::MAX_SCALES), 1) <= MEMORY_BUDGET
        );
    }

    #[test]
    fn threads_are_capped_by_memory() {
        let e = exps(100_000, 64);
        let n = workers(&e, 256, 0, "scales").unwrap();
        assert!((1..=3).contains(&n), "{n}");
        assert!(bytes_needed(&e, n) + PROCESS_BYTES <= MEMORY_BUDGET);
        assert!(bytes_needed(&e, n + 1) + PROCESS_BYTES > MEMORY_BUDGET);
        // Small experiments get every thread asked for.
        assert_eq!(workers(&exps(100, 13), 256, 0, "scales"), Ok(256));
        assert_eq!(workers(&exps(100, 1), 0, 0, "scales"), Ok(1));
    }

    #[test]
    fn too_big_for_one_thread_is_refused_with_the_sizes() {
        let e = exps(100_000, 64);
        let err = workers_within(&e, 4, 100 << 20, "scales").unwrap_err();
        assert_eq!(err.field(), "scales");
        let msg = err.to_string();
        assert!(msg.starts_with("scales: 64 experiment(s) of 100000 episodes need "));
        assert!(
            msg.contains("GiB") && msg.contains("the limit is 100 MiB"),
            "{msg}"
        );
        assert!(!msg.contains('\n'));
    }

    #[test]
    fn one_experiment_within_the_config_limits_always_fits() {
        // The largest sums (100000 episodes) and a table at the layout limit.
        let worst = 100_000 * (SUMS_BYTES_PER_EPISODE + CURVES_BYTES_PER_EPISODE)
            + 2 * crate::task::layout::MAX_Q_TABLE_BYTES;
        assert!(worst < MEMORY_BUDGET);
        assert_eq!(workers(&exps(100_000, 1), 1, 0, "episodes"), Ok(1));
    }

    #[test]
    fn time_estimate_from_the_step_bound() {
        assert_eq!(steps_bound(1000, 100, 100, 13), 130_000_000);
        assert_eq!(steps_bound(u32::MAX, u32::MAX, u32::MAX, 64), u64::MAX);
        let s = seconds(steps_bound(1000, 100, 100, 13), 1);
        assert!((s - 130e6 * NS_PER_STEP as f64 * 1e-9).abs() < 1e-9);
        assert!((seconds(1_000_000_000, 4) - seconds(1_000_000_000, 1) / 4.0).abs() < 1e-12);
        assert_eq!(seconds(0, 0), 0.0);
    }
}
