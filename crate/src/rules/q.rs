//! Q-learning (Eq. 1).

use super::{Algorithm, Fast, Rule};
use crate::policy::max_value;

/// Q-learning, Eq. 1: `Q(s, a) ← Q(s, a) + α[r + γ max_a' Q(s', a') − Q(s, a)]`. It ignores the
/// scale factor: its penalty is `+0.0`, so it is Q-SD with `s = 0` bit for bit.
#[derive(Debug, Clone, Copy)]
pub struct QLearning;

impl Rule for QLearning {
    const ALGORITHM: Algorithm = Algorithm::Q;
    const ON_POLICY: bool = false;
    const POSITIONED: bool = false;

    /// `max_a' Q(s', a')`, the greedy value of `s'` (Eq. 1).
    #[inline(always)]
    fn bootstrap(next: &[f32], _: Option<usize>, _: f32) -> f32 {
        max_value(next)
    }

    /// `r + γ max_a' Q(s', a')` (Eq. 1).
    #[inline(always)]
    fn target(reward: f32, gamma: f32, bootstrap: f32, _: f32) -> f32 {
        reward + gamma * bootstrap
    }

    /// Nothing: `+0.0` (subtracting it changes no value, not even `−0.0`).
    #[inline(always)]
    fn penalty(_: f32) -> f32 {
        0.0
    }
}

impl Fast for QLearning {}
