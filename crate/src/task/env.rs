//! The table-cleaning MDP (Section II): states are clean/unclean bits of the free cells,
//! actions are "clean cell g", rewards follow Eq. 2.

use crate::task::layout::Layout;

/// What an action did, which selects its reward (Eq. 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Cleaned an unclean cell: `+1` by default.
    Cleaned = 0,
    /// Tried to clean an object cell, a "failed state": the state stays, `−1` by default.
    Object = 1,
    /// Cleaned a cell that was already clean: `−0.01` by default.
    Repeat = 2,
}

/// The rewards of Eq. 2, indexed by [`Outcome`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rewards {
    /// Reward for each outcome, in [`Outcome`] order.
    pub by_outcome: [f64; 3],
}

impl Rewards {
    /// The paper's rewards: +1, −1, −0.01.
    pub const PAPER: Rewards = Rewards {
        by_outcome: [1.0, -1.0, -0.01],
    };

    /// The reward of `outcome`.
    #[inline]
    pub fn of(&self, outcome: Outcome) -> f64 {
        self.by_outcome[outcome as usize]
    }

    /// The rewards indexed by [`Dynamics::transition_code`]: four entries, so that indexing with
    /// a 2-bit code needs no bounds check.
    pub fn by_code(&self) -> [f64; 4] {
        let [clean, object, repeat] = self.by_outcome;
        [clean, object, repeat, repeat]
    }
}

/// The state machine of Tables I/II: how an action changes the clean mask.
#[derive(Debug, Clone)]
pub struct Dynamics {
    /// For each action, the state bit of its cell, or 0 for an object cell.
    bits: Vec<u32>,
    all_clean: u32,
}

impl Dynamics {
    /// The transitions of `layout`.
    pub fn new(layout: &Layout) -> Self {
        let mut bits = vec![0u32; layout.cells()];
        for (i, &g) in layout.free().iter().enumerate() {
            bits[g] = 1 << i;
        }
        Dynamics {
            bits,
            all_clean: layout.all_clean(),
        }
    }

    /// Number of actions.
    pub fn actions(&self) -> usize {
        self.bits.len()
    }

    /// The terminal state `S_T`: every free cell clean.
    #[inline]
    pub fn all_clean(&self) -> u32 {
        self.all_clean
    }

    /// `StateTransit(s, g)` of Algorithm 1: the next state and what happened.
    #[inline(always)]
    pub fn transition(&self, state: u32, action: usize) -> (u32, Outcome) {
        let (next, code) = self.transition_code(state, action);
        let outcome = match code {
            0 => Outcome::Cleaned,
            1 => Outcome::Object,
            _ => Outcome::Repeat,
        };
        (next, outcome)
    }

    /// [`Self::transition`] with the outcome as a code in `0..4` that indexes
    /// [`Rewards::by_code`]: bit 0 "object cell", bit 1 "already clean" (so it equals
    /// `Outcome as usize`; code 3 cannot occur). Computed branch-free, because exploration makes
    /// the outcome unpredictable step to step, and with no enum so the training loop looks its
    /// rewards up directly.
    #[inline(always)]
    pub fn transition_code(&self, state: u32, action: usize) -> (u32, usize) {
        transition_by_bit(state, self.bits[action])
    }

    /// Each action's state bit (0 for an object cell), for [`transition_by_bit`].
    pub fn bits(&self) -> &[u32] {
        &self.bits
    }
}

/// [`Dynamics::transition_code`] from the chosen cell's state bit `bit` (one of
/// [`Dynamics::bits`]), for the training loop, which slices the bits to a length the compiler
/// knows.
#[inline(always)]
pub fn transition_by_bit(state: u32, bit: u32) -> (u32, usize) {
    let code = usize::from(bit == 0) | usize::from(state & bit != 0) << 1;
    (state | bit, code)
}

/// One step's result, in Gymnasium's shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The next state (clean mask of the free cells).
    pub obs: u32,
    /// The reward of Eq. 2.
    pub reward: f64,
    /// The MDP ended: every free cell is clean.
    pub terminated: bool,
    /// The step limit was reached before the MDP ended.
    pub truncated: bool,
    /// What the action did.
    pub outcome: Outcome,
}

/// A Gymnasium-style environment (`reset`, `step`) for tests, tools and teaching. The training
/// loop uses [`Dynamics`] directly so that it allocates and branches as little as possible.
#[derive(Debug, Clone)]
pub struct CleaningEnv {
    dynamics: Dynamics,
    rewards: Rewards,
    max_steps: u32,
    state: u32,
    steps: u32,
}

impl CleaningEnv {
    /// An environment for `layout` with the given rewards and step limit.
    pub fn new(layout: &Layout, rewards: Rewards, max_steps: u32) -> Self {
        CleaningEnv {
            dynamics: Dynamics::new(layout),
            rewards,
            max_steps,
            state: 0,
            steps: 0,
        }
    }

    /// Starts an episode with every free cell unclean; returns the observation.
    pub fn reset(&mut self) -> u32 {
        self.state = 0;
        self.steps = 0;
        self.state
    }

    /// Cleans cell `action`.
    pub fn step(&mut self, action: usize) -> Step {
        let (next, outcome) = self.dynamics.transition(self.state, action);
        self.state = next;
        self.steps += 1;
        let terminated = next == self.dynamics.all_clean();
        Step {
            obs: next,
            reward: self.rewards.of(outcome),
            terminated,
            truncated: !terminated && self.steps >= self.max_steps,
            outcome,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env3() -> CleaningEnv {
        CleaningEnv::new(&Layout::new(3, 3, &[4]).unwrap(), Rewards::PAPER, 10)
    }

    #[test]
    fn cleaning_g1_sets_its_bit() {
        let mut env = env3();
        env.reset();
        let s = env.step(0);
        assert_eq!((s.obs, s.reward, s.outcome), (1, 1.0, Outcome::Cleaned));
    }

    #[test]
    fn object_cell_is_a_failed_state() {
        let mut env = env3();
        env.reset();
        env.step(0);
        let s = env.step(4);
        assert_eq!((s.obs, s.reward, s.terminated), (1, -1.0, false));
    }

    #[test]
    fn repeat_costs_a_little() {
        let mut env = env3();
        env.reset();
        env.step(8);
        let s = env.step(8);
        assert_eq!((s.reward, s.outcome), (-0.01, Outcome::Repeat));
    }

    #[test]
    fn cleaning_every_free_cell_terminates() {
        let mut env = env3();
        env.reset();
        let mut last = None;
        for g in [0, 1, 2, 3, 5, 6, 7, 8] {
            last = Some(env.step(g));
        }
        let s = last.unwrap();
        assert!(s.terminated && !s.truncated);
        assert_eq!(s.obs, 0xff);
    }

    #[test]
    fn transition_code_is_the_outcome() {
        let d = Dynamics::new(&Layout::new(3, 3, &[4]).unwrap());
        for state in 0..256u32 {
            for action in 0..9 {
                let (next, outcome) = d.transition(state, action);
                assert_eq!(d.transition_code(state, action), (next, outcome as usize));
                let r = Rewards::PAPER;
                assert_eq!(r.by_code()[outcome as usize], r.of(outcome));
            }
        }
    }

    #[test]
    fn step_limit_truncates() {
        let mut env = CleaningEnv::new(&Layout::new(3, 3, &[4]).unwrap(), Rewards::PAPER, 2);
        env.reset();
        assert!(!env.step(0).truncated);
        let s = env.step(0);
        assert!(s.truncated && !s.terminated);
    }
}
