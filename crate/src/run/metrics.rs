//! Per-episode metrics averaged over runs (the curves of Fig. 5–7) and their standard errors,
//! accumulated exactly.
//!
//! Each run's per-episode value `v` is truncated once to a fixed-point integer `x = ⌊v·2³²⌋`
//! (an `i64`: within the config limits `|v| < 2²⁷`, see below) and summed in `i128`. Integer sums
//! do not depend on order, so runs split across calls, workers or threads merge into
//! bit-identical aggregates. The same holds for the sums of squares behind the 95% bands:
//!
//! - **Scale of a square.** `x²` is in 2⁻⁶⁴ units and reaches 2¹¹⁸; a million of them would
//!   overflow `i128`. So each square is kept in the *same* 2⁻³² units as the values, `⌊x²/2³²⌋`
//!   (an exact integer operation on `x`, the same bits on every target), losing under 2⁻³² of
//!   `v²` per run.
//! - **Bounds.** The largest episode value is the reward: at most 1000 per step × 100 000 steps
//!   = 10⁸ < 2²⁷ (a move costs at most six joints × 2π ≈ 38, the joint model's, the largest,
//!   so a distance stays below 2²²). So `|x| < 2⁵⁹` fits `i64`, a square in 2⁻³² units is below 2⁸⁶, and the sum over at most
//!   10⁶ < 2²⁰ runs below 2¹⁰⁶, far inside `i128` (2¹²⁷). Steps are integers: `steps²` summed
//!   over runs is at most 10¹⁰ × 10⁶ = 10¹⁶, inside `u64` (1.8·10¹⁹).
//! - **From sums to a standard error** (over `n ≥ 2` runs; fewer: NaN, `null` in JSON). Success
//!   is binomial: `√(p(1−p)/n)`. Steps: the exact integer `n·Σk² − (Σk)²`, then
//!   `√(that / (n²(n−1)))`. The fixed-point metrics: the sample variance
//!   `(Σv²/n − (Σv/n)²)·n/(n−1)` in `f64` from the exact sums (clamped at 0), then `√(var/n)`.
//!   The `f64` step rounds once per episode, after the sums, so it too is order independent.

use crate::math;
use crate::run::learner::Episode;
use crate::task::success::Success;
use serde::{Deserialize, Deserializer, Serialize};

const FIXED: f64 = 4_294_967_296.0; // 2^32

/// `v` in fixed point, as the `i64` that every sum and square starts from. Truncation (not
/// `round`, a libm call) keeps this a single instruction.
#[inline]
fn fixed64(v: f64) -> i64 {
    (v * FIXED) as i64
}

/// `v` in fixed point.
#[inline]
pub(crate) fn fixed(v: f64) -> i128 {
    i128::from(fixed64(v))
}

/// `x²` in the same 2⁻³² units as `x` (floor; `x²` is never negative).
#[inline]
fn square(x: i64) -> i128 {
    (i128::from(x) * i128::from(x)) >> 32
}

/// Below this magnitude a fixed-point value goes to the 64-bit sums of [`Small`].
const SMALL: u64 = 1 << 40;

/// Whether small values take the 64-bit sums: in wasm, which has no 128-bit arithmetic of its
/// own; natively the 128-bit operations are single instructions and the detour costs more.
const SMALL_SUMS: bool = cfg!(target_arch = "wasm32");

/// How many values the 64-bit sums take before they are added into the 128-bit ones: with
/// values below 2⁴⁰ and squares below 2⁴⁸, `2¹⁵` of each stay below 2⁵⁵ and 2⁶³.
const FOLD: u32 = 1 << 15;

/// [`square`] of an `x` below [`SMALL`] in magnitude, in 64-bit arithmetic: with
/// `|x| = h·2³² + l`, `⌊x²/2³²⌋ = h²·2³² + 2hl + ⌊l²/2³²⌋` exactly, every term below 2⁴⁸.
#[inline(always)]
fn small_square(x: i64) -> u64 {
    let a = x.unsigned_abs();
    let (h, l) = (a >> 32, a & 0xFFFF_FFFF);
    ((h * h) << 32) + 2 * h * l + ((l * l) >> 32)
}

