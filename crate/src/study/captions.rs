//! The words of the figures, kept once for the CLI's SVGs ([`crate::study::figures`], cli only) and the
//! page's exported PNG/SVG (through the wasm binding `figure_words`): each figure's title naming
//! its configuration, the two lines under it, the axis labels with their units, and Fig. 8's
//! marked picks (ours by the Fig. 8 rule, ours balanced, [`crate::study::tradeoff`]; the paper's,
//! Section V). No drawing here, so it compiles for wasm too.

use crate::config::Config;
use crate::run::report::SweepReport;
use crate::study::palette::{self, Colour};
use serde::Serialize;

/// What a figure's 95% band means, appended to the second line of Figs. 5–7.
pub const BAND_NOTE: &str = " · shaded: 95% interval of the mean over runs";

/// One figure's words.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Words {
    /// The CLI's file name (`reward.svg`, …).
    pub file: &'static str,
    /// The title: the paper's figure number, what it shows and the grid.
    pub title: String,
    /// The x axis label.
    pub x_label: String,
    /// The y axis label, with its unit.
    pub y_label: String,
}

/// The words of every figure of one configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Captions {
    /// The lines under each title naming the configuration ([`config_lines`]).
    pub lines: Vec<String>,
    /// What the shading of Figs. 5–7 means, appended to their second line ([`BAND_NOTE`]).
    pub band_note: &'static str,
    /// Figs. 5, 6, 7 (per episode, banded) and Fig. 8 (against `s`), in that order.
    pub figures: Vec<Words>,
}

/// A pick of `s` marked on Fig. 8: a vertical line and its legend row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mark {
    /// The `s` picked.
    pub x: f64,
    /// Its legend row, e.g. "Fig. 8 rule (ours): s = 0.10".
    pub label: String,
    /// Its colour.
    pub colour: Colour,
    /// Dashed (the paper's pick) or solid (ours).
    pub dashed: bool,
}

/// `3x3` as the paper writes it, `3×3`.
pub fn grid_name(grid: &str) -> String {
    grid.replace('x', "×")
}

/// `s` as the paper's tables print it: `0`, `0.04`, `0.1`.
pub fn s_text(s: f64) -> String {
    format!("{s}")
}

/// The lines under a figure's title naming its configuration: the grid and its objects, the
/// rule, the scale factors, runs, episodes and seed; then the learning parameters, the step
/// limit, the success definition and the distance model.
pub fn config_lines(c: &Config, scales: &[f64]) -> Vec<String> {
    let objects: Vec<String> = c.objects.iter().map(|o| format!("G{}", o + 1)).collect();
    let objects = if objects.is_empty() {
        "no objects".to_string()
    } else {
        format!("objects {}", objects.join(", "))
    };
    let s: Vec<String> = scales.iter().map(|&s| s_text(s)).collect();
    vec![
        format!(
            "{} ({objects}) · rule {} ({}) · s = {} · {} runs × {} episodes · seed {}",
            grid_name(&c.grid),
            c.algorithm.name(),
            crate::config::schema::algorithm_label(c.algorithm),
            s.join(", "),
            c.runs,
            c.episodes,
            c.seed
        ),
        format!(
            "α {}, γ {}, ε {} · at most {} steps · success: {} · distance: {} ({})",
            c.alpha,
            c.gamma,
            c.epsilon,
            c.max_steps,
            c.success.name(),
            c.distance.name(),
            c.distance.unit()
        ),
    ]
}

/// The words of Figs. 5–8 for `c` swept over `scales`.
pub fn captions(c: &Config, scales: &[f64]) -> Captions {
    let grid = grid_name(&c.grid);
    let unit = c.distance.unit();
    let words = |file, title: String, x_label: &str, y_label: String| Words {
        file,
        title,
        x_label: x_label.to_string(),
        y_label,
    };
    Captions {
        lines: config_lines(c, scales),
        band_note: BAND_NOTE,
        figures: vec![
            words(
                "reward.svg",
                format!("Fig. 5 — Average reward per episode, {grid}"),
                "episode",
                "average reward (Eq. 2, summed over the episode)".into(),
            ),
            words(
                "success.svg",
                format!("Fig. 6 — Success rate ({}), {grid}", c.success.name()),
                "episode",
                "success rate (% of runs)".into(),
            ),
            words(
                "distance.svg",
                format!("Fig. 7 — Average distance per step, {grid}"),
                "episode",
                format!("distance per step ({unit})"),
            ),
            words(
                "normalised.svg",
                format!("Fig. 8 — Normalised distance metrics against s, {grid}"),
                "scale factor s (Eq. 3)",
                "normalised value (0 = least over s, 1 = most)".into(),
            ),
        ],
    }
}

/// The picks Fig. 8 marks: ours by the Fig. 8 rule, ours balanced, and the paper's (Section V)
/// when the layout is the paper's; picks at one `s` share one line, their names joined.
pub fn marks(report: &SweepReport) -> Vec<Mark> {
    let mut all = vec![
        (
            report.optimum_scale,
            "Fig. 8 rule (ours)",
            palette::REDDISH_PURPLE,
            false,
        ),
        (
            report.balanced_scale,
            "balanced (ours)",
            palette::BLUISH_GREEN,
            false,
        ),
    ];
    if let Some(p) = crate::study::paper::comparable(&report.config) {
        all.push((p.chosen_scale, "paper's pick", palette::ORANGE, true));
    }
    let mut out: Vec<(f64, Vec<&str>, Colour, bool)> = Vec::new();
    for (x, name, colour, dashed) in all {
        match out.iter_mut().find(|v| v.0 == x) {
            Some(v) => v.1.push(name),
            None => out.push((x, vec![name], colour, dashed)),
        }
    }
    out.into_iter()
        .map(|(x, names, colour, dashed)| Mark {
            x,
            label: format!("{}: s = {x:.2}", names.join(" = "))
                .replace(" (ours) = balanced (ours)", " = balanced (ours)"),
            colour,
            dashed,
        })
        .collect()
}

/// One of Fig. 8's three curves: its name in [`crate::run::tables::Normalised`], its legend row
/// and its colour (the paper's black, blue and red, in the palette).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Metric {
    /// The field of [`crate::run::tables::Normalised`].
    pub key: &'static str,
    /// The legend row.
    pub label: &'static str,
    /// Its colour.
    pub colour: Colour,
    /// Reads it from a row of normalised metrics.
    #[serde(skip)]
    pub value: fn(&crate::run::tables::Normalised) -> f64,
}

/// Fig. 8's curves, in drawing order.
pub const FIG8: [Metric; 3] = [
    Metric {
        key: "total_distance",
        value: |n| n.total_distance,
        label: "total distance",
        colour: palette::BLACK,
    },
    Metric {
        key: "min_distance",
        value: |n| n.min_distance,
        label: "minimum distance",
        colour: palette::BLUE,
    },
    Metric {
        key: "episode_count",
        value: |n| n.episode_count,
        label: "distance episode count",
        colour: palette::VERMILLION,
    },
];
