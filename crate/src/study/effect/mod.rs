//! The effect of a change of settings, from two finished results: A (the one pinned, e.g. by
//! Keep) and B (the new one). Over a window of episodes (by default the last half), for the
//! average reward (Fig. 5), the success rate (Fig. 6) and the average distance per step (Fig. 7):
//! A's mean, B's, the difference B − A and its 95% confidence interval; for the distance also
//! the difference relative to A. One sentence says it, with labels naming the settings that
//! differ (`labels`), e.g. "s = 0.20 vs s = 0.00, episodes 51–100: distance per step −3.1%
//! (95% CI −4.0 to −2.2%), success −2.4 points (95% CI −4.1 to −0.7)".
//!
//! # What the interval is, exactly
//!
//! A result holds, per episode `e`, the mean over runs `m_e` and its standard error `se_e`
//! (`curves`, `curves_stderr`), not the runs' own values, so the covariance between episodes
//! is unknown. The window mean `M = (1/k)·Σ m_e` over `k` episodes has
//! `Var M = (1/k²)·Σ_e Σ_f Cov(m_e, m_f) ≤ ((1/k)·Σ se_e)²` (Cauchy–Schwarz on each covariance;
//! equality when the episodes are perfectly correlated): its standard error is **at most the
//! mean of the per-episode standard errors**, and that bound is what [`Difference::se_a`] and
//! [`Difference::se_b`] hold. Episodes of one run are correlated, but far from perfectly, so in
//! practice the interval is wider than the true one; it is never narrower on account of that
//! correlation, whatever it is.
//!
//! - Success's per-episode error is the binomial `√(p(1−p)/n)` ([`crate::run::metrics`]); it is
//!   multiplied by `√(n/(n−1))` here, to the sample standard deviation over runs divided by
//!   `√n`, the same estimate as the other curves' (0.5% larger at 100 runs).
//! - **A and B are taken as independent**: `se(B − A) = √(se_A² + se_B²)`. That is exact for
//!   different seeds. With the same seed, run `i` of A and of B start from the same generator
//!   (common random numbers), which correlates them positively when it correlates them at all,
//!   and then the true error is smaller: the interval stays on the safe side. (A negative
//!   correlation would make it too narrow; we know of nothing in the training that would
//!   produce one, but it is an assumption, not a bound. `se_A + se_B`, Minkowski again, would
//!   bound it whatever the correlation, at up to √2 times the width.)
//! - **Relative distance**, `R = (B − A)/A`: the delta method for the ratio `B/A` of two
//!   independent means, `se(R) = √(se_B² + (B/A)²·se_A²)/|A|`, not the difference's interval
//!   divided by A (which would ignore A's own error). `null` when A's mean is 0.
//! - The 95% interval is the estimate ± 1.96 standard errors (normal approximation, as the
//!   curves' bands): fine for the tens to thousands of runs the lab averages, optimistic
//!   for a handful. With fewer than two runs there is no standard error and no interval.
//!
//! A result stores no per-run window sums, so nothing tighter is exact without training again.

mod labels;
mod sentence;
#[cfg(test)]
mod tests;

use crate::run::report::TrainReport;
use crate::task::success::Success;
use serde::Serialize;

/// 1.96: the normal distribution's two-sided 95% quantile, as the curves' bands use it.
pub const Z95: f64 = 1.96;

/// Which of the two results an error is about, named as the arguments are (`a`, `b`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The pinned result, the baseline.
    A,
    /// The new result.
    B,
}

impl Side {
    /// The argument's name, `a` or `b`, as messages start.
    pub fn name(self) -> &'static str {
        match self {
            Side::A => "a",
            Side::B => "b",
        }
    }
}

/// Why two results could not be compared: the message names the argument (`a` or `b`).
#[derive(Debug, Clone, PartialEq)]
pub enum EffectError {
    /// A result is not a train result (not JSON, missing keys, curves of the wrong length).
    Result {
        /// Which argument.
        side: Side,
        /// What is wrong.
        reason: String,
    },
    /// The window asked for is not inside the episodes both results have.
    Window {
        /// What is wrong.
        reason: String,
    },
}

impl std::fmt::Display for EffectError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EffectError::Result { side, reason } => write!(f, "{}: {reason}", side.name()),
            EffectError::Window { reason } => write!(f, "window: {reason}"),
        }
    }
}

impl std::error::Error for EffectError {}

/// The episodes averaged: `first` to `last`, 1-based and inclusive (the page's and the
/// paper's episode numbers).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Window {
    /// The first episode averaged (1-based).
    pub first: usize,
    /// The last episode averaged (1-based, inclusive).
    pub last: usize,
    /// Episodes per run of A.
    pub episodes_a: usize,
    /// Episodes per run of B. When it differs from A's, the window lies in the episodes both
    /// have (the first `min(episodes_a, episodes_b)`).
    pub episodes_b: usize,
}

