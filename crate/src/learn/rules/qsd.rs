//! Q-SD (Eq. 3), the paper's rule.

use super::{Algorithm, Fast, Rule};

/// Q-SD, Eq. 3 exactly as printed:
/// `Q(s, a) ← Q(s, a) + α[r + γ max_a' Q(s', a') − Q(s, a)] − s × dmetric`. The penalty
/// stands *outside* the α bracket; with `s = 0` it is bit-identical to Q-learning (Eq. 1).
#[derive(Debug, Clone, Copy)]
pub struct Qsd;

impl Rule for Qsd {
    const ALGORITHM: Algorithm = Algorithm::Qsd;
    const LABEL: &'static str = "Q-SD (Eq. 3)";
    const SHORT: &'static str = "Q-SD";
    // Eq. 3 is the default of every part: `max_a' Q(s', ·)`, `r + γ · that`, and `s × dmetric`
    // outside the bracket.
}

impl Fast for Qsd {}
