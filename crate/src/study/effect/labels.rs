//! Names for A and B: the settings in which their configurations differ, each written in the
//! project's vocabulary (`s = 0.20`, `qsd`, `4x4`, `α = 0.5`, `max-steps 13`), so a sentence says
//! what was changed. `preset` is informational and never named.

use super::Side;
use crate::config::Config;
use crate::fmt::show_number;
use crate::task::layout::Layout;
use crate::task::start::Start;

/// One setting that differs between A and B, with its value in each, as a label writes it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Differ {
    /// The CLI flag (and URL key).
    pub flag: &'static str,
    /// A's value in words.
    pub a: String,
    /// B's value in words.
    pub b: String,
}

/// The scale factor as the page writes it, `s = 0.20`: two decimals, or every digit it has
/// when two would round it (`s = 0.125`).
pub(super) fn scale(s: f64) -> String {
    let two = format!("{s:.2}");
    if two.parse::<f64>() == Ok(s) {
        format!("s = {two}")
    } else {
        format!("s = {}", show_number(s))
    }
}

/// Object cells by the paper's names, `objects G6, G7`, or `no objects`.
fn objects(cells: &[usize]) -> String {
    if cells.is_empty() {
        return "no objects".into();
    }
    let names: Vec<String> = cells.iter().map(|g| format!("G{}", g + 1)).collect();
    format!("objects {}", names.join(", "))
}

fn start(s: Start) -> String {
    match s {
        Start::Cell(c) => format!("start G{}", c + 1),
        Start::Free | Start::Stay => format!("start {}", s.text()),
    }
}

/// Whether `c`'s objects are the paper's for its grid (or none on a grid the paper did not
/// use): then a differing grid says it all, and the objects need no words of their own.
fn paper_objects(c: &Config) -> bool {
    Layout::parse_grid(&c.grid).is_ok_and(|(r, k)| Layout::paper_objects(r, k) == c.objects)
}

/// The settings in which `a` and `b` differ, most telling first: `s`, the rule, the distance
/// model, the table, then the rest in the schema's order.
pub(super) fn differences(a: &Config, b: &Config) -> Vec<Differ> {
    type Words = fn(&Config) -> String;
    let table: [(&'static str, Words); 19] = [
        ("scale", |c| scale(c.scale)),
        ("algorithm", |c| c.algorithm.name().into()),
        ("distance", |c| format!("distance {}", c.distance.name())),
        ("grid", |c| c.grid.clone()),
        ("objects", |c| objects(&c.objects)),
        ("start", |c| start(c.start)),
        ("success", |c| format!("success {}", c.success.name())),
        ("alpha", |c| format!("α = {}", show_number(c.alpha))),
        ("gamma", |c| format!("γ = {}", show_number(c.gamma))),
        ("epsilon", |c| format!("ε = {}", show_number(c.epsilon))),
        ("epsilon-decay", |c| {
            format!("ε decay {}", show_number(c.epsilon_decay))
        }),
        ("epsilon-min", |c| {
            format!("ε min {}", show_number(c.epsilon_min))
        }),
        ("max-steps", |c| format!("max-steps {}", c.max_steps)),
        ("episodes", |c| format!("episodes {}", c.episodes)),
        ("runs", |c| format!("runs {}", c.runs)),
        ("seed", |c| format!("seed {}", c.seed)),
        ("reward-clean", |c| {
            format!("reward-clean {}", show_number(c.reward_clean))
        }),
        ("reward-object", |c| {
            format!("reward-object {}", show_number(c.reward_object))
        }),
        ("reward-repeat", |c| {
            format!("reward-repeat {}", show_number(c.reward_repeat))
        }),
    ];
    let grids_differ = a.grid != b.grid;
    table
        .into_iter()
        .filter(|(flag, _)| {
            !(*flag == "objects" && grids_differ && paper_objects(a) && paper_objects(b))
        })
        .map(|(flag, words)| Differ {
            flag,
            a: words(a),
            b: words(b),
        })
        .filter(|d| d.a != d.b)
        .collect()
}

/// A side's label: its values of the differing settings, or `A` / `B` when none differ.
pub(super) fn label(differ: &[Differ], side: Side) -> String {
    if differ.is_empty() {
        return match side {
            Side::A => "A".into(),
            Side::B => "B".into(),
        };
    }
    let words: Vec<&str> = differ
        .iter()
        .map(|d| match side {
            Side::A => d.a.as_str(),
            Side::B => d.b.as_str(),
        })
        .collect();
    words.join(", ")
}
