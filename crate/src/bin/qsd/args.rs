//! The command line's flags: the paper's vocabulary, one flag per field of the core's schema.

use clap::builder::TypedValueParser;
use clap::error::{ContextKind, ErrorKind};
use clap::{Args, Parser, Subcommand, ValueEnum};
use qsd::config::schema;
use qsd::config::Config;
use qsd::Checked;
use qsd::ConfigError;

/// How the table rows and the episode count are computed (also in the README).
pub const RULES: &str = "\
Table rules (the paper's wording is loose; these are exact):
  max success (%)       maximum over episodes of the success-rate curve (Tables III/IV):
                        success_rate (--success terminated: every free cell cleaned) or
                        clean_success_rate (--success clean: and no object cell tried)
  success ep.           first episode from which the success rate stays within a band of
                        that maximum for every later episode; the band is 2 points or
                        3 standard errors, 3*sqrt(p(1-p)/runs), whichever is wider
                        (episodes+1: never)
  total distance        mean over episodes of the mean episode distance (Tables V/VI), in
                        the distance model's unit (cells for euclidean and paper-literal)
  min distance          minimum over episodes of the mean episode distance
  distance ep.          first episode from which the mean episode distance stays below
                        the total distance for every later episode (episodes+1: never)
  normalised (Fig. 8)   each of the last three, min-max normalised over the swept s
  optimum s             the paper's Fig. 8 rule: smallest sum of the three normalised
                        values; ties: smaller s (JSON optimum_scale)
  balanced s            the Fig. 8 rule among the s that keep success: those whose max
                        success p is at least p0 - max(0.02, 1.96*sqrt((p0(1-p0) +
                        p(1-p))/runs)), p0 that of the smallest s swept (s = 0 in the
                        paper's sweeps); ties: smaller s (JSON balanced_scale)
  at the edge           a pick that is the smallest or largest s swept: the best s may lie
                        outside the list (JSON optimum_at_edge, balanced_at_edge)
  Pareto front          the s no other s dominates: none has at least its max success
                        and at most its total distance, one of them strictly (JSON
                        pareto_front)
  paper                 for the paper's layouts in cell units, the published Tables III-VI
                        row of each s the paper tried, beside ours with ours - paper
  bands                 every curve's standard error over runs is in JSON curves_stderr
                        and CSV *_stderr (binomial for success); 95% band = +-1.96 stderr";

/// Q-SD Lab: Q-learning with a scaled distance metric, on the paper's table-cleaning task.
#[derive(Debug, Parser)]
#[command(name = "qsd", version, about, after_help = format!("{}\n\n{RULES}", qsd::config::resolve::RULE))]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Train one configuration: averaged curves, its table row and the greedy evaluation.
    Train {
        #[command(flatten)]
        config: ConfigArgs,
        #[command(flatten)]
        threads: Threads,
        #[command(flatten)]
        output: Output,
        #[command(flatten)]
        save: SaveQ,
    },
    /// Train every scale factor: curves, Tables III-VI, Fig. 8's normalised metrics, the optimum s.
    #[command(after_help = RULES)]
    Sweep {
        #[command(flatten)]
        config: ConfigArgs,
        #[command(flatten)]
        threads: Threads,
        #[command(flatten)]
        scales: Scales,
        #[command(flatten)]
        output: SweepOutput,
    },
    /// Train the same configuration under several update rules and compare them side by side.
    Compare {
        #[command(flatten)]
        config: ConfigArgs,
        /// Comma-separated algorithms [default: q,qsd,sarsa,expected-sarsa,shaped,aware].
        #[arg(long, allow_hyphen_values = true)]
        algorithms: Option<String>,
        #[command(flatten)]
        threads: Threads,
        #[command(flatten)]
        output: Output,
    },
    /// The exact optimum of a layout: the shortest cleaning tour and the optimal number of steps.
    Optimum {
        #[command(flatten)]
        config: ConfigArgs,
        /// Output format (one tour is not a table of rows).
        #[arg(long, default_value = "table", value_parser = table_or_json(), allow_hyphen_values = true)]
        format: Format,
    },
    /// Load a Q-table saved by `train --save-q` and follow it greedily: its tour and the shortest.
    Play {
        /// The Q-table file to load (JSON, as `train --save-q` writes it).
        #[arg(long = "q", value_name = "FILE", allow_hyphen_values = true)]
        file: std::path::PathBuf,
        /// Output format.
        #[arg(long, default_value = "table", value_parser = table_or_json(), allow_hyphen_values = true)]
        format: Format,
    },
    /// Reproduce the paper: Tables III-VI beside ours, the RMS, the optimum s and the distance drop.
    ///
    /// Sweeps the paper's scale factors on each grid asked for: by default both replica presets
    /// (replica-3x3, replica-4x4), else the layout of --preset / --grid, which must be one the
    /// paper studied; every other flag applies to each grid. The README's reproduction section
    /// is this command's markdown.
    #[command(after_help = RULES)]
    Reproduce {
        #[command(flatten)]
        config: ConfigArgs,
        #[command(flatten)]
        threads: Threads,
        /// Output format: table (text), json, or markdown (the README's section).
        #[arg(long, default_value = "table", value_parser = reproduce_formats(), allow_hyphen_values = true)]
        format: Format,
    },
    /// Write the sweep's figures as SVG: reward, success, distance (Fig. 5-7), normalised (Fig. 8), reproduction (the paper's layouts).
    Figures {
        #[command(flatten)]
        config: ConfigArgs,
        #[command(flatten)]
        threads: Threads,
        #[command(flatten)]
        scales: Scales,
        /// Directory to write the SVG files into (created if missing).
        #[arg(long, allow_hyphen_values = true)]
        out: std::path::PathBuf,
    },
    /// The effect of B against A, from two `train --format json` results: one sentence.
    ///
    /// Over the last half of the episodes both have, the difference B - A of distance per step
    /// (also in % of A), success and reward, each with a 95% CI (conservative: see the README).
    Effect {
        /// The baseline result A (e.g. s = 0), JSON as `train --format json` prints it.
        a: std::path::PathBuf,
        /// The new result B, the same way.
        b: std::path::PathBuf,
        /// Output format: table (the sentence and its notes) or json (every number).
        #[arg(long, default_value = "table", value_parser = table_or_json(), allow_hyphen_values = true)]
        format: Format,
    },
}

