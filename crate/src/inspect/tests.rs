//! The inspector against batch training, by hand and against itself.

use super::*;
use crate::config::presets::Preset;
use crate::config::Config;
use crate::learn::rules::Algorithm;

pub(super) fn config(edit: impl FnOnce(&mut Config)) -> Checked {
    let mut c = Preset::Paper3x3.config();
    c.scale = 0.1;
    c.runs = 5;
    c.episodes = 40;
    edit(&mut c);
    c.check().unwrap()
}

pub(super) fn bits(q: &[f32]) -> Vec<u32> {
    q.iter().map(|v| v.to_bits()).collect()
}

/// Steps run `run` episode by episode beside the batch learner of the same run and checks the
/// episodes, the cells chosen and the whole table after every episode, then the greedy walks.
fn same_as_batch(checked: &Checked, run: u64) {
    let exp = Experiment::new(checked.clone());
    let m = exp.model();
    let mut batch = exp.learner(run);
    let mut insp = Inspector::new(checked.clone(), run).unwrap();
    let mut trace = Vec::new();
    let what = format!("{:?} run {run}", checked.config().algorithm);
    for e in 0..m.episodes() {
        let want = batch.episode(m, Some(&mut trace));
        let before = insp.position().moves as usize;
        assert_eq!(insp.step_episode(), Some(want), "{what} episode {e}");
        let cells: Vec<u8> = insp
            .records()
            .skip(before)
            .map(|r| r.action as u8)
            .collect();
        assert_eq!(cells, trace, "{what} episode {e}");
        assert_eq!(
            bits(insp.q_table()),
            bits(&batch.q_table()),
            "{what} episode {e}"
        );
    }
    assert!(insp.position().finished && insp.step_move().is_none());
    let tour = insp.greedy_tour();
    let (ep, seq) = batch.greedy_episode(m);
    let seq: Vec<usize> = seq.into_iter().map(usize::from).collect();
    assert_eq!(
        (tour.sequence, tour.distance, tour.steps),
        (seq, ep.distance, ep.steps)
    );
}

#[test]
fn every_rule_steps_as_batch_training_bit_for_bit() {
    for algorithm in Algorithm::ALL {
        for run in 0..3 {
            same_as_batch(&config(|c| c.algorithm = algorithm), run);
        }
        // The arm starting over a cell, a decaying ε and a large s (many falling maxima).
        let varied = config(|c| {
            c.algorithm = algorithm;
            c.start = crate::task::start::Start::Cell(2);
            c.epsilon = 0.6;
            c.epsilon_decay = 0.93;
            c.scale = 0.3;
        });
        same_as_batch(&varied, 4);
        // The arm staying where the last episode ended.
        let stay = config(|c| {
            c.algorithm = algorithm;
            c.start = crate::task::start::Start::Stay;
            c.scale = 0.2;
        });
        same_as_batch(&stay, 3);
    }
    let four = |c: &mut Config| {
        let p = Preset::Paper4x4.config();
        (c.grid, c.objects, c.epsilon, c.max_steps) = (p.grid, p.objects, p.epsilon, p.max_steps);
    };
    same_as_batch(&config(four), 1);
    same_as_batch(
        &config(|c| {
            four(c);
            c.algorithm = Algorithm::Aware;
        }),
        2,
    );
}

#[test]
fn run_zero_ends_on_the_reports_greedy_sequence() {
    let checked = config(|_| {});
    let report = Experiment::new(checked.clone()).train();
    let mut insp = Inspector::new(checked, 0).unwrap();
    insp.finish();
    let tour = insp.greedy_tour();
    assert_eq!(tour.sequence, report.greedy.sequence);
    assert_eq!(tour.distance, report.greedy.sequence_distance);
}

