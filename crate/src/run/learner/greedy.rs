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
        out.touched_object |= code & 1 != 0;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    fn model() -> Model {
        Model::new(&Preset::Paper3x3.config().check().unwrap())
    }

    #[test]
    fn the_walk_stops_at_the_step_limit() {
        // Cell 4 holds the object: choosing it forever never cleans the table.
        let m = model();
        let (e, seq) = greedy_walk(&m, |_, _| 4);
        assert!(!e.terminated);
        assert_eq!((e.steps, seq.len()), (m.max_steps, m.max_steps as usize));
        assert_eq!(e.reward, f64::from(m.max_steps) * m.rewards[1]);
    }

    #[test]
    fn the_walk_stops_at_the_terminal_state_and_sums_the_distance() {
        let m = model();
        let mut order = [0usize, 1, 2, 5, 8, 7, 6, 3].into_iter();
        let mut prevs = Vec::new();
        let (e, seq) = greedy_walk(&m, |_, prev| {
            prevs.push(prev);
            order.next().unwrap()
        });
        assert!(e.terminated);
        assert_eq!(seq, [0, 1, 2, 5, 8, 7, 6, 3]);
        assert_eq!(prevs[0], m.distances.start_index());
        assert_eq!(&prevs[1..], &[0, 1, 2, 5, 8, 7, 6]);
        // The first move is free (the arm starts over its first cell), then seven unit steps.
        assert_eq!(e.distance, 7.0);
        assert!(e.clean() && !e.touched_object);
    }

    #[test]
    fn an_object_tried_on_the_way_ends_terminated_but_not_clean() {
        // By hand: G1, then the object G5 (−1, the state stays), then every other free cell.
        let m = model();
        let mut order = [0usize, 4, 1, 2, 5, 8, 7, 6, 3].into_iter();
        let (e, _) = greedy_walk(&m, |_, _| order.next().unwrap());
        assert!(e.terminated && e.touched_object && !e.clean());
        assert_eq!(e.steps, 9);
        assert_eq!(e.reward, 8.0 - 1.0);
        use crate::task::success::Success;
        assert!(e.succeeded(Success::Terminated) && !e.succeeded(Success::Clean));
    }
}
