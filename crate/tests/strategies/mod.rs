//! Generators shared by the property tests: any number a user might type, layouts,
//! configurations (any, and valid and small).
#![allow(dead_code)] // each test crate uses its own part of this

use proptest::prelude::*;
use proptest::test_runner::Config as ProptestConfig;
use qsd::config::presets::Preset;
use qsd::learn::rules::Algorithm;
use qsd::task::distance::DistanceModel;
use qsd::task::start::Start;
use qsd::task::success::Success;
use qsd::Config;

/// `cases` cases, and no regression files written into the source tree.
pub fn cases(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Any float a user might type, in or out of every field's range.
pub fn any_number() -> impl Strategy<Value = f64> {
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

pub fn any_algorithm() -> impl Strategy<Value = Algorithm> {
    proptest::sample::select(Algorithm::ALL.to_vec())
}

pub fn any_distance() -> impl Strategy<Value = DistanceModel> {
    prop_oneof![
        Just(DistanceModel::Euclidean),
        Just(DistanceModel::PaperLiteral)
    ]
}

/// A valid layout up to 4x4: `(rows, cols, objects)` with at least one free cell.
pub fn layout() -> impl Strategy<Value = (usize, usize, Vec<usize>)> {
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
pub enum Field {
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

pub fn any_field() -> impl Strategy<Value = Field> {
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
pub fn any_config() -> impl Strategy<Value = Config> {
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
            prop_oneof![
                3 => Just(Start::Free),
                1 => (0..cells + 2).prop_map(Start::Cell),
                1 => Just(Start::Stay),
            ],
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
                    success: if seed % 2 == 0 {
                        Success::Terminated
                    } else {
                        Success::Clean
                    },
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

/// A valid, small configuration (every field in range).
pub fn valid_config(max_runs: u32, max_episodes: u32) -> impl Strategy<Value = Config> {
    let params = (
        0.01..=1.0f64,
        0.0..=1.0f64,
        0.0..=1.0f64,
        prop_oneof![Just(1.0), 0.5..=1.0f64],
        0.0..=1.0f64, // epsilon_min, as a fraction of epsilon
    );
    let counts = (1u32..=20, 1..=max_runs, 1..=max_episodes, 0u64..1 << 53);
    (layout(), any_distance(), params, counts, 0..3u8)
        .prop_flat_map(|(l, distance, p, c, start_kind)| {
            let cells = l.0 * l.1;
            let start = match start_kind {
                0 => (0..cells).prop_map(Start::Cell).boxed(),
                1 => Just(Start::Stay).boxed(),
                _ => Just(Start::Free).boxed(),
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
                c.success = if seed % 3 == 0 {
                    Success::Clean
                } else {
                    Success::Terminated
                };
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