/// `--threads`, shared by every command that trains.
#[derive(Debug, Args)]
pub struct Threads {
    /// Threads to train on, 1 to 256 [default: every core]; the output is identical for any count.
    #[arg(long = "threads", allow_hyphen_values = true)]
    pub count: Option<i64>,
}

/// `train --save-q FILE [--run R]`: a learned agent to keep.
#[derive(Debug, Args)]
pub struct SaveQ {
    /// Also write one run's learned Q-table to FILE (JSON: the config, the run, every visited
    /// state, G1 first, with its values); `qsd play --q FILE` loads it.
    #[arg(long = "save-q", value_name = "FILE", allow_hyphen_values = true)]
    pub file: Option<std::path::PathBuf>,
    /// The run whose table --save-q writes, 0 to runs - 1 [default: 0].
    #[arg(long = "run", value_name = "R", allow_hyphen_values = true)]
    pub run: Option<String>,
}

impl SaveQ {
    /// The run to save, checked against the experiment's runs; `None` without `--save-q`
    /// (and `--run` alone is refused: it would do nothing).
    pub fn run(&self, checked: &Checked) -> Result<Option<u64>, ConfigError> {
        let run = match (&self.file, &self.run) {
            (None, None) => return Ok(None),
            (None, Some(_)) => {
                return Err(ConfigError::invalid(
                    "run",
                    "chooses the run --save-q writes; give --save-q FILE too",
                ))
            }
            (Some(_), None) => 0,
            (Some(_), Some(text)) => text.trim().parse::<u64>().map_err(|_| {
                let last = checked.config().runs - 1;
                ConfigError::range("run", format!("a run 0 to {last}"), qsd::fmt::quoted(text))
            })?,
        };
        qsd::inspect::check_run(checked, run)?;
        Ok(Some(run))
    }
}

