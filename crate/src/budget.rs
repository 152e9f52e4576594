//! What a run costs, estimated before any work starts: the memory of a parallel training (so
//! the thread count is capped, or the run refused, instead of aborting half-way) and a rough
//! time bound (so a long run can say so up front).
//!
//! Memory counts everything that grows with the input, not only the Q-tables: per worker, one
//! run's table, its own per-episode sums for every experiment it may touch and the sums of the
//! unit it is training; shared, the merged sums and the reports' curves.

use crate::error::ConfigError;
use crate::experiment::Experiment;
use crate::layout::human_bytes;

/// Memory one training may take in all (tables, per-episode sums, reports). 3 GiB: the largest
/// sweep the limits allow (64 scale factors × 100 000 episodes) needs about 2.2 GB on one
/// worker since the sums of squares and the standard errors joined the sums and curves.
pub const MEMORY_BUDGET: u64 = 3 << 30;

/// Bytes of one experiment's per-episode sums ([`crate::metrics::Totals`]): four `u64` and
/// six `i128` per episode (the sums and the sums of squares behind the standard errors).
pub const SUMS_BYTES_PER_EPISODE: u64 = 4 * 8 + 6 * 16;

/// Bytes of one experiment's averaged curves and their standard errors
/// ([`crate::metrics::Curves`], twice): ten `f64` per episode.
pub const CURVES_BYTES_PER_EPISODE: u64 = 10 * 8;

/// A conservative cost of one environment step on one thread, in nanoseconds: the README's
/// speed section measures 10–16 ns natively (Q and Q-SD); the rivals' dense loop is slower.
pub const NS_PER_STEP: u64 = 25;

/// What training `exps` together on `workers` workers needs, in bytes.
pub fn bytes_needed(exps: &[Experiment], workers: usize) -> u64 {
    let episodes = |e: &Experiment| u64::from(e.checked().config().episodes);
    let table = exps
        .iter()
        .map(|e| crate::agent::Agent::max_bytes(e.model(), e.checked().layout().states()))
        .max()
        .unwrap_or(0);
    let all_sums: u64 = exps
        .iter()
        .map(|e| episodes(e) * SUMS_BYTES_PER_EPISODE)
        .sum();
    let unit_sums = exps
        .iter()
        .map(|e| episodes(e) * SUMS_BYTES_PER_EPISODE)
        .max()
        .unwrap_or(0);
    let curves: u64 = exps
        .iter()
        .map(|e| episodes(e) * CURVES_BYTES_PER_EPISODE)
        .sum();
    // A worker may end up with sums for every experiment (work stealing crosses them).
    let per_worker = table + all_sums + unit_sums;
    let shared = all_sums + curves;
    shared.saturating_add(per_worker.saturating_mul(workers as u64))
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
        return Err(ConfigError::invalid(
            field,
            format!(
                "{} experiment(s) of {episodes} episodes need {} of memory even on one thread; the limit is {} (give fewer {field} or episodes)",
                exps.len(),
                human_bytes(one),
                human_bytes(budget)
            ),
        ));
    }
    let extra = bytes_needed(exps, 2) - one;
    let fit = (budget - one).checked_div(extra).map_or(threads, |more| {
        usize::try_from(more + 1).unwrap_or(usize::MAX)
    });
    Ok(threads.min(fit).max(1))
}

/// [`workers_within`] the [`MEMORY_BUDGET`].
pub fn workers(
    exps: &[Experiment],
    threads: usize,
    field: &'static str,
) -> Result<usize, ConfigError> {
    workers_within(exps, threads, MEMORY_BUDGET, field)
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
    use crate::presets::Preset;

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
        // Each worker keeps 128 bytes per episode for each of the 64 scales (and one unit's).
        assert!(two - one >= 64 * 100_000 * SUMS_BYTES_PER_EPISODE);
        assert!(one >= 64 * 100_000 * (2 * SUMS_BYTES_PER_EPISODE + CURVES_BYTES_PER_EPISODE));
    }

    #[test]
    fn the_largest_sweep_fits_one_worker() {
        assert!(bytes_needed(&exps(100_000, crate::sweep::MAX_SCALES), 1) <= MEMORY_BUDGET);
    }

    #[test]
    fn threads_are_capped_by_memory() {
        let e = exps(100_000, 64);
        let n = workers(&e, 256, "scales").unwrap();
        assert!((1..=3).contains(&n), "{n}");
        assert!(bytes_needed(&e, n) <= MEMORY_BUDGET);
        assert!(bytes_needed(&e, n + 1) > MEMORY_BUDGET);
        // Small experiments get every thread asked for.
        assert_eq!(workers(&exps(100, 13), 256, "scales"), Ok(256));
        assert_eq!(workers(&exps(100, 1), 0, "scales"), Ok(1));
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
        let worst = 100_000 * (3 * SUMS_BYTES_PER_EPISODE + CURVES_BYTES_PER_EPISODE)
            + 2 * crate::layout::MAX_Q_TABLE_BYTES;
        assert!(worst < MEMORY_BUDGET);
        assert_eq!(workers(&exps(100_000, 1), 1, "episodes"), Ok(1));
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
