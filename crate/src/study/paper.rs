//! The paper's published results, kept once: Tables III and IV (maximum success rate and its
//! episode count), Tables V and VI (total distance, minimum distance and the distance episode
//! count) for every scale factor it tried, and the `s` its Fig. 8 reading chose (Section V:
//! 0.1 on 3×3, 0.08 on 4×4). The presets' scale lists, the sweep's `paper` rows, the page
//! (`paper_tables`), `scripts/calibrate.py` (through the sweep JSON) and the tests all read them
//! from here.
//!
//! The values are as printed, in the units of [`TableRow`] (a success rate as a fraction;
//! distances in cell units of the paper's `dmetric`, Algorithm 2). Our episode counts follow the
//! exact rules of [`crate::run::tables`], which the paper describes only in words.

use crate::config::presets::Preset;
use crate::config::Config;
use crate::run::tables::TableRow;
use crate::task::layout::Layout;
use serde::Serialize;

/// One grid's published tables.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Published {
    /// The tables the rows come from, e.g. "Tables III and V".
    pub tables: &'static str,
    /// The scale factors tried, in the paper's order (the preset's sweep).
    pub scales: &'static [f64],
    /// One row per scale factor, in the same order.
    pub rows: &'static [TableRow],
    /// The `s` the paper chose from Fig. 8.
    pub chosen_scale: f64,
    /// The drop in "average distance moved" against Q-learning that the abstract and the
    /// conclusion report at the chosen `s`, as a fraction (8.61% on 3×3, 6.7% on 4×4). The
    /// paper does not say which quantity it is; [`crate::study::reproduce`] tries each candidate.
    pub headline_reduction: f64,
}

/// A row as printed: success in percent, then the four other columns.
const fn row(
    success_pct: f64,
    success_ep: usize,
    total: f64,
    min: f64,
    dist_ep: usize,
) -> TableRow {
    TableRow {
        max_success_rate: success_pct / 100.0,
        success_episode_count: success_ep,
        total_distance: total,
        min_distance: min,
        distance_episode_count: dist_ep,
    }
}

const SCALES_3X3: [f64; 7] = [0.0, 0.04, 0.08, 0.10, 0.15, 0.20, 0.24];

/// Table III (success) and Table V (distance), 3×3, object on G5.
const ROWS_3X3: [TableRow; 7] = [
    row(86.0, 81, 15.45, 14.19, 33),
    row(86.0, 70, 15.41, 14.19, 31),
    row(86.0, 83, 15.16, 13.87, 31),
    row(84.0, 79, 15.08, 13.30, 22),
    row(79.0, 85, 17.07, 12.61, 33),
    row(68.0, 83, 19.20, 14.03, 38),
    row(56.0, 89, 21.88, 15.65, 43),
];

const SCALES_4X4: [f64; 6] = [0.0, 0.04, 0.06, 0.08, 0.10, 0.12];

/// Table IV (success) and Table VI (distance), 4×4, objects on G6, G7, G10, G11.
const ROWS_4X4: [TableRow; 6] = [
    row(58.0, 88, 39.00, 32.19, 42),
    row(57.0, 88, 35.77, 32.00, 39),
    row(59.0, 81, 35.56, 31.94, 37),
    row(56.0, 83, 35.04, 31.20, 34),
    row(47.0, 89, 39.49, 30.75, 39),
    row(35.0, 91, 48.03, 32.42, 55),
];

/// The 3×3 grid's published tables (the `paper-3x3` preset).
pub const PAPER_3X3: Published = Published {
    tables: "Tables III and V",
    scales: &SCALES_3X3,
    rows: &ROWS_3X3,
    chosen_scale: 0.10,
    headline_reduction: 0.0861,
};

/// The 4×4 grid's published tables (the `paper-4x4` preset).
pub const PAPER_4X4: Published = Published {
    tables: "Tables IV and VI",
    scales: &SCALES_4X4,
    rows: &ROWS_4X4,
    chosen_scale: 0.08,
    headline_reduction: 0.067,
};

/// The published tables of a grid the paper studied, by its dimensions.
pub fn for_dims(rows: usize, cols: usize) -> Option<Published> {
    match (rows, cols) {
        (3, 3) => Some(PAPER_3X3),
        (4, 4) => Some(PAPER_4X4),
        _ => None,
    }
}

impl Published {
    /// The row of scale factor `s`, if the paper tried it.
    pub fn row(&self, s: f64) -> Option<&'static TableRow> {
        let rows: &'static [TableRow] = self.rows;
        self.scales.iter().position(|&p| p == s).map(|i| &rows[i])
    }
}

// The presets' share of the paper lives here, with the paper, so that `config` needs nothing of
// `study`.
impl Preset {
    /// The paper's published Tables III–VI for this grid.
    pub fn published(self) -> Published {
        match self {
            Preset::Paper3x3 | Preset::Replica3x3 => PAPER_3X3,
            Preset::Paper4x4 | Preset::Replica4x4 => PAPER_4X4,
        }
    }

    /// The paper's scale factors for this grid (Tables III–VI).
    pub fn paper_scales(self) -> &'static [f64] {
        self.published().scales
    }
}

/// The published tables that `config`'s results can be set beside: those of the paper's grid
/// when the layout is the paper's (its grid and objects) and distances are in cell units (the
/// paper's `dmetric`; not metres, radians or seconds). Any α, ε, rule or step limit: the point is
/// to see how far ours are from the paper's.
pub fn comparable(config: &Config) -> Option<Published> {
    let (rows, cols) = Layout::parse_grid(&config.grid).ok()?;
    let mut objects = config.objects.clone();
    objects.sort_unstable();
    let papers = objects == Layout::paper_objects(rows, cols);
    let cells = config.distance.unit() == "cells";
    for_dims(rows, cols).filter(|_| papers && cells)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::distance::DistanceModel;

    #[test]
    fn rows_follow_the_printed_tables() {
        let p = PAPER_3X3;
        assert_eq!(p.scales.len(), p.rows.len());
        let r = p.row(0.1).unwrap();
        assert_eq!(r.max_success_rate, 0.84);
        assert_eq!((r.total_distance, r.distance_episode_count), (15.08, 22));
        let q = PAPER_4X4;
        assert_eq!(q.row(0.12).unwrap().total_distance, 48.03);
        assert_eq!(q.row(0.12).unwrap().max_success_rate, 0.35);
        assert!(q.row(0.24).is_none());
        assert!(q.scales.contains(&q.chosen_scale));
    }

    #[test]
    fn only_the_papers_layouts_in_cell_units_compare() {
        let mut c = Preset::Paper3x3.config();
        assert_eq!(comparable(&c).unwrap().tables, "Tables III and V");
        c.epsilon = 0.3;
        c.distance = DistanceModel::PaperLiteral;
        assert!(comparable(&c).is_some());
        c.distance = DistanceModel::Metres;
        assert!(comparable(&c).is_none());
        let mut c = Preset::Paper3x3.config();
        c.grid = "4x4".into();
        assert!(
            comparable(&c).is_none(),
            "4x4 with 3x3's object is not the paper's"
        );
        c.objects = vec![10, 9, 6, 5];
        assert_eq!(comparable(&c).unwrap().tables, "Tables IV and VI");
        c.grid = "2x4".into();
        assert!(comparable(&c).is_none());
    }
}