/// One fixed-point metric's 64-bit sum and sum of squares (see the module doc).
#[derive(Debug, Clone, Copy, Default)]
struct Small64 {
    sum: i64,
    sum_sq: u64,
}

/// One episode index's 64-bit sums of the three fixed-point metrics, and how many values each
/// has taken since they were last added into the [`Sums`].
#[derive(Debug, Clone, Copy, Default)]
struct Small {
    values: u32,
    reward: Small64,
    distance: Small64,
    step_distance: Small64,
}

/// Adds `x` to a 64-bit sum when it is small, else to the 128-bit `sum` and `sum_sq`.
#[inline(always)]
fn add_fixed(x: i64, small: &mut Small64, sum: &mut i128, sum_sq: &mut i128) {
    if x.unsigned_abs() < SMALL {
        small.sum += x;
        small.sum_sq += small_square(x);
    } else {
        *sum += i128::from(x);
        *sum_sq += square(x);
    }
}

/// Back from fixed point, divided by `n`.
pub(crate) fn unfixed(sum: i128, n: f64) -> f64 {
    sum as f64 / FIXED / n
}

/// One episode index's sums over runs, side by side so an episode's update touches two cache
/// lines rather than ten vectors.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct Sums {
    runs: u64,
    successes: u64,
    clean_successes: u64,
    steps: u64,
    steps_sq: u64,
    reward: i128,
    reward_sq: i128,
    distance: i128,
    distance_sq: i128,
    step_distance: i128,
    step_distance_sq: i128,
}

impl Sums {
    /// These sums with the 64-bit ones of `small` added in.
    fn with(mut self, small: &Small) -> Sums {
        self.fold(small);
        self
    }

    fn fold(&mut self, small: &Small) {
        let add = |sum: &mut i128, sum_sq: &mut i128, s: Small64| {
            *sum += i128::from(s.sum);
            *sum_sq += i128::from(s.sum_sq);
        };
        add(&mut self.reward, &mut self.reward_sq, small.reward);
        add(&mut self.distance, &mut self.distance_sq, small.distance);
        add(
            &mut self.step_distance,
            &mut self.step_distance_sq,
            small.step_distance,
        );
    }

    fn merge(&mut self, o: &Sums) {
        self.runs += o.runs;
        self.successes += o.successes;
        self.clean_successes += o.clean_successes;
        self.steps += o.steps;
        self.steps_sq += o.steps_sq;
        self.reward += o.reward;
        self.reward_sq += o.reward_sq;
        self.distance += o.distance;
        self.distance_sq += o.distance_sq;
        self.step_distance += o.step_distance;
        self.step_distance_sq += o.step_distance_sq;
    }
}

/// Sums over runs, per episode index. Merge partial sums with [`Totals::merge`]. Two are equal
/// when their sums are (however they are split between 64 and 128 bits).
#[derive(Debug, Clone)]
pub struct Totals {
    sums: Vec<Sums>,
    small: Vec<Small>,
    /// Small values go to `small`: [`SMALL_SUMS`], except that the unit tests try both ways
    /// on either target (the release builds test the constant, so the native loop keeps no
    /// trace of the 64-bit path).
    #[cfg(test)]
    small_sums: bool,
}

impl PartialEq for Totals {
    fn eq(&self, other: &Self) -> bool {
        self.sums.len() == other.sums.len()
            && (0..self.sums.len()).all(|e| self.at(e) == other.at(e))
    }
}

impl Eq for Totals {}

/// The standard error of a fixed-point metric's mean from its sum and sum of squares.
fn stderr_fixed(sum: i128, sum_sq: i128, n: u64) -> f64 {
    if n < 2 {
        return f64::NAN;
    }
    let nf = n as f64;
    let mean = unfixed(sum, nf);
    let var = (unfixed(sum_sq, nf) - mean * mean).max(0.0) * nf / (nf - 1.0);
    math::sqrt(var / nf)
}

