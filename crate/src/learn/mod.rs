//! The pieces of one learning step, which know nothing of a configuration: the update rules
//! (Eq. 1, Eq. 3 and the rivals), the ε-greedy policy and its ties, and the generators seeded by
//! `(seed, run)`. Imports only the shared leaves.

pub mod policy;
pub mod rng;
pub mod rules;
