//! `qsd`: the command-line front door onto the Q-SD core (see `qsd --help`).
//!
//! Exit codes: 0 success (also when the reader of stdout goes away early, e.g. `| head`: the
//! command stops quietly); 1 an I/O failure (a full disk), one line on stderr; 2 bad input, one
//! line on stderr naming the field and what it allows, always before any training.

mod args;
mod files;
mod output;
mod progress;
mod reproduce_table;
mod signals;
mod sweep_table;

use args::{Cli, Command, ConfigArgs, Format, Scales, Threads};
use clap::Parser;
use output::Report;
use qsd::study::compare;
use qsd::study::parallel;
use qsd::{ConfigError, Experiment};
use std::io::Write;
use std::process::ExitCode;
use std::sync::Mutex;

/// A failure the user can act on (exit 2), an I/O failure (exit 1), or stdout's reader gone
/// (exit 0, nothing said).
enum Failure {
    Usage(String),
    Io(String),
    Closed,
}

impl From<ConfigError> for Failure {
    fn from(e: ConfigError) -> Self {
        Failure::Usage(e.to_string())
    }
}

impl From<output::Failure> for Failure {
    fn from(e: output::Failure) -> Self {
        match e {
            output::Failure::Closed => Failure::Closed,
            output::Failure::Unsupported(msg) => Failure::Usage(msg.to_string()),
            output::Failure::Io(e) => Failure::Io(format!("cannot write to stdout: {e}")),
        }
    }
}

/// Prints `report` in `format` through the one output switch ([`output::print`]).
fn emit(report: Report, format: Format) -> Result<(), Failure> {
    Ok(output::print(report, format)?)
}

/// The longest line [`say`] prints: every quote in a message is cut at its source to 80
/// characters ([`qsd::fmt::excerpt`]); this is the net under them.
const MAX_LINE_CHARS: usize = 600;

/// One line on stderr, with every control character escaped ([`qsd::fmt::printable`]: nothing
/// read from a file or a flag can drive the terminal) and at most [`MAX_LINE_CHARS`] long; a
/// failing stderr is ignored (there is nowhere left to say it).
fn say(msg: &str) {
    let mut line = qsd::fmt::printable(msg);
    if let Some((cut, _)) = line.char_indices().nth(MAX_LINE_CHARS) {
        line.truncate(cut);
        line.push('…');
    }
    let _ = writeln!(std::io::stderr(), "qsd: {line}");
}

/// One `warning: FIELD: MESSAGE` line on stderr per warning ([`qsd::config::warnings`]): the work
/// goes ahead and the exit code is unchanged.
fn warn(warnings: &[qsd::config::warnings::Warning]) {
    let mut err = std::io::stderr().lock();
    for w in warnings {
        let _ = writeln!(err, "warning: {w}");
    }
}

/// Says how long a run of `experiments` experiments of `c` may take, if that is long.
fn estimate(c: &qsd::Config, experiments: usize, threads: usize) {
    let steps = qsd::run::budget::steps_bound(c.runs, c.episodes, c.max_steps, experiments);
    let threads = threads.min(parallel::default_threads());
    progress::announce(steps, qsd::run::budget::seconds(steps, threads));
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version: clap writes them to stdout itself, with the same rules.
            return match e.print() {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    say(&format!("cannot write to stdout: {e}"));
                    ExitCode::from(1)
                }
                _ => ExitCode::SUCCESS,
            };
        }
        Err(e) => {
            say(&args::one_line(&e));
            return ExitCode::from(2);
        }
    };
    match run(cli.command) {
        Ok(()) | Err(Failure::Closed) => ExitCode::SUCCESS,
        Err(Failure::Usage(msg)) => {
            say(&msg);
            ExitCode::from(2)
        }
        Err(Failure::Io(msg)) => {
            say(&msg);
            ExitCode::from(1)
        }
    }
}

/// Validates and trains a sweep; `ready` runs after the flags are validated and before any
/// training (`figures` checks its output directory there).
fn sweep(
    args: &ConfigArgs,
    scales: &Scales,
    threads: &Threads,
    ready: impl FnOnce() -> Result<(), ConfigError>,
) -> Result<qsd::SweepReport, Failure> {
    let checked = args.checked()?;
    let scales = args.scales(scales)?;
    let threads = args::threads(threads.count)?;
    ready()?;
    warn(&qsd::config::warnings::for_sweep(&checked, &scales));
    estimate(checked.config(), scales.len(), threads);
    let bar = Mutex::new(progress::Bar::new("sweep"));
    let report = parallel::sweep(&checked, &scales, threads, |done, total| {
        show(&bar, done, total)
    })?;
    finish(bar);
    Ok(report)
}

