//! The rival rules of [`Algorithm`](crate::learn::rules::Algorithm) (SARSA, Expected SARSA, shaped-reward Q-SD and
//! position-aware Q-SD) on a plain dense Q-table and a textbook loop. They are for comparison,
//! not for speed: the paper's rules (Q, Q-SD) keep the optimised loop of [`super::Learner`], which
//! must agree with this one bit for bit. Same environment, rewards, distances, ε schedule and
//! generator discipline, so a comparison differs only in the rule.

use super::greedy::greedy_walk;
use super::{Episode, Model};
use crate::learn::policy::greedy;
use crate::learn::rng::RunRng;
use crate::learn::rules::{with_rule, Rule};

/// How many arm positions a state distinguishes: every cell plus "not moved yet" for a
/// [`Rule::POSITIONED`] rule (position-aware Q-SD), a single one otherwise.
pub fn positions(m: &Model) -> usize {
    if with_rule!(m.algorithm, R => R::POSITIONED) {
        m.actions() + 1
    } else {
        1
    }
}

/// The row of `state` with the arm over `prev` (a cell, or the start index) in a dense table
/// of `positions` arm positions per state: a rule that ignores the arm ([`positions`] 1) has one
/// row per state. The one place this index is written.
pub fn dense_row(state: u32, prev: usize, positions: usize) -> usize {
    let pos = if positions == 1 { 0 } else { prev };
    state as usize * positions + pos
}

/// One run of any rule on a dense Q-table (zero-initialised) with its own generator.
#[derive(Debug, Clone)]
pub struct RivalLearner {
    q: Vec<f32>,
    positions: usize,
    rng: RunRng,
    next_episode: usize,
    /// The arm's position before the next episode (a cell, or the start index).
    rest: usize,
}

impl RivalLearner {
    /// Run `run` of the experiment described by `m`.
    pub fn new(m: &Model, states: usize, run: u64) -> Self {
        let positions = positions(m);
        RivalLearner {
            q: vec![0.0; states * positions * m.actions()],
            positions,
            rng: RunRng::for_run(m.seed, run),
            next_episode: 0,
            rest: m.first_start(),
        }
    }

    /// How many episodes this run has learned from.
    pub fn episodes_done(&self) -> usize {
        self.next_episode
    }

    /// Bytes of the dense table over `states` states: `states × positions × actions` values of
    /// 4 bytes.
    pub fn max_bytes(m: &Model, states: usize) -> u64 {
        (states * positions(m) * m.actions()) as u64 * 4
    }

    /// Offset of the row of `state` with the arm over `prev` (a cell, or the start index).
    fn row(&self, m: &Model, state: u32, prev: usize) -> usize {
        dense_row(state, prev, self.positions) * m.actions()
    }

    fn choose(&mut self, m: &Model, row: usize, explore: bool) -> usize {
        let n = m.actions();
        if explore {
            self.rng.below(n as u32) as usize
        } else {
            greedy(&self.q[row..row + n], &mut self.rng)
        }
    }

    fn epsilon_greedy(&mut self, m: &Model, row: usize, e: usize) -> usize {
        let explore = m.explore[e].happens(&mut self.rng);
        self.choose(m, row, explore)
    }

    /// Learns from the next episode. Records the chosen cells into `trace` if given.
    pub fn episode(&mut self, m: &Model, trace: Option<&mut Vec<u8>>) -> Episode {
        with_rule!(m.algorithm, R => self.episode_with::<R>(m, trace))
    }

    /// [`Self::episode`] under the rule `R`: Algorithm 1, with the bootstrap, target and penalty
    /// of `R`.
    fn episode_with<R: Rule>(&mut self, m: &Model, mut trace: Option<&mut Vec<u8>>) -> Episode {
        let e = self.next_episode;
        self.next_episode += 1;
        if let Some(t) = trace.as_deref_mut() {
            t.clear();
        }
        let n = m.actions();
        let goal = m.dynamics.all_clean();
        let mut state = 0u32;
        let mut prev = self.rest;
        let mut out = Episode::default();
        let mut action = self.epsilon_greedy(m, self.row(m, state, prev), e);
        loop {
            let row = self.row(m, state, prev);
            let (next, code) = m.dynamics.transition_code(state, action);
            let mv = m.moves[prev * n + action];
            let terminated = next == goal;
            let next_row = self.row(m, next, action);
            // An on-policy rule picks its next action before the update, as its definition
            // requires.
            let next_action =
                (R::ON_POLICY && !terminated).then(|| self.epsilon_greedy(m, next_row, e));
            let bootstrap = if terminated {
                0.0
            } else {
                R::bootstrap(&self.q[next_row..next_row + n], next_action, m.epsilons[e])
            };
            let cell = &mut self.q[row + action];
            *cell = R::update(
                *cell,
                m.alpha,
                m.rewards_f32[code],
                m.gamma,
                bootstrap,
                mv.scaled_distance,
            );
            out.steps += 1;
            out.reward += m.rewards[code];
            out.distance += mv.distance;
            out.touched_object |= code & 1 != 0;
            if let Some(t) = trace.as_deref_mut() {
                t.push(action as u8);
            }
            if terminated || out.steps >= m.max_steps {
                out.terminated = terminated;
                self.rest = m.next_start(action);
                return out;
            }
            state = next;
            prev = action;
            action = match next_action {
                Some(a) => a,
                None => self.epsilon_greedy(m, next_row, e),
            };
        }
    }