/// `--scales`, shared by the commands that sweep.
#[derive(Debug, Args)]
pub struct Scales {
    #[arg(long = "scales", allow_hyphen_values = true, help = schema::field_help("scales"))]
    pub text: Option<String>,
}

/// `--format`, shared by the commands that print a report.
#[derive(Debug, Args)]
pub struct Output {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table, allow_hyphen_values = true)]
    pub format: Format,
}

/// `sweep --format`: [`Output`]'s formats and `tables-csv`.
#[derive(Debug, Args)]
pub struct SweepOutput {
    /// Output format: table, json, csv (the curves, a row per s and episode) or tables-csv
    /// (Tables III-VI and Fig. 8's normalised values, a row per s, beside the paper's).
    #[arg(long, default_value = "table", value_parser = sweep_formats(), allow_hyphen_values = true)]
    pub format: Format,
}

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable tables.
    Table,
    /// One JSON object (the page exports the same).
    Json,
    /// Per-episode curves as CSV.
    Csv,
    /// Markdown (`reproduce` only).
    #[value(skip)]
    Markdown,
    /// Tables III-VI as CSV, one row per scale factor (`sweep` only).
    #[value(skip)]
    TablesCsv,
}

/// `optimum`'s formats: table and json (the names of [`Format`]'s first two).
fn table_or_json() -> impl clap::builder::TypedValueParser<Value = Format> {
    clap::builder::PossibleValuesParser::new(["table", "json"])
        .map(|name| Format::from_str(&name, false).unwrap_or(Format::Table))
}

/// `sweep`'s formats: [`Format`]'s and tables-csv.
fn sweep_formats() -> impl clap::builder::TypedValueParser<Value = Format> {
    clap::builder::PossibleValuesParser::new(["table", "json", "csv", "tables-csv"]).map(|name| {
        match name.as_str() {
            "tables-csv" => Format::TablesCsv,
            other => Format::from_str(other, false).unwrap_or(Format::Table),
        }
    })
}

/// `reproduce`'s formats: table, json and markdown.
fn reproduce_formats() -> impl clap::builder::TypedValueParser<Value = Format> {
    clap::builder::PossibleValuesParser::new(["table", "json", "markdown"]).map(|name| {
        match name.as_str() {
            "json" => Format::Json,
            "markdown" => Format::Markdown,
            _ => Format::Table,
        }
    })
}

/// Every experiment parameter, one flag per field of the core's schema ([`schema::FIELDS`]):
/// the flags, their help and what they allow come from it, and the core's
/// [`qsd::resolve`] reads them, exactly as it reads the page's URL keys.
#[derive(Debug, Clone, Default)]
pub struct ConfigArgs {
    /// The flags given, as (flag, text), in schema order.
    given: Vec<(&'static str, String)>,
}

impl clap::FromArgMatches for ConfigArgs {
    fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let given = config_fields()
            .filter_map(|f| m.get_one::<String>(f.flag).map(|v| (f.flag, v.clone())))
            .collect();
        Ok(ConfigArgs { given })
    }

    fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl Args for ConfigArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        config_fields().fold(cmd, |cmd, f| {
            cmd.arg(
                clap::Arg::new(f.flag)
                    .long(f.flag)
                    .value_name(f.flag.to_uppercase().replace('-', "_"))
                    .help(schema::field_help(f.flag))
                    .allow_hyphen_values(true)
                    .action(clap::ArgAction::Set),
            )
        })
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

fn config_fields() -> impl Iterator<Item = &'static schema::Field> {
    schema::FIELDS.iter().filter(|f| f.config)
}

