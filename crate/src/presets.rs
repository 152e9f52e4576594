//! Named configurations. The paper omits α, γ, ε and the step limit; `paper-3x3` and `paper-4x4`
//! are calibrated so that Tables III/IV come out close (see the README for how close).

use crate::config::Config;
use crate::distance::DistanceModel;
use crate::error::ConfigError;
use crate::rules::Algorithm;

/// A named starting configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// The paper's 3×3 table, object on G5.
    Paper3x3,
    /// The paper's 4×4 table, objects on G6, G7, G10, G11.
    Paper4x4,
}

impl Preset {
    /// Every preset, in menu order.
    pub const ALL: [Preset; 2] = [Preset::Paper3x3, Preset::Paper4x4];

    /// The preset's name (CLI `--preset`, URL `preset=`).
    pub fn name(self) -> &'static str {
        match self {
            Preset::Paper3x3 => "paper-3x3",
            Preset::Paper4x4 => "paper-4x4",
        }
    }

    /// Looks a preset up by name.
    pub fn parse(name: &str) -> Result<Preset, ConfigError> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                ConfigError::invalid(
                    "preset",
                    format!(
                        "unknown {name:?}; allowed: {}",
                        crate::schema::field("preset").allowed
                    ),
                )
            })
    }

    /// A one-line description for menus.
    pub fn label(self) -> &'static str {
        match self {
            Preset::Paper3x3 => "Paper 3×3",
            Preset::Paper4x4 => "Paper 4×4",
        }
    }

    /// What the preset is, in one sentence.
    pub fn about(self) -> &'static str {
        match self {
            Preset::Paper3x3 => "The paper's 3×3 table with an object on G5; α, γ, ε and the step limit calibrated to Table III.",
            Preset::Paper4x4 => "The paper's 4×4 table with objects on G6, G7, G10, G11; α, γ, ε and the step limit calibrated to Table IV.",
        }
    }

    /// The preset of a grid the paper studied (3×3, 4×4), if it is one.
    pub fn for_dims(rows: usize, cols: usize) -> Option<Preset> {
        match (rows, cols) {
            (3, 3) => Some(Preset::Paper3x3),
            (4, 4) => Some(Preset::Paper4x4),
            _ => None,
        }
    }

    /// The paper's published Tables III–VI for this grid ([`crate::paper`]).
    pub fn published(self) -> crate::paper::Published {
        match self {
            Preset::Paper3x3 => crate::paper::PAPER_3X3,
            Preset::Paper4x4 => crate::paper::PAPER_4X4,
        }
    }

    /// The paper's scale factors for this grid (Tables III–VI).
    pub fn paper_scales(self) -> &'static [f64] {
        self.published().scales
    }

    /// The full configuration.
    pub fn config(self) -> Config {
        // Calibrated with scripts/calibrate.py against Tables III/IV (1000 runs, seed 1): α and
        // γ barely move the success rate here; ε and the step limit set it (see the README).
        let (grid, objects, max_steps, epsilon) = match self {
            Preset::Paper3x3 => ("3x3", vec![4], 10, 0.14),
            Preset::Paper4x4 => ("4x4", vec![5, 6, 9, 10], 13, 0.1),
        };
        Config {
            preset: Some(self.name().to_string()),
            grid: grid.to_string(),
            objects,
            algorithm: Algorithm::Qsd,
            distance: DistanceModel::Euclidean,
            start: crate::start::Start::Free,
            success: crate::success::Success::Terminated,
            alpha: 0.3,
            gamma: 0.9,
            epsilon,
            epsilon_decay: 1.0,
            epsilon_min: 0.0,
            max_steps,
            episodes: 100,
            runs: 1000,
            scale: 0.0,
            seed: 1,
            reward_clean: 1.0,
            reward_object: -1.0,
            reward_repeat: -0.01,
        }
    }
}
