//! Training: the learner's loops over one run, the agent that holds them, the [`Experiment`]
//! (and its [`Trainer`]) over many runs, their exact sums and curves, the greedy evaluation, the
//! memory budget, the reports and the table rows of Tables III–VI. Imports `config`, `learn`,
//! `task` and the shared leaves.
//!
//! [`Experiment`]: experiment::Experiment
//! [`Trainer`]: experiment::Trainer

pub mod agent;
pub mod budget;
pub mod evaluation;
pub mod experiment;
pub mod learner;
pub mod metrics;
pub mod report;
pub mod split;
pub mod tables;
