//! Q-SD (Eq. 3), the paper's rule.

use super::{Algorithm, Fast, Rule};
use crate::policy::max_value;

/// Q-SD, Eq. 3 exactly as printed:
/// `Q(s, a) ← Q(s, a) + α[r + γ max_a' Q(s', a') − Q(s, a)] − s × dmetric`. The penalty
/// stands *outside* the α bracket; with `s = 0` it is bit-identical to Q-learning (Eq. 1).
#[derive(Debug, Clone, Copy)]
pub struct Qsd;

impl Rule for Qsd {
    const ALGORITHM: Algorithm = Algorithm::Qsd;
    const ON_POLICY: bool = false;
    const POSITIONED: bool = false;

    /// `max_a' Q(s', a')`, as Eq. 1.
    #[inline(always)]
    fn bootstrap(next: &[f32], _: Option<usize>, _: f32) -> f32 {
        max_value(next)
    }

    /// `r + γ max_a' Q(s', a')`, as Eq. 1: the distance stays out of the target.
    #[inline(always)]
    fn target(reward: f32, gamma: f32, bootstrap: f32, _: f32) -> f32 {
        reward + gamma * bootstrap
    }

    /// `s × dmetric`, all of it, outside the bracket (Eq. 3).
    #[inline(always)]
    fn penalty(cost: f32) -> f32 {
        cost
    }
}

impl Fast for Qsd {}
