//! One run of any rule, one move at a time, with the numbers of every update: the loop of
//! [`super::rivals`] (Algorithm 1 by the book, on a dense table) cut at each move, for the
//! inspector ([`crate::inspect`]). Batch training never runs it, so the hot loop is untouched;
//! it draws from the run's generator exactly as both batch loops do, so after every episode its
//! table equals theirs bit for bit (tested in `crate::inspect`, for every rule).

use super::greedy::greedy_walk;
use super::rivals::{dense_row, positions};
use super::{Episode, Model};
use crate::learn::policy::{greedy_given, row_max};
use crate::learn::rng::RunRng;
use crate::learn::rules::{learn, with_rule, Rule};

/// How an action was chosen (Algorithm 1, line 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Choice {
    /// A random cell (the ε draw); otherwise a greedy one.
    pub explored: bool,
    /// How many actions tied at the row's maximum when it was chosen (a greedy choice picks
    /// one of them uniformly at random).
    pub ties: u32,
}

/// The numbers of one update, in the order of Eq. 3:
/// `Q(S,a) ← Q(S,a) + α[target − Q(S,a)] − penalty`, `target = r + γ · bootstrap` (Eq. 1; the
/// rival rules change the bootstrap or the target, see [`crate::learn::rules`]). The stepper's
/// [`Moved`] and the inspector's record share it, so each number has one name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Update {
    /// `r`, the reward of Eq. 2, as learned from.
    pub reward: f32,
    /// `dmetric`, the distance the arm moved (Algorithm 2).
    pub distance: f32,
    /// `s × dmetric`.
    pub scaled_distance: f32,
    /// What the rule subtracts outside the α bracket (Eq. 3: `s × dmetric`; 0 for `shaped`,
    /// whose target holds it, and for Eq. 1).
    pub penalty: f32,
    /// `Q(S,a)` before the update.
    pub q_before: f32,
    /// The value of `S′` the target bootstraps from: `max Q(S′,·)` (Eq. 1), or the rule's own;
    /// 0 when `S′` is terminal.
    pub bootstrap: f32,
    /// The target inside the bracket: `r + γ · bootstrap` (the `shaped` rule: minus `s × dmetric`).
    pub target: f32,
    /// `α[target − Q(S,a)]`, the learning step.
    pub learning_step: f32,
    /// `Q(S,a)` after the update: `Q(S,a) + learning_step − penalty` (Eq. 3).
    pub q_after: f32,
}

/// One move of a run and the [`Update`] it caused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moved {
    /// The episode, 0-based.
    pub episode: usize,
    /// The move within the episode, 1-based.
    pub step: u32,
    /// `S`: the clean bits of the free cells before the move.
    pub state: u32,
    /// The arm's position before the move: a cell, or the start index (not moved yet).
    pub prev: usize,
    /// `a`: the cell chosen.
    pub action: usize,
    /// How it was chosen.
    pub choice: Choice,
    /// `S′`.
    pub next: u32,
    /// The update's numbers.
    pub update: Update,
    /// `S′ = S_T`: every free cell is clean, the episode ends.
    pub terminated: bool,
    /// The step limit ended the episode first.
    pub truncated: bool,
}

/// Where a run is between two moves: everything but the table, so restoring it and one value
/// of the table undoes a move exactly.
#[derive(Debug, Clone)]
struct Cursor {
    rng: RunRng,
    /// The episode being learned from (`episodes` once the run is trained).
    episode: usize,
    state: u32,
    prev: usize,
    /// Moves of this episode so far (0: the episode has not started).
    steps: u32,
    reward: f64,
    distance: f64,
    /// This episode has tried an object cell.
    touched_object: bool,
    /// An on-policy rule's action for this move, chosen before the last update.
    pending: Option<(usize, Choice)>,
    /// The latest finished episode.
    last: Option<Episode>,
}

