//! `qsd reproduce --format table|markdown`: per grid, Tables III/IV and V/VI with ours, the
//! paper's and the difference, the RMS row, the optimum `s` and the distance drop at the paper's
//! chosen `s`. Both formats come from one list of blocks (a line of prose, or a table of
//! cells), so they always say the same; markdown is the README's reproduction section.

use qsd::run::tables::TableRow;
use qsd::study::reproduce::{GridReproduction, Reproduction, RowPair};
use qsd::task::start::Start;

/// A piece of the report: a heading, a line of prose, or a table (a header and rows).
enum Block {
    Heading(String),
    Line(String),
    Table(Vec<String>, Vec<Vec<String>>),
}

/// A column of Tables III–VI: its name, decimals, and how to read it from a row.
struct Col {
    name: &'static str,
    decimals: usize,
    value: fn(&TableRow) -> f64,
}

const SUCCESS: [Col; 2] = [
    Col {
        name: "max success (%)",
        decimals: 1,
        value: |t| t.max_success_rate * 100.0,
    },
    Col {
        name: "success ep.",
        decimals: 0,
        value: |t| t.success_episode_count as f64,
    },
];

const DISTANCE: [Col; 3] = [
    Col {
        name: "total distance",
        decimals: 2,
        value: |t| t.total_distance,
    },
    Col {
        name: "min distance",
        decimals: 2,
        value: |t| t.min_distance,
    },
    Col {
        name: "distance ep.",
        decimals: 0,
        value: |t| t.distance_episode_count as f64,
    },
];

fn num(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$}")
}

/// One of the two tables: `s`, then ours / paper / diff per column, then the RMS row.
fn table(rows: &[RowPair], cols: &[Col], rms: &[f64]) -> Block {
    let mut header = vec!["s".to_string()];
    for c in cols {
        header.extend([format!("{} ours", c.name), "paper".into(), "diff".into()]);
    }
    let mut body: Vec<Vec<String>> = rows
        .iter()
        .map(|p| {
            let mut line = vec![num(p.scale, 2)];
            for c in cols {
                let (ours, theirs) = ((c.value)(&p.ours), (c.value)(&p.paper));
                let d = c.decimals;
                line.extend([
                    num(ours, d),
                    num(theirs, d),
                    format!("{:+.d$}", ours - theirs),
                ]);
            }
            line
        })
        .collect();
    let mut last = vec!["RMS".to_string()];
    for (c, r) in cols.iter().zip(rms) {
        last.extend([String::new(), String::new(), num(*r, c.decimals.max(1))]);
    }
    body.push(last);
    Block::Table(header, body)
}

fn start_words(start: Start) -> String {
    match start {
        Start::Free => "the first move of an episode free".into(),
        Start::Cell(c) => format!("the arm starting each episode over G{}", c + 1),
        Start::Stay => "each episode starting where the last ended".into(),
    }
}

fn pct(v: f64) -> String {
    format!("{:.2}%", v * 100.0)
}

