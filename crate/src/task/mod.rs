//! The task: the table-cleaning MDP and its geometry. The grid and its objects, the environment's
//! dynamics and rewards (Eq. 2), the distance models of `dmetric` (Algorithm 2), the UR10's
//! kinematics, the exact optimum of a layout, where an episode starts and what counts as a
//! success. Imports only the shared leaves (`error`, `fmt`, `math`).

pub mod distance;
pub mod env;
pub mod kinematics;
pub mod layout;
pub mod optimum;
pub mod start;
pub mod success;
