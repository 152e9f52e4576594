//! The paper's figures as SVG (plotters): average reward (Fig. 5), success rate (Fig. 6),
//! average distance (Fig. 7), one line per scale factor with its 95% band over runs shaded
//! (±1.96 standard errors, `curves_stderr`), and the normalised metrics (Fig. 8).
//! Native only: plotters' text measuring needs a DOM on wasm, so the page draws its own charts.
//!
//! A chart is 800 pixels wide, so a curve of 100 000 episodes is drawn from at most
//! [`MAX_POINTS`] points ([`thin`]: each pixel-wide bucket keeps its lowest and highest value,
//! so the line covers the same pixels): a figure stays a few hundred kilobytes at any length,
//! and its memory is not the episodes' concern. The files are written as one set (the CLI's
//! `figures`): every SVG carries the set's id, and the manifest [`MANIFEST`] is written last.

use crate::error::ConfigError;
use crate::metrics::Curves;
use crate::report::SweepReport;
use plotters::prelude::*;
use std::io::Write;
use std::path::Path;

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

/// The most points a line (or a band's edge) is drawn from.
pub const MAX_POINTS: usize = 2 * BUCKETS;

/// The buckets a long curve is thinned into: about one per pixel of the chart's width.
const BUCKETS: usize = 1000;

/// The file naming a set of figures, written after them: its id (also in every SVG), the
/// files and what they show. A figure whose id differs, or no manifest, is a mixed set.
pub const MANIFEST: &str = "figures.json";

/// One line of a chart, with its band (`(x, low, high)`; empty: none).
struct Series {
    label: String,
    points: Vec<(f64, f64)>,
    band: Vec<(f64, f64, f64)>,
}

/// The band's outline: along the top left to right, back along the bottom.
fn band_outline(band: &[(f64, f64, f64)]) -> Vec<(f64, f64)> {
    let finite = || band.iter().filter(|b| b.1.is_finite() && b.2.is_finite());
    finite()
        .map(|&(x, _, hi)| (x, hi))
        .chain(finite().rev().map(|&(x, lo, _)| (x, lo)))
        .collect()
}

/// The consecutive runs of `n` items split into at most [`BUCKETS`] buckets.
fn buckets(n: usize) -> impl Iterator<Item = std::ops::Range<usize>> {
    let size = n.div_ceil(BUCKETS).max(1);
    (0..n).step_by(size).map(move |a| a..(a + size).min(n))
}

/// `points` (in x order) as at most [`MAX_POINTS`]: unchanged when short, else each bucket's
/// lowest and highest finite point, in x order (a NaN, an episode no run reached, is skipped).
pub fn thin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if points.len() <= MAX_POINTS {
        return points.to_vec();
    }
    let mut out = Vec::with_capacity(MAX_POINTS);
    for r in buckets(points.len()) {
        let finite = points[r].iter().filter(|p| p.1.is_finite());
        let lo = finite.clone().min_by(|a, b| a.1.total_cmp(&b.1));
        let hi = finite.max_by(|a, b| a.1.total_cmp(&b.1));
        if let (Some(&lo), Some(&hi)) = (lo, hi) {
            let (first, second) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
            out.push(first);
            if second != first {
                out.push(second);
            }
        }
    }
    out
}

/// A band `(x, low, high)` as at most [`BUCKETS`] points: each bucket's widest extent (its
/// lowest low and highest high, at its first x), so the shaded area covers the original.
fn thin_band(band: &[(f64, f64, f64)]) -> Vec<(f64, f64, f64)> {
    if band.len() <= MAX_POINTS {
        return band.to_vec();
    }
    buckets(band.len())
        .filter_map(|r| {
            let finite = band[r]
                .iter()
                .filter(|b| b.1.is_finite() && b.2.is_finite());
            let x = finite.clone().next()?.0;
            let lo = finite.clone().map(|b| b.1).fold(f64::INFINITY, f64::min);
            let hi = finite.map(|b| b.2).fold(f64::NEG_INFINITY, f64::max);
            Some((x, lo, hi))
        })
        .collect()
}

