//! One run of Algorithm 1: a fresh Q-table learning over episodes. This is the hot loop.

use crate::config::Checked;
use crate::distance::DistanceTable;
use crate::env::{Dynamics, Rewards};
use crate::policy::{epsilon_greedy, greedy, row_max, schedule};
use crate::rng::{Chance, RunRng};
use crate::rules::Algorithm;

/// Everything the runs of an experiment share, precomputed once from a [`Checked`] config.
#[derive(Debug, Clone)]
pub struct Model {
    dynamics: Dynamics,
    distances: DistanceTable,
    algorithm: Algorithm,
    explore: Vec<Chance>,
    rewards: Rewards,
    rewards_f32: [f32; 3],
    alpha: f32,
    gamma: f32,
    scale: f32,
    max_steps: u32,
    seed: u64,
}

impl Model {
    /// Precomputes transitions, distances and the ε schedule of `checked`.
    pub fn new(checked: &Checked) -> Self {
        let c = checked.config();
        let layout = checked.layout();
        let rewards = Rewards {
            by_outcome: [c.reward_clean, c.reward_object, c.reward_repeat],
        };
        Model {
            dynamics: Dynamics::new(layout),
            distances: DistanceTable::new(layout, c.distance, c.start),
            algorithm: c.algorithm,
            explore: schedule(c.epsilon, c.epsilon_decay, c.epsilon_min, c.episodes),
            rewards,
            rewards_f32: rewards.by_outcome.map(|r| r as f32),
            alpha: c.alpha as f32,
            gamma: c.gamma as f32,
            scale: c.scale as f32,
            max_steps: c.max_steps,
            seed: c.seed,
        }
    }

    /// Number of actions (cells).
    pub fn actions(&self) -> usize {
        self.dynamics.actions()
    }

    /// Episodes per run.
    pub fn episodes(&self) -> usize {
        self.explore.len()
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
}

/// One run: its own Q-table (zero-initialised) and its own generator.
#[derive(Debug, Clone)]
pub struct Learner {
    q: Vec<f32>,
    rng: RunRng,
    next_episode: usize,
}

impl Learner {
    /// Run `run` of the experiment described by `model`.
    pub fn new(model: &Model, states: usize, run: u64) -> Self {
        Learner {
            q: vec![0.0; states * model.actions()],
            rng: RunRng::for_run(model.seed, run),
            next_episode: 0,
        }
    }

    /// How many episodes this run has learned from.
    pub fn episodes_done(&self) -> usize {
        self.next_episode
    }

    /// The Q-table, row-major by state (`Q[S, G]`).
    pub fn q_table(&self) -> &[f32] {
        &self.q
    }

    /// Learns from the next episode (Algorithm 1). Records the chosen cells into `trace` if given.
    pub fn episode(&mut self, m: &Model, mut trace: Option<&mut Vec<u8>>) -> Episode {
        let explore = m.explore[self.next_episode];
        self.next_episode += 1;
        if let Some(t) = trace.as_deref_mut() {
            t.clear();
        }
        let n = m.actions();
        let goal = m.dynamics.all_clean();
        let mut state = 0u32;
        let mut prev = m.distances.start_index();
        let mut out = Episode::default();
        // The maximum of the current row, carried from the previous step's target when that
        // row was not updated since (saves one reduction per step).
        let mut best = row_max(&self.q[..n]);
        loop {
            let row = state as usize * n;
            let action = epsilon_greedy(&self.q[row..row + n], best, explore, &mut self.rng);
            let (next, outcome) = m.dynamics.transition(state, action);
            let d = m.distances.row(prev)[action];
            let terminated = next == goal;
            let r = m.rewards_f32[outcome as usize];
            let nrow = next as usize * n;
            let next_best = row_max(&self.q[nrow..nrow + n]);
            // No bootstrap from the terminal state.
            let target = if terminated {
                r
            } else {
                r + m.gamma * next_best.best
            };
            let cell = &mut self.q[row + action];
            *cell = m.algorithm.update(*cell, target, m.alpha, m.scale * d);
            out.steps += 1;
            out.reward += m.rewards.of(outcome);
            out.distance += f64::from(d);
            if let Some(t) = trace.as_deref_mut() {
                t.push(action as u8);
            }
            if terminated {
                out.terminated = true;
                return out;
            }
            if out.steps >= m.max_steps {
                return out;
            }
            // A failed or repeated clean stays in the row just updated: its maximum may have moved.
            best = if next == state {
                row_max(&self.q[row..row + n])
            } else {
                next_best
            };
            state = next;
            prev = action;
        }
    }

