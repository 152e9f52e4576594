#![cfg(not(target_arch = "wasm32"))]
//! Property tests: no configuration panics, the MDP ends only when the table is clean, Q-SD at
//! `s = 0` is Q-learning bit for bit, and how runs are grouped (split ranges, merge order, the
//! page's slice-at-a-time [`Trainer`]) never changes a result.
//!
//! Case counts and sizes are modest so the file runs in seconds in debug.

use proptest::prelude::*;
use proptest::test_runner::Config as ProptestConfig;
use qsd::distance::DistanceModel;
use qsd::env::{CleaningEnv, Outcome, Rewards};
use qsd::experiment::Partial;
use qsd::layout::Layout;
use qsd::presets::Preset;
use qsd::rules::Algorithm;
use qsd::{Config, Experiment, Trainer};

/// `cases` cases, and no regression files written into the source tree.
fn cases(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Any float a user might type, in or out of every field's range.
fn any_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => 0.0..=1.0f64,
        1 => -2.0..2.0f64,
        1 => prop_oneof![
            Just(0.0),
            Just(-0.0),
            Just(1.0),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(1e300),
            Just(-1e-300),
            Just(1000.0),
            Just(1000.5),
        ],
    ]
}

fn any_algorithm() -> impl Strategy<Value = Algorithm> {
    proptest::sample::select(Algorithm::ALL.to_vec())
}

fn any_distance() -> impl Strategy<Value = DistanceModel> {
    prop_oneof![
        Just(DistanceModel::Euclidean),
        Just(DistanceModel::PaperLiteral)
    ]
}

/// A valid layout up to 4x4: `(rows, cols, objects)` with at least one free cell.
fn layout() -> impl Strategy<Value = (usize, usize, Vec<usize>)> {
    (1usize..=4, 1usize..=4)
        .prop_flat_map(|(r, c)| {
            let cells = r * c;
            (
                Just(r),
                Just(c),
                proptest::collection::vec(any::<bool>(), cells),
                0..cells,
            )
        })
        .prop_map(|(r, c, mask, keep_free)| {
            let objects = (0..r * c).filter(|&g| mask[g] && g != keep_free).collect();
            (r, c, objects)
        })
}

/// A field of [`Config`] that [`any_config`] may set to an arbitrary number.
#[derive(Debug, Clone, Copy)]
enum Field {
    Alpha,
    Gamma,
    Epsilon,
    EpsilonDecay,
    EpsilonMin,
    Scale,
    RewardClean,
    RewardObject,
    RewardRepeat,
}

fn any_field() -> impl Strategy<Value = Field> {
    prop_oneof![
        Just(Field::Alpha),
        Just(Field::Gamma),
        Just(Field::Epsilon),
        Just(Field::EpsilonDecay),
        Just(Field::EpsilonMin),
        Just(Field::Scale),
        Just(Field::RewardClean),
        Just(Field::RewardObject),
        Just(Field::RewardRepeat),
    ]
}