impl Window {
    /// The last half of the episodes both results have (rounded up: of 100, 51–100; of 1, 1).
    pub fn last_half(episodes_a: usize, episodes_b: usize) -> Window {
        let common = episodes_a.min(episodes_b);
        Window {
            first: common - common.div_ceil(2) + 1,
            last: common,
            episodes_a,
            episodes_b,
        }
    }

    /// How many episodes the window averages.
    pub fn count(&self) -> usize {
        self.last + 1 - self.first
    }
}

/// One curve's window means in A and B, their difference and its 95% interval. Success is a
/// fraction (0.012 is 1.2 points), reward in reward units, distance in the distance model's
/// unit; see the [module](self) for what the errors and intervals are.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Difference {
    /// The curve's name in `curves` (`mean_reward`, `success_rate` or `clean_success_rate`,
    /// `mean_step_distance`).
    pub curve: &'static str,
    /// A's mean over the window.
    pub a: f64,
    /// B's mean over the window.
    pub b: f64,
    /// The bound on the standard error of `a`: the mean of its per-episode standard errors;
    /// `null` with fewer than two runs.
    pub se_a: Option<f64>,
    /// The same for `b`.
    pub se_b: Option<f64>,
    /// `b − a`.
    pub difference: f64,
    /// The 95% interval of `difference`, `[low, high]`; `null` without standard errors.
    pub ci95: Option<[f64; 2]>,
    /// `difference` in percent of `a` (distance per step only; `null` for the others and
    /// when `a` is 0).
    pub relative_percent: Option<f64>,
    /// The 95% interval of `relative_percent` (delta method), `[low, high]` in percent.
    pub relative_ci95: Option<[f64; 2]>,
}

/// The effect of going from A to B (see the [module](self)).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Effect {
    /// A's name: the settings in which it differs from B ("s = 0.00"), or "A" when none do.
    pub label_a: String,
    /// B's name, the same way ("s = 0.20"), or "B".
    pub label_b: String,
    /// The settings that differ, by CLI flag (`scale`, `algorithm`, …), in the labels' order.
    pub differs: Vec<&'static str>,
    /// The episodes averaged.
    pub window: Window,
    /// The average reward of an episode (Fig. 5, `mean_reward`).
    pub reward: Difference,
    /// The success rate (Fig. 6) by the results' success definition (`config.success`).
    pub success: Difference,
    /// The average distance per step (Fig. 7, `mean_step_distance`), also relative to A.
    pub step_distance: Difference,
    /// What the reader should know beyond the numbers (a shorter common window, different
    /// success definitions or distance units, the same settings), one sentence each.
    pub notes: Vec<String>,
    /// The effect in one sentence, B against A, with the real minus sign.
    pub sentence: String,
}

impl Effect {
    /// The effect of B (`b`, the new result) against A (`a`, the pinned one) over the last
    /// half of the episodes both have ([`Window::last_half`]).
    pub fn between(a: &TrainReport, b: &TrainReport) -> Result<Effect, EffectError> {
        let (na, nb) = (episodes(a, Side::A)?, episodes(b, Side::B)?);
        Effect::over(a, b, Window::last_half(na, nb))
    }

    /// [`Effect::between`] over the episodes `window.first..=window.last`.
    pub fn over(a: &TrainReport, b: &TrainReport, window: Window) -> Result<Effect, EffectError> {
        let (na, nb) = (episodes(a, Side::A)?, episodes(b, Side::B)?);
        if (window.episodes_a, window.episodes_b) != (na, nb) {
            return Err(EffectError::Window {
                reason: format!(
                    "made for {} and {} episodes, the results have {na} and {nb}",
                    window.episodes_a, window.episodes_b
                ),
            });
        }
        if window.first < 1 || window.first > window.last || window.last > na.min(nb) {
            return Err(EffectError::Window {
                reason: format!(
                    "episodes {} to {} are not within 1 to {}, the episodes both results have",
                    window.first,
                    window.last,
                    na.min(nb)
                ),
            });
        }
        let (ca, cb) = (a.config.success, b.config.success);
        let success = if ca == cb { ca } else { Success::Terminated };
        let differ = labels::differences(&a.config, &b.config);
        let curve = |name: &'static str, relative: bool| difference(a, b, name, window, relative);
        let mut effect = Effect {
            label_a: labels::label(&differ, Side::A),
            label_b: labels::label(&differ, Side::B),
            differs: differ.iter().map(|d| d.flag).collect(),
            window,
            reward: curve("mean_reward", false)?,
            success: curve(success.curve(), false)?,
            step_distance: curve("mean_step_distance", true)?,
            notes: Vec::new(),
            sentence: String::new(),
        };
        effect.notes = sentence::notes(a, b, &effect);
        effect.sentence = sentence::sentence(&effect);
        Ok(effect)
    }
}

