//! The command line's flags: the paper's vocabulary, one flag per [`Config`] field.

use clap::error::{ContextKind, ErrorKind};
use clap::{Args, Parser, Subcommand, ValueEnum};
use qsd::config::{allowed, Config};
use qsd::distance::DistanceModel;
use qsd::layout::Layout;
use qsd::presets::Preset;
use qsd::rules::Algorithm;
use qsd::Checked;
use qsd::ConfigError;

/// How the table rows and the episode count are computed (also in the README).
pub const RULES: &str = "\
Table rules (the paper's wording is loose; these are exact):
  max success rate      maximum over episodes of the success-rate curve (Tables III/IV)
  success episode count first episode from which the success rate stays within a band of
                        that maximum for every later episode; the band is 2 points or
                        3 standard errors, 3*sqrt(p(1-p)/runs), whichever is wider
                        (episodes+1: never)
  total distance        mean over episodes of the mean episode distance (Tables V/VI)
  minimum distance      minimum over episodes of the mean episode distance
  distance ep. count    first episode from which the mean episode distance stays below
                        the total distance for every later episode (episodes+1: never)
  normalised (Fig. 8)   each of the last three, min-max normalised over the swept s
  optimum s             smallest sum of the three normalised values; ties: smaller s";

/// Q-SD Lab: Q-learning with a scaled distance metric, on the paper's table-cleaning task.
#[derive(Debug, Parser)]
#[command(name = "qsd", version, about, after_help = RULES)]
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
        /// Threads to train on, 1 to 256 [default: every core]; the output is identical for any count.
        #[arg(long, allow_hyphen_values = true)]
        threads: Option<i64>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Train every scale factor: curves, Tables III-VI, Fig. 8's normalised metrics, the optimum s.
    #[command(after_help = RULES)]
    Sweep {
        #[command(flatten)]
        config: ConfigArgs,
        /// Threads to train on, 1 to 256 [default: every core]; the output is identical for any count.
        #[arg(long, allow_hyphen_values = true)]
        threads: Option<i64>,
        /// Comma-separated scale factors [default: the paper's for the preset].
        #[arg(long)]
        scales: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Train the same configuration under several update rules and compare them side by side.
    Compare {
        #[command(flatten)]
        config: ConfigArgs,
        /// Comma-separated algorithms [default: q,qsd,sarsa,expected-sarsa,shaped,aware].
        #[arg(long)]
        algorithms: Option<String>,
        /// Threads to train on, 1 to 256 [default: every core]; the output is identical for any count.
        #[arg(long, allow_hyphen_values = true)]
        threads: Option<i64>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// The exact optimum of a layout: the shortest cleaning tour and the optimal number of steps.
    Optimum {
        #[command(flatten)]
        config: ConfigArgs,
        /// Output format (csv is not offered: one tour is not a table).
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Write the sweep's figures as SVG: reward, success, distance (Fig. 5-7) and normalised (Fig. 8).
    Figures {
        #[command(flatten)]
        config: ConfigArgs,
        /// Threads to train on, 1 to 256 [default: every core]; the output is identical for any count.
        #[arg(long, allow_hyphen_values = true)]
        threads: Option<i64>,
        /// Comma-separated scale factors [default: the paper's for the preset].
        #[arg(long)]
        scales: Option<String>,
        /// Directory to write the SVG files into (created if missing).
        #[arg(long)]
        out: std::path::PathBuf,
    },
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
}

/// Every experiment parameter. A preset fills them in; explicit flags override it. Without a
/// preset, the calibrated paper preset of the grid (3x3 for other grids) is the default.
#[derive(Debug, Args)]
pub struct ConfigArgs {
    /// Starting configuration: paper-3x3 or paper-4x4.
    #[arg(long)]
    pub preset: Option<String>,
    /// Grid as ROWSxCOLS; 3x3 and 4x4 without --objects mean the paper's layouts.
    #[arg(long)]
    pub grid: Option<String>,
    /// Comma-separated 0-based object cells (the paper's G5 is 4); "none" for no objects.
    #[arg(long)]
    pub objects: Option<String>,
    /// Update rule: qsd (Eq. 3) or q (Eq. 1).
    #[arg(long)]
    pub algorithm: Option<String>,
    /// Distance model: euclidean (cell units), paper-literal (Algorithm 2 as printed), or the
    /// UR10's motion cost on the real table: metres (tool travel), joint (sum of |dq|, radians)
    /// or time (seconds at the joint speed limits).
    #[arg(long)]
    pub distance: Option<String>,
    /// Cell the arm starts over; by default the first move of an episode is free.
    #[arg(long)]
    pub start: Option<usize>,
    /// Learning rate alpha, in (0, 1].
    #[arg(long, allow_hyphen_values = true)]
    pub alpha: Option<f64>,
    /// Discount gamma, in [0, 1].
    #[arg(long, allow_hyphen_values = true)]
    pub gamma: Option<f64>,
    /// Exploration epsilon, in [0, 1].
    #[arg(long, allow_hyphen_values = true)]
    pub epsilon: Option<f64>,
    /// Multiplicative epsilon decay per episode, in (0, 1]; 1 = none.
    #[arg(long, allow_hyphen_values = true)]
    pub epsilon_decay: Option<f64>,
    /// Floor of the decayed epsilon, in [0, epsilon].
    #[arg(long, allow_hyphen_values = true)]
    pub epsilon_min: Option<f64>,
    /// Step limit of an episode, 1 to 100000.
    #[arg(long, allow_hyphen_values = true)]
    pub max_steps: Option<i64>,
    /// Episodes per run, 1 to 100000.
    #[arg(long, allow_hyphen_values = true)]
    pub episodes: Option<i64>,
    /// Independent runs averaged, 1 to 1000000.
    #[arg(long, allow_hyphen_values = true)]
    pub runs: Option<i64>,
    /// Scale factor s of the distance penalty, in [0, 1000].
    #[arg(long, allow_hyphen_values = true)]
    pub scale: Option<f64>,
    /// Experiment seed, 0 to 2^53-1; run i is seeded by (seed, i).
    #[arg(long, allow_hyphen_values = true)]
    pub seed: Option<i128>,
    /// Reward for cleaning an unclean cell (Eq. 2: +1).
    #[arg(long, allow_hyphen_values = true)]
    pub reward_clean: Option<f64>,
    /// Reward for trying to clean an object cell (Eq. 2: -1).
    #[arg(long, allow_hyphen_values = true)]
    pub reward_object: Option<f64>,
    /// Reward for cleaning an already clean cell (Eq. 2: -0.01).
    #[arg(long, allow_hyphen_values = true)]
    pub reward_repeat: Option<f64>,
}

fn parse_objects(text: &str) -> Result<Vec<usize>, ConfigError> {
    if text.trim() == "none" || text.trim().is_empty() {
        return Ok(Vec::new());
    }
    text.split(',')
        .map(|s| {
            s.trim().parse::<usize>().map_err(|_| {
                ConfigError::invalid(
                    "objects",
                    format!("{s:?} is not a cell number; expected e.g. 4,7"),
                )
            })
        })
        .collect()
}

fn count(field: &'static str, v: i64, allowed: &'static str) -> Result<u32, ConfigError> {
    u32::try_from(v).map_err(|_| ConfigError::range(field, allowed, v))
}

impl ConfigArgs {
    /// The preset this command starts from.
    pub fn preset(&self) -> Result<Preset, ConfigError> {
        match (&self.preset, &self.grid) {
            (Some(name), _) => Preset::parse(name),
            (None, Some(grid)) => Ok(Preset::for_grid(grid).unwrap_or(Preset::Paper3x3)),
            (None, None) => Ok(Preset::Paper3x3),
        }
    }

    /// The validated configuration: [`Self::resolve`], then [`Config::check`].
    pub fn checked(&self) -> Result<Checked, ConfigError> {
        self.resolve()?.check()
    }

    /// The configuration: the preset, overridden by every flag given.
    pub fn resolve(&self) -> Result<Config, ConfigError> {
        let preset = self.preset()?;
        let mut c = preset.config();
        let custom_grid = self
            .grid
            .as_deref()
            .is_some_and(|g| Preset::for_grid(g).is_none());
        if self.preset.is_none() && custom_grid {
            c.preset = None; // parameters still come from paper-3x3
        }
        if let Some(grid) = &self.grid {
            let (rows, cols) = Layout::parse_grid(grid)?;
            c.grid = format!("{rows}x{cols}");
            c.objects = Layout::paper_objects(rows, cols);
        }
        if let Some(objects) = &self.objects {
            c.objects = parse_objects(objects)?;
        }
        if let Some(name) = &self.algorithm {
            c.algorithm = Algorithm::parse(name).ok_or_else(|| {
                ConfigError::invalid(
                    "algorithm",
                    format!("unknown {name:?}; allowed: {}", Algorithm::NAMES),
                )
            })?;
        }
        if let Some(name) = &self.distance {
            c.distance = DistanceModel::parse(name).ok_or_else(|| {
                ConfigError::invalid(
                    "distance",
                    format!("unknown {name:?}; allowed: {}", DistanceModel::NAMES),
                )
            })?;
        }
        c.start = self.start.or(c.start);
        c.alpha = self.alpha.unwrap_or(c.alpha);
        c.gamma = self.gamma.unwrap_or(c.gamma);
        c.epsilon = self.epsilon.unwrap_or(c.epsilon);
        c.epsilon_decay = self.epsilon_decay.unwrap_or(c.epsilon_decay);
        c.epsilon_min = self.epsilon_min.unwrap_or(c.epsilon_min);
        if let Some(v) = self.max_steps {
            c.max_steps = count("max-steps", v, "[1, 100000]")?;
        }
        if let Some(v) = self.episodes {
            c.episodes = count("episodes", v, "[1, 100000]")?;
        }
        if let Some(v) = self.runs {
            c.runs = count("runs", v, "[1, 1000000]")?;
        }
        c.scale = self.scale.unwrap_or(c.scale);
        if let Some(v) = self.seed {
            c.seed = u64::try_from(v)
                .map_err(|_| ConfigError::range("seed", "[0, 9007199254740991]", v))?;
        }
        c.reward_clean = self.reward_clean.unwrap_or(c.reward_clean);
        c.reward_object = self.reward_object.unwrap_or(c.reward_object);
        c.reward_repeat = self.reward_repeat.unwrap_or(c.reward_repeat);
        Ok(c)
    }
}

/// The thread count of `--threads`: validated (1 to 256), or every core when not given.
pub fn threads(flag: Option<i64>) -> Result<usize, ConfigError> {
    flag.map_or_else(
        || Ok(qsd::parallel::default_threads()),
        qsd::parallel::check_threads,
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
    let field = context(ContextKind::InvalidArg).map(|a| field_of(&a));
    let value = context(ContextKind::InvalidValue).unwrap_or_default();
    let commands = "train, sweep, compare, optimum, figures";
    match (e.kind(), field) {
        (ErrorKind::InvalidValue | ErrorKind::ValueValidation, Some(field)) => {
            // clap reports an empty list of valid values for a flag given without a value.
            let allowed = context(ContextKind::ValidValue)
                .filter(|v| !v.is_empty())
                .or_else(|| allowed(&field).map(str::to_string))
                .or_else(|| (field == "threads").then(|| "[1, 256]".to_string()))
                .unwrap_or_else(|| "see qsd --help".to_string());
            format!("{field}: invalid value {value:?}; allowed: {allowed}")
        }
        (ErrorKind::MissingRequiredArgument, Some(field)) => {
            format!("{field}: required (see qsd --help)")
        }
        (ErrorKind::InvalidSubcommand, _) => {
            let name = context(ContextKind::InvalidSubcommand).unwrap_or_default();
            format!("command: unknown {name:?}; allowed: {commands}")
        }
        (ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand, _) => {
            format!("command: missing; allowed: {commands}")
        }
        (ErrorKind::UnknownArgument, Some(field)) => {
            format!("{field}: unknown flag (see qsd --help)")
        }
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
