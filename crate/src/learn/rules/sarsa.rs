//! SARSA with the Q-SD penalty (a rival of Eq. 3).

use super::{Algorithm, Rule};

/// SARSA with the Q-SD penalty:
/// `Q(s, a) ← Q(s, a) + α[r + γ Q(s', a') − Q(s, a)] − s × dmetric`, where `a'` is the
/// ε-greedy action actually taken next, chosen before the update (on-policy).
#[derive(Debug, Clone, Copy)]
pub struct Sarsa;

impl Rule for Sarsa {
    const ALGORITHM: Algorithm = Algorithm::Sarsa;
    const LABEL: &'static str = "SARSA (with the Q-SD penalty)";
    const SHORT: &'static str = "SARSA";
    const BOOTSTRAP_WORDS: &'static str = "Q(S′,a′)";
    const ON_POLICY: bool = true;

    /// `Q(s', a')` for the action `a'` taken next.
    #[inline(always)]
    fn bootstrap(next: &[f32], next_action: Option<usize>, _: f32) -> f32 {
        next[next_action.expect("an on-policy rule chooses a' before its update")]
    }
}
