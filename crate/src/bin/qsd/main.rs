//! `qsd`: the command-line front door onto the Q-SD core (see `qsd --help`).

mod args;
mod output;
mod progress;

use args::{Cli, Command, ConfigArgs, Format};
use clap::Parser;
use qsd::report::to_json;
use qsd::sweep::{parse_scales, Sweep};
use qsd::{ConfigError, Experiment};
use std::process::ExitCode;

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

fn scales_for(args: &ConfigArgs, text: &Option<String>) -> Result<Vec<f64>, ConfigError> {
    match text {
        Some(t) => parse_scales(t),
        None => Ok(args.preset()?.paper_scales().to_vec()),
    }
}

fn sweep(args: &ConfigArgs, scales: &Option<String>) -> Result<qsd::SweepReport, Failure> {
    let checked = args.resolve()?.check()?;
    let scales = scales_for(args, scales)?;
    let mut sweep = Sweep::new(&checked, &scales)?;
    let mut bar = progress::Bar::new("sweep");
    let chunk = (u64::from(checked.config().runs) / 20).max(1);
    while !sweep.advance_runs(chunk) {
        let (_, done, total) = sweep.progress();
        bar.show(done, total);
    }
    bar.finish();
    Ok(sweep.report().expect("finished"))
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Train { config, format } => {
            let exp = Experiment::new(config.resolve()?.check()?);
            let runs = u64::from(exp.checked().config().runs);
            let mut bar = progress::Bar::new("train");
            let chunk = (runs / 50).max(1);
            let mut all = exp.run_range(0..0);
            for start in (0..runs).step_by(chunk as usize) {
                all.merge(exp.run_range(start..(start + chunk).min(runs)));
                bar.show((start + chunk).min(runs), runs);
            }
            bar.finish();
            let report = exp.report(&all);
            print!(
                "{}",
                match format {
                    Format::Table => output::train_table(&report),
                    Format::Json => to_json(&report) + "\n",
                    Format::Csv => output::train_csv(&report),
                }
            );
        }
        Command::Sweep {
            config,
            scales,
            format,
        } => {
            let report = sweep(&config, &scales)?;
            print!(
                "{}",
                match format {
                    Format::Table => output::sweep_table(&report),
                    Format::Json => to_json(&report) + "\n",
                    Format::Csv => output::sweep_csv(&report),
                }
            );
        }
        Command::Optimum { config, format } => {
            let exp = Experiment::new(config.resolve()?.check()?);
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
            scales,
            out,
        } => {
            let report = sweep(&config, &scales)?;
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
