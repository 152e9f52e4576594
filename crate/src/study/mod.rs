//! Many experiments and what is read from them: sweeps over `s`, comparisons of rules, training
//! on threads, the paper's published tables and their reproduction, the trade-off picks, effects
//! and intervals, the figures' words and colours, CSV/JSON export and (cli only) the SVG figures.
//! Imports every room below it: `run`, `config`, `learn`, `task` and the shared leaves.

pub mod captions;
pub mod compare;
pub mod effect;
pub mod export;
pub mod intervals;
pub mod palette;
pub mod paper;
pub mod pick;
pub mod reproduce;
pub mod sweep;
pub mod tradeoff;

// Threads: none on wasm32, where the page trains a slice at a time in a Web Worker instead.
#[cfg(not(target_arch = "wasm32"))]
pub mod parallel;

#[cfg(feature = "cli")]
pub mod figures;
