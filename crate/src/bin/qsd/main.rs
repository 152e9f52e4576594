//! `qsd`: the command-line front door onto the Q-SD core (see `qsd --help`).

mod args;
mod output;
mod progress;

use args::{Cli, Command, ConfigArgs, Format, Scales, Threads};
use clap::Parser;
use qsd::compare;
use qsd::report::to_json;
use qsd::{parallel, ConfigError, Experiment};
use std::process::ExitCode;
use std::sync::Mutex;

/// A failure the user can act on (exit 2) or an I/O failure (exit 1).
enum Failure {
    Usage(String),
    Io(String),
}

impl From<ConfigError> for Failure {
    fn from(e: ConfigError) -> Self {
        Failure::Usage(e.to_string())
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("qsd: {}", args::one_line(&e));
            return ExitCode::from(2);
        }
    };
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(msg)) => {
            eprintln!("qsd: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Io(msg)) => {
            eprintln!("qsd: {msg}");
            ExitCode::from(1)
        }
    }
}

fn sweep(
    args: &ConfigArgs,
    scales: &Scales,
    threads: &Threads,
) -> Result<qsd::SweepReport, Failure> {
    let checked = args.checked()?;
    let scales = args.scales(scales)?;
    let threads = args::threads(threads.count)?;
    let bar = Mutex::new(progress::Bar::new("sweep"));
    let report = parallel::sweep(&checked, &scales, threads, |done, total| {
        show(&bar, done, total)
    })?;
    finish(bar);
    Ok(report)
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

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Train {
            config,
            threads,
            output,
        } => {
            let exp = Experiment::new(config.checked()?);
            let threads = args::threads(threads.count)?;
            let bar = Mutex::new(progress::Bar::new("train"));
            let report =
                parallel::train_with_progress(&exp, threads, |done, total| show(&bar, done, total));
            finish(bar);
            print!(
                "{}",
                match output.format {
                    Format::Table => output::train_table(&report),
                    Format::Json => to_json(&report) + "\n",
                    Format::Csv => output::train_csv(&report),
                }
            );
        }
        Command::Sweep {
            config,
            threads,
            scales,
            output,
        } => {
            let report = sweep(&config, &scales, &threads)?;
            print!(
                "{}",
                match output.format {
                    Format::Table => output::sweep_table(&report),
                    Format::Json => to_json(&report) + "\n",
                    Format::Csv => output::sweep_csv(&report),
                }
            );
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
            let report = compare::compare(&checked, &algorithms, |e| parallel::train(e, threads))?;
            print!(
                "{}",
                match output.format {
                    Format::Table => output::compare_table(&report),
                    Format::Json => to_json(&report) + "\n",
                    Format::Csv => output::compare_csv(&report),
                }
            );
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
            match format {
                Format::Json => println!("{}", to_json(&report)),
                Format::Table => print!("{}", output::optimum_table(&report)),
                Format::Csv => {
                    let msg = "format: optimum prints table or json, not csv";
                    return Err(Failure::Usage(msg.to_string()));
                }
            }
        }
        Command::Figures {
            config,
            threads,
            scales,
            out,
        } => {
            let report = sweep(&config, &scales, &threads)?;
            let written = qsd::figures::write_all(&report, &out).map_err(|e| {
                Failure::Io(format!(
                    "out: cannot write figures to {}: {e}",
                    out.display()
                ))
            })?;
            for path in written {
                println!("{}", path.display());
            }
        }
    }
    Ok(())
}
