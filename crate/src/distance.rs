//! `dmetric` (Algorithm 2): how far the arm moves from the previous cell to the chosen one.

use crate::layout::Layout;
use serde::{Deserialize, Serialize};

/// How a move between two cells is costed. Later models (metres, joint space, move time)
/// slot in here as more variants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum DistanceModel {
    /// Euclidean distance between cell centres in cell units, `row = g / cols`, `col = g % cols`.
    #[default]
    Euclidean,
    /// Algorithm 2 exactly as printed: 1-based grid numbers `g`, `x = g / √G` (real division),
    /// `y = g mod √G`. Kept for comparison; it is not a geometric distance (G3→G4 on 3×3 is short).
    PaperLiteral,
}

impl DistanceModel {
    /// The names accepted on the command line and in the URL.
    pub const NAMES: &'static str = "euclidean, paper-literal";

    /// Parses a model name.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "euclidean" => Some(DistanceModel::Euclidean),
            "paper-literal" => Some(DistanceModel::PaperLiteral),
            _ => None,
        }
    }

    /// The distance from cell `from` to cell `to` (0-based).
    pub fn between(self, layout: &Layout, from: usize, to: usize) -> f64 {
        match self {
            DistanceModel::Euclidean => {
                let c = layout.cols();
                let (r0, c0) = ((from / c) as f64, (from % c) as f64);
                let (r1, c1) = ((to / c) as f64, (to % c) as f64);
                (r1 - r0).hypot(c1 - c0)
            }
            DistanceModel::PaperLiteral => {
                let root = (layout.cells() as f64).sqrt();
                let (gp, gc) = ((from + 1) as f64, (to + 1) as f64);
                let (xp, yp) = (gp / root, gp % root);
                let (xc, yc) = (gc / root, gc % root);
                (xc - xp).hypot(yc - yp)
            }
        }
    }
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
        let mut d = vec![0.0f32; (cells + 1) * cells];
        for from in 0..cells {
            for to in 0..cells {
                d[from * cells + to] = model.between(layout, from, to) as f32;
            }
        }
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
mod tests {
    use super::*;

    fn l3() -> Layout {
        Layout::new(3, 3, &[4]).unwrap()
    }

    #[test]
    fn euclidean_uses_row_major_centres() {
        let l = l3();
        let m = DistanceModel::Euclidean;
        assert_eq!(m.between(&l, 0, 1), 1.0);
        assert_eq!(m.between(&l, 0, 3), 1.0);
        assert!((m.between(&l, 0, 8) - 8f64.sqrt()).abs() < 1e-12);
        assert_eq!(m.between(&l, 2, 3), 5f64.sqrt());
    }

    #[test]
    fn paper_literal_follows_algorithm_2() {
        // G3 -> G4 (0-based 2 -> 3): x 1 -> 4/3, y 0 -> 1.
        let d = DistanceModel::PaperLiteral.between(&l3(), 2, 3);
        assert!((d - (1.0f64 / 9.0 + 1.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn first_move_is_free_unless_a_start_is_given() {
        let l = l3();
        let free = DistanceTable::new(&l, DistanceModel::Euclidean, None);
        assert!(free.row(free.start_index()).iter().all(|&d| d == 0.0));
        let from0 = DistanceTable::new(&l, DistanceModel::Euclidean, Some(0));
        assert_eq!(from0.row(from0.start_index())[2], 2.0);
    }
}