fn grid_blocks(g: &GridReproduction) -> Vec<Block> {
    let c = &g.config;
    let preset = c.preset.as_deref().unwrap_or("custom");
    let mut out = vec![
        Block::Heading(format!("{}: `{preset}` against {}", c.grid, g.tables)),
        Block::Line(format!(
            "α {}, γ {}, ε {}, at most {} steps, {} episodes, {} runs, seed {}; success = {} (`--success {}`); {}; distance `{}` ({}).",
            c.alpha,
            c.gamma,
            c.epsilon,
            c.max_steps,
            c.episodes,
            c.runs,
            c.seed,
            c.success.words(),
            c.success.name(),
            start_words(c.start),
            c.distance.name(),
            c.distance.unit()
        )),
    ];
    let r = &g.rms;
    out.push(table(
        &g.rows,
        &SUCCESS,
        &[r.success_points, r.success_episode_count],
    ));
    out.push(table(
        &g.rows,
        &DISTANCE,
        &[r.total_distance, r.min_distance, r.distance_episode_count],
    ));
    let shape = if g.total_dips_then_rises {
        "dips and then rises with s, as the paper's does"
    } else {
        "does not dip and then rise with s, unlike the paper's"
    };
    out.push(Block::Line(format!(
        "Our total distance {shape}. Optimum s by the paper's Fig. 8 rule: ours {}, the paper's {}.",
        g.optimum_scale, g.paper_chosen_scale
    )));
    out.push(Block::Line(format!(
        "Distance drop at the paper's chosen s = {} against s = 0 (Q-learning), per candidate reading of \"average distance moved\":",
        g.paper_chosen_scale
    )));
    let rows = g
        .reductions
        .iter()
        .map(|d| {
            vec![
                d.quantity.to_string(),
                pct(d.ours),
                d.paper_tables.map_or("not printed".into(), pct),
            ]
        })
        .collect();
    out.push(Block::Table(
        vec![
            "quantity".into(),
            "ours".into(),
            "from the paper's tables".into(),
        ],
        rows,
    ));
    let nearest = g
        .reductions
        .iter()
        .find(|d| d.quantity == g.nearest_quantity)
        .map_or(0.0, |d| d.ours);
    out.push(Block::Line(format!(
        "The paper reports {}; ours nearest to it: {} ({}).",
        pct(g.headline_reduction),
        g.nearest_quantity,
        pct(nearest)
    )));
    out.push(Block::Line(figure_line(g)));
    out
}

/// Names the reproduction figure of these rows and the command that draws it: `qsd figures`
/// with this grid's preset, runs, episodes and seed (any other flag given here, given again).
fn figure_line(g: &GridReproduction) -> String {
    let c = &g.config;
    let grid = match &c.preset {
        Some(p) => format!("--preset {p}"),
        None => format!("--grid {}", c.grid),
    };
    format!(
        "Figure: `qsd figures {grid} --runs {} --episodes {} --seed {} --out figures` draws these rows as `figures/{}`: ours with 95% intervals beside the paper's published points.",
        c.runs,
        c.episodes,
        c.seed,
        qsd::study::figures::REPRODUCTION
    )
}

fn blocks(r: &Reproduction) -> Vec<Block> {
    r.grids.iter().flat_map(grid_blocks).collect()
}

/// Aligned plain text.
pub fn text(r: &Reproduction) -> String {
    let mut parts = Vec::new();
    for b in blocks(r) {
        parts.push(match b {
            Block::Heading(h) => format!("{h}\n{}", "=".repeat(h.chars().count())),
            Block::Line(l) => l,
            Block::Table(header, rows) => {
                let width = |i: usize| {
                    std::iter::once(&header)
                        .chain(&rows)
                        .map(|r| r[i].chars().count())
                        .max()
                        .unwrap_or(0)
                };
                let widths: Vec<usize> = (0..header.len()).map(width).collect();
                let line = |cells: &[String]| {
                    let parts: Vec<String> = cells
                        .iter()
                        .zip(&widths)
                        .map(|(c, w)| format!("{c:>w$}"))
                        .collect();
                    format!("  {}", parts.join("  "))
                };
                let mut lines = vec![line(&header)];
                lines.extend(rows.iter().map(|r| line(r)));
                lines.join("\n")
            }
        });
    }
    parts.join("\n\n") + "\n"
}

/// GitHub-flavoured markdown: the README's reproduction section.
pub fn markdown(r: &Reproduction) -> String {
    let mut parts = Vec::new();
    for b in blocks(r) {
        parts.push(match b {
            Block::Heading(h) => format!("### {h}"),
            Block::Line(l) => l,
            Block::Table(header, rows) => {
                let row = |cells: &[String]| format!("| {} |", cells.join(" | "));
                let rule = format!("|{}", "---:|".repeat(header.len()));
                let mut lines = vec![row(&header), rule];
                lines.extend(rows.iter().map(|r| row(r)));
                lines.join("\n")
            }
        });
    }
    parts.join("\n\n") + "\n"
}
