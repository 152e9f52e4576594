//! Expected SARSA with the Q-SD penalty (a rival of Eq. 3).

use super::{Algorithm, Rule};
use crate::learn::policy::max_value;

/// Expected SARSA with the Q-SD penalty:
/// `Q(s, a) ← Q(s, a) + α[r + γ Σ_a' π(a' | s') Q(s', a') − Q(s, a)] − s × dmetric`, under the
/// ε-greedy policy π of the episode.
#[derive(Debug, Clone, Copy)]
pub struct ExpectedSarsa;

impl Rule for ExpectedSarsa {
    const ALGORITHM: Algorithm = Algorithm::ExpectedSarsa;
    const LABEL: &'static str = "Expected SARSA (with the Q-SD penalty)";
    const SHORT: &'static str = "Expected SARSA";
    const BOOTSTRAP_WORDS: &'static str = "E_π Q(S′,·)";

    /// `E_π Q(s', ·)` under ε-greedy π: `ε · mean_a' Q(s', a') + (1 − ε) · max_a' Q(s', a')`.
    #[inline(always)]
    fn bootstrap(next: &[f32], _: Option<usize>, epsilon: f32) -> f32 {
        expected_value(next, epsilon)
    }
}

/// `E_π Q(s', ·)` under ε-greedy π: every action with ε/n, the maximum with the rest
/// (ties share it, and all have the maximum's value).
fn expected_value(row: &[f32], epsilon: f32) -> f32 {
    let mean = row.iter().sum::<f32>() / row.len() as f32;
    epsilon * mean + (1.0 - epsilon) * max_value(row)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expected_value_weights_the_maximum_by_one_minus_epsilon() {
        let v = expected_value(&[1.0, 0.0, 0.0, 3.0], 0.2);
        assert!((v - (0.2 * 1.0 + 0.8 * 3.0)).abs() < 1e-6);
    }
}