/// `qsd reproduce`: the paper's sweep on each grid asked for (both replica presets unless
/// `--preset` or `--grid` names one), set beside its published tables. Every grid's flags are
/// checked before any training.
fn reproduce(
    args: &ConfigArgs,
    threads: &Threads,
) -> Result<qsd::study::reproduce::Reproduction, Failure> {
    use qsd::config::presets::Preset;
    let grids: Vec<ConfigArgs> = if args.gives("preset") || args.gives("grid") {
        vec![args.clone()]
    } else {
        [Preset::Replica3x3, Preset::Replica4x4]
            .map(|p| args.with_preset(p.name()))
            .to_vec()
    };
    let mut plans = Vec::new();
    for grid in &grids {
        let checked = grid.checked()?;
        let published = qsd::study::paper::comparable(checked.config()).ok_or_else(|| {
            let c = checked.config();
            // Blame what differs from the paper: the layout first, else the distance unit.
            let paper = qsd::study::paper::comparable(&qsd::Config {
                distance: qsd::task::distance::DistanceModel::Euclidean,
                ..c.clone()
            });
            if paper.is_some() {
                Failure::Usage(format!(
                    "distance: reproduce compares with the paper's tables, whose distances are in cells (euclidean or paper-literal); got {}",
                    c.distance.name()
                ))
            } else {
                Failure::Usage(format!(
                    "grid: reproduce needs a layout the paper studied (3x3 with an object on G5, 4x4 with objects on G6, G7, G10, G11); got {} with objects {:?}",
                    c.grid, c.objects
                ))
            }
        })?;
        plans.push((checked, published));
    }
    let threads = args::threads(threads.count)?;
    let mut out = Vec::new();
    for (checked, published) in plans {
        warn(&qsd::config::warnings::for_sweep(
            &checked,
            published.scales,
        ));
        estimate(checked.config(), published.scales.len(), threads);
        let bar = Mutex::new(progress::Bar::new("reproduce"));
        let sweep = parallel::sweep(&checked, published.scales, threads, |done, total| {
            show(&bar, done, total)
        })?;
        finish(bar);
        let grid = qsd::study::reproduce::reproduce(&sweep, &published)
            .ok_or_else(|| Failure::Usage("reproduce: the sweep lacks the paper's rows".into()))?;
        out.push(grid);
    }
    Ok(qsd::study::reproduce::Reproduction { grids: out })
}

/// Updates the shared bar (workers report from their own threads).
fn show(bar: &Mutex<progress::Bar>, done: u64, total: u64) {
    if let Ok(mut bar) = bar.lock() {
        bar.show(done, total);
    }
}

/// Clears the bar's line once training is over.
fn finish(bar: Mutex<progress::Bar>) {
    if let Ok(bar) = bar.into_inner() {
        bar.finish();
    }
}

/// Prepares `--save-q FILE` before any training ([`files::Pending`]): a place that cannot be
/// written is refused (exit 2) naming FILE and why.
fn prepare_save(path: &std::path::Path) -> Result<files::Pending, Failure> {
    files::Pending::prepare(path).map_err(|e| {
        Failure::Usage(format!(
            "save-q: cannot write {}: {e}",
            qsd::fmt::excerpt(&path.display().to_string())
        ))
    })
}

/// Reads `--q FILE`, at most [`qsd::inspect::qfile::MAX_TEXT_BYTES`] of it (one byte more is
/// refused before any parsing: `/dev/zero` is not read to the end), and parses it.
fn load_q(path: &std::path::Path) -> Result<qsd::inspect::LoadedAgent, Failure> {
    let shown = qsd::fmt::excerpt(&path.display().to_string());
    match files::read_bounded(path, qsd::inspect::qfile::MAX_TEXT_BYTES) {
        Ok(Some(bytes)) => Ok(qsd::inspect::qfile::parse_bytes(&bytes)?),
        Ok(None) => {
            let past = qsd::inspect::qfile::MAX_TEXT_BYTES as u64 + 1;
            Err(qsd::inspect::qfile::too_large(past).into())
        }
        Err(e) => Err(Failure::Usage(format!("q: cannot read {shown}: {e}"))),
    }
}

/// Trains run `run` again in the inspector (it equals run `run` of the training, bit for bit)
/// and writes its Q-table file to `pending`; a failure is an I/O failure naming the file.
fn save_q(checked: &qsd::Checked, pending: files::Pending, run: u64) -> Result<(), Failure> {
    let mut agent = qsd::inspect::Inspector::new(checked.clone(), run)?;
    agent.finish();
    let shown = qsd::fmt::excerpt(&pending.shown().display().to_string());
    pending
        .write(agent.q_file().to_text().as_bytes())
        .map_err(|e| Failure::Io(format!("save-q: cannot write {shown}: {e}")))
}