#[test]
fn the_first_updates_of_a_seeded_run_by_hand() {
    // Q-SD, α = 0.3, γ = 0.9, s = 0.1, the arm starting over G1 (so the first move costs its
    // distance), seed 1, run 0. Eq. 3 on a zero table: Q ← 0 + 0.3 [r + 0.9 · 0 − 0] − 0.1 d.
    let checked = config(|c| c.start = crate::task::start::Start::Cell(0));
    let mut insp = Inspector::new(checked, 0).unwrap();
    let first = insp.step_move().unwrap();
    assert_eq!(
        (first.episode, first.step, first.state.as_str()),
        (1, 1, "0000-0000")
    );
    // Not moved yet (the arm waits over the start cell, G1).
    assert_eq!(first.arm, None);
    // Seed 1's run 0 explores first (its ε draw falls under 0.14) and picks G2; the zero row
    // ties all 9 cells.
    assert_eq!((first.explored, first.ties, first.action), (true, 9, 1));
    let a = first.action;
    let d = ((a / 3) as f32).hypot((a % 3) as f32);
    let r = if a == 4 { -1.0 } else { 1.0 };
    assert_eq!(first.update.distance, d);
    assert_eq!(first.update.reward, r);
    assert_eq!(first.update.scaled_distance, 0.1 * d);
    assert_eq!(first.update.penalty, 0.1 * d);
    assert_eq!((first.update.q_before, first.update.bootstrap), (0.0, 0.0));
    assert_eq!(first.update.target, r);
    assert_eq!(first.update.learning_step, 0.3 * r);
    assert_eq!(first.update.q_after, 0.3 * r - 0.1 * d);
    assert!(!first.terminated && !first.truncated);
    let mut row = vec![0.0; 9];
    row[a] = 0.3 * r - 0.1 * d;
    assert_eq!(insp.row("0000-0000", None).unwrap(), row);
    // The second move starts where the first ended, from G(a+1).
    let second = insp.step_move().unwrap();
    assert_eq!(second.state, first.next_state);
    assert_eq!(second.arm, Some(a));
    let q = second.update.q_before;
    let want = q + 0.3 * (second.update.reward + 0.9 * second.update.bootstrap - q)
        - second.update.scaled_distance;
    assert_eq!(second.update.q_after, want);
    // G2 is one cell from G1: Q = 0.3 × 1 − 0.1 × 1 = 0.2 (0.20000002 in f32 arithmetic).
    assert_eq!(
        (first.update.distance, first.update.q_after),
        (1.0, 0.200_000_02)
    );
    assert_eq!(first.next_state, "0100-0000");
    // Serialised flat, in the order the page's update panel reads it.
    let json = serde_json::to_string(&first).unwrap();
    let keys: Vec<&str> = json
        .split(&['{', ','][..])
        .filter_map(|part| part.split('"').nth(1))
        .collect();
    assert_eq!(
        keys,
        [
            "episode",
            "step",
            "state",
            "arm",
            "action",
            "explored",
            "ties",
            "reward",
            "distance",
            "scaled_distance",
            "penalty",
            "q_before",
            "bootstrap",
            "target",
            "learning_step",
            "q_after",
            "next_state",
            "terminated",
            "truncated"
        ],
        "{json}"
    );
    // Then greedily, among the nine ties of a zero row, G1: one cell back, the same update.
    assert_eq!((second.explored, second.ties, second.action), (false, 9, 0));
    assert_eq!(
        (second.update.distance, second.update.q_after),
        (1.0, 0.200_000_02)
    );
    assert_eq!(second.next_state, "1100-0000");
}

#[test]
fn back_and_forth_is_exact() {
    let checked = config(|c| c.episodes = 300);
    let mut insp = Inspector::new(checked, 3).unwrap();
    for _ in 0..1500 {
        insp.step_move().unwrap();
    }
    let (table, position) = (bits(insp.q_table()), insp.position());
    let later: Vec<MoveRecord> = insp.records().skip(300).cloned().collect();
    for want in later.iter().rev() {
        assert_eq!(insp.back().as_ref(), Some(want));
    }
    assert_eq!(insp.position().moves, 300);
    for want in &later {
        assert_eq!(insp.step_move().as_ref(), Some(want));
    }
    assert_eq!((bits(insp.q_table()), insp.position()), (table, position));
    // All the way back: the fresh run.
    while insp.back().is_some() {}
    assert_eq!(insp.position().moves, 0);
    assert!(insp.q_table().iter().all(|&q| q == 0.0));
    assert!(insp.q_file().rows.is_empty());
}

#[test]
fn back_reaches_exactly_history_moves() {
    let checked = config(|c| c.episodes = 2000);
    let mut insp = Inspector::new(checked, 0).unwrap();
    for _ in 0..HISTORY + 7 {
        insp.step_move().unwrap();
    }
    assert_eq!(insp.records().count(), HISTORY);
    for _ in 0..HISTORY {
        assert!(insp.back().is_some());
    }
    assert_eq!((insp.back(), insp.position().moves), (None, 7));
}

#[test]
fn rows_of_states_and_arm_cells() {
    let mut insp = Inspector::new(config(|c| c.algorithm = Algorithm::Aware), 0).unwrap();
    insp.finish();
    let visited: Vec<_> = insp.q_file().rows;
    assert!(visited
        .iter()
        .any(|r| r.arm == Some(Loose::Text("start".into()))));
    for r in &visited {
        let arm = match r.arm {
            Some(Loose::Whole(g)) => Some(g as usize),
            _ => None,
        };
        assert_eq!(insp.row(&r.state, arm).unwrap(), r.q);
    }
    assert!(insp.row("0000-000", None).is_err());
    assert_eq!(insp.row("0000-0000", Some(9)).unwrap_err().field(), "arm");
    // Q-SD ignores the arm.
    let mut q = Inspector::new(config(|_| {}), 0).unwrap();
    q.finish();
    assert_eq!(q.row("1000-0000", Some(3)), q.row("1000-0000", None));
}

#[test]
fn a_run_outside_the_experiment_is_refused() {
    let e = Inspector::new(config(|_| {}), 5).unwrap_err();
    assert_eq!(
        e.to_string(),
        "run: must be a run 0 to 4 of the 5 runs, got 5"
    );
}
