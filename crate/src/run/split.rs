//! A training split over workers that share no memory (the page's Web Workers): each trains a
//! block of runs with its own [`Trainer`] and hands over its exact sums as bytes ([`Part`]);
//! the sums of the blocks merge into what one [`Trainer`] over every run would hold. Runs are
//! seeded by `(seed, run)` and the sums are exact integers ([`crate::run::metrics`]), so the merged
//! report is bit-identical to [`Experiment::train`] for any split and any order, as
//! [`crate::study::parallel`] is natively.
//!
//! The bytes are little-endian words written by hand (no serde: the wasm file stays small):
//! a header (the format, episodes, the block's runs and where its trainer is), then every
//! episode's sums, then the greedy sums.

use crate::run::experiment::{Experiment, Partial, Progress, Trainer};
use crate::run::report::TrainReport;
use std::fmt;
use std::ops::Range;

/// The first word of a part: the format and its version.
const FORMAT: u64 = 0x5153_4450_4152_5401; // "QSDPART" and version 1

/// Why parts could not be read or merged into a report.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SplitError {
    /// The bytes are not a part of this experiment (another format, episode count or range).
    NotAPart(String),
    /// The parts do not cover every run exactly once, or some block has not finished.
    Incomplete(String),
}

impl fmt::Display for SplitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplitError::NotAPart(why) => write!(f, "parts: not a part of this training: {why}"),
            SplitError::Incomplete(why) => write!(f, "parts: not the whole training: {why}"),
        }
    }
}

impl std::error::Error for SplitError {}

/// Little-endian words appended to a byte vector. (The word functions are never inlined: a
/// copy at each of the hundred call sites made the wasm file kilobytes larger.)
#[derive(Debug, Default)]
pub(crate) struct Writer(Vec<u8>);

impl Writer {
    #[inline(never)]
    pub(crate) fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub(crate) fn i128(&mut self, v: i128) {
        self.u64(v as u64);
        self.u64((v >> 64) as u64);
    }
    pub(crate) fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    pub(crate) fn bytes(&mut self, v: &[u8]) {
        self.u64(v.len() as u64);
        self.0.extend_from_slice(v);
    }
}

/// Reads what [`Writer`] wrote. Past the end every word reads as 0 and [`Reader::short`]
/// says so, checked once at the end (a branch out at every word made the wasm larger).
#[derive(Debug)]
pub(crate) struct Reader<'a> {
    bytes: &'a [u8],
    short: bool,
}

impl<'a> Reader<'a> {
    fn new(bytes: &'a [u8]) -> Self {
        Reader {
            bytes,
            short: false,
        }
    }
    fn take(&mut self, n: usize) -> &'a [u8] {
        if self.bytes.len() < n {
            self.short = true;
            self.bytes = &[];
            return &[];
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        head
    }
    #[inline(never)]
    pub(crate) fn u64(&mut self) -> u64 {
        self.take(8).try_into().map_or(0, u64::from_le_bytes)
    }
    pub(crate) fn i128(&mut self) -> i128 {
        let (lo, hi) = (self.u64(), self.u64());
        i128::from(lo) | (i128::from(hi as i64) << 64)
    }
    pub(crate) fn f64(&mut self) -> f64 {
        f64::from_bits(self.u64())
    }
    pub(crate) fn bytes(&mut self) -> Vec<u8> {
        let n = usize::try_from(self.u64()).unwrap_or(usize::MAX);
        self.take(n).to_vec()
    }
    /// Whether the bytes ran out before a word.
    pub(crate) fn short(&self) -> bool {
        self.short
    }
}

/// One block's trainer as it stands: its runs, where it is, and its sums so far (the finished
/// runs' and the current block's episodes).
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// The runs this part trains.
    pub runs: Range<u64>,
    /// Where its trainer is ([`Trainer::progress`]).
    pub progress: Progress,
    /// Its sums so far ([`Trainer::partial`]).
    pub partial: Partial,
}

impl Part {
    /// `trainer`'s part now.
    pub fn of(trainer: &Trainer) -> Part {
        Part {
            runs: trainer.run_range(),
            progress: trainer.progress(),
            partial: trainer.partial(),
        }
    }

    /// Whether every run of this part is trained and evaluated.
    pub fn finished(&self) -> bool {
        self.progress.runs_done == self.runs.end
    }