/// The standard error of the mean step count, from exact integer sums.
fn stderr_count(sum: u64, sum_sq: u64, n: u64) -> f64 {
    if n < 2 {
        return f64::NAN;
    }
    let (sum, sum_sq, n) = (u128::from(sum), u128::from(sum_sq), u128::from(n));
    let spread = n * sum_sq - sum * sum; // n²·(population variance) ≥ 0, exact
    math::sqrt(spread as f64 / (n * n * (n - 1)) as f64)
}

/// The binomial standard error of a success rate, `√(p(1−p)/n)`.
fn stderr_binomial(successes: u64, n: u64) -> f64 {
    if n < 2 {
        return f64::NAN;
    }
    let p = successes as f64 / n as f64;
    math::sqrt(p * (1.0 - p) / n as f64)
}

impl Totals {
    /// The bytes [`Totals::new`] allocates per episode: the 128-bit sums and the 64-bit ones
    /// beside them, as laid out on this target (the memory budget counts these, not a guess).
    pub const BYTES_PER_EPISODE: u64 =
        (std::mem::size_of::<Sums>() + std::mem::size_of::<Small>()) as u64;

    /// Empty sums for `episodes` episodes.
    pub fn new(episodes: usize) -> Self {
        Totals {
            sums: vec![Sums::default(); episodes],
            small: vec![Small::default(); episodes],
            #[cfg(test)]
            small_sums: SMALL_SUMS,
        }
    }

    /// Whether small values go to the 64-bit sums.
    #[inline(always)]
    fn small_sums(&self) -> bool {
        #[cfg(test)]
        return self.small_sums;
        #[cfg(not(test))]
        SMALL_SUMS
    }

    /// Episode `e`'s sums, the 64-bit ones added in.
    fn at(&self, e: usize) -> Sums {
        self.sums[e].with(&self.small[e])
    }

    /// Adds one run's episode `e`.
    #[inline(always)]
    pub fn add(&mut self, e: usize, ep: &Episode) {
        let on = self.small_sums();
        let s = &mut self.sums[e];
        let (reward, distance) = (fixed64(ep.reward), fixed64(ep.distance));
        let step_distance = fixed64(ep.distance / f64::from(ep.steps));
        s.runs += 1;
        s.successes += u64::from(ep.terminated);
        s.clean_successes += u64::from(ep.clean());
        s.steps += u64::from(ep.steps);
        s.steps_sq += u64::from(ep.steps) * u64::from(ep.steps);
        if !on {
            s.reward += i128::from(reward);
            s.reward_sq += square(reward);
            s.distance += i128::from(distance);
            s.distance_sq += square(distance);
            s.step_distance += i128::from(step_distance);
            s.step_distance_sq += square(step_distance);
            return;
        }
        let small = &mut self.small[e];
        if small.values == FOLD {
            s.fold(small);
            *small = Small::default();
        }
        small.values += 1;
        add_fixed(reward, &mut small.reward, &mut s.reward, &mut s.reward_sq);
        let (sum, sum_sq) = (&mut s.distance, &mut s.distance_sq);
        add_fixed(distance, &mut small.distance, sum, sum_sq);
        let (sum, sum_sq) = (&mut s.step_distance, &mut s.step_distance_sq);
        add_fixed(step_distance, &mut small.step_distance, sum, sum_sq);
    }

    /// Adds another set of sums (other runs of the same experiment).
    pub fn merge(&mut self, other: &Totals) {
        for (e, s) in self.sums.iter_mut().enumerate() {
            s.merge(&other.at(e));
        }
    }

    /// These sums as words for [`crate::run::split`]: every episode's, the 64-bit ones added in.
    pub(crate) fn write(&self, w: &mut crate::run::split::Writer) {
        for e in 0..self.sums.len() {
            let s = self.at(e);
            for v in [s.runs, s.successes, s.clean_successes, s.steps, s.steps_sq] {
                w.u64(v);
            }
            for v in [s.reward, s.reward_sq, s.distance, s.distance_sq] {
                w.i128(v);
            }
            w.i128(s.step_distance);
            w.i128(s.step_distance_sq);
        }
    }

