//! The paper's figures as SVG (plotters): average reward (Fig. 5), success rate (Fig. 6),
//! average distance (Fig. 7), one line per scale factor, and the normalised metrics (Fig. 8).
//! Native only: plotters' text measuring needs a DOM on wasm, so the page draws its own charts.

use crate::metrics::Curves;
use crate::report::SweepReport;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

type Error = Box<dyn std::error::Error>;

/// Picks one curve out of [`Curves`].
type Pick = fn(&Curves) -> &Vec<f64>;

const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

/// One line of a chart.
struct Series {
    label: String,
    points: Vec<(f64, f64)>,
}

fn bounds(series: &[Series]) -> (f64, f64, f64, f64) {
    let pts = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let pad = ((y1 - y0) * 0.05).max(1e-6);
    (x0, x1.max(x0 + 1e-9), y0 - pad, y1 + pad)
}

/// Where a chart's legend goes: where its curves leave room.
type Legend = SeriesLabelPosition;

fn line_chart(
    path: &Path,
    (title, x_label, y_label): (&str, &str, &str),
    legend: Legend,
    series: &[Series],
) -> Result<(), Error> {
    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let (x0, x1, y0, y1) = bounds(series);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .draw()?;
    for (i, s) in series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        chart
            .draw_series(LineSeries::new(
                s.points.iter().copied().filter(|p| p.1.is_finite()),
                color.stroke_width(2),
            ))?
            .label(s.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .position(legend)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

fn per_episode(
    report: &SweepReport,
    pick: fn(&Curves) -> &Vec<f64>,
    scale_pct: bool,
) -> Vec<Series> {
    report
        .results
        .iter()
        .map(|r| Series {
            label: format!("s = {:.2}", r.scale),
            points: pick(&r.curves)
                .iter()
                .enumerate()
                .map(|(e, &v)| ((e + 1) as f64, if scale_pct { v * 100.0 } else { v }))
                .collect(),
        })
        .collect()
}

/// Writes `reward.svg`, `success.svg`, `distance.svg` and `normalised.svg` into `dir`.
pub fn write_all(report: &SweepReport, dir: &Path) -> Result<Vec<PathBuf>, Error> {
    std::fs::create_dir_all(dir)?;
    let grid = &report.config.grid;
    let mut written = Vec::new();
    let distance = serde_json::to_value(report.config.distance).unwrap_or_default();
    let distance = distance.as_str().unwrap_or("euclidean");
    let figures: [(&str, String, String, Pick, bool, Legend); 3] = [
        (
            "reward.svg",
            format!("Average reward, {grid} (Fig. 5)"),
            "average reward".into(),
            |c| &c.mean_reward,
            false,
            Legend::LowerRight,
        ),
        (
            "success.svg",
            format!("Success rate, {grid} (Fig. 6)"),
            "success (%)".into(),
            |c| &c.success_rate,
            true,
            Legend::LowerRight,
        ),
        (
            "distance.svg",
            format!("Average distance per step, {grid} (Fig. 7)"),
            format!("distance / step ({distance})"),
            |c| &c.mean_step_distance,
            false,
            Legend::UpperRight,
        ),
    ];
    for (file, title, y, pick, pct, legend) in figures {
        let path = dir.join(file);
        let labels = (title.as_str(), "episode", y.as_str());
        line_chart(&path, labels, legend, &per_episode(report, pick, pct))?;
        written.push(path);
    }
    let over_s = |f: fn(&crate::tables::Normalised) -> f64, label: &str| Series {
        label: label.to_string(),
        points: report
            .results
            .iter()
            .map(|r| (r.scale, f(&r.normalised)))
            .collect(),
    };
    let normalised = [
        over_s(|n| n.total_distance, "total distance"),
        over_s(|n| n.min_distance, "minimum distance"),
        over_s(|n| n.episode_count, "episode count"),
    ];
    let path = dir.join("normalised.svg");
    let title = format!(
        "Normalised metrics, {grid} (Fig. 8): optimum s = {}",
        report.optimum_scale
    );
    let labels = (title.as_str(), "scale factor s", "normalised value");
    line_chart(&path, labels, Legend::LowerLeft, &normalised)?;
    written.push(path);
    Ok(written)
}