/// A [`Rule`] as plain functions: the stepping loop is not hot, so one copy of it serves every
/// rule (the wasm build stays small), computing exactly what the rule's own code computes.
#[derive(Clone, Copy)]
struct RuleFns {
    on_policy: bool,
    bootstrap: fn(&[f32], Option<usize>, f32) -> f32,
    target: fn(f32, f32, f32, f32) -> f32,
    penalty: fn(f32) -> f32,
}

impl RuleFns {
    fn of<R: Rule>() -> Self {
        RuleFns {
            on_policy: R::ON_POLICY,
            bootstrap: R::bootstrap,
            target: R::target,
            penalty: R::penalty,
        }
    }
}

/// What undoes one move: the cursor before it and the value it overwrote.
#[derive(Debug, Clone)]
pub struct Undo {
    cursor: Cursor,
    cell: usize,
    old: f32,
    first_visit: bool,
}

/// One run of any rule on a dense table, stepped one move at a time.
#[derive(Debug, Clone)]
pub struct Stepper {
    q: Vec<f32>,
    /// Which rows a move has left from (the rows a Q-table file lists).
    visited: Vec<bool>,
    positions: usize,
    cursor: Cursor,
}

impl Stepper {
    /// Run `run` of the experiment described by `m`, over `states` states, before its first move.
    pub fn new(m: &Model, states: usize, run: u64) -> Self {
        let positions = positions(m);
        let rows = states * positions;
        Stepper {
            q: vec![0.0; rows * m.actions()],
            visited: vec![false; rows],
            positions,
            cursor: Cursor {
                rng: RunRng::for_run(m.seed, run),
                episode: 0,
                state: 0,
                prev: m.first_start(),
                steps: 0,
                reward: 0.0,
                distance: 0.0,
                touched_object: false,
                pending: None,
                last: None,
            },
        }
    }

    /// The row index of `state` with the arm over `prev` (a cell, or the start index).
    pub fn row_index(&self, state: u32, prev: usize) -> usize {
        dense_row(state, prev, self.positions)
    }

    /// Arm positions a row distinguishes: `cells + 1` for a positioned rule, else 1.
    pub fn positions(&self) -> usize {
        self.positions
    }

    /// The dense table, row-major by (state, arm position).
    pub fn q_table(&self) -> &[f32] {
        &self.q
    }

    /// For every row, whether a move has left from it.
    pub fn visited(&self) -> &[bool] {
        &self.visited
    }

    /// `(episode, moves into it)`: the episode the next move belongs to (`episodes` when the
    /// run is trained) and how many of its moves are done.
    pub fn position(&self) -> (usize, u32) {
        (self.cursor.episode, self.cursor.steps)
    }

    /// The state and arm position the next move starts from.
    pub fn here(&self) -> (u32, usize) {
        (self.cursor.state, self.cursor.prev)
    }

    /// The latest finished episode.
    pub fn last_episode(&self) -> Option<Episode> {
        self.cursor.last
    }

    /// The next move and its update, with what undoes it; `None` once every episode is done.
    pub fn step(&mut self, m: &Model) -> Option<(Moved, Undo)> {
        let rule = with_rule!(m.algorithm, R => RuleFns::of::<R>());
        (self.cursor.episode < m.episodes()).then(|| self.step_with(m, rule))
    }

    /// ε-greedy over `row` (Algorithm 1, line 4), drawing exactly as the batch loops draw.
    fn choose(&mut self, m: &Model, row: usize) -> (usize, Choice) {
        let n = m.actions();
        let values = &self.q[row * n..][..n];
        let best = row_max(values);
        let rng = &mut self.cursor.rng;
        let explored = m.explore[self.cursor.episode].happens(rng);
        let action = if explored {
            rng.below(n as u32) as usize
        } else {
            greedy_given(values, best, rng)
        };
        let ties = best.ties;
        (action, Choice { explored, ties })
    }