    /// Reads back what [`Totals::write`] wrote for `episodes` episodes (zeros past the end of
    /// the bytes, which the reader notes).
    pub(crate) fn read(r: &mut crate::run::split::Reader<'_>, episodes: usize) -> Totals {
        let mut t = Totals::new(episodes);
        for s in &mut t.sums {
            *s = Sums {
                runs: r.u64(),
                successes: r.u64(),
                clean_successes: r.u64(),
                steps: r.u64(),
                steps_sq: r.u64(),
                reward: r.i128(),
                reward_sq: r.i128(),
                distance: r.i128(),
                distance_sq: r.i128(),
                step_distance: r.i128(),
                step_distance_sq: r.i128(),
            };
        }
        t
    }

    /// Every environment step taken, over all runs and episodes.
    pub fn total_steps(&self) -> u64 {
        self.sums.iter().map(|s| s.steps).sum()
    }

    fn each(&self, f: impl Fn(&Sums) -> f64) -> Vec<f64> {
        (0..self.sums.len()).map(|e| f(&self.at(e))).collect()
    }

    /// The averaged curves; an episode no run has reached yet is NaN (`null` in JSON).
    pub fn curves(&self) -> Curves {
        let n = |s: &Sums| s.runs as f64;
        Curves {
            success_rate: self.each(|s| s.successes as f64 / n(s)),
            clean_success_rate: self.each(|s| s.clean_successes as f64 / n(s)),
            mean_reward: self.each(|s| unfixed(s.reward, n(s))),
            mean_steps: self.each(|s| s.steps as f64 / n(s)),
            mean_episode_distance: self.each(|s| unfixed(s.distance, n(s))),
            mean_step_distance: self.each(|s| unfixed(s.step_distance, n(s))),
        }
    }

    /// The standard error of every curve's mean, per episode (the 95% band is ±1.96 of it); an
    /// episode fewer than two runs have reached is NaN (`null` in JSON). See the module doc.
    pub fn stderr(&self) -> Curves {
        Curves {
            success_rate: self.each(|s| stderr_binomial(s.successes, s.runs)),
            clean_success_rate: self.each(|s| stderr_binomial(s.clean_successes, s.runs)),
            mean_reward: self.each(|s| stderr_fixed(s.reward, s.reward_sq, s.runs)),
            mean_steps: self.each(|s| stderr_count(s.steps, s.steps_sq, s.runs)),
            mean_episode_distance: self.each(|s| stderr_fixed(s.distance, s.distance_sq, s.runs)),
            mean_step_distance: self
                .each(|s| stderr_fixed(s.step_distance, s.step_distance_sq, s.runs)),
        }
    }
}

/// A curve as JSON holds it: NaN is written as `null`, so `null` reads back as NaN.
fn nullable<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    let values = Vec::<Option<f64>>::deserialize(d)?;
    Ok(values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())
}

/// The curves' names in reports, in the order of the JSON and the CSV columns.
pub const CURVE_NAMES: [&str; 6] = [
    "success_rate",
    "clean_success_rate",
    "mean_reward",
    "mean_steps",
    "mean_episode_distance",
    "mean_step_distance",
];

/// The averaged curves of an experiment: one number per episode, averaged over runs. The same
/// type holds their standard errors (`curves_stderr` in the reports). Two are equal when every
/// number has the same bits (so a NaN, an episode without a value, equals itself).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Curves {
    /// Fraction of runs whose episode terminated (Fig. 6; [`Success::Terminated`]).
    #[serde(deserialize_with = "nullable")]
    pub success_rate: Vec<f64>,
    /// Fraction of runs whose episode terminated without ever trying an object cell
    /// ([`Success::Clean`]).
    #[serde(deserialize_with = "nullable")]
    pub clean_success_rate: Vec<f64>,
    /// Mean summed reward of the episode (Fig. 5).
    #[serde(deserialize_with = "nullable")]
    pub mean_reward: Vec<f64>,
    /// Mean number of steps.
    #[serde(deserialize_with = "nullable")]
    pub mean_steps: Vec<f64>,
    /// Mean summed distance of the episode.
    #[serde(deserialize_with = "nullable")]
    pub mean_episode_distance: Vec<f64>,
    /// Mean of episode distance ÷ its steps: the paper's "average distance" (Fig. 7).
    #[serde(deserialize_with = "nullable")]
    pub mean_step_distance: Vec<f64>,
}

