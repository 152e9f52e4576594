//! The painter: a [`Figure`] (a title, a line naming its configuration, one or more
//! [`Panel`]s) drawn as SVG with plotters. It knows nothing about experiments: `mod.rs` and
//! `reproduction.rs` describe what to draw, this draws it and reports where ([`Drawn`]).
//!
//! The look, for print: one colour-blind-safe palette ([`crate::study::palette`]); a light grid at
//! the labelled ticks only, no minor grid; ticks chosen here ([`ticks`]), so episodes are
//! whole numbers; 95% bands shaded under their lines; each legend in a corner of its plot that
//! covers no data, else beside the plot ([`super::legend`]). Every legend is drawn after all
//! the data, each behind an XML comment `<!-- legend x0 y0 x1 y1 -->`, so a reader of the SVG
//! text can tell the legend's marks from the data's.

use super::legend::{self, Obstacles, Rect};
use crate::study::palette::Colour;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::Error;
type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Coords = Cartesian2d<Ticked, Ticked>;

/// A linear axis ticked at values chosen here ([`ticks`]), not by plotters.
#[derive(Clone)]
struct Ticked {
    linear: RangedCoordf64,
    at: Vec<f64>,
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        // Bold points only: no light (minor) grid.
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.at.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

/// How a series marks its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Marker {
    /// None: a line only.
    None,
    /// A filled circle (ours).
    Dot,
    /// A hollow square (the paper's published values).
    Square,
}

/// How a series joins its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// No line (markers only).
    None,
}

/// One line of a panel.
pub(crate) struct Series {
    pub label: String,
    pub colour: Colour,
    pub points: Vec<(f64, f64)>,
    /// `(x, low, high)` shaded under the line (its 95% band); empty: none.
    pub band: Vec<(f64, f64, f64)>,
    /// `(x, low, high)` drawn as error bars (95% intervals); empty: none.
    pub errors: Vec<(f64, f64, f64)>,
    pub marker: Marker,
    pub stroke: Stroke,
}

/// A vertical line across a panel at `x` (a pick of `s`), named in the legend.
pub(crate) struct Vertical {
    pub x: f64,
    pub label: String,
    pub colour: Colour,
    pub dashed: bool,
}

/// How the x axis is ticked.
pub(crate) enum XTicks {
    /// Whole numbers only (episodes).
    Integers,
    /// At these values (the swept `s`), when their labels fit; else at round numbers.
    At(Vec<f64>),
}

/// One plot: its heading (empty: none), axes, series and marked picks.
pub(crate) struct Panel {
    pub heading: String,
    pub x_label: String,
    pub y_label: String,
    pub x_ticks: XTicks,
    /// A fixed y range (a rate in percent: 0–100); `None`: the data's, padded.
    pub y_range: Option<(f64, f64)>,
    pub series: Vec<Series>,
    pub verticals: Vec<Vertical>,
}

/// A whole figure.
pub(crate) struct Figure {
    pub title: String,
    /// Lines under the title: the configuration drawn, what the shading means.
    pub subtitle: Vec<String>,
    pub size: (u32, u32),
    pub panels: Vec<Panel>,
}

/// Where one panel was drawn, in the SVG's pixels (the tests read it beside the SVG text).
#[derive(Debug, Clone)]
#[cfg_attr(not(test), allow(dead_code))]
pub(crate) struct Drawn {
    pub plot: Rect,
    pub legend: Rect,
    /// `true` when the legend sits in a corner of the plot, `false` beside it.
    pub inside: bool,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    /// Each series' points, in pixels.
    pub points: Vec<Vec<(i32, i32)>>,
}

impl Drawn {
    /// The pixel of `(x, y)` by this panel's linear axes, rounded as plotters rounds.
    #[cfg(test)]
    pub fn pixel(&self, (x, y): (f64, f64)) -> (i32, i32) {
        let p = &self.plot;
        let fx = (x - self.x_range.0) / (self.x_range.1 - self.x_range.0);
        let fy = (y - self.y_range.0) / (self.y_range.1 - self.y_range.0);
        let px = p.x0 + (f64::from(p.x1 - p.x0) * fx + 1e-3).floor() as i32;
        let py = p.y1 + (f64::from(p.y0 - p.y1) * fy - 1e-3).ceil() as i32;
        (px, py)
    }
}

