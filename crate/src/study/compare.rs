//! Rival algorithms side by side: the same configuration, seed and runs under each update rule.

use crate::config::{Checked, Config};
use crate::error::ConfigError;
use crate::learn::rules::Algorithm;
use crate::run::experiment::Experiment;
use crate::run::metrics::Curves;
use crate::run::report::Greedy;
use crate::run::tables::TableRow;
use serde::{Deserialize, Serialize};

/// One algorithm's results in a comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmResult {
    /// The update rule.
    pub algorithm: Algorithm,
    /// Environment steps taken during training.
    pub total_steps: u64,
    /// The averaged curves.
    pub curves: Curves,
    /// Their standard errors (see [`crate::TrainReport::curves_stderr`]).
    pub curves_stderr: Curves,
    /// The greedy evaluation.
    pub greedy: Greedy,
    /// The row of Tables III–VI.
    pub table: TableRow,
}

impl From<crate::TrainReport> for AlgorithmResult {
    fn from(r: crate::TrainReport) -> Self {
        AlgorithmResult {
            algorithm: r.config.algorithm,
            total_steps: r.total_steps,
            curves: r.curves,
            curves_stderr: r.curves_stderr,
            greedy: r.greedy,
            table: r.table,
        }
    }
}

/// The result of `qsd compare`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareReport {
    /// The base configuration as given; each result trains it with its own `algorithm`.
    pub config: Config,
    /// The comparison's warnings ([`crate::config::warnings::for_compare`]).
    #[serde(default)]
    pub warnings: Vec<crate::config::warnings::Warning>,
    /// One result per algorithm, in the order given.
    pub results: Vec<AlgorithmResult>,
}

/// The default list of `qsd compare`: every algorithm.
pub const ALL_NAMES: &str = "q,qsd,sarsa,expected-sarsa,shaped,aware";

/// Parses a comma-separated list of algorithm names, e.g. `q,qsd,sarsa`. Each algorithm at most
/// once: a repeat would train the same runs with the same seeds again, so it is refused rather
/// than merged (the user may have meant another name). The list is thus at most
/// [`Algorithm::ALL`] long, and a list of thousands is refused at its first repeat.
pub fn parse_algorithms(text: &str) -> Result<Vec<Algorithm>, ConfigError> {
    let mut list: Vec<Algorithm> = Vec::new();
    for name in text.split(',').map(str::trim) {
        let a = Algorithm::parse(name).ok_or_else(|| {
            ConfigError::unknown_name("algorithms", crate::fmt::quoted(name), Algorithm::NAMES)
        })?;
        if list.contains(&a) {
            return Err(ConfigError::Repeated {
                field: "algorithms",
                got: crate::fmt::quoted(name),
                last_wins: false,
            });
        }
        list.push(a);
    }
    Ok(list)
}

/// The experiments of a comparison, validated (the position-aware rule has a larger table).
pub fn experiments(
    base: &Checked,
    algorithms: &[Algorithm],
) -> Result<Vec<Experiment>, ConfigError> {
    if algorithms.is_empty() {
        return Err(ConfigError::invalid(
            "algorithms",
            "give at least one algorithm",
        ));
    }
    algorithms
        .iter()
        .map(|&a| {
            let mut c = base.config().clone();
            c.algorithm = a;
            c.check().map(Experiment::new)
        })
        .collect()
}

/// Trains `base` under every algorithm with `train` (e.g. [`Experiment::train`], or a parallel
/// trainer) and reports them side by side.
pub fn compare(
    base: &Checked,
    algorithms: &[Algorithm],
    train: impl Fn(&Experiment) -> crate::TrainReport,
) -> Result<CompareReport, ConfigError> {
    let results = experiments(base, algorithms)?
        .iter()
        .map(|e| train(e).into())
        .collect();
    Ok(CompareReport {
        config: base.config().clone(),
        warnings: crate::config::warnings::for_compare(base),
        results,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    #[test]
    fn results_follow_the_given_order_and_equal_single_trainings() {
        let mut c = Preset::Paper3x3.config();
        c.runs = 10;
        c.episodes = 20;
        c.scale = 0.1;
        let base = c.check().unwrap();
        let algs = parse_algorithms("sarsa, q,qsd").unwrap();
        let report = compare(&base, &algs, Experiment::train).unwrap();
        assert_eq!(report.results.len(), 3);
        for (r, &a) in report.results.iter().zip(&algs) {
            assert_eq!(r.algorithm, a);
            let mut alone = base.config().clone();
            alone.algorithm = a;
            let alone = Experiment::new(alone.check().unwrap()).train();
            assert_eq!(r.curves, alone.curves);
        }
    }

    #[test]
    fn bad_lists_are_named() {
        assert_eq!(
            parse_algorithms("q,nope").unwrap_err().field(),
            "algorithms"
        );
        let e = parse_algorithms(&vec!["q"; 3000].join(",")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "algorithms: \"q\" given twice; give each at most once"
        );
        assert_eq!(parse_algorithms(ALL_NAMES).unwrap(), Algorithm::ALL);
        let base = Preset::Paper3x3.config().check().unwrap();
        assert_eq!(
            compare(&base, &[], Experiment::train).unwrap_err().field(),
            "algorithms"
        );
    }
}
