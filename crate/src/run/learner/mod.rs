//! One run of Algorithm 1: a fresh Q-table learning over episodes under one update rule of
//! [`crate::learn::rules`]. The rule owns the mathematics (bootstrap, target, penalty: Eq. 1, Eq. 3 and
//! the rivals); these files own the table and the episode, one job each:
//!
//! * `model.rs`: what every run of an experiment shares ([`Model`], precomputed once) and what
//!   an episode did ([`Episode`]).
//! * `table.rs`: the sparse Q-table layout of the fast loop, with cached row summaries, tie
//!   masks and bounds on the values below each maximum.
//! * `fast.rs`: one run ([`Learner`]) of the [`Fast`](crate::learn::rules::Fast) rules, Q-learning and
//!   Q-SD, and the tests that hold it to the dense loop.
//! * `episodes.rs`: the hot loop those runs train with.
//! * [`rivals`] (`rivals.rs`): the plain dense loop ([`RivalLearner`]) for the rival rules; it runs any rule by
//!   the book, and the fast loop's results equal its own bit for bit.
//! * `greedy.rs`: the greedy evaluation walk both loops share.
//! * `warm.rs`: reading a run's table back into cache before it trains again (the page's
//!   `Lab` trains runs a window of episodes at a time).
//! * `stepper.rs`: the dense loop cut at each move ([`Stepper`]), with every update's numbers,
//!   for the inspector; batch training never runs it.
//!
//! Everything is plain integer and IEEE `f32`/`f64` arithmetic in a fixed order, so native and
//! wasm builds agree bit for bit.

mod episodes;
mod fast;
mod greedy;
mod model;
pub mod rivals;
mod stepper;
mod table;
mod warm;

pub use fast::Learner;
pub use model::{Episode, Model};
pub use rivals::RivalLearner;
pub use stepper::{greedy_table, Choice, Moved, Stepper, Undo, Update};