const FONT: &str = "sans-serif";
/// Plotters' text sizes; an SVG's `font-size` is the size / 1.24.
const TITLE_SIZE: f64 = 24.0;
const SUBTITLE_SIZE: f64 = 16.0;
const HEADING_SIZE: f64 = 19.0;
const TICK_SIZE: f64 = 16.0;
const AXIS_SIZE: f64 = 18.0;
const LEGEND_SIZE: f64 = 16.0;
/// A legend row's height and its swatch's width.
const ROW: i32 = 20;
const SWATCH: i32 = 26;
/// The legend's background: the only rectangle drawn at this opacity (see the module doc).
pub(crate) const LEGEND_OPACITY: f64 = 0.92;
const GRID: RGBAColor = RGBAColor(0, 0, 0, 0.09);
const AXIS: RGBAColor = RGBAColor(0, 0, 0, 0.55);
const INK: RGBColor = RGBColor(0x1f, 0x29, 0x33);
/// Markers' radius and the error bars' cap half-width.
pub(crate) const MARK: i32 = 4;
pub(crate) const SQUARE: i32 = 5;

fn rgb(c: Colour) -> RGBColor {
    RGBColor(c.r, c.g, c.b)
}

/// A width estimate of `text` at plotters size `size`, taking `em` ems a letter: sans-serif's
/// digits are 0.56 em wide, its letters average about 0.5 (plotters' own guess, 0.57 em of
/// the size per byte, counts `×` and `—` as two or three letters).
fn text_width(text: &str, size: f64, em: f64) -> i32 {
    (text.chars().count() as f64 * size / 1.24 * em).ceil() as i32
}

/// Digits' width (tick labels).
const DIGIT_EM: f64 = 0.56;
/// Words' width (legends).
const WORD_EM: f64 = 0.5;

/// Round ticks covering `lo..=hi`, about `want` of them, and the decimals their labels need.
/// `whole`: steps of at least 1 (episodes).
pub(crate) fn ticks(lo: f64, hi: f64, want: usize, whole: bool) -> (Vec<f64>, usize) {
    let span = (hi - lo).max(1e-12);
    let raw = span / want.max(1) as f64;
    let mag = 10f64.powi(raw.log10().floor() as i32);
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * mag);
    let step = if whole { step.max(1.0).round() } else { step };
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    let values: Vec<f64> = (first..=last).map(|k| k as f64 * step).collect();
    let decimals = if whole {
        0
    } else {
        (-step.log10().floor()).max(0.0) as usize
    };
    if values.is_empty() {
        return (vec![lo], decimals);
    }
    (values, decimals)
}

/// `v` with `decimals` decimals; never `-0`.
fn label(v: f64, decimals: usize) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// The data's extent: every point, band and error bar; padded 5% in y, and 4% in x on an
/// axis of `s`.
fn bounds(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for s in &panel.series {
        for &(x, y) in &s.points {
            xs.push(x);
            ys.push(y);
        }
        for &(x, lo, hi) in s.band.iter().chain(&s.errors) {
            xs.push(x);
            ys.extend([lo, hi]);
        }
    }
    xs.extend(panel.verticals.iter().map(|v| v.x));
    let span = |v: &[f64]| {
        let v = v.iter().copied().filter(|v| v.is_finite());
        v.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)))
    };
    let (x0, x1) = span(&xs);
    let (x0, x1) = if x0 > x1 { (0.0, 1.0) } else { (x0, x1) };
    // Markers at the first and last `s` are drawn whole, not cut by the plot's edge.
    let pad = match panel.x_ticks {
        XTicks::At(_) => ((x1 - x0) * 0.04).max(1e-3),
        XTicks::Integers => 0.0,
    };
    let (x0, x1) = (x0 - pad, x1 + pad);
    let y = panel.y_range.unwrap_or_else(|| {
        let (y0, y1) = span(&ys);
        let (y0, y1) = if y0 > y1 { (0.0, 1.0) } else { (y0, y1) };
        let pad = ((y1 - y0) * 0.05).max(1e-6);
        (y0 - pad, y1 + pad)
    });
    ((x0, x1.max(x0 + 1e-9)), y)
}

