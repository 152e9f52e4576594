//! Q-learning (Eq. 1).

use super::{Algorithm, Fast, PenaltyPlace, Rule};

/// Q-learning, Eq. 1: `Q(s, a) ← Q(s, a) + α[r + γ max_a' Q(s', a') − Q(s, a)]`. It ignores the
/// scale factor: its penalty is `+0.0`, so it is Q-SD with `s = 0` bit for bit.
#[derive(Debug, Clone, Copy)]
pub struct QLearning;

impl Rule for QLearning {
    const ALGORITHM: Algorithm = Algorithm::Q;
    const LABEL: &'static str = "Q-learning (Eq. 1)";
    const SHORT: &'static str = "Q-learning";
    const PENALTY_PLACE: PenaltyPlace = PenaltyPlace::None;

    /// Nothing: `+0.0` (subtracting it changes no value, not even `−0.0`).
    #[inline(always)]
    fn penalty(_: f32) -> f32 {
        0.0
    }
}

impl Fast for QLearning {}
