//! # Q-SD: Q-learning with a scaled distance metric
//!
//! The core of Q-SD Lab: the table-cleaning MDP of Rajamohan & Jagatheesaperumal, Q-learning
//! (Eq. 1) and Q-SD (Eq. 3), many-run experiments, the paper's Tables III–VI and the UR10's
//! kinematics. It knows nothing about the browser or the terminal: the `qsd` command line and
//! the wasm bindings (`web`, wasm32 only) are two thin front doors onto [`Experiment`].
//!
//! ```
//! use qsd::{Experiment, config::presets::Preset};
//! let mut config = Preset::Paper3x3.config();
//! config.runs = 10;
//! config.scale = 0.1;
//! let report = Experiment::new(config.check().unwrap()).train();
//! assert_eq!(report.curves.success_rate.len(), 100);
//! ```

pub mod config;
pub mod error;
pub mod fmt;
pub mod inspect;
pub mod learn;
mod math;
pub mod run;
pub mod study;
pub mod task;

#[cfg(target_arch = "wasm32")]
pub mod web;

pub use config::resolve::{resolve, Resolved};
pub use config::{Checked, Config};
pub use error::ConfigError;
pub use run::experiment::{Experiment, Trainer};
pub use run::report::{SweepReport, TrainReport};
