//! The experiment's parameters: a plain, serialisable [`Config`] (what users write) and a
//! [`Checked`] configuration validated once, at the edge, before any work starts.

use crate::error::ConfigError;
use crate::learn::rules::Algorithm;
use crate::task::distance::DistanceModel;
use crate::task::layout::Layout;
use crate::task::start::Start;
use crate::task::success::Success;
use serde::{Deserialize, Serialize};

pub mod presets;
pub mod resolve;
pub mod schema;
pub mod warnings;

/// Every parameter of one training experiment, in the paper's vocabulary. JSON keys are these
/// names; the CLI flags and the page's URL use the same names with `-` for `_`. What each field
/// allows, its unit and its help live once, in [`crate::config::schema::FIELDS`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// The preset this configuration started from, if any (informational).
    pub preset: Option<String>,
    /// `RxC`, e.g. `3x3`.
    pub grid: String,
    /// 0-based object cells (the paper's G5 is 4).
    pub objects: Vec<usize>,
    /// The update rule: `qsd` (Eq. 3) or `q` (Eq. 1).
    pub algorithm: Algorithm,
    /// The distance model for `dmetric` (Algorithm 2).
    pub distance: DistanceModel,
    /// Where the arm is before an episode's first move ([`Start`]): free (JSON `null`, the
    /// default), over a cell, or where the last episode ended (`"stay"`).
    #[serde(default)]
    pub start: Start,
    /// Which episodes count as successes in Tables III/IV and the success chart ([`Success`]).
    #[serde(default)]
    pub success: Success,
    /// Learning rate α, in (0, 1].
    pub alpha: f64,
    /// Discount γ, in [0, 1].
    pub gamma: f64,
    /// Exploration ε of the ε-greedy policy, in [0, 1].
    pub epsilon: f64,
    /// Multiplicative ε decay per episode, in (0, 1]; 1 means no decay.
    pub epsilon_decay: f64,
    /// Floor for the decayed ε, in [0, ε].
    pub epsilon_min: f64,
    /// Step limit of an episode (the episode is *truncated* there).
    pub max_steps: u32,
    /// Episodes per run.
    pub episodes: u32,
    /// Independent runs averaged (the paper: 1000).
    pub runs: u32,
    /// The scale factor `s` of the distance penalty (Eq. 3), `s ≥ 0`.
    pub scale: f64,
    /// The experiment seed; run `i` draws from a generator seeded by `(seed, i)`.
    pub seed: u64,
    /// Reward for cleaning an unclean cell (Eq. 2: +1).
    pub reward_clean: f64,
    /// Reward for trying to clean an object cell (Eq. 2: −1).
    pub reward_object: f64,
    /// Reward for cleaning a cell that is already clean (Eq. 2: −0.01).
    pub reward_repeat: f64,
}

/// A configuration that passed [`Config::check`]: every later stage may rely on it.
#[derive(Debug, Clone)]
pub struct Checked {
    config: Config,
    layout: Layout,
}

impl Checked {
    /// The validated parameters.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The validated table layout.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// What the shortest cleaning tour depends on, as one text: the layout (grid and objects),
    /// the distance model and the start rule, not `s`, α or the rule. Two configurations with
    /// the same key have the same [`crate::task::optimum::shortest_tour`]; a sweep shares one solve,
    /// and the page keeps one until the key changes.
    pub fn optimum_key(&self) -> String {
        let c = &self.config;
        let objects: Vec<String> = self.layout.objects().iter().map(usize::to_string).collect();
        let (distance, start) = (c.distance.name(), c.start.text());
        format!("{}|{}|{distance}|{start}", c.grid, objects.join(","))
    }

    /// The same configuration with another scale factor (sweeps); `scale` is validated.
    pub fn with_scale(&self, scale: f64) -> Result<Checked, ConfigError> {
        let mut c = self.config.clone();
        c.scale = scale;
        c.check()
    }
}

