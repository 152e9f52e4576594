//! What every run of an experiment shares ([`Model`]) and what one episode did ([`Episode`]).

use crate::config::Checked;
use crate::learn::policy::schedule;
use crate::learn::rng::Chance;
use crate::learn::rules::Algorithm;
use crate::task::distance::DistanceTable;
use crate::task::env::{Dynamics, Rewards};
use crate::task::success::Success;

/// What one move costs a rule, precomputed for every (previous cell, chosen cell) pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Move {
    /// `s × dmetric`, what a rule's penalty or target takes from the move
    /// ([`crate::learn::rules::Rule::penalty`]): multiplied once here instead of every step.
    pub(super) scaled_distance: f32,
    /// `dmetric` as the `f32` the distance table holds, widened once here instead of every step.
    pub(super) distance: f64,
}

/// Everything the runs of an experiment share, precomputed once from a [`Checked`] config.
#[derive(Debug, Clone)]
pub struct Model {
    pub(super) dynamics: Dynamics,
    pub(super) distances: DistanceTable,
    /// `moves[from * actions + to]`, `from` up to and including the start index.
    pub(super) moves: Vec<Move>,
    pub(super) explore: Vec<Chance>,
    /// Rewards by [`Dynamics::transition_code`], as summed (`f64`) and as learned from (`f32`).
    pub(super) rewards: [f64; 4],
    pub(super) rewards_f32: [f32; 4],
    pub(super) alpha: f32,
    pub(super) gamma: f32,
    pub(super) max_steps: u32,
    pub(super) seed: u64,
    pub(super) algorithm: Algorithm,
    /// ε per episode, for the rules whose bootstrap depends on it (Expected SARSA).
    pub(super) epsilons: Vec<f32>,
    /// [`crate::task::start::Start::Stay`]: an episode starts where the previous one ended.
    pub(super) stay: bool,
}

impl Model {
    /// Precomputes transitions, distances and the ε schedule of `checked`.
    pub fn new(checked: &Checked) -> Self {
        let c = checked.config();
        let layout = checked.layout();
        let rewards = Rewards {
            by_outcome: [c.reward_clean, c.reward_object, c.reward_repeat],
        };
        let distances = DistanceTable::new(layout, c.distance, c.start.cell());
        let scale = c.scale as f32;
        let moves = (0..=layout.cells())
            .flat_map(|from| distances.row(from).iter())
            .map(|&d| Move {
                scaled_distance: scale * d,
                distance: f64::from(d),
            })
            .collect();
        Model {
            dynamics: Dynamics::new(layout),
            distances,
            moves,
            explore: schedule(c.epsilon, c.epsilon_decay, c.epsilon_min, c.episodes),
            rewards: rewards.by_code(),
            rewards_f32: rewards.by_code().map(|r| r as f32),
            alpha: c.alpha as f32,
            gamma: c.gamma as f32,
            max_steps: c.max_steps,
            seed: c.seed,
            algorithm: c.algorithm,
            epsilons: crate::learn::policy::epsilons(
                c.epsilon,
                c.epsilon_decay,
                c.epsilon_min,
                c.episodes,
            )
            .into_iter()
            .map(|e| e as f32)
            .collect(),
            stay: c.start.stays(),
        }
    }

    /// The update rule.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// Number of actions (cells).
    pub fn actions(&self) -> usize {
        self.dynamics.actions()
    }

    /// Episodes per run.
    pub fn episodes(&self) -> usize {
        self.explore.len()
    }

    /// Where the arm is before a run's first episode: the start index (a free first move, or
    /// the start cell's costs).
    pub(super) fn first_start(&self) -> usize {
        self.distances.start_index()
    }

    /// Where the arm is before the next episode, the last having ended over cell `last`: still
    /// there under `stay`, else back at the start index.
    #[inline]
    pub(super) fn next_start(&self, last: usize) -> usize {
        if self.stay {
            last
        } else {
            self.distances.start_index()
        }
    }
}

/// What one episode did: the per-episode quantities that the metrics average.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Episode {
    /// Reached `S_T` (every free cell clean) before the step limit.
    pub terminated: bool,
    /// Steps taken.
    pub steps: u32,
    /// Summed reward (Eq. 2).
    pub reward: f64,
    /// Summed `dmetric`: the distance the arm moved.
    pub distance: f64,
    /// Tried to clean an object cell at least once (the paper's "failed state").
    pub touched_object: bool,
}

impl Episode {
    /// A success under [`Success::Clean`]: terminated without ever trying an object cell.
    pub fn clean(&self) -> bool {
        self.terminated && !self.touched_object
    }

    /// A success under `success` ([`crate::task::success`]).
    pub fn succeeded(&self, success: Success) -> bool {
        match success {
            Success::Terminated => self.terminated,
            Success::Clean => self.clean(),
        }
    }
}