/// Writes the sweep's figures into `dir` as one set ([`files::write_set`]): every SVG marked
/// with the set's id, the manifest [`qsd::study::figures::MANIFEST`] last.
fn write_figures(
    report: &qsd::SweepReport,
    dir: &std::path::Path,
) -> Result<Vec<std::path::PathBuf>, Box<dyn std::error::Error>> {
    let set = files::unique();
    let figures = qsd::study::figures::render_all(report, &set)?;
    let names: Vec<&str> = figures.iter().map(|(name, _)| *name).collect();
    let manifest = qsd::study::figures::manifest(report, &set, &names);
    let bytes: Vec<(&str, Vec<u8>)> = figures
        .into_iter()
        .map(|(name, svg)| (name, svg.into_bytes()))
        .collect();
    let manifest = (qsd::study::figures::MANIFEST, manifest.into_bytes());
    Ok(files::write_set(dir, &bytes, manifest)?)
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Train {
            config,
            threads,
            output,
            save,
        } => {
            let exp = Experiment::new(config.checked()?);
            let keep = match (&save.file, save.run(exp.checked())?) {
                (Some(path), Some(run)) => Some((prepare_save(path)?, run)),
                _ => None,
            };
            let threads = args::threads(threads.count)?;
            warn(&exp.checked().warnings());
            estimate(exp.checked().config(), 1, threads);
            let bar = Mutex::new(progress::Bar::new("train"));
            let report =
                parallel::train_with_progress(&exp, threads, |done, total| show(&bar, done, total));
            finish(bar);
            // The side file first (`--save-q -` puts it before the report), but the report is
            // printed whether or not it could be written: a full disk there loses no report.
            let saved = match keep {
                Some((pending, run)) => save_q(exp.checked(), pending, run),
                None => Ok(()),
            };
            let printed = emit(Report::Train(&report), output.format);
            match (saved, printed) {
                (Err(Failure::Io(side)), Err(Failure::Io(out))) => {
                    return Err(Failure::Io(format!("{side}; and {out}")))
                }
                (Err(side), _) => return Err(side),
                (Ok(()), printed) => printed?,
            }
        }
        Command::Sweep {
            config,
            threads,
            scales,
            output,
        } => {
            let report = sweep(&config, &scales, &threads, || Ok(()))?;
            emit(Report::Sweep(&report), output.format)?;
        }
        Command::Compare {
            config,
            algorithms,
            threads,
            output,
        } => {
            let checked = config.checked()?;
            let names = algorithms.as_deref().unwrap_or(compare::ALL_NAMES);
            let algorithms = compare::parse_algorithms(names)?;
            let threads = args::threads(threads.count)?;
            compare::experiments(&checked, &algorithms)?;
            warn(&qsd::config::warnings::for_compare(&checked));
            estimate(checked.config(), algorithms.len(), threads);
            // Every rule's report is held until the table is printed: the budget leaves room.
            let held = qsd::run::budget::reports_bytes(algorithms.len(), checked.config().episodes);
            let report = compare::compare(&checked, &algorithms, |e| {
                parallel::train_beside(e, threads, held, |_, _| {})
            })?;
            emit(Report::Compare(&report), output.format)?;
        }
        Command::Optimum { config, format } => {
            let exp = Experiment::new(config.checked()?);
            let c = exp.checked().config();
            let report = qsd::run::report::OptimumReport {
                grid: c.grid.clone(),
                objects: c.objects.clone(),
                distance: c.distance,
                start: c.start,
                optimum: exp.optimum(),
            };
            emit(Report::Optimum(&report), format)?;
        }
        Command::Play { file, format } => {
            let agent = load_q(&file)?;
            emit(Report::Play(&agent.play()), format)?;
        }
        Command::Effect { a, b, format } => {
            use qsd::study::effect::{parse_result, Effect, Side};
            let read = |path: &std::path::Path, side: Side| {
                let limit = qsd::study::effect::MAX_RESULT_BYTES;
                let shown = qsd::fmt::excerpt(&path.display().to_string());
                let cannot = |why: String| {
                    Failure::Usage(format!("{}: cannot read {shown}: {why}", side.name()))
                };
                let bytes = match files::read_bounded(path, limit) {
                    Ok(Some(bytes)) => bytes,
                    Ok(None) => {
                        return Err(Failure::Usage(
                            qsd::study::effect::too_large(side).to_string(),
                        ))
                    }
                    Err(e) => return Err(cannot(e.to_string())),
                };
                let text = String::from_utf8(bytes).map_err(|_| cannot("not UTF-8 text".into()))?;
                parse_result(&text, side).map_err(|e| Failure::Usage(e.to_string()))
            };
            let (a, b) = (read(&a, Side::A)?, read(&b, Side::B)?);
            let effect = Effect::between(&a, &b).map_err(|e| Failure::Usage(e.to_string()))?;
            emit(Report::Effect(&effect), format)?;
        }
        Command::Reproduce {
            config,
            threads,
            format,
        } => emit(Report::Reproduce(&reproduce(&config, &threads)?), format)?,
        Command::Figures {
            config,
            threads,
            scales,
            out,
        } => {
            let report = sweep(&config, &scales, &threads, || {
                qsd::study::figures::prepare(&out)
            })?;
            let written = write_figures(&report, &out).map_err(|e| {
                Failure::Io(format!(
                    "out: cannot write figures to {}: {e}",
                    qsd::fmt::excerpt(&out.display().to_string())
                ))
            })?;
            emit(Report::Written(&written), Format::Table)?;
        }
    }
    Ok(())
}
