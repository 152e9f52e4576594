//! `qsd sweep --format table`: Tables III–VI with the paper's published value beside ours and
//! the difference (for the paper's layouts, [`qsd::study::paper`]), Fig. 8's normalised values, and both
//! picks of `s` with a warning when a pick is at the edge of the swept list.
//!
//! Column names are those of `qsd sweep --help`'s rules, each with its unit.

use qsd::run::report::{ScaleResult, SweepReport};
use qsd::run::tables::TableRow;
use std::fmt::Write as _;

/// One column of Tables III–VI: its name, unit, decimals and how to read it from a row.
struct Column {
    name: &'static str,
    unit: String,
    decimals: usize,
    value: fn(&TableRow) -> f64,
}

fn columns(unit: &str) -> (Vec<Column>, Vec<Column>) {
    let col = |name, unit: &str, decimals, value| Column {
        name,
        unit: unit.to_string(),
        decimals,
        value,
    };
    let success = vec![
        col("max success", "%", 1, |t| t.max_success_rate * 100.0),
        col("success ep.", "episode", 0, |t| {
            t.success_episode_count as f64
        }),
    ];
    let distance = vec![
        col("total distance", unit, 2, |t| t.total_distance),
        col("min distance", unit, 2, |t| t.min_distance),
        col("distance ep.", "episode", 0, |t| {
            t.distance_episode_count as f64
        }),
    ];
    (success, distance)
}

/// Width of one value; with the paper, each column is three: ours, paper, diff.
const W: usize = 8;

/// Width of a column without the paper beside it: room for its name.
const ALONE: usize = 15;

/// One of the two tables (III/IV or V/VI): a header of names and units, then a row per `s`.
fn table(out: &mut String, title: &str, cols: &[Column], results: &[ScaleResult], paper: bool) {
    let per = if paper { 3 * W } else { ALONE };
    let _ = writeln!(out, "\n{title}");
    let mut names = format!("{:>6}", "s");
    let mut units = " ".repeat(6);
    let mut parts = " ".repeat(6);
    for c in cols {
        let _ = write!(names, " {:>per$}", c.name);
        let _ = write!(units, " {:>per$}", format!("({})", c.unit));
        if paper {
            let _ = write!(parts, " {:>W$}{:>W$}{:>W$}", "ours", "paper", "diff");
        }
    }
    let _ = writeln!(out, "{names}\n{units}");
    if paper {
        let _ = writeln!(out, "{parts}");
    }
    for r in results {
        let mut line = format!("{:>6.2}", r.scale);
        for c in cols {
            let d = c.decimals;
            let ours = (c.value)(&r.table);
            let w = if paper { W } else { ALONE };
            let _ = write!(line, " {ours:>w$.d$}");
            if paper {
                match &r.paper {
                    Some(p) => {
                        let theirs = (c.value)(p);
                        let diff = format!("{:+.d$}", ours - theirs);
                        let _ = write!(line, "{theirs:>W$.d$}{diff:>W$}");
                    }
                    None => {
                        let _ = write!(line, "{:>W$}{:>W$}", "-", "-");
                    }
                }
            }
        }
        let _ = writeln!(out, "{line}");
    }
}

/// Where a pick at the edge of the swept list sits.
fn edge_warning(r: &SweepReport, s: f64) -> String {
    let largest = r.results.iter().all(|x| x.scale <= s);
    let (end, beyond) = if largest {
        ("largest", "above")
    } else {
        ("smallest", "below")
    };
    format!("\n  warning: {s} is the {end} s swept; the best s may lie {beyond} the list")
}

/// The whole sweep table.
pub fn render(r: &SweepReport) -> String {
    let c = &r.config;
    let mut out = format!(
        "grid {} objects {:?}  alpha {} gamma {} epsilon {} max-steps {} episodes {} runs {} seed {}\n",
        c.grid, c.objects, c.alpha, c.gamma, c.epsilon, c.max_steps, c.episodes, c.runs, c.seed
    );
    let published = qsd::study::paper::comparable(c);
    let paper = published.is_some();
    if let Some(p) = &published {
        let _ = writeln!(
            out,
            "ours beside the paper's published values ({}), diff = ours - paper",
            p.tables
        );
    }
    let (success, distance) = columns(c.distance.unit());
    let title = format!(
        "Tables III/IV: success = {} (--success {})",
        c.success.words(),
        c.success.name()
    );
    table(&mut out, &title, &success, &r.results, paper);
    table(
        &mut out,
        "Tables V/VI: distance",
        &distance,
        &r.results,
        paper,
    );
    let _ = writeln!(
        out,
        "\nFig. 8: normalised over the swept s (0 = best of the sweep)\n     s  total distance  min distance  distance ep.     sum  picks"
    );
    for res in &r.results {
        let n = &res.normalised;
        let mut picks = Vec::new();
        if res.scale == r.optimum_scale {
            picks.push("optimum (Fig. 8)");
        }
        if res.scale == r.balanced_scale {
            picks.push("balanced");
        }
        if r.pareto_front.contains(&res.scale) {
            picks.push("Pareto");
        }
        let line = format!(
            "{:>6.2} {:>15.3} {:>13.3} {:>13.3} {:>7.3}  {}",
            res.scale,
            n.total_distance,
            n.min_distance,
            n.episode_count,
            qsd::study::tradeoff::fig8_score(n),
            picks.join(", ")
        );
        let _ = writeln!(out, "{}", line.trim_end());
    }
    let _ = write!(
        out,
        "\noptimum s = {} (the paper's Fig. 8 rule: smallest sum of the three normalised distance metrics)",
        r.optimum_scale
    );
    if r.optimum_at_edge {
        out.push_str(&edge_warning(r, r.optimum_scale));
    }
    let reference = r
        .results
        .iter()
        .fold(&r.results[0], |a, b| if b.scale < a.scale { b } else { a });
    let _ = write!(
        out,
        "\nbalanced s = {} (the Fig. 8 rule among the s that keep success: max success within\n  max(2 points, 1.96 standard errors of the difference) of s = {}'s {:.1}%)",
        r.balanced_scale,
        reference.scale,
        reference.table.max_success_rate * 100.0
    );
    if r.balanced_at_edge {
        out.push_str(&edge_warning(r, r.balanced_scale));
    }
    let front: Vec<String> = r.pareto_front.iter().map(f64::to_string).collect();
    let _ = writeln!(
        out,
        "\nPareto front of (max success, total distance): s = {}",
        front.join(", ")
    );
    if let Some(p) = published {
        let _ = writeln!(out, "the paper chose s = {} (Fig. 8)", p.chosen_scale);
    }
    out
}
