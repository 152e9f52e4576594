//! Update rules: Q-learning (Eq. 1) and Q-SD (Eq. 3). More rules (SARSA, shaped rewards, a
//! position-aware state) are added as more [`Algorithm`] variants.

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
}

impl Algorithm {
    /// The names accepted on the command line and in the URL.
    pub const NAMES: &'static str = "q, qsd";

    /// Parses an algorithm name.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "q" => Some(Algorithm::Q),
            "qsd" => Some(Algorithm::Qsd),
            _ => None,
        }
    }

    /// The new value of `Q(s, a)` given its old value `q`, the bootstrapped `target`
    /// (`r` at the terminal state, `r + γ max Q(s', ·)` otherwise) and `penalty = s × dmetric`.
    #[inline(always)]
    pub fn update(self, q: f32, target: f32, alpha: f32, penalty: f32) -> f32 {
        match self {
            Algorithm::Q => learn(q, target, alpha, 0.0),
            Algorithm::Qsd => learn(q, target, alpha, penalty),
        }
    }

    /// The penalty this rule subtracts for a move of length `distance` under scale factor
    /// `scale`: `s × dmetric` for Q-SD, `+0.0` for Q-learning. The training loop precomputes it
    /// for every move and then calls [`learn`], so it never branches on the algorithm.
    pub fn penalty(self, scale: f32, distance: f32) -> f32 {
        match self {
            Algorithm::Q => 0.0,
            Algorithm::Qsd => scale * distance,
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