fn bounds(series: &[Series]) -> (f64, f64, f64, f64) {
    let bands = series.iter().flat_map(|s| band_outline(&s.band));
    let pts = series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(bands)
        .filter(|p| p.1.is_finite())
        .collect::<Vec<_>>();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let pad = ((y1 - y0) * 0.05).max(1e-6);
    (x0, x1.max(x0 + 1e-9), y0 - pad, y1 + pad)
}

/// Where a chart's legend goes: where its curves leave room.
type Legend = SeriesLabelPosition;

/// The SVG text of one line chart.
fn line_chart(
    (title, x_label, y_label): (&str, &str, &str),
    legend: Legend,
    series: &[Series],
) -> Result<String, Error> {
    let mut svg = String::new();
    draw_line_chart(&mut svg, (title, x_label, y_label), legend, series)?;
    Ok(svg)
}

fn draw_line_chart(
    svg: &mut String,
    (title, x_label, y_label): (&str, &str, &str),
    legend: Legend,
    series: &[Series],
) -> Result<(), Error> {
    let root = SVGBackend::with_string(svg, (800, 500)).into_drawing_area();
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
        if !s.band.is_empty() {
            chart.draw_series(std::iter::once(Polygon::new(
                band_outline(&s.band),
                color.mix(0.15).filled(),
            )))?;
        }
    }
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

/// One series per scale factor; a success rate (`scale_pct`) is drawn in percent, its band
/// clipped to 0–100% (the binomial band of a rate near 0 or 1 would leave the range).
fn per_episode(report: &SweepReport, pick: Pick, scale_pct: bool) -> Vec<Series> {
    let k = if scale_pct { 100.0 } else { 1.0 };
    let clip = |v: f64| if scale_pct { v.clamp(0.0, 100.0) } else { v };
    report
        .results
        .iter()
        .map(|r| {
            let (mean, se) = (pick(&r.curves), pick(&r.curves_stderr));
            let x = |e: usize| (e + 1) as f64;
            let points: Vec<_> = mean
                .iter()
                .enumerate()
                .map(|(e, &v)| (x(e), v * k))
                .collect();
            let band: Vec<_> = mean
                .iter()
                .zip(se)
                .enumerate()
                .map(|(e, (&v, &se))| {
                    let (lo, hi) = ((v - 1.96 * se) * k, (v + 1.96 * se) * k);
                    (x(e), clip(lo), clip(hi))
                })
                .collect();
            Series {
                label: format!("s = {:.2}", r.scale),
                points: thin(&points),
                band: thin_band(&band),
            }
        })
        .collect()
}

/// Makes sure the figures can be written into `dir` before any training: creates it if missing
/// and writes (then removes) a probe file. A file where the directory should be, a directory
/// that cannot be created or one that is not writable is refused, naming `out`.
pub fn prepare(dir: &Path) -> Result<(), ConfigError> {
    let shown = crate::fmt::excerpt(&dir.display().to_string());
    let refuse = |why: String| ConfigError::invalid("out", format!("{shown}: {why}"));
    if dir.as_os_str().is_empty() {
        return Err(ConfigError::invalid(
            "out",
            "give a directory, e.g. figures",
        ));
    }
    if dir.exists() && !dir.is_dir() {
        return Err(refuse("is a file, not a directory".to_string()));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| refuse(format!("cannot create the directory ({e})")))?;
    let probe = dir.join(format!(".qsd-probe-{}", std::process::id()));
    let wrote = std::fs::File::create(&probe).and_then(|mut f| f.write_all(b"qsd"));
    let _ = std::fs::remove_file(&probe);
    wrote.map_err(|e| refuse(format!("cannot write into the directory ({e})")))
}