/// Any configuration at all: grids 1..=4 x 1..=4 (and some malformed grid texts), random object
/// lists (duplicates, out of range, every cell), numbers in and out of range (NaN, ±inf),
/// `max_steps` 0..30, `runs` 0..5, `episodes` 0..5, any seed. It starts from an in-range
/// configuration and sets up to two numeric fields to arbitrary values, so that both
/// refusals and trainings are common (see `any_config_covers_both_outcomes`).
fn any_config() -> impl Strategy<Value = Config> {
    let shape = (1usize..=4, 1usize..=4).prop_flat_map(|(r, c)| {
        let cells = r * c;
        (
            prop_oneof![
                12 => Just(format!("{r}x{c}")),
                1 => Just(format!("{r}X{c}")),
                1 => Just(format!(" {r} x {c} ")),
                1 => Just("0x3".to_string()),
                1 => Just("3".to_string()),
                1 => Just("axb".to_string()),
            ],
            prop_oneof![
                // Any subset (possibly every cell).
                3 => proptest::collection::vec(any::<bool>(), cells)
                    .prop_map(|m| (0..m.len()).filter(|&g| m[g]).collect::<Vec<_>>()),
                // Anything: duplicates, out of range.
                1 => proptest::collection::vec(0..cells + 2, 0..=cells + 1),
            ],
            prop_oneof![3 => Just(None), 1 => (0..cells + 2).prop_map(Some)],
        )
    });
    let in_range = (
        (0.01..=1.0f64, 0.0..=1.0f64, 0.0..=1.0f64, 0.5..=1.0f64),
        prop_oneof![0.0..=0.5f64, Just(0.0)],
    );
    // Zero (refused) is drawn more often than a uniform draw would.
    let counts = (
        prop_oneof![1 => Just(0u32), 9 => 1u32..30],
        prop_oneof![1 => Just(0u32), 9 => 1u32..5],
        prop_oneof![1 => Just(0u32), 9 => 1u32..5],
        prop_oneof![6 => 0u64..100, 1 => any::<u64>()],
    );
    let edits = proptest::collection::vec((any_field(), any_number()), 0..=2);
    (
        shape,
        any_algorithm(),
        any_distance(),
        in_range,
        counts,
        edits,
    )
        .prop_map(
            |(
                (grid, objects, start),
                algorithm,
                distance,
                ((alpha, gamma, epsilon, epsilon_decay), scale),
                (max_steps, runs, episodes, seed),
                edits,
            )| {
                let mut c = Config {
                    preset: None,
                    grid,
                    objects,
                    algorithm,
                    distance,
                    start,
                    alpha,
                    gamma,
                    epsilon,
                    epsilon_decay,
                    epsilon_min: 0.0,
                    max_steps,
                    episodes,
                    runs,
                    scale,
                    seed,
                    reward_clean: 1.0,
                    reward_object: -1.0,
                    reward_repeat: -0.01,
                };
                for (field, v) in edits {
                    match field {
                        Field::Alpha => c.alpha = v,
                        Field::Gamma => c.gamma = v,
                        Field::Epsilon => c.epsilon = v,
                        Field::EpsilonDecay => c.epsilon_decay = v,
                        Field::EpsilonMin => c.epsilon_min = v,
                        Field::Scale => c.scale = v,
                        Field::RewardClean => c.reward_clean = v,
                        Field::RewardObject => c.reward_object = v,
                        Field::RewardRepeat => c.reward_repeat = v,
                    }
                }
                c
            },
        )
}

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

/// A valid, small configuration (every field in range).
fn valid_config(max_runs: u32, max_episodes: u32) -> impl Strategy<Value = Config> {
    let params = (
        0.01..=1.0f64,
        0.0..=1.0f64,
        0.0..=1.0f64,
        prop_oneof![Just(1.0), 0.5..=1.0f64],
        0.0..=1.0f64, // epsilon_min, as a fraction of epsilon
    );
    let counts = (1u32..=20, 1..=max_runs, 1..=max_episodes, 0u64..1 << 53);
    (layout(), any_distance(), params, counts, any::<bool>())
        .prop_flat_map(|(l, distance, p, c, with_start)| {
            let cells = l.0 * l.1;
            let start = if with_start {
                (0..cells).prop_map(Some).boxed()
            } else {
                Just(None).boxed()
            };
            (Just(l), Just(distance), Just(p), Just(c), start)
        })
        .prop_map(
            |(
                (rows, cols, objects),
                distance,
                (alpha, gamma, epsilon, epsilon_decay, min_frac),
                (max_steps, runs, episodes, seed),
                start,
            )| {
                let mut c = Preset::Paper3x3.config();
                c.preset = None;
                c.grid = format!("{rows}x{cols}");
                c.objects = objects;
                c.distance = distance;
                c.start = start;
                c.alpha = alpha;
                c.gamma = gamma;
                c.epsilon = epsilon;
                c.epsilon_decay = epsilon_decay;
                c.epsilon_min = epsilon * min_frac;
                c.max_steps = max_steps;
                c.runs = runs;
                c.episodes = episodes;
                c.seed = seed;
                c.scale = 0.1;
                c
            },
        )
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
        while !t.finished() {
            prop_assert!(t.report().is_none());
            t.advance(budgets[calls % budgets.len()]);
            calls += 1;
            let p = t.progress();
            prop_assert!(p.runs_done >= last_done);
            last_done = p.runs_done;
            prop_assert!(calls <= 10 * 25 + 1, "trainer does not progress");
        }
        prop_assert_eq!(t.progress().runs_done, u64::from(want.config.runs));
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
