//! The greedy evaluation after training (ε = 0, no learning), summed over runs: how many runs'
//! greedy policies clean the table, their mean steps and distance, and the spread of their tour
//! lengths against the shortest tour ([`Tours`]). Every sum is an exact integer (distances in
//! the fixed point of [`crate::run::metrics`]), so runs merge in any grouping into the same summary.

use crate::run::learner::Episode;
use crate::run::report::{Greedy, Tours};

/// Width of a bin of [`Tours::gap_histogram`], as a fraction of the shortest tour (0.1: bins of
/// 10 percentage points of gap).
pub const GAP_BIN_WIDTH: f64 = 0.1;

/// Bins of [`Tours::gap_histogram`]: gaps 0 to 300% in bins of [`GAP_BIN_WIDTH`], then one
/// open bin for every longer tour.
pub const GAP_BINS: usize = 31;

/// The greedy evaluation's sums over runs (mergeable, like [`crate::run::metrics::Totals`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GreedyTotals {
    runs: u64,
    successes: u64,
    steps: u64,
    /// Fixed-point (2⁻³²) sum of greedy episode distances.
    distance: i128,
    /// Fixed-point sum of the distances of the greedy episodes that cleaned the table.
    tour_distance: i128,
    /// Shortest and longest of those tours (`None` before the first).
    tour_range: Option<(f64, f64)>,
    /// Those tours by gap to the shortest tour ([`gap_bin`]); empty until the first.
    gap_histogram: Vec<u64>,
    /// The lowest-index run's cleaning sequence, with its run index.
    first: Option<(u64, Episode, Vec<u8>)>,
}

/// The bin of [`Tours::gap_histogram`] of a tour of length `d` against the shortest tour
/// `optimal`: `⌊(d / optimal − 1) / GAP_BIN_WIDTH⌋`, clamped into `0..GAP_BINS` (a tour equal to the
/// optimum may sum a hair below it, its distances being summed as `f32` values). With a
/// shortest tour of 0, a tour of 0 is in bin 0 and any other in the open last bin.
pub fn gap_bin(d: f64, optimal: f64) -> usize {
    let gap = if optimal > 0.0 {
        d / optimal - 1.0
    } else if d > 0.0 {
        f64::INFINITY
    } else {
        0.0
    };
    let bin = (gap / GAP_BIN_WIDTH).max(0.0);
    if bin >= (GAP_BINS - 1) as f64 {
        GAP_BINS - 1
    } else {
        bin as usize
    }
}

impl GreedyTotals {
    /// Adds run `run`'s greedy episode `ep` with its cleaning `sequence`; `optimal` is the
    /// shortest tour's length, against which a cleaning tour is binned.
    pub fn add(&mut self, run: u64, ep: Episode, sequence: Vec<u8>, optimal: f64) {
        self.runs += 1;
        self.successes += u64::from(ep.terminated);
        self.steps += u64::from(ep.steps);
        self.distance += crate::run::metrics::fixed(ep.distance);
        if ep.terminated {
            self.tour_distance += crate::run::metrics::fixed(ep.distance);
            let (lo, hi) = self.tour_range.unwrap_or((ep.distance, ep.distance));
            self.tour_range = Some((lo.min(ep.distance), hi.max(ep.distance)));
            self.gap_histogram.resize(GAP_BINS, 0);
            self.gap_histogram[gap_bin(ep.distance, optimal)] += 1;
        }
        if self.first.as_ref().is_none_or(|(r, _, _)| run < *r) {
            self.first = Some((run, ep, sequence));
        }
    }

    /// Adds the sums of other runs of the same experiment.
    pub fn merge(&mut self, other: GreedyTotals) {
        self.runs += other.runs;
        self.successes += other.successes;
        self.steps += other.steps;
        self.distance += other.distance;
        self.tour_distance += other.tour_distance;
        self.tour_range = match (self.tour_range, other.tour_range) {
            (Some((a, b)), Some((c, d))) => Some((a.min(c), b.max(d))),
            (a, b) => a.or(b),
        };
        if !other.gap_histogram.is_empty() {
            self.gap_histogram.resize(GAP_BINS, 0);
            for (mine, theirs) in self.gap_histogram.iter_mut().zip(&other.gap_histogram) {
                *mine += theirs;
            }
        }
        if let Some((run, ep, seq)) = other.first {
            if self.first.as_ref().is_none_or(|(r, _, _)| run < *r) {
                self.first = Some((run, ep, seq));
            }
        }
    }

    /// These sums as words for [`crate::run::split`].
    pub(crate) fn write(&self, w: &mut crate::run::split::Writer) {
        for v in [self.runs, self.successes, self.steps] {
            w.u64(v);
        }
        w.i128(self.distance);
        w.i128(self.tour_distance);
        let (lo, hi) = self.tour_range.unwrap_or((f64::NAN, f64::NAN));
        w.u64(u64::from(self.tour_range.is_some()));
        w.f64(lo);
        w.f64(hi);
        w.u64(self.gap_histogram.len() as u64);
        self.gap_histogram.iter().for_each(|&n| w.u64(n));
        w.u64(u64::from(self.first.is_some()));
        if let Some((run, ep, seq)) = &self.first {
            w.u64(*run);
            w.u64(u64::from(ep.terminated) | u64::from(ep.touched_object) << 1);
            w.u64(u64::from(ep.steps));
            w.f64(ep.reward);
            w.f64(ep.distance);
            w.bytes(seq);
        }
    }

