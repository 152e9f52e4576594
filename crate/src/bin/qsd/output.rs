//! The one output switch: every report a command prints goes through [`print`], which renders
//! it in the chosen format (text tables; CSV and JSON as the core writes them, `qsd::study::export` and
//! `qsd::run::report::to_json`, the same code as the page's exports) and
//! streams it to stdout, so a large CSV or JSON is never held in memory as text.
//!
//! A reader that goes away early (`qsd sweep --format csv | head`, a broken pipe) is not an
//! error: [`Failure::Closed`] lets the command exit quietly with success, as `cat` or `grep`
//! piped into `head` do. Any other write failure (a full disk) is [`Failure::Io`].

use crate::args::Format;
use crate::{reproduce_table, sweep_table};
use qsd::inspect::qfile::PlayReport;
use qsd::run::report::{OptimumReport, SweepReport, TrainReport};
use qsd::run::tables::TableRow;
use qsd::study::compare::CompareReport;
use qsd::study::export::csv;
use qsd::study::reproduce::Reproduction;
use std::fmt::Write as _;
use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

/// What a command prints.
pub enum Report<'a> {
    /// `qsd train`.
    Train(&'a TrainReport),
    /// `qsd sweep`.
    Sweep(&'a SweepReport),
    /// `qsd compare`.
    Compare(&'a CompareReport),
    /// `qsd optimum` (table or json only).
    Optimum(&'a OptimumReport),
    /// `qsd play` (table or json only).
    Play(&'a PlayReport),
    /// `qsd reproduce` (table, json or markdown).
    Reproduce(&'a Reproduction),
    /// `qsd effect` (table or json only).
    Effect(&'a qsd::study::effect::Effect),
    /// The files `qsd figures` wrote, one path a line (whatever the format).
    Written(&'a [PathBuf]),
}

/// Why a report was not printed in full.
#[derive(Debug)]
pub enum Failure {
    /// The reader closed the pipe: stop quietly.
    Closed,
    /// The format is not offered for this report (a usage error).
    Unsupported(&'static str),
    /// Writing failed otherwise (e.g. the disk is full).
    Io(io::Error),
}

impl From<io::Error> for Failure {
    fn from(e: io::Error) -> Self {
        if e.kind() == io::ErrorKind::BrokenPipe {
            Failure::Closed
        } else {
            Failure::Io(e)
        }
    }
}

/// Renders `report` as `format` and writes it to stdout, flushed.
pub fn print(report: Report, format: Format) -> Result<(), Failure> {
    let mut out = BufWriter::new(io::stdout().lock());
    render(&mut out, report, format)?;
    out.flush()?;
    Ok(())
}

/// Renders `report` as `format` into `out`.
pub fn render(out: &mut impl Write, report: Report, format: Format) -> Result<(), Failure> {
    match (report, format) {
        (Report::Written(paths), _) => {
            for p in paths {
                writeln!(out, "{}", p.display())?;
            }
        }
        (Report::Optimum(_), Format::Csv) => {
            return Err(Failure::Unsupported(
                "format: optimum prints table or json, not csv",
            ));
        }
        (Report::Effect(_), Format::Csv) => {
            return Err(Failure::Unsupported(
                "format: effect prints table or json, not csv",
            ));
        }
        (Report::Effect(e), Format::Table) => {
            writeln!(out, "{}", e.sentence)?;
            for note in &e.notes {
                writeln!(out, "note: {note}")?;
            }
        }
        (Report::Effect(e), Format::Json) => json(out, e)?,
        (Report::Play(_), Format::Csv) => {
            return Err(Failure::Unsupported(
                "format: play prints table or json, not csv",
            ));
        }
        (Report::Reproduce(r), Format::Table) => {
            out.write_all(reproduce_table::text(r).as_bytes())?
        }
        (Report::Reproduce(r), Format::Markdown) => {
            out.write_all(reproduce_table::markdown(r).as_bytes())?
        }
        (Report::Reproduce(r), Format::Json) => json(out, r)?,
        (Report::Reproduce(_), Format::Csv) => {
            return Err(Failure::Unsupported(
                "format: reproduce prints table, json or markdown, not csv",
            ));
        }
        (_, Format::Markdown) => {
            return Err(Failure::Unsupported(
                "format: markdown is reproduce's; allowed here: table, json, csv",
            ));
        }
        (Report::Play(r), Format::Table) => out.write_all(play_table(r).as_bytes())?,
        (Report::Play(r), Format::Json) => json(out, r)?,
        (Report::Train(r), Format::Table) => out.write_all(train_table(r).as_bytes())?,
        (Report::Sweep(r), Format::Table) => out.write_all(sweep_table::render(r).as_bytes())?,
        (Report::Compare(r), Format::Table) => out.write_all(compare_table(r).as_bytes())?,
        (Report::Optimum(r), Format::Table) => out.write_all(optimum_table(r).as_bytes())?,
        // The core's writers ([`qsd::study::export`]), which the page's exports call too.
        (Report::Train(r), Format::Csv) => csv::write_train(out, r)?,
        (Report::Sweep(r), Format::Csv) => csv::write_sweep(out, r)?,
        (Report::Compare(r), Format::Csv) => csv::write_compare(out, r)?,
        (Report::Sweep(r), Format::TablesCsv) => qsd::study::export::tables::write(out, r)?,
        (_, Format::TablesCsv) => {
            return Err(Failure::Unsupported(
                "format: tables-csv is sweep's; allowed here: table, json, csv",
            ));
        }
        (Report::Train(r), Format::Json) => json(out, r)?,
        (Report::Sweep(r), Format::Json) => json(out, r)?,
        (Report::Compare(r), Format::Json) => json(out, r)?,
        (Report::Optimum(r), Format::Json) => json(out, r)?,
    }
    Ok(())
}

/// The bytes of `qsd::run::report::to_json` and a newline, streamed.
fn json(out: &mut impl Write, report: &impl serde::Serialize) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, report)?;
    out.write_all(b"\n")
}

fn row_line(scale: f64, t: &TableRow) -> String {
    format!(
        "{scale:>6.2} {:>13.1} {:>12} {:>16.2} {:>16.2} {:>13}",
        t.max_success_rate * 100.0,
        t.success_episode_count,
        t.total_distance,
        t.min_distance,
        t.distance_episode_count
    )
}

/// The header of [`row_line`]: the names of `qsd sweep --help`'s rules, each with its unit and
/// its table in the paper.
fn row_header(unit: &str) -> String {
    let line = |a: &str, b: &str, c: &str, d: &str, e: &str, f: &str| {
        format!("{a:>6} {b:>13} {c:>12} {d:>16} {e:>16} {f:>13}")
    };
    let dist = format!("({unit}, V/VI)");
    [
        line(
            "s",
            "max success",
            "success ep.",
            "total distance",
            "min distance",
            "distance ep.",
        ),
        line("", "(%, III/IV)", "(episode)", &dist, &dist, "(episode)"),
    ]
    .join("\n")
}

/// `qsd train --format table`.
fn train_table(r: &TrainReport) -> String {
    let c = &r.config;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "grid {} objects {:?}  algorithm {}  alpha {} gamma {} epsilon {} max-steps {} episodes {} runs {} scale {} seed {}",
        c.grid, c.objects, c.algorithm.name(), c.alpha, c.gamma, c.epsilon, c.max_steps, c.episodes, c.runs, c.scale, c.seed
    );
    let header = row_header(c.distance.unit());
    let _ = writeln!(
        out,
        "start {}  success = {} (--success {})",
        c.start.text(),
        c.success.words(),
        c.success.name()
    );
    let _ = writeln!(out, "\n{header}\n{}", row_line(c.scale, &r.table));
    let _ = writeln!(
        out,
        "\nepisode  success%  mean reward  mean steps  episode dist  avg dist/step"
    );
    let n = r.curves.success_rate.len();
    let stride = (n / 10).max(1);
    for e in (0..n).filter(|e| (e + 1) % stride == 0 || *e == 0) {
        let k = &r.curves;
        let _ = writeln!(
            out,
            "{:>7} {:>9.1} {:>12.3} {:>11.2} {:>13.3} {:>14.4}",
            e + 1,
            k.success(c.success)[e] * 100.0,
            k.mean_reward[e],
            k.mean_steps[e],
            k.mean_episode_distance[e],
            k.mean_step_distance[e]
        );
    }
    let g = &r.greedy;
    let gap = match g.gap {
        Some(gap) => format!("{:.0}% further than the shortest tour", gap * 100.0),
        None => "not finished".to_string(),
    };
    let _ = writeln!(
        out,
        "\ngreedy policy (epsilon = 0): success {:.1}%, mean steps {:.2}, mean distance {:.3}\nrun 0 cleans {:?} (distance {:.3}; {gap})\nshortest tour {:.3}; total steps {}",
        g.success_rate * 100.0,
        g.mean_steps,
        g.mean_distance,
        g.sequence,
        g.sequence_distance,
        g.optimal_tour_length,
        r.total_steps
    );
    out
}

/// `qsd optimum --format table`.
fn optimum_table(r: &OptimumReport) -> String {
    format!(
        "grid {} objects {:?} distance {} start {}\nshortest tour {:.3} in {} steps: {:?}\n",
        r.grid,
        r.objects,
        r.distance.name(),
        r.start.text(),
        r.optimum.optimal_tour_length,
        r.optimum.optimal_steps,
        r.optimum.tour
    )
}

/// `qsd play --format table`: the loaded table's greedy tour against the shortest.
fn play_table(r: &PlayReport) -> String {
    let c = &r.config;
    let t = &r.tour;
    let ending = match r.gap {
        Some(gap) => format!(
            "cleans the table, {:.0}% further than the shortest tour",
            gap * 100.0
        ),
        None if t.terminated => "cleans the table".to_string(),
        None => format!("stops at the step limit ({}) with cells left", c.max_steps),
    };
    format!(
        "run {} of grid {} objects {:?}  algorithm {}  scale {} seed {}, after {} of {} episodes\ngreedy tour {:?} ({} steps, distance {:.3}; {ending})\nshortest tour {:.3}\n",
        r.run,
        c.grid,
        c.objects,
        c.algorithm.name(),
        c.scale,
        c.seed,
        r.episodes_trained,
        c.episodes,
        t.sequence,
        t.steps,
        t.distance,
        r.optimal_tour_length
    )
}

/// `qsd compare --format table`: each algorithm's table row and greedy evaluation.
fn compare_table(r: &CompareReport) -> String {
    let c = &r.config;
    let mut out = format!(
        "grid {} objects {:?}  alpha {} gamma {} epsilon {} max-steps {} episodes {} runs {} scale {} seed {}\nstart {}  max success = {} (--success {}); greedy success = the greedy episode cleans the table\n\n",
        c.grid, c.objects, c.alpha, c.gamma, c.epsilon, c.max_steps, c.episodes, c.runs, c.scale, c.seed,
        c.start.text(), c.success.words(), c.success.name()
    );
    let line = |a: &str, b: &str, c: &str, d: &str, e: &str, f: &str, g: &str, h: &str| {
        format!("{a:<15} {b:>11} {c:>12} {d:>15} {e:>13} {f:>15} {g:>16} {h:>14}")
    };
    let unit = format!("({})", c.distance.unit());
    let _ = writeln!(
        out,
        "{}\n{}",
        line(
            "algorithm",
            "max success",
            "success ep.",
            "total distance",
            "min distance",
            "greedy success",
            "greedy distance",
            "shortest tour"
        ),
        line("", "(%)", "(episode)", &unit, &unit, "(%)", &unit, &unit)
    );
    for res in &r.results {
        let (t, g) = (&res.table, &res.greedy);
        let _ = writeln!(
            out,
            "{:<15} {:>11.1} {:>12} {:>15.2} {:>13.2} {:>15.1} {:>16.3} {:>14.3}",
            res.algorithm.name(),
            t.max_success_rate * 100.0,
            t.success_episode_count,
            t.total_distance,
            t.min_distance,
            g.success_rate * 100.0,
            g.mean_distance,
            g.optimal_tour_length
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A writer that accepts `room` bytes, then fails like a closed pipe or a full disk.
    struct Sink {
        room: usize,
        kind: io::ErrorKind,
    }

    impl Write for Sink {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.room == 0 {
                return Err(io::Error::from(self.kind));
            }
            let n = buf.len().min(self.room);
            self.room -= n;
            Ok(n)
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    fn report() -> TrainReport {
        let mut c = qsd::config::presets::Preset::Paper3x3.config();
        c.runs = 2;
        qsd::Experiment::new(c.check().unwrap()).train()
    }

    #[test]
    fn a_closed_pipe_is_quiet_and_a_full_disk_is_an_error() {
        let r = report();
        for format in [Format::Table, Format::Json, Format::Csv] {
            let mut pipe = Sink {
                room: 10,
                kind: io::ErrorKind::BrokenPipe,
            };
            let got = render(&mut pipe, Report::Train(&r), format);
            assert!(matches!(got, Err(Failure::Closed)), "{format:?}: {got:?}");
            let mut disk = Sink {
                room: 10,
                kind: io::ErrorKind::StorageFull,
            };
            let got = render(&mut disk, Report::Train(&r), format);
            assert!(matches!(got, Err(Failure::Io(_))), "{format:?}: {got:?}");
        }
    }

    #[test]
    fn json_is_to_json_with_a_newline() {
        let r = report();
        let mut out = Vec::new();
        render(&mut out, Report::Train(&r), Format::Json).unwrap();
        assert_eq!(out, (qsd::run::report::to_json(&r) + "\n").into_bytes());
    }
}
