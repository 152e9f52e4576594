//! # Q-SD: Q-learning with a scaled distance metric
//!
//! The core of Q-SD Lab: the table-cleaning MDP of Rajamohan & Jagatheesaperumal, Q-learning
//! (Eq. 1) and Q-SD (Eq. 3), many-run experiments, the paper's Tables III–VI and the UR10's
//! kinematics. It knows nothing about the browser or the terminal: the `qsd` command line and
//! the wasm bindings (`web`, wasm32 only) are two thin front doors onto [`Experiment`].
//!
//! ## The rooms
//! The crate is a handful of folders, and imports run one way only, from each room to the rooms
//! listed before it (`tests/rooms.rs` holds this): [`task`] is the MDP itself (the grid and its
//! objects, the environment, the distance models and the UR10's kinematics, the exact optimum,
//! the start and success definitions); [`learn`] the pieces of one learning step (the update
//! rules of Eq. 1, Eq. 3 and the rivals, ε-greedy, the seeded generators); [`config`] what a
//! user sets (the [`Config`] and its [`Checked`] form, the schema of every field, presets,
//! [`resolve`], warnings); [`run`] the training (the learner's loops, [`Experiment`] and
//! [`Trainer`], metrics, the greedy evaluation, the memory budget, the reports and table rows);
//! [`inspect`] one run move by move and the Q-table files; [`study`] what is read from many
//! experiments (sweeps, comparisons, threads, the paper's tables and their reproduction, picks,
//! effects, export, captions, palette, the SVG figures); `web` the wasm binding, on top. Below
//! them all are three small leaves that import nothing of the crate: [`error`], [`fmt`] and
//! `math`. Order: `error`, `fmt`, `math` ← `task` ← `learn` ← `config` ← `run` ← `inspect` ←
//! `study` ← `web`. Inside a room modules may use each other freely.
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
