//! Update rules: Q-learning (Eq. 1), Q-SD (Eq. 3) and its rivals (SARSA, Expected SARSA, a
//! shaped-reward Q-SD and a position-aware Q-SD). Q and Q-SD run on the optimised loop of
//! [`crate::learner`]; the rivals on the plain dense loop of [`crate::learner::rivals`].

use serde::{Deserialize, Serialize};

/// Which update the agent applies after each step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// Q-learning, Eq. 1: `Q ← Q + α[r + γ max Q(s',·) − Q]`. Ignores the scale factor.
    Q,
    /// Q-SD, Eq. 3 exactly as printed: `Q ← Q + α[r + γ max Q(s',·) − Q] − s × dmetric`.
    /// The penalty stands *outside* the α bracket. With `s = 0` it is bit-identical to [`Algorithm::Q`].
    #[default]
    Qsd,
    /// SARSA with the Q-SD penalty: the target bootstraps from the ε-greedy action actually
    /// taken next, `r + γ Q(s', a')`; `− s × dmetric` outside the bracket as in Eq. 3.
    Sarsa,
    /// Expected SARSA with the Q-SD penalty: `r + γ Σ_a π(a | s') Q(s', a)` under the ε-greedy π.
    ExpectedSarsa,
    /// Shaped-reward Q-SD: the penalty inside the target, as a reward,
    /// `Q ← Q + α[r − s·dmetric + γ max Q(s',·) − Q]`. Eq. 3 with scale `s` has the fixed point
    /// of this rule with `s/α`: shaped is gentler per update by a factor α.
    Shaped,
    /// Position-aware Q-SD: Eq. 3 on states that also hold the arm's cell, so that the distance
    /// penalty of a move depends only on the state and the action (it is Markov).
    Aware,
}

impl Algorithm {
    /// The names accepted on the command line and in the URL.
    pub const NAMES: &'static str = "q, qsd, sarsa, expected-sarsa, shaped, aware";

    /// Every algorithm, in the order the names list them.
    pub const ALL: [Algorithm; 6] = [
        Algorithm::Q,
        Algorithm::Qsd,
        Algorithm::Sarsa,
        Algorithm::ExpectedSarsa,
        Algorithm::Shaped,
        Algorithm::Aware,
    ];

    /// The algorithm's name (CLI, URL and JSON).
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Q => "q",
            Algorithm::Qsd => "qsd",
            Algorithm::Sarsa => "sarsa",
            Algorithm::ExpectedSarsa => "expected-sarsa",
            Algorithm::Shaped => "shaped",
            Algorithm::Aware => "aware",
        }
    }

    /// `true` for the rules the optimised loop runs (Q and Q-SD); the rivals use a dense table.
    pub fn fast(self) -> bool {
        matches!(self, Algorithm::Q | Algorithm::Qsd)
    }

    /// Parses an algorithm name.
    pub fn parse(name: &str) -> Option<Self> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }

    /// The new value of `Q(s, a)` given its old value `q`, the bootstrapped `target`
    /// (`r` at the terminal state, `r + γ max Q(s', ·)` otherwise) and `penalty = s × dmetric`.
    #[inline(always)]
    pub fn update(self, q: f32, target: f32, alpha: f32, penalty: f32) -> f32 {
        learn(q, target, alpha, self.penalty_of(penalty))
    }

    /// The penalty this rule subtracts for a move of length `distance` under scale factor
    /// `scale`: `s × dmetric` for Q-SD, `+0.0` for Q-learning. The training loop precomputes it
    /// for every move and then calls [`learn`], so it never branches on the algorithm.
    pub fn penalty(self, scale: f32, distance: f32) -> f32 {
        self.penalty_of(scale * distance)
    }

    /// What is subtracted outside the bracket of a `s × dmetric` penalty: all of it, except for
    /// Q-learning (ignores it) and the shaped rule (puts it inside the target instead).
    fn penalty_of(self, penalty: f32) -> f32 {
        match self {
            Algorithm::Q | Algorithm::Shaped => 0.0,
            _ => penalty,
        }
    }
}

/// Eq. 3 with a precomputed `penalty` ([`Algorithm::penalty`]): `q + α(target − q) − penalty`.
///
/// `x − (+0.0) == x` bit for bit for every `x` (`−0.0 − 0.0` is `−0.0`), so a zero penalty, which
/// is what [`Algorithm::Q`] and Q-SD with `s = 0` both use, reproduces Eq. 1 exactly.
#[inline(always)]
pub fn learn(q: f32, target: f32, alpha: f32, penalty: f32) -> f32 {
    q + alpha * (target - q) - penalty
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn qsd_step_by_hand() {
        // Q = 0.5, r = 1, γ max Q' = 0.9 × 0.2, α = 0.3, s × d = 0.1 × √2.
        let target = 1.0 + 0.9 * 0.2;
        let got = Algorithm::Qsd.update(0.5, target, 0.3, 0.1 * 2f32.sqrt());
        let want = 0.5 + 0.3 * (1.18 - 0.5) - 0.141_421_36;
        assert!((got - want).abs() < 1e-6, "{got} vs {want}");
    }

    #[test]
    fn precomputed_penalty_matches_update_bit_for_bit() {
        for alg in [Algorithm::Q, Algorithm::Qsd] {
            for &(q, t, s, d) in &[
                (0.0f32, 1.0f32, 0.1f32, 2f32.sqrt()),
                (-0.0, -0.01, 0.0, 1.0),
                (0.3, -1.0, 0.24, 0.0),
                (-2.5, 0.7, 1000.0, 7.0),
            ] {
                let a = alg.update(q, t, 0.3, s * d);
                let b = learn(q, t, 0.3, alg.penalty(s, d));
                assert_eq!(a.to_bits(), b.to_bits(), "{alg:?} {q} {t} {s} {d}");
            }
        }
    }

    #[test]
    fn zero_penalty_is_q_learning_bit_for_bit() {
        for &(q, t) in &[(0.0f32, 1.0f32), (-0.0, -0.01), (0.3, -1.0), (-2.5, 0.7)] {
            let a = Algorithm::Q.update(q, t, 0.3, 0.0);
            let b = Algorithm::Qsd.update(q, t, 0.3, 0.0);
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }
}