impl Curves {
    /// The success curve of `success`: `success_rate` or `clean_success_rate`.
    pub fn success(&self, success: Success) -> &[f64] {
        match success {
            Success::Terminated => &self.success_rate,
            Success::Clean => &self.clean_success_rate,
        }
    }

    /// Every curve with its name ([`CURVE_NAMES`]).
    pub fn named(&self) -> [(&'static str, &Vec<f64>); 6] {
        let [a, b, c, d, e, f] = CURVE_NAMES;
        [
            (a, &self.success_rate),
            (b, &self.clean_success_rate),
            (c, &self.mean_reward),
            (d, &self.mean_steps),
            (e, &self.mean_episode_distance),
            (f, &self.mean_step_distance),
        ]
    }
}

impl PartialEq for Curves {
    fn eq(&self, other: &Self) -> bool {
        let same = |a: &Vec<f64>, b: &Vec<f64>| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        };
        self.named()
            .into_iter()
            .zip(other.named())
            .all(|((_, a), (_, b))| same(a, b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ep(terminated: bool, steps: u32, reward: f64, distance: f64) -> Episode {
        Episode {
            terminated,
            steps,
            reward,
            distance,
            // Every third episode touched an object: the clean count differs from the other.
            touched_object: steps.is_multiple_of(3),
        }
    }

    #[test]
    fn means_over_runs() {
        let mut t = Totals::new(1);
        t.add(0, &ep(true, 8, 8.0, 7.0));
        t.add(0, &ep(false, 10, 5.5, 12.0));
        let c = t.curves();
        assert_eq!(c.success_rate, vec![0.5]);
        assert_eq!(c.mean_steps, vec![9.0]);
        assert!((c.mean_reward[0] - 6.75).abs() < 1e-9);
        assert!((c.mean_step_distance[0] - (7.0 / 8.0 + 1.2) / 2.0).abs() < 1e-9);
        assert_eq!(t.total_steps(), 18);
    }

    /// The textbook two-pass standard error of the mean, `s/√n`.
    fn two_pass(values: &[f64]) -> f64 {
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (var / n).sqrt()
    }

    fn many() -> Vec<Episode> {
        (0..50)
            .map(|i| {
                ep(
                    i % 3 == 0,
                    1 + i % 7,
                    0.1 * i as f64 - 0.01,
                    1.414 * i as f64,
                )
            })
            .collect()
    }

    #[test]
    fn standard_errors_match_the_two_pass_formula() {
        let eps = many();
        let mut t = Totals::new(1);
        eps.iter().for_each(|e| t.add(0, e));
        let se = t.stderr();
        let of = |f: fn(&Episode) -> f64| two_pass(&eps.iter().map(f).collect::<Vec<_>>());
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.max(1.0);
        assert!(close(se.mean_reward[0], of(|e| e.reward)));
        assert!(close(se.mean_steps[0], of(|e| f64::from(e.steps))));
        assert!(close(se.mean_episode_distance[0], of(|e| e.distance)));
        let per_step = of(|e| e.distance / f64::from(e.steps));
        assert!(close(se.mean_step_distance[0], per_step));
        // 17 successes of 50: the binomial √(p(1−p)/n).
        let p: f64 = 17.0 / 50.0;
        assert_eq!(se.success_rate[0], (p * (1.0 - p) / 50.0).sqrt());
    }

    #[test]
    fn equal_values_have_no_spread_and_one_run_no_band() {
        let mut t = Totals::new(1);
        for _ in 0..5 {
            t.add(0, &ep(true, 9, 8.37, 12.1));
        }
        let se = t.stderr();
        assert_eq!(se.mean_steps[0], 0.0);
        assert_eq!(se.success_rate[0], 0.0);
        // Truncated squares may dip below the square of the mean; the variance is clamped.
        assert!(se.mean_reward[0] >= 0.0 && se.mean_reward[0] < 1e-6);
        let mut one = Totals::new(1);
        one.add(0, &ep(true, 9, 8.0, 12.0));
        assert!(one.stderr().mean_reward[0].is_nan());
        assert!(one.stderr().success_rate[0].is_nan());
    }

    #[test]
    fn the_largest_values_within_the_config_limits_do_not_overflow() {
        // Reward 1000 × 100 000 steps in every one of a million runs: the sums stay in range.
        let big = ep(true, 100_000, 1e8, 4e6);
        let mut one = Totals::new(1);
        one.add(0, &big);
        let mut all = Totals::new(1);
        for _ in 0..1_000_000 / 1000 {
            let mut block = Totals::new(1);
            (0..1000).for_each(|_| block.add(0, &big));
            all.merge(&block);
        }
        assert_eq!(all.at(0).runs, 1_000_000);
        assert_eq!(all.at(0).reward_sq, one.at(0).reward_sq * 1_000_000);
        assert!((all.curves().mean_reward[0] - 1e8).abs() < 1e-3);
        assert!(all.stderr().mean_reward[0] < 1e-3);
        assert_eq!(all.stderr().mean_steps[0], 0.0);
    }

    #[test]
    fn small_squares_are_the_128_bit_squares() {
        let edge = (SMALL - 1) as i64;
        let mut xs = vec![
            0,
            1,
            -1,
            0xFFFF_FFFF,
            1 << 32,
            -(1 << 32) - 7,
            1 << 39,
            edge,
            -edge,
        ];
        let mut z = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..1000 {
            z = z.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            xs.push((z >> 23) as i64 - (1 << 40));
        }
        for x in xs.into_iter().filter(|x| x.unsigned_abs() < SMALL) {
            assert_eq!(i128::from(small_square(x)), square(x), "{x}");
        }
    }

    #[test]
    fn the_64_bit_sums_are_the_128_bit_sums() {
        // Over three folds, values on both sides of 2⁴⁰ (rewards of ±300 are beyond it); the
        // 64-bit sums on (the wasm build's way) and off (the native one's).
        let episodes: Vec<Episode> = (0..3 * FOLD + 5)
            .map(|i| {
                let r = if i % 97 == 0 {
                    300.0
                } else {
                    0.37 * f64::from(i % 11) - 2.0
                };
                ep(i % 3 == 0, 1 + i % 9, r, 1.5 + f64::from(i % 5))
            })
            .collect();
        let (mut wide, mut small) = (Totals::new(1), Totals::new(1));
        wide.small_sums = false;
        small.small_sums = true;
        for e in &episodes {
            wide.add(0, e);
            small.add(0, e);
        }
        assert_eq!(small, wide);
        assert_eq!(small.at(0), wide.sums[0]);
        assert_ne!(
            small.sums[0], wide.sums[0],
            "some of it still waits in 64 bits"
        );
        assert_eq!(
            (small.curves(), small.stderr()),
            (wide.curves(), wide.stderr())
        );
        let mut merged = Totals::new(1);
        merged.merge(&small);
        assert_eq!(
            merged.sums[0], wide.sums[0],
            "a merge takes the 64-bit sums in"
        );
    }

    #[test]
    fn merge_is_order_independent_bit_for_bit() {
        let eps = many();
        let mut all = Totals::new(1);
        eps.iter().for_each(|e| all.add(0, e));
        let (mut a, mut b) = (Totals::new(1), Totals::new(1));
        eps[..17].iter().for_each(|e| a.add(0, e));
        eps[17..].iter().rev().for_each(|e| b.add(0, e));
        b.merge(&a);
        assert_eq!(b, all);
        assert_eq!(b.stderr(), all.stderr());
    }

    #[test]
    fn unreached_episodes_are_nan_and_read_back_from_null() {
        let t = Totals::new(2);
        assert!(t.curves().success_rate[1].is_nan());
        let json = serde_json::to_string(&t.stderr()).unwrap();
        assert!(json.contains("[null,null]"), "{json}");
        let back: Curves = serde_json::from_str(&json).unwrap();
        assert!(back.mean_reward.iter().all(|v| v.is_nan()));
        assert_eq!(back, t.stderr(), "equal bits, NaN included");
        let mut other = t.stderr();
        other.mean_steps[0] = 0.0;
        assert_ne!(other, t.stderr());
    }
}
