//! One run's learner, whichever rule it follows: the optimised loop for Q and Q-SD
//! ([`Learner`]), the plain dense loop for the rivals ([`RivalLearner`]). Dispatched once per
//! episode, never per step.

use crate::run::learner::{Episode, Learner, Model, RivalLearner};

/// A run's learner.
#[derive(Debug, Clone)]
pub enum Agent {
    /// Q-learning or Q-SD on the optimised sparse table.
    Fast(Learner),
    /// SARSA, Expected SARSA, shaped or position-aware Q-SD on a dense table.
    Rival(RivalLearner),
}

impl Agent {
    /// Run `run` of the experiment described by `m`, over `states` states.
    pub fn new(m: &Model, states: usize, run: u64) -> Self {
        if m.algorithm().fast() {
            Agent::Fast(Learner::new(m, states, run))
        } else {
            Agent::Rival(RivalLearner::new(m, states, run))
        }
    }

    /// Run `run` afresh, reusing this learner's storage when it can (the fast loop's table).
    pub fn restart(&mut self, m: &Model, states: usize, run: u64) {
        match self {
            Agent::Fast(l) => l.restart(m, run),
            Agent::Rival(_) => *self = Agent::new(m, states, run),
        }
    }

    /// Brings a run's table back into cache before it trains again, when it has trained
    /// before: the fast loop's sparse table (a rival's dense one is left as it is).
    pub fn warm(&self) {
        match self {
            Agent::Fast(l) if l.episodes_done() > 0 => l.warm(),
            _ => {}
        }
    }

    /// The most memory one run's table may take (for sizing blocks of runs side by side).
    pub fn max_bytes(m: &Model, states: usize) -> u64 {
        if m.algorithm().fast() {
            Learner::max_bytes(m, states)
        } else {
            RivalLearner::max_bytes(m, states)
        }
    }

    /// Learns from the next episode; records the chosen cells into `trace` if given.
    pub fn episode(&mut self, m: &Model, trace: Option<&mut Vec<u8>>) -> Episode {
        match self {
            Agent::Fast(l) => l.episode(m, trace),
            Agent::Rival(l) => l.episode(m, trace),
        }
    }

    /// Learns from the next `count` episodes, handing each to `each(episode index, episode)`;
    /// records the last one's chosen cells into `trace` if given. The same episodes as
    /// [`Self::episode`] `count` times (the fast loop then does the per-episode work inside
    /// its own specialised copy).
    pub fn train(
        &mut self,
        m: &Model,
        count: usize,
        each: &mut dyn FnMut(usize, &Episode),
        mut trace: Option<&mut Vec<u8>>,
    ) {
        match self {
            Agent::Fast(l) => l.train(m, count, each, trace),
            Agent::Rival(l) => {
                for _ in 0..count {
                    let e = l.episodes_done();
                    each(e, &l.episode(m, trace.as_deref_mut()));
                }
            }
        }
    }

    /// The Q-table, dense and row-major by (state, arm position): a copy, since the fast loop
    /// keeps its table sparse (for tests and the inspector's checks, never the hot loop).
    pub fn q_table(&self) -> Vec<f32> {
        match self {
            Agent::Fast(l) => l.q_table(),
            Agent::Rival(l) => l.q_table().to_vec(),
        }
    }

    /// Follows the learned policy greedily for one episode; returns it and its cleaning order.
    pub fn greedy_episode(&mut self, m: &Model) -> (Episode, Vec<u8>) {
        match self {
            Agent::Fast(l) => l.greedy_episode(m),
            Agent::Rival(l) => l.greedy_episode(m),
        }
    }
}
