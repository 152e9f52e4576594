#![cfg(not(target_arch = "wasm32"))]
//! Property tests of exactness: Q-SD at `s = 0` is Q-learning bit for bit, and how runs are
//! grouped (split ranges, merge order, the page's slice-at-a-time [`Trainer`]) never changes a
//! result.
//!
//! Case counts and sizes are modest so the file runs in seconds in debug.

use proptest::prelude::*;
use qsd::config::presets::Preset;
use qsd::learn::rules::Algorithm;
use qsd::run::experiment::Partial;
use qsd::{Experiment, Trainer};

mod strategies;
use strategies::*;

proptest! {
    #![proptest_config(cases(64))]

    /// Q-SD at `s = 0` is Q-learning, and Q-learning ignores `s`: identical curves, greedy
    /// evaluation, table rows and step counts, compared with `==` (bit for bit).
    #[test]
    fn qsd_at_scale_0_equals_q_learning(
        config in valid_config(8, 30),
        q_scale in prop_oneof![Just(0.0), 0.0..=1.0f64, Just(1000.0)],
    ) {
        let mut qsd0 = config.clone();
        qsd0.algorithm = Algorithm::Qsd;
        qsd0.scale = 0.0;
        let mut q = config;
        q.algorithm = Algorithm::Q;
        q.scale = q_scale;
        let a = Experiment::new(qsd0.check().unwrap()).train();
        let b = Experiment::new(q.check().unwrap()).train();
        prop_assert_eq!(&a.curves, &b.curves);
        prop_assert_eq!(&a.greedy, &b.greedy);
        prop_assert_eq!(&a.table, &b.table);
        prop_assert_eq!(a.total_steps, b.total_steps);
    }

    /// Runs computed in any grouping and merged in any order give the same report as one
    /// `run_range(0..runs)`.
    #[test]
    fn split_runs_merge_to_the_same_report(
        (config, cuts, order) in valid_config(12, 20).prop_flat_map(|c| {
            let runs = u64::from(c.runs);
            (Just(c), proptest::collection::vec(0..=runs, 0..6))
        }).prop_flat_map(|(c, mut cuts)| {
            cuts.push(0);
            cuts.push(u64::from(c.runs));
            cuts.sort_unstable();
            cuts.dedup();
            let parts = cuts.len() - 1;
            (Just(c), Just(cuts), Just((0..parts).collect::<Vec<_>>()).prop_shuffle())
        }),
    ) {
        let exp = Experiment::new(config.check().unwrap());
        let runs = u64::from(exp.checked().config().runs);
        let whole = exp.run_range(0..runs);
        let mut merged: Partial = exp.run_range(0..0);
        for &i in &order {
            merged.merge(exp.run_range(cuts[i]..cuts[i + 1]));
        }
        prop_assert_eq!(&merged, &whole);
        prop_assert_eq!(exp.report(&merged), exp.report(&whole));
        prop_assert_eq!(exp.report(&whole), exp.train());
    }

    /// The page's slice-at-a-time trainer, whatever its step budgets, ends with exactly
    /// `Experiment::train()`; it reports nothing before it has finished.
    #[test]
    fn trainer_with_random_budgets_equals_train(
        config in valid_config(10, 25),
        budgets in proptest::collection::vec(0u64..300, 1..8),
    ) {
        let exp = Experiment::new(config.check().unwrap());
        let want = exp.train();
        let mut t = Trainer::new(exp);
        let mut calls = 0usize;
        let mut last_done = 0;
        let mut last_fraction = 0.0;
        prop_assert_eq!(t.progress().fraction(), 0.0);
        while !t.finished() {
            prop_assert!(t.report().is_none());
            t.advance(budgets[calls % budgets.len()]);
            calls += 1;
            let p = t.progress();
            prop_assert!(p.runs_done >= last_done);
            last_done = p.runs_done;
            // The share done only grows, and stays within 0 to 1.
            prop_assert!(p.fraction() >= last_fraction && p.fraction() <= 1.0, "{p:?}");
            last_fraction = p.fraction();
            prop_assert!(calls <= 10 * 25 + 1, "trainer does not progress");
        }
        prop_assert_eq!(t.progress().runs_done, u64::from(want.config.runs));
        prop_assert_eq!(t.progress().fraction(), 1.0);
        prop_assert_eq!(&t.curves(), &want.curves);
        prop_assert_eq!(t.report().unwrap(), want);
    }
}

proptest! {
    #![proptest_config(cases(6))]

    /// On a 4x4 table with at most one object a Q-table takes 2 to 4 MiB, so the trainer's
    /// memory-bounded blocks hold 16 or 32 runs: more runs than that span several blocks, which
    /// must still merge into `Experiment::train()`. A round of a block takes at least 16 steps,
    /// so a budget below 16 makes each `advance` one round and every block is seen.
    #[test]
    fn trainer_across_several_blocks_equals_train(
        object in proptest::option::of(0usize..16),
        runs in 33u32..50,
        episodes in 1u32..4,
        max_steps in 1u32..6,
        seed in 0u64..1000,
        budget in 1u64..16,
    ) {
        let mut c = Preset::Paper4x4.config();
        c.objects = object.into_iter().collect();
        c.runs = runs;
        c.episodes = episodes;
        c.max_steps = max_steps;
        c.seed = seed;
        c.scale = 0.1;
        let exp = Experiment::new(c.check().unwrap());
        let want = exp.train();
        let mut t = Trainer::new(exp);
        let mut blocks = std::collections::BTreeSet::new();
        while !t.finished() {
            blocks.insert(t.progress().block_start);
            t.advance(budget);
        }
        prop_assert!(blocks.len() >= 2, "one block only: {:?}", blocks);
        prop_assert_eq!(t.report().unwrap(), want);
    }
}
