//! Learning spreads: run `r` of an experiment as it was after episode `k`, for the page's
//! scrubber over episodes. The run is trained again from its start by the inspector's own
//! stepping loop ([`super::Inspector`], seeded by `(seed, r)` as in batch training), so after
//! `k` episodes its table is run `r`'s inside [`crate::Experiment::train`] after `k` episodes,
//! bit for bit (tested). On the way it counts how often each state was left by a move: every
//! such move updates one value of that state's row (Eq. 3), so a state never visited still has
//! the row of zeros it started with.

use super::{state_text, GreedyTour, Inspector};
use crate::config::Checked;
use crate::error::ConfigError;
use serde::Serialize;

/// The states with one number of clean cells, for the heat map.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Level {
    /// How many free cells are clean in these states (0: the start state, `free`: `S_T`).
    pub clean: u32,
    /// How many states have that many clean cells (`free` choose `clean`).
    pub states: u32,
    /// How many of them a move has left from so far.
    pub seen: u32,
    /// Moves that left from one of them.
    pub moves: u64,
    /// Each state's visits (moves that left from it), most visited first.
    pub visits: Vec<u32>,
}

/// Run `r` as it was after episode `k`: `Q(start state, ·)`, the greedy tour, and how often
/// each state was visited.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spread {
    /// The run (0-based).
    pub run: u64,
    /// `k`: the episodes trained (0: the untrained table).
    pub episode: usize,
    /// Episodes per run.
    pub episodes: usize,
    /// Moves taken in those `k` episodes (the visits' sum).
    pub moves: u64,
    /// The start state (every free cell not clean yet), as [`super::state`] writes it.
    pub start: String,
    /// The arm's cell as episode `k + 1` starts (`null`: not moved yet); only `aware` tells
    /// arm positions apart.
    pub arm: Option<usize>,
    /// `Q(start state, ·)` after episode `k`, one value per cell.
    pub row: Vec<f32>,
    /// The greedy tour of the table after episode `k` (as [`Inspector::greedy_tour`]).
    pub greedy: GreedyTour,
    /// `2^free`: every state of the table.
    pub states: u32,
    /// States a move has left from at least once.
    pub seen: u32,
    /// The states by their number of clean cells, 0 to `free`.
    pub levels: Vec<Level>,
}

/// Refuses an episode beyond the run's, naming the field `episode`.
fn check_episode(checked: &Checked, k: usize) -> Result<(), ConfigError> {
    let episodes = checked.config().episodes as usize;
    if k > episodes {
        return Err(ConfigError::range(
            "episode",
            format!("an episode 0 to {episodes} of the run"),
            k,
        ));
    }
    Ok(())
}

/// Visits per state (summed over arm positions), grouped by the states' clean cells.
fn levels(visits: &[u32], free: u32) -> Vec<Level> {
    let mut levels: Vec<Level> = (0..=free)
        .map(|clean| Level {
            clean,
            states: 0,
            seen: 0,
            moves: 0,
            visits: Vec::new(),
        })
        .collect();
    for (bits, &v) in visits.iter().enumerate() {
        let level = &mut levels[bits.count_ones() as usize];
        level.states += 1;
        level.seen += u32::from(v > 0);
        level.moves += u64::from(v);
        level.visits.push(v);
    }
    for level in &mut levels {
        level.visits.sort_unstable_by(|a, b| b.cmp(a));
    }
    levels
}

/// Run `run` (0-based) of `checked` trained again from its start to the end of episode `k`
/// (0 to `episodes`): what it had learned then and where it had been.
pub fn spread(checked: Checked, run: u64, k: usize) -> Result<Spread, ConfigError> {
    check_episode(&checked, k)?;
    let mut insp = Inspector::new(checked, run)?;
    let layout = insp.exp.checked().layout().clone();
    let mut visits = vec![0u32; layout.states()];
    let mut moves = 0u64;
    // The stepping loop itself, without the inspector's log of records: only S is counted.
    while insp.stepper.position().0 < k {
        let Some((moved, _)) = insp.stepper.step(insp.exp.model()) else {
            break;
        };
        visits[moved.state as usize] += 1;
        moves += 1;
    }
    insp.moves = moves;
    let position = insp.position();
    let row = insp.row(&position.state, position.arm)?;
    let seen = visits.iter().filter(|&&v| v > 0).count() as u32;
    Ok(Spread {
        run,
        episode: k,
        episodes: insp.exp.model().episodes(),
        moves,
        start: state_text(&layout, 0),
        arm: position.arm,
        row,
        greedy: insp.greedy_tour(),
        states: layout.states() as u32,
        seen,
        levels: levels(&visits, layout.free().len() as u32),
    })
}

