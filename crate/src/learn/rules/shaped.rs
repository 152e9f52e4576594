//! Shaped-reward Q-SD (a rival of Eq. 3).

use super::{Algorithm, PenaltyPlace, Rule};

/// Shaped-reward Q-SD: the distance penalty inside the target, as a reward,
/// `Q(s, a) ← Q(s, a) + α[r + γ max_a' Q(s', a') − s × dmetric − Q(s, a)]`. Eq. 3 with scale
/// `s` has the fixed point of this rule with `s/α`: shaped is gentler per update by a factor α.
#[derive(Debug, Clone, Copy)]
pub struct Shaped;

impl Rule for Shaped {
    const ALGORITHM: Algorithm = Algorithm::Shaped;
    const LABEL: &'static str = "Shaped reward: r − s·d inside the target";
    const SHORT: &'static str = "Shaped reward";
    const PENALTY_PLACE: PenaltyPlace = PenaltyPlace::Inside;

    /// `(r + γ max_a' Q(s', a')) − s × dmetric`, in that order (the rounding is part of the
    /// results).
    #[inline(always)]
    fn target(reward: f32, gamma: f32, bootstrap: f32, scaled_distance: f32) -> f32 {
        reward + gamma * bootstrap - scaled_distance
    }

    /// Nothing outside the bracket: `s × dmetric` is in the target.
    #[inline(always)]
    fn penalty(_: f32) -> f32 {
        0.0
    }
}
