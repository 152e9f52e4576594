//! Inside the learner: one run of an experiment trained move by move, every update with its
//! numbers (Eq. 1, Eq. 3 or a rival's), any state's row of the Q-table, the greedy tour, and the
//! table saved to and loaded from a file ([`qfile`]).
//!
//! [`Inspector`] steps run `r` with the run's own generator, seeded by `(seed, r)` as in batch
//! training, on the dense stepping loop [`Stepper`]: after every episode its table equals run
//! `r`'s inside [`crate::Experiment::train`] bit for bit, for every rule (tested), while the
//! batch hot loop stays as it is. Moves are undone exactly from a log of the last [`HISTORY`].

mod loose;
pub mod play;
pub mod qfile;
#[cfg(test)]
mod qfile_tests;
pub mod spread;
pub mod state;
pub mod strict;
#[cfg(test)]
mod tests;

use crate::config::Checked;
use crate::error::ConfigError;
use crate::run::experiment::Experiment;
use crate::run::learner::{Episode, Moved, Stepper, Undo, Update};
use serde::Serialize;
use std::collections::VecDeque;

pub use loose::Loose;
pub use play::{play, Played, PlayedMove};
pub use qfile::{LoadedAgent, QFile};
pub use spread::{spread, Level, Spread};
pub use state::{parse_state, state_text};

/// How many of the latest moves [`Inspector::back`] can take back (and [`Inspector::records`]
/// keeps).
pub const HISTORY: usize = 10_000;

/// One move as the inspector shows it: [`Moved`] in the lab's words (states as text, the
/// episode 1-based, the arm's cell or none). Serialised flat, [`Update`]'s fields in place of
/// `update` (by hand: serde's `flatten` would add 3 KB to the wasm).
#[derive(Debug, Clone, PartialEq)]
pub struct MoveRecord {
    /// The episode, 1-based (as in the CSV's `episode` column).
    pub episode: usize,
    /// The move within the episode, 1-based.
    pub step: u32,
    /// `S`, the state before the move ([`state`]'s text, G1 first).
    pub state: String,
    /// The arm's cell before the move; `null`: not moved yet this episode (the arm waits over
    /// the config's `start` cell, if it gives one).
    pub arm: Option<usize>,
    /// `a`, the cell chosen (0-based).
    pub action: usize,
    /// Chosen at random (the ε draw) rather than greedily.
    pub explored: bool,
    /// How many cells tied at the row's maximum when it was chosen (a greedy choice is one of
    /// them, picked uniformly at random).
    pub ties: u32,
    /// The update's numbers (serialised in place: `reward`, `distance`, … `q_after`).
    pub update: Update,
    /// `S′`.
    pub next_state: String,
    /// `S′ = S_T`: the table is clean, the episode ends.
    pub terminated: bool,
    /// The step limit ended the episode.
    pub truncated: bool,
}

impl Serialize for MoveRecord {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let u = &self.update;
        let mut s = serializer.serialize_struct("MoveRecord", 19)?;
        s.serialize_field("episode", &self.episode)?;
        s.serialize_field("step", &self.step)?;
        s.serialize_field("state", &self.state)?;
        s.serialize_field("arm", &self.arm)?;
        s.serialize_field("action", &self.action)?;
        s.serialize_field("explored", &self.explored)?;
        s.serialize_field("ties", &self.ties)?;
        s.serialize_field("reward", &u.reward)?;
        s.serialize_field("distance", &u.distance)?;
        s.serialize_field("scaled_distance", &u.scaled_distance)?;
        s.serialize_field("penalty", &u.penalty)?;
        s.serialize_field("q_before", &u.q_before)?;
        s.serialize_field("bootstrap", &u.bootstrap)?;
        s.serialize_field("target", &u.target)?;
        s.serialize_field("learning_step", &u.learning_step)?;
        s.serialize_field("q_after", &u.q_after)?;
        s.serialize_field("next_state", &self.next_state)?;
        s.serialize_field("terminated", &self.terminated)?;
        s.serialize_field("truncated", &self.truncated)?;
        s.end()
    }
}

/// Where an inspected run is.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Position {
    /// The run (0-based).
    pub run: u64,
    /// The episode the next move belongs to, 1-based (`episodes + 1` when the run is trained).
    pub episode: usize,
    /// Moves of that episode already taken.
    pub step: u32,
    /// Episodes per run.
    pub episodes: usize,
    /// Moves taken since the run began.
    pub moves: u64,
    /// How many of them [`Inspector::back`] can take back now.
    pub undoable: usize,
    /// Every episode is done.
    pub finished: bool,
    /// The state the next move starts from.
    pub state: String,
    /// The arm's cell there (`null`: not moved yet).
    pub arm: Option<usize>,
}

/// A greedy episode (ε = 0, no learning) of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GreedyTour {
    /// The cells in cleaning order (0-based).
    pub sequence: Vec<usize>,
    /// How many cells tied at the maximum at each choice.
    pub ties: Vec<u32>,
    /// The distance moved.
    pub distance: f64,
    /// Steps taken.
    pub steps: u32,
    /// It cleaned every free cell before the step limit.
    pub terminated: bool,
}

impl GreedyTour {
    pub(crate) fn new((ep, seq, ties): (Episode, Vec<u8>, Vec<u32>)) -> Self {
        GreedyTour {
            sequence: seq.into_iter().map(usize::from).collect(),
            ties,
            distance: ep.distance,
            steps: ep.steps,
            terminated: ep.terminated,
        }
    }
}

