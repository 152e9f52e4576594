//! The paper's figures as SVG (plotters): average reward (Fig. 5), success rate (Fig. 6) and
//! average distance per step (Fig. 7), one line per scale factor with its 95% band over runs
//! shaded (±1.96 standard errors, `curves_stderr`); the normalised metrics against `s` (Fig. 8)
//! with a marker at every swept `s` and the picks marked (ours by the Fig. 8 rule, ours
//! balanced, [`crate::study::tradeoff`], and the paper's own, Section V); and, for the paper's layouts,
//! the reproduction figure (`reproduction`): Tables III–VI's maximum success, total and
//! minimum distance against `s`, ours with 95% intervals beside the published points.
//! Every title names the configuration. Native only: plotters' text measuring needs a DOM on
//! wasm, so the page draws its own charts (with the same palette, [`crate::study::palette`]).
//!
//! A chart is under 1000 pixels wide, so a curve of 100 000 episodes is drawn from at most
//! [`MAX_POINTS`] points ([`thin`]: each pixel-wide bucket keeps its lowest and highest value,
//! so the line covers the same pixels): a figure stays a few hundred kilobytes at any length,
//! and its memory is not the episodes' concern. The files are written as one set (the CLI's
//! `figures`): every SVG carries the set's id, and the manifest [`MANIFEST`] is written last.
//! The same report gives the same bytes (the set id aside).

mod chart;
mod legend;
mod reproduction;
#[cfg(test)]
mod tests;

use crate::error::ConfigError;
use crate::run::metrics::Curves;
use crate::run::report::SweepReport;
use crate::study::captions::{captions, Captions, Words};
use crate::study::palette;
use chart::{Figure, Marker, Panel, Series, Stroke, Vertical, XTicks};
use std::io::Write;
use std::path::Path;

/// A figure that could not be drawn.
pub type Error = Box<dyn std::error::Error>;

/// Picks one curve out of [`Curves`].
type Pick = fn(&Curves) -> &Vec<f64>;

/// The most points a line (or a band's edge) is drawn from.
pub const MAX_POINTS: usize = 2 * BUCKETS;

/// The buckets a long curve is thinned into: about one per pixel of the chart's width.
const BUCKETS: usize = 1000;

/// The file naming a set of figures, written after them: its id (also in every SVG), the
/// files and what they show. A figure whose id differs, or no manifest, is a mixed set.
pub const MANIFEST: &str = "figures.json";

/// The reproduction figure's file: written when the layout is the paper's ([`crate::study::paper::comparable`]).
pub const REPRODUCTION: &str = "reproduction.svg";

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

/// One series per scale factor; a success rate (`scale_pct`) is drawn in percent, its band
/// clipped to 0–100% (the binomial band of a rate near 0 or 1 would leave the range).
fn per_episode(report: &SweepReport, pick: Pick, scale_pct: bool) -> Vec<Series> {
    let k = if scale_pct { 100.0 } else { 1.0 };
    let clip = |v: f64| if scale_pct { v.clamp(0.0, 100.0) } else { v };
    report
        .results
        .iter()
        .enumerate()
        .map(|(i, r)| {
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
                colour: palette::series(i),
                points: thin(&points),
                band: thin_band(&band),
                errors: Vec::new(),
                marker: Marker::None,
                stroke: Stroke::Solid,
            }
        })
        .collect()
}

/// The picks Fig. 8 marks ([`crate::study::captions::marks`]), as vertical lines.
fn picks(report: &SweepReport) -> Vec<Vertical> {
    crate::study::captions::marks(report)
        .into_iter()
        .map(|m| Vertical {
            x: m.x,
            label: m.label,
            colour: m.colour,
            dashed: m.dashed,
        })
        .collect()
}

/// Fig. 8: the three normalised metrics against `s` ([`crate::study::captions::FIG8`]), a marker at
/// every swept `s`, the picks marked.
fn normalised(report: &SweepReport, words: &Words, lines: Vec<String>) -> Figure {
    let series = crate::study::captions::FIG8
        .iter()
        .map(|m| Series {
            label: m.label.to_string(),
            colour: m.colour,
            points: report
                .results
                .iter()
                .map(|r| (r.scale, (m.value)(&r.normalised)))
                .collect(),
            band: Vec::new(),
            errors: Vec::new(),
            marker: Marker::Dot,
            stroke: Stroke::Solid,
        })
        .collect();
    let scales: Vec<f64> = report.results.iter().map(|r| r.scale).collect();
    Figure {
        title: words.title.clone(),
        subtitle: lines,
        size: (1000, 600),
        panels: vec![Panel {
            heading: String::new(),
            x_label: words.x_label.clone(),
            y_label: words.y_label.clone(),
            x_ticks: XTicks::At(scales),
            y_range: Some((-0.05, 1.05)),
            series,
            verticals: picks(report),
        }],
    }
}

/// The figures of `report`, described, with the words of [`crate::study::captions`].
fn figures(report: &SweepReport) -> Vec<(&'static str, Figure)> {
    let c = &report.config;
    let scales: Vec<f64> = report.results.iter().map(|r| r.scale).collect();
    let Captions {
        lines,
        band_note,
        figures: words,
    } = captions(c, &scales);
    let mut banded = lines.clone();
    banded[1].push_str(band_note);
    let success_pick: Pick = match c.success {
        crate::task::success::Success::Terminated => |c| &c.success_rate,
        crate::task::success::Success::Clean => |c| &c.clean_success_rate,
    };
    let picks: [(Pick, bool); 3] = [
        (|c| &c.mean_reward, false),
        (success_pick, true),
        (|c| &c.mean_step_distance, false),
    ];
    let per_episode_figures = words.iter().zip(picks);
    let mut out: Vec<(&'static str, Figure)> = per_episode_figures
        .into_iter()
        .map(|(w, (pick, pct))| {
            let figure = Figure {
                title: w.title.clone(),
                subtitle: banded.clone(),
                size: (1000, 600),
                panels: vec![Panel {
                    heading: String::new(),
                    x_label: w.x_label.clone(),
                    y_label: w.y_label.clone(),
                    x_ticks: XTicks::Integers,
                    y_range: pct.then_some((0.0, 100.0)),
                    series: per_episode(report, pick, pct),
                    verticals: Vec::new(),
                }],
            };
            (w.file, figure)
        })
        .collect();
    out.push((words[3].file, normalised(report, &words[3], lines.clone())));
    if let Some(published) = crate::study::paper::comparable(c) {
        out.push((
            REPRODUCTION,
            reproduction::figure(report, &published, lines),
        ));
    }
    out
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
/// `distance.svg`, `normalised.svg` and, for the paper's layouts, [`REPRODUCTION`], each marked
/// with the set id `set` (an XML comment just inside the root element), ready to be written
/// as one set with [`manifest`].
pub fn render_all(report: &SweepReport, set: &str) -> Result<Vec<(&'static str, String)>, Error> {
    // Just inside the root element, so the file still starts `<svg`.
    let mark = |mut svg: String| {
        let at = svg.find('>').map_or(0, |i| i + 1);
        svg.insert_str(
            at,
            &format!("\n<!-- qsd figures set {set} (see {MANIFEST}) -->"),
        );
        svg
    };
    figures(report)
        .into_iter()
        .map(|(file, figure)| Ok((file, mark(chart::render(&figure)?.0))))
        .collect()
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
    crate::run::report::to_json(&v) + "\n"
}
