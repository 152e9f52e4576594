//! The reproduction figure: for a layout the paper studied, two panels against `s` — (a) the
//! maximum success rate (Table III/IV), (b) the total and the minimum distance (Table V/VI) —
//! ours as a solid line through filled dots with 95% intervals ([`crate::study::intervals`]), the
//! paper's published values ([`crate::study::paper`]) as hollow squares on a dashed line. Colour says
//! which quantity, the mark says whose.

use super::chart::{Figure, Marker, Panel, Series, Stroke, XTicks};
use crate::run::report::SweepReport;
use crate::run::tables::TableRow;
use crate::study::captions::grid_name;
use crate::study::intervals::{row_intervals, Interval};
use crate::study::palette::{self, Colour};
use crate::study::paper::Published;

/// `"Tables III and V"` → `("III", "V")`.
fn table_numbers(tables: &str) -> (&str, &str) {
    let rest = tables.trim_start_matches("Tables ");
    rest.split_once(" and ").unwrap_or((rest, rest))
}

/// One quantity of the rows: how to read it from a row and from its intervals, and its scale
/// (100: a rate drawn in percent).
struct Quantity {
    name: &'static str,
    colour: Colour,
    value: fn(&TableRow) -> f64,
    interval: fn(&crate::study::intervals::RowIntervals) -> Option<Interval>,
    k: f64,
}

/// Ours and the paper's series of one quantity.
fn pair(report: &SweepReport, published: &Published, q: &Quantity, table: &str) -> [Series; 2] {
    let success = report.config.success;
    let ours: Vec<(f64, f64)> = report
        .results
        .iter()
        .map(|r| (r.scale, (q.value)(&r.table) * q.k))
        .collect();
    let errors = report
        .results
        .iter()
        .filter_map(|r| {
            let i = (q.interval)(&row_intervals(&r.curves, &r.curves_stderr, success))?;
            Some((r.scale, i.low * q.k, i.high * q.k))
        })
        .collect();
    let paper = published
        .scales
        .iter()
        .zip(published.rows)
        .map(|(&s, row)| (s, (q.value)(row) * q.k))
        .collect();
    let prefix = if q.name.is_empty() {
        String::new()
    } else {
        format!("{}, ", q.name)
    };
    [
        Series {
            label: format!("{prefix}ours (95% interval)"),
            colour: q.colour,
            points: ours,
            band: Vec::new(),
            errors,
            marker: Marker::Dot,
            stroke: Stroke::Solid,
        },
        Series {
            label: format!("{prefix}paper (Table {table})"),
            colour: q.colour,
            points: paper,
            band: Vec::new(),
            errors: Vec::new(),
            marker: Marker::Square,
            stroke: Stroke::Dashed,
        },
    ]
}

/// The reproduction figure of `report` against `published`; `lines` name the configuration.
pub(super) fn figure(report: &SweepReport, published: &Published, lines: Vec<String>) -> Figure {
    let (success_table, distance_table) = table_numbers(published.tables);
    let unit = report.config.distance.unit();
    let mut scales: Vec<f64> = report.results.iter().map(|r| r.scale).collect();
    scales.extend(published.scales);
    let success = Quantity {
        name: "",
        colour: palette::BLACK,
        value: |t| t.max_success_rate,
        interval: |i| i.max_success_rate,
        k: 100.0,
    };
    let total = Quantity {
        name: "total",
        colour: palette::BLUE,
        value: |t| t.total_distance,
        interval: |i| i.total_distance,
        k: 1.0,
    };
    let min = Quantity {
        name: "minimum",
        colour: palette::VERMILLION,
        value: |t| t.min_distance,
        interval: |i| i.min_distance,
        k: 1.0,
    };
    let mut lines = lines;
    lines.push(
        "ours: dots, 95% intervals as bars (total distance: conservative) · paper: hollow squares, as printed"
            .into(),
    );
    Figure {
        title: format!(
            "Reproduction of {} — {}: ours against the paper's published values",
            published.tables,
            grid_name(&report.config.grid)
        ),
        subtitle: lines,
        size: (1400, 640),
        panels: vec![
            Panel {
                heading: format!("(a) Maximum success rate (Table {success_table})"),
                x_label: "scale factor s (Eq. 3)".into(),
                y_label: "maximum success rate (% of runs)".into(),
                x_ticks: XTicks::At(scales.clone()),
                y_range: None,
                series: pair(report, published, &success, success_table).into(),
                verticals: Vec::new(),
            },
            Panel {
                heading: format!("(b) Total and minimum distance (Table {distance_table})"),
                x_label: "scale factor s (Eq. 3)".into(),
                y_label: format!("distance per episode ({unit})"),
                x_ticks: XTicks::At(scales),
                y_range: None,
                series: pair(report, published, &total, distance_table)
                    .into_iter()
                    .chain(pair(report, published, &min, distance_table))
                    .collect(),
                verticals: Vec::new(),
            },
        ],
    }
}