/// One run of an experiment, trained one move at a time.
#[derive(Debug, Clone)]
pub struct Inspector {
    exp: Experiment,
    run: u64,
    stepper: Stepper,
    history: VecDeque<(MoveRecord, Undo)>,
    moves: u64,
}

/// Refuses a run outside `0..runs`, naming the field `run`.
pub fn check_run(checked: &Checked, run: u64) -> Result<(), ConfigError> {
    let runs = checked.config().runs;
    if run >= u64::from(runs) {
        return Err(ConfigError::range(
            "run",
            format!("a run 0 to {} of the {runs} runs", runs - 1),
            run,
        ));
    }
    Ok(())
}

impl Inspector {
    /// Run `run` (0-based) of the experiment `checked`, before its first move.
    pub fn new(checked: Checked, run: u64) -> Result<Self, ConfigError> {
        check_run(&checked, run)?;
        let exp = Experiment::new(checked);
        let stepper = Stepper::new(exp.model(), exp.checked().layout().states(), run);
        Ok(Inspector {
            exp,
            run,
            stepper,
            history: VecDeque::new(),
            moves: 0,
        })
    }

    /// The experiment inspected.
    pub fn experiment(&self) -> &Experiment {
        &self.exp
    }

    /// The run inspected.
    pub fn run(&self) -> u64 {
        self.run
    }

    fn arm(&self, prev: usize) -> Option<usize> {
        (prev < self.exp.checked().layout().cells()).then_some(prev)
    }

    fn record(&self, m: &Moved) -> MoveRecord {
        let layout = self.exp.checked().layout();
        MoveRecord {
            episode: m.episode + 1,
            step: m.step,
            state: state_text(layout, m.state),
            arm: self.arm(m.prev),
            action: m.action,
            explored: m.choice.explored,
            ties: m.choice.ties,
            update: m.update,
            next_state: state_text(layout, m.next),
            terminated: m.terminated,
            truncated: m.truncated,
        }
    }

    /// Takes the next move and its update; `None` once the run is trained.
    pub fn step_move(&mut self) -> Option<MoveRecord> {
        let (moved, undo) = self.stepper.step(self.exp.model())?;
        let record = self.record(&moved);
        if self.history.len() == HISTORY {
            self.history.pop_front();
        }
        self.history.push_back((record.clone(), undo));
        self.moves += 1;
        Some(record)
    }

    /// Takes back the latest move (exactly: table, generator and episode as they were) and
    /// returns it; `None` when no move is left to take back (the run's start, or [`HISTORY`]
    /// moves back).
    pub fn back(&mut self) -> Option<MoveRecord> {
        let (record, undo) = self.history.pop_back()?;
        self.stepper.undo(self.exp.model(), undo);
        self.moves -= 1;
        Some(record)
    }

    /// Moves to the end of the current episode; returns it (`None` once the run is trained).
    pub fn step_episode(&mut self) -> Option<Episode> {
        let (episode, _) = self.stepper.position();
        while self.stepper.position().0 == episode {
            self.step_move()?;
        }
        self.stepper.last_episode()
    }

    /// Trains the rest of the run.
    pub fn finish(&mut self) {
        while self.step_episode().is_some() {}
    }

    /// The latest moves, oldest first (at most [`HISTORY`]).
    pub fn records(&self) -> impl Iterator<Item = &MoveRecord> {
        self.history.iter().map(|(r, _)| r)
    }

    /// Where the run is.
    pub fn position(&self) -> Position {
        let (episode, step) = self.stepper.position();
        let (state, prev) = self.stepper.here();
        Position {
            run: self.run,
            episode: episode + 1,
            step,
            episodes: self.exp.model().episodes(),
            moves: self.moves,
            undoable: self.history.len(),
            finished: episode == self.exp.model().episodes(),
            state: state_text(self.exp.checked().layout(), state),
            arm: self.arm(prev),
        }
    }

    /// The latest finished episode.
    pub fn last_episode(&self) -> Option<Episode> {
        self.stepper.last_episode()
    }

    /// `Q(S, ·)` for the state `state` ([`state`]'s text) with the arm over `arm` (`None`: not
    /// moved yet). Only `aware` tells arm positions apart; the other rules ignore `arm`.
    pub fn row(&self, state: &str, arm: Option<usize>) -> Result<Vec<f32>, ConfigError> {
        let layout = self.exp.checked().layout();
        let bits = parse_state(layout, state, "state")?;
        state::check_arm(layout, arm, "arm")?;
        let prev = arm.unwrap_or(layout.cells());
        let n = layout.cells();
        let row = self.stepper.row_index(bits, prev);
        Ok(self.stepper.q_table()[row * n..][..n].to_vec())
    }

    /// The greedy tour of the table as it is now (ties broken by a copy of the run's generator,
    /// so training is not disturbed; once the run is trained, this is the batch run's greedy
    /// evaluation, `greedy.sequence` for run 0).
    pub fn greedy_tour(&self) -> GreedyTour {
        GreedyTour::new(self.stepper.greedy_episode(self.exp.model()))
    }

    /// The dense Q-table, row-major by (state, arm position).
    pub fn q_table(&self) -> &[f32] {
        self.stepper.q_table()
    }

    /// The table as a Q-table file ([`qfile`]).
    pub fn q_file(&self) -> QFile {
        let (episode, _) = self.stepper.position();
        QFile::from_table(
            self.exp.checked(),
            self.run,
            episode,
            self.moves,
            self.stepper.q_table(),
            self.stepper.visited(),
            self.stepper.positions(),
        )
    }
}
