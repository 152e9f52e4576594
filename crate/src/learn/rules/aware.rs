//! Position-aware Q-SD (a rival of Eq. 3).

use super::{Algorithm, Rule};

/// Position-aware Q-SD: Eq. 3 on states that also hold the arm's cell (or "not moved yet"), so
/// that the distance penalty of a move depends only on the state and the action (it is Markov).
/// The update is Q-SD's; only the table's rows differ.
#[derive(Debug, Clone, Copy)]
pub struct Aware;

impl Rule for Aware {
    const ALGORITHM: Algorithm = Algorithm::Aware;
    const LABEL: &'static str = "Position-aware Q-SD (the arm's cell in the state)";
    const SHORT: &'static str = "Position-aware Q-SD";
    const POSITIONED: bool = true;
    // Q-SD's update (every default of [`Rule`]); only the table's rows differ.
}