    /// Reads back what [`GreedyTotals::write`] wrote; `None` for counts out of range (zeros
    /// past the end of the bytes, which the reader notes).
    pub(crate) fn read(r: &mut crate::run::split::Reader<'_>) -> Option<GreedyTotals> {
        let (runs, successes, steps) = (r.u64(), r.u64(), r.u64());
        let (distance, tour_distance) = (r.i128(), r.i128());
        let has_range = r.u64() == 1;
        let range = (r.f64(), r.f64());
        let bins = r.u64();
        if bins > GAP_BINS as u64 {
            return None;
        }
        let gap_histogram = (0..bins).map(|_| r.u64()).collect();
        let first = if r.u64() == 1 {
            let run = r.u64();
            let flags = r.u64();
            let ep = Episode {
                terminated: flags & 1 == 1,
                touched_object: flags & 2 == 2,
                steps: u32::try_from(r.u64()).ok()?,
                reward: r.f64(),
                distance: r.f64(),
            };
            Some((run, ep, r.bytes()))
        } else {
            None
        };
        Some(GreedyTotals {
            runs,
            successes,
            steps,
            distance,
            tour_distance,
            tour_range: has_range.then_some(range),
            gap_histogram,
            first,
        })
    }

    /// The summary, with run 0's gap to the shortest tour `optimal`.
    pub fn summary(&self, optimal: f64) -> Greedy {
        let n = self.runs as f64;
        let (ep, sequence) = match &self.first {
            Some((_, ep, seq)) => (*ep, seq.iter().map(|&g| g as usize).collect()),
            None => (Episode::default(), Vec::new()),
        };
        let mut gap_histogram = self.gap_histogram.clone();
        gap_histogram.resize(GAP_BINS, 0);
        Greedy {
            success_rate: self.successes as f64 / n,
            mean_steps: self.steps as f64 / n,
            mean_distance: crate::run::metrics::unfixed(self.distance, n),
            sequence,
            sequence_distance: ep.distance,
            terminated: ep.terminated,
            optimal_tour_length: optimal,
            gap: (ep.terminated && optimal > 0.0).then(|| ep.distance / optimal - 1.0),
            tours: Tours {
                runs: self.successes,
                mean_length: (self.successes > 0).then(|| {
                    crate::run::metrics::unfixed(self.tour_distance, self.successes as f64)
                }),
                min_length: self.tour_range.map(|(lo, _)| lo),
                max_length: self.tour_range.map(|(_, hi)| hi),
                gap_bin_width: GAP_BIN_WIDTH,
                gap_histogram,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ep(terminated: bool, distance: f64) -> Episode {
        Episode {
            terminated,
            steps: 8,
            reward: 0.0,
            distance,
            touched_object: false,
        }
    }

    #[test]
    fn gap_bins_by_tenths_of_the_shortest_tour() {
        assert_eq!(gap_bin(7.0, 7.0), 0);
        assert_eq!(gap_bin(7.0 - 1e-12, 7.0), 0);
        assert_eq!(gap_bin(7.6, 7.0), 0); // 8.6%
        assert_eq!(gap_bin(7.8, 7.0), 1); // 11.4%
        assert_eq!(gap_bin(12.06, 7.0), 7); // 72.3%
        assert_eq!(gap_bin(28.0, 7.0), 30); // 300%: the open bin
        assert_eq!(gap_bin(1e9, 7.0), 30);
        assert_eq!((gap_bin(0.0, 0.0), gap_bin(1.0, 0.0)), (0, 30));
    }

    #[test]
    fn only_cleaning_tours_are_spread_and_any_split_merges_the_same() {
        let runs = [
            (true, 7.0),
            (false, 3.0),
            (true, 9.5),
            (true, 12.0),
            (false, 20.0),
        ];
        let mut whole = GreedyTotals::default();
        for (r, &(t, d)) in runs.iter().enumerate() {
            whole.add(r as u64, ep(t, d), vec![0], 7.0);
        }
        let mut a = GreedyTotals::default();
        let mut b = GreedyTotals::default();
        for (r, &(t, d)) in runs.iter().enumerate() {
            let part = if r % 2 == 0 { &mut b } else { &mut a };
            part.add(r as u64, ep(t, d), vec![0], 7.0);
        }
        a.merge(b);
        assert_eq!(a.summary(7.0), whole.summary(7.0));
        let g = whole.summary(7.0);
        assert_eq!(g.success_rate, 0.6);
        let t = &g.tours;
        assert_eq!(t.runs, 3);
        assert!((t.mean_length.unwrap() - 28.5 / 3.0).abs() < 1e-9);
        assert_eq!((t.min_length, t.max_length), (Some(7.0), Some(12.0)));
        assert_eq!(t.gap_histogram.len(), GAP_BINS);
        assert_eq!(t.gap_histogram.iter().sum::<u64>(), 3);
        // 7.0: gap 0; 9.5: 35.7%; 12.0: 71.4%.
        assert_eq!(
            (t.gap_histogram[0], t.gap_histogram[3], t.gap_histogram[7]),
            (1, 1, 1)
        );
    }

    #[test]
    fn no_cleaning_run_has_no_tour_length() {
        let mut g = GreedyTotals::default();
        g.add(0, ep(false, 4.0), vec![], 7.0);
        let t = g.summary(7.0).tours;
        assert_eq!((t.runs, t.mean_length, t.min_length), (0, None, None));
        assert_eq!(t.gap_histogram, vec![0; GAP_BINS]);
    }
}
