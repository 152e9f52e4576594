#![cfg(not(target_arch = "wasm32"))]
//! Property tests of the configuration and the MDP: no configuration panics, and the MDP ends
//! only when the table is clean (how runs are grouped: `grouping.rs`).
//!
//! Case counts and sizes are modest so the file runs in seconds in debug.

use proptest::prelude::*;
use qsd::task::env::{CleaningEnv, Outcome, Rewards};
use qsd::task::layout::Layout;
use qsd::Experiment;

mod strategies;
use strategies::*;

/// The generator of `no_configuration_panics` really exercises both branches.
#[test]
fn any_config_covers_both_outcomes() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = any_config();
    let n = 1000;
    let ok = (0..n)
        .filter(|_| {
            let c = strategy.new_tree(&mut runner).unwrap().current();
            c.check().is_ok()
        })
        .count();
    eprintln!("{ok} of {n} generated configurations are valid");
    assert!(
        (n / 10..=n * 9 / 10).contains(&ok),
        "{ok} of {n} generated configurations are valid"
    );
}

proptest! {
    #![proptest_config(cases(256))]

    /// `Config::check` either refuses with a one-line message naming the field, or the checked
    /// configuration trains into well-formed curves. Nothing panics.
    #[test]
    fn no_configuration_panics(config in any_config()) {
        match config.clone().check() {
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(!msg.trim().is_empty());
                prop_assert!(!msg.contains('\n'), "multi-line message: {msg:?}");
                prop_assert!(
                    msg.starts_with(&format!("{}: ", e.field())),
                    "message does not start with its field: {msg:?}"
                );
            }
            Ok(checked) => {
                let c = checked.config().clone();
                let report = Experiment::new(checked).train();
                let episodes = c.episodes as usize;
                let k = &report.curves;
                for (name, curve) in [
                    ("success_rate", &k.success_rate),
                    ("mean_reward", &k.mean_reward),
                    ("mean_steps", &k.mean_steps),
                    ("mean_episode_distance", &k.mean_episode_distance),
                    ("mean_step_distance", &k.mean_step_distance),
                ] {
                    prop_assert_eq!(curve.len(), episodes, "{} length", name);
                    prop_assert!(curve.iter().all(|x| x.is_finite()), "{}: {:?}", name, curve);
                }
                prop_assert!(k.success_rate.iter().all(|x| (0.0..=1.0).contains(x)));
                prop_assert!(k
                    .mean_steps
                    .iter()
                    .all(|&x| (1.0..=f64::from(c.max_steps)).contains(&x)));
                prop_assert!(k.mean_episode_distance.iter().all(|&x| x >= 0.0));
                let runs_episodes = u64::from(c.runs) * c.episodes as u64;
                prop_assert!(report.total_steps >= runs_episodes);
                prop_assert!(report.total_steps <= runs_episodes * u64::from(c.max_steps));
                let g = &report.greedy;
                prop_assert!((0.0..=1.0).contains(&g.success_rate));
                prop_assert!(g.mean_steps.is_finite() && g.mean_distance.is_finite());
                prop_assert!(g.sequence.len() <= c.max_steps as usize);
                prop_assert!(report.table.max_success_rate.is_finite());
                prop_assert!(report.table.total_distance.is_finite());
                prop_assert_eq!(&report.config, &c);
            }
        }
    }

    /// Driving the Gymnasium-style environment with random actions: it terminates exactly
    /// when every free cell has been cleaned (then the observation is all-clean), it is never
    /// both terminated and truncated, and the observation is the set of free cells visited.
    #[test]
    fn a_terminated_episode_has_every_free_cell_clean(
        (rows, cols, objects) in layout(),
        max_steps in 1u32..40,
        picks in proptest::collection::vec(any::<u16>(), 1..400),
    ) {
        let layout = Layout::new(rows, cols, &objects).unwrap();
        let cells = layout.cells();
        let mut env = CleaningEnv::new(&layout, Rewards::PAPER, max_steps);
        prop_assert_eq!(env.reset(), 0);
        let mut visited = vec![false; cells];
        let mut steps = 0u32;
        for pick in picks {
            let action = pick as usize % cells;
            let before = visited[action];
            visited[action] = true;
            steps += 1;
            let s = env.step(action);
            prop_assert!(!(s.terminated && s.truncated), "both terminated and truncated");
            let want_outcome = if layout.is_object(action) {
                Outcome::Object
            } else if before {
                Outcome::Repeat
            } else {
                Outcome::Cleaned
            };
            prop_assert_eq!(s.outcome, want_outcome);
            prop_assert_eq!(s.reward, Rewards::PAPER.of(want_outcome));
            let want_obs = layout
                .free()
                .iter()
                .enumerate()
                .filter(|&(_, &g)| visited[g])
                .fold(0u32, |m, (i, _)| m | 1 << i);
            prop_assert_eq!(s.obs, want_obs);
            let all_free_visited = layout.free().iter().all(|&g| visited[g]);
            prop_assert_eq!(s.terminated, all_free_visited);
            if s.terminated {
                prop_assert_eq!(s.obs, layout.all_clean());
            }
            prop_assert_eq!(s.truncated, !s.terminated && steps >= max_steps);
            if s.terminated || s.truncated {
                prop_assert_eq!(env.reset(), 0);
                visited.iter_mut().for_each(|v| *v = false);
                steps = 0;
            }
        }
    }
}