    /// [`Self::step`] under `rule`: one pass of the loop of [`super::RivalLearner`].
    fn step_with(&mut self, m: &Model, rule: RuleFns) -> (Moved, Undo) {
        let before = self.cursor.clone();
        let n = m.actions();
        let e = self.cursor.episode;
        let (state, prev) = (self.cursor.state, self.cursor.prev);
        let row = self.row_index(state, prev);
        let (action, choice) = match self.cursor.pending.take() {
            Some(pending) => pending,
            None => self.choose(m, row),
        };
        let (next, code) = m.dynamics.transition_code(state, action);
        let mv = m.moves[prev * n + action];
        let terminated = next == m.dynamics.all_clean();
        let next_row = self.row_index(next, action);
        // An on-policy rule picks its next action before the update, as the batch loop does
        // (also on the episode's last move, whose choice is then dropped).
        let next_action = (rule.on_policy && !terminated).then(|| self.choose(m, next_row));
        let bootstrap = if terminated {
            0.0
        } else {
            let values = &self.q[next_row * n..][..n];
            (rule.bootstrap)(values, next_action.map(|(a, _)| a), m.epsilons[e])
        };
        let reward = m.rewards_f32[code];
        let target = (rule.target)(reward, m.gamma, bootstrap, mv.scaled_distance);
        let penalty = (rule.penalty)(mv.scaled_distance);
        let cell = row * n + action;
        let old = self.q[cell];
        let new = learn(old, target, m.alpha, penalty);
        self.q[cell] = new;
        let first_visit = !std::mem::replace(&mut self.visited[row], true);
        let c = &mut self.cursor;
        c.steps += 1;
        c.reward += m.rewards[code];
        c.distance += mv.distance;
        c.touched_object |= code & 1 != 0;
        let step = c.steps;
        let truncated = !terminated && c.steps >= m.max_steps;
        if terminated || truncated {
            c.last = Some(Episode {
                terminated,
                steps: c.steps,
                reward: c.reward,
                distance: c.distance,
                touched_object: c.touched_object,
            });
            c.episode += 1;
            c.state = 0;
            c.prev = m.next_start(action);
            (c.steps, c.reward, c.distance) = (0, 0.0, 0.0);
            c.touched_object = false;
        } else {
            c.state = next;
            c.prev = action;
            c.pending = next_action;
        }
        let moved = Moved {
            episode: e,
            step,
            state,
            prev,
            action,
            choice,
            next,
            update: Update {
                reward,
                distance: mv.distance as f32,
                scaled_distance: mv.scaled_distance,
                penalty,
                q_before: old,
                bootstrap,
                target,
                learning_step: m.alpha * (target - old),
                q_after: new,
            },
            terminated,
            truncated,
        };
        let undo = Undo {
            cursor: before,
            cell,
            old,
            first_visit,
        };
        (moved, undo)
    }

    /// Takes back the move `undo` came from (the latest one not yet undone).
    pub fn undo(&mut self, m: &Model, undo: Undo) {
        self.q[undo.cell] = undo.old;
        if undo.first_visit {
            self.visited[undo.cell / m.actions()] = false;
        }
        self.cursor = undo.cursor;
    }

    /// Follows the table greedily (ε = 0, no learning) for one episode, breaking ties with a copy
    /// of the run's generator, so training is not disturbed: at the end of the run this is the
    /// batch run's greedy evaluation. Returns the episode, its cells and each choice's ties.
    pub fn greedy_episode(&self, m: &Model) -> (Episode, Vec<u8>, Vec<u32>) {
        let mut rng = self.cursor.rng.clone();
        greedy_table(m, &self.q, self.positions, &mut rng)
    }
}

/// The greedy walk (ε = 0) over a dense table with `positions` arm positions per state, ties
/// broken by `rng`: the episode, its cells and how many actions tied at each choice.
pub fn greedy_table(
    m: &Model,
    q: &[f32],
    positions: usize,
    rng: &mut RunRng,
) -> (Episode, Vec<u8>, Vec<u32>) {
    let n = m.actions();
    let mut ties = Vec::new();
    let (ep, seq) = greedy_walk(m, |state, prev| {
        let values = &q[dense_row(state, prev, positions) * n..][..n];
        let best = row_max(values);
        ties.push(best.ties);
        greedy_given(values, best, rng)
    });
    (ep, seq, ties)
}
