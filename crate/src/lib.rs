//! # Q-SD: Q-learning with a scaled distance metric
//!
//! The core of Q-SD Lab: the table-cleaning MDP of Rajamohan & Jagatheesaperumal, Q-learning
//! (Eq. 1) and Q-SD (Eq. 3), many-run experiments, the paper's Tables III–VI and the UR10's
//! kinematics. It knows nothing about the browser or the terminal: the `qsd` command line and
//! the wasm bindings (`web`, wasm32 only) are two thin front doors onto [`Experiment`].
//!
//! ```
//! use qsd::{Experiment, presets::Preset};
//! let mut config = Preset::Paper3x3.config();
//! config.runs = 10;
//! config.scale = 0.1;
//! let report = Experiment::new(config.check().unwrap()).train();
//! assert_eq!(report.curves.success_rate.len(), 100);
//! ```

pub mod agent;
pub mod budget;
pub mod captions;
pub mod compare;
pub mod config;
pub mod distance;
pub mod effect;
pub mod env;
pub mod error;
pub mod evaluation;
pub mod experiment;
pub mod export;
pub mod fmt;
pub mod inspect;
pub mod intervals;
pub mod kinematics;
pub mod layout;
pub mod learner;
mod math;
pub mod metrics;
pub mod optimum;
pub mod palette;
pub mod paper;
pub mod pick;
// Threads: none on wasm32, where the page trains a slice at a time in a Web Worker instead.
#[cfg(not(target_arch = "wasm32"))]
pub mod parallel;
pub mod policy;
pub mod presets;
pub mod report;
pub mod reproduce;
pub mod resolve;
pub mod rng;
pub mod rules;
pub mod schema;
pub mod split;
pub mod start;
pub mod success;
pub mod sweep;
pub mod tables;
pub mod tradeoff;
pub mod warnings;

#[cfg(feature = "cli")]
pub mod figures;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use config::{Checked, Config};
pub use error::ConfigError;
pub use experiment::{Experiment, Trainer};
pub use report::{SweepReport, TrainReport};
pub use resolve::{resolve, Resolved};
