//! The greedy evaluation: one episode following a learned policy (ε = 0, no learning), shared
//! by both loops so that they measure it the same way.

use super::{Episode, Model};

/// One greedy episode (ε = 0, no learning), whatever the table: `choose(state, prev)` picks each
/// action (`prev` is the arm's cell, or the start index before the first move).
pub(crate) fn greedy_walk(
    m: &Model,
    mut choose: impl FnMut(u32, usize) -> usize,
) -> (Episode, Vec<u8>) {
    let n = m.actions();
    let goal = m.dynamics.all_clean();
    let mut state = 0u32;
    let mut prev = m.distances.start_index();
    let mut out = Episode::default();
    let mut sequence = Vec::with_capacity(m.max_steps.min(64) as usize);
    while out.steps < m.max_steps {
        let action = choose(state, prev);
        let (next, code) = m.dynamics.transition_code(state, action);
        out.steps += 1;
        out.reward += m.rewards[code];
        out.distance += m.moves[prev * n + action].distance;
        sequence.push(action as u8);
        if next == goal {
            out.terminated = true;
            break;
        }
        state = next;
        prev = action;
    }
    (out, sequence)
}