impl ConfigArgs {
    /// The configuration by the core's resolution rule; the first problem is refused.
    pub fn resolve(&self) -> Result<Config, ConfigError> {
        let r = qsd::resolve(self.given.iter().map(|(k, v)| (*k, v.as_str())));
        match r.problems.into_iter().next() {
            Some(problem) => Err(problem),
            None => Ok(r.config),
        }
    }

    /// `true` when `flag` was given.
    pub fn gives(&self, flag: &str) -> bool {
        self.given.iter().any(|(f, _)| *f == flag)
    }

    /// These flags with `--preset name` in front (a preset given already is replaced).
    pub fn with_preset(&self, name: &str) -> ConfigArgs {
        let rest = self.given.iter().filter(|(f, _)| *f != "preset").cloned();
        ConfigArgs {
            given: std::iter::once(("preset", name.to_string()))
                .chain(rest)
                .collect(),
        }
    }

    /// The validated configuration: [`Self::resolve`], then [`Config::check`].
    pub fn checked(&self) -> Result<Checked, ConfigError> {
        self.resolve()?.check()
    }

    /// The sweep's scale factors: `--scales`, else the paper's for the preset of the rule.
    pub fn scales(&self, scales: &Scales) -> Result<Vec<f64>, ConfigError> {
        qsd::study::sweep::scales_for(&self.resolve()?, scales.text.as_deref())
    }
}

/// The thread count of `--threads`: validated (1 to 256), or every core when not given.
pub fn threads(flag: Option<i64>) -> Result<usize, ConfigError> {
    flag.map_or_else(
        || Ok(qsd::study::parallel::default_threads()),
        qsd::study::parallel::check_threads,
    )
}

/// The field a clap argument stands for: `--max-steps <MAX_STEPS>` → `max-steps`.
fn field_of(arg: &str) -> String {
    let name = arg.trim_start_matches('-');
    name.split([' ', '=']).next().unwrap_or(name).to_string()
}

/// A clap error as one line naming the field and what it allows (clap's own are several lines).
pub fn one_line(e: &clap::Error) -> String {
    let context = |kind| e.get(kind).map(|v| v.to_string());
    let field = context(ContextKind::InvalidArg).map(|a| qsd::fmt::excerpt(&field_of(&a)));
    let value = context(ContextKind::InvalidValue).unwrap_or_default();
    let commands = "train, sweep, compare, optimum, play, reproduce, figures";
    match (e.kind(), field) {
        (ErrorKind::InvalidValue | ErrorKind::ValueValidation, Some(field)) => {
            // clap reports an empty list of valid values for a flag given without a value.
            let allowed = context(ContextKind::ValidValue)
                .filter(|v| !v.is_empty())
                .or_else(|| schema::by_flag(&field).map(|f| f.allowed.to_string()))
                .or_else(|| (field == "threads").then(|| "[1, 256]".to_string()))
                .unwrap_or_else(|| "see qsd --help".to_string());
            format!(
                "{field}: invalid value {}; allowed: {allowed}",
                qsd::fmt::quoted(&value)
            )
        }
        (ErrorKind::MissingRequiredArgument, Some(field)) => {
            format!("{field}: required (see qsd --help)")
        }
        (ErrorKind::InvalidSubcommand, _) => {
            let name = context(ContextKind::InvalidSubcommand).unwrap_or_default();
            format!(
                "command: unknown {}; allowed: {commands}",
                qsd::fmt::quoted(&name)
            )
        }
        (ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand, _) => {
            format!("command: missing; allowed: {commands}")
        }
        (ErrorKind::ArgumentConflict, Some(field)) => {
            format!("{field}: given more than once; give it once")
        }
        (ErrorKind::UnknownArgument, Some(field)) => match context(ContextKind::InvalidArg) {
            Some(arg) if !arg.starts_with('-') => format!(
                "arguments: unexpected {}; every value follows its flag, e.g. --runs 10",
                qsd::fmt::quoted(&arg)
            ),
            _ => format!("{field}: unknown flag (see qsd --help)"),
        },
        _ => {
            let text = e.to_string();
            let first = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments");
            first.trim_start_matches("error: ").to_string()
        }
    }
}