    /// This part as bytes ([`Part::read`] reads them back).
    pub fn to_bytes(&self) -> Vec<u8> {
        let p = &self.progress;
        let mut w = Writer::default();
        for v in [FORMAT, p.episodes as u64, self.runs.start, self.runs.end]
            .into_iter()
            .chain([p.runs_done, p.episode as u64, p.block_start, p.block_end])
        {
            w.u64(v);
        }
        self.partial.totals.write(&mut w);
        self.partial.greedy.write(&mut w);
        w.0
    }

    /// Reads a part of `exp` from [`Part::to_bytes`]'s bytes.
    pub fn read(exp: &Experiment, bytes: &[u8]) -> Result<Part, SplitError> {
        let bad = |why: &str| SplitError::NotAPart(why.to_string());
        let mut r = Reader::new(bytes);
        if r.u64() != FORMAT {
            return Err(bad("not this format"));
        }
        let episodes = exp.model().episodes();
        if r.u64() != episodes as u64 {
            return Err(bad("another number of episodes"));
        }
        let runs_all = u64::from(exp.checked().config().runs);
        let (start, end) = (r.u64(), r.u64());
        if start >= end || end > runs_all {
            return Err(bad("runs outside the training"));
        }
        let (runs_done, episode, block_start, block_end) = (r.u64(), r.u64(), r.u64(), r.u64());
        let episode = usize::try_from(episode).map_err(|_| bad("episode"))?;
        let progress = Progress {
            episode,
            episodes,
            runs: end,
            runs_done,
            block_start,
            block_end,
        };
        let inside = (start..=end).contains(&runs_done)
            && start <= block_start
            && block_start <= block_end
            && block_end <= end;
        if !inside || episode > episodes {
            return Err(bad("progress outside its runs"));
        }
        let totals = crate::run::metrics::Totals::read(&mut r, episodes);
        let greedy =
            crate::run::evaluation::GreedyTotals::read(&mut r).ok_or_else(|| bad("greedy sums"))?;
        if r.short() {
            return Err(bad("too short"));
        }
        if !r.bytes.is_empty() {
            return Err(bad("bytes after the end"));
        }
        Ok(Part {
            runs: start..end,
            progress,
            partial: Partial { totals, greedy },
        })
    }
}

/// Splits `runs` runs into `workers` contiguous blocks of nearly equal size (at least one run
/// each, so fewer blocks than workers when there are fewer runs).
pub fn blocks(runs: u64, workers: u64) -> Vec<Range<u64>> {
    let n = workers.clamp(1, runs.max(1));
    (0..n)
        .map(|i| (runs * i / n)..(runs * (i + 1) / n))
        .filter(|r| !r.is_empty())
        .collect()
}

/// The parts merged: where the whole training is and its sums so far. `runs_done` counts every
/// finished run, `episode` is the least of the unfinished blocks' (every run in progress has
/// reached it) and `block_start..block_end` counts the runs in progress, so
/// [`Progress::fraction`] is the share done. One part's progress is its own.
pub fn merge(exp: &Experiment, parts: &[Part]) -> (Progress, Partial) {
    let episodes = exp.model().episodes();
    let mut all = exp.run_range(0..0);
    for p in parts {
        all.merge(p.partial.clone());
    }
    let runs = u64::from(exp.checked().config().runs);
    let progress = match parts {
        [one] if one.runs == (0..runs) => one.progress,
        _ => {
            let done: u64 = parts
                .iter()
                .map(|p| p.progress.runs_done - p.runs.start)
                .sum();
            let open = parts.iter().filter(|p| !p.finished());
            let going: u64 = open
                .clone()
                .map(|p| p.progress.block_end - p.progress.block_start)
                .sum();
            Progress {
                episode: open.map(|p| p.progress.episode).min().unwrap_or(episodes),
                episodes,
                runs,
                runs_done: done,
                block_start: done,
                block_end: done + going,
            }
        }
    };
    (progress, all)
}