    /// Follows the learned policy greedily (ε = 0, no learning) for one episode; returns what it did
    /// and the cleaning sequence. Ties are still broken at random, from this run's generator.
    pub fn greedy_episode(&mut self, m: &Model) -> (Episode, Vec<u8>) {
        let n = m.actions();
        let goal = m.dynamics.all_clean();
        let mut state = 0u32;
        let mut prev = m.distances.start_index();
        let mut out = Episode::default();
        let mut sequence = Vec::new();
        while out.steps < m.max_steps {
            let row = state as usize * n;
            let action = greedy(&self.q[row..row + n], &mut self.rng);
            let (next, outcome) = m.dynamics.transition(state, action);
            out.steps += 1;
            out.reward += m.rewards.of(outcome);
            out.distance += f64::from(m.distances.row(prev)[action]);
            sequence.push(action as u8);
            if next == goal {
                out.terminated = true;
                break;
            }
            state = next;
            prev = action;
        }
        (out, sequence)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::Preset;

    fn model(edit: impl FnOnce(&mut crate::config::Config)) -> (Model, usize) {
        let mut c = Preset::Paper3x3.config();
        edit(&mut c);
        let checked = c.check().unwrap();
        (Model::new(&checked), checked.layout().states())
    }

    #[test]
    fn a_terminated_episode_cleaned_every_free_cell() {
        let (m, states) = model(|c| c.max_steps = 1000);
        let mut l = Learner::new(&m, states, 0);
        let mut trace = Vec::new();
        let e = l.episode(&m, Some(&mut trace));
        assert!(e.terminated);
        for g in [0, 1, 2, 3, 5, 6, 7, 8] {
            assert!(trace.contains(&g), "cell {g} never cleaned: {trace:?}");
        }
        assert_eq!(trace.len() as u32, e.steps);
    }

    #[test]
    fn first_update_matches_eq3_by_hand() {
        // One step on a zero table: Q(s0, a) = α·r − s·0 (first move is free).
        let (m, states) = model(|c| {
            c.max_steps = 1;
            c.epsilon = 0.0;
            c.scale = 0.5;
        });
        let mut l = Learner::new(&m, states, 3);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let a = trace[0] as usize;
        let want = if a == 4 { -0.3 } else { 0.3 };
        assert!((l.q_table()[a] - want).abs() < 1e-7);
    }

    #[test]
    fn second_move_pays_the_distance_penalty() {
        let (m, states) = model(|c| {
            c.max_steps = 2;
            c.scale = 0.5;
            c.alpha = 1.0;
            c.gamma = 0.0;
        });
        let mut l = Learner::new(&m, states, 5);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let (a0, a1) = (trace[0] as usize, trace[1] as usize);
        let layout = crate::layout::Layout::new(3, 3, &[4]).unwrap();
        let d = crate::distance::DistanceModel::Euclidean.between(&layout, a0, a1) as f32;
        let (s1, outcome) = m.dynamics.transition(0, a0);
        let r = m.rewards_f32[m.dynamics.transition(s1, a1).1 as usize];
        let _ = outcome;
        let got = l.q_table()[s1 as usize * 9 + a1];
        assert!(
            (got - (r - 0.5 * d)).abs() < 1e-6,
            "{got} vs {}",
            r - 0.5 * d
        );
    }

    #[test]
    fn greedy_episode_respects_the_step_limit() {
        let (m, states) = model(|_| {});
        let mut l = Learner::new(&m, states, 0);
        let (e, seq) = l.greedy_episode(&m);
        assert!(e.steps <= 10);
        assert_eq!(seq.len() as u32, e.steps);
    }
}