    /// Follows the learned policy greedily (ε = 0, no learning) for one episode.
    pub fn greedy_episode(&mut self, m: &Model) -> (Episode, Vec<u8>) {
        greedy_walk(m, |state, prev| {
            let row = self.row(m, state, prev);
            self.choose(m, row, false)
        })
    }

    /// The Q-table, row-major by (state, arm position).
    pub fn q_table(&self) -> &[f32] {
        &self.q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;
    use crate::learn::rules::Algorithm;

    /// A one-step episode from the zero table, α = 0.5, γ = 0.9, with the arm starting over
    /// cell 0 so the first move costs its distance: (model, learner, the action taken).
    fn one_step(algorithm: Algorithm, scale: f64) -> (Model, RivalLearner, usize) {
        let mut c = Preset::Paper3x3.config();
        c.algorithm = algorithm;
        c.scale = scale;
        c.alpha = 0.5;
        c.max_steps = 1;
        c.start = crate::task::start::Start::Cell(0);
        let checked = c.check().unwrap();
        let m = Model::new(&checked);
        let mut l = RivalLearner::new(&m, checked.layout().states(), 11);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let a = trace[0] as usize;
        (m, l, a)
    }

    fn reward_of(a: usize) -> f32 {
        if a == 4 {
            -1.0
        } else {
            1.0
        }
    }

    fn distance_from_0(a: usize) -> f32 {
        let (r, c) = ((a / 3) as f32, (a % 3) as f32);
        r.hypot(c)
    }

    #[test]
    fn each_rule_matches_a_step_by_hand() {
        // From a zero table every bootstrap is 0, so the first update isolates the penalty.
        type Rule = fn(f32, f32) -> f32;
        let cases: [(Algorithm, Rule); 4] = [
            // SARSA / Expected SARSA / aware: α·r − s·d (penalty outside, as Eq. 3).
            (Algorithm::Sarsa, |r: f32, d: f32| 0.5 * r - 0.2 * d),
            (Algorithm::ExpectedSarsa, |r: f32, d: f32| 0.5 * r - 0.2 * d),
            (Algorithm::Aware, |r: f32, d: f32| 0.5 * r - 0.2 * d),
            // Shaped: α·(r − s·d), the penalty inside the target.
            (Algorithm::Shaped, |r: f32, d: f32| 0.5 * (r - 0.2 * d)),
        ];
        for (alg, want) in cases {
            let (m, l, a) = one_step(alg, 0.2);
            let row = l.row(&m, 0, m.distances.start_index());
            let got = l.q_table()[row + a];
            let expect = want(reward_of(a), distance_from_0(a));
            assert!((got - expect).abs() < 1e-6, "{alg:?}: {got} vs {expect}");
        }
    }

    #[test]
    fn aware_rows_depend_on_the_arm_position() {
        let (m, l, _) = one_step(Algorithm::Aware, 0.2);
        assert_eq!(positions(&m), 10);
        assert_ne!(l.row(&m, 3, 0), l.row(&m, 3, 1));
        let (m, l, _) = one_step(Algorithm::Sarsa, 0.2);
        assert_eq!(l.row(&m, 3, 0), l.row(&m, 3, 1));
    }

    #[test]
    fn every_rival_learns_the_3x3_task() {
        for alg in [
            Algorithm::Sarsa,
            Algorithm::ExpectedSarsa,
            Algorithm::Shaped,
            Algorithm::Aware,
        ] {
            let mut c = Preset::Paper3x3.config();
            c.algorithm = alg;
            c.scale = 0.05;
            c.runs = 40;
            c.episodes = 150;
            let report = crate::Experiment::new(c.check().unwrap()).train();
            let late = report.curves.success_rate[130..].iter().sum::<f64>() / 20.0;
            assert!(late > 0.5, "{alg:?} late success {late}");
        }
    }
}