/// The report of the whole training from its parts: exactly [`Experiment::train`]'s. Refused
/// unless every part has finished and together they cover every run exactly once (a block
/// lost or trained twice would change the sums).
pub fn report(exp: &Experiment, parts: &[Part]) -> Result<TrainReport, SplitError> {
    let runs = u64::from(exp.checked().config().runs);
    // The chain of blocks from run 0, each starting where the last ended (no sort: it would
    // add kilobytes to the wasm file); a part left out of it overlaps another.
    let (mut next, mut chained) = (0, 0);
    while next < runs {
        let Some(p) = parts.iter().find(|p| p.runs.start == next) else {
            return Err(SplitError::Incomplete(format!(
                "run {next} is covered by none"
            )));
        };
        next = p.runs.end;
        chained += 1;
    }
    if chained != parts.len() {
        return Err(SplitError::Incomplete(
            "some runs are covered twice".to_string(),
        ));
    }
    if let Some(p) = parts.iter().find(|p| !p.finished()) {
        return Err(SplitError::Incomplete(format!(
            "the block of runs {} to {} has not finished",
            p.runs.start, p.runs.end
        )));
    }
    Ok(exp.report(&merge(exp, parts).1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    fn exp(runs: u32, preset: Preset) -> Experiment {
        let mut c = preset.config();
        c.runs = runs;
        c.episodes = 30;
        Experiment::new(c.check().unwrap())
    }

    /// Trains each block to the end and reads its part back from bytes.
    fn parts(e: &Experiment, blocks: &[Range<u64>]) -> Vec<Part> {
        blocks
            .iter()
            .map(|b| {
                let mut t = Trainer::for_runs(e.clone(), b.clone());
                while !t.advance(5_000) {}
                Part::read(e, &Part::of(&t).to_bytes()).unwrap()
            })
            .collect()
    }

    #[test]
    fn blocks_split_the_runs_evenly_and_exactly() {
        assert_eq!(blocks(10, 3), vec![0..3, 3..6, 6..10]);
        assert_eq!(blocks(2, 7), vec![0..1, 1..2]);
        assert_eq!(blocks(5, 0), vec![0..5]);
    }

    #[test]
    fn a_split_merges_into_the_one_trainers_report_in_any_order() {
        for preset in [Preset::Paper3x3, Preset::Paper4x4] {
            let e = exp(13, preset);
            let whole = e.train();
            for n in [1, 2, 3, 7] {
                let mut p = parts(&e, &blocks(13, n));
                assert_eq!(report(&e, &p).unwrap(), whole, "{n} blocks");
                p.reverse();
                assert_eq!(report(&e, &p).unwrap(), whole, "{n} blocks reversed");
            }
        }
    }

    #[test]
    fn parts_mid_training_merge_into_a_progress_that_grows() {
        let e = exp(12, Preset::Paper3x3);
        let mut trainers: Vec<Trainer> = blocks(12, 3)
            .into_iter()
            .map(|b| Trainer::for_runs(e.clone(), b))
            .collect();
        trainers[0].advance(1);
        let bytes: Vec<Vec<u8>> = trainers.iter().map(|t| Part::of(t).to_bytes()).collect();
        let read: Vec<Part> = bytes.iter().map(|b| Part::read(&e, b).unwrap()).collect();
        let (p, _) = merge(&e, &read);
        assert_eq!((p.runs_done, p.episode, p.block_end), (0, 0, 12));
        assert!(report(&e, &read).is_err(), "not finished");
        for t in &mut trainers {
            while !t.advance(1_000) {}
        }
        let read: Vec<Part> = trainers.iter().map(Part::of).collect();
        let (p, _) = merge(&e, &read);
        assert_eq!((p.runs_done, p.fraction()), (12, 1.0));
    }

    #[test]
    fn a_block_lost_or_trained_twice_is_refused() {
        let e = exp(6, Preset::Paper3x3);
        let p = parts(&e, &blocks(6, 3));
        let twice = [p[0].clone(), p[0].clone(), p[1].clone(), p[2].clone()];
        assert!(matches!(report(&e, &twice), Err(SplitError::Incomplete(_))));
        assert!(matches!(
            report(&e, &p[1..]),
            Err(SplitError::Incomplete(_))
        ));
        assert!(matches!(
            report(&e, &p[..2]),
            Err(SplitError::Incomplete(_))
        ));
        let bytes = p[0].to_bytes();
        assert!(Part::read(&e, &bytes[..bytes.len() - 1]).is_err());
        assert!(Part::read(&exp(3, Preset::Paper3x3), &p[2].to_bytes()).is_err());
    }
}
