//! `dmetric` (Algorithm 2): how far the arm moves from the previous cell to the chosen one.
//!
//! Two abstract models (cell units, the paper's formula as printed) and three UR10 motion costs
//! from [`crate::task::kinematics`] on the real table geometry ([`TableGeometry::for_grid`]): metres
//! travelled by the tool, radians turned by the joints, and seconds at the joint speed limits.
//! The kinematic models solve inverse kinematics once per cell ([`DistanceModel::matrix`]), never
//! per pair or per step, so every consumer (the learner's [`DistanceTable`], Held–Karp in
//! [`crate::task::optimum`]) reads precomputed numbers.

use crate::error::ConfigError;
use crate::math;
use crate::task::kinematics::{self, ArmPose, TableGeometry};
use crate::task::layout::Layout;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// How a move between two cells is costed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum DistanceModel {
    /// Euclidean distance between cell centres in cell units, `row = g / cols`, `col = g % cols`.
    #[default]
    Euclidean,
    /// Algorithm 2 exactly as printed: 1-based grid numbers `g`, `x = g / √G` (real division),
    /// `y = g mod √G`. Kept for comparison; it is not a geometric distance (G3→G4 on 3×3 is short).
    PaperLiteral,
    /// Euclidean distance between cell centres in metres on the real table
    /// ([`TableGeometry::for_grid`]: 0.25 m cells up to 3×3, 0.20 m on 4×4, smaller beyond), so
    /// costs are comparable across grids: the tool's straight-line travel over the table.
    Metres,
    /// Joint-space distance of the UR10 between the inverse-kinematics poses over the two cell
    /// centres (z = 0, tool down): [`kinematics::joint_distance`], the sum of `|Δq|` over the six
    /// joints, radians. Costs what the joints actually turn, so a move far from the base (small
    /// base rotation per metre) is cheaper than the same move near it.
    Joint,
    /// Move time of the UR10 between the same poses at its joint speed limits:
    /// [`kinematics::move_time`], the slowest joint's `|Δq| / q̇max`, seconds. Costs what a
    /// synchronised move takes, so only the joint that finishes last counts.
    Time,
}

impl DistanceModel {
    /// The names accepted on the command line and in the URL.
    pub const NAMES: &'static str = "euclidean, paper-literal, metres, joint, time";

    /// Every model, in the order of [`Self::NAMES`].
    pub const ALL: [DistanceModel; 5] = [
        DistanceModel::Euclidean,
        DistanceModel::PaperLiteral,
        DistanceModel::Metres,
        DistanceModel::Joint,
        DistanceModel::Time,
    ];