/// The figures of `report` as `(file name, SVG text)`: `reward.svg`, `success.svg`,
/// `distance.svg` and `normalised.svg`, each marked with the set id `set` (an XML comment
/// just inside the root element), ready to be written as one set with [`manifest`].
pub fn render_all(report: &SweepReport, set: &str) -> Result<Vec<(&'static str, String)>, Error> {
    let grid = &report.config.grid;
    // Just inside the root element, so the file still starts `<svg`.
    let mark = |mut svg: String| {
        let at = svg.find('>').map_or(0, |i| i + 1);
        svg.insert_str(
            at,
            &format!("\n<!-- qsd figures set {set} (see {MANIFEST}) -->"),
        );
        svg
    };
    let mut written = Vec::new();
    let distance = serde_json::to_value(report.config.distance).unwrap_or_default();
    let distance = distance.as_str().unwrap_or("euclidean");
    let success = report.config.success;
    let success_pick: Pick = match success {
        crate::success::Success::Terminated => |c| &c.success_rate,
        crate::success::Success::Clean => |c| &c.clean_success_rate,
    };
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
            format!("Success rate ({}), {grid} (Fig. 6)", success.name()),
            "success (%)".into(),
            success_pick,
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
        let labels = (title.as_str(), "episode", y.as_str());
        let svg = line_chart(labels, legend, &per_episode(report, pick, pct))?;
        written.push((file, mark(svg)));
    }
    let over_s = |f: fn(&crate::tables::Normalised) -> f64, label: &str| Series {
        label: label.to_string(),
        points: report
            .results
            .iter()
            .map(|r| (r.scale, f(&r.normalised)))
            .collect(),
        band: Vec::new(),
    };
    let normalised = [
        over_s(|n| n.total_distance, "total distance"),
        over_s(|n| n.min_distance, "minimum distance"),
        over_s(|n| n.episode_count, "distance ep."),
    ];
    let title = format!(
        "Normalised metrics, {grid} (Fig. 8): optimum s = {}, balanced s = {}",
        report.optimum_scale, report.balanced_scale
    );
    let labels = (title.as_str(), "scale factor s", "normalised value");
    let svg = line_chart(labels, Legend::LowerLeft, &normalised)?;
    written.push(("normalised.svg", mark(svg)));
    Ok(written)
}

/// The text of [`MANIFEST`] for the set `set` of `files`: what they show, so that a reader can
/// tell a whole set (every SVG's id is this one) from a mixed one.
pub fn manifest(report: &SweepReport, set: &str, files: &[&str]) -> String {
    let c = &report.config;
    let scales: Vec<f64> = report.results.iter().map(|r| r.scale).collect();
    let v = serde_json::json!({
        "set": set,
        "files": files,
        "grid": c.grid,
        "objects": c.objects,
        "algorithm": c.algorithm,
        "distance": c.distance,
        "episodes": c.episodes,
        "runs": c.runs,
        "seed": c.seed,
        "scales": scales,
    });
    crate::report::to_json(&v) + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("qsd-figures-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn prepare_creates_a_directory_and_refuses_a_file() {
        let dir = scratch("prepare");
        let nested = dir.join("a/b");
        assert_eq!(prepare(&nested), Ok(()));
        assert!(nested.is_dir());
        assert_eq!(
            std::fs::read_dir(&nested).unwrap().count(),
            0,
            "probe removed"
        );
        let file = dir.join("file.svg");
        std::fs::write(&file, "x").unwrap();
        let e = prepare(&file).unwrap_err();
        assert_eq!(e.field(), "out");
        assert!(e.to_string().ends_with("is a file, not a directory"), "{e}");
        let e = prepare(&file.join("under")).unwrap_err();
        assert!(e.to_string().contains("cannot create the directory"), "{e}");
        assert_eq!(prepare(Path::new("")).unwrap_err().field(), "out");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn long_curves_are_thinned_to_the_pixels_they_cover() {
        let short: Vec<(f64, f64)> = (0..100).map(|e| (e as f64, e as f64)).collect();
        assert_eq!(thin(&short), short);
        let long: Vec<(f64, f64)> = (0..100_000)
            .map(|e| (e as f64, if e == 54_321 { 9.0 } else { (e % 7) as f64 }))
            .collect();
        let thinned = thin(&long);
        assert!(thinned.len() <= MAX_POINTS, "{}", thinned.len());
        assert!(thinned.windows(2).all(|w| w[0].0 < w[1].0), "x order");
        assert!(thinned.contains(&(54_321.0, 9.0)), "a spike survives");
        let band: Vec<_> = long.iter().map(|&(x, y)| (x, y - 1.0, y + 1.0)).collect();
        let b = thin_band(&band);
        assert!(b.len() <= BUCKETS);
        assert!(b.iter().any(|t| t.2 == 10.0) && b.iter().all(|t| t.1 >= -1.0));
    }
}
