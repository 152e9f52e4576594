//! Named configurations. The paper omits α, γ, ε and the step limit, and leaves open what counts
//! as a success and where the arm starts. Two readings, each calibrated with
//! `scripts/calibrate.py` (1000 runs, seed 1; checked on seeds 2 and 3):
//!
//! * `paper-3x3`, `paper-4x4`: the simpler reading, better for teaching. Success = the table
//!   cleaned ([`Success::Terminated`]), the first move free, Euclidean cells. Calibrated to the
//!   success rates of Tables III/IV only; their distances come out lower than Tables V/VI.
//! * `replica-3x3`, `replica-4x4`: the reading that reproduces Tables III–VI together. Success =
//!   cleaned without touching an object ([`Success::Clean`]), the arm starting over G1, Algorithm
//!   2 as printed (`paper-literal`), 30 steps per episode. Calibrated against success, total and
//!   minimum distance jointly (the bars and the numbers are in the README).

use crate::config::Config;
use crate::error::ConfigError;
use crate::learn::rules::Algorithm;
use crate::task::distance::DistanceModel;
use crate::task::start::Start;
use crate::task::success::Success;

/// A named starting configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// The paper's 3×3 table, object on G5.
    Paper3x3,
    /// The paper's 4×4 table, objects on G6, G7, G10, G11.
    Paper4x4,
    /// The 3×3 table under the reading that reproduces Tables III and V together.
    Replica3x3,
    /// The 4×4 table under the reading that reproduces Tables IV and VI together.
    Replica4x4,
}

impl Preset {
    /// Every preset, in menu order.
    pub const ALL: [Preset; 4] = [
        Preset::Paper3x3,
        Preset::Paper4x4,
        Preset::Replica3x3,
        Preset::Replica4x4,
    ];

    /// The preset's name (CLI `--preset`, URL `preset=`).
    pub fn name(self) -> &'static str {
        match self {
            Preset::Paper3x3 => "paper-3x3",
            Preset::Paper4x4 => "paper-4x4",
            Preset::Replica3x3 => "replica-3x3",
            Preset::Replica4x4 => "replica-4x4",
        }
    }

    /// Looks a preset up by name.
    pub fn parse(name: &str) -> Result<Preset, ConfigError> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                ConfigError::unknown_name(
                    "preset",
                    crate::fmt::quoted(name),
                    crate::config::schema::field("preset").allowed,
                )
            })
    }

    /// What choosing this preset makes of the configuration `from` (the page's Preset menu):
    /// every field the preset's, except the scale factor and the seed, which are what one
    /// compares across tables ("the same s on 4×4"), so a switch keeps them.
    pub fn switched_from(self, from: &Config) -> Config {
        Config {
            scale: from.scale,
            seed: from.seed,
            ..self.config()
        }
    }

    /// A one-line description for menus.
    pub fn label(self) -> &'static str {
        match self {
            Preset::Paper3x3 => "Paper 3×3",
            Preset::Paper4x4 => "Paper 4×4",
            Preset::Replica3x3 => "Replica 3×3 (Tables III, V)",
            Preset::Replica4x4 => "Replica 4×4 (Tables IV, VI)",
        }
    }

    /// What the preset is, in one sentence.
    pub fn about(self) -> &'static str {
        match self {
            Preset::Paper3x3 => "The paper's 3×3 table with an object on G5; α, γ, ε and the step limit calibrated to Table III.",
            Preset::Paper4x4 => "The paper's 4×4 table with objects on G6, G7, G10, G11; α, γ, ε and the step limit calibrated to Table IV.",
            Preset::Replica3x3 => "The paper's 3×3 table read to reproduce Tables III and V together: a success never touches the object, the arm starts over G1, Algorithm 2 as printed, 30 steps.",
            Preset::Replica4x4 => "The paper's 4×4 table read to reproduce Tables IV and VI together: a success never touches an object, the arm starts over G1, Algorithm 2 as printed, 30 steps.",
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

    /// The replica preset of this preset's grid (itself for a replica).
    pub fn replica(self) -> Preset {
        match self {
            Preset::Paper3x3 | Preset::Replica3x3 => Preset::Replica3x3,
            Preset::Paper4x4 | Preset::Replica4x4 => Preset::Replica4x4,
        }
    }

    /// The full configuration.
    pub fn config(self) -> Config {
        // paper-*: `scripts/calibrate.py paper`, against Tables III/IV; α and γ barely move the
        // success rate there, ε and the step limit set it. replica-*: `scripts/calibrate.py
        // replica`, against Tables III–VI jointly; there α matters most (see the README).
        let replica = matches!(self, Preset::Replica3x3 | Preset::Replica4x4);
        let (grid, objects, max_steps, epsilon, alpha) = match self {
            Preset::Paper3x3 => ("3x3", vec![4], 10, 0.14, 0.3),
            Preset::Paper4x4 => ("4x4", vec![5, 6, 9, 10], 13, 0.1, 0.3),
            Preset::Replica3x3 => ("3x3", vec![4], 30, 0.14, 0.275),
            Preset::Replica4x4 => ("4x4", vec![5, 6, 9, 10], 30, 0.1, 0.22),
        };
        Config {
            preset: Some(self.name().to_string()),
            grid: grid.to_string(),
            objects,
            algorithm: Algorithm::Qsd,
            distance: if replica {
                DistanceModel::PaperLiteral
            } else {
                DistanceModel::Euclidean
            },
            start: if replica { Start::Cell(0) } else { Start::Free },
            success: if replica {
                Success::Clean
            } else {
                Success::Terminated
            },
            alpha,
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

#[cfg(test)]
mod switch_tests {
    use super::*;

    #[test]
    fn a_switch_brings_the_presets_values_and_keeps_s_and_the_seed() {
        let mut from = Preset::Replica3x3.config();
        (from.scale, from.seed, from.alpha, from.runs) = (0.12, 7, 0.5, 20);
        let to = Preset::Paper4x4.switched_from(&from);
        let want = Config {
            scale: 0.12,
            seed: 7,
            ..Preset::Paper4x4.config()
        };
        assert_eq!(to, want);
        assert_eq!(
            (to.grid.as_str(), to.objects.as_slice()),
            ("4x4", &[5, 6, 9, 10][..])
        );
        assert_eq!(
            to.alpha,
            Preset::Paper4x4.config().alpha,
            "the preset's α, not the old one"
        );
    }
}
