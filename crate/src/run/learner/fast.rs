//! One run of a [`Fast`](crate::learn::rules::Fast) rule (Q-learning, Eq. 1, and Q-SD, Eq. 3) on the
//! sparse table of [`super::table`], trained by the hot loop of [`super::lanes`]. Its results
//! are those of the dense loop of [`super::rivals`] with the same rule, bit for bit (tested
//! below).

use super::episodes;
use super::greedy::greedy_walk;
use super::table::QTable;
use super::{Episode, Model};
use crate::learn::rng::RunRng;

/// One run of a [`Fast`](crate::learn::rules::Fast) rule: its own Q-table (zero-initialised) and its
/// own generator.
#[derive(Debug, Clone)]
pub struct Learner {
    pub(super) table: QTable,
    pub(super) rng: RunRng,
    pub(super) next_episode: usize,
    /// The arm's position before the next episode (a cell, or the start index).
    pub(super) rest: usize,
}

impl Learner {
    /// Run `run` of the experiment described by `model`.
    ///
    /// # Panics
    /// If the model's rule is not a [`Fast`](crate::learn::rules::Fast) one
    /// ([`Algorithm::fast`](crate::learn::rules::Algorithm::fast)); the others run on
    /// [`super::RivalLearner`].
    pub fn new(model: &Model, states: usize, run: u64) -> Self {
        let algorithm = model.algorithm();
        assert!(algorithm.fast(), "{algorithm:?} runs on the dense loop");
        Learner {
            table: QTable::new(states, model.actions()),
            rng: RunRng::for_run(model.seed, run),
            next_episode: 0,
            rest: model.first_start(),
        }
    }

    /// Run `run` of `model` afresh in this learner's storage: the same as [`Self::new`], without
    /// allocating.
    pub fn restart(&mut self, model: &Model, run: u64) {
        self.table.clear();
        self.rng = RunRng::for_run(model.seed, run);
        self.next_episode = 0;
        self.rest = model.first_start();
    }

    /// Brings this run's table back into cache before it trains again (see `warm.rs`).
    pub fn warm(&self) {
        super::warm::warm(&self.table);
    }

    /// How many episodes this run has learned from.
    pub fn episodes_done(&self) -> usize {
        self.next_episode
    }

    /// The most memory one run's table may take, over `states` states (for sizing blocks of runs
    /// side by side).
    pub fn max_bytes(m: &Model, states: usize) -> u64 {
        QTable::max_bytes(states, m.actions())
    }

    /// The Q-table, row-major by state (`Q[S, G]`), expanded from the sparse storage.
    pub fn q_table(&self) -> Vec<f32> {
        self.table.dense()
    }

    /// Learns from the next episode (Algorithm 1). Records the chosen cells into `trace` if given.
    pub fn episode(&mut self, m: &Model, trace: Option<&mut Vec<u8>>) -> Episode {
        let mut last = Episode::default();
        episodes::train(m, self, 1, &mut |_, e| last = *e, trace);
        last
    }

    /// Learns from the next `count` episodes, handing each to `each(episode index, episode)`:
    /// the same episodes as [`Self::episode`] `count` times, with less work per episode.
    /// Records the last one's chosen cells into `trace` if given.
    pub fn train(
        &mut self,
        m: &Model,
        count: usize,
        each: &mut dyn FnMut(usize, &Episode),
        trace: Option<&mut Vec<u8>>,
    ) {
        episodes::train(m, self, count, each, trace);
    }