#[cfg(test)]
mod tests {
    use super::super::tests::{bits, config};
    use super::*;
    use crate::learn::rules::Algorithm;
    use crate::run::experiment::Experiment;

    /// Run `run`'s whole table, greedy tour and moves after `k` episodes of normal training.
    fn batch_after(checked: &Checked, run: u64, k: usize) -> (Vec<u32>, Vec<usize>, u64) {
        let exp = Experiment::new(checked.clone());
        let m = exp.model();
        let mut batch = exp.learner(run);
        let steps = (0..k)
            .map(|_| u64::from(batch.episode(m, None).steps))
            .sum();
        let table = bits(&batch.q_table());
        let (_, seq) = batch.greedy_episode(m);
        (table, seq.into_iter().map(usize::from).collect(), steps)
    }

    #[test]
    fn the_scrubbers_row_is_the_batch_runs_after_k_episodes_bit_for_bit() {
        for algorithm in [Algorithm::Qsd, Algorithm::Q, Algorithm::Aware] {
            let checked = config(|c| c.algorithm = algorithm);
            let episodes = checked.config().episodes as usize;
            for (run, k) in [(0, 0), (1, 1), (2, 7), (3, episodes)] {
                let got = spread(checked.clone(), run, k).unwrap();
                let (table, seq, steps) = batch_after(&checked, run, k);
                // The same row of the batch table: the inspector's table equals it whole.
                let mut insp = Inspector::new(checked.clone(), run).unwrap();
                for _ in 0..k {
                    insp.step_episode();
                }
                assert_eq!(bits(insp.q_table()), table, "{algorithm:?} run {run} k {k}");
                let p = insp.position();
                let want = insp.row(&p.state, p.arm).unwrap();
                assert_eq!(bits(&got.row), bits(&want), "{algorithm:?} run {run} k {k}");
                assert_eq!(got.moves, steps, "{algorithm:?} run {run} k {k}");
                assert_eq!(got.greedy.sequence, seq, "{algorithm:?} run {run} k {k}");
                if algorithm != Algorithm::Aware {
                    // One row per state: the start state's is the table's first.
                    assert_eq!(
                        bits(&got.row),
                        table[..got.row.len()],
                        "{algorithm:?} k {k}"
                    );
                }
                if k == 0 {
                    assert!(got.row.iter().all(|&v| v == 0.0) && got.seen == 0);
                } else {
                    assert!(got.row.iter().any(|&v| v != 0.0), "{algorithm:?} k {k}");
                }
            }
        }
    }

    #[test]
    fn visits_sum_to_the_moves_taken_and_levels_hold_every_state() {
        let checked = config(|_| {});
        let s = spread(checked, 0, 12).unwrap();
        let sum: u64 = s
            .levels
            .iter()
            .flat_map(|l| &l.visits)
            .map(|&v| u64::from(v))
            .sum();
        assert_eq!(sum, s.moves);
        assert_eq!(s.levels.iter().map(|l| l.moves).sum::<u64>(), s.moves);
        assert!(
            s.moves >= 12 * 8,
            "each episode cleans 8 cells or runs to its limit"
        );
        // 3×3 with one object: 8 free cells, 256 states, 8 choose c in level c.
        assert_eq!(s.states, 256);
        let sizes: Vec<u32> = s.levels.iter().map(|l| l.states).collect();
        assert_eq!(sizes, [1, 8, 28, 56, 70, 56, 28, 8, 1]);
        assert_eq!(s.seen, s.levels.iter().map(|l| l.seen).sum::<u32>());
        // Every episode starts in the start state; S_T is never left.
        assert_eq!(s.levels[0].seen, 1);
        assert_eq!(s.levels[8].moves, 0);
        assert!(s
            .levels
            .iter()
            .all(|l| l.visits.windows(2).all(|w| w[0] >= w[1])));
        assert!(s.seen > 1 && s.seen < 256, "{} seen", s.seen);
    }

    #[test]
    fn an_episode_beyond_the_run_is_refused_by_name() {
        let checked = config(|_| {});
        let e = spread(checked.clone(), 0, 41).unwrap_err();
        assert_eq!(e.field(), "episode");
        assert!(e.to_string().contains("0 to 40"), "{e}");
        assert_eq!(spread(checked, 5, 0).unwrap_err().field(), "run");
    }
}