impl Config {
    /// Validates every field once; the error names the first bad field and what is allowed.
    pub fn check(self) -> Result<Checked, ConfigError> {
        for (flag, v) in crate::config::resolve::numbers(&self) {
            schema::field(flag).check(v)?;
        }
        if self.epsilon_min > self.epsilon {
            let f = schema::field("epsilon-min");
            return Err(ConfigError::range(
                f.flag,
                f.allowed,
                crate::fmt::show_number(self.epsilon_min),
            ));
        }
        let (rows, cols) = Layout::parse_grid(&self.grid)?;
        let layout = Layout::new(rows, cols, &self.objects)?;
        if let Some(start) = self.start.cell() {
            if start >= layout.cells() {
                return Err(ConfigError::range(
                    "start",
                    format!(
                        "a cell 0 to {} of the {} grid, none or stay",
                        layout.cells() - 1,
                        self.grid
                    ),
                    start,
                ));
            }
        }
        self.distance.check(&layout)?;
        if self.algorithm == Algorithm::Aware {
            // The arm's cell (or "not moved yet") joins the state: cells + 1 positions.
            let cells = layout.cells() as u64;
            let bytes = layout.states() as u64 * (cells + 1) * cells * 4;
            if bytes > crate::task::layout::MAX_Q_TABLE_BYTES {
                return Err(ConfigError::TooLarge {
                    field: "algorithm",
                    bytes,
                    limit: crate::task::layout::MAX_Q_TABLE_BYTES,
                    reason: format!(
                        "aware keeps the arm's cell in the state, so this layout needs a {} Q-table (2^{} states x {} positions x {cells} actions x 4 bytes); the limit is {}",
                        crate::task::layout::human_bytes(bytes),
                        layout.free().len(),
                        cells + 1,
                        crate::task::layout::human_bytes(crate::task::layout::MAX_Q_TABLE_BYTES)
                    ),
                });
            }
        }
        let mut config = self;
        config.grid = format!("{rows}x{cols}");
        config.objects = layout.objects().to_vec();
        Ok(Checked { config, layout })
    }
}

#[cfg(test)]
mod tests {
    use crate::config::presets::Preset;

    fn base() -> super::Config {
        Preset::Paper3x3.config()
    }

    #[test]
    fn paper_preset_is_valid() {
        assert!(base().check().is_ok());
    }

    #[test]
    fn each_bad_field_is_named_with_its_range() {
        type Edit = fn(&mut super::Config);
        let cases: Vec<(Edit, &str)> = vec![
            (|c| c.alpha = 0.0, "alpha: must be in (0, 1], got 0"),
            (|c| c.alpha = f64::NAN, "alpha: must be in (0, 1], got NaN"),
            (|c| c.gamma = 1.5, "gamma: must be in [0, 1], got 1.5"),
            (|c| c.epsilon = -0.1, "epsilon: must be in [0, 1], got -0.1"),
            (
                |c| c.scale = f64::INFINITY,
                "scale: must be in [0, 1000], got inf",
            ),
            (|c| c.runs = 0, "runs: must be in [1, 1000000], got 0"),
            (
                |c| c.episodes = 0,
                "episodes: must be in [1, 100000], got 0",
            ),
            (
                |c| c.max_steps = 0,
                "max-steps: must be in [1, 100000], got 0",
            ),
            (
                |c| c.seed = u64::MAX,
                "seed: must be in [0, 9007199254740991]",
            ),
            (
                |c| c.start = crate::task::start::Start::Cell(9),
                "start: must be a cell 0 to 8 of the 3x3 grid, none or stay, got 9",
            ),
            (
                |c| {
                    c.algorithm = crate::learn::rules::Algorithm::Aware;
                    c.grid = "4x5".into();
                    c.objects = vec![0, 1, 2, 3, 4];
                },
                "algorithm: aware keeps the arm's cell in the state",
            ),
        ];
        for (edit, want) in cases {
            let mut c = base();
            edit(&mut c);
            let msg = c.check().unwrap_err().to_string();
            assert!(msg.starts_with(want), "{msg} !~ {want}");
            assert!(!msg.contains('\n'));
        }
    }
}