    /// Follows the learned policy greedily (ε = 0, no learning) for one episode; returns what it did
    /// and the cleaning sequence. Ties are still broken at random, from this run's generator.
    pub fn greedy_episode(&mut self, m: &Model) -> (Episode, Vec<u8>) {
        let n = m.actions();
        let (table, rng) = (&self.table, &mut self.rng);
        greedy_walk(m, |state, _| {
            let here = table.entries[state as usize];
            here.greedy(table.masks[here.slot()], n, rng)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;
    use crate::learn::rules::Algorithm;

    fn model(edit: impl FnOnce(&mut crate::config::Config)) -> (Model, usize) {
        let mut c = Preset::Paper3x3.config();
        edit(&mut c);
        let checked = c.check().unwrap();
        (Model::new(&checked), checked.layout().states())
    }

    #[test]
    fn a_terminated_episode_cleaned_every_free_cell() {
        let (m, states) = model(|c| c.max_steps = 1000);
        let mut l = Learner::new(&m, states, 0);
        let mut trace = Vec::new();
        let e = l.episode(&m, Some(&mut trace));
        assert!(e.terminated);
        for g in [0, 1, 2, 3, 5, 6, 7, 8] {
            assert!(trace.contains(&g), "cell {g} never cleaned: {trace:?}");
        }
        assert_eq!(trace.len() as u32, e.steps);
    }

    #[test]
    fn first_update_matches_eq3_by_hand() {
        // One step on a zero table: Q(s0, a) = α·r − s·0 (first move is free).
        let (m, states) = model(|c| {
            c.max_steps = 1;
            c.epsilon = 0.0;
            c.scale = 0.5;
        });
        let mut l = Learner::new(&m, states, 3);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let a = trace[0] as usize;
        let want = if a == 4 { -0.3 } else { 0.3 };
        assert!((l.q_table()[a] - want).abs() < 1e-7);
    }

    #[test]
    fn second_move_pays_the_distance_penalty() {
        let (m, states) = model(|c| {
            c.max_steps = 2;
            c.scale = 0.5;
            c.alpha = 1.0;
            c.gamma = 0.0;
        });
        let mut l = Learner::new(&m, states, 5);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let (a0, a1) = (trace[0] as usize, trace[1] as usize);
        let layout = crate::task::layout::Layout::new(3, 3, &[4]).unwrap();
        let d = crate::task::distance::DistanceModel::Euclidean.between(&layout, a0, a1) as f32;
        let (s1, _) = m.dynamics.transition(0, a0);
        let r = m.rewards_f32[m.dynamics.transition(s1, a1).1 as usize];
        let got = l.q_table()[s1 as usize * 9 + a1];
        assert!(
            (got - (r - 0.5 * d)).abs() < 1e-6,
            "{got} vs {}",
            r - 0.5 * d
        );
    }

    /// Trains `runs` runs of `episodes` episodes (one with a trace) and checks every cached
    /// row summary and tie mask against a pass over its row.
    fn check_summaries(preset: Preset, edit: impl Fn(&mut crate::config::Config)) {
        let mut c = preset.config();
        edit(&mut c);
        let checked = c.check().unwrap();
        let m = Model::new(&checked);
        for run in 0..3 {
            let mut l = Learner::new(&m, checked.layout().states(), run);
            let mut trace = Vec::new();
            for e in 0..m.episodes() {
                let ep = l.episode(&m, (e % 7 == 0).then_some(&mut trace));
                assert!(ep.steps >= 1 && ep.steps <= m.max_steps);
            }
            l.table.check();
            l.greedy_episode(&m);
        }
    }

    #[test]
    fn cached_summaries_match_the_rows() {
        // Rising maxima (s = 0), falling ones (large s: many rescans), Q-learning, exploration
        // only, a decaying ε, the 4×4 grid and the generic (not specialised) action count.
        check_summaries(Preset::Paper3x3, |c| c.episodes = 300);
        check_summaries(Preset::Paper3x3, |c| c.scale = 0.24);
        check_summaries(Preset::Paper3x3, |c| {
            c.algorithm = Algorithm::Q;
            c.scale = 0.5;
        });
        check_summaries(Preset::Paper3x3, |c| c.epsilon = 1.0);
        check_summaries(Preset::Paper3x3, |c| {
            c.epsilon = 0.9;
            c.epsilon_decay = 0.95;
        });
        check_summaries(Preset::Paper4x4, |c| c.scale = 0.08);
        check_summaries(Preset::Paper3x3, |c| {
            c.grid = "2x3".into();
            c.objects = vec![];
            c.scale = 0.1;
        });
        check_summaries(Preset::Paper3x3, |c| {
            c.grid = "8x8".into();
            c.objects = (0..52).collect();
            c.max_steps = 40;
            c.scale = 0.01;
        });
    }

    #[test]
    fn the_terminal_row_is_never_written() {
        let (m, states) = model(|c| c.episodes = 200);
        let mut l = Learner::new(&m, states, 1);
        for _ in 0..m.episodes() {
            l.episode(&m, None);
        }
        let goal = states - 1;
        assert_eq!(l.table.entries[goal].slot(), 0);
        assert_eq!(l.table.entries[goal].best().to_bits(), (-0.0f32).to_bits());
        assert!(l.q_table()[goal * 9..].iter().all(|&q| q == 0.0));
    }

    #[test]
    fn the_fast_loop_is_the_dense_loop_bit_for_bit() {
        // The dense loop runs any rule by the book (a pass over the row for every max and tie);
        // the fast loop must give the same episodes, tables and greedy walks.
        use crate::task::start::Start;
        for (preset, alg, scale, start) in [
            (Preset::Paper3x3, Algorithm::Qsd, 0.1, Start::Free),
            (Preset::Paper3x3, Algorithm::Qsd, 0.0, Start::Free),
            (Preset::Paper3x3, Algorithm::Q, 0.3, Start::Free),
            (Preset::Paper4x4, Algorithm::Qsd, 0.05, Start::Free),
            (Preset::Paper3x3, Algorithm::Qsd, 0.1, Start::Stay),
            (Preset::Paper4x4, Algorithm::Qsd, 0.05, Start::Stay),
            (Preset::Paper3x3, Algorithm::Qsd, 0.2, Start::Cell(0)),
        ] {
            let mut c = preset.config();
            c.algorithm = alg;
            c.scale = scale;
            c.start = start;
            c.episodes = 60;
            let checked = c.check().unwrap();
            let m = Model::new(&checked);
            let states = checked.layout().states();
            for run in 0..4 {
                let mut fast = Learner::new(&m, states, run);
                let mut dense = super::super::RivalLearner::new(&m, states, run);
                let (mut t1, mut t2) = (Vec::new(), Vec::new());
                for e in 0..m.episodes() {
                    let a = fast.episode(&m, Some(&mut t1));
                    let b = dense.episode(&m, Some(&mut t2));
                    assert_eq!(
                        (a, &t1),
                        (b, &t2),
                        "{alg:?} s = {scale} run {run} episode {e}"
                    );
                }
                let bits = |q: &[f32]| q.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&fast.q_table()), bits(dense.q_table()));
                assert_eq!(fast.greedy_episode(&m), dense.greedy_episode(&m));
            }
        }
    }

    #[test]
    fn a_batch_of_episodes_is_those_episodes_one_by_one() {
        for (preset, start) in [
            (Preset::Paper3x3, crate::task::start::Start::Free),
            (Preset::Paper4x4, crate::task::start::Start::Stay),
        ] {
            let mut c = preset.config();
            c.scale = 0.1;
            c.start = start;
            let checked = c.check().unwrap();
            let m = Model::new(&checked);
            let states = checked.layout().states();
            let mut one = Learner::new(&m, states, 7);
            let mut batch = Learner::new(&m, states, 7);
            let singles: Vec<_> = (0..m.episodes()).map(|_| one.episode(&m, None)).collect();
            let mut got = Vec::new();
            let mut trace = Vec::new();
            for count in [1, 9, 40, m.episodes() - 50] {
                batch.train(&m, count, &mut |e, ep| got.push((e, *ep)), Some(&mut trace));
            }
            let want: Vec<_> = singles.into_iter().enumerate().collect();
            assert_eq!(got, want);
            assert_eq!(one.q_table(), batch.q_table());
            // The trace is the batch's last episode.
            assert_eq!(trace.len() as u32, got.last().unwrap().1.steps);
        }
    }

    #[test]
    fn a_restarted_learner_is_a_new_one() {
        for preset in [Preset::Paper3x3, Preset::Paper4x4] {
            let mut c = preset.config();
            c.scale = 0.2;
            let checked = c.check().unwrap();
            let (m, states) = (Model::new(&checked), checked.layout().states());
            let mut reused = Learner::new(&m, states, 3);
            reused.train(&m, m.episodes(), &mut |_, _| {}, None);
            reused.restart(&m, 5);
            let mut fresh = Learner::new(&m, states, 5);
            for _ in 0..m.episodes() {
                assert_eq!(reused.episode(&m, None), fresh.episode(&m, None));
            }
            assert_eq!(reused.q_table(), fresh.q_table());
            reused.table.check();
        }
    }

    /// The distance of `cells` visited in order, the arm starting over `from`.
    fn path(m: &Model, from: usize, cells: &[u8]) -> f64 {
        let n = m.actions();
        let mut prev = from;
        let mut sum = 0.0;
        for &g in cells {
            sum += m.moves[prev * n + g as usize].distance;
            prev = g as usize;
        }
        sum
    }

    #[test]
    fn under_stay_an_episode_starts_where_the_last_one_ended() {
        let (m, states) = model(|c| c.start = crate::task::start::Start::Stay);
        let mut l = Learner::new(&m, states, 3);
        let (mut first, mut second) = (Vec::new(), Vec::new());
        let a = l.episode(&m, Some(&mut first));
        assert_eq!(
            a.distance,
            path(&m, m.first_start(), &first),
            "the first is free"
        );
        let b = l.episode(&m, Some(&mut second));
        let last = *first.last().unwrap() as usize;
        assert_eq!(b.distance, path(&m, last, &second));
        // The free start would have cost less whenever the second episode begins elsewhere.
        let free = path(&m, m.first_start(), &second);
        assert!(last == second[0] as usize || b.distance > free);
    }

    #[test]
    fn touching_an_object_is_recorded_and_does_not_count_as_clean() {
        // ε = 1: every move random, so early episodes try G5 (cell 4) now and then.
        let (m, states) = model(|c| c.epsilon = 1.0);
        let mut l = Learner::new(&m, states, 0);
        let mut trace = Vec::new();
        let (mut touched, mut clean) = (0, 0);
        for _ in 0..m.episodes() {
            let e = l.episode(&m, Some(&mut trace));
            assert_eq!(e.touched_object, trace.contains(&4));
            assert_eq!(e.clean(), e.terminated && !trace.contains(&4));
            touched += usize::from(e.touched_object);
            clean += usize::from(e.clean());
        }
        assert!(touched > 0 && touched < m.episodes(), "{touched}");
        assert!(clean <= m.episodes() - touched);
    }

    #[test]
    #[should_panic(expected = "dense loop")]
    fn a_rival_rule_is_refused() {
        let (m, states) = model(|c| c.algorithm = Algorithm::Sarsa);
        Learner::new(&m, states, 0);
    }

    #[test]
    fn greedy_episode_respects_the_step_limit() {
        let (m, states) = model(|_| {});
        let mut l = Learner::new(&m, states, 0);
        let (e, seq) = l.greedy_episode(&m);
        assert!(e.steps <= 10);
        assert_eq!(seq.len() as u32, e.steps);
    }
}
