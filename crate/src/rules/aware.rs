//! Position-aware Q-SD (a rival of Eq. 3).

use super::{Algorithm, Rule};
use crate::policy::max_value;

/// Position-aware Q-SD: Eq. 3 on states that also hold the arm's cell (or "not moved yet"), so
/// that the distance penalty of a move depends only on the state and the action (it is Markov).
/// The update is Q-SD's; only the table's rows differ.
#[derive(Debug, Clone, Copy)]
pub struct Aware;

impl Rule for Aware {
    const ALGORITHM: Algorithm = Algorithm::Aware;
    const ON_POLICY: bool = false;
    const POSITIONED: bool = true;

    /// `max_a' Q(s', a')` over the row of `s'` with the arm over the cell just cleaned.
    #[inline(always)]
    fn bootstrap(next: &[f32], _: Option<usize>, _: f32) -> f32 {
        max_value(next)
    }

    /// `r + γ max_a' Q(s', a')`, as Eq. 3.
    #[inline(always)]
    fn target(reward: f32, gamma: f32, bootstrap: f32, _: f32) -> f32 {
        reward + gamma * bootstrap
    }

    /// `s × dmetric` outside the bracket, as Eq. 3.
    #[inline(always)]
    fn penalty(cost: f32) -> f32 {
        cost
    }
}
