//! `qsd`: the command-line front door onto the Q-SD core (see `qsd --help`).
//!
//! Exit codes: 0 success (also when the reader of stdout goes away early, e.g. `| head`: the
//! command stops quietly); 1 an I/O failure (a full disk), one line on stderr; 2 bad input, one
//! line on stderr naming the field and what it allows, always before any training.

mod args;
mod output;
mod progress;
mod reproduce_table;
mod sweep_table;

use args::{Cli, Command, ConfigArgs, Format, Scales, Threads};
use clap::Parser;
use output::Report;
use qsd::compare;
use qsd::{parallel, ConfigError, Experiment};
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

/// One line on stderr; a failing stderr is ignored (there is nowhere left to say it).
fn say(msg: &str) {
    let _ = writeln!(std::io::stderr(), "qsd: {msg}");
}

/// One `warning: FIELD: MESSAGE` line on stderr per warning ([`qsd::warnings`]): the work
/// goes ahead and the exit code is unchanged.
fn warn(warnings: &[qsd::warnings::Warning]) {
    let mut err = std::io::stderr().lock();
    for w in warnings {
        let _ = writeln!(err, "warning: {w}");
    }
}

/// Says how long a run of `experiments` experiments of `c` may take, if that is long.
fn estimate(c: &qsd::Config, experiments: usize, threads: usize) {
    let steps = qsd::budget::steps_bound(c.runs, c.episodes, c.max_steps, experiments);
    let threads = threads.min(parallel::default_threads());
    progress::announce(steps, qsd::budget::seconds(steps, threads));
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
    warn(&qsd::warnings::for_sweep(&checked, &scales));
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
) -> Result<qsd::reproduce::Reproduction, Failure> {
    use qsd::presets::Preset;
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
        let published = qsd::paper::comparable(checked.config()).ok_or_else(|| {
            Failure::Usage(format!(
                "grid: reproduce needs a layout the paper studied (3x3 with an object on G5, 4x4 with objects on G6, G7, G10, G11) and distances in cells; got {} with objects {:?}, distance {}",
                checked.config().grid,
                checked.config().objects,
                checked.config().distance.name()
            ))
        })?;
        plans.push((checked, published));
    }
    let threads = args::threads(threads.count)?;
    let mut out = Vec::new();
    for (checked, published) in plans {
        warn(&qsd::warnings::for_sweep(&checked, published.scales));
        estimate(checked.config(), published.scales.len(), threads);
        let bar = Mutex::new(progress::Bar::new("reproduce"));
        let sweep = parallel::sweep(&checked, published.scales, threads, |done, total| {
            show(&bar, done, total)
        })?;
        finish(bar);
        let grid = qsd::reproduce::reproduce(&sweep, &published)
            .ok_or_else(|| Failure::Usage("reproduce: the sweep lacks the paper's rows".into()))?;
        out.push(grid);
    }
    Ok(qsd::reproduce::Reproduction { grids: out })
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

/// A file to be written after training (`--save-q`), created empty next to its place first,
/// so that a path that cannot be written is refused before any work; renamed into place once
/// written, so a reader never sees half a file.
struct Pending {
    path: std::path::PathBuf,
    temp: std::path::PathBuf,
}

impl Pending {
    fn prepare(path: &std::path::Path) -> Result<Pending, Failure> {
        let refuse = |e: &dyn std::fmt::Display| {
            Failure::Usage(format!("save-q: cannot write {}: {e}", path.display()))
        };
        if path.is_dir() {
            return Err(refuse(&"it is a directory"));
        }
        let mut temp = path.as_os_str().to_owned();
        temp.push(".qsd-partial");
        let temp = std::path::PathBuf::from(temp);
        std::fs::File::create(&temp).map_err(|e| refuse(&e))?;
        Ok(Pending {
            path: path.to_path_buf(),
            temp,
        })
    }

    fn write(self, text: &str) -> Result<(), Failure> {
        let written =
            std::fs::write(&self.temp, text).and_then(|()| std::fs::rename(&self.temp, &self.path));
        written.map_err(|e| {
            let _ = std::fs::remove_file(&self.temp);
            Failure::Io(format!("save-q: cannot write {}: {e}", self.path.display()))
        })
    }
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
                (Some(path), Some(run)) => Some((Pending::prepare(path)?, run)),
                _ => None,
            };
            let threads = args::threads(threads.count)?;
            warn(&exp.checked().warnings());
            estimate(exp.checked().config(), 1, threads);
            let bar = Mutex::new(progress::Bar::new("train"));
            let report =
                parallel::train_with_progress(&exp, threads, |done, total| show(&bar, done, total));
            finish(bar);
            if let Some((pending, run)) = keep {
                // The inspector's run equals run `run` of the training above, bit for bit.
                let mut agent = qsd::inspect::Inspector::new(exp.checked().clone(), run)?;
                agent.finish();
                pending.write(&agent.q_file().to_text())?;
            }
            emit(Report::Train(&report), output.format)?;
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
            warn(&qsd::warnings::for_compare(&checked));
            estimate(checked.config(), algorithms.len(), threads);
            let report = compare::compare(&checked, &algorithms, |e| parallel::train(e, threads))?;
            emit(Report::Compare(&report), output.format)?;
        }
        Command::Optimum { config, format } => {
            let exp = Experiment::new(config.checked()?);
            let c = exp.checked().config();
            let report = qsd::report::OptimumReport {
                grid: c.grid.clone(),
                objects: c.objects.clone(),
                distance: c.distance,
                start: c.start,
                optimum: exp.optimum(),
            };
            emit(Report::Optimum(&report), format)?;
        }
        Command::Play { file, format } => {
            let text = std::fs::read_to_string(&file)
                .map_err(|e| Failure::Usage(format!("q: cannot read {}: {e}", file.display())))?;
            let agent = qsd::inspect::qfile::parse(&text)?;
            emit(Report::Play(&agent.play()), format)?;
        }
        Command::Effect { a, b, format } => {
            use qsd::effect::{parse_result, Effect, Side};
            let read = |path: &std::path::Path, side: Side| {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    let name = side.name();
                    Failure::Usage(format!("{name}: cannot read {}: {e}", path.display()))
                })?;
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
            let report = sweep(&config, &scales, &threads, || qsd::figures::prepare(&out))?;
            let written = qsd::figures::write_all(&report, &out).map_err(|e| {
                Failure::Io(format!(
                    "out: cannot write figures to {}: {e}",
                    out.display()
                ))
            })?;
            emit(Report::Written(&written), Format::Table)?;
        }
    }
    Ok(())
}
