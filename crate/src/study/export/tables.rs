//! `qsd sweep --format tables-csv` and the sweep panel's Export tables CSV: Tables III–VI as one
//! CSV, a row per scale factor in sweep order.
//!
//! Columns, in the units of the sweep JSON's `table` (success as a fraction, distances in the
//! distance model's unit; the rules are [`crate::run::tables`]'s):
//! - `s`;
//! - ours: `max_success` and `success_episode` (Tables III/IV), `total_distance`,
//!   `min_distance` and `distance_episode` (Tables V/VI);
//! - Fig. 8's min–max normalised values over the swept `s`: `normalised_total_distance`,
//!   `normalised_min_distance`, `normalised_distance_episode`;
//! - the paper's published row of that `s` ([`crate::study::paper`]): `paper_max_success`,
//!   `paper_success_episode`, `paper_total_distance`, `paper_min_distance`,
//!   `paper_distance_episode`, empty where the paper has none (another layout, another unit, an
//!   `s` it did not try): the JSON's `paper: null`.

use super::{cell, to_text};
use crate::run::report::SweepReport;
use crate::run::tables::TableRow;
use std::io::{self, Write};

/// The five columns of a [`TableRow`], by their CSV names.
const ROW_COLUMNS: [&str; 5] = [
    "max_success",
    "success_episode",
    "total_distance",
    "min_distance",
    "distance_episode",
];

/// Fig. 8's normalised columns.
const NORMALISED_COLUMNS: [&str; 3] = [
    "normalised_total_distance",
    "normalised_min_distance",
    "normalised_distance_episode",
];

/// The header: `s`, ours, the normalised values, the paper's (`paper_` and ours' names).
pub fn header() -> String {
    let paper = ROW_COLUMNS.map(|c| format!("paper_{c}"));
    format!(
        "s,{},{},{}",
        ROW_COLUMNS.join(","),
        NORMALISED_COLUMNS.join(","),
        paper.join(",")
    )
}

/// A table row's five cells, in [`ROW_COLUMNS`]' order; empty cells for no row.
fn row_cells(row: Option<&TableRow>) -> [String; 5] {
    match row {
        Some(t) => [
            cell(t.max_success_rate),
            t.success_episode_count.to_string(),
            cell(t.total_distance),
            cell(t.min_distance),
            t.distance_episode_count.to_string(),
        ],
        None => Default::default(),
    }
}

/// Writes the tables CSV of `r`: [`header`], then one row per scale factor.
pub fn write(out: &mut impl Write, r: &SweepReport) -> io::Result<()> {
    writeln!(out, "{}", header())?;
    for res in &r.results {
        let n = &res.normalised;
        let normalised = [n.total_distance, n.min_distance, n.episode_count].map(cell);
        writeln!(
            out,
            "{},{},{},{}",
            cell(res.scale),
            row_cells(Some(&res.table)).join(","),
            normalised.join(","),
            row_cells(res.paper.as_ref()).join(",")
        )?;
    }
    Ok(())
}

/// [`write()`] as text.
pub fn text(r: &SweepReport) -> String {
    to_text(|out| write(out, r))
}