    /// Parses a model name.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "euclidean" => Some(DistanceModel::Euclidean),
            "paper-literal" => Some(DistanceModel::PaperLiteral),
            "metres" => Some(DistanceModel::Metres),
            "joint" => Some(DistanceModel::Joint),
            "time" => Some(DistanceModel::Time),
            _ => None,
        }
    }

    /// The model's name, as [`Self::parse`] and JSON spell it.
    pub fn name(self) -> &'static str {
        match self {
            DistanceModel::Euclidean => "euclidean",
            DistanceModel::PaperLiteral => "paper-literal",
            DistanceModel::Metres => "metres",
            DistanceModel::Joint => "joint",
            DistanceModel::Time => "time",
        }
    }

    /// The unit of the model's distances, for labels.
    pub fn unit(self) -> &'static str {
        match self {
            DistanceModel::Euclidean | DistanceModel::PaperLiteral => "cells",
            DistanceModel::Metres => "m",
            DistanceModel::Joint => "rad",
            DistanceModel::Time => "s",
        }
    }

    /// `true` for the models that need the UR10's inverse kinematics.
    pub fn is_kinematic(self) -> bool {
        matches!(self, DistanceModel::Joint | DistanceModel::Time)
    }

    /// Refuses a layout with a cell the UR10 cannot reach under a kinematic model (cannot happen
    /// for `for_grid` geometries of the grids [`Layout`] allows, up to 8×8; tested). Callers that
    /// skip this get [`reach_pose`]'s documented fallback instead of an error, never a panic.
    pub fn check(self, layout: &Layout) -> Result<(), ConfigError> {
        if !self.is_kinematic() {
            return Ok(());
        }
        let geom = TableGeometry::for_grid(layout.rows(), layout.cols());
        for g in 0..layout.cells() {
            if let Err(e) = kinematics::solve(geom.cell_centre(g).extend(0.0)) {
                return Err(ConfigError::invalid(
                    "distance",
                    format!(
                        "{} needs the UR10 to reach every cell, but cell {g} of {}x{} has no pose ({e}); use euclidean or metres",
                        self.name(),
                        layout.rows(),
                        layout.cols()
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The distance from cell `from` to cell `to` (0-based). The kinematic models solve the two
    /// poses here; for many pairs use [`Self::matrix`], which solves each cell once.
    pub fn between(self, layout: &Layout, from: usize, to: usize) -> f64 {
        match self {
            DistanceModel::Joint | DistanceModel::Time => {
                let geom = TableGeometry::for_grid(layout.rows(), layout.cols());
                let (a, b) = (reach_pose(&geom, from), reach_pose(&geom, to));
                self.between_poses(&a, &b)
            }
            _ => self.planar(layout, from, to),
        }
    }

    /// Every pair's distance, `cells × cells` row-major (`m[from * cells + to]`), with inverse
    /// kinematics solved once per cell. Entry for entry equal to [`Self::between`].
    pub fn matrix(self, layout: &Layout) -> Vec<f64> {
        let cells = layout.cells();
        let mut m = Vec::with_capacity(cells * cells);
        if self.is_kinematic() {
            let geom = TableGeometry::for_grid(layout.rows(), layout.cols());
            let poses: Vec<ArmPose> = (0..cells).map(|g| reach_pose(&geom, g)).collect();
            for a in &poses {
                m.extend(poses.iter().map(|b| self.between_poses(a, b)));
            }
        } else {
            for from in 0..cells {
                m.extend((0..cells).map(|to| self.planar(layout, from, to)));
            }
        }
        m
    }

    /// The kinematic models' cost between two poses.
    fn between_poses(self, a: &ArmPose, b: &ArmPose) -> f64 {
        match self {
            DistanceModel::Time => kinematics::move_time(a, b),
            _ => kinematics::joint_distance(a, b),
        }
    }

    /// The models that need no kinematics.
    fn planar(self, layout: &Layout, from: usize, to: usize) -> f64 {
        let c = layout.cols();
        let cells_apart = || {
            let (r0, c0) = ((from / c) as f64, (from % c) as f64);
            let (r1, c1) = ((to / c) as f64, (to % c) as f64);
            math::hypot(r1 - r0, c1 - c0)
        };
        match self {
            DistanceModel::PaperLiteral => {
                let root = math::sqrt(layout.cells() as f64);
                let (gp, gc) = ((from + 1) as f64, (to + 1) as f64);
                let (xp, yp) = (gp / root, gp % root);
                let (xc, yc) = (gc / root, gc % root);
                math::hypot(xc - xp, yc - yp)
            }
            // Square cells on a regular grid: metres are cell units times the cell's side.
            // Computed this way (not from the centres' coordinates) so a unit move is exactly
            // one cell size and hand-checkable tours sum exactly (7 × 0.25 = 1.75).
            DistanceModel::Metres => {
                let geom = TableGeometry::for_grid(layout.rows(), layout.cols());
                cells_apart() * geom.cell_size
            }
            _ => cells_apart(),
        }
    }
}

/// The UR10 pose over the centre of cell `g` (z = 0, tool down, elbow up).
///
/// Fallback, documented because it is never needed for the grids [`Layout`] allows (every
/// `for_grid` cell up to 8×8 is reachable; tested): a cell with no pose gets the pose over the
/// nearest point to it on the segment from a reachable reference point (0.6 m in front of the
/// base) that the arm can reach, found by bisection: the arm goes as close as it can. Costs
/// stay finite and no caller panics; [`DistanceModel::check`] reports such a layout instead.
pub fn reach_pose(geom: &TableGeometry, g: usize) -> ArmPose {
    let target = geom.cell_centre(g);
    if let Ok(pose) = kinematics::solve(target.extend(0.0)) {
        return pose;
    }
    let reference = DVec2::new(0.6, 0.0);
    let at = |t: f64| kinematics::solve(reference.lerp(target, t).extend(0.0));
    let (mut good, mut bad) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (good + bad);
        if at(mid).is_ok() {
            good = mid;
        } else {
            bad = mid;
        }
    }
    at(good)
        .or_else(|_| kinematics::solve(DVec3::new(0.6, 0.0, 0.0)))
        .unwrap_or_default()
}

/// Every move's cost, precomputed so the hot loop does one load per step.
///
/// Row `cells` is the arm's position before its first move: all zeros when the arm starts over
/// whichever cell it chooses first (the default), or the row of `start` when it starts over a cell.
#[derive(Debug, Clone)]
pub struct DistanceTable {
    cells: usize,
    d: Vec<f32>,
}

impl DistanceTable {
    /// Builds the table for `layout` under `model`, with the arm starting over `start` (if any).
    pub fn new(layout: &Layout, model: DistanceModel, start: Option<usize>) -> Self {
        let cells = layout.cells();
        // One matrix (inverse kinematics once per cell), narrowed to f32 entry by entry.
        let mut d: Vec<f32> = model.matrix(layout).iter().map(|&x| x as f32).collect();
        d.resize((cells + 1) * cells, 0.0);
        if let Some(s) = start {
            d.copy_within(s * cells..(s + 1) * cells, cells * cells);
        }
        DistanceTable { cells, d }
    }

    /// The index to use as "previous cell" before an episode's first move.
    pub fn start_index(&self) -> usize {
        self.cells
    }

    /// The cost row for moves out of `from` (a cell, or [`Self::start_index`]).
    #[inline]
    pub fn row(&self, from: usize) -> &[f32] {
        &self.d[from * self.cells..(from + 1) * self.cells]
    }
}

#[cfg(test)]
mod tests;