/// A legend's rows: `(label, what its swatch shows)`.
enum Swatch<'a> {
    Series(&'a Series),
    Vertical(&'a Vertical),
}

fn rows(panel: &Panel) -> Vec<(&str, Swatch<'_>)> {
    let series = panel
        .series
        .iter()
        .map(|s| (s.label.as_str(), Swatch::Series(s)));
    let picks = panel
        .verticals
        .iter()
        .map(|v| (v.label.as_str(), Swatch::Vertical(v)));
    series.chain(picks).collect()
}

fn legend_size(panel: &Panel) -> (i32, i32) {
    let rows = rows(panel);
    let text = rows
        .iter()
        .map(|(l, _)| text_width(l, LEGEND_SIZE, WORD_EM))
        .max()
        .unwrap_or(0);
    (SWATCH + text + 24, rows.len() as i32 * ROW + 10)
}

fn build<'a, 'b>(
    area: &'a Area<'b>,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    xt: &[f64],
    yt: &[f64],
) -> Result<ChartContext<'a, SVGBackend<'b>, Coords>, Error> {
    let chart = ChartBuilder::on(area)
        .margin(8)
        .margin_right(24)
        .x_label_area_size(58)
        .y_label_area_size(78)
        .build_cartesian_2d(
            Ticked {
                linear: (x0..x1).into(),
                at: xt.to_vec(),
            },
            Ticked {
                linear: (y0..y1).into(),
                at: yt.to_vec(),
            },
        )?;
    Ok(chart)
}

fn plot_rect(chart: &ChartContext<'_, SVGBackend<'_>, Coords>) -> Rect {
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    Rect {
        x0: xs.start,
        y0: ys.start,
        x1: xs.end - 1,
        y1: ys.end - 1,
    }
}

/// Everything a legend must not cover, in pixels.
fn obstacles(chart: &ChartContext<'_, SVGBackend<'_>, Coords>, panel: &Panel) -> Obstacles {
    let px = |p: (f64, f64)| chart.backend_coord(&p);
    let plot = plot_rect(chart);
    let mut o = Obstacles::default();
    for s in &panel.series {
        let line: Vec<_> = s
            .points
            .iter()
            .filter(|p| p.1.is_finite())
            .map(|&p| px(p))
            .collect();
        if s.stroke != Stroke::None {
            o.polyline(&line);
        }
        if s.marker != Marker::None {
            let r = MARK.max(SQUARE) + 1;
            o.boxes.extend(
                line.iter()
                    .map(|&(x, y)| Rect::at(x - r, y - r, 2 * r, 2 * r)),
            );
        }
        for &(x, lo, hi) in s.band.iter().chain(&s.errors) {
            if lo.is_finite() && hi.is_finite() {
                o.segments.push((px((x, lo)), px((x, hi))));
            }
        }
        let edge = |f: fn(&(f64, f64, f64)) -> f64| -> Vec<(i32, i32)> {
            s.band
                .iter()
                .filter(|b| f(b).is_finite())
                .map(|b| px((b.0, f(b))))
                .collect()
        };
        o.polyline(&edge(|b| b.1));
        o.polyline(&edge(|b| b.2));
    }
    for v in &panel.verticals {
        let x = px((v.x, 0.0)).0;
        o.segments.push(((x, plot.y0), (x, plot.y1)));
    }
    o
}

/// A panel's ticks and their labels' decimals.
struct Ticks {
    x: Vec<f64>,
    x_decimals: usize,
    /// The x ticks whose labels are drawn (the others are too close to a neighbour's).
    x_labelled: Vec<f64>,
    y: Vec<f64>,
    y_decimals: usize,
}

/// The ticks of a panel's axes for a plot about `width` pixels wide. An axis of swept `s` is
/// ticked (and gridded) at every `s`, labelled from the left wherever a label fits.
fn axes_ticks(panel: &Panel, x: (f64, f64), y: (f64, f64), width: u32) -> Ticks {
    let (xt, xd) = match &panel.x_ticks {
        XTicks::Integers => ticks(x.0, x.1, 8, true),
        XTicks::At(values) => {
            let mut v = values.clone();
            v.sort_by(f64::total_cmp);
            v.dedup();
            (v, 2)
        }
    };
    let per_unit = f64::from(width) / (x.1 - x.0);
    let mut x_labelled: Vec<f64> = Vec::new();
    for &t in &xt {
        let room = |a: f64| {
            let need = (text_width(&label(a, xd), TICK_SIZE, DIGIT_EM)
                + text_width(&label(t, xd), TICK_SIZE, DIGIT_EM))
                / 2;
            (t - a) * per_unit >= f64::from(need + 6)
        };
        if x_labelled.last().is_none_or(|&a| room(a)) {
            x_labelled.push(t);
        }
    }
    let (yt, yd) = ticks(y.0, y.1, 6, false);
    Ticks {
        x: xt,
        x_decimals: xd,
        x_labelled,
        y: yt,
        y_decimals: yd,
    }
}

/// The width the axes' labels and margins take from a panel (see [`build`]).
const CHROME: u32 = 78 + 8 + 24;

/// Draws one panel's heading, axes, grid and data into `area` and says where; its legend's box
/// is decided here (a free corner, else the right of `area` is kept for it) and drawn later.
fn draw_panel(area: &Area<'_>, panel: &Panel) -> Result<Drawn, Error> {
    let area = if panel.heading.is_empty() {
        area.clone()
    } else {
        let (head, rest) = area.split_vertically(34);
        let (w, _) = head.dim_in_pixel();
        let style = TextStyle::from((FONT, HEADING_SIZE).into_font())
            .color(&INK)
            .pos(Pos::new(HPos::Center, VPos::Center));
        head.draw(&Text::new(panel.heading.clone(), (w as i32 / 2, 18), style))?;
        rest
    };
    let (x, y) = bounds(panel);
    let size = legend_size(panel);
    let (w, _) = area.dim_in_pixel();
    let corner = {
        let t = axes_ticks(panel, x, y, w.saturating_sub(CHROME));
        let chart = build(&area, x, y, &t.x, &t.y)?;
        legend::corner(plot_rect(&chart), size, &obstacles(&chart, panel))
    };
    let narrowed;
    let target = match corner {
        Some(_) => &area,
        None => {
            let keep = (size.0 + legend::INSET) as u32;
            narrowed = area.split_horizontally(w.saturating_sub(keep).max(w / 2)).0;
            &narrowed
        }
    };
    let t = axes_ticks(panel, x, y, target.dim_in_pixel().0.saturating_sub(CHROME));
    let mut chart = build(target, x, y, &t.x, &t.y)?;
    let plot = plot_rect(&chart);
    let legend = corner.unwrap_or(Rect::at(plot.x1 + legend::INSET, plot.y0, size.0, size.1));
    paint(&mut chart, panel, &t, y)?;
    let points = panel
        .series
        .iter()
        .map(|s| {
            s.points
                .iter()
                .filter(|p| p.1.is_finite())
                .map(|p| chart.backend_coord(p))
                .collect()
        })
        .collect();
    Ok(Drawn {
        plot,
        legend,
        inside: corner.is_some(),
        x_range: x,
        y_range: y,
        points,
    })
}

/// The grid, the axes and the data of one panel: bands, then picks, then lines, error bars
/// and markers (the data over the annotations).
fn paint(
    chart: &mut ChartContext<'_, SVGBackend<'_>, Coords>,
    panel: &Panel,
    t: &Ticks,
    (y0, y1): (f64, f64),
) -> Result<(), Error> {
    let xf = |v: &f64| {
        if t.x_labelled.contains(v) {
            label(*v, t.x_decimals)
        } else {
            String::new()
        }
    };
    let yf = |v: &f64| label(*v, t.y_decimals);
    chart
        .configure_mesh()
        .bold_line_style(GRID)
        .light_line_style(TRANSPARENT)
        .axis_style(AXIS)
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style((FONT, TICK_SIZE).into_font().color(&INK))
        .axis_desc_style((FONT, AXIS_SIZE).into_font().color(&INK))
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .draw()?;
    for s in &panel.series {
        let outline = band_outline(&s.band);
        if !outline.is_empty() {
            let fill = rgb(s.colour).mix(0.16).filled();
            chart.draw_series(std::iter::once(Polygon::new(outline, fill)))?;
        }
    }
    for v in &panel.verticals {
        let style = rgb(v.colour).stroke_width(2);
        let ends = vec![(v.x, y0), (v.x, y1)];
        if v.dashed {
            chart.draw_series(DashedLineSeries::new(ends, 7, 5, style))?;
        } else {
            chart.draw_series(LineSeries::new(ends, style))?;
        }
    }
    for s in &panel.series {
        let c = rgb(s.colour);
        let line = s.points.iter().copied().filter(|p| p.1.is_finite());
        match s.stroke {
            Stroke::Solid => {
                chart.draw_series(LineSeries::new(line, c.stroke_width(2)))?;
            }
            Stroke::Dashed => {
                chart.draw_series(DashedLineSeries::new(line, 8, 5, c.stroke_width(2)))?;
            }
            Stroke::None => {}
        }
        for &(x, lo, hi) in &s.errors {
            let bar = PathElement::new(vec![(x, lo), (x, hi)], c.stroke_width(2));
            chart.draw_series(std::iter::once(bar))?;
            let caps = [lo, hi].map(|end| {
                EmptyElement::at((x, end))
                    + PathElement::new(vec![(-MARK, 0), (MARK, 0)], c.stroke_width(2))
            });
            chart.draw_series(caps)?;
        }
        let pts = s.points.iter().copied().filter(|p| p.1.is_finite());
        match s.marker {
            Marker::Dot => {
                chart.draw_series(pts.map(|p| Circle::new(p, MARK, c.filled())))?;
            }
            Marker::Square => {
                chart.draw_series(pts.map(|p| {
                    EmptyElement::at(p)
                        + Rectangle::new(
                            [(-SQUARE, -SQUARE), (SQUARE, SQUARE)],
                            ShapeStyle::from(&WHITE).filled(),
                        )
                        + Rectangle::new([(-SQUARE, -SQUARE), (SQUARE, SQUARE)], c.stroke_width(2))
                }))?;
            }
            Marker::None => {}
        }
    }
    Ok(())
}

/// The band's outline: along the top left to right, back along the bottom (a NaN, an episode
/// no run reached, is left out).
pub(crate) fn band_outline(band: &[(f64, f64, f64)]) -> Vec<(f64, f64)> {
    let finite = || band.iter().filter(|b| b.1.is_finite() && b.2.is_finite());
    finite()
        .map(|&(x, _, hi)| (x, hi))
        .chain(finite().rev().map(|&(x, lo, _)| (x, lo)))
        .collect()
}

/// Draws one legend on `root` at `r`, behind its comment marker's place (see the module doc).
fn draw_legend(root: &Area<'_>, r: Rect, panel: &Panel) -> Result<(), Error> {
    let bg = Rectangle::new(
        [(r.x0, r.y0), (r.x1, r.y1)],
        WHITE.mix(LEGEND_OPACITY).filled(),
    );
    root.draw(&bg)?;
    root.draw(&Rectangle::new(
        [(r.x0, r.y0), (r.x1, r.y1)],
        AXIS.stroke_width(1),
    ))?;
    let text = TextStyle::from((FONT, LEGEND_SIZE).into_font())
        .color(&INK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (name, swatch)) in rows(panel).into_iter().enumerate() {
        let cy = r.y0 + 5 + ROW / 2 + i as i32 * ROW;
        let (sx0, sx1) = (r.x0 + 8, r.x0 + 8 + SWATCH);
        let mid = (sx0 + sx1) / 2;
        match swatch {
            Swatch::Series(s) => {
                let c = rgb(s.colour);
                if !s.band.is_empty() {
                    let band = Rectangle::new([(sx0, cy - 6), (sx1, cy + 6)], c.mix(0.16).filled());
                    root.draw(&band)?;
                }
                match s.stroke {
                    Stroke::Solid => {
                        root.draw(&Rectangle::new([(sx0, cy - 1), (sx1, cy + 1)], c.filled()))?
                    }
                    Stroke::Dashed => {
                        for (a, b) in [(sx0, sx0 + 9), (sx1 - 9, sx1)] {
                            root.draw(&Rectangle::new([(a, cy - 1), (b, cy + 1)], c.filled()))?;
                        }
                    }
                    Stroke::None => {}
                }
                if !s.errors.is_empty() {
                    root.draw(&Rectangle::new(
                        [(mid - 1, cy - 7), (mid + 1, cy + 7)],
                        c.filled(),
                    ))?;
                }
                match s.marker {
                    Marker::Dot => root.draw(&Circle::new((mid, cy), MARK, c.filled()))?,
                    Marker::Square => {
                        let sq = [(mid - SQUARE, cy - SQUARE), (mid + SQUARE, cy + SQUARE)];
                        root.draw(&Rectangle::new(sq, WHITE.filled()))?;
                        root.draw(&Rectangle::new(sq, c.stroke_width(2)))?;
                    }
                    Marker::None => {}
                }
            }
            Swatch::Vertical(v) => {
                let c = rgb(v.colour);
                let bits: &[(i32, i32)] = if v.dashed {
                    &[(-8, -3), (2, 7)]
                } else {
                    &[(-8, 7)]
                };
                for &(a, b) in bits {
                    root.draw(&Rectangle::new(
                        [(mid - 1, cy + a), (mid + 1, cy + b)],
                        c.filled(),
                    ))?;
                }
            }
        }
        root.draw(&Text::new(name.to_string(), (sx1 + 8, cy), text.clone()))?;
    }
    Ok(())
}

/// The SVG text of `fig`, and where each panel was drawn.
pub(crate) fn render(fig: &Figure) -> Result<(String, Vec<Drawn>), Error> {
    let mut svg = String::new();
    let drawn = {
        let root = SVGBackend::with_string(&mut svg, fig.size).into_drawing_area();
        root.fill(&WHITE)?;
        let centre = |size: f64| {
            TextStyle::from((FONT, size).into_font())
                .color(&INK)
                .pos(Pos::new(HPos::Center, VPos::Center))
        };
        let mid = fig.size.0 as i32 / 2;
        root.draw(&Text::new(fig.title.clone(), (mid, 22), centre(TITLE_SIZE)))?;
        for (i, line) in fig.subtitle.iter().enumerate() {
            let y = 48 + 19 * i as i32;
            root.draw(&Text::new(line.clone(), (mid, y), centre(SUBTITLE_SIZE)))?;
        }
        let top = 40 + 19 * fig.subtitle.len() as u32 + 8;
        let (_, body) = root.split_vertically(top);
        let areas = body.split_evenly((1, fig.panels.len().max(1)));
        let mut drawn = Vec::new();
        for (area, panel) in areas.iter().zip(&fig.panels) {
            drawn.push(draw_panel(area, panel)?);
        }
        for (d, panel) in drawn.iter().zip(&fig.panels) {
            draw_legend(&root, d.legend, panel)?;
        }
        root.present()?;
        drawn
    };
    Ok((mark_legends(svg, &drawn), drawn))
}

/// Puts `<!-- legend x0 y0 x1 y1 -->` before each legend's background rectangle.
fn mark_legends(mut svg: String, drawn: &[Drawn]) -> String {
    let mut from = 0;
    for d in drawn {
        let r = d.legend;
        let head = format!("<rect x=\"{}\" y=\"{}\"", r.x0, r.y0);
        let Some(at) = svg[from..].find(&head).map(|i| i + from) else {
            continue;
        };
        let note = format!("<!-- legend {} {} {} {} -->\n", r.x0, r.y0, r.x1, r.y1);
        svg.insert_str(at, &note);
        from = at + note.len() + head.len();
    }
    svg
}
