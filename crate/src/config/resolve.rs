//! The one resolution rule, `preset + the fields given → Config`, used by the CLI (flags) and
//! the page (URL keys) alike, so a link and a command line with the same keys train the same
//! configuration.
//!
//! The rule (also in the README and `qsd --help`):
//! 1. The base preset is `preset` if given; else the paper preset whose grid is `grid`
//!    (`3x3` → paper-3x3, `4x4` → paper-4x4; `4X4` and `04x4` are the same grid); else
//!    paper-3x3's values are used with `preset` left empty (`null` in JSON).
//! 2. Every field not given takes the base preset's value.
//! 3. A given `grid` brings the paper's objects for that grid (G5 on 3x3; G6, G7, G10, G11 on
//!    4x4; none on any other grid) unless `objects` is given too.
//! 4. `preset` in the result names the base preset of rule 1, whatever was changed after it.
//!
//! A value that does not parse, or lies outside its field's own range, is a problem: the
//! field keeps the base preset's value and the problem is reported. The CLI refuses the first
//! problem; the page shows them all and carries on. Cross-field rules (a start cell on the
//! grid, `epsilon-min ≤ epsilon`, the Q-table's size) are [`Config::check`]'s.

/// The rule as `qsd --help` and the README state it.
pub const RULE: &str = "\
How a configuration is resolved (the same for flags and the page's link keys):
  1. The base preset is --preset if given; else the paper preset of --grid (3x3: paper-3x3,
     4x4: paper-4x4; 4X4 and 04x4 are the same grid); else paper-3x3's values, with preset
     null in the JSON.
  2. Every field not given takes the base preset's value.
  3. A given --grid brings the paper's objects for that grid (G5 on 3x3; G6, G7, G10, G11
     on 4x4; none elsewhere) unless --objects is given too.
  4. preset in the JSON names the base preset of rule 1.";

use crate::config::presets::Preset;
use crate::config::schema::{self, Kind};
use crate::config::Config;
use crate::error::ConfigError;
use crate::learn::rules::Algorithm;
use crate::task::distance::DistanceModel;
use crate::task::layout::Layout;
use crate::task::success::Success;

/// A resolved configuration and every problem met on the way.
#[derive(Debug, Clone)]
pub struct Resolved {
    /// The configuration (not yet [`Config::check`]ed).
    pub config: Config,
    /// The fields that could not be used, in the order given.
    pub problems: Vec<ConfigError>,
}

/// Resolves `given` (pairs of CLI flag / URL key and text) by the rule of this module.
pub fn resolve<'a>(given: impl IntoIterator<Item = (&'a str, &'a str)>) -> Resolved {
    let mut problems = Vec::new();
    let mut values: Vec<(&'static schema::Field, &'a str)> = Vec::new();
    for (key, text) in given {
        match schema::by_flag(key).filter(|f| f.config) {
            Some(f) => {
                if let Some(slot) = values.iter_mut().find(|(g, _)| g.flag == f.flag) {
                    problems.push(ConfigError::Repeated {
                        field: f.flag,
                        got: crate::fmt::quoted(text),
                        last_wins: true,
                    });
                    slot.1 = text;
                } else {
                    values.push((f, text));
                }
            }
            None => problems.push(ConfigError::UnknownKey {
                got: crate::fmt::quoted(key),
            }),
        }
    }
    let get = |flag: &str| values.iter().find(|(f, _)| f.flag == flag).map(|(_, t)| *t);

    let named = get("preset").and_then(|name| keep(&mut problems, Preset::parse(name.trim())));
    let grid = get("grid").and_then(|g| keep(&mut problems, Layout::parse_grid(g)));
    let base = named
        .or_else(|| grid.and_then(|(r, c)| Preset::for_dims(r, c)))
        .unwrap_or(Preset::Paper3x3);
    let mut config = base.config();
    if named.is_none() && grid.is_some_and(|(r, c)| Preset::for_dims(r, c).is_none()) {
        config.preset = None;
    }
    if let Some((rows, cols)) = grid {
        config.grid = format!("{rows}x{cols}");
        config.objects = Layout::paper_objects(rows, cols);
    }
    for (f, text) in &values {
        if matches!(f.flag, "preset" | "grid") {
            continue;
        }
        if let Err(e) = set(&mut config, f, text) {
            problems.push(e);
        }
    }
    Resolved { config, problems }
}

fn keep<T>(problems: &mut Vec<ConfigError>, r: Result<T, ConfigError>) -> Option<T> {
    r.map_err(|e| problems.push(e)).ok()
}

/// Reads one field's text into `c`; on a problem `c` is unchanged.
fn set(c: &mut Config, f: &schema::Field, text: &str) -> Result<(), ConfigError> {
    let count = |t: &str| f.parse_integer(t).map(|v| v as u32);
    match f.kind {
        Kind::Choice(_) => match f.flag {
            "algorithm" => c.algorithm = choice(f, text, Algorithm::parse)?,
            "distance" => c.distance = choice(f, text, DistanceModel::parse)?,
            "success" => c.success = choice(f, text, Success::parse)?,
            _ => unreachable!("schema: choice {}", f.flag),
        },
        Kind::Cells => c.objects = f.parse_cells(text)?,
        Kind::Start => c.start = f.parse_start(text)?,
        Kind::Integer => match f.flag {
            "max-steps" => c.max_steps = count(text)?,
            "episodes" => c.episodes = count(text)?,
            "runs" => c.runs = count(text)?,
            "seed" => c.seed = f.parse_integer(text)?,
            _ => unreachable!("schema: integer {}", f.flag),
        },
        Kind::Real => {
            let v = f.parse_real(text)?;
            *real_mut(c, f.flag) = v;
        }
        Kind::Grid | Kind::Scales => unreachable!("schema: {} is not set here", f.flag),
    }
    Ok(())
}

fn choice<T>(
    f: &schema::Field,
    text: &str,
    parse: fn(&str) -> Option<T>,
) -> Result<T, ConfigError> {
    parse(text.trim()).ok_or_else(|| {
        ConfigError::unknown_name(f.flag, crate::fmt::quoted(text.trim()), f.allowed)
    })
}

/// The real-valued field of `c` with this flag.
fn real_mut<'c>(c: &'c mut Config, flag: &str) -> &'c mut f64 {
    match flag {
        "alpha" => &mut c.alpha,
        "gamma" => &mut c.gamma,
        "epsilon" => &mut c.epsilon,
        "epsilon-decay" => &mut c.epsilon_decay,
        "epsilon-min" => &mut c.epsilon_min,
        "scale" => &mut c.scale,
        "reward-clean" => &mut c.reward_clean,
        "reward-object" => &mut c.reward_object,
        "reward-repeat" => &mut c.reward_repeat,
        _ => unreachable!("schema: real {flag}"),
    }
}

/// Every numeric field of `c` with its flag, for [`Config::check`].
pub(crate) fn numbers(c: &Config) -> [(&'static str, f64); 13] {
    [
        ("alpha", c.alpha),
        ("gamma", c.gamma),
        ("epsilon", c.epsilon),
        ("epsilon-decay", c.epsilon_decay),
        ("epsilon-min", c.epsilon_min),
        ("scale", c.scale),
        ("reward-clean", c.reward_clean),
        ("reward-object", c.reward_object),
        ("reward-repeat", c.reward_repeat),
        ("max-steps", c.max_steps as f64),
        ("episodes", c.episodes as f64),
        ("runs", c.runs as f64),
        ("seed", c.seed as f64),
    ]
}

#[cfg(test)]
#[path = "resolve_tests.rs"]
mod tests;
