//! "Be the arm": an episode a person plays, one chosen cell at a time, scored exactly as the
//! learner's episodes are: Eq. 2's rewards, the step limit, and Algorithm 2's `dmetric` (the
//! distance from the previous cell, the first move free unless the arm starts over a cell), so
//! a student's tour can be set beside the shortest one and the learned greedy policy's.

use crate::error::ConfigError;
use crate::inspect::state_text;
use crate::run::experiment::Experiment;
use crate::task::distance::DistanceTable;
use crate::task::env::{CleaningEnv, Outcome, Rewards};
use serde::Serialize;

/// One move of a played episode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlayedMove {
    /// The cell cleaned (0-based: G1 is 0).
    pub cell: usize,
    /// What the move did: `cleaned`, `object` (a "failed state") or `repeat` (already clean).
    pub outcome: &'static str,
    /// Its reward (Eq. 2).
    pub reward: f64,
    /// Its `dmetric`: the distance from the previous cell (Algorithm 2), in the model's unit.
    pub distance: f64,
    /// `s × dmetric`: what Q-SD subtracts from this move's update (Eq. 3).
    pub scaled_distance: f64,
    /// The state after the move, as the inspector writes it (`1` clean, `0` not, `-` object).
    pub state: String,
}

/// A played episode, scored.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Played {
    /// The moves, in order.
    pub moves: Vec<PlayedMove>,
    /// The sum of the moves' rewards.
    pub reward: f64,
    /// The tour's length: the sum of the moves' distances.
    pub distance: f64,
    /// Every free cell is clean (the MDP ended).
    pub terminated: bool,
    /// The step limit ended the episode first.
    pub truncated: bool,
    /// The shortest tour that cleans the table (Held–Karp, the same as `qsd optimum`).
    pub optimal_tour_length: f64,
    /// The moves that clean the table, one per free cell: the fewest there can be.
    pub optimal_steps: usize,
    /// The table is clean in the fewest moves along a tour as short as the shortest.
    pub shortest: bool,
}

fn outcome_name(outcome: Outcome) -> &'static str {
    match outcome {
        Outcome::Cleaned => "cleaned",
        Outcome::Object => "object",
        Outcome::Repeat => "repeat",
    }
}

/// Plays `cells` in order on `experiment`'s table. A cell that is not one of the table's, or a
/// move after the episode has ended, is refused with a `moves` error naming it.
pub fn play(experiment: &Experiment, cells: &[usize]) -> Result<Played, ConfigError> {
    let checked = experiment.checked();
    let c = checked.config();
    let layout = checked.layout();
    let rewards = Rewards {
        by_outcome: [c.reward_clean, c.reward_object, c.reward_repeat],
    };
    let mut env = CleaningEnv::new(layout, rewards, c.max_steps);
    env.reset();
    // The learner's own costs (Algorithm 2's dmetric), so a played move costs what it would in training.
    let table = DistanceTable::new(layout, c.distance, c.start.cell());
    let optimum = experiment.optimum();
    let mut played = Played {
        moves: Vec::with_capacity(cells.len()),
        reward: 0.0,
        distance: 0.0,
        terminated: false,
        truncated: false,
        optimal_tour_length: optimum.optimal_tour_length,
        optimal_steps: optimum.optimal_steps,
        shortest: false,
    };
    let mut from = table.start_index();
    for (i, &g) in cells.iter().enumerate() {
        if g >= layout.cells() {
            return Err(ConfigError::invalid(
                "moves",
                format!(
                    "move {}: G{} is not a cell of this table (G1 to G{})",
                    i + 1,
                    g + 1,
                    layout.cells()
                ),
            ));
        }
        if played.terminated || played.truncated {
            return Err(ConfigError::invalid(
                "moves",
                format!("move {}: the episode ended after move {i}", i + 1),
            ));
        }
        let step = env.step(g);
        let distance = f64::from(table.row(from)[g]);
        played.reward += step.reward;
        played.distance += distance;
        played.terminated = step.terminated;
        played.truncated = step.truncated;
        played.moves.push(PlayedMove {
            cell: g,
            outcome: outcome_name(step.outcome),
            reward: step.reward,
            distance,
            scaled_distance: c.scale * distance,
            state: state_text(layout, step.obs),
        });
        from = g;
    }
    // The f32 costs the learner uses sum to the f64 optimum within rounding.
    let tolerance = 1e-5 * optimum.optimal_tour_length.max(1.0);
    played.shortest = played.terminated
        && played.moves.len() == optimum.optimal_steps
        && played.distance <= optimum.optimal_tour_length + tolerance;
    Ok(played)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    fn experiment(name: &str) -> Experiment {
        let config = Preset::parse(name).expect("a preset").config();
        Experiment::new(config.check().expect("a valid preset"))
    }

    #[test]
    fn the_ring_around_the_object_is_the_shortest_tour() {
        let exp = experiment("paper-3x3");
        let p = play(&exp, &[0, 1, 2, 5, 8, 7, 6, 3]).unwrap();
        assert!(p.terminated && !p.truncated);
        assert_eq!(p.distance, 7.0);
        assert_eq!(p.reward, 8.0);
        assert!(p.shortest);
        assert_eq!(
            p.moves[0].distance, 0.0,
            "the first move is free (start none)"
        );
        assert_eq!(p.moves.last().unwrap().state, "1111-1111");
    }

    #[test]
    fn a_detour_an_object_and_a_repeat_are_scored_as_the_learner_is() {
        let exp = experiment("paper-3x3");
        let s = exp.checked().config().scale;
        // G1, G5 (the object: −1, state unchanged), G3 (a 2-cell move), G1 again (a repeat).
        let p = play(&exp, &[0, 4, 2, 0]).unwrap();
        let outcomes: Vec<_> = p.moves.iter().map(|m| m.outcome).collect();
        assert_eq!(outcomes, ["cleaned", "object", "cleaned", "repeat"]);
        assert!((p.reward - (1.0 - 1.0 + 1.0 - 0.01)).abs() < 1e-12);
        let d = [0.0, 2f32.sqrt() as f64, 2f32.sqrt() as f64, 2.0];
        for (m, want) in p.moves.iter().zip(d) {
            assert!((m.distance - want).abs() < 1e-6, "{m:?}");
            assert_eq!(m.scaled_distance, s * m.distance);
        }
        assert!(!p.terminated && !p.shortest);
    }

    #[test]
    fn the_step_limit_ends_the_episode_and_later_moves_are_refused() {
        let exp = experiment("paper-3x3"); // at most 10 steps
        let p = play(&exp, &[0; 10]).unwrap();
        assert!(p.truncated && !p.terminated);
        let e = play(&exp, &[0; 11]).unwrap_err();
        assert!(e.to_string().contains("move 11"), "{e}");
        let e = play(&exp, &[9]).unwrap_err();
        assert!(e.to_string().contains("G10 is not a cell"), "{e}");
    }
}