/// The episodes of a result, checked against every curve's length.
fn episodes(r: &TrainReport, side: Side) -> Result<usize, EffectError> {
    let n = r.config.episodes as usize;
    let bad = |reason: String| EffectError::Result { side, reason };
    for (curves, key) in [(&r.curves, "curves"), (&r.curves_stderr, "curves_stderr")] {
        for (name, values) in curves.named() {
            if values.len() != n {
                return Err(bad(format!(
                    "{key}.{name} has {} values for config.episodes {n}",
                    values.len()
                )));
            }
        }
    }
    if n == 0 {
        return Err(bad("config.episodes is 0".into()));
    }
    Ok(n)
}

/// One curve's window means of `r`: the mean and the bound on its standard error (`None` when
/// some episode has none: fewer than two runs). Success's errors are rescaled to the sample
/// standard deviation's (see the module doc).
fn window_mean(
    r: &TrainReport,
    side: Side,
    name: &str,
    w: Window,
) -> Result<(f64, Option<f64>), EffectError> {
    let pick = |c: &crate::run::metrics::Curves| {
        c.named()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v[w.first - 1..w.last].to_vec())
            .expect("a curve of the report")
    };
    let (means, errors) = (pick(&r.curves), pick(&r.curves_stderr));
    if let Some(i) = means.iter().position(|m| !m.is_finite()) {
        return Err(EffectError::Result {
            side,
            reason: format!("curves.{name} has no value at episode {}", w.first + i),
        });
    }
    let k = w.count() as f64;
    let mean = means.iter().sum::<f64>() / k;
    let runs = f64::from(r.config.runs);
    let rescale = if name.ends_with("success_rate") && runs >= 2.0 {
        crate::math::sqrt(runs / (runs - 1.0))
    } else {
        1.0
    };
    let se = errors
        .iter()
        .all(|e| e.is_finite())
        .then(|| errors.iter().sum::<f64>() / k * rescale);
    Ok((mean, se))
}

/// B − A of one curve over `w`, with its interval (and, if `relative`, in percent of A).
fn difference(
    a: &TrainReport,
    b: &TrainReport,
    name: &'static str,
    w: Window,
    relative: bool,
) -> Result<Difference, EffectError> {
    let (ma, sa) = window_mean(a, Side::A, name, w)?;
    let (mb, sb) = window_mean(b, Side::B, name, w)?;
    let d = mb - ma;
    let both = sa.zip(sb);
    let ci = |value: f64, se: f64| [value - Z95 * se, value + Z95 * se];
    let ci95 = both.map(|(sa, sb)| ci(d, crate::math::sqrt(sa * sa + sb * sb)));
    let rel = (relative && ma != 0.0).then(|| 100.0 * d / ma);
    let relative_ci95 = rel.zip(both).map(|(r, (sa, sb))| {
        let ratio = mb / ma;
        let se = crate::math::sqrt(sb * sb + ratio * ratio * sa * sa) / ma.abs();
        ci(r, 100.0 * se)
    });
    Ok(Difference {
        curve: name,
        a: ma,
        b: mb,
        se_a: sa,
        se_b: sb,
        difference: d,
        ci95,
        relative_percent: rel,
        relative_ci95,
    })
}

/// The most bytes a result's text may have, checked before parsing: a train result of the
/// longest run the limits allow (100 000 episodes, twelve curves, one pretty-printed number of
/// at most ~32 bytes a line) is under 40 MB.
pub const MAX_RESULT_BYTES: usize = 64 << 20;

/// The refusal of a result over [`MAX_RESULT_BYTES`].
pub fn too_large(side: Side) -> EffectError {
    EffectError::Result {
        side,
        reason: "the file is larger than 64 MiB, more than a train result can be".to_string(),
    }
}

/// Parses a result's JSON text (what `qsd train --format json` prints and the page exports)
/// for [`Effect::between`]; the error names the argument, and quotes at most 80 characters of
/// what the file holds, control characters escaped ([`crate::fmt::parser_message`]).
pub fn parse_result(text: &str, side: Side) -> Result<TrainReport, EffectError> {
    if text.len() > MAX_RESULT_BYTES {
        return Err(too_large(side));
    }
    serde_json::from_str(text).map_err(|e| EffectError::Result {
        side,
        reason: format!(
            "not a train result (qsd train --format json): {}",
            crate::fmt::parser_message(&e.to_string())
        ),
    })
}
